//! Clamped-cosine integrals under the LTC `M = diag(a, a, 1)`, and their Taylor series in
//! the LTC parameter.
//!
//! With `u = 1/a²`, the LTC lobe is `D_u(ω) = z u / (π (u (1 − z²) + z²)²)` for `z > 0`
//! (exactly `cos θ · D_GGX(θ; α = a)`), and its integral over a spherical polygon `P` is the
//! cosine integral of `M⁻¹P` (Heitz et al. 2016):
//!
//! `E(P; u) = (1/2π) Σ_edges atan2(|a'×b'|, a'·b') · (a'×b')_z / |a'×b'|`, `a' = M⁻¹a`,
//!
//! after clipping `P` to `z ≥ 0` (`M⁻¹` keeps the sign of `z`, so one clip serves every `u`).
//! For an edge `a → b` with `c = a × b`, `h² = c_x² + c_y²`, `p = a_x b_x + a_y b_y`,
//! `q = a_z b_z`, one has `|a'×b'|² = S(u) = h² u + c_z² u²` and `a'·b' = X(u) = p u + q`,
//! so each edge term is `atan2(√S, X) · c_z u / √S`: no normalisation of vertices at all.
//!
//! Because `S` and `X` are polynomials in `u`, the term's Taylor series in `t`
//! (`u = u0 (1 + t)`) follows from short recurrences (`dθ/du = L(u) / (√S (X² + S))` with
//! `L` linear). Its coefficients are the integrals over `P` of the Taylor coefficients of
//! the lobe `D_{u0(1+t)}`, a family of lobes whose tails fall as fast as a Student-t's:
//! that is what the `taylor` method mixes to fit a Gaussian. Order 1 is the paper's method.

use super::jet;
use super::polygon::{split_at_equator, Piece};
use glam::DVec3;
use std::f64::consts::PI;

/// Taylor coefficients in `t` of one edge's term `atan2(√S, X) c_z u / √S`, `u = u0 (1 + t)`.
pub fn edge_series<const N: usize>(a: DVec3, b: DVec3, u0: f64) -> [f64; N] {
    let c = a.cross(b);
    let h2 = c.x * c.x + c.y * c.y;
    let cz2 = c.z * c.z;
    let p = a.x * b.x + a.y * b.y;
    let q = a.z * b.z;
    let s = [h2 * u0 + cz2 * u0 * u0, h2 * u0 + 2.0 * cz2 * u0 * u0, cz2 * u0 * u0];
    let mut out = [0.0; N];
    if s[0].is_nan() || s[0] <= 0.0 {
        return out; // a zero-length (or antipodal) edge contributes nothing
    }
    let x = [p * u0 + q, p * u0];
    let theta0 = s[0].sqrt().atan2(x[0]);
    let r: [f64; N] = jet::inv_sqrt_quadratic(s);
    let mut theta = [0.0; N];
    theta[0] = theta0;
    if N > 1 {
        // dθ/dt = u0 L / ((X² + S) √S), with L = (q h² + (2 q c_z² − p h²) u) / 2.
        let l1 = (2.0 * q * cz2 - p * h2) * u0 * 0.5;
        let l = [u0 * (q * h2 * 0.5 + l1), u0 * l1];
        let qq = [x[0] * x[0] + s[0], 2.0 * x[0] * x[1] + s[1], x[1] * x[1] + s[2]];
        let w: [f64; N] = jet::inv_quadratic(qq);
        let mut lw = [0.0; N];
        for k in 0..N {
            lw[k] = l[0] * w[k] + if k >= 1 { l[1] * w[k - 1] } else { 0.0 };
        }
        let dtheta = jet::mul(&lw, &r);
        for k in 1..N {
            theta[k] = dtheta[k - 1] / k as f64;
        }
    }
    let m = jet::mul(&theta, &r);
    let scale = c.z * u0;
    for k in 0..N {
        out[k] = scale * (m[k] + if k >= 1 { m[k - 1] } else { 0.0 });
    }
    out
}

/// Taylor series of `E(P; u0 (1 + t))`: the LTC integral over the part of the (local,
/// oriented) polygon above the lobe's equator.
pub fn clipped_series<const N: usize>(poly: &[DVec3], u0: f64) -> [f64; N] {
    let mut sum = [0.0; N];
    split_at_equator(poly, |piece| {
        if let Piece::Upper(a, b) | Piece::Horizon(a, b) = piece {
            let e: [f64; N] = edge_series(a, b, u0);
            for k in 0..N {
                sum[k] += e[k];
            }
        }
    });
    sum.map(|s| s / (2.0 * PI))
}

/// `E(P; u)` for `u = 1/a²`: the integral over `P` of the normalised LTC lobe.
pub fn clipped_integral(poly: &[DVec3], a: f64) -> f64 {
    clipped_series::<1>(poly, 1.0 / (a * a))[0]
}

/// The LTC lobe `D_u` at `cos θ = z` (zero below the equator), `u = 1/a²`.
pub fn lobe(z: f64, a: f64) -> f64 {
    lobe_series::<1>(z, 1.0 / (a * a))[0]
}

/// Taylor coefficients in `t` of `D_{u0(1+t)}` at `cos θ = z`: the radial profiles of the
/// lobes whose integrals [`clipped_series`] returns.
///
/// `D = z u0 (1 + t) / (π (d0 + d1 t)²)` with `d0 = u0 (1 − z²) + z²`, `d1 = u0 (1 − z²)`, so
/// with `r = d1/d0` the coefficient of `t^k` is `z u0/(π d0²) · ((k+1)(−r)^k + k(−r)^{k−1})`.
pub fn lobe_series<const N: usize>(z: f64, u0: f64) -> [f64; N] {
    let mut out = [0.0; N];
    if z <= 0.0 {
        return out;
    }
    let sin2 = (1.0 - z) * (1.0 + z);
    let d0 = u0 * sin2 + z * z;
    let r = u0 * sin2 / d0;
    let base = z * u0 / (PI * d0 * d0);
    let mut pow_prev = 0.0; // (−r)^{k−1}
    let mut pow = 1.0; // (−r)^k
    for (k, o) in out.iter_mut().enumerate() {
        let kf = k as f64;
        *o = base * ((kf + 1.0) * pow + kf * pow_prev);
        pow_prev = pow;
        pow *= -r;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::polygon::local_polygon;

    fn tri() -> Vec<DVec3> {
        local_polygon(
            DVec3::new(0.1, 0.2, 1.0).normalize(),
            &[DVec3::new(0.3, -0.2, 1.0), DVec3::new(0.1, 0.6, 0.9), DVec3::new(-0.5, 0.1, 1.2)],
        )
    }

    #[test]
    fn cosine_integral_of_upper_hemisphere_is_one() {
        // The octahedron's four upper faces tile the upper hemisphere.
        let mut total = 0.0;
        for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
            let face = [DVec3::new(sx, 0.0, 0.0), DVec3::new(0.0, sy, 0.0), DVec3::Z];
            total += clipped_integral(&local_polygon(DVec3::Z, &face), 0.37);
        }
        assert!((total - 1.0).abs() < 1e-13, "{total}");
    }

    #[test]
    fn series_matches_finite_differences() {
        let poly = tri();
        let u0 = 3.7;
        let s: [f64; 5] = clipped_series(&poly, u0);
        let e = |t: f64| clipped_series::<1>(&poly, u0 * (1.0 + t))[0];
        let h = 1e-3;
        let d1 = (e(h) - e(-h)) / (2.0 * h);
        let d2 = (e(h) - 2.0 * e(0.0) + e(-h)) / (h * h) / 2.0;
        assert!((s[0] - e(0.0)).abs() < 1e-15);
        assert!((s[1] - d1).abs() < 1e-6 * s[0].abs(), "{} vs {}", s[1], d1);
        assert!((s[2] - d2).abs() < 1e-4 * s[0].abs(), "{} vs {}", s[2], d2);
    }

    #[test]
    fn lobe_series_matches_lobe() {
        let u0 = 12.0;
        for z in [0.2, 0.7, 0.99] {
            let s: [f64; 3] = lobe_series(z, u0);
            let d = |t: f64| lobe(z, 1.0 / (u0 * (1.0 + t)).sqrt());
            let h = 1e-4;
            assert!((s[0] - d(0.0)).abs() < 1e-14 * d(0.0));
            assert!((s[1] - (d(h) - d(-h)) / (2.0 * h)).abs() < 1e-6 * d(0.0));
        }
    }

    #[test]
    fn lobe_is_cosine_times_ggx() {
        let a: f64 = 0.3;
        for theta in [0.0f64, 0.2, 0.8, 1.4] {
            let (s, c) = theta.sin_cos();
            let ggx = a * a / (PI * (a * a * c * c + s * s).powi(2));
            assert!((lobe(c, a) - c * ggx).abs() < 1e-12 * ggx);
        }
    }
}
