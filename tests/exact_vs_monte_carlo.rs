//! The exact integrator agrees with an independent estimate: Monte Carlo with directions
//! drawn from the SG itself, counting those inside the spherical triangle.

use glam::DVec3;
use sgltc::accuracy::{random_triangle, Rng};
use sgltc::math::exact;
use sgltc::math::frame;
use sgltc::math::sg::lobe_total;
use std::f64::consts::PI;

/// Draws ω ∝ exp(λ(μ·ω − 1)) in the lobe frame (μ = ẑ) by inverting the CDF of z.
fn sample_sg(rng: &mut Rng, lambda: f64) -> DVec3 {
    let xi = rng.uniform();
    let z = (1.0 + (-xi * -(-2.0 * lambda).exp_m1()).ln_1p() / lambda).clamp(-1.0, 1.0);
    let phi = 2.0 * PI * rng.uniform();
    let r = (1.0 - z * z).max(0.0).sqrt();
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

#[test]
fn exact_matches_monte_carlo_within_its_confidence_interval() {
    let mut rng = Rng::new(7);
    let samples = 200_000;
    let mut checked = 0;
    for lambda in [0.5, 1.7, 6.0, 40.0, 900.0] {
        for _ in 0..6 {
            let case = random_triangle(&mut rng, lambda);
            let poly = case.local_polygon();
            if poly.is_empty() {
                continue;
            }
            let exact = exact::integral(&poly, lambda);
            // Inside a convex spherical polygon oriented counter-clockwise from outside:
            // left of every edge.
            let normals: Vec<DVec3> = (0..3).map(|i| poly[i].cross(poly[(i + 1) % 3])).collect();
            let hits = (0..samples)
                .filter(|_| {
                    let w = sample_sg(&mut rng, lambda);
                    normals.iter().all(|n| n.dot(w) >= 0.0)
                })
                .count();
            let total = lobe_total(lambda);
            let p = hits as f64 / samples as f64;
            let mc = total * p;
            let sigma = total * (p * (1.0 - p) / samples as f64).sqrt();
            assert!(
                (exact - mc).abs() <= 4.5 * sigma + 1e-12 * total,
                "λ={lambda}: exact {exact} vs Monte Carlo {mc} ± {sigma} (axis {}, frame check {:?})",
                case.axis,
                frame::basis(case.axis)
            );
            checked += 1;
        }
    }
    assert!(checked >= 28);
}
