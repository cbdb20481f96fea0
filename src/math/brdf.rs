//! Surface reflection, in f64: Lambert plus GGX with separable Smith masking and Schlick's
//! Fresnel. The mirror of `wgsl/brdf.wgsl`, function for function; the GGX LTC fit, the
//! receiver chain's mirror and the tests all take their BRDF from here.

use glam::DVec3;
use std::f64::consts::PI;

/// The grid factor of Schlick's Fresnel: `F90 = saturate(F90_PER_F0 · mean(F0))` (as in Unreal
/// Engine 4), so that `F0 = 0` (MTL `Ks 0 0 0`) means no specular reflection even at grazing
/// angles. `BRDF_F90_PER_F0` in `wgsl/brdf.wgsl`.
pub const F90_PER_F0: f64 = 50.0;

/// Schlick's grazing reflectance `F90 = saturate(50 · mean(F0))` (`brdf_f90`).
pub fn f90(f0: DVec3) -> f64 {
    (F90_PER_F0 * (f0.x + f0.y + f0.z) / 3.0).clamp(0.0, 1.0)
}

/// Schlick's Fresnel `F0 + (F90 − F0)(1 − cos θ_d)^5` (`brdf_schlick`).
pub fn schlick(f0: DVec3, cos_d: f64) -> DVec3 {
    let m = 1.0 - cos_d.clamp(0.0, 1.0);
    f0 + (DVec3::splat(f90(f0)) - f0) * m.powi(5)
}

/// GGX NDF `D(h)` at `cos θ_h = n_h` (`brdf_ggx_d`).
pub fn ggx_d(n_h: f64, alpha: f64) -> f64 {
    let a2 = alpha * alpha;
    let d = n_h * n_h * (a2 - 1.0) + 1.0;
    a2 / (PI * d * d)
}

/// Smith G1 for GGX (`brdf_smith_g1`), with its clamp of `n·v` at 1e-4.
pub fn smith_g1(n_v: f64, alpha: f64) -> f64 {
    let c = n_v.max(1e-4);
    let a2 = alpha * alpha;
    2.0 * c / (c + (a2 + (1.0 - a2) * c * c).sqrt())
}

/// Separable Smith masking–shadowing `G1(l) G1(v)` (`brdf_smith_g2`).
pub fn smith_g2(n_l: f64, n_v: f64, alpha: f64) -> f64 {
    smith_g1(n_l, alpha) * smith_g1(n_v, alpha)
}

/// `f_spec(i, o) cos θ_i` with F = 1, for unit `i`, `o` in the receiver frame; zero below
/// either horizon.
pub fn spec_cos(i: DVec3, o: DVec3, alpha: f64) -> f64 {
    if i.z <= 0.0 || o.z <= 0.0 {
        return 0.0;
    }
    let h = (i + o).normalize();
    ggx_d(h.z.max(0.0), alpha) * smith_g1(i.z, alpha) * smith_g1(o.z, alpha) / (4.0 * o.z)
}

/// Samples a half vector from the distribution of visible normals for view `o` (unit,
/// `o.z > 0`), Heitz 2018 ("Sampling the GGX Distribution of Visible Normals", JCGT 7(4)),
/// from `(u1, u2) ∈ [0, 1)²`. Its density is [`vndf_pdf`].
pub fn sample_vndf(o: DVec3, alpha: f64, u1: f64, u2: f64) -> DVec3 {
    let vh = DVec3::new(alpha * o.x, alpha * o.y, o.z).normalize();
    let lensq = vh.x * vh.x + vh.y * vh.y;
    let t1 = if lensq > 0.0 { DVec3::new(-vh.y, vh.x, 0.0) / lensq.sqrt() } else { DVec3::X };
    let t2 = vh.cross(t1);
    let r = u1.sqrt();
    let phi = 2.0 * PI * u2;
    let p1 = r * phi.cos();
    let mut p2 = r * phi.sin();
    let s = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - s) * (1.0 - p1 * p1).sqrt() + s * p2;
    let nh = p1 * t1 + p2 * t2 + (1.0 - p1 * p1 - p2 * p2).max(0.0).sqrt() * vh;
    DVec3::new(alpha * nh.x, alpha * nh.y, nh.z.max(0.0)).normalize()
}

/// Density (per solid angle of the reflected direction `i = reflect(o, h)`) of
/// [`sample_vndf`]: `G1(o) D(h) / (4 cos θ_o)`, `h = normalize(i + o)` (zero if `h.z ≤ 0`).
pub fn vndf_pdf(i: DVec3, o: DVec3, alpha: f64) -> f64 {
    let h = i + o;
    let len = h.length();
    if h.z.is_nan() || h.z <= 0.0 {
        return 0.0;
    }
    ggx_d(h.z / len, alpha) * smith_g1(o.z, alpha) / (4.0 * o.z)
}

/// `2 (o·h) h − o`.
pub fn reflect(o: DVec3, h: DVec3) -> DVec3 {
    2.0 * o.dot(h) * h - o
}

/// `f(l, v) · (n·l)` for unit `n`, `l`, `v`: Lambert plus GGX, zero below either horizon
/// (`brdf_eval_cos`).
pub fn eval_cos(n: DVec3, l: DVec3, v: DVec3, albedo: DVec3, f0: DVec3, alpha: f64) -> DVec3 {
    let (n_l, n_v) = (n.dot(l), n.dot(v));
    if n_l <= 0.0 || n_v <= 0.0 {
        return DVec3::ZERO;
    }
    let h = (l + v).normalize();
    let spec = ggx_d(n.dot(h).max(0.0), alpha) * smith_g2(n_l, n_v, alpha) / (4.0 * n_v);
    albedo * (n_l / PI) + schlick(f0, h.dot(v)) * spec
}
