//! `sgltc integrate` end to end: output format, agreement of backends, and bad input.

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn integrate(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_sgltc"))
        .arg("integrate")
        .args(args)
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("sgltc runs");
    // A run that rejects its arguments may exit before reading: a broken pipe is fine.
    let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
    child.wait_with_output().unwrap()
}

fn numbers(out: &Output) -> Vec<f64> {
    assert!(out.status.success(), "stderr: {}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
    v.as_array().expect("an array").iter().map(|x| x.as_f64().expect("numbers")).collect()
}

const CASES: &str = r#"[
  {"lambda": 12.5, "axis": [0, 0, 2], "vertices": [[0.1, 0, 1], [0, 0.2, 1], [-0.2, -0.1, 1]]},
  {"lambda": 0.5, "axis": [0.3, -0.2, 0.9], "vertices": [[1, 0, -1], [0, 1, 0.2], [-1, 0, 3], [0, -2, 1]]},
  {"lambda": 3000, "axis": [0, 1, 0], "vertices": [[0, 5, 0.05], [0.04, 5, 0], [-0.03, 5, -0.02]]},
  {"lambda": 4, "axis": [0, 0, 1], "vertices": [[1, 0, 0], [0, 1, 0], [-1, 0, 0]]},
  {"lambda": 40, "axis": [0, 0, 1], "vertices": [[0.1, 0, -1], [0, 0.1, -1], [-0.1, -0.1, -1]]}
]"#;

#[test]
fn methods_and_backends_agree_and_degenerate_cases_are_finite() {
    let exact = numbers(&integrate(&["--method", "exact"], CASES));
    assert_eq!(exact.len(), 5);
    assert!(exact.iter().all(|v| v.is_finite()));
    assert_eq!(exact[3], 0.0, "the shading point lies in this polygon's plane");
    assert!(exact[4] > 0.0 && exact[4] < 1e-30, "behind the lobe: tiny but positive, got {}", exact[4]);
    let totals: Vec<f64> = [12.5f64, 0.5, 3000.0, 4.0, 40.0].iter().map(|l| sgltc::math::sg::lobe_total(*l)).collect();
    for method in ["ltc", "taylor", "best"] {
        let cpu = numbers(&integrate(&["--method", method], CASES));
        let gpu = numbers(&integrate(&["--method", method, "--backend", "gpu"], CASES));
        for i in 0..5 {
            assert!((cpu[i] - gpu[i]).abs() <= 1e-4 * totals[i], "{method} case {i}: cpu {} gpu {}", cpu[i], gpu[i]);
        }
        if method != "ltc" {
            for i in 0..5 {
                assert!((cpu[i] - exact[i]).abs() <= 0.01 * totals[i], "{method} case {i}");
            }
        }
    }
}

fn fails_with(args: &[&str], stdin: &str, needle: &str) {
    let out = integrate(args, stdin);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "exit code for {stdin:?}; stderr {err}");
    assert!(out.stdout.is_empty(), "nothing on stdout for {stdin:?}");
    assert!(err.contains(needle), "stderr {err:?} should contain {needle:?}");
}

#[test]
fn bad_input_is_named_and_rejected() {
    let tri = r#""vertices": [[1, 0, 1], [0, 1, 1], [0, 0, 1]]"#;
    fails_with(&[], "[{\"lambda\": 1,", "malformed JSON at line 1");
    fails_with(&[], "{}", "must be a JSON array");
    fails_with(
        &[],
        &format!(r#"[{{"lambda": 1, "axis": [0,0,1], {tri}}}, {{"lambda": NaN, "axis": [0,0,1], {tri}}}]"#),
        "case 1: lambda is not a finite number",
    );
    fails_with(&[], &format!(r#"[{{"lambda": -2, "axis": [0,0,1], {tri}}}]"#), "case 0: lambda must be > 0");
    fails_with(&[], &format!(r#"[{{"lambda": 0, "axis": [0,0,1], {tri}}}]"#), "case 0: lambda must be > 0");
    fails_with(&[], &format!(r#"[{{"lambda": 2, "axis": [0,0,0], {tri}}}]"#), "case 0: axis is the zero vector");
    fails_with(
        &[],
        r#"[{"lambda": 2, "axis": [0,0,1], "vertices": [[1,0,1],[0,1,1]]}]"#,
        "case 0: a polygon needs at least 3 vertices (got 2)",
    );
    fails_with(
        &[],
        r#"[{"lambda": 2, "axis": [0,0,1], "vertices": [[1,0,1],[0,Infinity,1],[0,0,1]]}]"#,
        "case 0: vertex 1 has a NaN or infinite component",
    );
    fails_with(
        &[],
        r#"[{"lambda": 2, "axis": [0,0,1], "vertices": [[1,0,1],[0,1e999,1],[0,0,1]]}]"#,
        "case 0: vertex 1 has a NaN",
    );
    fails_with(
        &[],
        r#"[{"lambda": 2, "axis": [0,0,1], "vertices": [[1,0,1],[0,0,0],[0,1,1]]}]"#,
        "case 0: vertex 1 is at the shading point",
    );
    fails_with(&[], r#"[{"lambda": 2, "axis": [0,0,1]}]"#, "case 0: missing field \"vertices\"");
    fails_with(&["--method", "magic"], "[]", "invalid value 'magic' for '--method");
    fails_with(&["--input", "/no/such/file.json"], "", "cannot read /no/such/file.json");
}

#[test]
fn asg_cases_integrate_by_every_method() {
    // The plane z = 1 as a huge square holds all but 1e-12 of an isotropic lobe (π φ₁(λ));
    // the same square tilted so that only its half z > 0 faces the lobe, and an anisotropic
    // lobe over a small quad, whose tangent need be neither unit nor across the axis.
    let cases = r#"[
      {"lambda": 8, "mu": 8, "axis": [0, 0, 1], "tangent": [1, 0, 0],
       "vertices": [[-1e6, -1e6, 1], [1e6, -1e6, 1], [1e6, 1e6, 1], [-1e6, 1e6, 1]]},
      {"lambda": 40, "mu": 8, "axis": [0, 0, 3], "tangent": [2, 0, 5],
       "vertices": [[-0.1, -0.1, 1], [0.1, -0.1, 1], [0.1, 0.1, 1], [-0.1, 0.1, 1]]},
      {"lambda": 8, "mu": 40, "axis": [0, 0, 1], "tangent": [0, 1, 0],
       "vertices": [[-0.1, -0.1, 1], [0.1, -0.1, 1], [0.1, 0.1, 1], [-0.1, 0.1, 1]]}
    ]"#;
    let v = numbers(&integrate(&["--lobe", "asg", "--method", "exact"], cases));
    assert_eq!(v.len(), 3);
    let whole = std::f64::consts::PI * (1.0 - (-8f64).exp()) / 8.0;
    assert!((v[0] / whole - 1.0).abs() < 1e-9, "{} vs {whole}", v[0]);
    // The third is the second with λ and μ given the other way round and the tangent turned
    // a quarter: the same lobe.
    assert!(v[1] > 0.0 && (v[1] - v[2]).abs() < 1e-14, "{v:?}");
    // The fitted methods, on the CPU and the GPU, track it (to their accuracy, and to 1e-4
    // of each other); out of the GPU's range, named.
    let cpu_best = numbers(&integrate(&["--lobe", "asg", "--method", "best"], cases));
    let cpu_ltc = numbers(&integrate(&["--lobe", "asg", "--method", "ltc"], cases));
    let gpu_best = numbers(&integrate(&["--lobe", "asg", "--method", "best", "--backend", "gpu"], cases));
    for i in 0..3 {
        assert!((cpu_best[i] - v[i]).abs() < 0.01 * whole, "case {i}: best {} vs exact {}", cpu_best[i], v[i]);
        assert!((cpu_ltc[i] - v[i]).abs() < 0.2 * whole, "case {i}: ltc {} vs exact {}", cpu_ltc[i], v[i]);
        assert!(
            (gpu_best[i] - cpu_best[i]).abs() < 1e-4 * whole,
            "case {i}: GPU {} vs CPU {}",
            gpu_best[i],
            cpu_best[i]
        );
    }
    let sharp = r#"[{"lambda": 1e7, "mu": 80, "axis": [0, 0, 1], "tangent": [1, 0, 0], "vertices": [[0, 0, 1], [1, 0, 1], [0, 1, 1]]}]"#;
    fails_with(
        &["--lobe", "asg", "--method", "best", "--backend", "gpu"],
        sharp,
        "case 0: lambda 1e7 and mu 8e1 must be in",
    );
    fails_with(&["--lobe", "asg", "--method", "exact", "--backend", "gpu"], "[]", "exact is CPU only");
    fails_with(
        &["--lobe", "asg", "--method", "exact"],
        r#"[{"lambda": 4, "axis": [0, 0, 1], "vertices": []}]"#,
        "case 0: missing field \"mu\"",
    );
    let parallel = r#"[{"lambda": 4, "mu": 2, "axis": [0, 0, 1], "tangent": [0, 0, -2], "vertices": [[0, 0, 1], [1, 0, 1], [0, 1, 1]]}]"#;
    fails_with(&["--lobe", "asg", "--method", "exact"], parallel, "case 0: the tangent");
}
