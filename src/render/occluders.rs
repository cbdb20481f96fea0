//! The scene's triangles as the reference's ray casts between a reflector and a receiver see
//! them (`wgsl/occlusion.wgsl`): the reflector pieces the radiance records belong to, each
//! tagged with its index so that a ray cast from a receiver knows which piece it met, and every
//! other triangle as a plain blocker; in one bounding-volume hierarchy ([`crate::scene::bvh`]).

use super::gpu_scene::GpuReflector;
use crate::scene::bvh::Bvh;
use crate::scene::Scene;
use bytemuck::{Pod, Zeroable};
use glam::Vec3;

/// `OccluderNode` of `wgsl/scene_types.wgsl`: a [`crate::scene::bvh::Node`].
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable, PartialEq)]
pub struct GpuOccluderNode {
    /// The box's low corner.
    pub lo: [f32; 3],
    /// First child, or first triangle of a leaf.
    pub first: u32,
    /// The box's high corner.
    pub hi: [f32; 3],
    /// Triangles of a leaf; 0 for an inner node.
    pub count: u32,
}

/// `Occluder` of `wgsl/scene_types.wgsl`: a triangle; `v0.w` is the index of the reflector
/// piece it is, or −1 for a triangle that only blocks.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable, PartialEq)]
pub struct GpuOccluder {
    /// First corner; `w` the reflector index or −1.
    pub v0: [f32; 4],
    /// Second corner.
    pub v1: [f32; 4],
    /// Third corner.
    pub v2: [f32; 4],
}

/// The hierarchy's nodes and its triangles in leaf order.
#[derive(Clone, Debug, Default)]
pub struct Occluders {
    /// Root first; empty for a scene without triangles.
    pub nodes: Vec<GpuOccluderNode>,
    /// The triangles, each leaf's a run.
    pub triangles: Vec<GpuOccluder>,
}

/// The occluders of `scene` whose reflector pieces are `reflectors` (the radiance records'
/// order): the pieces stand for the reflector meshes, whose own triangles they tile.
pub fn occluders(scene: &Scene, reflectors: &[GpuReflector]) -> Occluders {
    let mut tris: Vec<[Vec3; 3]> = Vec::new();
    let mut ids: Vec<f32> = Vec::new();
    for (i, r) in reflectors.iter().enumerate() {
        tris.push([r.v0, r.v1, r.v2].map(|v| Vec3::new(v[0], v[1], v[2])));
        ids.push(i as f32);
    }
    for mesh in scene.meshes.iter().filter(|m| !m.reflector) {
        for t in mesh.indices.chunks_exact(3) {
            let p = |k: usize| mesh.positions.get(t[k] as usize).copied();
            if let (Some(a), Some(b), Some(c)) = (p(0), p(1), p(2)) {
                if (b - a).cross(c - a).length_squared() > 0.0 {
                    tris.push([a, b, c]);
                    ids.push(-1.0);
                }
            }
        }
    }
    let bvh = Bvh::new(&tris);
    let nodes = bvh
        .nodes
        .iter()
        .map(|n| GpuOccluderNode { lo: n.lo.to_array(), first: n.first, hi: n.hi.to_array(), count: n.count })
        .collect();
    let triangles = bvh
        .order
        .iter()
        .map(|&t| {
            let [a, b, c] = tris[t as usize];
            GpuOccluder { v0: [a.x, a.y, a.z, ids[t as usize]], v1: [b.x, b.y, b.z, 0.0], v2: [c.x, c.y, c.z, 0.0] }
        })
        .collect();
    Occluders { nodes, triangles }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_reflector_piece_and_every_other_triangle_is_an_occluder_once() {
        let scene = crate::scene::default_scene::load().expect("the default scene");
        let pieces = super::super::gpu_scene::reflector_triangles(&scene);
        let occ = occluders(&scene, &pieces);
        let others: usize = scene.meshes.iter().filter(|m| !m.reflector).map(|m| m.indices.len() / 3).sum();
        assert_eq!(occ.triangles.len(), pieces.len() + others);
        let mut seen = vec![false; pieces.len()];
        for t in &occ.triangles {
            if t.v0[3] >= 0.0 {
                let i = t.v0[3] as usize;
                assert!(!seen[i], "piece {i} twice");
                seen[i] = true;
                assert_eq!(&t.v0[..3], &pieces[i].v0[..3]);
            }
        }
        assert!(seen.iter().all(|&s| s));
        // Every leaf's triangles lie in its box.
        for n in occ.nodes.iter().filter(|n| n.count > 0) {
            for t in &occ.triangles[n.first as usize..(n.first + n.count) as usize] {
                for v in [t.v0, t.v1, t.v2] {
                    assert!((0..3).all(|k| v[k] >= n.lo[k] && v[k] <= n.hi[k]));
                }
            }
        }
    }
}
