//! Quadrature over the sphere for functions of θ alone, `∫ g dω = 2π ∫ g(θ) sin θ dθ`.

use std::f64::consts::PI;

/// Nodes `cos θ_i` and weights (solid angle) of a midpoint rule, dense on the lobe's scale
/// `1/√λ` near the axis and coarser in the tail and below the equator.
pub struct Radial {
    pub z: Vec<f64>,
    pub theta: Vec<f64>,
    pub weight: Vec<f64>,
}

impl Radial {
    pub fn for_lambda(lambda: f64, density: usize) -> Radial {
        let core = (10.0 / lambda.sqrt()).min(PI / 2.0);
        let mut segments = vec![(0.0, core, 3 * density)];
        if core < PI / 2.0 {
            segments.push((core, PI / 2.0, density));
        }
        segments.push((PI / 2.0, PI, density));
        let mut r = Radial { z: Vec::new(), theta: Vec::new(), weight: Vec::new() };
        for (lo, hi, n) in segments {
            let h = (hi - lo) / n as f64;
            for i in 0..n {
                let t = lo + (i as f64 + 0.5) * h;
                r.theta.push(t);
                r.z.push(t.cos());
                r.weight.push(2.0 * PI * t.sin() * h);
            }
        }
        r
    }
}
