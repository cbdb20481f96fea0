//! Solid angle and first moment of a spherical polygon: the integrals of the constant and
//! of `z`, which the `taylor` method adds for broad lobes whose mass reaches below their
//! equator (where no LTC of the form `diag(a, a, 1)` has support).

use glam::DVec3;

/// Solid angle of a local, oriented polygon: a fan of Van Oosterom–Strackee triangles,
/// `tan(Ω/2) = det(a, b, c) / (1 + a·b + b·c + c·a)` for unit `a, b, c`.
pub fn solid_angle(poly: &[DVec3]) -> f64 {
    let mut omega = 0.0;
    for i in 1..poly.len().saturating_sub(1) {
        let (a, b, c) = (poly[0], poly[i], poly[i + 1]);
        let det = a.dot(b.cross(c));
        let den = 1.0 + a.dot(b) + b.dot(c) + c.dot(a);
        omega += 2.0 * det.atan2(den);
    }
    omega
}

/// `∫_P z dω = ½ Σ_edges atan2(|a×b|, a·b) (a×b)_z / |a×b|` (the unclipped signed cosine).
pub fn first_moment(poly: &[DVec3]) -> f64 {
    let n = poly.len();
    let mut sum = 0.0;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let c = a.cross(b);
        let len = c.length();
        if len > 0.0 {
            sum += len.atan2(a.dot(b)) * c.z / len;
        }
    }
    0.5 * sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::polygon::local_polygon;

    #[test]
    fn octant() {
        let p = local_polygon(DVec3::Z, &[DVec3::X, DVec3::Y, DVec3::Z]);
        assert!((solid_angle(&p) - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
        // ∫ over the octant of z = (1/4)·π (a quarter of the hemisphere's π).
        assert!((first_moment(&p) - std::f64::consts::FRAC_PI_4).abs() < 1e-14);
    }
}
