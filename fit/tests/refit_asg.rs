//! The committed ASG→LTC table is what the fit tool produces: refit its first column and a
//! few rows (each row continues from its first cell, so it can be refitted alone) and
//! compare; and the isotropic column is isotropic.

use sgltc::math::asg_table::{AsgCell, AsgTable};
use sgltc_fit::asg;

fn committed() -> AsgTable {
    AsgTable::embedded().expect("assets/asg_table.json parses")
}

/// Compares refitted cells with the committed ones.
fn check(table: &AsgTable, refit: &[(usize, usize, AsgCell)]) {
    // Bit-for-bit on the machine that wrote it; the tolerance only absorbs a libm that
    // rounds exp/sin differently elsewhere.
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()));
    for (i, j, r) in refit {
        let c = table.cell(*i, *j);
        let pairs = [
            ("lambda", c.lambda, r.lambda),
            ("mu", c.mu, r.mu),
            ("paper_ax", c.paper_ax, r.paper_ax),
            ("paper_ay", c.paper_ay, r.paper_ay),
            ("taylor_ux", c.taylor_ux, r.taylor_ux),
            ("taylor_uy", c.taylor_uy, r.taylor_uy),
            ("cosine_w", c.cosine_w, r.cosine_w),
            ("l1_half", c.l1_half, r.l1_half),
        ];
        let weights = c.taylor_w.iter().zip(&r.taylor_w).map(|(a, b)| ("taylor_w", *a, *b));
        for (name, a, b) in pairs.into_iter().chain(weights) {
            assert!(
                close(a, b),
                "cell ({i}, {j}) {name}: committed {a} vs refit {b}; run `cargo run --release -p sgltc-fit -- fit \
                 --only asg`"
            );
        }
    }
}

#[test]
fn committed_asg_table_grid_and_first_column_are_the_fits() {
    let table = committed();
    assert_eq!((table.lambda_count, table.ratio_count), (asg::LAMBDA_COUNT, asg::RATIO_COUNT));
    assert_eq!(table.log2_lambda_min, asg::LOG2_LAMBDA_MIN);
    assert_eq!(table.lambda_per_octave, asg::LAMBDA_PER_OCTAVE);
    assert_eq!(table.log2_ratio_min, asg::LOG2_RATIO_MIN);
    let column: Vec<_> = asg::fit_first_column().into_iter().enumerate().map(|(i, c)| (i, 0, c)).collect();
    check(&table, &column);
}

#[test]
fn committed_asg_table_rows_are_the_fits() {
    // Each row continues from its first cell, checked above; four of the 31 rows.
    let table = committed();
    for i in [0, 9, 16, asg::LAMBDA_COUNT - 1] {
        let row: Vec<_> = asg::fit_row(i, table.cell(i, 0)).into_iter().enumerate().map(|(j, c)| (i, j, c)).collect();
        check(&table, &row);
    }
}

#[test]
fn at_mu_equal_to_lambda_the_fitted_lobes_are_round() {
    // The ASG is then rotationally symmetric; nothing in either fit is told so. The paper
    // form's nodes are symmetric under x ↔ y, so its fit is round to its search's precision;
    // best's tensor grid is not, so its fit is round to that quadrature's error.
    let table = committed();
    let j = table.ratio_count - 1;
    for i in 0..table.lambda_count {
        let c = table.cell(i, j);
        assert_eq!(c.lambda, c.mu);
        assert!((c.paper_ax / c.paper_ay - 1.0).abs() < 1e-6, "λ {}: a_x {} a_y {}", c.lambda, c.paper_ax, c.paper_ay);
        assert!(
            (c.taylor_ux / c.taylor_uy - 1.0).abs() < 2e-3,
            "λ {}: ux0/λ {} uy0/μ {}",
            c.lambda,
            c.taylor_ux,
            c.taylor_uy
        );
    }
}
