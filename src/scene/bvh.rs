//! A bounding-volume hierarchy over triangles: median splits along the longest axis, four
//! triangles a leaf at most. One builder for the two queries that need one: contact
//! refinement's "is a surface near" ([`super::refine`]) and the reference's ray casts between
//! a reflector and a receiver (`wgsl/occlusion.wgsl` walks the same nodes on the GPU, and
//! [`Bvh::closest_hit`] here is its twin for the tests).

use glam::Vec3;

/// Triangles a leaf holds at most.
pub const LEAF_SIZE: u32 = 4;

/// A node: its box and either two children (`first`, `first + 1`; `count` 0) or a run of
/// triangles (`first..first + count` of [`Bvh::order`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Node {
    /// The box's low corner.
    pub lo: Vec3,
    /// The box's high corner.
    pub hi: Vec3,
    /// First child, or first triangle of a leaf.
    pub first: u32,
    /// Triangles of a leaf; 0 for an inner node.
    pub count: u32,
}

/// The hierarchy over a list of triangles.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    /// The nodes, root first; empty for no triangles.
    pub nodes: Vec<Node>,
    /// The triangles' indices in the input, in leaf order.
    pub order: Vec<u32>,
}

impl Bvh {
    /// The hierarchy over `triangles`.
    pub fn new(triangles: &[[Vec3; 3]]) -> Bvh {
        let mut order: Vec<u32> = (0..triangles.len() as u32).collect();
        if order.is_empty() {
            return Bvh::default();
        }
        let centroid = |i: u32| {
            let [a, b, c] = triangles[i as usize];
            (a + b + c) / 3.0
        };
        let mut nodes = vec![Node { lo: Vec3::ZERO, hi: Vec3::ZERO, first: 0, count: order.len() as u32 }];
        let mut stack = vec![0usize];
        while let Some(i) = stack.pop() {
            let Node { first, count, .. } = nodes[i];
            let run = &mut order[first as usize..(first + count) as usize];
            let (lo, hi) = run
                .iter()
                .flat_map(|&t| triangles[t as usize])
                .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), p| (lo.min(p), hi.max(p)));
            (nodes[i].lo, nodes[i].hi) = (lo, hi);
            if count <= LEAF_SIZE {
                continue;
            }
            let axis = (hi - lo).max_position();
            run.sort_unstable_by(|&a, &b| centroid(a)[axis].total_cmp(&centroid(b)[axis]));
            let half = count / 2;
            let children = nodes.len() as u32;
            nodes.push(Node { lo, hi, first, count: half });
            nodes.push(Node { lo, hi, first: first + half, count: count - half });
            nodes[i] = Node { lo, hi, first: children, count: 0 };
            stack.extend([children as usize, children as usize + 1]);
        }
        Bvh { nodes, order }
    }

    /// The nodes whose boxes `keep` accepts, depth first, each leaf's triangles given to
    /// `visit` (by index in the input) until it returns `true`; whether one did.
    pub fn any(&self, keep: impl Fn(&Node) -> bool, mut visit: impl FnMut(u32) -> bool) -> bool {
        if self.nodes.is_empty() {
            return false;
        }
        let mut stack = vec![0usize];
        while let Some(i) = stack.pop() {
            let node = self.nodes[i];
            if !keep(&node) {
                continue;
            }
            if node.count == 0 {
                stack.extend([node.first as usize, node.first as usize + 1]);
                continue;
            }
            let run = &self.order[node.first as usize..(node.first + node.count) as usize];
            if run.iter().any(|&t| visit(t)) {
                return true;
            }
        }
        false
    }

    /// The nearest triangle the ray `origin + d·dir` meets for `d` in `(t_min, t_max)`, with
    /// its distance (`occlusion_closest` in `wgsl/occlusion.wgsl`, in f32 as there).
    pub fn closest_hit(
        &self,
        triangles: &[[Vec3; 3]],
        origin: Vec3,
        dir: Vec3,
        t_min: f32,
        t_max: f32,
    ) -> Option<(u32, f32)> {
        let inv = safe_recip(dir);
        let mut best: Option<(u32, f32)> = None;
        let mut far = t_max;
        let mut stack = vec![0usize];
        while let Some(i) = stack.pop() {
            let Some(node) = self.nodes.get(i) else { break };
            if !slab(node.lo, node.hi, origin, inv, far) {
                continue;
            }
            if node.count == 0 {
                stack.extend([node.first as usize, node.first as usize + 1]);
                continue;
            }
            for &t in &self.order[node.first as usize..(node.first + node.count) as usize] {
                if let Some(d) = ray_triangle(triangles[t as usize], origin, dir) {
                    if d > t_min && d < far {
                        far = d;
                        best = Some((t, d));
                    }
                }
            }
        }
        best
    }
}

/// `1/dir` with components below 1e-30 in size taken as ±1e-30, so that the slab test sees no
/// `0 · ∞` (`occlusion_recip` in WGSL).
pub fn safe_recip(dir: Vec3) -> Vec3 {
    let tiny = |x: f32| if x.abs() < 1e-30 { 1e-30f32.copysign(x) } else { x };
    Vec3::new(tiny(dir.x), tiny(dir.y), tiny(dir.z)).recip()
}

/// Whether the ray (origin, 1/dir = `inv`) meets the box before `far` (the slab test).
pub fn slab(lo: Vec3, hi: Vec3, origin: Vec3, inv: Vec3, far: f32) -> bool {
    let (a, b) = ((lo - origin) * inv, (hi - origin) * inv);
    let near = a.min(b).max_element().max(0.0);
    let exit = a.max(b).min_element().min(far);
    near <= exit
}

/// The distance along `origin + d·dir` to triangle `[a, b, c]` from either side, or `None`
/// (Möller & Trumbore 1997).
pub fn ray_triangle([a, b, c]: [Vec3; 3], origin: Vec3, dir: Vec3) -> Option<f32> {
    let (e1, e2) = (b - a, c - a);
    let p = dir.cross(e2);
    let det = e1.dot(p);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let s = origin - a;
    let u = s.dot(p) / det;
    let q = s.cross(e1);
    let v = dir.dot(q) / det;
    let d = e2.dot(q) / det;
    (u >= 0.0 && v >= 0.0 && u + v <= 1.0).then_some(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A little generator (the tests need no crate for it).
    fn lcg(state: &mut u64) -> f32 {
        *state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (*state >> 40) as f32 / (1u64 << 24) as f32
    }

    #[test]
    fn closest_hit_agrees_with_testing_every_triangle() {
        let mut s = 7u64;
        let mut v = || Vec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)) * 4.0 - 2.0;
        let tris: Vec<[Vec3; 3]> = (0..300)
            .map(|_| {
                let c = v();
                [c, c + v() * 0.2, c + v() * 0.2]
            })
            .collect();
        let bvh = Bvh::new(&tris);
        assert!(bvh.nodes.len() > 100 && bvh.order.len() == 300);
        let mut hits = 0;
        for _ in 0..2000 {
            let (o, dir) = (v(), v().normalize());
            let brute = tris
                .iter()
                .enumerate()
                .filter_map(|(i, &t)| ray_triangle(t, o, dir).filter(|&d| d > 1e-4 && d < 10.0).map(|d| (i as u32, d)))
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let found = bvh.closest_hit(&tris, o, dir, 1e-4, 10.0);
            assert_eq!(found.map(|h| h.0), brute.map(|h| h.0), "ray from {o} along {dir}");
            hits += found.is_some() as u32;
        }
        assert!(hits > 200, "the rays should meet triangles often ({hits} of 2000)");
    }

    #[test]
    fn no_triangles_no_nodes_no_hits() {
        let bvh = Bvh::new(&[]);
        assert!(bvh.nodes.is_empty());
        assert_eq!(bvh.closest_hit(&[], Vec3::ZERO, Vec3::X, 0.0, 1.0), None);
        assert!(!bvh.any(|_| true, |_| true));
    }
}
