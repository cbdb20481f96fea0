//! Light visibility for the mirrors, by casting a ray against every triangle of the scene:
//! exact where the shadow maps are approximate (their texels, bias and 2×2 filter differ at
//! shadow edges, which tests avoid or tolerate).

use crate::scene::Scene;
use glam::DVec3;

/// Every triangle of `scene`, in f64.
pub fn triangles(scene: &Scene) -> Vec<[DVec3; 3]> {
    let mut out = Vec::new();
    for mesh in &scene.meshes {
        for t in mesh.indices.chunks_exact(3) {
            out.push([0, 1, 2].map(|k| mesh.positions[t[k] as usize].as_dvec3()));
        }
    }
    out
}

/// Whether the segment from `from` to `to` crosses a triangle strictly between its ends
/// (Möller–Trumbore), ignoring hits within `eps` of either end.
pub fn occluded(triangles: &[[DVec3; 3]], from: DVec3, to: DVec3, eps: f64) -> bool {
    let d = to - from;
    let len = d.length();
    if len <= 2.0 * eps {
        return false;
    }
    let dir = d / len;
    triangles.iter().any(|[a, b, c]| {
        let (e1, e2) = (*b - *a, *c - *a);
        let p = dir.cross(e2);
        let det = e1.dot(p);
        if det.abs() < 1e-14 {
            return false;
        }
        let s = from - *a;
        let u = s.dot(p) / det;
        let q = s.cross(e1);
        let v = dir.dot(q) / det;
        let t = e2.dot(q) / det;
        (0.0..=1.0).contains(&u) && v >= 0.0 && u + v <= 1.0 && t > eps && t < len - eps
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triangle_between_blocks_the_segment() {
        let tri = [[DVec3::new(-1.0, -1.0, 0.0), DVec3::new(1.0, -1.0, 0.0), DVec3::new(0.0, 1.0, 0.0)]];
        assert!(occluded(&tri, DVec3::new(0.0, 0.0, -1.0), DVec3::new(0.0, 0.0, 1.0), 1e-9));
        assert!(!occluded(&tri, DVec3::new(0.0, 0.0, 0.5), DVec3::new(0.0, 0.0, 1.0), 1e-9));
        assert!(!occluded(&tri, DVec3::new(3.0, 0.0, -1.0), DVec3::new(3.0, 0.0, 1.0), 1e-9));
    }
}
