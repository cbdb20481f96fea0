//! Accuracy figures of a table, independent of the fitting nodes.

use crate::radial::Radial;
use sgltc::math::ltc;
use sgltc::math::sg::lobe_total;

/// Largest `|∫_R (SG − model) dω|` over regions `R`, in units of the SG's total:
/// `max(∫ e⁺, ∫ e⁻)` for the radial error `e`, on a fine grid.
pub fn worst_region_error(lambda: f64, model: impl Fn(f64) -> f64) -> f64 {
    let nodes = Radial::for_lambda(lambda, 4000);
    let total = lobe_total(lambda);
    let (mut pos, mut neg) = (0.0, 0.0);
    for i in 0..nodes.z.len() {
        let z = nodes.z[i];
        let e = ((lambda * (z - 1.0)).exp() / total - model(z)) * nodes.weight[i];
        if e > 0.0 {
            pos += e;
        } else {
            neg -= e;
        }
    }
    f64::max(pos, neg)
}

/// The paper's lobe as a density in units of the SG's total (it integrates to one).
pub fn paper_model(a: f64) -> impl Fn(f64) -> f64 {
    move |z| ltc::lobe(z, a)
}
