//! The reflector hierarchy: a binary bounding-volume hierarchy over the reflector triangles,
//! built on the host when the geometry changes (never when a light, a material or the camera
//! does), which the per-tile cut (`wgsl/cull.wgsl`) walks instead of a flat list.
//!
//! Every inner node, a *cluster*, stands for the triangles below it with one **representative
//! triangle**: an equilateral triangle at their area-weighted centroid, facing their vector
//! area `S = Σ A_t n_t`, of area `|S|` — so that seen from far away, from the side the
//! triangles face, it covers the solid angle they cover together. The GPU gives it the
//! triangles' mean radiance (`wgsl/cluster_radiance.wgsl`), and the receiver pass then
//! evaluates it exactly as it evaluates a triangle. The cluster's box holds its triangles
//! *and* its representative, so a bound on what the box can send bounds both (the error
//! bound of the cut rests on that).
//!
//! The representative built here is the geometry's; each time the radiance changes, the GPU
//! moves it to the centre of its triangles' *light* and weighs its spread of normals and of
//! depth by that light too (their moments weighted by area × radiance, [`GpuClusterMoments`]):
//! the triangles nearer a light are brighter, and where they are also nearer the receivers
//! (as in any scene lit from within), the area-weighted centre under-estimates what the
//! cluster sends — by 5–15% on the panel field's far clusters. [`GpuClusterShape`] keeps what
//! that needs of the host's: the representative's shape and the triangles' own box.
//!
//! Entries name triangles and clusters in one index space: `e < N` is reflector triangle `e`,
//! `e ≥ N` is cluster `e − N`, whose representative triangle and radiance record sit at index
//! `e` of the reflector and radiance buffers, after the `N` triangles.
//!
//! Clusters are numbered breadth first, so the clusters of one depth are contiguous
//! ([`Hierarchy::levels`]) and a child always comes after its parent: the GPU refreshes them
//! one level at a time, deepest first.

use super::gpu_scene::GpuReflector;
use bytemuck::{Pod, Zeroable};
use glam::{DVec3, Vec3};
use std::collections::VecDeque;

/// `Cluster` of `wgsl/scene_types.wgsl`: one inner node of the hierarchy.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuCluster {
    /// Lower corner of its box; `w` is the total area of its triangles.
    pub lo: [f32; 4],
    /// Upper corner of its box; `w` is the lowest `a·v` over its triangles' vertices `v`,
    /// `a` the axis of `facing`: with it, the plane that every triangle's front lies above.
    pub hi: [f32; 4],
    /// Its two children as entries, its depth (the root is 0), and 0.
    pub children: [u32; 4],
    /// The cone of its triangles' normals: a unit axis `a`, and in `w` the largest
    /// `|n_t − a|`, so that the cut can drop what lies wholly behind them (`wgsl/cull.wgsl`
    /// `cull_entry_reach`): a floor's cluster lights nothing on the floor.
    pub facing: [f32; 4],
}

/// `ClusterShape` of `wgsl/scene_types.wgsl`: what the GPU places a cluster's
/// representative from.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuClusterShape {
    /// Lower corner of the box of its triangles alone (`w` unused).
    pub lo: [f32; 4],
    /// Upper corner of that box (`w` unused).
    pub hi: [f32; 4],
    /// The representative's corners relative to its centre (`w` unused), counter-clockwise
    /// about the normal it faces.
    pub corners: [[f32; 4]; 3],
}

/// `Sym3` of `wgsl/scene_types.wgsl`: a symmetric 3×3 matrix.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuSym3 {
    /// `xx, yy, zz` (`w` unused).
    pub diagonal: [f32; 4],
    /// `xy, xz, yz` (`w` unused).
    pub off: [f32; 4],
}

/// `ClusterMoments` of `wgsl/scene_types.wgsl`, written and read by the cluster pass only
/// (the host allocates them): a cluster's triangles' moments weighted by area × radiance.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuClusterMoments {
    /// Weighted mean centroid, and the total weight.
    pub mean_weight: [f32; 4],
    /// Weighted mean normal (`w` unused).
    pub normal: [f32; 4],
    /// Weighted mean of the normals' outer products.
    pub normal_outer: GpuSym3,
    /// Weighted covariance of the triangles' points.
    pub covariance: GpuSym3,
}

/// The hierarchy over `N` reflector triangles: `N − 1` clusters (none for `N < 2`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Hierarchy {
    /// The clusters, root first, breadth first.
    pub clusters: Vec<GpuCluster>,
    /// Per cluster, what the GPU moves its representative by.
    pub shapes: Vec<GpuClusterShape>,
    /// Each cluster's representative triangle, whose `w`s say what
    /// `wgsl/interreflection.wgsl` weighs its emission by: `v0.w` the triangles' total area
    /// A, `v1.w` the share c of it that faces along the normal (n̄ᵀ(Σ A n nᵀ)n̄ / A), `v2.w`
    /// the length of their vector area |S|, `normal_area.w` the variance of their area along
    /// the normal (their spread in depth, which the flat representative lacks).
    pub representatives: Vec<GpuReflector>,
    /// Per depth, the clusters `[first, last)` at that depth, root level first.
    pub levels: Vec<(u32, u32)>,
}

/// Smallest area of a representative, relative to its cluster's total: where the triangles'
/// normals cancel (two back to back), the vector area is zero and the representative is
/// close to nothing; the cut's bound still covers what the cluster sends.
const MIN_REPRESENTATIVE_AREA: f64 = 1e-4;

impl Hierarchy {
    /// The hierarchy of `triangles`: each cluster split at the median of its triangles'
    /// centroids along the longest side of their box (balanced, so at most ⌈log₂ N⌉ deep;
    /// ties broken by index, so the same triangles give the same hierarchy).
    pub fn build(triangles: &[GpuReflector]) -> Hierarchy {
        let n = triangles.len();
        if n < 2 {
            return Hierarchy::default();
        }
        let vertices = |t: &GpuReflector| [t.v0, t.v1, t.v2].map(|v| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64));
        let centroids: Vec<DVec3> = triangles.iter().map(|t| vertices(t).iter().sum::<DVec3>() / 3.0).collect();
        let mut order: Vec<u32> = (0..n as u32).collect();
        let mut children = vec![[0u32; 2]; n - 1];
        let mut depth = vec![0u32; n - 1];
        let mut ranges = vec![(0usize, 0usize); n - 1];
        let mut queue = VecDeque::from([(0usize, n, 0usize)]);
        let mut next = 1usize;
        while let Some((first, last, k)) = queue.pop_front() {
            ranges[k] = (first, last);
            let slice = &mut order[first..last];
            let (lo, hi) = slice.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &t| {
                (lo.min(centroids[t as usize]), hi.max(centroids[t as usize]))
            });
            let extent = hi - lo;
            let axis = if extent.x >= extent.y && extent.x >= extent.z {
                0
            } else if extent.y >= extent.z {
                1
            } else {
                2
            };
            let mid = slice.len() / 2;
            slice.select_nth_unstable_by(mid, |&a, &b| {
                centroids[a as usize][axis].total_cmp(&centroids[b as usize][axis]).then(a.cmp(&b))
            });
            for (side, (a, b)) in [(first, first + mid), (first + mid, last)].into_iter().enumerate() {
                children[k][side] = if b - a == 1 {
                    order[a]
                } else {
                    depth[next] = depth[k] + 1;
                    queue.push_back((a, b, next));
                    next += 1;
                    (n + next - 1) as u32
                };
            }
        }
        let mut levels: Vec<(u32, u32)> = Vec::new();
        for (k, &d) in depth.iter().enumerate() {
            match levels.get_mut(d as usize) {
                Some(level) => level.1 = k as u32 + 1,
                None => levels.push((k as u32, k as u32 + 1)),
            }
        }
        let mut clusters = Vec::with_capacity(n - 1);
        let mut shapes = Vec::with_capacity(n - 1);
        let mut representatives = Vec::with_capacity(n - 1);
        for k in 0..n - 1 {
            let (first, last) = ranges[k];
            let members = &order[first..last];
            let (mut area, mut vector_area, mut centroid) = (0.0, DVec3::ZERO, DVec3::ZERO);
            let (mut lo, mut hi) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
            let mut largest = (0.0, DVec3::Z);
            for &t in members {
                let tri = &triangles[t as usize];
                let a = tri.normal_area[3] as f64;
                let normal =
                    DVec3::new(tri.normal_area[0] as f64, tri.normal_area[1] as f64, tri.normal_area[2] as f64);
                area += a;
                vector_area += a * normal;
                centroid += a * centroids[t as usize];
                if a > largest.0 {
                    largest = (a, normal);
                }
                for v in vertices(tri) {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
            centroid /= area.max(1e-300);
            let s = vector_area.length();
            let normal = if s > MIN_REPRESENTATIVE_AREA * area { vector_area / s } else { largest.1 };
            // Area-weighted second moments about the centroid: each triangle's own, and its
            // centroid's offset.
            let mut moments = glam::DMat3::ZERO;
            for &t in members {
                let a = triangles[t as usize].normal_area[3] as f64;
                let g = centroids[t as usize];
                let own = vertices(&triangles[t as usize]).map(|v| v - g);
                let outer = |d: DVec3| glam::DMat3::from_cols(d * d.x, d * d.y, d * d.z);
                moments += (outer(own[0]) + outer(own[1]) + outer(own[2])) * (a / 12.0) + outer(g - centroid) * a;
            }
            let covariance = moments * (1.0 / area.max(1e-300));
            let vector = s.max(MIN_REPRESENTATIVE_AREA * area);
            // How much of the triangles' area faces along the normal: n̄ᵀ (Σ A n nᵀ) n̄ / Σ A.
            let along: f64 = members
                .iter()
                .map(|&t| {
                    let tri = &triangles[t as usize];
                    let n = DVec3::new(tri.normal_area[0] as f64, tri.normal_area[1] as f64, tri.normal_area[2] as f64);
                    tri.normal_area[3] as f64 * n.dot(normal).powi(2)
                })
                .sum::<f64>()
                / area.max(1e-300);
            let rep = representative(centroid, normal, &covariance, vector);
            let rep_centre = (rep[0] + rep[1] + rep[2]) / 3.0;
            let corner = |v: Vec3| {
                let d = v - rep_centre;
                [d.x, d.y, d.z, 0.0]
            };
            let (triangles_lo, triangles_hi) = outward_box(lo, hi);
            shapes.push(GpuClusterShape { lo: triangles_lo, hi: triangles_hi, corners: rep.map(corner) });
            for v in &rep {
                lo = lo.min(v.as_dvec3());
                hi = hi.max(v.as_dvec3());
            }
            let n = (rep[1] - rep[0]).cross(rep[2] - rep[0]).normalize();
            representatives.push(GpuReflector {
                v0: [rep[0].x, rep[0].y, rep[0].z, area as f32],
                v1: [rep[1].x, rep[1].y, rep[1].z, along.clamp(0.0, 1.0) as f32],
                v2: [rep[2].x, rep[2].y, rep[2].z, vector as f32],
                normal_area: [n.x, n.y, n.z, normal.dot(covariance * normal).max(0.0) as f32],
            });
            let (mut box_lo, mut box_hi) = outward_box(lo, hi);
            box_lo[3] = area as f32;
            let (facing, lowest) = normal_cone(members.iter().map(|&t| &triangles[t as usize]), normal);
            box_hi[3] = lowest;
            clusters.push(GpuCluster {
                lo: box_lo,
                hi: box_hi,
                children: [children[k][0], children[k][1], depth[k], 0],
                facing,
            });
        }
        Hierarchy { clusters, shapes, representatives, levels }
    }

    /// The entry the cut starts from (as `wgsl/cull.wgsl` picks it): the root cluster, or
    /// triangle 0 when there is none.
    pub fn root(&self, triangles: u32) -> u32 {
        if self.clusters.is_empty() {
            0
        } else {
            triangles
        }
    }
}

/// The cone of the normals of `members` about `axis` (unit): the axis in f32 and the largest
/// distance `|n_t − a|` of a triangle's normal from it, rounded up; and the lowest `a·v` over
/// their vertices, rounded down. A point `p` then has every member's front behind it where
/// `a·p − lowest + δ |p − v|` is at most 0 for every vertex `v`, since
/// `n_t·(p − v) = a·(p − v) + (n_t − a)·(p − v)`.
fn normal_cone<'a>(members: impl Iterator<Item = &'a GpuReflector>, axis: DVec3) -> ([f32; 4], f32) {
    let a = axis.as_vec3();
    let a64 = a.as_dvec3();
    let (mut spread, mut lowest) = (0.0f64, f64::INFINITY);
    for tri in members {
        let n = DVec3::new(tri.normal_area[0] as f64, tri.normal_area[1] as f64, tri.normal_area[2] as f64);
        spread = spread.max((n - a64).length());
        for v in [tri.v0, tri.v1, tri.v2] {
            lowest = lowest.min(a64.dot(DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64)));
        }
    }
    // The axis in f32 is not quite unit: |a| ≠ 1 moves a·p by up to |a − â| |p|, which the
    // shader's margin (1e-4) covers for scenes within a few hundred units.
    ([a.x, a.y, a.z, next_up(spread as f32, spread)], next_down(lowest as f32, lowest))
}

/// The f64 box `lo..hi` in f32, rounded outward so that it holds what the f64 one held (`w` 0).
fn outward_box(lo: DVec3, hi: DVec3) -> ([f32; 4], [f32; 4]) {
    let down = |x: f64| next_down(x as f32, x);
    let up = |x: f64| next_up(x as f32, x);
    ([down(lo.x), down(lo.y), down(lo.z), 0.0], [up(hi.x), up(hi.y), up(hi.z), 0.0])
}

/// An f32 not above `exact`, from its rounding `x` (one ulp down where it rounded up).
fn next_down(x: f32, exact: f64) -> f32 {
    if (x as f64) <= exact {
        x
    } else {
        x - (x.abs() * f32::EPSILON).max(f32::MIN_POSITIVE)
    }
}

/// An f32 not below `exact`, from its rounding `x`.
fn next_up(x: f32, exact: f64) -> f32 {
    -next_down(-x, -exact)
}

/// A triangle centred at `centre` in the plane of unit `normal`, counter-clockwise seen from
/// the side it faces, whose second moments are `covariance` projected onto that plane: an
/// equilateral triangle stretched along the principal axes, so that the representative
/// spreads over the cluster's footprint as its triangles do. Its area is at least `area` (a
/// thin or compact cluster gets the vector area's).
fn representative(centre: DVec3, normal: DVec3, covariance: &glam::DMat3, area: f64) -> [Vec3; 3] {
    let u = normal.any_orthonormal_vector();
    let v = normal.cross(u);
    let (cuu, cuv, cvv) = (u.dot(*covariance * u), u.dot(*covariance * v), v.dot(*covariance * v));
    // Eigenvalues l1 ≥ l2 of the in-plane covariance and the angle of the first axis.
    let mean = 0.5 * (cuu + cvv);
    let half_gap = (0.25 * (cuu - cvv) * (cuu - cvv) + cuv * cuv).sqrt();
    let (mut l1, mut l2) = ((mean + half_gap).max(0.0), (mean - half_gap).max(0.0));
    let angle = 0.5 * (2.0 * cuv).atan2(cuu - cvv);
    let e1 = angle.cos() * u + angle.sin() * v;
    let e2 = normal.cross(e1);
    // The stretched equilateral triangle has covariance diag(l1, l2) and area 6√3 √(l1 l2).
    let floor = area / (6.0 * 3f64.sqrt());
    if l1 * l2 < floor * floor {
        if l1 > floor {
            l2 = floor * floor / l1;
        } else {
            (l1, l2) = (floor, floor);
        }
    }
    let (a1, a2) = ((8.0 * l1).sqrt(), (8.0 * l2).sqrt());
    let corner = |t: f64| centre + a1 * t.cos() * e1 + a2 * t.sin() * e2;
    let third = std::f64::consts::TAU / 3.0;
    // (e1, e2, n) is right-handed, so increasing angles wind counter-clockwise about n.
    [corner(0.0), corner(third), corner(2.0 * third)].map(|p| p.as_vec3())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle(a: Vec3, b: Vec3, c: Vec3) -> GpuReflector {
        let cross = (b - a).cross(c - a);
        let (n, area) = (cross.normalize(), 0.5 * cross.length());
        GpuReflector {
            v0: [a.x, a.y, a.z, 0.0],
            v1: [b.x, b.y, b.z, area],
            v2: [c.x, c.y, c.z, 0.0],
            normal_area: [n.x, n.y, n.z, area],
        }
    }

    fn grid(k: usize) -> Vec<GpuReflector> {
        let mut out = Vec::new();
        for i in 0..k {
            for j in 0..k {
                let o = Vec3::new(i as f32, 0.0, j as f32) * 0.1;
                let (x, z) = (Vec3::X * 0.1, Vec3::Z * 0.1);
                out.push(triangle(o, o + z, o + x));
                out.push(triangle(o + x, o + z, o + x + z));
            }
        }
        out
    }

    /// The triangles under entry `e`.
    fn leaves(h: &Hierarchy, n: u32, e: u32, out: &mut Vec<u32>) {
        if e < n {
            out.push(e);
        } else {
            let c = h.clusters[(e - n) as usize];
            leaves(h, n, c.children[0], out);
            leaves(h, n, c.children[1], out);
        }
    }

    #[test]
    fn every_triangle_is_one_leaf_and_levels_are_contiguous() {
        for count in [2usize, 3, 7, 64, 1000] {
            let tris: Vec<_> = grid(32).into_iter().take(count).collect();
            let n = tris.len() as u32;
            let h = Hierarchy::build(&tris);
            assert_eq!(h.clusters.len(), count - 1);
            let mut all = Vec::new();
            leaves(&h, n, h.root(n), &mut all);
            all.sort();
            assert_eq!(all, (0..n).collect::<Vec<_>>());
            // Children after parents, one level deeper; levels tile 0..N-1 in order.
            for (k, c) in h.clusters.iter().enumerate() {
                for &e in &c.children[..2] {
                    if e >= n {
                        assert!((e - n) as usize > k);
                        assert_eq!(h.clusters[(e - n) as usize].children[2], c.children[2] + 1);
                    }
                }
            }
            let mut expect = 0;
            for (d, &(first, last)) in h.levels.iter().enumerate() {
                assert_eq!(first, expect);
                assert!(h.clusters[first as usize..last as usize].iter().all(|c| c.children[2] == d as u32));
                expect = last;
            }
            assert_eq!(expect as usize, count - 1);
            assert!(h.levels.len() <= (count as f64).log2().ceil() as usize, "balanced");
        }
    }

    #[test]
    fn boxes_hold_their_triangles_and_representatives() {
        let tris = grid(8);
        let n = tris.len() as u32;
        let h = Hierarchy::build(&tris);
        for (k, c) in h.clusters.iter().enumerate() {
            let mut members = Vec::new();
            leaves(&h, n, n + k as u32, &mut members);
            let inside = |p: [f32; 4]| (0..3).all(|i| c.lo[i] <= p[i] && p[i] <= c.hi[i]);
            for &t in &members {
                let tri = tris[t as usize];
                assert!(inside(tri.v0) && inside(tri.v1) && inside(tri.v2));
            }
            let r = h.representatives[k];
            assert!(inside(r.v0) && inside(r.v1) && inside(r.v2));
            let area: f32 = members.iter().map(|&t| tris[t as usize].normal_area[3]).sum();
            assert!((c.lo[3] - area).abs() <= 1e-5 * area);
            // Coplanar triangles facing +y: the representative faces +y with their whole area.
            assert!((r.normal_area[1] - 1.0).abs() < 1e-5, "{:?}", r.normal_area);
            let own = 0.5
                * (Vec3::from_slice(&r.v1[..3]) - Vec3::from_slice(&r.v0[..3]))
                    .cross(Vec3::from_slice(&r.v2[..3]) - Vec3::from_slice(&r.v0[..3]))
                    .length();
            assert!(own >= area * (1.0 - 1e-4), "covers at least the vector area");
            assert!(r.normal_area[3].abs() < 1e-9, "coplanar: no spread in depth");
            assert!((r.v2[3] - area).abs() <= 1e-4 * area, "coplanar: the vector area is the area");
            assert!((r.v0[3] - area).abs() <= 1e-4 * area && (r.v1[3] - 1.0).abs() < 1e-5, "{:?}", r);
            let cross = (Vec3::from_slice(&r.v1[..3]) - Vec3::from_slice(&r.v0[..3]))
                .cross(Vec3::from_slice(&r.v2[..3]) - Vec3::from_slice(&r.v0[..3]));
            assert!(cross.dot(Vec3::Y) > 0.0, "counter-clockwise about its normal");
        }
    }

    /// A floor and a wall meeting at a corner, and a fan bent about it.
    fn corner_scene() -> Vec<GpuReflector> {
        let mut tris = grid(6);
        let turn = glam::Mat3::from_rotation_z(std::f32::consts::FRAC_PI_2);
        tris.extend(grid(6).iter().map(|t| {
            let v = |p: [f32; 4]| turn * Vec3::from_slice(&p[..3]);
            triangle(v(t.v0), v(t.v1), v(t.v2))
        }));
        for i in 0..12 {
            let a = i as f32 * 0.2;
            let o = Vec3::new(0.3, 0.2, 0.3);
            tris.push(triangle(
                o,
                o + Vec3::new(a.cos(), 0.5, a.sin()) * 0.2,
                o + Vec3::new((a + 0.2).cos(), 0.5, (a + 0.2).sin()) * 0.2,
            ));
        }
        tris
    }

    #[test]
    fn every_triangle_faces_within_its_clusters_cone_and_above_its_plane() {
        for (tris, coplanar) in [(grid(8), true), (corner_scene(), false)] {
            let n = tris.len() as u32;
            let h = Hierarchy::build(&tris);
            for (k, c) in h.clusters.iter().enumerate() {
                let mut members = Vec::new();
                leaves(&h, n, n + k as u32, &mut members);
                let a = Vec3::from_slice(&c.facing[..3]);
                for &t in &members {
                    let tri = tris[t as usize];
                    let nt = Vec3::from_slice(&tri.normal_area[..3]);
                    assert!(
                        (nt - a).length() <= c.facing[3],
                        "cluster {k}: {nt} strays from {a} by more than {}",
                        c.facing[3]
                    );
                    for v in [tri.v0, tri.v1, tri.v2] {
                        let height = a.as_dvec3().dot(Vec3::from_slice(&v[..3]).as_dvec3());
                        assert!(height >= c.hi[3] as f64, "cluster {k}: a vertex below its plane");
                    }
                }
                if coplanar {
                    assert!(
                        c.facing[3] < 1e-6 && c.hi[3].abs() < 1e-6,
                        "the floor's plane: {:?} {}",
                        c.facing,
                        c.hi[3]
                    );
                }
            }
        }
    }

    /// What the cut drops with the cone (`wgsl/cull.wgsl` `cull_entry_reach`) is dropped by
    /// every triangle's own test: a point behind the cone's plane, by the slack, is behind
    /// every member.
    #[test]
    fn a_point_behind_the_cone_is_behind_every_member() {
        let tris = corner_scene();
        let n = tris.len() as u32;
        let h = Hierarchy::build(&tris);
        let mut dropped = 0;
        for (k, c) in h.clusters.iter().enumerate() {
            let mut members = Vec::new();
            leaves(&h, n, n + k as u32, &mut members);
            let a = Vec3::from_slice(&c.facing[..3]);
            let centre = 0.5 * (Vec3::from_slice(&c.lo[..3]) + Vec3::from_slice(&c.hi[..3]));
            let radius = 0.5 * (Vec3::from_slice(&c.hi[..3]) - Vec3::from_slice(&c.lo[..3])).length();
            for i in 0..400 {
                let f = |m: u32| ((i * m) % 97) as f32 / 48.0 - 1.0;
                let p = Vec3::new(f(13), f(29) * 0.3, f(41));
                if a.dot(p) - c.hi[3] + c.facing[3] * ((p - centre).length() + radius) > 0.0 {
                    continue;
                }
                dropped += 1;
                for &t in &members {
                    let tri = tris[t as usize];
                    let side = Vec3::from_slice(&tri.normal_area[..3]).dot(p - Vec3::from_slice(&tri.v0[..3]));
                    assert!(side <= 1e-6, "cluster {k}: {p} is in front of triangle {t} ({side})");
                }
            }
        }
        assert!(dropped > 1000, "the test drops something: {dropped}");
    }

    #[test]
    fn back_to_back_triangles_get_a_vanishing_representative() {
        let (a, b, c) = (Vec3::ZERO, Vec3::X, Vec3::Z);
        let h = Hierarchy::build(&[triangle(a, b, c), triangle(a, c, b)]);
        let r = h.representatives[0];
        assert!(r.v2[3] <= 1e-3 * h.clusters[0].lo[3], "no vector area");
        assert!((r.v1[3] - 1.0).abs() < 1e-5, "all of it faces along the normal, both ways");
        assert!(r.normal_area.iter().all(|x| x.is_finite()));
    }

    #[test]
    fn the_same_triangles_give_the_same_hierarchy() {
        let tris = grid(16);
        assert_eq!(Hierarchy::build(&tris), Hierarchy::build(&tris));
        assert_eq!(Hierarchy::build(&tris[..1]).clusters.len(), 0);
        assert_eq!(Hierarchy::build(&tris[..1]).root(1), 0);
    }
}
