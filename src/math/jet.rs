//! Truncated Taylor series ("jets") in one variable `t`, as fixed-size coefficient arrays.
//!
//! `c[k]` is the coefficient of `t^k`. Only the operations the LTC expansion needs are here;
//! each is the textbook recurrence, and `wgsl/ltc.wgsl` spells out the same loops.

/// The product of two series, truncated to `N` terms.
pub fn mul<const N: usize>(a: &[f64; N], b: &[f64; N]) -> [f64; N] {
    let mut c = [0.0; N];
    for i in 0..N {
        for j in 0..N - i {
            c[i + j] += a[i] * b[j];
        }
    }
    c
}

/// The series of `q(t)^(-1)` for the quadratic `q = q0 + q1 t + q2 t²` (`q0 ≠ 0`).
pub fn inv_quadratic<const N: usize>(q: [f64; 3]) -> [f64; N] {
    let mut w = [0.0; N];
    for k in 0..N {
        let mut s = if k == 0 { 1.0 } else { 0.0 };
        if k >= 1 {
            s -= q[1] * w[k - 1];
        }
        if k >= 2 {
            s -= q[2] * w[k - 2];
        }
        w[k] = s / q[0];
    }
    w
}

/// The series of `s(t)^(-1/2)` for the quadratic `s = s0 + s1 t + s2 t²` (`s0 > 0`).
///
/// From `s f' = -½ s' f`: `k s0 f_k = Σ_{j=1,2} (-½ j - (k - j)) s_j f_{k-j}`.
pub fn inv_sqrt_quadratic<const N: usize>(s: [f64; 3]) -> [f64; N] {
    let mut f = [0.0; N];
    if N == 0 {
        return f;
    }
    f[0] = 1.0 / s[0].sqrt();
    for k in 1..N {
        let kf = k as f64;
        let mut acc = (-0.5 - (kf - 1.0)) * s[1] * f[k - 1];
        if k >= 2 {
            acc += (-1.0 - (kf - 2.0)) * s[2] * f[k - 2];
        }
        f[k] = acc / (kf * s[0]);
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval<const N: usize>(c: &[f64; N], t: f64) -> f64 {
        c.iter().rev().fold(0.0, |acc, &ck| acc * t + ck)
    }

    #[test]
    fn series_match_functions_near_zero() {
        let q = [2.0, 0.7, -0.3];
        let t = 1e-2;
        let quad = q[0] + q[1] * t + q[2] * t * t;
        let inv: [f64; 6] = inv_quadratic(q);
        assert!((eval(&inv, t) - 1.0 / quad).abs() < 1e-12);
        let isq: [f64; 6] = inv_sqrt_quadratic(q);
        assert!((eval(&isq, t) - 1.0 / quad.sqrt()).abs() < 1e-12);
        let prod = mul(&inv, &isq);
        assert!((eval(&prod, t) - quad.powf(-1.5)).abs() < 1e-11);
    }
}
