//! `sgltc-fit`: fits the SG→LTC tables in `assets/sg_table.json` and reports on them.
//!
//! Both fits work on radial profiles: an SG `exp(λ(cos θ − 1))` and every LTC lobe of the
//! form `diag(a, a, 1)` depend on θ alone, so a fit is a one-dimensional problem per λ.
//!
//! - [`paper`]: the paper's fit, one `a(λ)` minimising the pointwise MSE over θ ∈ [0, π/2];
//! - [`taylor`]: sgltc's fit, Taylor lobes plus broad-lobe terms minimising the worst error
//!   over any region of the sphere;
//! - [`report`]: the paper's metric and error figures for both.

pub mod asg;
pub mod asg_report;
pub mod figures;
pub mod ggx;
pub mod lsq;
pub mod paper;
pub mod radial;
pub mod report;
pub mod taylor;

use sgltc::math::sg_table::{Entry, SgTable, FORMAT};

/// Range and density of the table: λ from 2^-4 to 2^14, eight samples per octave.
pub const LOG2_LAMBDA_MIN: f64 = -4.0;
pub const LOG2_LAMBDA_MAX: f64 = 14.0;
pub const SAMPLES_PER_OCTAVE: u32 = 8;

/// Fits every entry of the table. Deterministic: the same inputs give the same bits.
pub fn fit_table(mut progress: impl FnMut(usize, usize)) -> SgTable {
    let count = ((LOG2_LAMBDA_MAX - LOG2_LAMBDA_MIN) * SAMPLES_PER_OCTAVE as f64) as usize + 1;
    let lambdas: Vec<f64> =
        (0..count).map(|i| (LOG2_LAMBDA_MIN + i as f64 / SAMPLES_PER_OCTAVE as f64).exp2()).collect();
    // The Taylor fit runs from sharp to broad, each λ starting from its neighbour's optimum,
    // so that the parameters vary smoothly and interpolate well.
    let mut taylor_fits = vec![None; count];
    let mut guess = None;
    for (done, i) in (0..count).rev().enumerate() {
        let fit = taylor::fit(lambdas[i], guess);
        guess = Some(fit.u0 / lambdas[i]);
        taylor_fits[i] = Some(fit);
        progress(done + 1, count);
    }
    let entries = lambdas
        .iter()
        .zip(taylor_fits)
        .map(|(&lambda, t)| {
            let t = t.expect("every entry was fitted");
            Entry {
                lambda,
                paper_a: paper::fit(lambda),
                taylor_u0: t.u0,
                taylor_w: t.w,
                solid_w: t.solid_w,
                moment_w: t.moment_w,
            }
        })
        .collect();
    SgTable {
        format: FORMAT.to_string(),
        version: 1,
        log2_lambda_min: LOG2_LAMBDA_MIN,
        samples_per_octave: SAMPLES_PER_OCTAVE,
        entries,
    }
}

/// Golden-section minimisation of a unimodal `f` on `[lo, hi]`; returns the argmin.
pub fn golden_min(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, iterations: usize) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = hi - g * (hi - lo);
    let mut x2 = lo + g * (hi - lo);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..iterations {
        if f1 < f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        }
    }
    0.5 * (lo + hi)
}
