//! The reference's approximation switches (`Approximations`, `wgsl/reference.wgsl`) are the SG
//! chain's: with all of them the reference converges to the `exact` mode's image, with none
//! it stays away from it; and the reference's multiple importance sampling keeps every
//! sample (lavapipe ends long loops early, `frame::reference_samples_per_pass`).

mod common;

use sgltc::render::{Approximations, Mode, Output, Renderer, Settings};
use sgltc::scene::default_scene;

fn indirect(r: &mut Renderer, mode: Mode, approx: Approximations, spp: u32, seed: u32) -> Vec<[f32; 3]> {
    let s = Settings {
        mode,
        output: Output::Indirect,
        reference_samples_per_frame: 64,
        reference_seed: seed,
        reference_approximations: approx,
        reference_mis: true,
        // The chain's approximations, which the reference's switches make; not the cut's.
        cull: None,
        ..Default::default()
    };
    r.render(&Settings { mode: Mode::Ltc, ..s }).unwrap();
    r.render_converged(&s, spp).unwrap();
    r.read_hdr().unwrap().rgb
}

fn mean(v: &[[f32; 3]]) -> f64 {
    v.iter().map(|p| (p[0] + p[1] + p[2]) as f64).sum::<f64>() / v.len() as f64
}

/// With `apart` the chain must also lie well away from the true reference, so that the check
/// tells the switches' chain from the truth.
fn converges_to_the_chain(name: &str, scene: sgltc::scene::Scene, apart: bool) {
    let gpu = common::gpu();
    // 24×18: the statistics are per pixel, so fewer pixels change no margin, only the time.
    // 2048 spp: with each lobe's shadow over its footprint the chain came closer to the true
    // reference (at 512 spp 0.176 from it, against 1.5 × 0.127 of noise that the last check
    // needs; at 1024 spp 0.152 against 1.5 × 0.099).
    let mut r = common::renderer(&gpu, scene, 24, 18);
    let spp = 2048;
    let chain = indirect(&mut r, Mode::Exact, Approximations::NONE, 1, 0);
    let all = indirect(&mut r, Mode::Reference, Approximations::ALL, spp, 1);
    let again = indirect(&mut r, Mode::Reference, Approximations::ALL, spp, 2);
    let truth = indirect(&mut r, Mode::Reference, Approximations::NONE, spp, 1);
    let noise = common::relative_rmse(&all, &again) / std::f64::consts::SQRT_2;
    let (to_chain, truth_to_chain) = (common::relative_rmse(&all, &chain), common::relative_rmse(&truth, &chain));
    let ratio = mean(&all) / mean(&chain);
    eprintln!(
        "{name}: every approximation vs chain {to_chain:.4} (noise {noise:.4}, mean ratio {ratio:.4}); \
         true reference vs chain {truth_to_chain:.4} (mean ratio {:.4})",
        mean(&truth) / mean(&chain)
    );
    assert!((ratio - 1.0).abs() <= 0.02, "{name}: mean {ratio} of the chain's");
    assert!(to_chain <= 1.5 * noise, "{name}: {to_chain} from the chain, noise {noise}");
    if apart {
        assert!(truth_to_chain >= 1.5 * to_chain, "{name}: the true reference is as close ({truth_to_chain})");
    }
}

// The scenes without contact refinement: the switches do not depend on how the reflectors are
// cut, and fewer triangles make the reference's `constant` switch cheaper.
#[test]
fn with_every_approximation_the_reference_converges_to_the_chain() {
    let scene = default_scene::load().unwrap();
    // Since the chain splits large pieces (`refined_split`) it lies within this test's noise of
    // the true reference here (0.077 from it against 0.072 for every approximation, noise
    // 0.063), so only the Cornell box below can tell the two apart.
    converges_to_the_chain("default", sgltc::scene::Scene { contact_levels: 0, ..scene }, false);
}

#[test]
fn with_every_approximation_the_reference_converges_to_the_chain_under_an_emitter() {
    let scene = sgltc::scene::file::load(std::path::Path::new("assets/cornell/glossy.json")).unwrap();
    converges_to_the_chain("cornell-glossy", sgltc::scene::Scene { contact_levels: 0, ..scene }, true);
}

#[test]
fn error_budget_refuses_bad_flags_before_rendering() {
    let dir = common::scratch("error-budget", "flags");
    let txt = dir.join("budget.txt");
    let s = |p: &std::path::Path| p.to_str().unwrap().to_string();
    let brushed = s(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/default_scene/brushed.json"));
    for (args, needle) in [
        (vec!["error-budget", "--scene", &brushed], "anisotropic materials"),
        (vec!["error-budget", "--spp", "0"], "--spp"),
        (vec!["error-budget", "--size", "0x4"], "--size"),
        (vec!["error-budget", "--json", &s(&txt)], "must end in .json"),
        (vec!["error-budget", "--scene", "/no/such/scene.obj"], "cannot read /no/such/scene.obj"),
    ] {
        let out = common::sgltc(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
        assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
    }
    assert!(!txt.exists());
}
