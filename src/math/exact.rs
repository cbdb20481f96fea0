//! The SG integral over a spherical polygon, exact to rounding.
//!
//! In the lobe frame the integrand `f = exp(λ(z − 1))` depends on `z = cos θ` only, so by
//! Green's theorem in `(θ, φ)` the area integral is a sum of one-dimensional integrals
//! along the boundary, `∫_P f dω = ∮_∂P F dφ` with `F' = −f`, provided `F` vanishes at any
//! pole inside `P`. Two antiderivatives are used, each where it is regular:
//!
//! - above the equator, `F(z) = (1 − e^{−λ(1−z)})/λ` (zero at the lobe axis);
//! - below it, `G(z) = (e^{−2λ} − e^{−λ(1−z)})/λ` (zero at the antipode),
//!
//! so the polygon is split at `z = 0` ([`split_at_equator`]) and the two halves share the
//! equator segments, which contribute `(F(0) − G(0)) Δφ = F(−1) Δφ` in closed form. Along a
//! great arc `dφ/dt = n_z / ρ²` with `ρ² = x² + y²` (`n` the arc's unit normal), so
//! `F/ρ² = φ₁(λ(1 − z)) / (1 + z)` with `φ₁(x) = (1 − e^{−x})/x`, free of cancellation near
//! the axis; likewise below. Each arc is integrated by adaptive Gauss–Kronrod (7–15 points)
//! split at its point nearest the pole, where the integrand peaks.

use super::polygon::{split_at_equator, Piece};
use super::sg::lobe_total;
use glam::DVec3;

/// `∫_P exp(λ(z − 1)) dω` for a local, oriented polygon (see `Case::local_polygon`).
pub fn integral(poly: &[DVec3], lambda: f64) -> f64 {
    let tol = 1e-14 * lobe_total(lambda);
    let mut sum = 0.0;
    split_at_equator(poly, |piece| {
        sum += match piece {
            Piece::Upper(a, b) => arc_integral(a, b, tol, |z, rho2| upper_kernel(z, rho2, lambda)),
            Piece::Lower(a, b) => arc_integral(a, b, tol, |z, rho2| lower_kernel(z, rho2, lambda)),
            Piece::Horizon(p, q) => f_at_antipode(lambda) * azimuth_change(p, q),
        }
    });
    sum
}

/// `F(−1) = (1 − e^{−2λ})/λ`.
fn f_at_antipode(lambda: f64) -> f64 {
    -(-2.0 * lambda).exp_m1() / lambda
}

/// Signed change of azimuth from `p` to `q`, both on the equator, the short way round.
fn azimuth_change(p: DVec3, q: DVec3) -> f64 {
    (p.x * q.y - p.y * q.x).atan2(p.x * q.x + p.y * q.y)
}

/// `(1 − e^{−x})/x`, accurate for small `x`.
fn phi1(x: f64) -> f64 {
    if x < 1e-8 {
        1.0 - 0.5 * x
    } else {
        -(-x).exp_m1() / x
    }
}

/// `F(z)/ρ²` for `z ≥ 0`, with `1 − z = ρ²/(1 + z)`.
fn upper_kernel(z: f64, rho2: f64, lambda: f64) -> f64 {
    let one_minus_z = rho2 / (1.0 + z);
    phi1(lambda * one_minus_z) / (1.0 + z)
}

/// `G(z)/ρ²` for `z ≤ 0`, with `1 + z = ρ²/(1 − z)`.
fn lower_kernel(z: f64, rho2: f64, lambda: f64) -> f64 {
    let one_minus_z = 1.0 - z;
    let v = lambda * rho2 / one_minus_z; // λ(1 + z)
    let e = if v < 1.0 {
        // e^{−2λ} (e^v − 1)/v without overflow or cancellation.
        (-2.0 * lambda).exp() * if v < 1e-8 { 1.0 + 0.5 * v } else { v.exp_m1() / v }
    } else {
        ((v - 2.0 * lambda).exp() - (-2.0 * lambda).exp()) / v
    };
    -e / one_minus_z
}

/// `∫_arc kernel(z, ρ²) dφ` along the great arc from `a` to `b` (any lengths).
///
/// The arc is parametrised from `m`, the point of its great circle nearest the lobe axis:
/// with `n` the unit normal, `z(τ) = √(1 − n_z²) cos τ` and `ρ²(τ) = n_z² + (1 − n_z²) sin² τ`,
/// both free of cancellation near the poles. `wgsl/exact.wgsl` uses the same parametrisation.
fn arc_integral(a: DVec3, b: DVec3, tol: f64, kernel: impl Fn(f64, f64) -> f64 + Copy) -> f64 {
    let Some(arc) = Arc::new(a, b) else {
        return 0.0;
    };
    let integrand = move |tau: f64| {
        let (z, rho2) = arc.at(tau);
        arc.nz * kernel(z, rho2)
    };
    split_at_poles(&integrand, arc.tau_a, arc.tau_a + arc.len, tol)
}

/// `∫_lo^hi f(τ) dτ` over an arc parametrised from its circle's point nearest the lobe axis:
/// split where it is nearest a pole (τ = 0 or ±π, where such integrands peak), each piece by
/// [`adaptive`].
pub(crate) fn split_at_poles(f: &impl Fn(f64) -> f64, lo: f64, hi: f64, tol: f64) -> f64 {
    let mut cuts = vec![lo, hi];
    for tp in [0.0, std::f64::consts::PI, -std::f64::consts::PI, 2.0 * std::f64::consts::PI] {
        if tp > lo && tp < hi {
            cuts.push(tp);
        }
    }
    cuts.sort_by(|x, y| x.total_cmp(y));
    cuts.windows(2).map(|w| adaptive(f, w[0], w[1], tol, 0)).sum()
}

/// A great arc in the parametrisation of `arc_integral`.
#[derive(Clone, Copy)]
pub struct Arc {
    /// `n_z` of the unit normal `a × b / |a × b|`.
    pub nz: f64,
    /// `√(1 − n_z²)`: the largest `z` on the great circle.
    pub m_z: f64,
    /// Parameter of `a`; `b` is at `tau_a + len`.
    pub tau_a: f64,
    /// Arc length in radians, in (0, π).
    pub len: f64,
}

impl Arc {
    /// The arc from `a` to `b` (any lengths); `None` when they are parallel, antiparallel or NaN.
    pub fn new(a: DVec3, b: DVec3) -> Option<Arc> {
        let a = a.normalize();
        let b = b.normalize();
        let c = a.cross(b);
        let sin_len = c.length();
        if sin_len.is_nan() || sin_len <= 0.0 {
            return None;
        }
        let len = sin_len.atan2(a.dot(b));
        let n = c / sin_len;
        let m_z = (n.x * n.x + n.y * n.y).sqrt();
        // m = (ẑ − n_z n)/|ẑ − n_z n|; any point of the circle if the circle is the equator.
        let m = if m_z > 1e-12 { (DVec3::Z - n.z * n) / m_z } else { a };
        let e = n.cross(m);
        Some(Arc { nz: n.z, m_z, tau_a: a.dot(e).atan2(a.dot(m)), len })
    }

    /// `(z, ρ²)` at parameter τ.
    pub fn at(&self, tau: f64) -> (f64, f64) {
        let (s, c) = tau.sin_cos();
        (self.m_z * c, self.nz * self.nz + self.m_z * self.m_z * s * s)
    }
}

// Gauss–Kronrod 7–15 nodes and weights on [−1, 1], as published (QUADPACK).
#[allow(clippy::excessive_precision)]
const XGK: [f64; 8] = [
    0.991455371120812639206854697526329,
    0.949107912342758524526189684047851,
    0.864864423359769072789712788640926,
    0.741531185599394439863864773280788,
    0.586087235467691130294144845693013,
    0.405845151377397166906606412076961,
    0.207784955007898467600689403773245,
    0.000000000000000000000000000000000,
];
#[allow(clippy::excessive_precision)]
const WGK: [f64; 8] = [
    0.022935322010529224963732008058970,
    0.063092092629978553290700663189204,
    0.104790010322250183839876322541518,
    0.140653259715525918745189590510238,
    0.169004726639267902826583426598550,
    0.190350578064785409913256402421014,
    0.204432940075298892414161999234649,
    0.209482141084727828012999174891714,
];
#[allow(clippy::excessive_precision)]
const WG: [f64; 4] = [
    0.129484966168869693270611432679082,
    0.279705391489276667901467771423780,
    0.381830050505118944950369775488975,
    0.417959183673469387755102040816327,
];

/// One Gauss–Kronrod 7–15 panel on `[lo, hi]`: the 15-point value and its error estimate.
pub(crate) fn gauss_kronrod(f: &impl Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64) {
    let c = 0.5 * (lo + hi);
    let h = 0.5 * (hi - lo);
    let fc = f(c);
    let mut kronrod = fc * WGK[7];
    let mut gauss = fc * WG[3];
    for j in 0..7 {
        let x = h * XGK[j];
        let pair = f(c - x) + f(c + x);
        kronrod += WGK[j] * pair;
        if j % 2 == 1 {
            gauss += WG[j / 2] * pair;
        }
    }
    (kronrod * h, ((kronrod - gauss) * h).abs())
}

/// `∫_lo^hi f` by adaptive Gauss–Kronrod 7–15, halving until the estimated error is within
/// `tol` (also used by [`super::asg`]).
pub(crate) fn adaptive(f: &impl Fn(f64) -> f64, lo: f64, hi: f64, tol: f64, depth: u32) -> f64 {
    let (value, err) = gauss_kronrod(f, lo, hi);
    if err <= tol || depth >= 40 || hi - lo < 1e-15 {
        return value;
    }
    let mid = 0.5 * (lo + hi);
    adaptive(f, lo, mid, 0.5 * tol, depth + 1) + adaptive(f, mid, hi, 0.5 * tol, depth + 1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::polygon::local_polygon;

    fn octahedron() -> Vec<[DVec3; 3]> {
        let mut faces = Vec::new();
        for sx in [1.0, -1.0] {
            for sy in [1.0, -1.0] {
                for sz in [1.0, -1.0] {
                    faces.push([DVec3::new(sx, 0.0, 0.0), DVec3::new(0.0, sy, 0.0), DVec3::new(0.0, 0.0, sz)]);
                }
            }
        }
        faces
    }

    #[test]
    fn octahedron_faces_sum_to_the_lobe_total() {
        for lambda in [0.01, 0.5, 3.0, 47.0, 1e3, 1e5] {
            for axis in [
                DVec3::Z,
                DVec3::new(0.3, -0.5, 0.81).normalize(),
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(-0.2, 0.1, -0.97).normalize(),
            ] {
                let total: f64 = octahedron().iter().map(|f| integral(&local_polygon(axis, f), lambda)).sum();
                let expect = lobe_total(lambda);
                assert!((total - expect).abs() < 1e-11 * expect, "λ={lambda} axis={axis}: {total} vs {expect}");
            }
        }
    }

    #[test]
    fn hemisphere_and_vertex_at_antipode() {
        // The four lower faces tile z < 0: ∫ = (e^{−λ} − e^{−2λ}) 2π/λ, with a vertex at −μ.
        for lambda in [0.5, 4.0, 30.0] {
            let lower: f64 = octahedron()
                .iter()
                .filter(|f| f[2].z < 0.0)
                .map(|f| integral(&local_polygon(DVec3::Z, f), lambda))
                .sum();
            let expect = ((-lambda).exp() - (-2.0 * lambda).exp()) * 2.0 * std::f64::consts::PI / lambda;
            assert!((lower - expect).abs() < 1e-12 * lobe_total(lambda), "{lower} vs {expect}");
        }
    }
}
