//! sgltc's fit: per λ, five Taylor lobes of the LTC family at one `u0`, plus (for broad
//! lobes) the uniform and `z` terms, minimising the worst error over any region.
//!
//! For an error `e(ω)` of total zero, the largest `|∫_R e dω|` over all regions `R` of the
//! sphere is `½ ∫ |e| dω` (take `R = {e > 0}`). So fitting the L1 norm of the radial error,
//! with the total held exact, bounds the error of the integral over every triangle at once
//! — the quantity that matters for rendering, unlike the paper's pointwise MSE. The L1
//! problem is solved by iteratively reweighted least squares for the linear weights and
//! golden-section search for `u0`.

use crate::lsq;
use crate::radial::Radial;
use sgltc::math::ltc::lobe_series;
use sgltc::math::sg::lobe_total;
use sgltc::math::sg_table::{TaylorParams, TAYLOR_TERMS};
use std::f64::consts::PI;

/// Below this λ the uniform and `z` terms are fitted; above, the SG's mass below its
/// equator (≤ e^{−8} of the peak) is left to the lobes, and the terms are zero, which lets
/// shaders skip them.
pub const BROAD_LAMBDA: f64 = 8.0;

const IRLS_ITERATIONS: usize = 40;
const DENSITY: usize = 400;

#[derive(Clone, Copy, Debug)]
pub struct TaylorFit {
    pub u0: f64,
    pub w: [f64; TAYLOR_TERMS],
    pub solid_w: f64,
    pub moment_w: f64,
    /// `½ ∫ |e| dω` on the fitting nodes, in units of the SG's total.
    pub l1_half: f64,
}

impl TaylorFit {
    pub fn params(&self) -> TaylorParams {
        TaylorParams { u0: self.u0, w: self.w, solid_w: self.solid_w, moment_w: self.moment_w }
    }
}

/// The model density (in units of the SG's total) at `cos θ = z`.
pub fn model(p: &TaylorParams, z: f64) -> f64 {
    p.density(z)
}

/// Fits λ, searching `ln(u0/λ)` near `guess` (the neighbouring entry's optimum) or, with no
/// guess, over a wide range first.
pub fn fit(lambda: f64, guess: Option<f64>) -> TaylorFit {
    let nodes = Radial::for_lambda(lambda, DENSITY);
    let objective = |ln_ratio: f64| weights(lambda, ln_ratio.exp() * lambda, &nodes).l1_half;
    let (lo, hi) = match guess {
        Some(g) => (g.ln() - 0.25, g.ln() + 0.25),
        None => {
            let mut best = 0.0;
            for i in 0..=48 {
                let x = -4.0 + 8.0 * i as f64 / 48.0;
                if objective(x) < objective(best) {
                    best = x;
                }
            }
            (best - 0.2, best + 0.2)
        }
    };
    let x = crate::golden_min(objective, lo, hi, 32);
    weights(lambda, x.exp() * lambda, &nodes)
}

/// The L1-optimal weights at a given `u0`, with `w0 + solid_w = 1` (the total is exact: the
/// lobe `E_0` and the uniform term integrate to one, the other terms to zero).
pub fn weights(lambda: f64, u0: f64, nodes: &Radial) -> TaylorFit {
    let broad = lambda < BROAD_LAMBDA;
    let total = lobe_total(lambda);
    let n = nodes.z.len();
    let cols = TAYLOR_TERMS - 1 + if broad { 2 } else { 0 };
    // Residual target y = f − B0 and columns B1..B4 [, U − B0, Z].
    let mut y = vec![0.0; n];
    let mut basis = vec![0.0; n * cols];
    for i in 0..n {
        let z = nodes.z[i];
        let b: [f64; TAYLOR_TERMS] = lobe_series(z, u0);
        y[i] = (lambda * (z - 1.0)).exp() / total - b[0];
        for k in 1..TAYLOR_TERMS {
            basis[i * cols + k - 1] = b[k];
        }
        if broad {
            basis[i * cols + TAYLOR_TERMS - 1] = 1.0 / (4.0 * PI) - b[0];
            basis[i * cols + TAYLOR_TERMS] = z / PI;
        }
    }
    let (x, l1) = lsq::irls_l1(&basis, &y, &nodes.weight, cols, IRLS_ITERATIONS);
    let mut w = [0.0; TAYLOR_TERMS];
    w[1..TAYLOR_TERMS].copy_from_slice(&x[..TAYLOR_TERMS - 1]);
    let (solid_w, moment_w) = if broad { (x[TAYLOR_TERMS - 1], x[TAYLOR_TERMS]) } else { (0.0, 0.0) };
    w[0] = 1.0 - solid_w;
    TaylorFit { u0, w, solid_w, moment_w, l1_half: 0.5 * l1 }
}
