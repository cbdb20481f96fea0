//! Emitting meshes as area lights: an emissive quad alone lights a diffuse floor with the
//! exact form factor (checked against an independent quadrature of the form factor), and a
//! tiny emitter agrees with the point light of the same intensity.

mod common;
use glam::{DVec3, Vec3};
use sgltc::render::{Mode, Output, Settings};
use sgltc::scene::{Camera, Material, PointLight, Scene};

const ALBEDO: f32 = 0.5;

fn material(name: &str, albedo: f32, emission: f32) -> Material {
    Material {
        name: name.into(),
        albedo: Vec3::splat(albedo),
        f0: Vec3::ZERO,
        roughness: 1.0,
        emission: Vec3::splat(emission),
        maps: None,
        anisotropy: None,
    }
}

/// A 4×4 diffuse floor at y = 0, a square emitter of side `side` centred at height `height`
/// facing down (or a point light there instead), a small reflector under the floor facing
/// away, and a camera looking straight down.
fn scene(side: f32, height: f32, emission: f32, point: Option<f32>) -> Scene {
    let v = Vec3::new;
    let h = 0.5 * side;
    let floor =
        common::quad("floor", 0, [v(-2.0, 0.0, 2.0), v(2.0, 0.0, 2.0), v(2.0, 0.0, -2.0), v(-2.0, 0.0, -2.0)], false);
    // Facing down: counter-clockwise seen from below.
    let light =
        common::quad("light", 1, [v(-h, height, -h), v(h, height, -h), v(h, height, h), v(-h, height, h)], false);
    let under = common::quad(
        "reflector",
        2,
        [v(-0.1, -0.5, -0.1), v(0.1, -0.5, -0.1), v(0.1, -0.5, 0.1), v(-0.1, -0.5, 0.1)],
        true,
    );
    let mut meshes = vec![floor, under];
    if point.is_none() {
        meshes.push(light);
    }
    Scene {
        meshes,
        materials: vec![
            material("floor", ALBEDO, 0.0),
            material("light", 0.0, emission),
            material("reflector", 0.5, 0.0),
        ],
        camera: Camera { eye: v(0.0, 3.0, 0.0), target: Vec3::ZERO, up: Vec3::Z, fov_y: 50.0 },
        lights: point
            .map(|i| vec![PointLight { position: v(0.0, height, 0.0), color: Vec3::ONE, intensity: i }])
            .unwrap_or_default(),
        reflector_edge: 1.0,
        contact_levels: 0,
    }
}

/// The form factor from a point `x` on the floor (normal +y) to the square, by the midpoint
/// rule on an n × n grid of the square: (1/π) ∫ cos θ_x cos θ_e / r² dA.
fn form_factor(x: DVec3, side: f64, height: f64, n: usize) -> f64 {
    let cell = side / n as f64;
    let mut sum = 0.0;
    for i in 0..n {
        for j in 0..n {
            let p = DVec3::new(-0.5 * side + (i as f64 + 0.5) * cell, height, -0.5 * side + (j as f64 + 0.5) * cell);
            let d = p - x;
            let r2 = d.length_squared();
            let cos_x = d.y / r2.sqrt();
            let cos_e = d.y / r2.sqrt();
            sum += cos_x * cos_e / r2 * cell * cell;
        }
    }
    sum / std::f64::consts::PI
}

fn direct(gpu: &sgltc::gpu::Gpu, s: Scene, w: u32, h: u32) -> (sgltc::render::Renderer, Vec<[f32; 3]>) {
    let mut r = common::renderer(gpu, s, w, h);
    r.render(&Settings { mode: Mode::Taylor, output: Output::Direct, ..Default::default() }).unwrap();
    let img = r.read_hdr().unwrap().rgb;
    (r, img)
}

#[test]
fn an_emitter_lights_a_diffuse_floor_with_the_exact_form_factor() {
    let gpu = common::gpu();
    let (side, height, le) = (0.8f32, 1.0f32, 3.0f32);
    let (w, h) = (48, 48);
    let (r, img) = direct(&gpu, scene(side, height, le, None), w, h);
    let k = (r.gpu_units_scene().extent() / r.scene().extent()) as f64;
    let mut checked = 0;
    for (px, py) in [(10, 30), (40, 8), (5, 5), (2, 40), (30, 44), (44, 30), (8, 16)] {
        let Some(g) = r.read_gbuffer_pixel(px, py).unwrap() else { continue };
        let x = g.position;
        if g.material != 0 {
            continue;
        }
        let x = x.as_dvec3() / k; // back to the scene's units
        let expected = ALBEDO as f64 * le as f64 * form_factor(x, side as f64, height as f64, 400);
        let got = img[(py * w + px) as usize];
        for c in got {
            let rel = (c as f64 - expected).abs() / expected;
            assert!(rel <= 1e-3, "pixel ({px}, {py}) at {x}: {c} vs {expected} (relative {rel:.2e})");
        }
        checked += 1;
    }
    assert!(checked >= 6, "the floor fills the view ({checked} pixels)");
}

#[test]
fn a_tiny_emitter_agrees_with_a_point_light() {
    let gpu = common::gpu();
    // A square of side s and radiance L sends I = L s² cos θ: along its normal, a point light
    // of intensity L s².
    let (side, height, le) = (0.01f32, 1.0f32, 20000.0f32);
    let (w, h) = (48, 48);
    let (r, area) = direct(&gpu, scene(side, height, le, None), w, h);
    let (_, point) = direct(&gpu, scene(side, height, le, Some(le * side * side)), w, h);
    let k = r.gpu_units_scene().extent() / r.scene().extent();
    // Over the middle of the floor: the emitter is the point light times cos θ_e (Lambertian).
    let (mut worst, mut checked) = (0.0f64, 0);
    for y in (8..40).step_by(3) {
        for x in (8..40).step_by(3) {
            let Some(g) = r.read_gbuffer_pixel(x, y).unwrap().filter(|g| g.material == 0) else { continue };
            let at = g.position;
            let d = Vec3::new(0.0, height, 0.0) - at / k;
            let cos_e = (height / d.length()) as f64;
            let (a, p) = (area[(y * w + x) as usize][0] as f64, point[(y * w + x) as usize][0] as f64);
            let rel = (a - p * cos_e).abs() / (p * cos_e);
            worst = worst.max(rel);
            checked += 1;
        }
    }
    eprintln!("tiny emitter vs point light × cos θ_e over {checked} pixels: worst relative difference {worst:.2e}");
    assert!(checked > 50 && worst <= 2e-3, "{checked} pixels, worst {worst}");
}
