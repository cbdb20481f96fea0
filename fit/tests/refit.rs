//! The committed table is what the fit tool produces: refit and compare.

use sgltc::math::sg_table::SgTable;

#[test]
fn committed_table_is_reproduced_by_the_fit() {
    let committed = SgTable::embedded().expect("assets/sg_table.json parses");
    let refit = sgltc_fit::fit_table(|_, _| {});
    assert_eq!(committed.entries.len(), refit.entries.len());
    assert_eq!(committed.log2_lambda_min, refit.log2_lambda_min);
    assert_eq!(committed.samples_per_octave, refit.samples_per_octave);
    // Bit-for-bit on the machine that wrote it; the tolerance only absorbs a libm that
    // rounds exp/sin differently elsewhere.
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()));
    for (c, r) in committed.entries.iter().zip(&refit.entries) {
        let pairs = [
            (c.lambda, r.lambda),
            (c.paper_a, r.paper_a),
            (c.taylor_u0, r.taylor_u0),
            (c.solid_w, r.solid_w),
            (c.moment_w, r.moment_w),
        ];
        for (a, b) in pairs.into_iter().chain(c.taylor_w.iter().copied().zip(r.taylor_w.iter().copied())) {
            assert!(
                close(a, b),
                "entry at lambda {}: committed {a} vs refit {b}; run `cargo run --release -p sgltc-fit -- fit`",
                c.lambda
            );
        }
    }
}
