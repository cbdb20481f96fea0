//! Property tests of `integrate` (proptest, fixed seed, bounded counts):
//!
//! - valid cases on both backends: every value finite and in [0, total], and the GPU within
//!   1e-4 of the lobe's total of the CPU for every method, for λ across the GPU's whole range,
//!   axes of any length, and polygons from a sliver near the axis to a huge one near the
//!   horizon, at distances from 1e-6 to 1e6;
//! - invalid input through the command line: exit code 2, nothing on stdout, the first bad
//!   case's index on stderr, never a panic; the same for ASG cases (`--lobe asg`), whose
//!   accepted values are finite and within [0, the ASG's total].
//!
//! Counts: `SGLTC_FUZZ_CASES` valid cases (default 4096) and `SGLTC_FUZZ_RUNS` command-line
//! runs (default 48). The maintainers' long run, `SGLTC_FUZZ_CASES=100000 SGLTC_FUZZ_RUNS=2000
//! cargo test --release --test fuzz_integrate`, is in the README.

use glam::DVec3;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use sgltc::gpu::batch::{BatchIntegrator, LAMBDA_RANGE};
use sgltc::math::method::{integrate, Method};
use sgltc::math::polygon::Case;
use sgltc::math::sg::lobe_total;
use sgltc::math::sg_table::SgTable;

mod common;

fn count(var: &str, default: u32) -> u32 {
    std::env::var(var).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

fn runner(cases: u32, seed: u8) -> TestRunner {
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]))
}

/// 10^[lo, hi].
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.log10()..=hi.log10()).prop_map(|e| 10f64.powf(e))
}

/// A unit vector, some of them close to a plane z = const of the lobe frame.
fn direction() -> impl Strategy<Value = DVec3> {
    (-1.0f64..1.0, 0.0..std::f64::consts::TAU, 0u8..4).prop_map(|(z, phi, kind)| {
        let z = match kind {
            0 => z.signum() * 1e-7 * z.abs(), // at the horizon
            1 => 1.0 - 1e-6 * z.abs(),        // at the axis
            _ => z,
        };
        let s = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(s * phi.cos(), s * phi.sin(), z)
    })
}

/// Polygons of 3 to 8 vertices: around a direction, of angular size 1e-6 to 2 rad, at a
/// distance of 1e-6 to 1e6, the vertices in order around it (convex) or shuffled.
fn polygon() -> impl Strategy<Value = Vec<DVec3>> {
    (direction(), log_uniform(1e-6, 2.0), log_uniform(1e-6, 1e6), 3usize..=8, any::<bool>(), any::<u64>()).prop_map(
        |(centre, size, distance, n, shuffle, seed)| {
            let (t, b) = centre.any_orthonormal_pair();
            let mut rng = sgltc::accuracy::Rng::new(seed);
            let mut v: Vec<DVec3> = (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * (k as f64 + 0.8 * rng.uniform()) / n as f64;
                    let r = size.tan().min(1e6) * (0.3 + rng.uniform());
                    distance * (centre + r * (a.cos() * t + a.sin() * b))
                })
                .collect();
            if shuffle {
                v.swap(0, n - 1);
            }
            v
        },
    )
}

fn valid_case(lambda: (f64, f64)) -> impl Strategy<Value = Case> {
    (log_uniform(lambda.0, lambda.1), direction(), log_uniform(1e-150, 1e150), polygon())
        .prop_filter_map("a valid case", |(l, axis, scale, vertices)| Case::new(l, axis * scale, vertices).ok())
}

#[test]
fn valid_cases_are_finite_bounded_and_agree_across_backends() {
    let table = SgTable::embedded().unwrap();
    let gpu = common::gpu();
    let batch = BatchIntegrator::new(&gpu, &table).unwrap();
    let per_batch = 512;
    let batches = count("SGLTC_FUZZ_CASES", 4096).div_ceil(per_batch);
    let strategy = proptest::collection::vec(valid_case(LAMBDA_RANGE), per_batch as usize);
    let seen = std::cell::Cell::new(0usize);
    let worst = std::cell::RefCell::new([0.0f64; 3]);
    runner(batches, 11)
        .run(&strategy, |cases| {
            for (m, method) in Method::ALL.into_iter().enumerate() {
                let run = batch.run(&gpu, method, &cases).map_err(|e| TestCaseError::fail(e.to_string()))?;
                for (i, c) in cases.iter().enumerate() {
                    let total = lobe_total(c.lambda);
                    let cpu = integrate(method, c, &table);
                    let g = run.values[i];
                    prop_assert!(cpu.is_finite() && (0.0..=total).contains(&cpu), "{method:?} CPU {cpu} for {c:?}");
                    prop_assert!(
                        g.is_finite() && (0.0..=total * (1.0 + 1e-6)).contains(&g),
                        "{method:?} GPU {g} for {c:?}"
                    );
                    let err = (g - cpu).abs() / total;
                    let w = &mut worst.borrow_mut()[m];
                    *w = w.max(err);
                    prop_assert!(err <= 1e-4, "{method:?}: GPU {g} vs CPU {cpu} ({err:.2e} of the total) for {c:?}");
                }
            }
            // The same cases through the command line: JSON out, the same numbers (the GPU's
            // every 32nd batch: opening the adapter dominates a run).
            let batch_index = seen.get() / cases.len().max(1);
            let json = cases_json(&cases);
            for backend in ["cpu", "gpu"] {
                if backend == "gpu" && !batch_index.is_multiple_of(32) {
                    continue;
                }
                let (code, stdout, stderr) = run(backend, &json);
                prop_assert_eq!(code, Some(0), "{}", stderr);
                let v: Vec<f64> =
                    serde_json::from_str(&stdout).map_err(|e| TestCaseError::fail(format!("not JSON: {e}")))?;
                prop_assert_eq!(v.len(), cases.len());
                for (c, x) in cases.iter().zip(&v) {
                    let cpu = integrate(Method::Exact, c, &table);
                    let tol = if backend == "cpu" { 1e-12 } else { 1e-4 } * lobe_total(c.lambda);
                    prop_assert!(
                        x.is_finite() && (x - cpu).abs() <= tol,
                        "{} CLI {} vs {} for {:?}",
                        backend,
                        x,
                        cpu,
                        c
                    );
                }
            }
            seen.set(seen.get() + cases.len());
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    let w = worst.borrow();
    eprintln!(
        "{} valid cases × 3 methods; worst |GPU − CPU| / total: exact {:.1e}, ltc {:.1e}, taylor {:.1e}",
        seen.get(),
        w[0],
        w[1],
        w[2]
    );
    // The CPU alone, over its wider λ range.
    let cpu_only =
        proptest::collection::vec(valid_case((sgltc::math::method::MIN_LAMBDA, sgltc::math::method::MAX_LAMBDA)), 256);
    runner(count("SGLTC_FUZZ_CASES", 4096).div_ceil(256), 12)
        .run(&cpu_only, |cases| {
            for c in &cases {
                for method in Method::ALL {
                    let v = integrate(method, c, &table);
                    prop_assert!(v.is_finite() && v >= 0.0 && v <= lobe_total(c.lambda), "{method:?} {v} for {c:?}");
                }
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
}

/// `cases` as `integrate` input, every number exact (`{:e}` round-trips).
fn cases_json(cases: &[Case]) -> String {
    let v = |p: DVec3| format!("[{:e}, {:e}, {:e}]", p.x, p.y, p.z);
    let items: Vec<String> = cases
        .iter()
        .map(|c| {
            let verts: Vec<String> = c.vertices.iter().map(|&p| v(p)).collect();
            format!(r#"{{"lambda": {:e}, "axis": {}, "vertices": [{}]}}"#, c.lambda, v(c.axis), verts.join(", "))
        })
        .collect();
    format!("[{}]", items.join(",\n"))
}

/// One case as JSON text, or something invalid in its place (and what makes it invalid).
fn case_text() -> impl Strategy<Value = (String, bool)> {
    let num = prop_oneof![
        (-1e3f64..1e3).prop_map(|x| format!("{x}")),
        Just("NaN".to_string()),
        Just("Infinity".to_string()),
        Just("-1".to_string()),
        Just("0".to_string()),
        Just("1e400".to_string()),
        Just("\"3\"".to_string()),
        Just("null".to_string()),
    ];
    let vec3 = prop_oneof![
        4 => (num.clone(), num.clone(), num.clone()).prop_map(|(a, b, c)| format!("[{a}, {b}, {c}]")),
        1 => Just("[1, 2]".to_string()),
        1 => Just("[0, 0, 0]".to_string()),
        1 => Just("{}".to_string()),
    ];
    (num, vec3.clone(), proptest::collection::vec(vec3, 0..6), 0u8..10).prop_map(|(l, axis, verts, drop)| {
        let verts = format!("[{}]", verts.join(", "));
        let text = match drop {
            0 => format!(r#"{{"axis": {axis}, "vertices": {verts}}}"#),
            1 => format!(r#"{{"lambda": {l}, "vertices": {verts}}}"#),
            2 => "42".to_string(),
            _ => format!(r#"{{"lambda": {l}, "axis": {axis}, "vertices": {verts}}}"#),
        };
        let valid = parses_as_valid(&text);
        (text, valid)
    })
}

/// Whether `text` is a valid case, decided independently of the CLI: a standard JSON object
/// with λ in [1e-9, 1e100], a nonzero finite axis, and at least 3 finite nonzero vertices.
fn parses_as_valid(text: &str) -> bool {
    let Ok(v) = serde_json::from_str::<serde_json::Value>(text) else { return false };
    let vec3 = |v: &serde_json::Value| -> Option<DVec3> {
        let a = v.as_array()?;
        (a.len() == 3).then_some(())?;
        let f = |i: usize| a[i].as_f64().filter(|x| x.is_finite());
        Some(DVec3::new(f(0)?, f(1)?, f(2)?))
    };
    let Some(l) = v.get("lambda").and_then(|l| l.as_f64()) else { return false };
    let Some(axis) = v.get("axis").and_then(vec3) else { return false };
    let Some(verts) = v.get("vertices").and_then(|v| v.as_array()) else { return false };
    let verts: Option<Vec<DVec3>> = verts.iter().map(vec3).collect();
    let Some(verts) = verts else { return false };
    (1e-9..=1e100).contains(&l) && axis != DVec3::ZERO && verts.len() >= 3 && verts.iter().all(|v| *v != DVec3::ZERO)
}

#[test]
fn invalid_input_is_rejected_with_its_case_index() {
    let runs = count("SGLTC_FUZZ_RUNS", 48);
    let strategy = proptest::collection::vec(case_text(), 1..6);
    let rejected = std::cell::Cell::new(0u32);
    runner(runs, 21)
        .run(&strategy, |cases| {
            let text = format!("[{}]", cases.iter().map(|(t, _)| t.as_str()).collect::<Vec<_>>().join(", "));
            let first_bad = cases.iter().position(|(_, valid)| !valid);
            if expect_outcome(first_bad, cases.len(), &text, run("cpu", &text))?.is_none() {
                rejected.set(rejected.get() + 1);
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    let rejected = rejected.get();
    assert!(rejected * 4 >= runs, "only {rejected} of {runs} inputs were invalid: the generator is too tame");
    // Not JSON at all, and JSON of the wrong shape.
    for text in ["", "[", "{\"lambda\": 1}", "[1, 2, 3]", "\u{feff}[]x", "[{\"lambda\": 1e999999}]"] {
        let (code, stdout, stderr) = run("cpu", text);
        assert_eq!(code, Some(2), "{text:?}: {stderr}");
        assert!(stdout.is_empty() && !stderr.contains("panicked"), "{text:?}: {stdout} {stderr}");
    }
}

/// One ASG case as JSON text (an SG case's fields plus `mu` and `tangent`), or something
/// invalid in its place, and whether it is valid — decided apart from the CLI: a valid SG
/// case, μ in [1e-9, 1e100] and at least 1e-6 of λ (or λ of μ), a finite tangent clearly not
/// parallel to the axis.
fn asg_case_text() -> impl Strategy<Value = (String, bool)> {
    let mu = prop_oneof![
        4 => log_uniform(1e-2, 1e4).prop_map(|x| format!("{x:e}")),
        1 => Just("0".to_string()),
        1 => Just("NaN".to_string()),
        1 => Just("1e-30".to_string()),
        1 => Just("\"2\"".to_string()),
    ];
    let tangent = prop_oneof![
        4 => (-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0).prop_map(|(a, b, c)| format!("[{a}, {b}, {c}]")),
        1 => Just("axis".to_string()),
        1 => Just("[0, 0, 0]".to_string()),
        1 => Just("[1, 2]".to_string()),
    ];
    let p3 = || (-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0).prop_map(|(a, b, c)| format!("[{a}, {b}, {c}]"));
    let clean = (log_uniform(0.5, 1e4), log_uniform(1e-2, 1.0), p3(), p3(), proptest::collection::vec(p3(), 3..6))
        .prop_map(|(l, ratio, axis, tangent, verts)| {
            format!(
                r#"{{"lambda": {l:e}, "axis": {axis}, "vertices": [{}], "mu": {:e}, "tangent": {tangent}}}"#,
                verts.join(", "),
                l * ratio
            )
        })
        .prop_map(|text| {
            let valid = asg_parses_as_valid(&text);
            (text, valid)
        });
    let mutated = (case_text(), mu, tangent, 0u8..12).prop_map(|((sg, _), mu, tangent, drop)| {
        let Ok(serde_json::Value::Object(mut o)) = serde_json::from_str::<serde_json::Value>(&sg) else {
            return (sg, false);
        };
        let axis = o.get("axis").cloned().unwrap_or(serde_json::Value::Null);
        let tangent = if tangent == "axis" { axis.to_string() } else { tangent };
        let mut text = serde_json::Value::Object(o.clone()).to_string();
        text.pop();
        let sep = if o.is_empty() { "" } else { ", " };
        let text = match drop {
            0 => format!("{text}{sep}\"tangent\": {tangent}}}"),
            1 => format!("{text}{sep}\"mu\": {mu}}}"),
            _ => format!("{text}{sep}\"mu\": {mu}, \"tangent\": {tangent}}}"),
        };
        o.clear();
        let valid = asg_parses_as_valid(&text);
        (text, valid)
    });
    prop_oneof![3 => clean, 1 => mutated]
}

fn asg_parses_as_valid(text: &str) -> bool {
    if !parses_as_valid(text) {
        return false;
    }
    let v: serde_json::Value = serde_json::from_str(text).unwrap();
    let vec3 = |v: &serde_json::Value| -> Option<DVec3> {
        let a = v.as_array()?;
        (a.len() == 3).then_some(())?;
        let f = |i: usize| a[i].as_f64().filter(|x| x.is_finite());
        Some(DVec3::new(f(0)?, f(1)?, f(2)?))
    };
    let (Some(l), Some(mu)) = (v["lambda"].as_f64(), v.get("mu").and_then(|m| m.as_f64())) else { return false };
    let (Some(axis), Some(t)) = (vec3(&v["axis"]), v.get("tangent").and_then(vec3)) else { return false };
    let sine = t.normalize_or_zero().cross(axis.normalize()).length();
    (1e-9..=1e100).contains(&mu) && mu.min(l) >= 1e-6 * mu.max(l) && sine > 1e-6
}

#[test]
fn asg_input_is_validated_with_its_case_index() {
    use sgltc::math::asg::Asg;
    let runs = count("SGLTC_FUZZ_RUNS", 48);
    // Every method on the CPU, one per run in turn.
    let strategy = (proptest::collection::vec(asg_case_text(), 1..4), 0usize..3);
    let (rejected, accepted) = (std::cell::Cell::new(0u32), std::cell::Cell::new(0u32));
    runner(runs, 23)
        .run(&strategy, |(cases, method)| {
            let text = format!("[{}]", cases.iter().map(|(t, _)| t.as_str()).collect::<Vec<_>>().join(", "));
            let first_bad = cases.iter().position(|(_, valid)| !valid);
            let method = ["exact", "ltc", "best"][method];
            let outcome = run_with(&["--lobe", "asg", "--method", method], "cpu", &text);
            match expect_outcome(first_bad, cases.len(), &text, outcome)? {
                None => rejected.set(rejected.get() + 1),
                Some(v) => {
                    accepted.set(accepted.get() + 1);
                    for ((t, _), x) in cases.iter().zip(&v) {
                        let c: serde_json::Value = serde_json::from_str(t).unwrap();
                        let d = |k: &str| {
                            DVec3::new(c[k][0].as_f64().unwrap(), c[k][1].as_f64().unwrap(), c[k][2].as_f64().unwrap())
                        };
                        let (l, mu) = (c["lambda"].as_f64().unwrap(), c["mu"].as_f64().unwrap());
                        let total = Asg::new(d("axis"), d("tangent"), l, mu).unwrap().total();
                        prop_assert!(*x >= 0.0 && *x <= total * (1.0 + 1e-9), "{x} of {total} for {t}");
                    }
                }
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    let (rejected, accepted) = (rejected.get(), accepted.get());
    assert!(
        rejected * 4 >= runs && accepted * 8 >= runs,
        "{rejected} rejected, {accepted} accepted of {runs}: the generator is lopsided"
    );
    // There is no GPU exact ASG integrator: refused by name, before any device is opened.
    let one = r#"[{"lambda": 40, "mu": 8, "axis": [0, 0, 1], "tangent": [1, 0, 0], "vertices": [[0, 0, 1], [1, 0, 1], [0, 1, 1]]}]"#;
    let (code, _, stderr) = run_with(&["--lobe", "asg"], "gpu", one);
    assert!(code == Some(2) && stderr.contains("exact is CPU only"), "{stderr}");
}

/// What a run of `text` (`n` cases) must do: refuse the first bad case by its index — exit 2,
/// nothing on stdout — or print one finite value per case, which it returns. Never panic.
fn expect_outcome(
    first_bad: Option<usize>,
    n: usize,
    text: &str,
    (code, stdout, stderr): (Option<i32>, String, String),
) -> Result<Option<Vec<f64>>, TestCaseError> {
    prop_assert!(!stderr.contains("panicked"), "{stderr}");
    if let Some(i) = first_bad {
        prop_assert_eq!(code, Some(2), "{} for {}", stderr, text);
        prop_assert!(stdout.is_empty(), "printed {} for {}", stdout, text);
        prop_assert!(stderr.contains(&format!("case {i}")), "{} should name case {} of {}", stderr, i, text);
        return Ok(None);
    }
    prop_assert_eq!(code, Some(0), "{} for {}", stderr, text);
    let v: Vec<f64> = serde_json::from_str(&stdout).map_err(|e| TestCaseError::fail(format!("{e}: {stdout}")))?;
    prop_assert_eq!(v.len(), n);
    prop_assert!(v.iter().all(|x| x.is_finite()), "{}", stdout);
    Ok(Some(v))
}

fn run(backend: &str, stdin: &str) -> (Option<i32>, String, String) {
    run_with(&[], backend, stdin)
}

/// `sgltc integrate --method exact --backend BACKEND EXTRA...` with `stdin`.
fn run_with(extra: &[&str], backend: &str, stdin: &str) -> (Option<i32>, String, String) {
    use std::io::Write;
    // `--method exact` unless `extra` names a method.
    let method: &[&str] = if extra.contains(&"--method") { &[] } else { &["--method", "exact"] };
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_sgltc"))
        .args(["integrate", "--backend", backend])
        .args(method)
        .args(extra)
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // A run refused on its flags (an ASG `exact` on the GPU) may exit before reading: a broken
    // pipe is fine, as in tests/cli_integrate.rs.
    let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
    let out = child.wait_with_output().unwrap();
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    (out.status.code(), text(&out.stdout), text(&out.stderr))
}
