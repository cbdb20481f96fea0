//! The integrators of `I = ∫_P exp(λ(μ·ω − 1)) dω`, by name.

use super::polygon::Case;
use super::sg::lobe_total;
use super::sg_table::{SgTable, TAYLOR_TERMS};
use super::{broad, exact, ltc};
use std::f64::consts::PI;

/// An integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Method {
    /// Edge integrals with adaptive quadrature: exact to ~1e-12 of the lobe total.
    Exact,
    /// The paper: one LTC `diag(a, a, 1)` per λ, normalised by the SG's sphere integral.
    Ltc,
    /// sgltc's method: five Taylor lobes of the LTC family (one shared clip, one `atan2` per
    /// edge) fitted on the worst-case region error, plus solid-angle and first-moment terms
    /// for broad lobes. The recommended real-time method.
    #[cfg_attr(feature = "cli", value(alias = "best"))]
    Taylor,
}

impl Method {
    /// Every method: [`Method::Exact`], [`Method::Ltc`], [`Method::Taylor`].
    pub const ALL: [Method; 3] = [Method::Exact, Method::Ltc, Method::Taylor];
    /// The recommended real-time method.
    pub const BEST: Method = Method::Taylor;

    /// The method's command-line name: `exact`, `ltc` or `taylor`.
    pub fn name(self) -> &'static str {
        match self {
            Method::Exact => "exact",
            Method::Ltc => "ltc",
            Method::Taylor => "taylor",
        }
    }

    /// Parses a method name; `best` names [`Method::BEST`].
    pub fn parse(s: &str) -> Option<Method> {
        match s {
            "exact" => Some(Method::Exact),
            "ltc" | "paper" => Some(Method::Ltc),
            "taylor" => Some(Method::Taylor),
            "best" => Some(Method::BEST),
            _ => None,
        }
    }
}

/// Evaluates one case with `method`.
pub fn integrate(method: Method, case: &Case, table: &SgTable) -> f64 {
    let poly = case.local_polygon();
    if poly.is_empty() {
        return 0.0;
    }
    let lambda = case.lambda;
    // The integral of a positive function over part of the sphere lies in [0, total]; the
    // models (a fit, a quadrature) may stray past either end by their error.
    raw(method, &poly, lambda, table).clamp(0.0, lobe_total(lambda))
}

/// The largest λ every method takes on the CPU: beyond it the edge series' `u0²` nears f64's
/// range (and the lobe is narrower than 1e-50 rad anyway).
pub const MAX_LAMBDA: f64 = 1e100;
/// The smallest: below it the `taylor` series' recurrences overflow f64 (and the lobe is
/// constant over the sphere to 1e-9 anyway).
pub const MIN_LAMBDA: f64 = 1e-9;

fn raw(method: Method, poly: &[glam::DVec3], lambda: f64, table: &SgTable) -> f64 {
    match method {
        Method::Exact => exact::integral(poly, lambda),
        Method::Ltc => lobe_total(lambda) * ltc::clipped_integral(poly, table.paper_a(lambda)),
        Method::Taylor => {
            let p = table.taylor(lambda);
            let e: [f64; TAYLOR_TERMS] = ltc::clipped_series(poly, p.u0);
            let mut v: f64 = (0..TAYLOR_TERMS).map(|k| p.w[k] * e[k]).sum();
            if p.solid_w != 0.0 || p.moment_w != 0.0 {
                v += p.solid_w * broad::solid_angle(poly) / (4.0 * PI) + p.moment_w * broad::first_moment(poly) / PI;
            }
            lobe_total(lambda) * v
        }
    }
}
