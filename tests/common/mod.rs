//! Shared helpers of the integration tests: the adapter, renderers, synthetic scenes, and
//! running the `sgltc` binary in a scratch folder.
#![allow(dead_code)]

pub mod gltf_room;

use glam::Vec3;
use sgltc::gpu::Gpu;
use sgltc::render::{Mode, Output, Renderer, RendererOptions, Settings};
use sgltc::scene::{Camera, Material, Mesh, PointLight, Scene};

/// Runs the `sgltc` binary (with a runtime dir, which the Vulkan loader wants) to completion.
pub fn sgltc(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_sgltc"))
        .args(args)
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .output()
        .expect("sgltc runs")
}

/// A fresh, empty folder for one test's files.
pub fn scratch(test: &str, name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("sgltc-{test}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The adapter wgpu finds (lavapipe in CI). No adapter is a failure, with how to get one.
pub fn gpu() -> Gpu {
    Gpu::new_blocking().unwrap_or_else(|e| panic!("{e}"))
}

pub fn renderer(gpu: &Gpu, scene: Scene, w: u32, h: u32) -> Renderer {
    Renderer::new(&gpu.device, &gpu.queue, RendererOptions::new(scene, w, h)).unwrap_or_else(|e| panic!("{e}"))
}

/// `mode` and `output`, uncut: the chain as the f64 mirror computes it, and what the goldens
/// hold (a cut's thresholds would tie them to rounding). The default cut is render_culling's.
pub fn settings(mode: Mode, output: Output) -> Settings {
    Settings { mode, output, exposure: 1.0, reference_samples_per_frame: 16, cull: None, ..Default::default() }
}

/// Renders and returns linear RGB.
pub fn hdr(r: &mut Renderer, mode: Mode, output: Output, spp: u32) -> Vec<[f32; 3]> {
    r.render_converged(&settings(mode, output), spp).unwrap();
    r.read_hdr().unwrap().rgb
}

/// RMSE of `a − b` relative to the RMS of `b`.
pub fn relative_rmse(a: &[[f32; 3]], b: &[[f32; 3]]) -> f64 {
    sgltc::render::output::rmse(a, b).1
}

pub fn quad(name: &str, material: usize, corners: [Vec3; 4], reflector: bool) -> Mesh {
    let n = (corners[1] - corners[0]).cross(corners[2] - corners[0]).normalize();
    Mesh {
        name: name.into(),
        material,
        positions: corners.to_vec(),
        normals: vec![n; 4],
        indices: vec![0, 1, 2, 0, 2, 3],
        reflector,
        uvs: vec![glam::Vec2::ZERO, glam::Vec2::X, glam::Vec2::ONE, glam::Vec2::Y],
        tangents: Vec::new(),
    }
}

/// A glossy wall (reflector, z = 0, facing +z unless `facing_away`) and a diffuse floor tile
/// (receiver) whose near edge is `distance` in front of it; camera and light in front.
pub fn wall_and_tile(distance: f32, facing_away: bool) -> Scene {
    let v = Vec3::new;
    let mut wall = [v(-1.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(1.0, 2.0, 0.0), v(-1.0, 2.0, 0.0)];
    if facing_away {
        wall.reverse();
    }
    let (z0, z1) = (distance, distance + 0.6);
    let tile = [v(-0.3, 0.0, z1), v(0.3, 0.0, z1), v(0.3, 0.0, z0), v(-0.3, 0.0, z0)];
    let centre = v(0.0, 0.0, 0.5 * (z0 + z1));
    Scene {
        meshes: vec![quad("wall", 0, wall, true), quad("tile", 1, tile, false)],
        materials: vec![
            Material {
                name: "reflector_wall".into(),
                albedo: v(0.6, 0.3, 0.2),
                f0: v(0.5, 0.5, 0.5),
                roughness: 0.25,
                emission: Vec3::ZERO,
                maps: None,
                anisotropy: None,
            },
            Material {
                name: "tile".into(),
                albedo: v(0.8, 0.8, 0.8),
                f0: Vec3::ZERO,
                roughness: 1.0,
                emission: Vec3::ZERO,
                maps: None,
                anisotropy: None,
            },
        ],
        camera: Camera { eye: centre + v(0.0, 1.2, 0.9), target: centre, up: Vec3::Y, fov_y: 30.0 },
        lights: vec![PointLight { position: v(0.0, 1.6, 1.6), color: Vec3::ONE, intensity: 6.0 }],
        reflector_edge: 0.25,
        contact_levels: 0,
    }
}

/// The linear value at the image centre.
pub fn centre(rgb: &[[f32; 3]], w: u32, h: u32) -> [f32; 3] {
    rgb[(h / 2 * w + w / 2) as usize]
}
