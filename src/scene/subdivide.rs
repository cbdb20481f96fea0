//! Splitting reflector triangles so that each is small enough for its lighting (irradiance
//! at the centroid, one outgoing SG) to be constant across it.

use glam::Vec3;

/// Pieces per side, `n = ⌈longest edge / target⌉` (at least 1), in f64 so that a huge ratio
/// is counted rather than wrapped; `subdivide` makes `n²` pieces.
pub fn pieces_per_side(a: Vec3, b: Vec3, c: Vec3, target: f32) -> f64 {
    let longest = (b - a).length().max((c - b).length()).max((a - c).length()) as f64;
    (longest / target as f64).ceil().max(1.0)
}

/// Splits triangle `(a, b, c)` into `n²` similar triangles on a barycentric grid, with
/// `n = ⌈longest edge / target⌉`: every piece keeps the original's shape. Callers check the
/// count first ([`crate::scene::Scene::reflector_pieces`]).
pub fn subdivide(a: Vec3, b: Vec3, c: Vec3, target: f32) -> Vec<[Vec3; 3]> {
    let n = pieces_per_side(a, b, c, target) as usize;
    let p = |i: usize, j: usize| a + (b - a) * (i as f32 / n as f32) + (c - a) * (j as f32 / n as f32);
    let mut out = Vec::with_capacity(n * n);
    for j in 0..n {
        for i in 0..n - j {
            out.push([p(i, j), p(i + 1, j), p(i, j + 1)]);
            if i + j + 1 < n {
                out.push([p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)]);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_tile_the_triangle() {
        let (a, b, c) = (Vec3::ZERO, Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
        let pieces = subdivide(a, b, c, 0.5);
        assert_eq!(pieces.len(), 25, "n = ceil(√5 / 0.5) = 5");
        let area = |t: &[Vec3; 3]| 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).length();
        let total: f32 = pieces.iter().map(area).sum();
        assert!((total - 1.0).abs() < 1e-5);
        let n = (b - a).cross(c - a);
        assert!(pieces.iter().all(|t| (t[1] - t[0]).cross(t[2] - t[0]).dot(n) > 0.0), "winding kept");
        assert!(pieces.iter().all(|t| (0..3).all(|k| (t[(k + 1) % 3] - t[k]).length() <= 0.5 + 1e-5)));
    }
}
