//! `sgltc bench` end to end at a tiny size: the figures it writes are complete and consistent
//! (every scene × mode × culled/unculled, culling keeps at most all evaluations and costs
//! little error), and bad arguments are refused without output. No times are asserted.

use std::path::PathBuf;

mod common;
use common::sgltc;

fn scratch(name: &str) -> PathBuf {
    common::scratch("cli-bench", name)
}

#[test]
fn bench_writes_consistent_figures() {
    let dir = scratch("ok");
    let json = dir.join("bench.json");
    let out = sgltc(&[
        "bench",
        "--size",
        "32x24",
        "--frames",
        "1",
        "--max-triangles",
        "256",
        "--no-reference",
        "--half-size",
        "32x24",
        "--json",
        json.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("ltc/exact"), "prints the cost ratios: {stdout}");
    let doc: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let all_rows = doc["rows"].as_array().unwrap();
    let (rows, half): (Vec<_>, Vec<_>) = all_rows.iter().cloned().partition(|r| r["indirect_scale"] == 1.0);
    // default and cornell-glossy, each also without contact refinement (`-uniform`),
    // synthetic-64, synthetic-256; ltc, taylor, exact; uncut and cut.
    assert_eq!(rows.len(), 6 * 3 * 2, "{rows:#?}");
    assert!(stdout.contains("contact refinement (scene::refine) against uniform subdivision"), "{stdout}");
    let triangles = |scene: &str| {
        rows.iter().find(|r| r["scene"] == scene).and_then(|r| r["reflector_triangles"].as_u64()).unwrap()
    };
    for scene in ["default", "cornell-glossy"] {
        let (uniform, refined) = (triangles(&format!("{scene}-uniform")), triangles(scene));
        assert!(refined > uniform, "{scene}: contact refinement adds pieces ({uniform} -> {refined})");
    }
    // Half resolution on the four real scenes (at 32x24, as asked by --half-size), cut and uncut.
    assert_eq!(half.len(), 4 * 3 * 2, "{half:#?}");
    for h in &half {
        assert_eq!(h["indirect_scale"], 0.5);
        assert!(!h["scene"].as_str().unwrap().starts_with("synthetic"), "{h}");
        let full = rows
            .iter()
            .find(|r| r["scene"] == h["scene"] && r["mode"] == h["mode"] && r["culled"] == h["culled"])
            .unwrap();
        let quarter = (16.0 * 12.0) / (32.0 * 24.0);
        let (he, fe) =
            (h["pixel_triangle_evaluations"].as_f64().unwrap(), full["pixel_triangle_evaluations"].as_f64().unwrap());
        assert!((he - quarter * fe).abs() <= 1e-9 * fe, "a quarter of the pixels shaded: {h}");
        let err = h["relative_rmse_vs_unculled"].as_f64().unwrap();
        assert!(err > 0.0 && err < 0.5, "half against full resolution at 32x24: {err} in {h}");
        assert!(h["ms_per_frame"].as_f64().unwrap() > 0.0, "{h}");
    }
    for pair in rows.chunks(2) {
        let (full, culled) = (&pair[0], &pair[1]);
        assert_eq!(full["culled"], false);
        assert_eq!(culled["culled"], true);
        assert_eq!(full["scene"], culled["scene"]);
        let ms = full["ms_per_frame"].as_f64().unwrap();
        assert!(ms.is_finite() && ms > 0.0, "{full}");
        let all = full["pixel_triangle_evaluations"].as_f64().unwrap();
        let n = full["reflector_triangles"].as_f64().unwrap();
        assert_eq!(all, 32.0 * 24.0 * n, "{full}");
        let kept = culled["pixel_triangle_evaluations"].as_f64().unwrap();
        assert!(kept > 0.0 && kept <= all, "culling keeps {kept} of {all}");
        let err = culled["relative_rmse_vs_unculled"].as_f64().unwrap();
        // At 32x24 the default scene's tiles reach the cut's 512 entries; with the refined
        // receiver's signed rest (docs/method.md §2.2) its cut was 0.035 off the uncut image
        // (under 0.03 before it), and 0.054 since the uncut chain splits large pieces and takes
        // the reflector's rest, which the cut's clusters do not.
        assert!((0.0..0.08).contains(&err), "cut error {err} in {culled}");
        let per_pixel = culled["evaluations_per_pixel"].as_f64().unwrap();
        assert!((per_pixel - kept / (32.0 * 24.0)).abs() < 1e-9, "{culled}");
        // Against the uncut `exact` image: the cut's error plus the mode's own (`ltc` is the
        // paper's chain, whose receiver differs from `exact`'s refined one, and which keeps each
        // lobe's mean shadow where `exact` takes it over the lobe's footprint: 0.34 on the
        // scene without contact refinement, most of it under the sphere).
        let vs_exact = culled["relative_rmse_vs_unculled_exact"].as_f64().unwrap();
        let most = if culled["mode"] == "ltc" { 0.45 } else { 0.1 };
        assert!(vs_exact.is_finite() && vs_exact < most, "{culled}");
    }
    assert!(image::open(dir.join("bench.png")).is_ok(), "plot written beside the JSON");
}

#[test]
fn bench_refuses_bad_arguments() {
    let dir = scratch("bad");
    let json = dir.join("bench.json");
    let j = json.to_str().unwrap();
    for (args, needle) in [
        (vec!["bench", "--cull", "2", "--json", j], "--cull"),
        (vec!["bench", "--size", "0x4", "--json", j], "--size"),
        (vec!["bench", "--modes", "reference", "--json", j], "--modes"),
        // The quick profile checks its budget like the full one, before measuring anything.
        (vec!["bench", "--quick", "--cull", "NaN", "--json", j], "--cull"),
        (vec!["bench", "--quick=yes", "--json", j], "--quick"),
        (vec!["bench", "--half-size", "big", "--json", j], "--half-size"),
    ] {
        let out = sgltc(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
        assert!(!json.exists(), "{args:?} left a file behind");
    }
}
