//! Property tests of the loaders (proptest, fixed seed, bounded counts): OBJ + MTL text and
//! scene files built from their grammar with every kind of bad token mixed in; glTF files
//! (the test room of `common::gltf_room`) with fields set to wrong values, bytes flipped and
//! ends cut off; and PFM and EXR files from valid ones bent out of shape. No input may panic; every scene a loader accepts
//! passes the renderer's validation, and a sample of them renders to finite pixels.
//!
//! Counts: `SGLTC_FUZZ_SCENES` (default 1000) scenes and as many glTF, PFM and EXR files; the maintainers'
//! long run sets `SGLTC_FUZZ_SCENES=10000` (README).

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use sgltc::render::output::HdrImage;
use sgltc::render::{Mode, Output, Settings};
use sgltc::scene::{file, obj, Scene};

mod common;

fn count(default: u32) -> u32 {
    std::env::var("SGLTC_FUZZ_SCENES").ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

fn runner(cases: u32, seed: u8) -> TestRunner {
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]))
}

/// A number as an OBJ/MTL/JSON writer might put it, now and then a broken one.
fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        12 => (-2.0f64..2.0).prop_map(|x| format!("{x:.3}")),
        12 => (0.0f64..1.0).prop_map(|x| format!("{x:.3}")),
        2 => (-40.0f64..40.0).prop_map(|e| format!("{:e}", 10f64.powf(e))),
        1 => Just("nan".to_string()),
        1 => Just("inf".to_string()),
        1 => Just("-1e39".to_string()),
        1 => Just("1,5".to_string()),
        1 => Just("".to_string()),
    ]
}

fn obj_line() -> impl Strategy<Value = String> {
    let idx = prop_oneof![8 => (1i32..9).prop_map(|i| i.to_string()), 1 => (-9i32..0).prop_map(|i| i.to_string()), 1 => Just("0".to_string()), 1 => Just("x".to_string())];
    let corner = (idx.clone(), prop::option::of(idx.clone())).prop_map(|(v, n)| match n {
        Some(n) => format!("{v}//{n}"),
        None => v,
    });
    prop_oneof![
        6 => (number(), number(), number()).prop_map(|(a, b, c)| format!("v {a} {b} {c}")),
        2 => (number(), number(), number()).prop_map(|(a, b, c)| format!("vn {a} {b} {c}")),
        5 => proptest::collection::vec(corner, 1..8).prop_map(|c| format!("f {}", c.join(" "))),
        1 => prop_oneof![Just("reflector_a"), Just("plain"), Just("missing"), Just("")].prop_map(|m| format!("usemtl {m}")),
        1 => prop_oneof![Just("o wall"), Just("g box"), Just("o")].prop_map(str::to_string),
        1 => Just("mtllib m.mtl".to_string()),
        1 => Just("mtllib gone.mtl".to_string()),
        1 => proptest::collection::vec(any::<u8>(), 0..12).prop_map(|b| format!("# {}", String::from_utf8_lossy(&b))),
        1 => "[ -~]{0,16}".prop_map(|s| s),
    ]
}

fn mtl_text() -> impl Strategy<Value = String> {
    let line = prop_oneof![
        2 => (number(), number(), number()).prop_map(|(a, b, c)| format!("Kd {a} {b} {c}")),
        2 => (number(), number(), number()).prop_map(|(a, b, c)| format!("Ks {a} {b} {c}")),
        1 => number().prop_map(|n| format!("Ns {n}")),
        1 => number().prop_map(|n| format!("Pr {n}")),
        1 => (number(), number(), number()).prop_map(|(a, b, c)| format!("Ke {a} {b} {c}")),
        // Anisotropic GGX (src/scene/obj.rs): often a valid strength, so that accepted scenes
        // render the chain's ASG paths too.
        1 => prop_oneof![number(), (0.0f32..=1.0).prop_map(|s| s.to_string())].prop_map(|n| format!("aniso {n}")),
        1 => (number(), number(), number()).prop_map(|(a, b, c)| format!("aniso_dir {a} {b} {c}")),
        1 => Just("anisor 0.5".to_string()),
        1 => prop_oneof![Just("newmtl reflector_a"), Just("newmtl plain")].prop_map(str::to_string),
    ];
    proptest::collection::vec(line, 0..4)
        .prop_map(|lines| format!("newmtl reflector_a\nKd 0.5 0.5 0.5\nKs 0.3 0.3 0.3\n{}\n", lines.join("\n")))
}

/// A plausible scene (a lit, glossy room corner) that the random lines then bend.
const BASE_OBJ: &str =
    "mtllib m.mtl\no wall\nusemtl reflector_a\nv -1 0 -1\nv 1 0 -1\nv 1 2 -1\nv -1 2 -1\nf 1 2 3 4\n\
                        o floor\nusemtl plain\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 5 8 7 6\n";

fn vec3() -> impl Strategy<Value = String> {
    (number(), number(), number()).prop_map(|(a, b, c)| format!("[{a}, {b}, {c}]"))
}

fn scene_json() -> impl Strategy<Value = String> {
    let light = (vec3(), vec3(), number())
        .prop_map(|(p, c, i)| format!(r#"{{"position": {p}, "color": {c}, "intensity": {i}}}"#));
    let parts = (
        prop::option::weighted(
            0.3,
            (vec3(), vec3(), vec3(), number()).prop_map(|(e, t, u, f)| {
                format!(r#""camera": {{"eye": {e}, "target": {t}, "up": {u}, "fov_y": {f}}}"#)
            }),
        ),
        prop::option::weighted(
            0.4,
            proptest::collection::vec(light, 0..6).prop_map(|l| format!(r#""lights": [{}]"#, l.join(", "))),
        ),
        prop::option::weighted(0.3, number().prop_map(|e| format!(r#""reflector_edge": {e}"#))),
        // Contact levels: the accepted ones small (each level may multiply a piece by four).
        prop::option::weighted(
            0.2,
            prop::sample::select(vec!["0", "2", "-1", "1.5", "9", "1e9", "4294967296", r#""x""#, "null"])
                .prop_map(|k| format!(r#""contact_levels": {k}"#)),
        ),
        prop::option::weighted(
            0.2,
            prop_oneof![Just(r#""reflectors": ["wall"]"#), Just(r#""reflectors": ["nothing"]"#), Just(r#""extra": 1"#)],
        ),
    );
    parts.prop_map(|(c, l, e, k, r)| {
        let mut fields = vec![r#""obj": "room.obj""#.to_string()];
        fields.extend([c, l, e, k, r.map(str::to_string)].into_iter().flatten());
        format!("{{{}}}", fields.join(", "))
    })
}

/// Loads like `sgltc render --scene room.json` does, from memory.
fn load(obj_text: &str, mtl: &str, json: &str) -> Result<Scene, String> {
    let desc: file::SceneFile = serde_json::from_str(json).map_err(|e| e.to_string())?;
    let (meshes, materials) = obj::load_text(
        "room.obj",
        obj_text,
        &|name| if name == "m.mtl" { Ok(mtl.to_string()) } else { Err(std::io::ErrorKind::NotFound.into()) },
        &desc.reflectors,
    )
    .map_err(|e| e.to_string())?;
    file::assemble("room.json", desc, sgltc::scene::Model::new(meshes, materials)).map_err(|e| e.to_string())
}

#[test]
fn scene_files_never_panic_and_accepted_ones_render_finite_pixels() {
    let strategy = (proptest::collection::vec(obj_line(), 0..8), mtl_text(), scene_json(), any::<bool>());
    let (accepted, rejected) = (std::cell::Cell::new(0u32), std::cell::Cell::new(0u32));
    let to_render: std::cell::RefCell<Vec<Scene>> = Default::default();
    runner(count(1000), 31)
        .run(&strategy, |(lines, mtl, json, keep_base)| {
            let obj_text = if keep_base { format!("{BASE_OBJ}{}\n", lines.join("\n")) } else { lines.join("\n") };
            match std::panic::catch_unwind(|| load(&obj_text, &mtl, &json)) {
                Err(_) => return Err(TestCaseError::fail(format!("panicked on\n{obj_text}\n---\n{mtl}\n---\n{json}"))),
                Ok(Err(message)) => {
                    rejected.set(rejected.get() + 1);
                    prop_assert!(!message.is_empty());
                }
                Ok(Ok(scene)) => {
                    accepted.set(accepted.get() + 1);
                    prop_assert!(
                        scene.validate("again").is_ok(),
                        "accepted but invalid: {:?}",
                        scene.validate("again")
                    );
                    if to_render.borrow().len() < 12 {
                        to_render.borrow_mut().push(scene);
                    }
                }
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    let (accepted, rejected) = (accepted.get(), rejected.get());
    eprintln!("{accepted} scenes accepted, {rejected} rejected");
    assert!(accepted >= 12 && rejected >= 12, "{accepted} accepted, {rejected} rejected: the generator is lopsided");
    // Accepted scenes draw finite images: no NaN or infinite pixel in any mode.
    renders_finite("scene", to_render.into_inner(), &[Mode::Taylor, Mode::Exact, Mode::Reference]);
}

/// Every scene in every mode draws finite, non-negative pixels (8×6, full output).
fn renders_finite(label: &str, scenes: Vec<Scene>, modes: &[Mode]) {
    let gpu = common::gpu();
    for (k, scene) in scenes.into_iter().enumerate() {
        let mut r = common::renderer(&gpu, scene, 8, 6);
        for &mode in modes {
            r.render_converged(&Settings { mode, output: Output::Full, ..Default::default() }, 16).unwrap();
            let img = r.read_hdr().unwrap();
            assert!(
                img.rgb.iter().flatten().all(|c| c.is_finite() && *c >= 0.0),
                "{label} {k} {mode:?}: non-finite pixels"
            );
        }
    }
}

#[test]
fn pfm_files_never_panic() {
    let base = {
        let img = HdrImage { width: 3, height: 2, rgb: (0..6).map(|i| [i as f32, 0.5, 1.0]).collect() };
        img.to_pfm()
    };
    let header = prop_oneof![
        Just("PF\n3 2\n-1.0\n".to_string()),
        ("[0-9]{1,11}", "[0-9]{1,11}").prop_map(|(w, h)| format!("PF\n{w} {h}\n-1.0\n")),
        "(PF|Pf|P6)[ \n][0-9 x\n.-]{0,20}\n",
        Just("PF\n2147483648 2147483648\n1.0\n".to_string()),
        Just("PF\n3 2\nnan\n".to_string()),
    ];
    let strategy = (header, proptest::collection::vec(any::<u8>(), 0..64), 0usize..100, any::<u8>());
    let ok = std::cell::Cell::new(0u32);
    runner(count(1000), 41)
        .run(&strategy, |(head, tail, flip_at, flip)| {
            let mut bytes = head.into_bytes();
            bytes.extend_from_slice(&base[base.len().min(12)..]);
            bytes.extend_from_slice(&tail);
            if let Some(b) = bytes.get_mut(flip_at) {
                *b ^= flip;
            }
            match std::panic::catch_unwind(|| HdrImage::from_pfm(&bytes, "fuzz.pfm")) {
                Err(_) => return Err(TestCaseError::fail(format!("panicked on {bytes:?}"))),
                Ok(Ok(img)) => {
                    ok.set(ok.get() + 1);
                    prop_assert_eq!(img.rgb.len(), img.width as usize * img.height as usize);
                }
                Ok(Err(e)) => prop_assert!(e.to_string().contains("fuzz.pfm")),
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(ok.get() > 0, "no PFM was accepted: the generator never keeps a valid one");
}

#[test]
fn exr_files_never_panic() {
    let img = HdrImage { width: 5, height: 3, rgb: (0..15).map(|i| [i as f32, 0.25, -1.0]).collect() };
    let base = img.to_exr("base").unwrap();
    assert_eq!(HdrImage::from_exr(&base, "base").unwrap(), img, "round trip");
    let strategy = (proptest::collection::vec((0usize..base.len(), any::<u8>()), 0..8), 0usize..=base.len());
    runner(count(1000), 51)
        .run(&strategy, |(flips, cut)| {
            let mut bytes = base[..cut].to_vec();
            for (at, x) in flips {
                if let Some(b) = bytes.get_mut(at) {
                    *b ^= x;
                }
            }
            match std::panic::catch_unwind(|| HdrImage::from_exr(&bytes, "fuzz.exr")) {
                Err(_) => return Err(TestCaseError::fail(format!("panicked on {} bytes", bytes.len()))),
                Ok(Ok(img)) => prop_assert_eq!(img.rgb.len(), img.width as usize * img.height as usize),
                Ok(Err(e)) => prop_assert!(e.to_string().contains("fuzz.exr")),
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
}

/// Where a glTF mutation lands: a JSON pointer into the test room's document.
const GLTF_FIELDS: &[&str] = &[
    "/accessors/0/count",
    "/accessors/1/byteOffset",
    "/accessors/2/componentType",
    "/accessors/3/type",
    "/accessors/4/count",
    "/accessors/6/normalized",
    "/accessors/2/bufferView",
    "/bufferViews/0/byteOffset",
    "/bufferViews/1/byteLength",
    "/bufferViews/4/byteStride",
    "/bufferViews/6/byteLength",
    "/buffers/0/byteLength",
    "/nodes/1/translation",
    "/nodes/2/rotation",
    "/nodes/1/scale",
    "/nodes/0/matrix",
    "/nodes/0/children",
    "/nodes/3/camera",
    "/meshes/0/primitives/0/indices",
    "/meshes/0/primitives/0/mode",
    "/meshes/1/primitives/0/material",
    "/meshes/2/primitives/0/attributes",
    "/materials/1/pbrMetallicRoughness/baseColorFactor",
    "/materials/1/pbrMetallicRoughness/roughnessFactor",
    "/materials/2/emissiveFactor",
    "/materials/0/pbrMetallicRoughness/baseColorTexture/index",
    "/textures/0/source",
    "/images/0/bufferView",
    "/images/1/mimeType",
    "/cameras/0/perspective/yfov",
    "/cameras/0/type",
    "/extensions/KHR_lights_punctual/lights/0/intensity",
    "/materials/0/extensions/KHR_materials_anisotropy/anisotropyStrength",
    "/materials/0/extensions/KHR_materials_anisotropy/anisotropyRotation",
    "/meshes/0/primitives/0/attributes/TANGENT",
    "/extensions/KHR_lights_punctual/lights/0/type",
    "/scene",
];

fn json_value() -> impl Strategy<Value = serde_json::Value> {
    use serde_json::json;
    prop_oneof![
        (-3i64..5000).prop_map(|v| json!(v)),
        Just(json!(u32::MAX)),
        Just(json!(-1)),
        (-1e3f64..1e3).prop_map(|v| json!(v)),
        (0.0f64..1.0).prop_map(|v| json!(v)),
        Just(json!(1e39)),
        Just(json!(0.0)),
        Just(json!(null)),
        Just(json!("VEC3")),
        Just(json!("orthographic")),
        Just(json!("spot")),
        Just(json!([0.0, 0.0, 0.0, 0.0])),
        Just(json!([1e30, 0.0, 0.0])),
        Just(json!([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])),
        Just(json!([1, 2])),
        Just(json!({"POSITION": 0})),
        Just(json!({})),
    ]
}

#[test]
fn gltf_files_never_panic_and_accepted_ones_render_finite_pixels() {
    let (mut doc, bin) = common::gltf_room::build();
    // Strength 0 (isotropic) that edits may turn on: the floor then needs tangents.
    doc["materials"][0]["extensions"] = serde_json::json!({"KHR_materials_anisotropy": {"anisotropyStrength": 0.0}});
    let edits = proptest::collection::vec((0..GLTF_FIELDS.len(), json_value()), 0..3);
    let flips = prop_oneof![4 => Just(Vec::new()), 1 => proptest::collection::vec((any::<usize>(), any::<u8>()), 1..3)];
    let strategy = (edits, flips, proptest::option::weighted(0.2, any::<usize>()));
    let (accepted, rejected) = (std::cell::Cell::new(0u32), std::cell::Cell::new(0u32));
    let to_render: std::cell::RefCell<Vec<Scene>> = Default::default();
    runner(count(1000), 61)
        .run(&strategy, |(edits, flips, cut)| {
            let mut doc = doc.clone();
            for (field, value) in edits {
                if let Some(slot) = doc.pointer_mut(GLTF_FIELDS[field]) {
                    *slot = value;
                } else if let Some((parent, key)) = GLTF_FIELDS[field].rsplit_once('/') {
                    if let Some(serde_json::Value::Object(o)) = doc.pointer_mut(parent) {
                        o.insert(key.to_string(), value);
                    }
                }
            }
            let mut bytes = common::gltf_room::glb_of(&doc, &bin);
            for (at, x) in flips {
                let n = bytes.len();
                bytes[at % n] ^= x;
            }
            if let Some(cut) = cut {
                bytes.truncate(cut % (bytes.len() + 1));
            }
            let loaded = std::panic::catch_unwind(|| {
                sgltc::scene::gltf::load_slice(&bytes, None, "fuzz.glb", &[])
                    .and_then(|m| file::assemble("fuzz.glb", file::SceneFile::default(), m))
            });
            match loaded {
                Err(_) => {
                    return Err(TestCaseError::fail(format!("panicked on {}", serde_json::to_string(&doc).unwrap())))
                }
                Ok(Err(e)) => {
                    rejected.set(rejected.get() + 1);
                    prop_assert!(
                        e.to_string().contains("fuzz.glb") || e.to_string().starts_with("invalid scene"),
                        "{e}"
                    );
                }
                Ok(Ok(scene)) => {
                    accepted.set(accepted.get() + 1);
                    prop_assert!(
                        scene.validate("again").is_ok(),
                        "accepted but invalid: {:?}",
                        scene.validate("again")
                    );
                    if to_render.borrow().len() < 8 {
                        to_render.borrow_mut().push(scene);
                    }
                }
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    let (accepted, rejected) = (accepted.get(), rejected.get());
    eprintln!("{accepted} glTF files accepted, {rejected} rejected");
    assert!(accepted >= 8 && rejected >= 8, "{accepted} accepted, {rejected} rejected: the generator is lopsided");
    renders_finite("glTF", to_render.into_inner(), &[Mode::Taylor, Mode::Reference]);
}

/// The browser page's options (`ViewerOptions::from_json`, JSON the page's URL carries) and
/// the `--indirect-scale`, `--cull` and `--visibility` values: any text is refused with a
/// reason or gives options that validate; the scale is 1 or 0.5 and nothing else, the cut off
/// or a budget in [0, 1), the switch on or off.
#[test]
fn page_options_and_indirect_scale_never_panic() {
    use sgltc::app::options::ViewerOptions;
    use sgltc::render::IndirectScale;
    const FIELDS: [&str; 11] = [
        "width",
        "height",
        "mode",
        "output",
        "reference",
        "exposure",
        "animate",
        "cull",
        "indirect_scale",
        "visibility",
        "colour",
    ];
    let fields = proptest::collection::vec((0..FIELDS.len(), json_value()), 0..4);
    let scale = prop_oneof![
        Just("0.5".to_string()),
        Just("1".to_string()),
        Just("1.0".to_string()),
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just(String::new()),
        Just("on".to_string()),
        Just("off".to_string()),
        Just("On ".to_string()),
        (-2.0f64..2.0).prop_map(|v| v.to_string()),
        ".{0,6}",
    ];
    runner(count(256), 7)
        .run(&(fields, scale), |(fields, scale)| {
            let object: serde_json::Map<String, serde_json::Value> =
                fields.into_iter().map(|(k, v)| (FIELDS[k].to_string(), v)).collect();
            let text = serde_json::Value::Object(object).to_string();
            match ViewerOptions::from_json(&text) {
                Ok(o) => prop_assert!(o.validate().is_ok(), "{text}: accepted options must validate"),
                Err(e) => prop_assert!(!e.to_string().is_empty(), "{text}: a refusal says why"),
            }
            match IndirectScale::parse(&scale) {
                Some(s) => {
                    let v: f64 = scale.trim().parse().unwrap();
                    prop_assert!(v == s.value() as f64 && (v == 1.0 || v == 0.5), "{scale:?} gave {s:?}");
                }
                None => prop_assert!(!matches!(scale.trim().parse::<f64>(), Ok(v) if v == 1.0 || v == 0.5)),
            }
            // The same texts as a --cull value: off, or a budget in [0, 1) and nothing else.
            match sgltc::render::settings::parse_cull(&scale) {
                Ok(Some(e)) => prop_assert!((0.0..1.0).contains(&e), "{scale:?} gave {e}"),
                Ok(None) => prop_assert!(scale.trim() == "off", "{scale:?} gave off"),
                Err(why) => {
                    prop_assert!(why.contains(&format!("{scale:?}")), "{why}");
                    prop_assert!(!matches!(scale.trim().parse::<f32>(), Ok(e) if (0.0..1.0).contains(&e)));
                }
            }
            // The same texts as a --visibility value.
            match sgltc::render::settings::parse_on_off(&scale) {
                Some(on) => {
                    let want = if on { "on" } else { "off" };
                    prop_assert!(scale == want, "{scale:?} gave {on}");
                }
                None => prop_assert!(scale != "on" && scale != "off"),
            }
            Ok(())
        })
        .unwrap();
}
