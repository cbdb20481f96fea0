//! The white furnace: light arriving along any direction on any material of albedo 1 leaves
//! in all at most what arrived (`src/math/brdf.rs`, the coupled diffuse term). The BRDF is
//! integrated over the outgoing hemisphere by quadrature: the specular part over half
//! vectors (dense near the normal, where sharp lobes live), the diffuse part over directions.

use glam::DVec3;
use sgltc::math::brdf::{eval_cos, reflect, spec_albedo};
use std::f64::consts::PI;

/// `∫ f(i, o) cos θ_o dω_o` for light along `i` (unit, `i.z > 0`), split into the specular
/// and the diffuse parts.
fn reflected(i: DVec3, albedo: f64, f0: DVec3, alpha: f64) -> (DVec3, DVec3) {
    let n = DVec3::Z;
    let spec_only = |o: DVec3| eval_cos(n, o, i, DVec3::ZERO, f0, alpha);
    // Specular: o = reflect(i, h), dω_o = 4 (i·h) dω_h, h on a grid with θ = (π/2) s².
    let (nu, nphi) = (1200, 256);
    let mut spec = DVec3::ZERO;
    for a in 0..nu {
        let s = (a as f64 + 0.5) / nu as f64;
        let theta = 0.5 * PI * s * s;
        let dtheta = PI * s / nu as f64;
        for b in 0..nphi {
            let phi = 2.0 * PI * (b as f64 + 0.5) / nphi as f64;
            let h = DVec3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos());
            let i_h = i.dot(h);
            if i_h <= 0.0 {
                continue;
            }
            let o = reflect(i, h);
            if o.z <= 0.0 {
                continue;
            }
            let d_omega_h = theta.sin() * dtheta * 2.0 * PI / nphi as f64;
            spec += spec_only(o) * 4.0 * i_h * d_omega_h;
        }
    }
    // Diffuse: the whole BRDF minus its specular part, midpoint rule in (cos θ, φ).
    let (nc, np) = (400, 64);
    let mut diffuse = DVec3::ZERO;
    for a in 0..nc {
        let c = (a as f64 + 0.5) / nc as f64;
        let sin = (1.0 - c * c).sqrt();
        for b in 0..np {
            let phi = 2.0 * PI * (b as f64 + 0.5) / np as f64;
            let o = DVec3::new(sin * phi.cos(), sin * phi.sin(), c);
            let d = eval_cos(n, o, i, DVec3::splat(albedo), f0, alpha) - spec_only(o);
            diffuse += d * (2.0 * PI / (nc * np) as f64);
        }
    }
    (spec, diffuse)
}

#[test]
fn no_material_reflects_more_than_it_receives() {
    let f0s = [DVec3::ZERO, DVec3::splat(0.04), DVec3::new(0.45, 0.08, 0.05), DVec3::splat(0.7), DVec3::splat(1.0)];
    let mut worst: (f64, String) = (0.0, String::new());
    for f0 in f0s {
        for alpha in [0.03, 0.1, 0.25, 0.5, 1.0] {
            for cos_i in [1.0f64, 0.7, 0.3, 0.08] {
                let i = DVec3::new((1.0 - cos_i * cos_i).sqrt(), 0.0, cos_i);
                let (spec, diffuse) = reflected(i, 1.0, f0, alpha);
                let total = spec + diffuse;
                let case = format!("F0 {f0}, α {alpha}, cos θ_i {cos_i}: specular {spec}, diffuse {diffuse}");
                if total.max_element() > worst.0 {
                    worst = (total.max_element(), case.clone());
                }
                // The diffuse weight takes the table's albedo for the lobe's: between the
                // table's columns at grazing incidence on sharp lobes it is up to 0.6% low
                // (α 0.03, θ_i 85°: 1.006 in all).
                assert!(total.max_element() <= 1.0 + 7e-3, "reflects more than it receives: {case}");
                // What the specular lobe leaves, the diffuse term takes (up to the same errors):
                // the sum is 1 where the table's albedo is the lobe's.
                let e = spec_albedo(f0, alpha, cos_i);
                assert!(
                    (diffuse - (DVec3::ONE - e)).abs().max_element() < 2e-2,
                    "diffuse {diffuse} vs 1 − E {}: {case}",
                    DVec3::ONE - e
                );
                assert!((spec - e).abs().max_element() < 2e-2, "specular {spec} vs the table's E {e}: {case}");
            }
        }
    }
    println!("most reflected: {} ({})", worst.0, worst.1);
}

#[test]
fn without_a_specular_lobe_the_diffuse_term_is_lambert() {
    for cos_i in [1.0f64, 0.5, 0.1] {
        let i = DVec3::new((1.0 - cos_i * cos_i).sqrt(), 0.0, cos_i);
        let (spec, diffuse) = reflected(i, 0.8, DVec3::ZERO, 0.3);
        assert_eq!(spec, DVec3::ZERO);
        assert!((diffuse - DVec3::splat(0.8)).abs().max_element() < 1e-4, "{diffuse}");
    }
}
