//! The integrators of `∫_P A dω` for an ASG `A`, by name: the same three as for SGs.
//!
//! - `exact`: the boundary form of [`super::asg`], to rounding;
//! - `ltc`: the paper's construction one dimension up, one LTC `diag(a_x, a_y, 1)` in the
//!   lobe's frame, normalised by the lobe's total;
//! - `taylor` (`best`): five Taylor lobes along a line of anisotropic LTCs (one clip, one
//!   `atan2` per edge, as for SGs) and, for lobes broad across their tangent, the clamped
//!   cosine; fitted on the worst region error (`sgltc-fit`, `fit/src/asg.rs`).
//!
//! The fitted methods normalise by [`Asg::total_fast`], the one-panel quadrature WGSL also uses.

use super::asg::Asg;
use super::asg_table::AsgTable;
use super::ltc::{self, AnisoLine};
use super::method::Method;
use super::sg_table::TAYLOR_TERMS;
use glam::DVec3;

/// Evaluates `∫_P A dω` over the polygon `vertices` subtend (relative to the shading point,
/// either winding) with `method`; in `[0, total]`.
pub fn integrate(method: Method, asg: &Asg, vertices: &[DVec3], table: &AsgTable) -> f64 {
    if method == Method::Exact {
        return asg.polygon_integral(vertices);
    }
    let poly = asg.upper_polygon(vertices);
    if poly.len() < 3 {
        return 0.0;
    }
    let total = asg.total_fast();
    let v = match method {
        Method::Exact => unreachable!("handled above"),
        Method::Ltc => {
            let p = table.paper(asg.lambda, asg.mu);
            ltc::clipped_series_aniso::<1>(&poly, &AnisoLine::at(1.0 / (p.ax * p.ax), 1.0 / (p.ay * p.ay)))[0]
        }
        Method::Taylor => {
            let p = table.taylor(asg.lambda, asg.mu);
            let e: [f64; TAYLOR_TERMS] = ltc::clipped_series_aniso(&poly, &p.line());
            let mut v: f64 = (0..TAYLOR_TERMS).map(|k| p.w[k] * e[k]).sum();
            if p.cosine_w != 0.0 {
                v += p.cosine_w * ltc::clipped_integral(&poly, 1.0);
            }
            v
        }
    };
    // As for SGs: a part of the sphere holds between nothing and the whole lobe.
    (total * v).clamp(0.0, total)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fitted_methods_track_the_exact_integral() {
        let table = AsgTable::embedded().expect("assets/asg_table.json parses");
        for (lambda, mu) in [(3.0, 1.0), (40.0, 6.0), (400.0, 400.0), (2000.0, 150.0)] {
            let asg = Asg::new(DVec3::Z, DVec3::new(1.0, 0.2, 0.0), lambda, mu).unwrap();
            // A quad on the lobe's scales, off its axis: x from 0.2 to 2 widths, y from −1 to 1.5.
            let (wx, wy) = (1.0 / lambda.sqrt(), 1.0 / mu.sqrt());
            let scaled: Vec<DVec3> = [(0.2, -1.0), (2.0, -1.0), (2.0, 1.5), (0.2, 1.5)]
                .iter()
                .map(|&(x, y)| (asg.x * x * wx + asg.y * y * wy).clamp_length_max(2.0) + asg.z)
                .collect();
            let exact = integrate(Method::Exact, &asg, &scaled, &table);
            let total = asg.total();
            let best = integrate(Method::Taylor, &asg, &scaled, &table);
            let paper = integrate(Method::Ltc, &asg, &scaled, &table);
            assert!(exact > 0.02 * total, "λ {lambda}: the quad holds part of the lobe");
            assert!((best - exact).abs() < 0.02 * total, "λ {lambda} μ {mu}: best {best} vs exact {exact}");
            assert!((paper - exact).abs() < 0.2 * total, "λ {lambda} μ {mu}: ltc {paper} vs exact {exact}");
        }
    }
}
