//! Property tests of the fitted tables' loaders (`SgTable`, `GgxTable`, `AsgTable::from_json`),
//! which `sgltc-fit report --table/--ggx-table/--asg-table FILE` runs on user files: the
//! committed tables bent out of shape (a number replaced by a bad one, a span cut out, the
//! text truncated). No input may panic; a table a loader accepts gives finite lookups
//! everywhere.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use sgltc::math::asg_table::AsgTable;
use sgltc::math::ggx_table::GgxTable;
use sgltc::math::sg_table::SgTable;

fn runner(cases: u32, seed: u8) -> TestRunner {
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]))
}

/// What replaces a number of the file.
fn bad_number() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("NaN".to_string()),
        Just("1e999".to_string()),
        Just("-1".to_string()),
        Just("0".to_string()),
        Just("-0.0".to_string()),
        Just("1e-320".to_string()),
        Just("18446744073709551616".to_string()),
        Just("4294967296".to_string()),
        Just("null".to_string()),
        Just("\"3\"".to_string()),
        Just("[]".to_string()),
        (-1e6f64..1e6).prop_map(|x| format!("{x}")),
        (0u64..100_000).prop_map(|x| x.to_string()),
    ]
}

#[derive(Clone, Debug)]
enum Edit {
    /// Replace the n-th number (modulo their count).
    Number(usize, String),
    /// Cut the bytes [a, a + len) (modulo the length).
    Cut(usize, usize),
    /// Keep the first n bytes (modulo the length).
    Truncate(usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        8 => (any::<usize>(), bad_number()).prop_map(|(n, s)| Edit::Number(n, s)),
        1 => (any::<usize>(), 1usize..200).prop_map(|(a, l)| Edit::Cut(a, l)),
        1 => any::<usize>().prop_map(Edit::Truncate),
    ]
}

/// Byte ranges of the text's JSON numbers (and the first few fields' values, which are the
/// grid's header: the edits hit them often enough to matter).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'-' || b[i].is_ascii_digit() {
            let start = i;
            while i < b.len() && (b[i].is_ascii_digit() || b"-+.eE".contains(&b[i])) {
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

fn apply(text: &str, nums: &[(usize, usize)], edits: &[Edit]) -> String {
    let mut s = text.to_string();
    for e in edits {
        match e {
            Edit::Number(n, v) => {
                // Header numbers (the first ten) one time in three.
                let k = if n % 3 == 0 { n % 10.min(nums.len()) } else { n % nums.len() };
                let (a, b) = nums[k];
                if b <= s.len() && s.is_char_boundary(a) && s.is_char_boundary(b) {
                    s.replace_range(a..b, v);
                }
            }
            Edit::Cut(a, len) => {
                let a = a % s.len().max(1);
                let b = (a + len).min(s.len());
                if s.is_char_boundary(a) && s.is_char_boundary(b) {
                    s.replace_range(a..b, "");
                }
            }
            Edit::Truncate(n) => {
                let n = n % s.len().max(1);
                if s.is_char_boundary(n) {
                    s.truncate(n);
                }
            }
        }
    }
    s
}

fn check(name: &str, text: &str, seed: u8, load: impl Fn(&str) -> Result<(), String>) {
    let nums = numbers(text);
    let (accepted, rejected) = (std::cell::Cell::new(0), std::cell::Cell::new(0));
    runner(300, seed)
        .run(&proptest::collection::vec(edit(), 1..3), |edits| {
            let bent = apply(text, &nums, &edits);
            match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| load(&bent))) {
                Err(_) => prop_assert!(false, "{name}: the loader panicked on {edits:?}"),
                Ok(Ok(())) => accepted.set(accepted.get() + 1),
                Ok(Err(e)) => {
                    prop_assert!(!e.is_empty());
                    rejected.set(rejected.get() + 1)
                }
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(rejected.get() >= 100, "{name}: only {} of 300 bent tables were refused", rejected.get());
    eprintln!("{name}: {} bent tables accepted, {} refused", accepted.get(), rejected.get());
}

/// λ (and μ/λ) from below the tables' ranges to beyond them.
fn sweep() -> impl Iterator<Item = (f64, f64)> {
    (0..40).flat_map(|i| {
        let lambda = 10f64.powf(-3.0 + 0.25 * i as f64);
        [1e-4, 0.03, 0.3, 1.0].into_iter().map(move |r| (lambda, r))
    })
}

#[test]
fn bent_sg_tables_are_refused_or_give_finite_lookups() {
    check("sg", sgltc::math::sg_table::EMBEDDED_JSON, 41, |text| {
        let t = SgTable::from_json(text).map_err(|e| e.to_string())?;
        for (lambda, _) in sweep() {
            let p = t.taylor(lambda);
            let ok = t.paper_a(lambda).is_finite()
                && p.u0.is_finite()
                && p.w.iter().all(|w| w.is_finite())
                && p.solid_w.is_finite()
                && p.moment_w.is_finite();
            assert!(ok, "accepted SG table gives non-finite parameters at λ {lambda}");
        }
        Ok(())
    });
}

#[test]
fn bent_ggx_tables_are_refused_or_give_finite_lookups() {
    check("ggx", sgltc::math::ggx_table::EMBEDDED_JSON, 42, |text| {
        let t = GgxTable::from_json(text).map_err(|e| e.to_string())?;
        for (alpha, cos) in sweep() {
            let l = t.lookup(alpha.min(1.0), cos);
            let ok = l.minv.iter().all(|v| v.is_finite()) && l.s1.is_finite() && l.s2.is_finite() && l.n1.is_finite();
            assert!(ok, "accepted GGX table gives non-finite parameters at α {alpha}, cos {cos}");
        }
        Ok(())
    });
}

#[test]
fn bent_asg_tables_are_refused_or_give_finite_lookups() {
    check("asg", sgltc::math::asg_table::EMBEDDED_JSON, 43, |text| {
        let t = AsgTable::from_json(text).map_err(|e| e.to_string())?;
        for (lambda, r) in sweep() {
            let (p, q) = (t.paper(lambda, lambda * r), t.taylor(lambda, lambda * r));
            let ok = p.ax.is_finite()
                && p.ay.is_finite()
                && q.ux0.is_finite()
                && q.uy0.is_finite()
                && q.w.iter().all(|w| w.is_finite())
                && q.cosine_w.is_finite();
            assert!(ok, "accepted ASG table gives non-finite parameters at λ {lambda}, μ/λ {r}");
        }
        Ok(())
    });
}
