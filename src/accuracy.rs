//! Random integration cases on the scale of the lobe, for `bench-accuracy` and the tests.
//!
//! A deterministic generator (SplitMix64), so every run sees the same triangles.

use crate::math::asg::Asg;
use crate::math::frame;
use crate::math::polygon::Case;
use glam::DVec3;
use std::f64::consts::PI;

/// The λ bands accuracy is reported in.
pub const BANDS: [(f64, f64); 4] = [(0.5, 2.0), (2.0, 10.0), (10.0, 100.0), (100.0, 1e4)];

/// SplitMix64 (Steele et al. 2014): tiny, fast, and good enough for test geometry.
pub struct Rng(u64);

impl Rng {
    /// A generator whose state starts at `seed`: the same seed gives the same sequence.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    /// The next 64 uniformly distributed bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// Log-uniform in [lo, hi): uniform in `ln x`; both bounds must be positive.
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.range(lo.ln(), hi.ln()).exp()
    }

    /// A standard normal sample (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u = 1.0 - self.uniform();
        (-2.0 * u.ln()).sqrt() * (2.0 * PI * self.uniform()).cos()
    }

    /// A direction uniformly distributed on the unit sphere.
    pub fn unit_vector(&mut self) -> DVec3 {
        let z = self.range(-1.0, 1.0);
        let phi = self.range(0.0, 2.0 * PI);
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    }
}

/// A random triangle for a lobe of sharpness λ with a random axis. Most are on the lobe's
/// scale `1/√λ` (centred within a few widths of the axis, sized 0.2–3 widths); one in
/// seven is large (0.3–1.4 rad across, anywhere on the sphere). Winding is random and
/// vertices sit at random distances (0.1–10).
pub fn random_triangle(rng: &mut Rng, lambda: f64) -> Case {
    let axis = rng.unit_vector();
    let (t, b) = frame::basis(axis);
    let to_world = |v: DVec3| t * v.x + b * v.y + axis * v.z;
    let width = (1.0 / lambda.sqrt()).min(1.5);
    let (centre, radius) = if rng.uniform() < 1.0 / 7.0 {
        (rng.unit_vector(), rng.range(0.3, 1.4))
    } else {
        let theta = (1.5 * width * rng.normal().abs()).min(PI);
        let phi = rng.range(0.0, 2.0 * PI);
        let c = DVec3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos());
        (c, (width * rng.log_uniform(0.2, 3.0)).min(1.4))
    };
    let vertices = triangle_around(rng, centre, radius, to_world);
    // The axis is passed un-normalised on purpose: Case::new must normalise it.
    Case::new(lambda, axis * rng.log_uniform(0.5, 2.0), vertices).expect("generated cases are valid")
}

/// Three vertices within `radius` (rad) of the local direction `centre`, at random distances
/// (0.1–10) from the shading point, taken to the world by `to_world`.
fn triangle_around(rng: &mut Rng, centre: DVec3, radius: f64, to_world: impl Fn(DVec3) -> DVec3) -> Vec<DVec3> {
    let (ct, cb) = frame::basis(centre);
    (0..3)
        .map(|_| {
            let phi = rng.range(0.0, 2.0 * PI);
            let r = radius.tan() * rng.range(0.5, 1.0);
            let dir = (centre + (ct * phi.cos() + cb * phi.sin()) * r).normalize();
            to_world(dir) * rng.log_uniform(0.1, 10.0)
        })
        .collect()
}

/// `count` cases per band, λ log-uniform in the band.
pub fn band_cases(seed: u64, band: (f64, f64), count: usize) -> Vec<Case> {
    let mut rng = Rng::new(seed);
    (0..count)
        .map(|_| {
            let lambda = rng.log_uniform(band.0, band.1);
            random_triangle(&mut rng, lambda)
        })
        .collect()
}

/// The anisotropy bands `bench-accuracy --lobe asg` reports, in μ/λ (the last closed).
pub const ASG_RATIO_BANDS: [(f64, f64); 3] = [(0.05, 0.2), (0.2, 0.5), (0.5, 1.0)];

/// A random triangle for an ASG of sharpness λ along a random tangent and μ across it, with
/// a random axis: as [`random_triangle`], on the lobe's scales `1/√λ` and `1/√μ` (centred
/// within a few widths of the axis along each, sized 0.2–3 of their geometric mean; one in
/// seven large and anywhere).
pub fn random_asg_triangle(rng: &mut Rng, lambda: f64, mu: f64) -> (Asg, Vec<DVec3>) {
    let axis = rng.unit_vector();
    let (t, b) = frame::basis(axis);
    let phi = rng.range(0.0, 2.0 * PI);
    let tangent = t * phi.cos() + b * phi.sin() + axis * rng.range(-1.0, 1.0);
    let asg = Asg::new(axis * rng.log_uniform(0.5, 2.0), tangent, lambda, mu).expect("generated lobes are valid");
    let to_world = |v: DVec3| asg.x * v.x + asg.y * v.y + asg.z * v.z;
    let (wx, wy) = ((1.0 / lambda.sqrt()).min(1.5), (1.0 / mu.sqrt()).min(1.5));
    let (centre, radius) = if rng.uniform() < 1.0 / 7.0 {
        (rng.unit_vector(), rng.range(0.3, 1.4))
    } else {
        let (x, y) = (1.5 * wx * rng.normal(), 1.5 * wy * rng.normal());
        let c = DVec3::new(x.clamp(-3.0, 3.0), y.clamp(-3.0, 3.0), 1.0).normalize();
        (c, ((wx * wy).sqrt() * rng.log_uniform(0.2, 3.0)).min(1.4))
    };
    (asg, triangle_around(rng, centre, radius, to_world))
}

/// `count` ASG cases for a λ band and an anisotropy band, both log-uniform.
pub fn asg_band_cases(seed: u64, band: (f64, f64), ratio: (f64, f64), count: usize) -> Vec<(Asg, Vec<DVec3>)> {
    let mut rng = Rng::new(seed);
    (0..count)
        .map(|_| {
            let lambda = rng.log_uniform(band.0, band.1);
            let mu = lambda * rng.log_uniform(ratio.0, ratio.1);
            random_asg_triangle(&mut rng, lambda, mu)
        })
        .collect()
}

/// RMS and maximum of a list of errors.
pub fn rms_max(errors: &[f64]) -> (f64, f64) {
    if errors.is_empty() {
        return (0.0, 0.0);
    }
    let rms = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
    (rms, errors.iter().fold(0.0f64, |m, e| m.max(*e)))
}
