//! The receiver shader against the f64 mirror of its chain (`render::chain`), pixel by
//! pixel, on the default scene and on a synthetic scene of 4096 reflector triangles (which
//! needs 16 chunked receiver passes: lavapipe stops an invocation's loops after 65535
//! iterations in all, so an unchunked sum would silently lose triangles).

mod common;
use sgltc::math::method::Method;
use sgltc::math::sg_table::SgTable;
use sgltc::render::{chain, Mode, Output};
use sgltc::scene::{default_scene, synthetic};

fn check(name: &str, scene: sgltc::scene::Scene, pixels: &[(u32, u32)]) {
    let gpu = common::gpu();
    let table = SgTable::embedded().unwrap();
    let (w, h) = (48, 36);
    let mut r = common::renderer(&gpu, scene, w, h);
    let mut checked = 0;
    for (mode, method) in [(Mode::Ltc, Method::Ltc), (Mode::Taylor, Method::Taylor), (Mode::Exact, Method::Exact)] {
        let img = common::hdr(&gpu, &mut r, mode, Output::Indirect, 1);
        for &(x, y) in pixels {
            let Some((mirror, _)) = chain::pixel(&gpu, &r, x, y, method, &table).unwrap() else { continue };
            let shader = img[(y * w + x) as usize];
            checked += 1;
            for c in 0..3 {
                let (a, b) = (shader[c] as f64, mirror[c]);
                assert!(
                    (a - b).abs() <= 2e-3 * b.abs() + 1e-6,
                    "{name} {}: pixel ({x}, {y}) channel {c}: shader {a} vs mirror {b}",
                    mode.name()
                );
            }
        }
    }
    assert!(checked >= 3 * (pixels.len() - 1), "{name}: most pixels should show a surface");
}

#[test]
fn shader_matches_mirror_on_the_default_scene() {
    check("default", default_scene::load().unwrap(), &[(6, 29), (35, 22), (24, 18), (40, 30), (10, 10)]);
}

#[test]
fn shader_matches_mirror_with_thousands_of_reflectors() {
    check("synthetic-4096", synthetic::panel_field(4096, 7), &[(14, 26), (24, 20), (30, 30)]);
}
