//! glTF 2.0 in: a scene written by code (`common::gltf_room`) loads with its node transforms,
//! materials, textures, camera and light; renders through `sgltc render --scene`, as `.glb`
//! and as `.gltf` with external files; its textures reach the G-buffer as the CPU samples
//! them and its textured reflectors carry their textures' means; broken files are errors
//! that name the problem.

mod common;
use common::gltf_room;
use glam::{Vec2, Vec3};
use sgltc::scene::{file, gltf, texture::srgb_to_linear};

fn room() -> sgltc::scene::Scene {
    let dir = common::scratch("gltf", "room");
    let path = dir.join("room.glb");
    std::fs::write(&path, gltf_room::glb()).unwrap();
    file::load(&path).unwrap()
}

fn mesh<'a>(s: &'a sgltc::scene::Scene, name: &str) -> &'a sgltc::scene::Mesh {
    s.meshes.iter().find(|m| m.name == name).unwrap_or_else(|| panic!("no mesh {name}"))
}

fn near(a: Vec3, b: Vec3) -> bool {
    (a - b).abs().max_element() < 1e-5
}

#[test]
fn loads_transforms_materials_camera_and_light() {
    let s = room();
    assert_eq!(s.meshes.len(), 3);
    // The back wall moved by its node's translation; the left wall turned to face +x, with
    // flat normals made from its winding.
    let back = mesh(&s, "back");
    assert!(back.positions.iter().all(|p| (p.z + 1.0).abs() < 1e-6) && near(back.normals[0], Vec3::Z));
    let left = mesh(&s, "left");
    assert!(left.positions.iter().all(|p| (p.x + 1.0).abs() < 1e-6), "{:?}", left.positions);
    assert!(left.normals.iter().all(|n| near(*n, Vec3::X)), "{:?}", left.normals);
    // Reflectors by node extras (back), mesh extras (left) and material extras (floor).
    assert!(s.meshes.iter().all(|m| m.reflector));
    // The metallic-roughness mapping: a green dielectric of roughness 0.5.
    let green = &s.materials[back.material];
    assert!(near(green.albedo, Vec3::new(0.1, 0.6, 0.2)) && near(green.f0, Vec3::splat(0.04)));
    assert_eq!(green.roughness, 0.25);
    assert!(green.maps.is_none(), "untextured");
    // The floor's textures: sRGB base colour decoded, roughness from green, metallic from blue.
    let floor = &s.materials[mesh(&s, "floor").material];
    let maps = floor.maps.as_ref().expect("textured");
    let texel = maps.base_color_texture.as_ref().unwrap().texels[4];
    let terracotta = gltf_room::CHECKER[1].map(|c| srgb_to_linear(c as f32 / 255.0));
    assert!((texel.truncate() - Vec3::from(terracotta)).abs().max_element() < 2e-3, "{texel}");
    let p = maps.at(Vec2::new(0.25, 0.25));
    assert!((p.alpha - (gltf_room::FLOOR_ROUGHNESS as f32 / 255.0).powi(2)).abs() < 1e-3 && p.f0 == Vec3::splat(0.04));
    // The camera looks down -z from its node; the light sits at its node.
    assert!(near(s.camera.eye, Vec3::new(0.0, 1.0, 3.2)) && near(s.camera.target, Vec3::new(0.0, 1.0, 2.2)));
    assert!((s.camera.fov_y - 0.8f32.to_degrees()).abs() < 1e-4);
    assert_eq!(s.lights.len(), 1);
    assert!(near(s.lights[0].position, Vec3::new(0.3, 1.8, 0.5)) && s.lights[0].intensity == 3.0);
}

#[test]
fn textured_reflector_triangles_carry_the_textures_mean() {
    let s = room();
    let set = sgltc::render::gpu_scene::reflectors(&s);
    let floor = mesh(&s, "floor").material;
    let maps = s.materials[floor].maps.clone().unwrap();
    // Floor pieces each have a material of their own; area-weighted, their albedo is the
    // checker's mean (the floor spans whole periods), which is the two colours' average.
    let (mut sum, mut area, mut pieces) = (Vec3::ZERO, 0.0, 0);
    for t in &set.triangles {
        let m = &set.materials[t.v0[3] as usize];
        if t.normal_area[1] > 0.99 {
            assert!(t.v0[3] as usize >= s.materials.len() && m.maps.is_none(), "a baked, untextured material");
            sum += m.albedo * t.normal_area[3];
            area += t.normal_area[3];
            pieces += 1;
        }
    }
    let texture_mean = maps.mean_over([Vec2::ZERO, Vec2::new(2.0, 0.0), Vec2::new(0.0, 2.0)]).albedo;
    let checker = gltf_room::CHECKER.map(|c| Vec3::from(c.map(|v| srgb_to_linear(v as f32 / 255.0))));
    let expected = 0.5 * (checker[0] + checker[1]);
    assert!(pieces > 4, "the floor is subdivided");
    assert!((sum / area - expected).abs().max_element() < 5e-3, "{} vs {expected}", sum / area);
    assert!((texture_mean - expected).abs().max_element() < 5e-3, "{texture_mean} vs {expected}");
}

#[test]
fn the_gbuffer_samples_textures_as_the_cpu_does() {
    let s = room();
    let gpu = common::gpu();
    let (w, h) = (160, 120);
    let mut r = common::renderer(&gpu, s.clone(), w, h);
    r.render(&common::settings(sgltc::render::Mode::Taylor, sgltc::render::Output::Full)).unwrap();
    let k = r.gpu_units_scene().extent() / s.extent();
    let floor = mesh(&s, "floor").material;
    let maps = s.materials[floor].maps.as_ref().unwrap();
    let side = maps.base_color_texture.as_ref().unwrap().width as f32;
    let uv_at = |x: u32, y: u32| -> Option<Vec2> {
        let g = r.read_gbuffer_pixel(x, y).unwrap().filter(|g| g.material == floor)?;
        let p = g.position / k;
        Some(Vec2::new(p.x + 1.0, p.z + 1.0) * 0.5 * gltf_room::FLOOR_UV_SCALE)
    };
    let (mut checked, mut colours) = (0, Vec::new());
    for y in (60..h - 1).step_by(6) {
        for x in (4..w - 4).step_by(9) {
            let (Some(uv), Some(right), Some(below)) = (uv_at(x, y), uv_at(x + 1, y), uv_at(x, y + 1)) else {
                continue;
            };
            // Only where a texel covers more than two pixels: there the GPU reads level 0
            // (magnification), bilinearly, as the CPU does; minified pixels blend mip levels.
            let footprint = (right - uv).length().max((below - uv).length()) * side;
            if footprint > 0.5 {
                continue;
            }
            let g = r.read_gbuffer_pixel(x, y).unwrap().unwrap();
            let cpu = maps.at(uv);
            // The GPU's filter weights have 8 bits of sub-texel precision.
            assert!(
                (g.albedo - cpu.albedo).abs().max_element() < 1e-2,
                "({x}, {y}) uv {uv}: {} vs {}",
                g.albedo,
                cpu.albedo
            );
            assert!((g.alpha - cpu.alpha).abs() < 1e-3 && (g.f0 - cpu.f0).abs().max_element() < 1e-3);
            colours.push(g.albedo);
            checked += 1;
        }
    }
    assert!(checked >= 20, "{checked} floor pixels checked");
    let spread = colours.iter().map(|c| c.x - c.z).fold(f32::NEG_INFINITY, f32::max)
        - colours.iter().map(|c| c.x - c.z).fold(f32::INFINITY, f32::min);
    assert!(spread > 0.3, "both checker colours appear: {spread}");
}

#[test]
fn renders_glb_and_gltf_through_the_cli() {
    let dir = common::scratch("gltf", "cli");
    let glb = dir.join("room.glb");
    std::fs::write(&glb, gltf_room::glb()).unwrap();
    let gltf_path = gltf_room::write_gltf(&dir);
    let mut images = Vec::new();
    for (name, scene) in [("glb", &glb), ("gltf", &gltf_path)] {
        let (png, pfm) = (dir.join(format!("{name}.png")), dir.join(format!("{name}.pfm")));
        let s = |p: &std::path::Path| p.to_str().unwrap().to_string();
        let out =
            common::sgltc(&["render", "--scene", &s(scene), "--size", "48x36", "--hdr", &s(&pfm), "--out", &s(&png)]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{name}: {stderr}");
        assert!(!stderr.contains("note:"), "nothing left out: {stderr}");
        let img = sgltc::render::output::HdrImage::from_pfm(&std::fs::read(&pfm).unwrap(), name).unwrap();
        assert!(img.rgb.iter().flatten().all(|v| v.is_finite() && *v >= 0.0));
        images.push(img.rgb);
    }
    assert_eq!(images[0], images[1], "the same scene either way");
}

fn load_err(bytes: &[u8]) -> String {
    match gltf::load_slice(bytes, None, "bad.glb", &[]) {
        Ok(m) => format!("loaded {} meshes", m.meshes.len()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn broken_files_are_errors_that_say_why() {
    let glb = gltf_room::glb();
    assert!(load_err(&glb[..glb.len() / 2]).contains("malformed glTF bad.glb"));
    // An accessor claiming more elements than its buffer view holds.
    let (mut doc, bin) = gltf_room::build();
    doc["accessors"][0]["count"] = serde_json::json!(4000);
    let path = common::scratch("gltf", "broken").join("long.gltf");
    std::fs::write(path.with_extension("bin"), &bin).unwrap();
    doc["buffers"][0]["uri"] = serde_json::json!("long.bin");
    std::fs::write(&path, serde_json::to_vec(&doc).unwrap()).unwrap();
    let e = file::load(&path).unwrap_err().to_string();
    assert!(e.contains("accessor 0") && e.contains("bufferView"), "{e}");
    // A missing external buffer, a node that is its own child, lines instead of triangles.
    std::fs::remove_file(path.with_extension("bin")).unwrap();
    let e = file::load(&path).unwrap_err().to_string();
    assert!(e.contains("long.gltf"), "{e}");
    let (mut doc, bin) = gltf_room::build();
    doc["nodes"][0]["children"] = serde_json::json!([0]);
    let e = gltf::load_slice(&gltf_room::glb_of(&doc, &bin), None, "cycle.glb", &[]).unwrap_err().to_string();
    assert!(e.contains("node 0"), "{e}");
    let (mut doc, bin) = gltf_room::build();
    doc["meshes"][1]["primitives"][0]["mode"] = serde_json::json!(1);
    let m = gltf::load_slice(&gltf_room::glb_of(&doc, &bin), None, "lines.glb", &[]).unwrap();
    assert!(m.notes.iter().any(|n| n.contains("Lines") && n.contains("left out")), "{:?}", m.notes);
    // Through the CLI: exit code 2 and the message, no output file.
    let dir = common::scratch("gltf", "cli-broken");
    let (bad, out) = (dir.join("bad.glb"), dir.join("out.png"));
    std::fs::write(&bad, &glb[..100]).unwrap();
    let r = common::sgltc(&["render", "--scene", bad.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("malformed glTF") && !stderr.contains("panicked") && !out.exists(), "{stderr}");
}

#[test]
fn khr_materials_anisotropy_gives_tangents_or_says_why_not() {
    let load = |ext: serde_json::Value, material: usize| {
        let (mut doc, bin) = gltf_room::build();
        doc["materials"][material]["extensions"] = serde_json::json!({ "KHR_materials_anisotropy": ext });
        gltf::load_slice(&gltf_room::glb_of(&doc, &bin), None, "aniso.glb", &[])
    };
    let floor = |m: &sgltc::scene::Model| m.meshes.iter().find(|m| m.name == "floor").unwrap().clone();
    // The floor has TEXCOORD_0 and no TANGENT: its tangents follow u, turned by the rotation.
    let plain = load(serde_json::json!({ "anisotropyStrength": 0.6 }), 0).unwrap();
    let turned =
        load(serde_json::json!({ "anisotropyStrength": 0.6, "anisotropyRotation": std::f64::consts::FRAC_PI_2 }), 0)
            .unwrap();
    let (a, b) = (floor(&plain), floor(&turned));
    let m = &plain.materials[a.material];
    assert_eq!(m.anisotropy.map(|x| x.strength), Some(0.6));
    assert_eq!(a.tangents.len(), a.positions.len());
    for ((t, u), n) in a.tangents.iter().zip(&b.tangents).zip(&a.normals) {
        assert!((t.length() - 1.0).abs() < 1e-5 && t.dot(*n).abs() < 1e-5, "{t} on {n}");
        assert!(t.dot(*u).abs() < 1e-5, "a quarter turn: {t} vs {u}");
    }
    // The back wall has neither TANGENT nor TEXCOORD_0; bad numbers are named.
    for (ext, material, says) in [
        (serde_json::json!({ "anisotropyStrength": 0.5 }), 1, "TANGENT or TEXCOORD_0"),
        (serde_json::json!({ "anisotropyStrength": 2.0 }), 0, "anisotropyStrength 2"),
        (serde_json::json!({ "anisotropyStrength": "x" }), 0, "anisotropyStrength must be a finite number"),
        (serde_json::json!({ "anisotropyRotation": [1] }), 0, "anisotropyRotation"),
    ] {
        let e = load(ext, material).map(|_| String::new()).unwrap_or_else(|e| e.to_string());
        assert!(e.contains(says), "{says}: {e}");
    }
    // A texture is noted, not silently dropped.
    let noted = load(serde_json::json!({ "anisotropyStrength": 0.3, "anisotropyTexture": {"index": 0} }), 0).unwrap();
    assert!(noted.notes.iter().any(|n| n.contains("anisotropyTexture")), "{:?}", noted.notes);
}
