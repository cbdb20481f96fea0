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
    let edge = EdgePolynomials {
        h: h2 * u0,
        c: c.z * c.z * u0 * u0,
        p: (a.x * b.x + a.y * b.y) * u0,
        q: a.z * b.z,
        scale: c.z * u0,
    };
    edge.series()
}

/// A line of anisotropic LTCs `M = diag(a_x, a_y, 1)` in the lobe's frame, in the
/// parameters `u_x = 1/a_x²`, `u_y = 1/a_y²`: `(u_x, u_y)(t) = (ux0 + dux t, uy0 + duy t)`.
///
/// `M⁻¹a × M⁻¹b = (c_x √u_y, c_y √u_x, c_z √(u_x u_y))`, so along the line each edge has
/// `S = c_x² u_y + c_y² u_x + c_z² u_x u_y` quadratic and `X = a_x b_x u_x + a_y b_y u_y + a_z b_z`
/// linear in `t`, and its term is `√(u_x u_y) · atan2(√S, X) c_z / √S`, whose first factor is
/// the same for every edge: the series cost what the isotropic ones do, for any line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnisoLine {
    /// `u_x` at `t = 0`.
    pub ux0: f64,
    /// `u_y` at `t = 0`.
    pub uy0: f64,
    /// `du_x/dt`.
    pub dux: f64,
    /// `du_y/dt`.
    pub duy: f64,
}

impl AnisoLine {
    /// The line from the clamped cosine (`u = (1, 1)`, at `t = −1`) through `(ux0, uy0)`:
    /// every lobe on it has contours `(u_x − 1) x² + (u_y − 1) y² = const` of one aspect, as
    /// the ASG's `λ x² + μ y²` do. (The line through the origin, the isotropic family's rule,
    /// rescales one shape instead, and fits lobes broad across their tangent half as well;
    /// fitting the intercept per lobe gained nothing and broke the table's interpolation.)
    pub fn through_cosine(ux0: f64, uy0: f64) -> AnisoLine {
        AnisoLine { ux0, uy0, dux: ux0 - 1.0, duy: uy0 - 1.0 }
    }

    /// The single LTC `(ux, uy)` (only its order-0 term is meaningful).
    pub fn at(ux: f64, uy: f64) -> AnisoLine {
        AnisoLine { ux0: ux, uy0: uy, dux: 0.0, duy: 0.0 }
    }

    /// Taylor coefficients of `√(u_x u_y)`, the lobes' normalisation.
    pub fn normalisation<const N: usize>(&self) -> [f64; N] {
        let p = [self.ux0 * self.uy0, self.ux0 * self.duy + self.uy0 * self.dux, self.dux * self.duy];
        let inv: [f64; N] = jet::inv_sqrt_quadratic(p);
        let mut poly = [0.0; N];
        for (k, c) in p.iter().enumerate().take(N) {
            poly[k] = *c;
        }
        jet::mul(&poly, &inv)
    }
}

/// Taylor coefficients in `t` of one edge's `atan2(√S, X) c_z / √S` along `line` (the edge
/// term without the normalisation [`AnisoLine::normalisation`]).
pub fn edge_series_aniso<const N: usize>(a: DVec3, b: DVec3, line: &AnisoLine) -> [f64; N] {
    let c = a.cross(b);
    let (cx2, cy2, cz2) = (c.x * c.x, c.y * c.y, c.z * c.z);
    let AnisoLine { ux0, uy0, dux, duy } = *line;
    let s = [
        cx2 * uy0 + cy2 * ux0 + cz2 * ux0 * uy0,
        cx2 * duy + cy2 * dux + cz2 * (ux0 * duy + uy0 * dux),
        cz2 * dux * duy,
    ];
    let (pxy, pz) = (a.x * b.x, a.y * b.y);
    let x = [pxy * ux0 + pz * uy0 + a.z * b.z, pxy * dux + pz * duy];
    // dθ/dt = (X S' − 2 S X') / (2 √S (X² + S)), whose numerator is linear in t.
    let l = [0.5 * (x[0] * s[1] - 2.0 * s[0] * x[1]), 0.5 * (2.0 * x[0] * s[2] - x[1] * s[1])];
    theta_over_root_s(s, x, l).map(|v| v * c.z)
}

/// One edge's `S(τ) = h τ + c τ²`, `X(τ) = p τ + q` and numerator `scale · τ`, `τ = 1 + t`.
struct EdgePolynomials {
    h: f64,
    c: f64,
    p: f64,
    q: f64,
    scale: f64,
}

impl EdgePolynomials {
    /// Taylor coefficients in `t` of `atan2(√S, X) · scale · τ / √S`.
    fn series<const N: usize>(&self) -> [f64; N] {
        let (h, cc, p, q) = (self.h, self.c, self.p, self.q);
        let s = [h + cc, h + 2.0 * cc, cc];
        let x = [p + q, p];
        // dθ/dτ = L / ((X² + S) √S), with L = (q h + (2 q c − p h) τ) / 2.
        let l1 = (2.0 * q * cc - p * h) * 0.5;
        let m: [f64; N] = theta_over_root_s(s, x, [q * h * 0.5 + l1, l1]);
        let mut out = [0.0; N];
        for k in 0..N {
            out[k] = self.scale * (m[k] + if k >= 1 { m[k - 1] } else { 0.0 });
        }
        out
    }
}

/// The series of `atan2(√S, X) / √S` for `S = s0 + s1 t + s2 t²` and `X = x0 + x1 t`, given
/// `dθ/dt · √S (X² + S) = l0 + l1 t`; zero for a degenerate (zero-length or antipodal) edge.
fn theta_over_root_s<const N: usize>(s: [f64; 3], x: [f64; 2], l: [f64; 2]) -> [f64; N] {
    if s[0].is_nan() || s[0] <= 0.0 {
        return [0.0; N];
    }
    let r: [f64; N] = jet::inv_sqrt_quadratic(s);
    let mut theta = [0.0; N];
    theta[0] = s[0].sqrt().atan2(x[0]);
    if N > 1 {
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
    jet::mul(&theta, &r)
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

/// Taylor series of the LTC integral along `line` over the part of the (local, oriented)
/// polygon above the lobe's equator: [`clipped_series`] for anisotropic lobes.
pub fn clipped_series_aniso<const N: usize>(poly: &[DVec3], line: &AnisoLine) -> [f64; N] {
    let mut sum = [0.0; N];
    split_at_equator(poly, |piece| {
        if let Piece::Upper(a, b) | Piece::Horizon(a, b) = piece {
            let e: [f64; N] = edge_series_aniso(a, b, line);
            for k in 0..N {
                sum[k] += e[k];
            }
        }
    });
    jet::mul(&line.normalisation(), &sum).map(|s| s / (2.0 * PI))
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
    lobe_series_from(z, u0 * ((1.0 - z) * (1.0 + z)), u0)
}

/// Taylor coefficients in `t` of the anisotropic lobe along `line` at the local unit
/// direction `v`: `D = z √(u_x u_y) / (π (u_x x² + u_y y² + z²)²)` (the cosine times the
/// anisotropic GGX NDF of roughness `(a_x, a_y)`).
pub fn lobe_series_aniso<const N: usize>(v: DVec3, line: &AnisoLine) -> [f64; N] {
    if v.z <= 0.0 {
        return [0.0; N];
    }
    let d0 = line.ux0 * v.x * v.x + line.uy0 * v.y * v.y + v.z * v.z;
    let r = (line.dux * v.x * v.x + line.duy * v.y * v.y) / d0;
    // 1/d² = (1/d0²) Σ (k + 1) (−r)^k t^k.
    let mut inv_d2 = [0.0; N];
    let mut pow = 1.0 / (d0 * d0);
    for (k, o) in inv_d2.iter_mut().enumerate() {
        *o = (k as f64 + 1.0) * pow;
        pow *= -r;
    }
    jet::mul(&line.normalisation(), &inv_d2).map(|c| c * v.z / PI)
}

/// `z s (1 + t) / (π (d1 (1 + t) + z²)²)` in powers of `t`: both lobe families.
fn lobe_series_from<const N: usize>(z: f64, d1: f64, scale: f64) -> [f64; N] {
    let mut out = [0.0; N];
    if z <= 0.0 {
        return out;
    }
    let d0 = d1 + z * z;
    let r = d1 / d0;
    let base = z * scale / (PI * d0 * d0);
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
    #[test]
    fn anisotropic_series_reduce_to_isotropic_and_match_finite_differences() {
        let poly = tri();
        let iso: [f64; 5] = clipped_series(&poly, 3.7);
        let same: [f64; 5] = clipped_series_aniso(&poly, &AnisoLine { ux0: 3.7, uy0: 3.7, dux: 3.7, duy: 3.7 });
        for k in 0..5 {
            assert!((iso[k] - same[k]).abs() < 1e-13 * iso[0], "order {k}: {} vs {}", iso[k], same[k]);
        }
        let line = AnisoLine { ux0: 9.0, uy0: 0.6, dux: 8.3, duy: -0.1 };
        let shifted = |t: f64| AnisoLine { ux0: line.ux0 + line.dux * t, uy0: line.uy0 + line.duy * t, ..line };
        let s: [f64; 3] = clipped_series_aniso(&poly, &line);
        let e = |t: f64| clipped_series_aniso::<1>(&poly, &shifted(t))[0];
        let h = 1e-3;
        assert!((s[0] - e(0.0)).abs() < 1e-15);
        assert!((s[1] - (e(h) - e(-h)) / (2.0 * h)).abs() < 1e-6 * s[0].abs());
        assert!((s[2] - (e(h) - 2.0 * e(0.0) + e(-h)) / (h * h) / 2.0).abs() < 1e-4 * s[0].abs());
        let v = DVec3::new(0.3, -0.4, 0.5).normalize();
        let b: [f64; 2] = lobe_series_aniso(v, &line);
        let d = |t: f64| lobe_series_aniso::<1>(v, &shifted(t))[0];
        assert!((b[1] - (d(1e-4) - d(-1e-4)) / 2e-4).abs() < 1e-6 * b[0]);
        // The isotropic lobe, as the anisotropic one on the isotropic line.
        let iso_b: [f64; 3] = lobe_series(v.z, 3.7);
        let aniso_b: [f64; 3] = lobe_series_aniso(v, &AnisoLine { ux0: 3.7, uy0: 3.7, dux: 3.7, duy: 3.7 });
        for k in 0..3 {
            assert!((iso_b[k] - aniso_b[k]).abs() < 1e-13 * iso_b[0]);
        }
    }

    #[test]
    fn anisotropic_lobe_is_normalised_and_its_integral_is_the_lobes() {
        let line = AnisoLine::through_cosine(20.0, 0.7);
        let mut total = [0.0; 3];
        for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
            let face = [DVec3::new(sx, 0.0, 0.0), DVec3::new(0.0, sy, 0.0), DVec3::Z];
            let e: [f64; 3] = clipped_series_aniso(&local_polygon(DVec3::Z, &face), &line);
            for k in 0..3 {
                total[k] += e[k];
            }
        }
        // Every lobe of the line is normalised, so the higher orders integrate to zero.
        assert!((total[0] - 1.0).abs() < 1e-13 && total[1].abs() < 1e-12 && total[2].abs() < 1e-12, "{total:?}");
        // An off-axis quad: the analytic integral against a midpoint rule of the lobe over
        // the quad's plane z = 1 (dω = dx dy / r³).
        let quad = [
            DVec3::new(0.05, -0.1, 1.0),
            DVec3::new(0.4, -0.1, 1.0),
            DVec3::new(0.4, 0.3, 1.0),
            DVec3::new(0.05, 0.3, 1.0),
        ];
        let analytic: [f64; 2] = clipped_series_aniso(&quad, &line);
        let n = 800;
        let mut sum = [0.0; 2];
        for i in 0..n {
            for j in 0..n {
                let x = 0.05 + 0.35 * (i as f64 + 0.5) / n as f64;
                let y = -0.1 + 0.4 * (j as f64 + 0.5) / n as f64;
                let p = DVec3::new(x, y, 1.0);
                let r = p.length();
                let b: [f64; 2] = lobe_series_aniso(p / r, &line);
                for k in 0..2 {
                    sum[k] += b[k] / (r * r * r);
                }
            }
        }
        for k in 0..2 {
            let midpoint = sum[k] * 0.35 * 0.4 / (n * n) as f64;
            assert!((analytic[k] - midpoint).abs() < 1e-5 * analytic[0].abs(), "order {k}: {analytic:?} vs {midpoint}");
        }
    }
}
