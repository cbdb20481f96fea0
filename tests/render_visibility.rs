//! Visibility between reflector and receiver (`--visibility on`,
//! `wgsl/occlusion.wgsl`): a low screen standing between a diffuse wall (the reflector) and a
//! diffuse floor tile hides the wall's lower part from the tile, and the reference with
//! visibility must carry what a quadrature with exact visibility says, without it what the same
//! quadrature says when nothing hides; the SG chain with visibility (its light times the
//! traced share of it that nothing hides, `wgsl/visibility_ratio.wgsl`) must keep the share
//! the quadrature keeps; with nothing in between, visibility changes nothing.

mod common;
use glam::{DVec3, Vec3};
use sgltc::render::{Mode, Output, Renderer, Settings};
use sgltc::scene::Scene;
use std::f64::consts::PI;

const W: u32 = 48;
const H: u32 = 36;
/// The screen's height; it stands this far in front of the wall.
const SCREEN_TOP: f64 = 0.5;
const SCREEN_Z: f64 = 0.1;

/// The wall-and-tile scene with a diffuse wall, and with the screen when asked.
fn scene(screen: bool) -> Scene {
    let mut s = common::wall_and_tile(0.2, false);
    s.materials[0].f0 = Vec3::ZERO;
    if screen {
        let (t, z) = (SCREEN_TOP as f32, SCREEN_Z as f32);
        let v = Vec3::new;
        s.meshes.push(common::quad("screen", 1, [v(-1.5, 0.0, z), v(1.5, 0.0, z), v(1.5, t, z), v(-1.5, t, z)], false));
    }
    s
}

fn reference(r: &mut Renderer, visibility: bool, mis: bool, spp: u32) -> Vec<[f32; 3]> {
    // The same samples per pass either way, so that both draw the same random numbers.
    let settings = Settings {
        visibility,
        reference_mis: mis,
        reference_samples_per_frame: sgltc::render::frame::REF_RAY_SAMPLES_PER_PASS,
        ..common::settings(Mode::Reference, Output::Indirect)
    };
    r.render_converged(&settings, spp).unwrap();
    r.read_hdr().unwrap().rgb
}

/// Where the ray through the centre of pixel (px, py) meets the floor (y = 0).
fn floor_point(s: &Scene, px: u32, py: u32) -> DVec3 {
    let c = s.camera;
    let (eye, target) = (c.eye.as_dvec3(), c.target.as_dvec3());
    let f = (target - eye).normalize();
    let right = f.cross(c.up.as_dvec3()).normalize();
    let up = right.cross(f);
    let t = ((c.fov_y as f64).to_radians() * 0.5).tan();
    let nx = (px as f64 + 0.5) / W as f64 * 2.0 - 1.0;
    let ny = 1.0 - (py as f64 + 0.5) / H as f64 * 2.0;
    let d = f + right * (nx * t * W as f64 / H as f64) + up * (ny * t);
    eye + d * (-eye.y / d.y)
}

/// The tile's indirect radiance at x, by the midpoint rule over the wall (Lambert wall lit by
/// the point light, Lambert tile), with the screen's shadow from the light and, when
/// `visibility`, its occlusion between wall and tile. Per channel of the wall's albedo.
fn quadrature(s: &Scene, x: DVec3, visibility: bool) -> DVec3 {
    let light = &s.lights[0];
    let lp = light.position.as_dvec3();
    let (wall, tile) = (s.materials[0].albedo.as_dvec3(), s.materials[1].albedo.as_dvec3());
    // Whether the segment from a to b (a in front of the screen, b behind it) passes below its top.
    let below = |a: DVec3, b: DVec3| {
        let t = (a.z - SCREEN_Z) / (a.z - b.z);
        let p = a + (b - a) * t;
        p.y < SCREEN_TOP && p.x.abs() < 1.5
    };
    let n = 400usize;
    let (dx, dy) = (2.0 / n as f64, 2.0 / n as f64);
    let mut e = 0.0;
    for i in 0..n {
        for j in 0..n {
            let y = DVec3::new(-1.0 + (i as f64 + 0.5) * dx, (j as f64 + 0.5) * dy, 0.0);
            if below(lp, y) {
                continue;
            }
            let l = lp - y;
            let irradiance = light.intensity as f64 * (l.z / l.length()) / l.length_squared();
            if visibility && below(x, y) {
                continue;
            }
            let d = y - x;
            let d2 = d.length_squared();
            let cos_x = d.y / d2.sqrt();
            let cos_y = -d.z / d2.sqrt();
            if cos_x > 0.0 && cos_y > 0.0 {
                e += irradiance / PI * cos_x * cos_y / d2 * dx * dy;
            }
        }
    }
    wall * tile * (e / PI)
}

#[test]
fn a_screen_between_wall_and_tile_hides_what_the_quadrature_says() {
    let gpu = common::gpu();
    let s = scene(true);
    let mut r = common::renderer(&gpu, s.clone(), W, H);
    // With visibility both strategies (the BRDF one finds the wall through the hierarchy);
    // without, the reflector strategy alone (the BRDF one would test every wall piece).
    let on = reference(&mut r, true, true, 2048);
    let off = reference(&mut r, false, false, 2048);
    // Three pixels along the image's vertical centre line: the tile's near, middle and far parts.
    for py in [H / 2 - 4, H / 2, H / 2 + 4] {
        let px = W / 2;
        let x = floor_point(&s, px, py);
        assert!(x.z > 0.25 && x.z < 0.75 && x.x.abs() < 0.25, "pixel ({px}, {py}) sees the tile at {x}");
        let (want_on, want_off) = (quadrature(&s, x, true), quadrature(&s, x, false));
        let i = (py * W + px) as usize;
        let (got_on, got_off) = (DVec3::from(on[i].map(f64::from)), DVec3::from(off[i].map(f64::from)));
        eprintln!("pixel {py}: x {x:.3}, on {got_on:.4} vs {want_on:.4}, off {got_off:.4} vs {want_off:.4}");
        assert!(want_on.x < 0.9 * want_off.x, "the screen should hide a good part of the wall");
        for (got, want, what) in [(got_on, want_on, "on"), (got_off, want_off, "off")] {
            let ratio = got.x / want.x;
            assert!((ratio - 1.0).abs() < 0.05, "visibility {what}, pixel row {py}: {got} vs quadrature {want}");
        }
    }
}

#[test]
fn with_nothing_in_between_visibility_changes_nothing() {
    let gpu = common::gpu();
    let mut r = common::renderer(&gpu, scene(false), W, H);
    for mis in [false, true] {
        let on = reference(&mut r, true, mis, 256);
        let off = reference(&mut r, false, mis, 256);
        let e = common::relative_rmse(&on, &off);
        assert!(e < 1e-4, "mis {mis}: visibility on and off differ by {e} where nothing stands between");
        assert!(on.iter().any(|p| p[0] > 0.0), "the tile receives light");
    }
}

/// The SG chain (`exact`) with its visibility ratio at `spp` samples a pixel, or without.
fn chain(r: &mut Renderer, visibility: bool, spp: u32) -> Vec<[f32; 3]> {
    let settings = Settings {
        visibility,
        reference_samples_per_frame: sgltc::render::frame::REF_RAY_SAMPLES_PER_PASS,
        ..common::settings(Mode::Exact, Output::Indirect)
    };
    r.render_converged(&settings, spp).unwrap();
    r.read_hdr().unwrap().rgb
}

#[test]
fn the_chain_with_visibility_loses_the_share_of_light_the_screen_hides() {
    let gpu = common::gpu();
    let s = scene(true);
    let mut r = common::renderer(&gpu, s.clone(), W, H);
    // From 1024 samples a pixel the ratio is the pixel's own (visibility_ratio.wgsl); at 512,
    // a 3x3 window. Its noise at one pixel is a few percent, so each point is a 5x5 block:
    // the light it keeps against the light the quadrature keeps at its pixels. (The traced
    // share runs 0.7-1.6% above the quadrature's here; without it the chain would keep 1.)
    let on = chain(&mut r, true, 512);
    let off = chain(&mut r, false, 1);
    for py in [H / 2 - 4, H / 2, H / 2 + 4] {
        let px = W / 2;
        let (mut kept, mut sent, mut q_on, mut q_off) = (0.0, 0.0, 0.0, 0.0);
        for (bx, by) in (px - 2..=px + 2).flat_map(|x| (py - 2..=py + 2).map(move |y| (x, y))) {
            let x = floor_point(&s, bx, by);
            assert!(x.z > 0.25 && x.z < 0.75 && x.x.abs() < 0.25, "pixel ({bx}, {by}) sees the tile at {x}");
            let i = (by * W + bx) as usize;
            (kept, sent) = (kept + on[i][0] as f64, sent + off[i][0] as f64);
            (q_on, q_off) = (q_on + quadrature(&s, x, true).x, q_off + quadrature(&s, x, false).x);
        }
        let (got, want) = (kept / sent, q_on / q_off);
        eprintln!("pixels about row {py}: the chain keeps {got:.4} of its light, the quadrature {want:.4}");
        assert!(want < 0.9, "the screen should hide a good part of the wall");
        assert!((got - want).abs() < 0.03, "about row {py}: the chain keeps {got} of its light, the quadrature {want}");
    }
}

#[test]
fn with_nothing_in_between_the_chain_keeps_its_light() {
    let gpu = common::gpu();
    let mut r = common::renderer(&gpu, scene(false), W, H);
    let on = chain(&mut r, true, 64);
    let off = chain(&mut r, false, 1);
    let e = common::relative_rmse(&on, &off);
    assert!(e < 1e-3, "the chain with and without visibility differ by {e} where nothing stands between");
    assert!(off.iter().any(|p| p[0] > 0.0), "the tile receives light");
}
