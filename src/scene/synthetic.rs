//! Synthetic scenes for benchmarks: a field of glossy panels of any size.
//!
//! `n` reflector triangles are `n/2` glossy panels standing on a wide floor at a constant
//! density around the centre, facing it, so the field's radius grows as `√n`; a diffuse box
//! and a glossy sphere at the centre receive their light, seen by a fixed camera. Far panels
//! are dimmer (lit from farther) and smaller (seen from farther): the case where per-tile
//! culling pays, as in any large scene.

use super::{Camera, Material, Mesh, PointLight, Scene};
use crate::accuracy::Rng;
use glam::Vec3;
use std::f32::consts::PI;

/// Panels per square metre (32 panels in the 3 m radius of the smallest field).
const DENSITY: f32 = 32.0 / (PI * 9.0);

/// The panel field with `max(n_triangles / 2, 1)` panels, two reflector triangles each, placed
/// by a generator seeded with `seed` (the same seed gives the same scene).
pub fn panel_field(n_triangles: u32, seed: u64) -> Scene {
    let mut rng = Rng::new(seed);
    let panels = (n_triangles / 2).max(1);
    let radius = (panels as f32 / (PI * DENSITY) + 1.5 * 1.5).sqrt();
    let v = Vec3::new;
    let mut meshes = Vec::new();
    let mut reflector = Mesh {
        name: "panels".into(),
        material: 0,
        positions: Vec::new(),
        normals: Vec::new(),
        indices: Vec::new(),
        reflector: true,
        uvs: Vec::new(),
        tangents: Vec::new(),
    };
    for _ in 0..panels {
        // Uniform by area in the annulus 1.5 m .. radius.
        let r = (rng.range(1.5 * 1.5, (radius * radius) as f64) as f32).sqrt();
        let phi = rng.range(0.0, 2.0 * std::f64::consts::PI) as f32;
        let centre = v(r * phi.cos(), 0.0, r * phi.sin());
        // Facing the centre, turned by up to ±35°.
        let yaw = phi + PI + rng.range(-0.6, 0.6) as f32;
        let n = v(yaw.cos(), 0.0, yaw.sin());
        let side = v(-n.z, 0.0, n.x) * 0.3;
        let (bottom, top) = (rng.range(0.0, 0.3) as f32, 0.8);
        let base = reflector.positions.len() as u32;
        for p in [
            centre - side + v(0.0, bottom, 0.0),
            centre + side + v(0.0, bottom, 0.0),
            centre + side + v(0.0, bottom + top, 0.0),
            centre - side + v(0.0, bottom + top, 0.0),
        ] {
            reflector.positions.push(p);
            reflector.normals.push(n);
        }
        // Wound counter-clockwise seen from the centre side (the normal's side).
        let (a, b, c) = (
            reflector.positions[base as usize],
            reflector.positions[base as usize + 1],
            reflector.positions[base as usize + 2],
        );
        if (b - a).cross(c - a).dot(n) > 0.0 {
            reflector.indices.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
        } else {
            reflector.indices.extend([base, base + 2, base + 1, base, base + 3, base + 2]);
        }
    }
    meshes.push(reflector);
    let f = radius + 1.0;
    let up = Vec3::Y;
    meshes.push(Mesh {
        name: "floor".into(),
        material: 1,
        positions: vec![v(-f, 0.0, f), v(f, 0.0, f), v(f, 0.0, -f), v(-f, 0.0, -f)],
        normals: vec![up; 4],
        indices: vec![0, 1, 2, 0, 2, 3],
        reflector: false,
        uvs: Vec::new(),
        tangents: Vec::new(),
    });
    meshes.push(box_mesh(v(-0.55, 0.0, -0.1), 0.35, 2));
    meshes.push(sphere_mesh(v(0.55, 0.4, 0.15), 0.4, 3));
    Scene {
        meshes,
        materials: vec![
            Material {
                name: "reflector_panel".into(),
                albedo: v(0.35, 0.12, 0.08),
                f0: v(0.6, 0.35, 0.2),
                roughness: 0.2,
                emission: Vec3::ZERO,
                maps: None,
                anisotropy: None,
            },
            Material {
                name: "floor".into(),
                albedo: v(0.6, 0.6, 0.6),
                f0: Vec3::ZERO,
                roughness: 1.0,
                emission: Vec3::ZERO,
                maps: None,
                anisotropy: None,
            },
            Material {
                name: "box".into(),
                albedo: v(0.8, 0.8, 0.8),
                f0: Vec3::ZERO,
                roughness: 1.0,
                emission: Vec3::ZERO,
                maps: None,
                anisotropy: None,
            },
            Material {
                name: "sphere".into(),
                albedo: v(0.2, 0.2, 0.25),
                f0: v(0.5, 0.5, 0.5),
                roughness: 0.15,
                emission: Vec3::ZERO,
                maps: None,
                anisotropy: None,
            },
        ],
        camera: Camera { eye: v(0.0, 3.2, 5.0), target: v(0.0, 0.3, 0.0), up, fov_y: 55.0 },
        lights: vec![PointLight { position: v(0.0, 2.5, 0.0), color: Vec3::ONE, intensity: 12.0 }],
        // Panels stay whole: the triangle count is exactly 2 × panels.
        reflector_edge: 100.0,
        contact_levels: 0,
    }
}

/// An axis-aligned box of half-size `h` standing on the floor at `c`, flat-shaded.
fn box_mesh(c: Vec3, h: f32, material: usize) -> Mesh {
    let mut m = Mesh {
        name: "box".into(),
        material,
        positions: Vec::new(),
        normals: Vec::new(),
        indices: Vec::new(),
        reflector: false,
        uvs: Vec::new(),
        tangents: Vec::new(),
    };
    let centre = c + Vec3::Y * h;
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let mut n = Vec3::ZERO;
            n[axis] = sign;
            let (u, w) = (Vec3::new(n.y, n.z, n.x) * h, Vec3::new(n.z, n.x, n.y) * h);
            let base = m.positions.len() as u32;
            for p in [n * h - u - w, n * h + u - w, n * h + u + w, n * h - u + w] {
                m.positions.push(centre + p);
                m.normals.push(n);
            }
            let (a, b, cc) =
                (m.positions[base as usize], m.positions[base as usize + 1], m.positions[base as usize + 2]);
            if (b - a).cross(cc - a).dot(n) > 0.0 {
                m.indices.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
            } else {
                m.indices.extend([base, base + 2, base + 1, base, base + 3, base + 2]);
            }
        }
    }
    m
}

fn sphere_mesh(c: Vec3, r: f32, material: usize) -> Mesh {
    let (rings, segments) = (12, 20);
    let mut m = Mesh {
        name: "sphere".into(),
        material,
        positions: Vec::new(),
        normals: Vec::new(),
        indices: Vec::new(),
        reflector: false,
        uvs: Vec::new(),
        tangents: Vec::new(),
    };
    for i in 0..=rings {
        for j in 0..=segments {
            let (theta, phi) = (PI * i as f32 / rings as f32, 2.0 * PI * j as f32 / segments as f32);
            let n = Vec3::new(theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin());
            m.positions.push(c + n * r);
            m.normals.push(n);
        }
    }
    let row = segments + 1;
    for i in 0..rings {
        for j in 0..segments {
            let (a, b, cc, d) = (i * row + j, (i + 1) * row + j, (i + 1) * row + j + 1, i * row + j + 1);
            m.indices.extend([a, d, cc, a, cc, b].map(|k| k as u32));
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn has_exactly_the_requested_reflector_triangles() {
        for n in [64, 256, 1024] {
            let s = panel_field(n, 1);
            s.validate("synthetic").unwrap();
            let tris = crate::render::gpu_scene::reflector_triangles(&s);
            assert_eq!(tris.len(), n as usize);
        }
    }
}
