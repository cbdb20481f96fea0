//! The methods against each other on the default scene (indirect light, linear):
//! `taylor` against `exact` isolates the SG-integral error, the Monte Carlo reference
//! everything else too.

mod common;
use sgltc::render::{Mode, Output};
use sgltc::scene::default_scene;

#[test]
fn taylor_and_ltc_against_exact_and_reference() {
    let gpu = common::gpu();
    let (w, h) = (64, 48);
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
    assert!(le <= 0.15, "ltc vs exact {le}");
    assert!(te <= 0.5 * le, "taylor ({te}) must be at most half the paper's error ({le})");
    assert!(tr <= 0.5 && lr <= 0.5, "against the reference: taylor {tr}, ltc {lr}");
}
