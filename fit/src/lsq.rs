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
