//! Per-tile culling (`Settings::cull`): a switch that can be turned off, whose error against
//! the unculled render is small, that drops most far triangles of a large scene, and whose
//! frames are reproducible (each tile's list is built by one invocation, in triangle order).

mod common;
use sgltc::render::{Mode, Output, Settings};
use sgltc::scene::synthetic;

#[test]
fn culling_is_accurate_selective_and_reproducible() {
    let gpu = common::gpu();
    let (w, h) = (48, 48);
    let mut r = common::renderer(&gpu, synthetic::panel_field(2048, 7), w, h);
    let full = common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1);
    let culled_settings = Settings { cull: Some(1e-4), ..common::settings(Mode::Taylor, Output::Indirect) };
    r.render_converged(&culled_settings, 1).unwrap();
    let culled = r.read_hdr().unwrap().rgb;
    let kept: f64 = r.read_tile_counts().unwrap().iter().map(|&(c, px)| c as f64 * px as f64).sum();
    let fraction = kept / (w * h * r.reflector_count()) as f64;
    let error = common::relative_rmse(&culled, &full);
    eprintln!(
        "culling ε = 1e-4: keeps {:.1}% of pixel-triangle evaluations, relative RMSE {error:.2e}",
        100.0 * fraction
    );
    assert!(error <= 0.01, "culling error {error}");
    assert!(fraction < 0.5, "culling should drop most far panels, kept {fraction}");
    r.invalidate_culling();
    r.render_converged(&culled_settings, 1).unwrap();
    assert_eq!(r.read_hdr().unwrap().rgb, culled, "culled frames are reproducible");
    let again = common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1);
    assert_eq!(again, full, "turning culling off restores the unculled image");
}
