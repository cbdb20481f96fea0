//! The committed GGX LTC table is what the fit tool produces: refit and compare.

use sgltc::math::ggx_table::GgxTable;

#[test]
fn committed_ggx_table_is_reproduced_by_the_fit() {
    let committed = GgxTable::embedded().expect("assets/ggx_table.json parses and validates");
    let start = std::time::Instant::now();
    let refit = sgltc_fit::ggx::fit_table(|_, _| {});
    eprintln!("GGX LTC refit: {:.1} s", start.elapsed().as_secs_f64());
    assert_eq!(
        (committed.alpha_min, committed.alpha_count, committed.view_count),
        (refit.alpha_min, refit.alpha_count, refit.view_count)
    );
    assert_eq!(committed.cells.len(), refit.cells.len());
    // Bit-for-bit on the machine that wrote it; the tolerance only absorbs a libm that
    // rounds exp/sin differently elsewhere.
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()));
    let (mut identical, mut max_ulps) = (true, 0u64);
    for (k, (c, r)) in committed.cells.iter().zip(&refit.cells).enumerate() {
        let pairs = [
            (c.alpha, r.alpha),
            (c.cos_theta, r.cos_theta),
            (c.n1, r.n1),
            (c.n2, r.n2),
            (c.upper, r.upper),
            (c.l1, r.l1),
        ];
        for (a, b) in pairs.into_iter().chain(c.minv.iter().copied().zip(r.minv.iter().copied())) {
            identical &= a.to_bits() == b.to_bits();
            if a.signum() == b.signum() {
                max_ulps = max_ulps.max(a.to_bits().abs_diff(b.to_bits()));
            }
            assert!(
                close(a, b),
                "cell {k} (alpha {}, cos_theta {}): committed {a} vs refit {b}; run `cargo run --release -p sgltc-fit -- fit`",
                c.alpha,
                c.cos_theta
            );
        }
    }
    // serde_json's default float parser may round the last bit differently from the
    // writer, so "identical" may read false with a difference of 1 ulp.
    eprintln!("GGX LTC refit bit-identical to the committed table: {identical} (largest difference {max_ulps} ulp)");
}
