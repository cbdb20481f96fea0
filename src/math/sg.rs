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

/// The exponent past which the chain counts an SG as nothing: `e^−20 = 2e-9` of its amplitude,
/// below what f32 resolves in a sum that holds the lobe's own integral (`SG_NEGLIGIBLE` in
/// `wgsl/sg.wgsl`).
pub const NEGLIGIBLE_EXPONENT: f64 = 20.0;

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

    /// Whether the SG is below `e^−NEGLIGIBLE_EXPONENT` of its amplitude over the whole cap of
    /// unit axis `m` and cosine radius `cap_cos` (a radius under 90°; never for a larger one):
    /// the cap's point nearest the axis lies at `θ − r` from it, and there `λ(1 − cos(θ − r))`
    /// exceeds the exponent. The chain leaves out an integral over a polygon such a cap holds
    /// (`sg_negligible_in_cap`).
    pub fn negligible_in_cap(&self, m: DVec3, cap_cos: f64) -> bool {
        let c = self.axis.dot(m);
        if cap_cos <= 0.0 || c >= cap_cos {
            return false;
        }
        let nearest = c * cap_cos + ((1.0 - c * c).max(0.0) * (1.0 - cap_cos * cap_cos).max(0.0)).sqrt();
        self.sharpness * (1.0 - nearest) > NEGLIGIBLE_EXPONENT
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

    /// Wherever `negligible_in_cap` says so, the SG is below `e^−20` of its amplitude at every
    /// point of the cap (its rim and inside, sampled), and it does say so for lobes far off.
    #[test]
    fn negligible_in_cap_holds_over_the_cap() {
        let mut rng = crate::accuracy::Rng::new(41);
        let mut fired = 0;
        for _ in 0..2000 {
            let sg = Sg::new(rng.unit_vector(), rng.log_uniform(1.0, 1e4), 1.0);
            let m = rng.unit_vector();
            let radius = rng.range(0.0, 0.5 * PI);
            if !sg.negligible_in_cap(m, radius.cos()) {
                continue;
            }
            fired += 1;
            // The cap's point nearest the axis, where the bound is tight, then points inside.
            let toward = (sg.axis - sg.axis.dot(m) * m).normalize();
            let nearest = radius.cos() * m + radius.sin() * toward;
            assert!(sg.eval(nearest) <= (-NEGLIGIBLE_EXPONENT).exp() * (1.0 + 1e-9), "{sg:?} at {nearest}");
            let (t, b) = crate::math::frame::basis(m);
            for _ in 0..64 {
                let (theta, phi) = (radius * rng.uniform().sqrt(), rng.range(0.0, 2.0 * PI));
                let v = theta.sin() * (phi.cos() * t + phi.sin() * b) + theta.cos() * m;
                assert!(sg.eval(v) <= (-NEGLIGIBLE_EXPONENT).exp() * (1.0 + 1e-9), "{sg:?} at {v}");
            }
        }
        assert!(fired > 200, "the test reached too few negligible lobes: {fired}");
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
