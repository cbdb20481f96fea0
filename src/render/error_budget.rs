//! The SG chain's error budget against the Monte Carlo reference: what each of its
//! approximations (docs/method.md §2.4) costs in the `indirect` image.
//!
//! The reference mode can make any of the chain's approximations pointwise in its own
//! integrand ([`Approximations`], `REF_APPROX_*` in `wgsl/reference.wgsl`). With all of them
//! it converges to the chain itself (the `exact` mode, whose SG integrals are exact), which
//! checks that each is the chain's; with none it is the true reference. Every variant is
//! rendered with the same random numbers, so the differences between variants carry little
//! of the reference's noise. Per approximation two figures, relative to the reference's RMS:
//! **alone** (the reference with only that approximation, against the true reference; an axis
//! factor against its SG alone) and **all but it** (the chain with that one made exact).

use super::settings::{Approximations, Mode, Output, Settings};
use super::{RenderError, Renderer};
use crate::render::output::rmse;
use std::collections::HashMap;

/// One approximation's cost.
#[derive(Clone, Debug, PartialEq)]
pub struct BudgetRow {
    /// Short name (`constant`, `reflector-sg`, …).
    pub name: &'static str,
    /// What it replaces, in words.
    pub what: &'static str,
    /// Relative RMSE it alone adds to the true reference.
    pub alone: f64,
    /// Relative RMSE of the chain with this approximation made exact, against the reference.
    pub all_but: f64,
}

/// The budget of one scene and view.
#[derive(Clone, Debug, PartialEq)]
pub struct ErrorBudget {
    /// Samples per pixel of every reference variant.
    pub spp: u32,
    /// The chain (`exact` mode) against the true reference.
    pub chain: f64,
    /// The reference with every approximation against the chain: noise only, if each
    /// approximation is the chain's.
    pub all_vs_chain: f64,
    /// The reference with every approximation against the true one, with the same random
    /// numbers: the chain's error as the rows measure it (their baseline).
    pub all_vs_truth: f64,
    /// The reference against itself with other random numbers: its noise.
    pub noise: f64,
    /// Per approximation, in the chain's order.
    pub rows: Vec<BudgetRow>,
}

/// The prerequisite of an approximation: the axis factors exist only with their SG.
fn prerequisite(a: Approximations) -> Approximations {
    match a.bits() {
        4 => Approximations::REFLECTOR_SG,
        16 => Approximations::RECEIVER_SG,
        _ => Approximations::NONE,
    }
}

/// The budget of what `renderer` shows, each reference variant at `spp` samples per pixel;
/// `progress(done, total)` after each render.
pub fn measure(
    renderer: &mut Renderer,
    spp: u32,
    mut progress: impl FnMut(usize, usize),
) -> Result<ErrorBudget, RenderError> {
    let total = 4 + 2 * Approximations::EACH.len();
    let mut done = 0;
    let mut cache: HashMap<(Mode, Approximations, u32), Vec<[f32; 3]>> = HashMap::new();
    let mut indirect = |r: &mut Renderer, mode: Mode, approx: Approximations, seed: u32| {
        if let Some(image) = cache.get(&(mode, approx, seed)) {
            return Ok::<_, RenderError>(image.clone());
        }
        let settings = Settings {
            mode,
            output: Output::Indirect,
            reference_samples_per_frame: 64.min(spp.max(1)),
            reference_seed: seed,
            reference_approximations: approx,
            reference_mis: true,
            // The chain's own approximations, without the cut's (measured on its own).
            cull: None,
            ..Default::default()
        };
        // A new seed alone does not restart the sums: go through another mode.
        r.render(&Settings { mode: Mode::Ltc, ..settings })?;
        r.render_converged(&settings, spp)?;
        let image = r.read_hdr()?.rgb;
        cache.insert((mode, approx, seed), image.clone());
        done += 1;
        progress(done, total);
        Ok(image)
    };
    let chain = indirect(renderer, Mode::Exact, Approximations::NONE, 0)?;
    let truth = indirect(renderer, Mode::Reference, Approximations::NONE, 1)?;
    let other = indirect(renderer, Mode::Reference, Approximations::NONE, 2)?;
    let all = indirect(renderer, Mode::Reference, Approximations::ALL, 1)?;
    let rms = rmse(&vec![[0.0; 3]; truth.len()], &truth).0;
    let relative = |a: &[[f32; 3]], b: &[[f32; 3]]| if rms > 0.0 { rmse(a, b).0 / rms } else { f64::INFINITY };
    let mut rows = Vec::new();
    for (a, name, what) in Approximations::EACH {
        let base = prerequisite(a);
        let with = indirect(renderer, Mode::Reference, base.union(a), 1)?;
        let without = indirect(renderer, Mode::Reference, base, 1)?;
        let but = indirect(renderer, Mode::Reference, Approximations::ALL.without(a), 1)?;
        rows.push(BudgetRow { name, what, alone: relative(&with, &without), all_but: relative(&but, &truth) });
    }
    Ok(ErrorBudget {
        spp,
        chain: relative(&chain, &truth),
        all_vs_chain: relative(&all, &chain),
        all_vs_truth: relative(&all, &truth),
        noise: relative(&other, &truth) / std::f64::consts::SQRT_2,
        rows,
    })
}
