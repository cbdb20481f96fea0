//! `sgltc render` and `sgltc compare` end to end, and their errors on bad input: a clear
//! message, exit code 2, no panic, and no output file left behind.

use std::path::{Path, PathBuf};

mod common;
use common::sgltc;

fn scratch(name: &str) -> PathBuf {
    common::scratch("cli-render", name)
}

#[test]
fn renders_the_default_scene_and_compares_renders() {
    let dir = scratch("ok");
    let (png, a, b, err) = (dir.join("out.png"), dir.join("a.pfm"), dir.join("b.pfm"), dir.join("err.png"));
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let out = sgltc(&["render", "--size", "40x30", "--output", "indirect", "--hdr", &s(&a), "--out", &s(&png)]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("adapter"), "prints the adapter: {stderr}");
    let img = image::open(&png).unwrap();
    assert_eq!((img.width(), img.height()), (40, 30));
    let out = sgltc(&[
        "render",
        "--size",
        "40x30",
        "--mode",
        "ltc",
        "--output",
        "indirect",
        "--hdr",
        &s(&b),
        "--out",
        &s(&png),
    ]);
    assert!(out.status.success());
    let out = sgltc(&["compare", &s(&a), &s(&b), "--out", &s(&err)]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rel = v["relative_rmse"].as_f64().unwrap();
    // Two chains (`best`'s refined receiver against the paper's): 0.22 at this size.
    assert!(rel > 0.0 && rel < 0.35, "taylor vs ltc relative RMSE {rel}");
    assert!(image::open(&err).is_ok());
    let fig = dir.join("fig.png");
    let out = sgltc(&["montage", &format!("{}=render", s(&png)), &format!("{}=error", s(&err)), "--out", &s(&fig)]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let (fig, err) = (image::open(&fig).unwrap(), image::open(&err).unwrap());
    assert!(fig.width() > 40 + err.width() && fig.height() > err.height(), "both images side by side");
}

fn fails(args: &[&str], needle: &str, out_file: &Path) {
    let out = sgltc(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(stderr.contains(needle), "{args:?}: {stderr:?} should mention {needle:?}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out_file.exists(), "{args:?} left {} behind", out_file.display());
}

#[test]
fn bad_input_is_reported_without_output() {
    let dir = scratch("bad");
    let png = dir.join("out.png");
    let o = png.to_str().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n";
    let mtl =
        write("m.mtl", "newmtl reflector_a\nKd 0.5 0.5 0.5\nKs 0.2 0.2 0.2\nNs 50\nnewmtl plain\nKd 0.5 0.5 0.5\n");
    let _ = mtl;
    fails(&["render", "--scene", "/no/such/scene.obj", "--out", o], "cannot read /no/such/scene.obj", &png);
    let bad = write("bad.obj", "v 0 0 0\nv 1 zero 0\nf 1 2 3\n");
    fails(&["render", "--scene", &bad, "--out", o], "malformed OBJ", &png);
    let nomtl = write("nomtl.obj", &format!("mtllib missing.mtl\nusemtl reflector_a\n{tri}"));
    fails(&["render", "--scene", &nomtl, "--out", o], "missing.mtl", &png);
    write("plain.obj", &format!("mtllib m.mtl\nusemtl plain\n{tri}o bare\nusemtl reflector_a\n"));
    let bare = write("bare.json", "{\"obj\": \"plain.obj\", \"reflectors\": [\"bare\"]}");
    fails(&["render", "--scene", &bare, "--out", o], "has no reflectors", &png);
    let nan = write("nan.obj", &format!("mtllib m.mtl\nusemtl reflector_a\n{tri}v nan 0 0\nf 1 2 4\n"));
    fails(&["render", "--scene", &nan, "--out", o], "NaN", &png);
    let json = write("scene.json", "{\"obj\": \"plain.obj\", \"camera\": [1, 2]}");
    fails(&["render", "--scene", &json, "--out", o], "malformed scene file", &png);
    fails(&["render", "--size", "0x10", "--out", o], "--size", &png);
    fails(&["render", "--size", "big", "--out", o], "--size", &png);
    fails(&["render", "--mode", "magic", "--out", o], "invalid value 'magic' for '--mode", &png);
    fails(&["render", "--indirect-scale", "0.25", "--out", o], "--indirect-scale", &png);
    fails(&["render", "--indirect-scale", "nan", "--out", o], "possible values: 1, 0.5", &png);
    fails(&["render", "--visibility", "yes", "--out", o], "possible values: on, off", &png);
    fails(&["render", "--cull", "1", "--out", o], "--cull", &png);
    fails(&["render", "--cull", "NaN", "--out", o], "or off", &png);
    let nowhere = Path::new("/no/such/dir/out.png");
    fails(&["render", "--size", "8x8", "--out", nowhere.to_str().unwrap()], "cannot write", nowhere);
    let pfm = write("x.pfm", "not a pfm");
    fails(&["compare", &pfm, &pfm, "--out", o], "not a colour PFM", &png);
    fails(&["montage", "/no/such.png", "--out", o], "cannot read /no/such.png", &png);
}

#[test]
fn hdr_output_as_openexr_holds_the_pfm_values() {
    let dir = scratch("exr");
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let (exr, pfm, png) = (dir.join("a.exr"), dir.join("a.pfm"), dir.join("a.png"));
    for hdr in [&exr, &pfm] {
        let out = sgltc(&["render", "--size", "24x18", "--output", "indirect", "--hdr", &s(hdr), "--out", &s(&png)]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    }
    // Read with the exr crate itself, not with sgltc's reader.
    let image = exr::prelude::read_first_rgba_layer_from_file(
        &exr,
        |size, _| (size.width(), vec![[0f32; 3]; size.width() * size.height()]),
        |(w, px): &mut (usize, Vec<[f32; 3]>), at, (r, g, b, _a): (f32, f32, f32, f32)| {
            px[at.y() * *w + at.x()] = [r, g, b]
        },
    )
    .unwrap();
    let (w, values) = image.layer_data.channel_data.pixels;
    let reference = sgltc::render::output::HdrImage::from_pfm(&std::fs::read(&pfm).unwrap(), "a.pfm").unwrap();
    assert_eq!((w as u32, values.len()), (reference.width, reference.rgb.len()));
    assert_eq!(values, reference.rgb, "the EXR holds exactly the PFM's values");
    assert!(values.iter().any(|p| p[0] > 0.0));
    // `compare` reads both formats.
    let out = sgltc(&["compare", &s(&exr), &s(&pfm), "--out", &s(&dir.join("e.png"))]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["rmse"], 0.0, "{v}");
}
