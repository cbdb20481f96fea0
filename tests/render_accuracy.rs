//! The methods against each other on the default scene (indirect light, linear):
//! `taylor` against `exact` isolates the SG-integral error (the same refined chain); `ltc`
//! is the paper's chain, its receiver and its integrals; the Monte Carlo reference measures
//! everything else too.

mod common;
use sgltc::render::{Mode, Output};
use sgltc::scene::default_scene;

#[test]
fn taylor_and_ltc_against_exact_and_reference() {
    let gpu = common::gpu();
    let (w, h) = (32, 24);
    let mut r = common::renderer(&gpu, default_scene::load().unwrap(), w, h);
    let exact = common::hdr(&mut r, Mode::Exact, Output::Indirect, 1);
    let taylor = common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1);
    let ltc = common::hdr(&mut r, Mode::Ltc, Output::Indirect, 1);
    let reference = common::hdr(&mut r, Mode::Reference, Output::Indirect, 4096);
    let (te, le) = (common::relative_rmse(&taylor, &exact), common::relative_rmse(&ltc, &exact));
    let (tr, lr) = (common::relative_rmse(&taylor, &reference), common::relative_rmse(&ltc, &reference));
    let er = common::relative_rmse(&exact, &reference);
    eprintln!(
        "relative RMSE vs exact: taylor {te:.5}, ltc {le:.5}; vs reference: taylor {tr:.4}, ltc {lr:.4}, exact {er:.4}"
    );
    assert!(te <= 0.01, "taylor vs exact {te}");
    // The paper's chain against the refined one: 0.18 (its receiver loses the GGX tails).
    assert!(le <= 0.3, "ltc vs exact {le}");
    assert!(te <= 0.5 * le, "taylor ({te}) must be at most half the paper's error ({le})");
    assert!(tr <= 0.5 && lr <= 0.5, "against the reference: taylor {tr}, ltc {lr}");
}

/// The brushed floor (docs/method.md §5.7): the chain with its ASG lobes against the reference
/// with the true anisotropic GGX, and against what ignoring the anisotropy would give (the
/// default scene's isotropic floor, same geometry and lights).
#[test]
fn the_anisotropic_chain_follows_the_anisotropic_reference() {
    let gpu = common::gpu();
    let (w, h) = (32, 24);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/default_scene/brushed.json");
    let mut r = common::renderer(&gpu, sgltc::scene::file::load(&path).unwrap(), w, h);
    let best = common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1);
    let reference = common::hdr(&mut r, Mode::Reference, Output::Indirect, 4096);
    let mut iso = common::renderer(&gpu, default_scene::load().unwrap(), w, h);
    let isotropic = common::hdr(&mut iso, Mode::Taylor, Output::Indirect, 1);
    let (e, e_iso) = (common::relative_rmse(&best, &reference), common::relative_rmse(&isotropic, &reference));
    eprintln!("brushed floor, relative RMSE vs its reference: best {e:.4}; the isotropic floor's {e_iso:.4}");
    // Measured at 32×24: 0.249 against 0.317 (at 64×48, 0.502 against 0.583; 0.444 against
    // 0.483 before the coupled diffuse term and the refined receiver, which isotropic floors
    // take and anisotropic ones do not). Both carry the same reference's noise; the
    // difference is the structured error of ignoring the anisotropy. (32×24 rather than 64×48:
    // a quarter of the CI time, and the comparison is per pixel.)
    assert!(e <= 0.35, "best against the anisotropic reference: {e}");
    assert!(
        e <= 0.95 * e_iso,
        "the ASG chain ({e}) must follow the anisotropic reference better than ignoring it ({e_iso})"
    );
}
