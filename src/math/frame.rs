//! Orthonormal frames around a lobe axis.

use glam::DVec3;

/// Two unit vectors `(t, b)` such that `(t, b, n)` is a right-handed orthonormal basis.
///
/// Branchless construction of Duff et al., "Building an Orthonormal Basis, Revisited"
/// (JCGT 2017): continuous everywhere except across `n.z = 0`, no normalisation needed.
/// `wgsl/frame.wgsl` computes the same frame. `n` must be unit length.
pub fn basis(n: DVec3) -> (DVec3, DVec3) {
    let sign = if n.z >= 0.0 { 1.0 } else { -1.0 };
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    let t = DVec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    let bt = DVec3::new(b, sign + n.y * n.y * a, -n.y);
    (t, bt)
}

/// Expresses world-space direction `v` in the frame whose z axis is the unit vector `n`.
pub fn to_local(v: DVec3, n: DVec3) -> DVec3 {
    let (t, b) = basis(n);
    DVec3::new(v.dot(t), v.dot(b), v.dot(n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basis_is_orthonormal_and_right_handed() {
        let dirs = [
            DVec3::Z,
            -DVec3::Z,
            DVec3::X,
            DVec3::new(0.3, -0.4, 0.866).normalize(),
            DVec3::new(-0.1, 0.2, -0.97).normalize(),
            DVec3::new(1e-9, -1e-9, -1.0).normalize(),
        ];
        for n in dirs {
            let (t, b) = basis(n);
            assert!((t.length() - 1.0).abs() < 1e-12);
            assert!((b.length() - 1.0).abs() < 1e-12);
            assert!(t.dot(b).abs() < 1e-12 && t.dot(n).abs() < 1e-12 && b.dot(n).abs() < 1e-12);
            assert!((t.cross(b) - n).length() < 1e-12, "right-handed for {n}");
        }
    }
}
