//! Contact refinement: reflector triangles near other surfaces are halved further.
//!
//! The chain takes each reflector triangle's light as constant over it: its irradiance and
//! shadow at the centroid, one outgoing lobe. Seen from far away that holds; from a receiver
//! closer than the triangle is large it fails, and worst where it matters most — a box standing
//! on a glossy floor sees, at its base, floor triangles whose centroid lies in the box's own
//! shadow or under it, and gets none of the floor's light (a fifth of it at 13 cm, by quadrature;
//! `tests/chain_vs_quadrature.rs`). Receivers close to a reflector are other surfaces close to
//! it, which the geometry alone says: so a piece is split in four (at its edge midpoints, each
//! child similar to it) while another surface in front of it lies within its longest edge, up to
//! [`crate::scene::Scene::contact_levels`] times. Lights, materials and the camera play no part,
//! so the reflectors change only when the geometry does.

use super::bvh::Bvh;
use glam::Vec3;

/// Another surface counts as near a piece within this many of its longest edges.
const NEAR: f32 = 1.0;

/// Every triangle of a scene, in a bounding-volume hierarchy for "is any surface within `r`
/// of this point" queries.
pub struct Surfaces {
    tris: Vec<[Vec3; 3]>,
    normals: Vec<Vec3>,
    bvh: Bvh,
}

impl Surfaces {
    /// The hierarchy over `triangles` (degenerate ones, which face nowhere, are left out).
    pub fn new(triangles: impl IntoIterator<Item = [Vec3; 3]>) -> Surfaces {
        let (tris, normals): (Vec<[Vec3; 3]>, Vec<Vec3>) = triangles
            .into_iter()
            .filter_map(|v| {
                let n = (v[1] - v[0]).cross(v[2] - v[0]).normalize_or_zero();
                (n != Vec3::ZERO && v.iter().all(|p| p.is_finite())).then_some((v, n))
            })
            .unzip();
        let bvh = Bvh::new(&tris);
        Surfaces { tris, normals, bvh }
    }

    /// Whether a surface that could receive light from a reflector at `p` facing `n` lies
    /// within `r` of `p`: one with a corner in front of the reflector's plane and not facing
    /// the way it does (which leaves out the reflector's own plane and its neighbours on a
    /// smooth mesh).
    pub fn near(&self, p: Vec3, n: Vec3, r: f32) -> bool {
        let ahead = 1e-4 * r;
        self.bvh.any(
            |node| (p.clamp(node.lo, node.hi) - p).length_squared() <= r * r,
            |t| {
                let (v, tn) = (self.tris[t as usize], self.normals[t as usize]);
                tn.dot(n) < 0.85
                    && v.iter().any(|q| n.dot(*q - p) > ahead)
                    && (closest_point(p, v) - p).length_squared() <= r * r
            },
        )
    }
}

/// The point of triangle `t` closest to `p` (by its Voronoi regions, after Ericson's
/// *Real-Time Collision Detection* §5.1.5).
fn closest_point(p: Vec3, [a, b, c]: [Vec3; 3]) -> Vec3 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

/// Appends `piece`, split in four while another of `surfaces` lies near it, at most `levels`
/// times, to `out`; stops splitting once that would add more than `budget` triangles.
pub fn refine(piece: [Vec3; 3], levels: u32, surfaces: &Surfaces, budget: usize, out: &mut Vec<[Vec3; 3]>) {
    let start = out.len();
    let mut stack = vec![(piece, levels)];
    while let Some(([a, b, c], left)) = stack.pop() {
        let longest = (b - a).length().max((c - b).length()).max((a - c).length());
        let n = (b - a).cross(c - a).normalize_or_zero();
        let (ab, bc, ca) = ((a + b) * 0.5, (b + c) * 0.5, (c + a) * 0.5);
        let split = left > 0
            && n != Vec3::ZERO
            && out.len() - start + stack.len() + 4 <= budget
            && [a, b, c, ab, bc, ca, (a + b + c) / 3.0].iter().any(|&p| surfaces.near(p, n, NEAR * longest));
        if split {
            // Pushed in reverse so the children come out in this order (the winding kept).
            for child in [[ab, bc, ca], [ca, bc, c], [ab, b, bc], [a, ab, ca]] {
                stack.push((child, left - 1));
            }
        } else {
            out.push([a, b, c]);
        }
    }
}

/// The scene's every triangle, as [`Surfaces`] for contact refinement, or `None` when the
/// scene asks for none.
pub fn scene_surfaces(scene: &super::Scene) -> Option<Surfaces> {
    (scene.contact_levels > 0).then(|| {
        Surfaces::new(scene.meshes.iter().flat_map(|m| {
            m.indices.chunks_exact(3).filter_map(|t| {
                let p = |k: usize| m.positions.get(t[k] as usize).copied();
                Some([p(0)?, p(1)?, p(2)?])
            })
        }))
    })
}

/// Reflector triangle `(a, b, c)` of `scene` in its pieces: split to `reflector_edge`
/// (`subdivide`), then each piece refined near `surfaces` ([`scene_surfaces`]); appended to
/// `out`, which stops growing past `budget` triangles in all (refinement stops first).
pub fn pieces(
    scene: &super::Scene,
    [a, b, c]: [Vec3; 3],
    surfaces: Option<&Surfaces>,
    budget: usize,
    out: &mut Vec<[Vec3; 3]>,
) {
    for piece in super::subdivide::subdivide(a, b, c, scene.reflector_edge) {
        match surfaces {
            Some(s) => refine(piece, scene.contact_levels, s, budget.saturating_sub(out.len()), out),
            None => out.push(piece),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn floor() -> [Vec3; 3] {
        [Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -1.0)]
    }

    #[test]
    fn closest_points_fall_in_each_region() {
        let t = [Vec3::ZERO, Vec3::X, Vec3::Y];
        assert!((closest_point(Vec3::new(0.2, 0.2, 1.0), t) - Vec3::new(0.2, 0.2, 0.0)).length() < 1e-6, "face");
        assert_eq!(closest_point(Vec3::new(-1.0, -1.0, 0.0), t), Vec3::ZERO, "vertex");
        assert_eq!(closest_point(Vec3::new(0.5, -1.0, 0.0), t), Vec3::new(0.5, 0.0, 0.0), "edge");
        let on_hypotenuse = closest_point(Vec3::new(1.0, 1.0, 0.0), t);
        assert!((on_hypotenuse - Vec3::new(0.5, 0.5, 0.0)).length() < 1e-6);
    }

    #[test]
    fn a_piece_is_split_only_near_a_surface_in_front_of_it() {
        let up = floor()[0] + Vec3::Y;
        // A wall standing on the floor's edge x = 0, facing +x: near every piece along it.
        let wall = [Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0), up];
        let surfaces = Surfaces::new([floor(), wall]);
        let mut out = Vec::new();
        refine(floor(), 3, &surfaces, usize::MAX, &mut out);
        // Level 1 and 2 split every piece (each has a corner within its edge of the wall);
        // level 3 only those along it.
        assert!(out.len() > 16 && out.len() < 64, "split near the wall only: {}", out.len());
        let area = |t: &[Vec3; 3]| 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).length();
        assert!((out.iter().map(area).sum::<f32>() - 0.5).abs() < 1e-6, "pieces tile the triangle");
        let n = (floor()[1] - floor()[0]).cross(floor()[2] - floor()[0]);
        assert!(out.iter().all(|t| (t[1] - t[0]).cross(t[2] - t[0]).dot(n) > 0.0), "winding kept");
        // The same wall below the floor's plane, and a coplanar neighbour, split nothing.
        let below = wall.map(|v| v - 2.0 * Vec3::Y);
        let neighbour = floor().map(|v| v - Vec3::X);
        for other in [below, neighbour] {
            let mut out = Vec::new();
            refine(floor(), 2, &Surfaces::new([floor(), other]), usize::MAX, &mut out);
            assert_eq!(out.len(), 1);
        }
        // The budget stops it.
        let mut out = Vec::new();
        refine(floor(), 2, &surfaces, 3, &mut out);
        assert_eq!(out.len(), 1);
    }
}
