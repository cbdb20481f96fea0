//! Spherical Gaussians: `G(v; μ, λ, c) = c · exp(λ (μ·v − 1))`.
//!
//! The closed forms of docs/method.md §1 that the interreflection chain is built from: products,
//! sphere integrals, and SG stand-ins for the clamped cosine and the GGX distribution.

use glam::DVec3;
use std::f64::consts::PI;

/// A spherical Gaussian lobe with unit `axis`, `sharpness` λ ≥ 0 and `amplitude` c.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sg {
    /// Unit lobe axis μ.
    pub axis: DVec3,
    /// Sharpness λ ≥ 0.
    pub sharpness: f64,
    /// Amplitude c, the value on the axis.
    pub amplitude: f64,
}

/// `∫_{S²} exp(λ(μ·v − 1)) dv = 2π/λ · (1 − e^{−2λ})`: the SG's total, the paper's
/// normalisation, and the unit in which all integration errors are reported.
pub fn lobe_total(lambda: f64) -> f64 {
    if lambda < 1e-8 {
        // 4π (1 − λ + …): avoids 0/0 for λ → 0.
        return 4.0 * PI * (1.0 - lambda);
    }
    -2.0 * PI * (-2.0 * lambda).exp_m1() / lambda
}

impl Sg {
    /// The SG with these parameters, as given (the axis is not normalised).
    pub fn new(axis: DVec3, sharpness: f64, amplitude: f64) -> Self {
        Self { axis, sharpness, amplitude }
    }

    /// The SG's value `c · exp(λ(μ·v − 1))` in direction `v` (unit).
    pub fn eval(&self, v: DVec3) -> f64 {
        self.amplitude * (self.sharpness * (self.axis.dot(v) - 1.0)).exp()
    }

    /// Integral over the whole sphere.
    pub fn integral(&self) -> f64 {
        self.amplitude * lobe_total(self.sharpness)
    }

    /// The product of two SGs is an SG: `u = λ1 μ1 + λ2 μ2`, `λ = |u|`, `μ = u/|u|`,
    /// `c = c1 c2 e^{|u| − λ1 − λ2}`.
    pub fn product(&self, other: &Sg) -> Sg {
        let u = self.axis * self.sharpness + other.axis * other.sharpness;
        let lambda = u.length();
        let axis = if lambda > 0.0 { u / lambda } else { self.axis };
        let amplitude = self.amplitude * other.amplitude * (lambda - self.sharpness - other.sharpness).exp();
        Sg::new(axis, lambda, amplitude)
    }

    /// `max(n·v, 0) ≈ 1.17 · exp(2.133 (n·v − 1))`.
    pub fn clamped_cosine(n: DVec3) -> Sg {
        Sg::new(n, 2.133, 1.17)
    }

    /// GGX distribution of roughness α around normal `n`: `D(h) ≈ SG(h; n, 2/α², 1/(πα²))`.
    pub fn ggx_ndf(n: DVec3, alpha: f64) -> Sg {
        let a2 = alpha * alpha;
        Sg::new(n, 2.0 / a2, 1.0 / (PI * a2))
    }

    /// Spherical warp of an NDF lobe (axis `n`) to the lobe of reflected directions for
    /// incident direction `d` (pointing away from the surface): `μ_w = 2(n·d)n − d`,
    /// `λ_w = λ_D / (4|n·d|)`, `c_w = c_D`.
    pub fn warp_ndf(&self, d: DVec3) -> Sg {
        let n = self.axis;
        let nd = n.dot(d);
        let axis = (2.0 * nd * n - d).normalize_or(n);
        Sg::new(axis, self.sharpness / (4.0 * nd.abs().max(1e-4)), self.amplitude)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lobe_total_limits() {
        assert!((lobe_total(1e-12) - 4.0 * PI).abs() < 1e-9);
        assert!((lobe_total(1e4) - 2.0 * PI / 1e4).abs() < 1e-15);
        let l: f64 = 3.0;
        assert!((lobe_total(l) - 2.0 * PI / l * (1.0 - (-2.0 * l).exp())).abs() < 1e-14);
    }

    #[test]
    fn product_evaluates_as_pointwise_product() {
        let a = Sg::new(DVec3::new(0.0, 0.6, 0.8), 5.0, 2.0);
        let b = Sg::new(DVec3::new(0.6, 0.0, 0.8), 12.0, 0.5);
        let p = a.product(&b);
        for v in [DVec3::Z, DVec3::X, DVec3::new(0.3, 0.3, 0.9).normalize()] {
            assert!((p.eval(v) - a.eval(v) * b.eval(v)).abs() < 1e-12 * a.eval(v).max(1e-300));
        }
    }
}
