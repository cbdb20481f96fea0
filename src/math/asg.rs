//! Anisotropic spherical Gaussians (Xu et al. 2013) and their integral over a spherical
//! polygon, exact to rounding.
//!
//! In the lobe's frame (x the tangent, y = z × x, z the axis)
//!
//! ```text
//! A(v) = max(v·z, 0) · exp(−λ (v·x)² − μ (v·y)²),   λ ≥ μ > 0,
//! ```
//!
//! the smooth term `max(v·z, 0)` makes the lobe vanish on the lower hemisphere and, with it,
//! lets the integral along a meridian close: at azimuth φ the exponent is `−k(φ) ρ²` with
//! `k(φ) = λ cos²φ + μ sin²φ` and `ρ² = x² + y² = sin²θ`, so
//!
//! ```text
//! F(θ, φ) = ∫₀^θ cos θ' e^{−k sin²θ'} sin θ' dθ' = (1 − e^{−k ρ²}) / (2k) = ρ² φ₁(k ρ²) / 2,
//! ```
//!
//! `φ₁(q) = (1 − e^{−q})/q`, zero at the axis. By Green's theorem in `(θ, φ)` the integral over
//! a polygon in the upper hemisphere is the boundary integral `∮ F dφ`, and along a great arc
//! of unit normal `n`, `dφ/dt = n_z / ρ²` (t the arc length), so
//!
//! ```text
//! ∫_P A dω = Σ_arcs ∫ (n_z / 2) · φ₁(λ x(t)² + μ y(t)²) dt,
//! ```
//!
//! a smooth one-dimensional integrand on every edge — the polygon first clipped to `z ≥ 0`
//! (where `A` is zero below), whose horizon segments are arcs of the equator like any other.
//! Each arc is integrated by the adaptive Gauss–Kronrod rule of [`super::exact`], split where
//! it passes nearest the axis. The same boundary form over the whole equator gives the lobe's
//! total, `2 ∫₀^{π/2} φ₁(k(φ)) dφ` (`π φ₁(λ)` when λ = μ).

use super::exact::{adaptive, split_at_poles};
use super::polygon::{clip_upper, oriented_directions};
use glam::DVec3;
use std::f64::consts::FRAC_PI_2;

/// Above this μ the lobe's total is `π/√(λμ)` to rounding (`e^{−40}` is below f64's and f32's
/// epsilon), and [`Asg::total_fast`] skips its quadrature (so does `asg_total` in WGSL).
pub const SHARP_MU: f64 = 40.0;

/// An anisotropic spherical Gaussian of unit amplitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Asg {
    /// Unit tangent: the direction of the larger sharpness `lambda`.
    pub x: DVec3,
    /// `z × x`.
    pub y: DVec3,
    /// Unit lobe axis.
    pub z: DVec3,
    /// Sharpness along `x`.
    pub lambda: f64,
    /// Sharpness along `y`, at most `lambda`.
    pub mu: f64,
}

/// Why an ASG could not be made. Each message names the offending value.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AsgError {
    /// λ or μ is NaN, infinite, zero or negative.
    #[error("the sharpnesses must be finite and positive, got lambda = {0}, mu = {1}")]
    BadSharpness(f64, f64),
    /// The axis is zero or not finite.
    #[error("the axis must be a finite nonzero vector")]
    BadAxis,
    /// The tangent is zero, not finite, or parallel to the axis.
    #[error("the tangent must be a finite vector not parallel to the axis")]
    BadTangent,
}

impl Asg {
    /// The lobe with `axis` (any length) and sharpness `lambda` along `tangent` (projected
    /// across the axis; any length), `mu` across both. If `mu > lambda` the two are swapped
    /// with the tangent turned a quarter round the axis: the same lobe, with `λ ≥ μ`.
    pub fn new(axis: DVec3, tangent: DVec3, lambda: f64, mu: f64) -> Result<Asg, AsgError> {
        let positive = |s: f64| s.is_finite() && s > 0.0;
        if !positive(lambda) || !positive(mu) {
            return Err(AsgError::BadSharpness(lambda, mu));
        }
        if !axis.is_finite() || axis == DVec3::ZERO {
            return Err(AsgError::BadAxis);
        }
        let z = (axis / axis.abs().max_element()).normalize();
        if !tangent.is_finite() || tangent == DVec3::ZERO {
            return Err(AsgError::BadTangent);
        }
        let t = tangent / tangent.abs().max_element();
        let across = t - t.dot(z) * z;
        if across.length() <= 1e-9 * t.length() {
            return Err(AsgError::BadTangent);
        }
        let x = across.normalize();
        let y = z.cross(x);
        Ok(if mu > lambda { Asg { x: y, y: -x, z, lambda: mu, mu: lambda } } else { Asg { x, y, z, lambda, mu } })
    }

    /// The anisotropic GGX distribution of roughness `(α_x, α_y)` (α_x along `tangent`) around
    /// the normal `n`, `D(h) ≈ amplitude · A(h)` with `λ = 1/α_x²`, `μ = 1/α_y²` and
    /// `amplitude = 1/(π α_x α_y)`: the isotropic rule `D ≈ SG(2/α², 1/(πα²))` of
    /// [`super::sg::Sg::ggx_ndf`] in each direction (the two agree near the peak). Returns
    /// the lobe and its amplitude.
    pub fn ggx_ndf(n: DVec3, tangent: DVec3, alpha_x: f64, alpha_y: f64) -> Result<(Asg, f64), AsgError> {
        let lobe = Asg::new(n, tangent, 1.0 / (alpha_x * alpha_x), 1.0 / (alpha_y * alpha_y))?;
        Ok((lobe, 1.0 / (std::f64::consts::PI * alpha_x * alpha_y)))
    }

    /// The spherical warp of an NDF lobe (axis the normal) to the lobe of reflected
    /// directions for `o` (unit, away from the surface): the ASG about `r = 2(n·o)n − o` whose
    /// quadratic form is the NDF's carried through the warp's Jacobian at `h = n`.
    ///
    /// With `e1` the tangent in the plane of incidence and `e2 = n × e1`, moving `h` by `a e1
    /// + b e2` moves the reflected direction by `2a` along `u1` (in the plane, across `r`) and
    /// by `2 (n·o) b` along `e2`: the NDF's form `Q` in `(a, b)` becomes `J⁻ᵀ Q J⁻¹`,
    /// `J = diag(2, 2 n·o)`, whose eigenvectors are the warped lobe's tangent and bitangent.
    /// For an isotropic NDF of sharpness λ that is `(λ/4, λ/(4 (n·o)²))`, whose geometric mean
    /// is the isotropic warp's `λ/(4 n·o)` ([`super::sg::Sg::warp_ndf`]); the isotropic warp
    /// drops the stretch, which grows at grazing angles. `n·o` is clamped at 1e-4 in `J` as
    /// there (not in the axis). `None` for an NDF whose form does not survive the warp.
    pub fn warp_ndf(&self, o: DVec3) -> Option<Asg> {
        let n = self.z;
        let r = (2.0 * n.dot(o) * n - o).normalize_or(n);
        let no = n.dot(o).max(1e-4);
        let across = o - n.dot(o) * n;
        let e1 = if across.length() > 1e-9 { across.normalize() } else { self.x };
        let e2 = n.cross(e1);
        // The NDF's form in (e1, e2): λ (x·h)² + μ (y·h)² with x, y its frame's axes.
        let (xa, xb) = (self.x.dot(e1), self.x.dot(e2));
        let (ya, yb) = (self.y.dot(e1), self.y.dot(e2));
        let q11 = self.lambda * xa * xa + self.mu * ya * ya;
        let q12 = self.lambda * xa * xb + self.mu * ya * yb;
        let q22 = self.lambda * xb * xb + self.mu * yb * yb;
        // Through J⁻¹ = diag(1/2, 1/(2 n·o)), in the warped lobe's tangent plane (u1, e2).
        let (j1, j2) = (0.5, 0.5 / no);
        let u1 = (o.dot(e1) * n + n.dot(o) * e1).normalize_or(e1);
        Asg::from_form(r, u1, e2, [q11 * j1 * j1, q12 * j1 * j2, q22 * j2 * j2])
    }

    /// The lobe about `axis` whose exponent is `−(m11 s² + 2 m12 s t + m22 t²)` in the
    /// coordinates `(s, t)` along `e1`, `e2` (unit, across `axis`): its sharpnesses are the
    /// form's eigenvalues, its tangent the larger one's eigenvector. `None` unless the form is
    /// positive definite.
    fn from_form(axis: DVec3, e1: DVec3, e2: DVec3, [m11, m12, m22]: [f64; 3]) -> Option<Asg> {
        let mean = 0.5 * (m11 + m22);
        let half_gap = (0.25 * (m11 - m22) * (m11 - m22) + m12 * m12).sqrt();
        let (big, small) = (mean + half_gap, mean - half_gap);
        if small.is_nan() || small <= 0.0 {
            return None;
        }
        let (vx, vy) = if m12.abs() > 1e-300 {
            (m12, big - m11)
        } else if m11 >= m22 {
            (1.0, 0.0)
        } else {
            (0.0, 1.0)
        };
        Asg::new(axis, e1 * vx + e2 * vy, big, small).ok()
    }

    /// The product of this lobe with the SG `exp(λ_s (a·ω − 1))` (unit axis `a`), as
    /// `amplitude · A'(ω)` by Laplace's method (`laplace_product` below). (An ASG times an SG is
    /// not an ASG unless the axes agree; then this is exact to second order: `(λ + λ_s/2,
    /// μ + λ_s/2)`.) `None` when the product has no peak in the lobe's hemisphere or its
    /// curvature is not that of a lobe.
    pub fn product_with_sg(&self, a: DVec3, sharpness: f64) -> Option<(Asg, f64)> {
        laplace_product([LogFactor::of_asg(self), LogFactor::of_sg(a, sharpness)])
    }

    /// The product of two ASGs, as `amplitude · A'(ω)` by Laplace's method, like
    /// [`Asg::product_with_sg`]: what an anisotropic receiver's lobe times an anisotropic
    /// reflector's is in the chain.
    pub fn product(&self, other: &Asg) -> Option<(Asg, f64)> {
        laplace_product([LogFactor::of_asg(self), LogFactor::of_asg(other)])
    }

    /// The polygon `vertices` subtend, as oriented unit directions in the lobe's frame, clipped
    /// to its upper hemisphere (where the lobe lives): what every ASG integrator integrates
    /// over. Fewer than three vertices when nothing of it is there.
    pub fn upper_polygon(&self, vertices: &[DVec3]) -> Vec<DVec3> {
        let local: Vec<DVec3> = oriented_directions(vertices).iter().map(|&u| self.to_local(u)).collect();
        if local.len() < 3 {
            return Vec::new();
        }
        clip_upper(&local)
    }

    /// `v` (unit) in the lobe's frame.
    pub fn to_local(&self, v: DVec3) -> DVec3 {
        DVec3::new(v.dot(self.x), v.dot(self.y), v.dot(self.z))
    }

    /// `A(v)` for a unit `v`.
    pub fn eval(&self, v: DVec3) -> f64 {
        let l = self.to_local(v);
        if l.z <= 0.0 {
            return 0.0;
        }
        l.z * (-self.lambda * l.x * l.x - self.mu * l.y * l.y).exp()
    }

    /// `∫_{S²} A dω`.
    pub fn total(&self) -> f64 {
        let (lambda, mu) = (self.lambda, self.mu);
        if lambda == mu {
            return std::f64::consts::PI * phi1(lambda);
        }
        let f = move |phi: f64| {
            let (s, c) = phi.sin_cos();
            phi1(lambda * c * c + mu * s * s)
        };
        2.0 * adaptive(&f, 0.0, FRAC_PI_2, 1e-15 * std::f64::consts::PI * phi1(mu), 0)
    }

    /// The total by one 15-point Gauss–Kronrod panel, after `tan φ = √(λ/μ) tan ψ` turns
    /// `φ₁(k) dφ` into `(1 − e^{−k}) dψ / √(λμ)` with `k(ψ) = λμ / (μ cos²ψ + λ sin²ψ)`:
    ///
    /// `total = (2/√(λμ)) ∫₀^{π/2} (1 − e^{−k(ψ)}) dψ`,
    ///
    /// a smooth integrand in [0, 1] (exactly `π/√(λμ)` once `μ` is large). Within 2e-7 of
    /// [`Asg::total`] for μ/λ ≥ 0.05 (a test checks it); what the fitted methods, on the CPU and
    /// in WGSL, normalise by.
    pub fn total_fast(&self) -> f64 {
        let (lambda, mu) = (self.lambda, self.mu);
        if mu > SHARP_MU {
            // k(ψ) ≥ μ, so 1 − e^{−k} is 1 to rounding at every node: the panel's value.
            return std::f64::consts::PI / (lambda * mu).sqrt();
        }
        let f = |psi: f64| {
            let (s, c) = psi.sin_cos();
            -(-(lambda * mu / (mu * c * c + lambda * s * s))).exp_m1()
        };
        2.0 / (lambda * mu).sqrt() * super::exact::gauss_kronrod(&f, 0.0, FRAC_PI_2).0
    }

    /// `∫_P A dω` over the spherical polygon `vertices` subtend (points relative to the
    /// shading point, either winding, any distance, none at the origin), to about 1e-13 of
    /// the total.
    pub fn polygon_integral(&self, vertices: &[DVec3]) -> f64 {
        let upper = self.upper_polygon(vertices);
        if upper.len() < 3 {
            return 0.0;
        }
        let total = self.total();
        let n = upper.len();
        let sum: f64 = (0..n).map(|i| self.arc_integral(upper[i], upper[(i + 1) % n], 1e-14 * total)).sum();
        // A simple polygon gives a value in [0, total] to rounding; vertices that are not a
        // simple polygon (it crosses itself, or is not planar and winds twice) count some
        // directions twice or negatively, so, as for SGs (`method::integrate`), the result
        // is kept within what a part of the sphere can hold.
        sum.clamp(0.0, total)
    }

    /// `∫ (n_z / 2) φ₁(λx² + μy²) dt` along the great arc from local `a` to local `b`,
    /// parametrised from its circle's point nearest the axis and split there (where the
    /// integrand peaks).
    fn arc_integral(&self, a: DVec3, b: DVec3, tol: f64) -> f64 {
        let (a, b) = (a.normalize(), b.normalize());
        let c = a.cross(b);
        let sin_len = c.length();
        if sin_len.is_nan() || sin_len <= 0.0 {
            return 0.0;
        }
        let len = sin_len.atan2(a.dot(b));
        let n = c / sin_len;
        let m_z = (n.x * n.x + n.y * n.y).sqrt();
        let m = if m_z > 1e-12 { (DVec3::Z - n.z * n) / m_z } else { a };
        let e = n.cross(m);
        let tau_a = a.dot(e).atan2(a.dot(m));
        let (lambda, mu, nz) = (self.lambda, self.mu, n.z);
        let f = move |tau: f64| {
            let (s, co) = tau.sin_cos();
            let v = m * co + e * s;
            0.5 * nz * phi1(lambda * v.x * v.x + mu * v.y * v.y)
        };
        split_at_poles(&f, tau_a, tau_a + len, tol)
    }
}

/// One factor of a product by Laplace's method, as its logarithm
/// `c ln(z·ω) + s (z·ω − 1) − λ (x·ω)² − μ (y·ω)²`: an ASG is `c = 1, s = 0`; the SG
/// `exp(λ_s (a·ω − 1))` is `c = 0, s = λ_s, λ = μ = 0` about `z = a`.
#[derive(Clone, Copy, Debug)]
struct LogFactor {
    x: DVec3,
    y: DVec3,
    z: DVec3,
    cos_power: f64,
    linear: f64,
    lambda: f64,
    mu: f64,
}

impl LogFactor {
    fn of_asg(a: &Asg) -> LogFactor {
        LogFactor { x: a.x, y: a.y, z: a.z, cos_power: 1.0, linear: 0.0, lambda: a.lambda, mu: a.mu }
    }

    fn of_sg(axis: DVec3, sharpness: f64) -> LogFactor {
        LogFactor { x: axis, y: axis, z: axis, cos_power: 0.0, linear: sharpness, lambda: 0.0, mu: 0.0 }
    }

    /// How strongly it pulls the start of the search toward its axis.
    fn weight(&self) -> f64 {
        self.linear + 0.5 * (self.lambda + self.mu)
    }

    fn value(&self, w: DVec3) -> f64 {
        let z0 = self.z.dot(w);
        let cos = if self.cos_power != 0.0 { self.cos_power * z0.ln() } else { 0.0 };
        cos + self.linear * (z0 - 1.0) - self.lambda * self.x.dot(w).powi(2) - self.mu * self.y.dot(w).powi(2)
    }

    /// Its gradient and Hessian at `w` in the coordinates `(s, t)` of `ω = normalize(w + s e1 +
    /// t e2)`; `None` where `ln(z·ω)` is not defined.
    fn derivatives(&self, w: DVec3, e1: DVec3, e2: DVec3) -> Option<([f64; 2], [[f64; 2]; 2])> {
        let proj = |c: DVec3| (c.dot(w), [c.dot(e1), c.dot(e2)]);
        let (x0, x) = proj(self.x);
        let (y0, y) = proj(self.y);
        let (z0, z) = proj(self.z);
        if self.cos_power != 0.0 && z0 <= 1e-9 {
            return None;
        }
        // On the sphere, (c·ω) has gradient c_i and Hessian −(c·w) δ_ij at s = t = 0.
        let c_over = if self.cos_power != 0.0 { self.cos_power / z0 } else { 0.0 };
        let mut grad = [0.0; 2];
        let mut hess = [[0.0; 2]; 2];
        for i in 0..2 {
            grad[i] = (c_over + self.linear) * z[i] - 2.0 * self.lambda * x0 * x[i] - 2.0 * self.mu * y0 * y[i];
            for j in 0..2 {
                let d = if i == j { 1.0 } else { 0.0 };
                hess[i][j] = -(c_over + self.linear) * z0 * d
                    - c_over * z[i] * z[j] / z0
                    - 2.0 * self.lambda * (x[i] * x[j] - x0 * x0 * d)
                    - 2.0 * self.mu * (y[i] * y[j] - y0 * y0 * d);
            }
        }
        Some((grad, hess))
    }
}

/// The product of two lobes as `amplitude · A'(ω)` by Laplace's method: `A'` is centred on the
/// product's peak and has its curvature there. The log-product is maximised by Newton steps on
/// the tangent plane, where each factor's gradient and Hessian are closed forms
/// ([`LogFactor::derivatives`]); at the peak, `A'`'s own `ln(z'·ω) ≈ −(s² + t²)/2` is taken
/// out of `−H/2`, whose eigenvalues less ½ are `A'`'s sharpnesses. The first factor must be an
/// ASG. `None` when the product has no peak in the ASGs' hemispheres or its curvature is not
/// that of a lobe. Mirrored by `asg_product` in `wgsl/asg.wgsl`.
fn laplace_product(factors: [LogFactor; 2]) -> Option<(Asg, f64)> {
    let z = factors[0].z;
    let mut w = (factors[0].weight() * z + factors[1].weight() * factors[1].z).normalize_or(z);
    if w.dot(z) <= 1e-6 {
        w = z;
    }
    let mut frame = (w, w, w);
    let mut hess = [[0.0; 2]; 2];
    for _ in 0..8 {
        let (e1, e2) = super::frame::basis(w);
        let mut grad = [0.0; 2];
        hess = [[0.0; 2]; 2];
        for f in &factors {
            let (g, h) = f.derivatives(w, e1, e2)?;
            for i in 0..2 {
                grad[i] += g[i];
                for j in 0..2 {
                    hess[i][j] += h[i][j];
                }
            }
        }
        let det = hess[0][0] * hess[1][1] - hess[0][1] * hess[1][0];
        if !(det > 0.0 && hess[0][0] < 0.0) {
            return None;
        }
        // δ = −H⁻¹ g.
        let d1 = -(hess[1][1] * grad[0] - hess[0][1] * grad[1]) / det;
        let d2 = -(-hess[1][0] * grad[0] + hess[0][0] * grad[1]) / det;
        frame = (w, e1, e2);
        w = (w + d1 * e1 + d2 * e2).normalize();
        if (d1 * d1 + d2 * d2) < 1e-24 {
            break;
        }
    }
    let (peak, e1, e2) = frame;
    let form = [-0.5 * hess[0][0] - 0.5, -0.5 * hess[0][1], -0.5 * hess[1][1] - 0.5];
    let lobe = Asg::from_form(peak, e1, e2, form)?;
    Some((lobe, (factors[0].value(peak) + factors[1].value(peak)).exp()))
}

/// `(1 − e^{−q})/q`, accurate for small `q`.
fn phi1(q: f64) -> f64 {
    if q < 1e-8 {
        1.0 - 0.5 * q
    } else {
        -(-q).exp_m1() / q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accuracy::Rng;

    fn asg(lambda: f64, mu: f64) -> Asg {
        Asg::new(DVec3::new(0.2, 0.3, 1.0), DVec3::new(1.0, -0.4, 0.1), lambda, mu).unwrap()
    }

    #[test]
    fn rejects_bad_lobes_by_name() {
        let z = DVec3::Z;
        assert!(matches!(Asg::new(z, DVec3::X, f64::NAN, 1.0), Err(AsgError::BadSharpness(..))));
        assert!(matches!(Asg::new(z, DVec3::X, 0.0, 1.0), Err(AsgError::BadSharpness(..))));
        assert!(matches!(Asg::new(z, DVec3::X, 1.0, -1.0), Err(AsgError::BadSharpness(..))));
        assert_eq!(Asg::new(DVec3::ZERO, DVec3::X, 1.0, 1.0), Err(AsgError::BadAxis));
        assert_eq!(Asg::new(z, DVec3::new(0.0, 0.0, -3.0), 1.0, 1.0), Err(AsgError::BadTangent));
        assert_eq!(Asg::new(z, DVec3::ZERO, 1.0, 1.0), Err(AsgError::BadTangent));
        // The tangent is projected; a larger μ swaps the roles of the two axes.
        let a = Asg::new(z, DVec3::new(1.0, 0.0, 5.0), 4.0, 9.0).unwrap();
        assert!((a.x - DVec3::Y).length() < 1e-15 && (a.y + DVec3::X).length() < 1e-15);
        assert_eq!((a.lambda, a.mu), (9.0, 4.0));
        let v = DVec3::new(0.3, 0.2, 0.9).normalize();
        let b = Asg::new(z, DVec3::X, 4.0, 9.0).unwrap();
        assert!((a.eval(v) - b.eval(v)).abs() < 1e-15, "the same lobe");
    }

    #[test]
    fn total_matches_the_closed_form_and_monte_carlo() {
        for lambda in [0.5, 3.0, 40.0] {
            let iso = asg(lambda, lambda);
            let expected = std::f64::consts::PI * (1.0 - (-lambda).exp()) / lambda;
            assert!((iso.total() - expected).abs() < 1e-14 * expected);
            // The quadrature path, a hair away from isotropic.
            let near = asg(lambda, lambda * (1.0 - 1e-12));
            assert!((near.total() - expected).abs() < 1e-10 * expected);
        }
        // Large sharpness: the total tends to π / √(λμ).
        let sharp = asg(1e4, 1e3);
        let limit = std::f64::consts::PI / (1e4f64 * 1e3).sqrt();
        assert!((sharp.total() / limit - 1.0).abs() < 1e-3, "{} vs {limit}", sharp.total());
        let mut rng = Rng::new(5);
        let a = asg(6.0, 1.5);
        let n = 400_000;
        let mc = (0..n).map(|_| a.eval(rng.unit_vector())).sum::<f64>() * 4.0 * std::f64::consts::PI / n as f64;
        assert!((mc - a.total()).abs() < 4e-3 * a.total(), "{mc} vs {}", a.total());
    }

    #[test]
    fn the_fast_total_is_within_2e7_over_the_tables_range() {
        let mut worst = 0.0f64;
        for i in 0..=30 {
            let lambda = (-1.0 + 0.5 * i as f64).exp2();
            for j in 0..=8 {
                let mu = lambda * (0.05f64.log2() * (1.0 - j as f64 / 8.0)).exp2();
                let a = Asg::new(DVec3::Z, DVec3::X, lambda, mu).unwrap();
                worst = worst.max((a.total_fast() / a.total() - 1.0).abs());
            }
        }
        assert!(worst < 2e-7, "{worst:e}");
    }

    #[test]
    fn the_warped_ndf_is_stretched_as_the_jacobian_says_and_fits_better_than_the_isotropic_warp() {
        use crate::math::sg::Sg;
        let n = DVec3::new(0.1, -0.2, 1.0).normalize();
        let (t, _) = crate::math::frame::basis(n);
        // Isotropic: (λ/4, λ/(4 cos²θ)), the larger across the plane of incidence.
        let theta: f64 = 1.1;
        let e1 = t;
        let o = (n * theta.cos() + e1 * theta.sin()).normalize();
        let alpha = 0.05;
        let (ndf, _) = Asg::ggx_ndf(n, t, alpha, alpha).unwrap();
        let w = ndf.warp_ndf(o).unwrap();
        let lambda = 1.0 / (alpha * alpha);
        assert!((w.mu / (lambda / 4.0) - 1.0).abs() < 1e-9, "{}", w.mu);
        assert!((w.lambda / (lambda / (4.0 * theta.cos().powi(2))) - 1.0).abs() < 1e-9, "{}", w.lambda);
        assert!(w.x.dot(n.cross(e1)).abs() > 1.0 - 1e-9, "the sharper axis is across the plane of incidence");
        assert!((w.z - (2.0 * n.dot(o) * n - o).normalize()).length() < 1e-12);
        // Against the true warped lobe D(h(ω)), h = normalize(ω + o), over a grid around the
        // mirror direction, relative to its mass: the ASG's L1 error is below the isotropic SG
        // warp's, for an isotropic and an anisotropic NDF (measured: 0.39 against 0.60, and
        // 0.43 against 0.81; what is left is the Gaussian's tail against GGX's).
        let ggx = |h: DVec3, ax: f64, ay: f64, tx: DVec3| {
            let ty = n.cross(tx);
            let (x, y, z) = (h.dot(tx) / ax, h.dot(ty) / ay, h.dot(n));
            if z <= 0.0 {
                return 0.0;
            }
            1.0 / (std::f64::consts::PI * ax * ay * (x * x + y * y + z * z).powi(2))
        };
        let tx = (t + 0.7 * n.cross(t)).normalize();
        for (ax, ay) in [(0.05, 0.05), (0.04, 0.12)] {
            let (ndf, amp) = Asg::ggx_ndf(n, tx, ax, ay).unwrap();
            let warped = ndf.warp_ndf(o).unwrap();
            let sg = Sg::ggx_ndf(n, (ax * ay).sqrt()).warp_ndf(o);
            let (b1, b2) = (warped.x, warped.y);
            let reach = 4.0 / warped.mu.sqrt();
            let (mut e_asg, mut e_sg, mut mass) = (0.0, 0.0, 0.0);
            let m = 200;
            for i in 0..m {
                for j in 0..m {
                    let (p, q) = (
                        reach * (2.0 * (i as f64 + 0.5) / m as f64 - 1.0),
                        reach * (2.0 * (j as f64 + 0.5) / m as f64 - 1.0),
                    );
                    let v = (warped.z + p * b1 + q * b2).normalize();
                    let h = (v + o).normalize();
                    let truth = ggx(h, ax, ay, tx);
                    mass += truth;
                    e_asg += (amp * warped.eval(v) - truth).abs();
                    e_sg += (sg.eval(v) - truth).abs();
                }
            }
            let (e_asg, e_sg) = (e_asg / mass, e_sg / mass);
            eprintln!("α ({ax}, {ay}): ASG warp L1 {e_asg:.3}, SG warp {e_sg:.3}");
            assert!(e_asg < 0.8 * e_sg, "α ({ax}, {ay}): ASG warp L1 {e_asg:.3}, SG warp {e_sg:.3}");
        }
    }

    /// `∫ f dω` over the cap θ < 0.6 about z, by the midpoint rule on a 1200² grid in (θ, φ).
    fn cap_integral(f: impl Fn(DVec3) -> f64) -> f64 {
        let n = 1200;
        let mut sum = 0.0;
        for i in 0..n {
            let theta = (i as f64 + 0.5) / n as f64 * 0.6;
            for j in 0..n {
                let phi = (j as f64 + 0.5) / n as f64 * std::f64::consts::TAU;
                let v = DVec3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos());
                sum += f(v) * theta.sin() * 0.6 / n as f64 * std::f64::consts::TAU / n as f64;
            }
        }
        sum
    }

    #[test]
    fn the_product_with_an_sg_is_a_lobe_at_its_peak() {
        // Coaxial: (λ + λ_s/2, μ + λ_s/2) about the common axis, amplitude 1.
        let a = Asg::new(DVec3::Z, DVec3::X, 40.0, 6.0).unwrap();
        let (p, amp) = a.product_with_sg(DVec3::Z, 10.0).unwrap();
        assert!((p.lambda - 45.0).abs() < 1e-9 && (p.mu - 11.0).abs() < 1e-9, "{p:?}");
        assert!((amp - 1.0).abs() < 1e-12 && (p.z - DVec3::Z).length() < 1e-12);
        // Off axis: the approximation's integral against the product's over the cap that holds both.
        for (lambda, mu, ls, off) in
            [(200.0, 40.0, 80.0, 0.1), (60.0, 60.0, 300.0, 0.08), (500.0, 30.0, 150.0, 0.05f64)]
        {
            let a = Asg::new(DVec3::Z, DVec3::new(1.0, 0.3, 0.0), lambda, mu).unwrap();
            let axis = DVec3::new(off.sin() * 0.6, off.sin() * 0.8, off.cos());
            let (p, amp) = a.product_with_sg(axis, ls).unwrap();
            let exact = cap_integral(|v| a.eval(v) * (ls * (axis.dot(v) - 1.0)).exp());
            let approx = amp * cap_integral(|v| p.eval(v));
            // Measured: 1.0016, 1.0017, 1.0015.
            assert!((approx / exact - 1.0).abs() < 0.005, "λ {lambda} μ {mu} λ_s {ls}: {approx} vs {exact}");
        }
    }

    #[test]
    fn the_product_of_two_asgs_is_a_lobe_at_its_peak() {
        // Coaxial and aligned: the sharpnesses add, plus ½ each for the second cosine.
        let a = Asg::new(DVec3::Z, DVec3::X, 40.0, 6.0).unwrap();
        let b = Asg::new(DVec3::Z, DVec3::X, 10.0, 3.0).unwrap();
        let (p, amp) = a.product(&b).unwrap();
        assert!((p.lambda - 50.5).abs() < 1e-9 && (p.mu - 9.5).abs() < 1e-9, "{p:?}");
        assert!((amp - 1.0).abs() < 1e-12);
        // Crossed tangents and off axis, against the product's integral over the cap.
        for (l1, m1, l2, m2, off) in [(200.0, 20.0, 80.0, 8.0, 0.1), (60.0, 10.0, 300.0, 30.0, 0.05f64)] {
            let a = Asg::new(DVec3::Z, DVec3::X, l1, m1).unwrap();
            let axis = DVec3::new(off.sin() * 0.6, off.sin() * 0.8, off.cos());
            let b = Asg::new(axis, DVec3::new(0.3, 1.0, 0.0), l2, m2).unwrap();
            let (p, amp) = a.product(&b).unwrap();
            let exact = cap_integral(|v| a.eval(v) * b.eval(v));
            let approx = amp * cap_integral(|v| p.eval(v));
            assert!((approx / exact - 1.0).abs() < 0.01, "{l1} {m1} x {l2} {m2}: {approx} vs {exact}");
        }
    }

    #[test]
    fn polygon_integral_agrees_with_monte_carlo_and_adds_up() {
        let mut rng = Rng::new(11);
        for (lambda, mu) in [(2.0, 2.0), (8.0, 1.0), (40.0, 6.0), (300.0, 20.0)] {
            let a = asg(lambda, mu);
            // A quad around a point near the axis, seen from the shading point at the origin.
            let w = 1.0 / lambda.sqrt();
            let centre = (a.z + 0.6 * w * a.x - 0.4 * w * a.y).normalize();
            let (u, v) = (centre.cross(DVec3::Z).normalize(), centre.cross(centre.cross(DVec3::Z)).normalize());
            let s = (1.5 * w).min(0.6);
            let quad =
                [centre - s * u - s * v, centre + s * u - s * v, centre + 1.3 * s * u + s * v, centre - s * u + s * v];
            let exact = a.polygon_integral(&quad);
            // Monte Carlo over the quad's plane, by area, with the solid-angle Jacobian.
            let n = 200_000;
            let normal = (quad[1] - quad[0]).cross(quad[3] - quad[0]).normalize();
            let mut sum = 0.0;
            let mut sum2 = 0.0;
            let tri = [(quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])];
            let areas: Vec<f64> = tri.iter().map(|(a, b, c)| 0.5 * (*b - *a).cross(*c - *a).length()).collect();
            let total_area: f64 = areas.iter().sum();
            for _ in 0..n {
                let k = if rng.uniform() * total_area < areas[0] { 0 } else { 1 };
                let (ta, tb, tc) = tri[k];
                let (mut r1, mut r2) = (rng.uniform(), rng.uniform());
                if r1 + r2 > 1.0 {
                    (r1, r2) = (1.0 - r1, 1.0 - r2);
                }
                let p = ta + r1 * (tb - ta) + r2 * (tc - ta);
                let d2 = p.length_squared();
                let w = p.normalize();
                let f = a.eval(w) * normal.dot(w).abs() / d2 * total_area;
                sum += f;
                sum2 += f * f;
            }
            let mean = sum / n as f64;
            let sigma = ((sum2 / n as f64 - mean * mean) / n as f64).sqrt();
            assert!(
                sigma < 0.01 * mean,
                "λ {lambda}: the Monte Carlo estimate must be sharp enough to test ({mean} ± {sigma})"
            );
            assert!((exact - mean).abs() < 4.0 * sigma, "λ {lambda} μ {mu}: exact {exact}, MC {mean} ± {sigma}");
            // Much of the lobe, not a sliver of it.
            assert!(exact > 0.05 * a.total(), "λ {lambda}: {exact} of {}", a.total());
            // Split into its two triangles: the parts add up to the whole.
            let parts =
                a.polygon_integral(&[quad[0], quad[1], quad[2]]) + a.polygon_integral(&[quad[0], quad[2], quad[3]]);
            assert!((parts - exact).abs() < 1e-12 * a.total(), "λ {lambda}: {parts} vs {exact}");
            // Either winding.
            let reversed: Vec<DVec3> = quad.iter().rev().copied().collect();
            assert!((a.polygon_integral(&reversed) - exact).abs() < 1e-14 * a.total());
        }
    }

    #[test]
    fn a_polygon_around_the_hemisphere_holds_the_whole_lobe() {
        // The plane z = 1, as a square of half-side 1e7, subtends all but 1e-7 of the upper
        // hemisphere, where the whole lobe is.
        for (lambda, mu) in [(1.0, 0.5), (30.0, 3.0), (1e4, 600.0)] {
            let a = Asg::new(DVec3::Z, DVec3::X, lambda, mu).unwrap();
            let h = 1e7;
            let square =
                [DVec3::new(-h, -h, 1.0), DVec3::new(h, -h, 1.0), DVec3::new(h, h, 1.0), DVec3::new(-h, h, 1.0)];
            let whole = a.polygon_integral(&square);
            assert!((whole / a.total() - 1.0).abs() < 1e-6, "λ {lambda} μ {mu}: {whole} of {}", a.total());
            // And a polygon straddling the horizon is clipped to it: its lower part adds nothing.
            let tilted = [
                DVec3::new(-1.0, -1.0, -0.5),
                DVec3::new(1.0, -1.0, -0.5),
                DVec3::new(1.0, 1.0, 0.8),
                DVec3::new(-1.0, 1.0, 0.8),
            ];
            let v = a.polygon_integral(&tilted);
            assert!(v >= 0.0 && v <= a.total());
        }
    }

    #[test]
    fn isotropic_lobes_do_not_depend_on_the_tangent() {
        let quad = [
            DVec3::new(0.1, -0.2, 1.0),
            DVec3::new(0.4, -0.1, 1.0),
            DVec3::new(0.3, 0.3, 1.0),
            DVec3::new(-0.1, 0.2, 1.0),
        ];
        let a = Asg::new(DVec3::Z, DVec3::X, 12.0, 12.0).unwrap().polygon_integral(&quad);
        let b = Asg::new(DVec3::Z, DVec3::new(1.0, 1.0, 0.0), 12.0, 12.0).unwrap().polygon_integral(&quad);
        assert!((a - b).abs() < 1e-14, "{a} vs {b}");
    }
}
