//! Physical sanity of the renderer, every mode, in linear radiance.

mod common;
use sgltc::render::{Mode, Output};
use sgltc::scene::default_scene;

const W: u32 = 48;
const H: u32 = 36;
const SPP: u32 = 64;

#[test]
fn black_reflectors_add_nothing_and_doubling_the_light_doubles_radiance() {
    let gpu = common::gpu();
    let scene = default_scene::load().unwrap();
    let mut r = common::renderer(&gpu, scene.clone(), W, H);
    let before: Vec<_> = Mode::ALL.iter().map(|&m| common::hdr(&mut r, m, Output::Full, SPP)).collect();
    let mut lights = scene.lights.clone();
    for l in &mut lights {
        l.intensity *= 2.0;
    }
    let uploads = r.uploads();
    r.set_lights(lights).unwrap();
    assert_eq!(r.uploads().geometry, uploads.geometry, "a light change must not re-upload geometry");
    assert_eq!(r.uploads().reflectors, uploads.reflectors, "nor the reflector triangles");
    assert_eq!(r.uploads().lights, uploads.lights + 1);
    for (m, old) in Mode::ALL.iter().zip(&before) {
        let new = common::hdr(&mut r, *m, Output::Full, SPP);
        for (p, q) in new.iter().zip(old) {
            for c in 0..3 {
                assert!(
                    (p[c] - 2.0 * q[c]).abs() <= 1e-5 * (1.0 + p[c].abs()),
                    "{}: {} vs 2 × {}",
                    m.name(),
                    p[c],
                    q[c]
                );
            }
        }
    }
    let mut materials = scene.materials.clone();
    for (i, mat) in materials.iter_mut().enumerate() {
        if scene.meshes.iter().any(|m| m.reflector && m.material == i) {
            mat.albedo = glam::Vec3::ZERO;
            mat.f0 = glam::Vec3::ZERO;
        }
    }
    r.set_materials(materials).unwrap();
    for m in Mode::ALL {
        let ind = common::hdr(&mut r, m, Output::Indirect, SPP);
        assert!(ind.iter().all(|p| p.iter().all(|&c| c == 0.0)), "{}: black reflectors still add light", m.name());
    }
}

#[test]
fn farther_receivers_get_less_and_reflectors_facing_away_give_nothing() {
    let gpu = common::gpu();
    for m in Mode::ALL {
        let mut near = common::renderer(&gpu, common::wall_and_tile(0.2, false), W, H);
        let mut far = common::renderer(&gpu, common::wall_and_tile(1.2, false), W, H);
        let a = common::centre(&common::hdr(&mut near, m, Output::Indirect, 1024), W, H);
        let b = common::centre(&common::hdr(&mut far, m, Output::Indirect, 1024), W, H);
        let sum = |p: [f32; 3]| p[0] + p[1] + p[2];
        assert!(sum(a) > 0.0, "{}: the near tile receives light", m.name());
        assert!(sum(b) < 0.7 * sum(a), "{}: far {:?} should be clearly below near {:?}", m.name(), b, a);
        let mut away = common::renderer(&gpu, common::wall_and_tile(0.2, true), W, H);
        let c = common::hdr(&mut away, m, Output::Indirect, 256);
        assert!(c.iter().all(|p| p.iter().all(|&v| v == 0.0)), "{}: a reflector facing away lights the tile", m.name());
    }
}

#[test]
fn contact_levels_refine_the_wall_near_the_tile_and_refuse_too_many() {
    // The tile lies 0.1 from the wall's foot: the wall's pieces along it are halved.
    let gpu = common::gpu();
    let mut r = common::renderer(&gpu, common::wall_and_tile(0.1, false), W, H);
    let count = |r: &sgltc::render::Renderer| sgltc::render::gpu_scene::reflectors(r.scene()).triangles.len();
    let uniform = count(&r);
    r.set_contact_levels(2).unwrap();
    let refined = count(&r);
    assert!(refined > uniform && refined < 16 * uniform, "{uniform} -> {refined}");
    assert_eq!(r.scene().reflector_pieces() as usize, refined, "the budget check counts what is uploaded");
    let err = r.set_contact_levels(99).unwrap_err().to_string();
    assert!(err.contains("contact levels must be at most 8, got 99"), "{err}");
    assert_eq!(r.scene().contact_levels, 2, "a refused change keeps the last subdivision");
    let rgb = common::hdr(&mut r, Mode::Exact, Output::Indirect, 1);
    assert!(rgb.iter().flatten().all(|v| v.is_finite()) && rgb.iter().flatten().any(|&v| v > 0.0));
}
