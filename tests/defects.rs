//! The defects a hostile-but-fair probe of every entry point found, one test each: every one
//! of them failed before its fix (a panic, NaN printed with exit 0, a valid input refused, a
//! black or wrong image, an unbounded allocation, a mixed-up exit code).

use std::path::{Path, PathBuf};

mod common;

fn scratch(name: &str) -> PathBuf {
    common::scratch("defects", name)
}

fn s(p: &Path) -> String {
    p.to_str().unwrap().to_string()
}

/// Runs `sgltc args` with `stdin`; returns (exit code, stdout, stderr).
fn run_with_input(args: &[&str], stdin: &str) -> (Option<i32>, String, String) {
    use std::io::Write;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_sgltc"))
        .args(args)
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(stdin.as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    (out.status.code(), text(&out.stdout), text(&out.stderr))
}

/// Exit 2, the message on stderr, nothing on stdout, no panic, `out` not written.
fn rejected(args: &[&str], stdin: &str, needle: &str, out: Option<&Path>) {
    let (code, stdout, stderr) = run_with_input(args, stdin);
    assert_eq!(code, Some(2), "{args:?}: {stderr}");
    assert!(stderr.contains(needle), "{args:?}: stderr {stderr:?} should mention {needle:?}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(stdout.is_empty(), "{args:?} printed {stdout:?}");
    if let Some(o) = out {
        assert!(!o.exists(), "{args:?} left {} behind", o.display());
    }
}

/// The numbers `integrate` printed: valid JSON, every one finite.
fn numbers(args: &[&str], stdin: &str) -> Vec<f64> {
    let (code, stdout, stderr) = run_with_input(args, stdin);
    assert_eq!(code, Some(0), "{args:?}: {stderr}");
    let v: Vec<f64> = serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}): {stdout}"));
    assert!(v.iter().all(|x| x.is_finite()), "{stdout}");
    v
}

fn case(lambda: &str, axis: &str, vertices: &str) -> String {
    format!(r#"[{{"lambda": {lambda}, "axis": {axis}, "vertices": {vertices}}}]"#)
}

const TRI: &str = "[[0.1,0,1],[0,0.2,1],[-0.1,-0.1,1]]";

#[test]
fn integrate_never_prints_nan_and_says_what_each_backend_takes() {
    // Taylor at λ = 1e160 printed [NaN]; every method beyond 1e100 is now an error.
    for m in ["exact", "ltc", "taylor"] {
        rejected(&["integrate", "--method", m], &case("1e160", "[0,0,1]", TRI), "case 0: lambda 1e160 is beyond", None);
    }
    // The GPU printed NaN for λ ≥ 1e30 or ≤ 1e-39, and 0 from `exact` for λ ≤ 1e-15: below
    // 1e-9 no backend takes λ (taylor's series overflow f64 there), and the GPU's own range
    // is narrower still.
    for (l, why) in [
        ("1e-39", "is below 1e-9"),
        ("1e-15", "is below 1e-9"),
        ("1e-7", "outside the GPU"),
        ("1e30", "outside the GPU"),
    ] {
        rejected(&["integrate", "--method", "exact", "--backend", "gpu"], &case(l, "[0,0,1]", TRI), why, None);
    }
    // Within the ranges: finite on both backends, and the CPU is right at tiny λ.
    for l in ["1e-6", "1e15"] {
        for b in ["cpu", "gpu"] {
            numbers(&["integrate", "--method", "taylor", "--backend", b], &case(l, "[0,0,1]", TRI));
        }
    }
}

#[test]
fn integrals_lie_within_zero_and_the_lobe_total() {
    // `best` gave −0.0005 of the total for one triangle and 1.001 of it for another (found by
    // a random search before the fix); integrals of a positive lobe lie in [0, total].
    let negative = case(
        "30591.70699391661",
        "[0,0,1]",
        "[[3.5245877313267346,0.5266088840821926,-2.24587244393653],[-0.027016769003227765,-0.04256431372966102,\
         0.13301300469378988],[321.32252837120035,360.7706411932588,-64.54662642929118]]",
    );
    let over = case(
        "5601.801065244275",
        "[0,0,1]",
        "[[-79.55312484591771,-67.63694225353358,441.4762841872001],[-478.5283515507684,268.0286356102689,\
         39.27993989500127],[1.4821185707306597,-0.48564886541779373,2.125141450499097]]",
    );
    for (text, lambda) in [(negative, 30591.70699391661f64), (over, 5601.801065244275)] {
        let total = 2.0 * std::f64::consts::PI / lambda * (1.0 - (-2.0 * lambda).exp());
        for b in ["cpu", "gpu"] {
            for m in ["exact", "ltc", "taylor"] {
                let v = numbers(&["integrate", "--method", m, "--backend", b], &text)[0];
                assert!((0.0..=total).contains(&v), "{m} {b}: {v} outside [0, {total}]");
            }
        }
    }
}

#[test]
fn valid_axes_and_huge_triangles_are_integrated() {
    // An axis of length 1e-170 or 1e308 was "the zero vector".
    for axis in ["[0,0,1e-170]", "[0,0,1e308]", "[1e-300,1e-300,1e-300]"] {
        numbers(&["integrate", "--method", "exact"], &case("10", axis, TRI));
    }
    // A huge triangle 1e-7 of its size from the lobe's plane: 0 on the GPU, 0.88 of the
    // total on the CPU. It covers nearly the whole upper hemisphere.
    let huge = case("10", "[0,0,1]", "[[1e6,0,0.1],[-5e5,8.66e5,0.1],[-5e5,-8.66e5,0.1]]");
    let cpu = numbers(&["integrate", "--method", "exact"], &huge)[0];
    let gpu = numbers(&["integrate", "--method", "exact", "--backend", "gpu"], &huge)[0];
    let total = 2.0 * std::f64::consts::PI / 10.0;
    assert!(cpu > 0.9 * total && (gpu - cpu).abs() <= 1e-4 * total, "cpu {cpu} gpu {gpu}");
}

#[test]
fn compare_rejects_lying_headers_and_prints_json() {
    let dir = scratch("compare");
    let out = dir.join("err.png");
    // A header claiming 2147483648² pixels wrapped the byte count and aborted allocating.
    let huge = dir.join("huge.pfm");
    std::fs::write(&huge, b"PF\n2147483648 2147483648\n-1.0\n\0\0\0\0").unwrap();
    rejected(&["compare", &s(&huge), &s(&huge), "--out", &s(&out)], "", "more pixels than the file holds", Some(&out));
    // A black reference printed `inf` (not JSON): now null, and said.
    let black = dir.join("black.pfm");
    let mut pfm = b"PF\n2 1\n-1.0\n".to_vec();
    pfm.extend(std::iter::repeat_n(0u8, 24));
    std::fs::write(&black, &pfm).unwrap();
    let (code, stdout, stderr) = run_with_input(&["compare", &s(&black), &s(&black), "--out", &s(&out)], "");
    assert_eq!(code, Some(0), "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{e}: {stdout}"));
    assert!(v["relative_rmse"].is_null() && v["rmse"] == 0.0, "{stdout}");
    assert!(stderr.contains("black everywhere"), "{stderr}");
    // NaN pixels are named, not averaged into a NaN RMSE.
    let nan = dir.join("nan.pfm");
    let mut pfm = b"PF\n2 1\n-1.0\n".to_vec();
    pfm.extend(f32::NAN.to_le_bytes().iter().chain(std::iter::repeat_n(&0u8, 20)));
    std::fs::write(&nan, &pfm).unwrap();
    rejected(&["compare", &s(&nan), &s(&black), "--out", &s(&dir.join("e2.png"))], "", "pixel (0, 0) is NaN", None);
}

#[test]
fn outputs_are_what_their_names_say() {
    let dir = scratch("outputs");
    let png = dir.join("o.png");
    // `--hdr o.png --out o.png` left PFM bytes in the PNG: each output is checked by name.
    rejected(&["render", "--size", "8x6", "--hdr", &s(&png), "--out", &s(&png)], "", "must end in .pfm", Some(&png));
    // `--out x.jpg` wrote PNG bytes.
    let jpg = dir.join("x.jpg");
    rejected(&["render", "--size", "8x6", "--out", &s(&jpg)], "", "must end in .png", Some(&jpg));
    rejected(&["compare", "a.pfm", "b.pfm", "--out", &s(&jpg)], "", "must end in .png", Some(&jpg));
}

#[test]
fn debug_pixel_outside_the_image_is_an_error_not_a_panic() {
    rejected(&["debug-pixel", "--x", "1000", "--y", "0", "--size", "16x12"], "", "outside the 16x12 image", None);
}

#[test]
fn scene_requests_are_bounded_before_anything_is_allocated() {
    let dir = scratch("bounded");
    let out = dir.join("o.png");
    // synthetic:4000000000 grew past 8 GB.
    rejected(&["render", "--scene", "synthetic:4000000000", "--out", &s(&out)], "", "524288 allowed", Some(&out));
    // reflector_edge 1e-9 asked for hundreds of GB (and on a small mesh was silently clamped).
    let scene = write_scene(&dir, "tiny_edge", TRIANGLE_OBJ, r#"{"obj": "tiny_edge.obj", "reflector_edge": 1e-9}"#);
    rejected(&["render", "--scene", &scene, "--out", &s(&out)], "", "would split the reflectors into", Some(&out));
}

const TRIANGLE_OBJ: &str = "mtllib m.mtl\nusemtl reflector_a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\n\
                            f 1//1 2//1 3//1\nusemtl plain\nf 1//1 2//1 4//1\n";
const MTL: &str = "newmtl reflector_a\nKd 0.5 0.5 0.5\nKs 0.2 0.2 0.2\nNs 50\nnewmtl plain\nKd 0.5 0.5 0.5\n";

/// Writes `name.obj` (with `m.mtl`) and `name.json` into `dir`; returns the scene file.
fn write_scene(dir: &Path, name: &str, obj: &str, json: &str) -> String {
    std::fs::write(dir.join(format!("{name}.obj")), obj).unwrap();
    std::fs::write(dir.join("m.mtl"), MTL).unwrap();
    let p = dir.join(format!("{name}.json"));
    std::fs::write(&p, json).unwrap();
    s(&p)
}

#[test]
fn scenes_that_would_draw_wrong_images_are_errors() {
    let dir = scratch("scenes");
    let out = dir.join("o.png");
    let cases = [
        // A camera whose up is parallel to the view, or zero, drew a black image.
        (
            "up_parallel",
            r#"{"obj": "up_parallel.obj", "camera": {"eye": [0, 3, 0], "target": [0, 0, 0], "up": [0, 1, 0]}}"#,
            "parallel to the view",
        ),
        (
            "up_zero",
            r#"{"obj": "up_zero.obj", "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 0, 0]}}"#,
            "is zero",
        ),
        // Negative light colours gave negative radiance; 3e38 gave inf pixels.
        (
            "neg_light",
            r#"{"obj": "neg_light.obj", "lights": [{"position": [0, 0, 2], "color": [1, -1, 1], "intensity": 1}]}"#,
            "must not be negative",
        ),
        (
            "hot_light",
            r#"{"obj": "hot_light.obj", "lights": [{"position": [0, 0, 2], "intensity": 3e38}]}"#,
            "f32 radiance",
        ),
        // A reflector name that matches nothing was silently ignored.
        ("unknown", r#"{"obj": "unknown.obj", "reflectors": ["no_such_thing"]}"#, "names no object or material"),
    ];
    for (name, json, needle) in cases {
        let scene = write_scene(&dir, name, TRIANGLE_OBJ, json);
        rejected(&["render", "--scene", &scene, "--size", "8x6", "--out", &s(&out)], "", needle, Some(&out));
    }
    // Negative Kd or Ks gave negative radiance.
    std::fs::write(dir.join("neg.mtl"), "newmtl reflector_a\nKd 0.5 -0.5 0.5\n").unwrap();
    let neg = dir.join("neg.obj");
    std::fs::write(&neg, TRIANGLE_OBJ.replace("m.mtl", "neg.mtl")).unwrap();
    rejected(
        &["render", "--scene", &s(&neg), "--size", "8x6", "--out", &s(&out)],
        "",
        "must lie in [0, 1]",
        Some(&out),
    );
}

#[test]
fn zero_normals_and_latin1_comments_render_finite_images() {
    let dir = scratch("normals");
    // A zero `vn` drew NaN pixels; a Latin-1 byte in a comment failed the whole file.
    let mut obj = b"# caf\xe9\n".to_vec();
    obj.extend_from_slice(
        b"mtllib m.mtl\nusemtl reflector_a\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nvn 0 0 0\nvn 0 1 0\n\
          f 1//1 3//1 2//1\nf 1//2 4//2 3//2\nusemtl plain\nv -1 0 -1\nv 1 0 -1\nv 0 1 -1\nf 5//1 6//1 7//1\n",
    );
    std::fs::write(dir.join("z.obj"), &obj).unwrap();
    std::fs::write(dir.join("m.mtl"), MTL).unwrap();
    let (pfm, png) = (dir.join("z.pfm"), dir.join("z.png"));
    let (code, _, stderr) = run_with_input(
        &["render", "--scene", &s(&dir.join("z.obj")), "--size", "16x12", "--hdr", &s(&pfm), "--out", &s(&png)],
        "",
    );
    assert_eq!(code, Some(0), "{stderr}");
    let img = sgltc::render::output::HdrImage::from_pfm(&std::fs::read(&pfm).unwrap(), "z.pfm").unwrap();
    assert!(img.rgb.iter().all(|p| p.iter().all(|c| c.is_finite())), "NaN pixels");
    assert!(img.rgb.iter().any(|p| p[0] > 0.0), "lit");
}

#[test]
fn write_failures_have_their_own_exit_code() {
    // A full disk or a refused write was exit 2, like bad input; now 3. /proc refuses new
    // files even to root.
    let (code, _, stderr) = run_with_input(&["render", "--size", "8x6", "--out", "/proc/sgltc-test.png"], "");
    assert_eq!(code, Some(3), "{stderr}");
    assert!(stderr.contains("cannot write /proc/sgltc-test.png"), "{stderr}");
    // A directory that does not exist is still bad input.
    let (code, _, _) = run_with_input(&["render", "--size", "8x6", "--out", "/no/such/dir/o.png"], "");
    assert_eq!(code, Some(2));
}
