//! Small dense least squares by Householder QR (better conditioned than normal equations,
//! which matters for the nearly dependent Taylor lobes).

/// Solves `min ‖A x − b‖₂` for a row-major `rows × cols` matrix `a` (`rows ≥ cols`).
pub fn solve(a: &[f64], b: &[f64], rows: usize, cols: usize) -> Vec<f64> {
    let mut a = a.to_vec();
    let mut b = b.to_vec();
    for k in 0..cols {
        let norm: f64 = (k..rows).map(|i| a[i * cols + k].powi(2)).sum::<f64>().sqrt();
        if norm == 0.0 {
            continue;
        }
        let alpha = if a[k * cols + k] > 0.0 { -norm } else { norm };
        // v = x − α e_k, stored in column k.
        a[k * cols + k] -= alpha;
        let vnorm2: f64 = (k..rows).map(|i| a[i * cols + k].powi(2)).sum();
        if vnorm2 == 0.0 {
            continue;
        }
        for j in k + 1..cols {
            let dot: f64 = (k..rows).map(|i| a[i * cols + k] * a[i * cols + j]).sum();
            let s = 2.0 * dot / vnorm2;
            for i in k..rows {
                a[i * cols + j] -= s * a[i * cols + k];
            }
        }
        let dot: f64 = (k..rows).map(|i| a[i * cols + k] * b[i]).sum();
        let s = 2.0 * dot / vnorm2;
        for i in k..rows {
            b[i] -= s * a[i * cols + k];
        }
        a[k * cols + k] = alpha;
    }
    let mut x = vec![0.0; cols];
    for k in (0..cols).rev() {
        let mut s = b[k];
        for j in k + 1..cols {
            s -= a[k * cols + j] * x[j];
        }
        x[k] = if a[k * cols + k] != 0.0 { s / a[k * cols + k] } else { 0.0 };
    }
    x
}

/// Minimises the weighted L1 norm `Σ_i weight_i |y_i − Σ_j basis_ij x_j|` by iteratively
/// reweighted least squares (`iterations` weighted solves, residuals floored at 1e-9 of the
/// largest `|y|`): both Taylor fits' linear step. Returns `x` and the norm it reaches.
pub fn irls_l1(basis: &[f64], y: &[f64], weight: &[f64], cols: usize, iterations: usize) -> (Vec<f64>, f64) {
    let n = y.len();
    let residual = |x: &[f64], i: usize| y[i] - (0..cols).map(|j| basis[i * cols + j] * x[j]).sum::<f64>();
    let scale = y.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
    let floor = 1e-9 * scale;
    let mut row_w = weight.to_vec();
    let mut x = vec![0.0; cols];
    let mut a = vec![0.0; n * cols];
    let mut rhs = vec![0.0; n];
    for _ in 0..iterations {
        for i in 0..n {
            let s = row_w[i].sqrt();
            rhs[i] = y[i] * s;
            for j in 0..cols {
                a[i * cols + j] = basis[i * cols + j] * s;
            }
        }
        x = solve(&a, &rhs, n, cols);
        for (i, w) in row_w.iter_mut().enumerate() {
            *w = weight[i] / residual(&x, i).abs().max(floor);
        }
    }
    let l1 = (0..n).map(|i| weight[i] * residual(&x, i).abs()).sum();
    (x, l1)
}

#[cfg(test)]
mod tests {
    #[test]
    fn recovers_exact_solution() {
        // 4×2 system with solution (2, −1).
        let a = [1.0, 0.0, 1.0, 1.0, 1.0, 2.0, 1.0, 3.0];
        let b = [2.0, 1.0, 0.0, -1.0];
        let x = super::solve(&a, &b, 4, 2);
        assert!((x[0] - 2.0).abs() < 1e-12 && (x[1] + 1.0).abs() < 1e-12);
    }
}
