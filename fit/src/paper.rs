//! The paper's fit: per λ, the `a` of `M = diag(a, a, 1)` minimising
//! `mean_θ (2π/λ (1 − e^{−2λ}) D_a(θ) − e^{λ(cos θ − 1)})²` over θ uniform in [0, π/2].
//! This is the metric whose values the paper reports (0.0024 at λ = 10, 0.0020 at λ = 50).

use sgltc::math::ltc;
use sgltc::math::sg::lobe_total;
use std::f64::consts::FRAC_PI_2;

const SAMPLES: usize = 2048;

/// The paper's MSE for a given `a`.
pub fn mse(lambda: f64, a: f64) -> f64 {
    let total = lobe_total(lambda);
    let mut sum = 0.0;
    for i in 0..SAMPLES {
        let theta = (i as f64 + 0.5) / SAMPLES as f64 * FRAC_PI_2;
        let z = theta.cos();
        let d = total * ltc::lobe(z, a) - (lambda * (z - 1.0)).exp();
        sum += d * d;
    }
    sum / SAMPLES as f64
}

/// The fitted `a(λ)`: a coarse scan of `ln a` around `ln √(2/λ)`, then golden section.
pub fn fit(lambda: f64) -> f64 {
    let centre = (2.0 / lambda).sqrt().ln();
    let f = |ln_a: f64| mse(lambda, ln_a.exp());
    let mut best = centre;
    for i in 0..=40 {
        let x = centre - 2.0 + 4.0 * i as f64 / 40.0;
        if f(x) < f(best) {
            best = x;
        }
    }
    crate::golden_min(f, best - 0.1, best + 0.1, 60).exp()
}
