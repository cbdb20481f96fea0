//! Triangulating the polygon faces of an OBJ by ear clipping, so that concave faces (an L, a
//! U, a star) come out as they are drawn; a fan from the first vertex, what loaders usually
//! do, covers area outside a concave face and misses area inside it.

use glam::{DVec2, DVec3, Vec3};

/// Triangles `[i, j, k]` (indices into `face`, the face's winding kept) covering the simple
/// polygon `face`. Degenerate faces (fewer than 3 points, no area) give what a fan gives.
pub fn ear_clip(face: &[Vec3]) -> Vec<[usize; 3]> {
    let n = face.len();
    if n < 3 {
        return Vec::new();
    }
    if n == 3 {
        return vec![[0, 1, 2]];
    }
    // Newell's normal, then the face in the plane across it (in f64).
    let p: Vec<DVec3> = face.iter().map(|v| v.as_dvec3()).collect();
    let mut normal = DVec3::ZERO;
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
        normal += DVec3::new((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    let fan = || (1..n - 1).map(|i| [0, i, i + 1]).collect();
    if !normal.is_finite() || normal.length() == 0.0 {
        return fan();
    }
    let w = normal.normalize();
    let u = w.any_orthonormal_vector();
    let v = w.cross(u);
    // Counter-clockwise about w by construction of Newell's normal.
    let q: Vec<DVec2> = p.iter().map(|x| DVec2::new(x.dot(u), x.dot(v))).collect();
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let scale = q.iter().fold(0.0f64, |m, x| m.max(x.abs().max_element())).max(1e-300);
    let eps = 1e-12 * scale * scale;
    let mut left: Vec<usize> = (0..n).collect();
    let mut out = Vec::with_capacity(n - 2);
    while left.len() > 3 {
        let m = left.len();
        let ear = (0..m).find(|&k| {
            let (a, b, c) = (left[(k + m - 1) % m], left[k], left[(k + 1) % m]);
            if cross(q[a], q[b], q[c]) <= eps {
                return false; // reflex or flat corner
            }
            // No other remaining vertex inside (or on) the candidate ear.
            left.iter().all(|&o| {
                o == a
                    || o == b
                    || o == c
                    || cross(q[a], q[b], q[o]) < -eps
                    || cross(q[b], q[c], q[o]) < -eps
                    || cross(q[c], q[a], q[o]) < -eps
            })
        });
        let Some(k) = ear else {
            // Not simple (self-intersecting) or numerically flat: a fan over what is left.
            for i in 1..left.len() - 1 {
                out.push([left[0], left[i], left[i + 1]]);
            }
            return out;
        };
        out.push([left[(k + m - 1) % m], left[k], left[(k + 1) % m]]);
        left.remove(k);
    }
    out.push([left[0], left[1], left[2]]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn signed(face: &[Vec3], t: &[usize; 3]) -> f32 {
        0.5 * (face[t[1]] - face[t[0]]).cross(face[t[2]] - face[t[0]]).z
    }

    fn area(face: &[Vec3], tris: &[[usize; 3]]) -> f32 {
        tris.iter().map(|t| signed(face, t)).sum()
    }

    /// Σ |area|: the area the triangles cover, counting overlaps twice.
    fn covered(face: &[Vec3], tris: &[[usize; 3]]) -> f32 {
        tris.iter().map(|t| signed(face, t).abs()).sum()
    }

    #[test]
    fn a_concave_face_is_covered_exactly() {
        // An L: area 3 (a 2×2 square missing a 1×1 corner). A fan from vertex 0 covers 4.
        let v = |x: f32, y: f32| Vec3::new(x, y, 0.0);
        let l = [v(0.0, 0.0), v(2.0, 0.0), v(2.0, 1.0), v(1.0, 1.0), v(1.0, 2.0), v(0.0, 2.0)];
        let rotated: Vec<Vec3> = l.iter().cycle().skip(3).take(6).copied().collect();
        for face in [&l[..], &rotated[..]] {
            let tris = ear_clip(face);
            assert_eq!(tris.len(), 4);
            assert!((area(face, &tris) - 3.0).abs() < 1e-6, "{tris:?}");
            assert!(tris.iter().all(|t| (face[t[1]] - face[t[0]]).cross(face[t[2]] - face[t[0]]).z > 0.0), "winding");
        }
        for face in [&l[..], &rotated[..]] {
            assert!((covered(face, &ear_clip(face)) - 3.0).abs() < 1e-6);
        }
        // A fan from a corner that does not see the whole face covers too much.
        let fans: Vec<f32> = (0..6)
            .map(|s| covered(&l, &(1..5).map(|i| [s, (s + i) % 6, (s + i + 1) % 6]).collect::<Vec<_>>()))
            .collect();
        assert!(fans.iter().any(|&c| (c - 3.0).abs() > 0.5), "{fans:?}");
        // Clockwise input keeps its (clockwise) winding.
        let mut cw = l.to_vec();
        cw.reverse();
        let tris = ear_clip(&cw);
        assert!((area(&cw, &tris) + 3.0).abs() < 1e-6);
    }

    #[test]
    fn convex_and_degenerate_faces() {
        let v = |x: f32, y: f32| Vec3::new(x, 0.0, y);
        let quad = [v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)];
        assert_eq!(ear_clip(&quad).len(), 2);
        assert_eq!(ear_clip(&quad[..2]).len(), 0);
        let line = [v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0), v(3.0, 0.0)];
        assert_eq!(ear_clip(&line).len(), 2, "a flat face gives the fan");
    }
}
