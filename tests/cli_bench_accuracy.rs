//! `sgltc bench-accuracy` end to end, for SGs and ASGs (`--lobe asg`), on few triangles: the
//! JSON it writes has a row per band and method, `exact` is its own reference, the fitted
//! methods' errors are small and `best`'s below the paper form's, the GPU agrees with the CPU,
//! and bad arguments are refused. No times are asserted.

mod common;
use common::sgltc;

fn run(extra: &[&str], name: &str) -> serde_json::Value {
    let dir = common::scratch("cli-bench-accuracy", name);
    let json = dir.join("accuracy.json");
    let mut args = vec!["bench-accuracy", "--count", "60", "--gpu-batch", "512", "--json", json.to_str().unwrap()];
    args.extend_from_slice(extra);
    let out = sgltc(&args);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap()
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// Every row's checks; returns (the worst RMS of `ltc`, of `taylor`) over bands from λ = 2.
fn check_rows(rows: &[serde_json::Value]) -> (f64, f64) {
    let (mut ltc, mut best) = (0.0f64, 0.0f64);
    for r in rows {
        let method = r["method"].as_str().unwrap();
        let (rms, max) = (num(&r["rms"]), num(&r["max"]));
        assert!(num(&r["cpu_ns_per_triangle"]) > 0.0, "{r}");
        if method == "exact" {
            assert_eq!((rms, max), (0.0, 0.0), "exact is the reference: {r}");
            continue;
        }
        assert!(rms.is_finite() && rms <= max && max < 0.5, "{r}");
        // The GPU's values are the CPU method's to f32 rounding.
        let gpu_rms = num(&r["gpu_rms"]);
        assert!((gpu_rms - rms).abs() <= 1e-4, "GPU RMS {gpu_rms} vs CPU {rms}: {r}");
        assert!(num(&r["gpu_ns_per_triangle"]) > 0.0, "{r}");
        if num(&r["band"][0]) >= 2.0 {
            match method {
                "ltc" => ltc = ltc.max(rms),
                _ => best = best.max(rms),
            }
        }
    }
    (ltc, best)
}

#[test]
fn sg_and_asg_accuracy_figures_are_complete_and_consistent() {
    let sg = run(&[], "sg");
    let rows = sg["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 4 * 3, "4 λ bands × exact, ltc, taylor");
    let (ltc, best) = check_rows(rows);
    assert!(best < 0.1 * ltc, "SG best {best} against ltc {ltc}");

    let asg = run(&["--lobe", "asg"], "asg");
    let rows = asg["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 4 * 3 * 3, "4 λ bands × 3 anisotropy bands × 3 methods");
    let (ltc, best) = check_rows(rows);
    assert!(best < 0.3 * ltc && best < 3e-3, "ASG best {best} against ltc {ltc}");
    // The cost baseline: SG best on each λ band's SG triangles, in the same run.
    let baseline = asg["sg_best_gpu_ns_per_triangle"].as_array().unwrap();
    assert_eq!(baseline.len(), 4);
    assert!(baseline.iter().all(|b| num(&b["gpu_ns_per_triangle"]) > 0.0));
}

#[test]
fn bench_accuracy_refuses_bad_arguments() {
    for (args, why) in [
        (&["bench-accuracy", "--count", "0"][..], "--count and --gpu-batch must be at least 1"),
        (&["bench-accuracy", "--lobe", "asg", "--gpu-batch", "0"][..], "--count and --gpu-batch must be at least 1"),
        (&["bench-accuracy", "--lobe", "vmf"][..], "invalid value 'vmf'"),
    ] {
        let out = sgltc(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && out.stdout.is_empty() && stderr.contains(why), "{args:?}: {stderr}");
    }
}
