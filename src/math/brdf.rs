//! Surface reflection, in f64: GGX with separable Smith masking and Schlick's Fresnel, and a
//! diffuse term coupled to it so that no surface reflects more than it receives. The mirror
//! of `wgsl/brdf.wgsl`, function for function; the GGX LTC fit, the receiver chain's mirror
//! and the tests all take their BRDF from here.
//!
//! # The coupled diffuse term
//!
//! Lambert plus GGX added without coupling reflects up to `ρ + E(μ)`, more than 1 for a
//! bright glossy paint (the default scene's red wall sent 1.17 of its red light). The
//! diffuse term is therefore that of Kelemen and Szirmay-Kalos (2001), weighted by what the
//! specular lobe leaves on both sides:
//!
//! `f_d(i, o) = (ρ/π) (1 − E(μ_i)) (1 − E(μ_o)) / (1 − Ē)`,
//!
//! with `E(μ) = F0 (n1 − n2) + F90 n2` the GGX lobe's directional albedo per channel (the
//! moments `n1`, `n2` of the fitted GGX LTC table, interpolated; [`GgxTable::albedo`]) and
//! `Ē = 2 ∫ E(μ) μ dμ` its mean. It is reciprocal, and light arriving along `i` leaves
//! `E(μ_i) + ρ (1 − E(μ_i)) ≤ 1` in all (`tests/white_furnace.rs`); with `F0 = 0` it is
//! Lambert. An anisotropic lobe's `E` is taken as the isotropic one of roughness `√(α_t α)`.
//!
//! [`GgxTable::albedo`]: super::ggx_table::GgxTable::albedo

use super::ggx_table::embedded_table;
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

/// The GGX lobe's directional albedo `E(μ)` per channel at `cos θ = cos`, with Schlick's
/// Fresnel (`brdf_spec_albedo`): `F0 (n1 − n2) + F90 n2` from the fitted table.
pub fn spec_albedo(f0: DVec3, alpha: f64, cos: f64) -> DVec3 {
    let [a, b] = embedded_table().albedo(alpha, cos);
    f0 * a + DVec3::splat(f90(f0) * b)
}

/// `Ē = 2 ∫ E(μ) μ dμ` per channel, the lobe's hemispherical albedo (`brdf_spec_albedo_mean`).
pub fn spec_albedo_mean(f0: DVec3, alpha: f64) -> DVec3 {
    let [a, b] = embedded_table().albedo_average(alpha);
    f0 * a + DVec3::splat(f90(f0) * b)
}

/// Bounds on the cosine-weighted means of the GGX table's two albedo parts over all its rows,
/// `(Ā, B̄)`: the cut's BRDF bound (`CULL_ALBEDO_MEANS` in `wgsl/cull.wgsl`, a pass that binds
/// no tables) takes `1 − Ē ≥ 1 − F0 Ā − F90 B̄`. A test checks both against the table.
pub const ALBEDO_MEAN_BOUNDS: [f64; 2] = [0.96, 0.05];

/// What the coupled diffuse term sends out along `cos θ_o` relative to a Lambert surface of
/// the same exitance, `(1 − E(μ_o)) / (1 − Ē)` (`brdf_diffuse_exitance`); zero where the
/// specular lobe takes everything.
pub fn diffuse_exitance(f0: DVec3, alpha: f64, cos_o: f64) -> DVec3 {
    let rest = DVec3::ONE - spec_albedo_mean(f0, alpha);
    let out = DVec3::ONE - spec_albedo(f0, alpha, cos_o);
    DVec3::select(rest.cmpgt(DVec3::splat(1e-6)), out / rest.max(DVec3::splat(1e-6)), DVec3::ZERO)
}

/// The largest [`diffuse_exitance`] over all directions, per channel (`brdf_diffuse_exitance_peak`):
/// the albedo is linear in `v` between the table's columns, so the largest is at a column.
pub fn diffuse_exitance_peak(f0: DVec3, alpha: f64) -> DVec3 {
    let t = embedded_table();
    (0..t.view_count).map(|j| diffuse_exitance(f0, alpha, t.cos_at(j))).fold(DVec3::ZERO, DVec3::max)
}

/// The coupled diffuse term's factor on Lambert's `ρ/π` for light arriving at `cos θ_i` and
/// leaving at `cos θ_o`: `(1 − E(μ_i)) (1 − E(μ_o)) / (1 − Ē)` (`brdf_diffuse_coupling`).
pub fn diffuse_coupling(f0: DVec3, alpha: f64, cos_i: f64, cos_o: f64) -> DVec3 {
    (DVec3::ONE - spec_albedo(f0, alpha, cos_i)) * diffuse_exitance(f0, alpha, cos_o)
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

/// Anisotropic GGX NDF `D(h)` for unit `h` in the tangent frame (x the tangent, z the normal),
/// roughness `alpha_t` along the tangent and `alpha_b` across it (`brdf_ggx_d_aniso`): `1 /
/// (π α_t α_b ((h_x/α_t)² + (h_y/α_b)² + h_z²)²)`, [`ggx_d`] when the two agree.
pub fn ggx_d_aniso(h: DVec3, alpha_t: f64, alpha_b: f64) -> f64 {
    if h.z <= 0.0 {
        return 0.0;
    }
    let q = (h.x / alpha_t).powi(2) + (h.y / alpha_b).powi(2) + h.z * h.z;
    1.0 / (PI * alpha_t * alpha_b * q * q)
}

/// Smith G1 of anisotropic GGX for unit `v` in the tangent frame (`brdf_smith_g1_aniso`):
/// [`smith_g1`] with `α² sin²θ` replaced by `α_t² v_x² + α_b² v_y²`, and the same clamp.
pub fn smith_g1_aniso(v: DVec3, alpha_t: f64, alpha_b: f64) -> f64 {
    let c = v.z.max(1e-4);
    2.0 * c / (c + ((alpha_t * v.x).powi(2) + (alpha_b * v.y).powi(2) + c * c).sqrt())
}

/// `f(l, v) · (n·l)` of the coupled diffuse term plus anisotropic GGX for unit `n`, `l`, `v` and the unit
/// tangent `t` (across `n`), zero below either horizon (`brdf_eval_cos_aniso`).
#[allow(clippy::too_many_arguments)]
pub fn eval_cos_aniso(
    n: DVec3,
    t: DVec3,
    l: DVec3,
    v: DVec3,
    albedo: DVec3,
    f0: DVec3,
    alpha_t: f64,
    alpha_b: f64,
) -> DVec3 {
    let (n_l, n_v) = (n.dot(l), n.dot(v));
    if n_l <= 0.0 || n_v <= 0.0 {
        return DVec3::ZERO;
    }
    let b = n.cross(t);
    let local = |w: DVec3| DVec3::new(w.dot(t), w.dot(b), w.dot(n));
    let h = (l + v).normalize();
    let g = smith_g1_aniso(local(l), alpha_t, alpha_b) * smith_g1_aniso(local(v), alpha_t, alpha_b);
    let spec = ggx_d_aniso(local(h), alpha_t, alpha_b) * g / (4.0 * n_v);
    let kd = diffuse_coupling(f0, (alpha_t * alpha_b).sqrt(), n_l, n_v);
    albedo * kd * (n_l / PI) + schlick(f0, h.dot(v)) * spec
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

/// The GGX part of `f(l, v) · (n·l)` for unit `n`, `l`, `v`, zero below either horizon
/// (`brdf_spec_eval_cos`).
pub fn spec_eval_cos(n: DVec3, l: DVec3, v: DVec3, f0: DVec3, alpha: f64) -> DVec3 {
    let (n_l, n_v) = (n.dot(l), n.dot(v));
    if n_l <= 0.0 || n_v <= 0.0 {
        return DVec3::ZERO;
    }
    let h = (l + v).normalize();
    let spec = ggx_d(n.dot(h).max(0.0), alpha) * smith_g2(n_l, n_v, alpha) / (4.0 * n_v);
    schlick(f0, h.dot(v)) * spec
}

/// How far an isotropic receiver's GGX · cos, of roughness at most `alpha_max`, can be below
/// its peak `F90 / (4 π α² n·o)` toward a direction whose angle from the view's mirror
/// direction has cosine `cos_gap`, in both forms the chain takes it:
/// - the true GGX: the half vector is at least half that angle from the normal (reflecting
///   the view about `h` moves the reflected direction at most twice as fast as `h`), and
///   `D(θ)/D(0) ≤ 1 / (sin²θ/α² + cos²θ)²`, which grows with α;
/// - its warped SG, of sharpness `1/(2α² n·o) ≥ 1/(2α²)` about that direction.
///
/// The cut's BRDF bound (`cull_spec_falloff` in `wgsl/cull.wgsl`): a cluster far from every
/// receiver's mirror direction can send a glossy tile only its diffuse part and this share
/// of its GGX peak.
pub fn spec_falloff_bound(cos_gap: f64, alpha_max: f64) -> f64 {
    let a2 = alpha_max * alpha_max;
    let s2 = 0.5 * (1.0 - cos_gap);
    let ggx = 1.0 / (s2 / a2 + 1.0 - s2);
    let sg = ((cos_gap - 1.0) / (2.0 * a2)).exp();
    (ggx * ggx).max(sg)
}

/// `f(l, v) · (n·l)` for unit `n`, `l`, `v`: the coupled diffuse term plus GGX, zero below
/// either horizon (`brdf_eval_cos`).
pub fn eval_cos(n: DVec3, l: DVec3, v: DVec3, albedo: DVec3, f0: DVec3, alpha: f64) -> DVec3 {
    let (n_l, n_v) = (n.dot(l), n.dot(v));
    if n_l <= 0.0 || n_v <= 0.0 {
        return DVec3::ZERO;
    }
    albedo * diffuse_coupling(f0, alpha, n_l, n_v) * (n_l / PI) + spec_eval_cos(n, l, v, f0, alpha)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_albedo_mean_bounds_hold_for_the_table_and_match_the_cut() {
        let t = embedded_table();
        for i in 0..t.alpha_count {
            let m = t.row_albedo_average(i);
            assert!(m[0] <= ALBEDO_MEAN_BOUNDS[0] && m[1] <= ALBEDO_MEAN_BOUNDS[1], "row {i}: {m:?}");
        }
        let [a, b] = ALBEDO_MEAN_BOUNDS;
        let line = format!("const CULL_ALBEDO_MEANS: vec2f = vec2f({a}, {b});");
        assert!(include_str!("../../wgsl/cull.wgsl").contains(&line), "wgsl/cull.wgsl should hold {line}");
    }

    proptest::proptest! {
        /// The cut's falloff bounds both the GGX and its warped SG: for any view, direction
        /// and roughness up to `alpha_max`, each is at most the peak (taken at the receiver's
        /// own α, F90 = 1) times the falloff at the direction's angle from the mirror direction.
        #[test]
        fn the_falloff_bounds_the_ggx_and_its_warped_sg(
            cos_o in 0.05f64..1.0, phi_o in 0.0f64..6.3,
            cos_w in 0.0f64..1.0, phi_w in 0.0f64..6.3,
            alpha in 0.02f64..1.0, wider in 0.0f64..1.0,
        ) {
            let dir = |c: f64, p: f64| DVec3::new((1.0 - c * c).sqrt() * p.cos(), (1.0 - c * c).sqrt() * p.sin(), c);
            let (n, o, w) = (DVec3::Z, dir(cos_o, phi_o), dir(cos_w, phi_w));
            let alpha_max = alpha + wider * (1.0 - alpha);
            let peak = 1.0 / (4.0 * PI * alpha * alpha * cos_o);
            let bound = peak * spec_falloff_bound(w.dot(reflect(o, n)), alpha_max) * (1.0 + 1e-9);
            let ggx = spec_eval_cos(n, w, o, DVec3::ONE, alpha).x;
            let sg = super::super::sg::Sg::ggx_ndf(n, alpha).warp_ndf(o).eval(w) / (4.0 * cos_o);
            proptest::prop_assert!(ggx <= bound, "GGX {ggx} over the bound {bound}");
            proptest::prop_assert!(sg <= bound, "warped SG {sg} over the bound {bound}");
        }
    }

    #[test]
    fn the_falloff_is_one_at_the_mirror_direction_and_falls_away_from_it() {
        assert!((spec_falloff_bound(1.0, 0.1) - 1.0).abs() < 1e-12);
        assert!(spec_falloff_bound(0.9, 0.1) < 0.05);
        assert!((spec_falloff_bound(-1.0, 1.0) - 1.0).abs() < 1e-12, "α = 1: no falloff");
        let line = "fn cull_spec_falloff(cos_gap: f32, alpha_max: f32) -> f32 {";
        assert!(include_str!("../../wgsl/cull.wgsl").contains(line), "wgsl/cull.wgsl should hold {line}");
    }

    #[test]
    fn anisotropic_ggx_is_isotropic_ggx_when_the_roughnesses_agree() {
        let (n, t) = (DVec3::Z, DVec3::X);
        let (l, v) = (DVec3::new(0.3, -0.5, 0.8).normalize(), DVec3::new(-0.2, 0.4, 0.9).normalize());
        let (albedo, f0) = (DVec3::new(0.2, 0.3, 0.4), DVec3::splat(0.6));
        let iso = eval_cos(n, l, v, albedo, f0, 0.3);
        let aniso = eval_cos_aniso(n, t, l, v, albedo, f0, 0.3, 0.3);
        assert!((iso - aniso).abs().max_element() < 1e-12 * iso.max_element(), "{iso} vs {aniso}");
        assert!((smith_g1_aniso(v, 0.3, 0.3) - smith_g1(v.z, 0.3)).abs() < 1e-12);
    }

    #[test]
    fn anisotropic_ggx_projects_to_unit_area_and_stretches_along_the_tangent() {
        // ∫ D(h) h_z dω = 1, by the midpoint rule in (cos θ, φ) on a grid dense near the pole.
        let (at, ab) = (0.5, 0.1);
        let (nu, nphi) = (4000, 256);
        let mut sum = 0.0;
        for i in 0..nu {
            // θ = (π/2) s², so that the sharp peak gets many cells.
            let s0 = (i as f64 + 0.5) / nu as f64;
            let theta = 0.5 * PI * s0 * s0;
            let dtheta = PI * s0 / nu as f64;
            for j in 0..nphi {
                let phi = 2.0 * PI * (j as f64 + 0.5) / nphi as f64;
                let h = DVec3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos());
                sum += ggx_d_aniso(h, at, ab) * h.z * theta.sin() * dtheta * 2.0 * PI / nphi as f64;
            }
        }
        assert!((sum - 1.0).abs() < 1e-3, "projected area {sum}");
        let tilt = |d: DVec3| ggx_d_aniso((DVec3::Z + 0.2 * d).normalize(), at, ab);
        assert!(tilt(DVec3::X) > 10.0 * tilt(DVec3::Y), "rougher along the tangent: slower falloff there");
    }
}
