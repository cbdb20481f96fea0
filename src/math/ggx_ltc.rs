//! The exact-tool path for a **glossy receiver lit by a diffuse reflector triangle**: a
//! uniform polygonal light integrated against the GGX BRDF through a fitted LTC table
//! (Heitz et al. 2016, "Real-Time Polygonal-Light Shading with Linearly Transformed
//! Cosines"). No SG is involved: the reflector's outgoing radiance is constant over the
//! triangle, so the receiver's glossy term is `L · ∫_P f_spec cos dω`, which this module
//! evaluates. `wgsl/ggx_ltc.wgsl` is its f32 mirror; the table is fitted by `sgltc-fit`
//! (`fit/src/ggx.rs`, never copied from Heitz's published data).
//!
//! The BRDF is the project's (`wgsl/brdf.wgsl`): `f_spec = D·G1(i)·G1(o) / (4 cos θ_i cos θ_o)`
//! with the GGX `D` and separable Smith `G1`. Per grid cell (α, θ_o) the table holds an LTC
//! `D_M` fitted to the normalised lobe `p(ω) = f_spec(ω, o) cos θ_ω / n1` (Fresnel factored
//! out), and two moments:
//! - `n1 = ∫_{H+} f_spec cos dω` (F = 1), the directional albedo;
//! - `n2 = ∫_{H+} f_spec cos (1 − cos θ_d)^5 dω` (`θ_d` between ω and the half vector),
//!
//! so that with Schlick's Fresnel `F = F0 + (F90 − F0)(1 − cos θ_d)^5` (F90 = saturate(50 ·
//! mean F0), `brdf_schlick`), `∫_P f_spec F cos dω ≈ (F0 (n1 − n2) + F90 n2) · ∫_P D_M / u`.
//! `u = ∫_{H+} D_M` is the mass of the fitted lobe above the receiver's horizon (the fit
//! leaks a little below it, where `p` is zero); dividing by it makes the integral over the
//! whole hemisphere exactly `n1 F` (energy exact for large reflectors).//!
//! The table and its format: [`super::ggx_table`]; the BRDF: [`super::brdf`].

use super::brdf::f90;
use super::ggx_table::{embedded_table, GgxTable};
use super::ltc::clipped_integral;
use super::polygon::{clip_upper, local_polygon};
/// Re-exported so that `sgltc-fit`, which has no `glam` dependency of its own, can name them.
pub use glam::{DMat3, DVec3};
use std::f64::consts::PI;

/// `∫_P f_spec F cos dω` (RGB) with `table`: see [`polygon_integral`].
pub fn polygon_integral_with(
    table: &GgxTable,
    poly_receiver_frame: &[DVec3],
    o_local: DVec3,
    alpha: f64,
    f0: DVec3,
) -> DVec3 {
    if o_local.z <= 0.0 || poly_receiver_frame.len() < 3 {
        return DVec3::ZERO;
    }
    let l = table.lookup(alpha, o_local.z / o_local.length());
    let e = ltc_polygon_integral(poly_receiver_frame, o_local, l.minv);
    (f0 * (l.s1 - l.s2) + DVec3::splat(f90(f0) * l.s2)) * e
}

/// `∫_P f_spec F cos dω` (RGB) for the GGX BRDF of roughness `alpha` and Schlick F0 `f0`,
/// from the embedded table.
///
/// - `poly_receiver_frame`: the polygon's vertices relative to the shading point, in the
///   receiver's frame (z = the normal), at any distance, in either winding, **not**
///   necessarily clipped: the part below the receiver's horizon is clipped off here. A
///   polygon whose plane holds the shading point gives zero.
/// - `o_local`: the direction to the viewer in the same frame (any azimuth; need not be
///   unit length); zero is returned for `o_local.z ≤ 0`.
///
/// Steps: the polygon is rotated about z so that `o` lies in the xz-plane (`o.x ≥ 0`), the
/// frame of the table's `M⁻¹`; clipped to the receiver's hemisphere; transformed by `M⁻¹`;
/// clipped again at `z = 0` (the LTC lobe's own horizon, which `M⁻¹` moves) and its clamped
/// cosine integral taken (`ltc::clipped_integral(·, 1)`).
pub fn polygon_integral(poly_receiver_frame: &[DVec3], o_local: DVec3, alpha: f64, f0: DVec3) -> DVec3 {
    polygon_integral_with(embedded_table(), poly_receiver_frame, o_local, alpha, f0)
}

/// `∫_P D_M dω` over the part of `P` above the receiver's horizon, for the LTC `minv` of
/// the frame in which `o_local` lies in the xz-plane (see [`polygon_integral`]).
pub fn ltc_polygon_integral(poly_receiver_frame: &[DVec3], o_local: DVec3, minv: [f64; 4]) -> f64 {
    let unit = local_polygon(DVec3::Z, poly_receiver_frame);
    if unit.is_empty() {
        return 0.0;
    }
    let (c, s) = azimuth(o_local);
    let rotated: Vec<DVec3> = unit.iter().map(|v| DVec3::new(c * v.x + s * v.y, c * v.y - s * v.x, v.z)).collect();
    let clipped = clip_upper(&rotated);
    let transformed: Vec<DVec3> = clipped.iter().map(|&v| apply_minv(minv, v)).collect();
    clipped_integral(&transformed, 1.0)
}

/// `(cos φ, sin φ)` of the azimuth of `o` (`(1, 0)` at normal incidence).
pub fn azimuth(o: DVec3) -> (f64, f64) {
    let r = (o.x * o.x + o.y * o.y).sqrt();
    if r > 0.0 {
        (o.x / r, o.y / r)
    } else {
        (1.0, 0.0)
    }
}

/// `M⁻¹ v` for `minv = [m00, m02, m20, m22]` (and `m11 = 1`).
pub fn apply_minv(minv: [f64; 4], v: DVec3) -> DVec3 {
    DVec3::new(minv[0] * v.x + minv[1] * v.z, v.y, minv[2] * v.x + minv[3] * v.z)
}

/// The full `M⁻¹`.
pub fn minv_matrix(minv: [f64; 4]) -> DMat3 {
    DMat3::from_cols(DVec3::new(minv[0], 0.0, minv[2]), DVec3::Y, DVec3::new(minv[1], 0.0, minv[3]))
}

/// The normalised LTC density `D_M(ω)` for unit `ω` (zero where `M⁻¹ω` is below the
/// horizon): `D_o(M⁻¹ω / |M⁻¹ω|) · det M⁻¹ / |M⁻¹ω|³`.
pub fn ltc_density(minv: [f64; 4], w: DVec3) -> f64 {
    let m = apply_minv(minv, w);
    let det = minv[0] * minv[3] - minv[1] * minv[2];
    let l2 = m.length_squared();
    if m.z <= 0.0 {
        0.0
    } else {
        m.z * det / (PI * l2 * l2)
    }
}

/// `∫_{H+} D_M dω`: the mass of the LTC above the receiver's horizon, as the LTC integral
/// of the four upper octant triangles.
pub fn upper_mass(minv: [f64; 4]) -> f64 {
    let mut total = 0.0;
    for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
        // Counter-clockwise seen from outside.
        let (a, b) = if sx * sy > 0.0 {
            (DVec3::new(sx, 0.0, 0.0), DVec3::new(0.0, sy, 0.0))
        } else {
            (DVec3::new(0.0, sy, 0.0), DVec3::new(sx, 0.0, 0.0))
        };
        let face = [apply_minv(minv, a), apply_minv(minv, b), apply_minv(minv, DVec3::Z)];
        total += clipped_integral(&face, 1.0);
    }
    total
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::accuracy::Rng;
    use crate::math::brdf::{reflect, sample_vndf, schlick, smith_g1, spec_cos, vndf_pdf};
    use crate::math::ggx_table::GgxTable;

    fn view(cos_o: f64, azimuth: f64) -> DVec3 {
        let s = (1.0 - cos_o * cos_o).sqrt();
        DVec3::new(s * azimuth.cos(), s * azimuth.sin(), cos_o)
    }

    /// `∫_T f_spec F cos dω` over the spherical triangle `tri` (counter-clockwise, in the
    /// receiver frame), by visible-normal sampling on an `n × n` midpoint grid:
    /// `∫ f cos F = E[G1(i) F 1_T(i)]`. Error ~ n^{-3/2} of n1 (the indicator's edge).
    fn brute_force(tri: &[DVec3; 3], o: DVec3, alpha: f64, f0: DVec3, n: usize) -> DVec3 {
        let normals = [tri[0].cross(tri[1]), tri[1].cross(tri[2]), tri[2].cross(tri[0])];
        let mut sum = DVec3::ZERO;
        for a in 0..n {
            for b in 0..n {
                let h = sample_vndf(o, alpha, (a as f64 + 0.5) / n as f64, (b as f64 + 0.5) / n as f64);
                let i = reflect(o, h);
                if i.z > 0.0 && normals.iter().all(|m| m.dot(i) >= 0.0) {
                    sum += smith_g1(i.z, alpha) * schlick(f0, o.dot(h));
                }
            }
        }
        sum / (n * n) as f64
    }

    fn random_triangle(rng: &mut Rng) -> [DVec3; 3] {
        // A centre in the upper hemisphere (some near the horizon), a size up to ~1 rad.
        let z = 1.0 - rng.uniform() * 1.05;
        let phi = 2.0 * PI * rng.uniform();
        let s = (1.0 - z * z).max(0.0).sqrt();
        let centre = DVec3::new(s * phi.cos(), s * phi.sin(), z);
        let size = 0.05 + 0.9 * rng.uniform();
        let (t, b) = crate::math::frame::basis(centre);
        let mut v = [DVec3::ZERO; 3];
        for (k, vk) in v.iter_mut().enumerate() {
            let ang = 2.0 * PI * (k as f64 + 0.3 * rng.uniform()) / 3.0;
            *vk = (centre + size * (1.0 + 0.5 * rng.uniform()) * (ang.cos() * t + ang.sin() * b)).normalize();
        }
        v
    }

    #[test]
    fn upper_hemisphere_integrates_to_n1() {
        // The four upper octant faces tile the hemisphere; F0 = 1 gives F = 1. At grid
        // points the result is n1 to rounding (the table divides by the lobe's mass above
        // the horizon); between them it is the interpolated n1/u times the interpolated
        // lobe's mass, close to the interpolated n1.
        let t = embedded_table();
        let hemisphere = |alpha: f64, cos_o: f64| {
            let o = view(cos_o, 0.7);
            let mut total = DVec3::ZERO;
            for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
                let face = [DVec3::new(sx, 0.0, 0.0), DVec3::new(0.0, sy, 0.0), DVec3::Z];
                total += polygon_integral(&face, o, alpha, DVec3::ONE);
            }
            assert!((total.x - total.z).abs() < 1e-15 && (total.x - total.y).abs() < 1e-15);
            (total.x - t.lookup(alpha, cos_o).n1).abs() / t.lookup(alpha, cos_o).n1
        };
        for (i, j) in [(0, 0), (0, 31), (10, 20), (20, 31), (31, 5)] {
            let err = hemisphere(t.alpha_at(i), t.cos_at(j));
            assert!(err < 1e-12, "cell ({i}, {j}): relative error {err}");
        }
        let mut rng = Rng::new(3);
        let mut worst = 0.0f64;
        for _ in 0..50 {
            let alpha = (t.sqrt_alpha_min() + (1.0 - t.sqrt_alpha_min()) * rng.uniform()).powi(2);
            let err = hemisphere(alpha, 0.05 + 0.95 * rng.uniform());
            assert!(err < 2e-3, "alpha {alpha}: relative error {err}");
            worst = worst.max(err);
        }
        eprintln!("hemisphere between grid points: max |∫ − n1| / n1 = {worst:.2e}");
    }

    /// A triangle around `centre` (unit), of angular radius about `size`, randomly turned.
    fn triangle_around(rng: &mut Rng, centre: DVec3, size: f64) -> [DVec3; 3] {
        let (t, b) = crate::math::frame::basis(centre);
        let turn = 2.0 * PI * rng.uniform();
        let mut v = [DVec3::ZERO; 3];
        for (k, vk) in v.iter_mut().enumerate() {
            let ang = turn + 2.0 * PI * (k as f64 + 0.3 * rng.uniform()) / 3.0;
            let r = size.tan() * (0.7 + 0.6 * rng.uniform());
            *vk = (centre + r * (ang.cos() * t + ang.sin() * b)).normalize();
        }
        v
    }

    /// Compares with brute force; returns (error / n1, relative error, cell L1).
    fn compare(t: &GgxTable, tri: &[DVec3; 3], o: DVec3, alpha: f64, f0: DVec3) -> (f64, f64, f64) {
        let ltc = polygon_integral(tri, o, alpha, f0);
        // Reversed winding gives the same.
        let rev = [tri[2], tri[1], tri[0]];
        assert!((polygon_integral(&rev, o, alpha, f0) - ltc).abs().max_element() < 1e-14);
        let reference = brute_force(tri, o, alpha, f0, 800);
        let n1 = t.lookup(alpha, o.z).n1;
        let err = (ltc - reference).abs().max_element();
        (err / n1, err / reference.max_element().max(1e-300), cell_l1_near(t, alpha, o.z))
    }

    #[test]
    fn matches_brute_force_on_random_triangles() {
        // The error of any region is at most ½ ∫|D_M − p| (plus the mass leaked below the
        // horizon and the interpolation error): the tolerance is that bound, with the
        // largest L1 of the four cells around (α, θ_o), plus 2e-3 for interpolation and
        // the brute force's own error.
        let t = embedded_table();
        let mut rng = Rng::new(7);
        let (mut worst, mut sum2, mut worst_rel) = (0.0f64, 0.0, 0.0f64);
        let count = 48;
        for case in 0..count {
            let alpha = (t.sqrt_alpha_min() + (1.0 - t.sqrt_alpha_min()) * rng.uniform()).powi(2);
            let cos_o = 0.08 + 0.92 * rng.uniform();
            let o = view(cos_o, 2.0 * PI * rng.uniform());
            // Even cases: anywhere, any size (some across the horizon); odd cases: on the
            // lobe's peak (the mirror direction), on the lobe's scale.
            let tri = if case % 2 == 0 {
                random_triangle(&mut rng)
            } else {
                let mirror = DVec3::new(-o.x, -o.y, o.z);
                let size = (2.0 * alpha * (0.5 + rng.uniform())).min(1.0);
                triangle_around(&mut rng, mirror, size)
            };
            let f0 = if case % 4 < 2 { DVec3::ONE } else { DVec3::new(0.04, 0.5, 0.9) };
            let (err, rel, l1) = compare(t, &tri, o, alpha, f0);
            eprintln!(
                "case {case}: alpha {alpha:.3} cos_o {cos_o:.3} err/n1 {err:.2e} rel {rel:.2e} (cell L1 {l1:.3})"
            );
            assert!(err <= 0.5 * l1 + 2e-3, "case {case}: err/n1 {err} for cell L1 {l1}");
            sum2 += err * err;
            worst = worst.max(err);
            if case % 2 == 1 {
                worst_rel = worst_rel.max(rel);
            }
        }
        eprintln!(
            "random triangles: RMS err/n1 {:.2e}, max {worst:.2e}; on the peak: max relative {worst_rel:.2e}",
            (sum2 / count as f64).sqrt()
        );
    }

    fn cell_l1_near(t: &GgxTable, alpha: f64, cos_o: f64) -> f64 {
        let (i, _, j, _) = t.locate(alpha, cos_o);
        [(i, j), (i, j + 1), (i + 1, j), (i + 1, j + 1)].iter().map(|&(a, b)| t.cell(a, b).l1).fold(0.0, f64::max)
    }

    #[test]
    fn vndf_pdf_integrates_to_one() {
        // Σ over a grid of G1(i) 1(i.z > 0) estimates n1 ≤ 1; the pdf's own total is 1.
        let o = view(0.4, 0.3);
        let alpha = 0.35;
        let n = 300;
        let mut total = 0.0;
        // Integrate the pdf over the sphere in (cos θ, φ).
        for a in 0..n {
            for b in 0..2 * n {
                let z = -1.0 + 2.0 * (a as f64 + 0.5) / n as f64;
                let phi = PI * (b as f64 + 0.5) / n as f64;
                let s = (1.0 - z * z).sqrt();
                let i = DVec3::new(s * phi.cos(), s * phi.sin(), z);
                total += vndf_pdf(i, o, alpha) * (2.0 / n as f64) * (PI / n as f64);
            }
        }
        assert!((total - 1.0).abs() < 2e-3, "{total}");
    }

    #[test]
    fn sampling_agrees_with_direct_quadrature() {
        // The visible-normal sampler (used by the fit's moments and the brute force) against
        // a plain (cos θ, φ) midpoint rule of f_spec cos, for a lobe broad enough for it.
        let t = embedded_table();
        let (i, j) = (20, 12);
        let (alpha, cos_o) = (t.alpha_at(i), t.cos_at(j));
        let o = view(cos_o, 0.0);
        let tri = [
            DVec3::new(-0.5, -0.3, 0.8).normalize(),
            DVec3::new(0.1, -0.2, 1.0).normalize(),
            DVec3::new(-0.3, 0.5, 0.7).normalize(),
        ];
        let normals = [tri[0].cross(tri[1]), tri[1].cross(tri[2]), tri[2].cross(tri[0])];
        let n = 1000;
        let (mut hemi, mut part) = (0.0, 0.0);
        for a in 0..n {
            for b in 0..2 * n {
                let z = (a as f64 + 0.5) / n as f64;
                let phi = PI * (b as f64 + 0.5) / n as f64;
                let s = (1.0 - z * z).sqrt();
                let w = DVec3::new(s * phi.cos(), s * phi.sin(), z);
                let v = spec_cos(w, o, alpha) * (1.0 / n as f64) * (PI / n as f64);
                hemi += v;
                if normals.iter().all(|m| m.dot(w) >= 0.0) {
                    part += v;
                }
            }
        }
        let n1 = t.cell(i, j).n1;
        assert!((hemi - n1).abs() < 1e-5 * n1, "n1: quadrature {hemi} vs table {n1}");
        let sampled = brute_force(&tri, o, alpha, DVec3::ONE, 800).x;
        assert!((sampled - part).abs() < 2e-4 * n1, "triangle: sampled {sampled} vs quadrature {part}");
    }

    #[test]
    fn clipping_matches_wgsl_order_and_degenerate_is_zero() {
        let poly = [DVec3::new(0.0, -0.5, 1.0), DVec3::new(1.0, 0.3, -0.5), DVec3::new(-1.0, 0.3, -0.5)];
        let c = clip_upper(&poly);
        assert_eq!(c.len(), 3);
        assert!(c.iter().all(|v| v.z >= 0.0));
        let flat = [DVec3::X, DVec3::Y, -DVec3::X];
        assert_eq!(polygon_integral(&flat, DVec3::Z, 0.3, DVec3::ONE), DVec3::ZERO);
        let below = [DVec3::new(0.1, 0.0, -1.0), DVec3::new(0.0, 0.1, -1.0), DVec3::new(-0.1, -0.1, -1.0)];
        assert_eq!(polygon_integral(&below, DVec3::Z, 0.3, DVec3::ONE), DVec3::ZERO);
    }
}
