//! A small glTF 2.0 scene written by code, for the glTF tests: a checkered, glossy floor
//! (textured base colour and metallic-roughness), a green back wall placed by a node's
//! translation, a red left wall turned into place by a node's rotation and without normals,
//! a camera and a `KHR_lights_punctual` point light. Written as `.glb` or as `.gltf` with its
//! `.bin` and `.png` files beside it.
#![allow(dead_code)]

use serde_json::{json, Value};

/// The checker's two base colours (sRGB, 8-bit): off-white and terracotta, in 4 × 4 blocks of
/// an 8 × 8 image.
pub const CHECKER: [[u8; 3]; 2] = [[230, 230, 230], [200, 80, 50]];
/// Floor roughness (the metallic-roughness texture's green, 8-bit) and metallic (blue).
pub const FLOOR_ROUGHNESS: u8 = 102;
/// Floor texture coordinates run from 0 to this across the floor (x, z ∈ [-1, 1]).
pub const FLOOR_UV_SCALE: f32 = 2.0;

fn png(w: u32, h: u32, texel: impl Fn(u32, u32) -> [u8; 3]) -> Vec<u8> {
    let img = image::RgbImage::from_fn(w, h, |x, y| image::Rgb(texel(x, y)));
    let mut bytes = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png).unwrap();
    bytes
}

/// The document and its binary buffer (geometry, then the two PNG images).
pub fn build() -> (Value, Vec<u8>) {
    let mut bin: Vec<u8> = Vec::new();
    let mut views = Vec::new();
    let mut accessors = Vec::new();
    let mut push = |bin: &mut Vec<u8>, bytes: &[u8]| -> usize {
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        views.push(json!({"buffer": 0, "byteOffset": bin.len(), "byteLength": bytes.len()}));
        bin.extend_from_slice(bytes);
        views.len() - 1
    };
    let f32s = |v: &[[f32; 3]]| v.iter().flatten().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
    let mut accessor = |view: usize, component: u32, count: usize, kind: &str, extra: Value| {
        let mut a = json!({"bufferView": view, "componentType": component, "count": count, "type": kind});
        if let (Value::Object(a), Value::Object(e)) = (&mut a, extra) {
            a.extend(e);
        }
        accessors.push(a);
        accessors.len() - 1
    };
    // A unit quad in the xy-plane (z = 0, facing +z), x, y ∈ [-1, 1].
    let quad = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0]];
    let indices: Vec<u8> = [0u16, 1, 2, 0, 2, 3].iter().flat_map(|i| i.to_le_bytes()).collect();
    let bounds = json!({"min": [-1.0, -1.0, 0.0], "max": [1.0, 1.0, 0.0]});
    let quad_pos = push(&mut bin, &f32s(&quad));
    let quad_pos = accessor(quad_pos, 5126, 4, "VEC3", bounds);
    let quad_nrm = push(&mut bin, &f32s(&[[0.0, 0.0, 1.0]; 4]));
    let quad_nrm = accessor(quad_nrm, 5126, 4, "VEC3", json!({}));
    let quad_idx = push(&mut bin, &indices);
    let quad_idx = accessor(quad_idx, 5123, 6, "SCALAR", json!({}));
    // The floor: y = 0, facing +y, wound counter-clockwise seen from above.
    let floor = [[-1.0, 0.0, -1.0], [-1.0, 0.0, 1.0], [1.0, 0.0, 1.0], [1.0, 0.0, -1.0]];
    let floor_pos = push(&mut bin, &f32s(&floor));
    let floor_pos = accessor(floor_pos, 5126, 4, "VEC3", json!({"min": [-1.0, 0.0, -1.0], "max": [1.0, 0.0, 1.0]}));
    let floor_nrm = push(&mut bin, &f32s(&[[0.0, 1.0, 0.0]; 4]));
    let floor_nrm = accessor(floor_nrm, 5126, 4, "VEC3", json!({}));
    let uv: Vec<u8> = floor
        .iter()
        .flat_map(|p| [(p[0] + 1.0) * 0.5 * FLOOR_UV_SCALE, (p[2] + 1.0) * 0.5 * FLOOR_UV_SCALE])
        .flat_map(|x: f32| x.to_le_bytes())
        .collect();
    let floor_uv = push(&mut bin, &uv);
    let floor_uv = accessor(floor_uv, 5126, 4, "VEC2", json!({}));
    let checker = png(8, 8, |x, y| CHECKER[((x / 4 + y / 4) % 2) as usize]);
    let checker = push(&mut bin, &checker);
    let mr = png(2, 2, |_, _| [0, FLOOR_ROUGHNESS, 0]);
    let mr = push(&mut bin, &mr);
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let s = std::f32::consts::FRAC_1_SQRT_2;
    let doc = json!({
        "asset": {"version": "2.0", "generator": "sgltc tests/common/gltf_room.rs"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "point", "color": [1.0, 0.95, 0.9], "intensity": 3.0, "name": "bulb"}
        ]}},
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2, 3, 4]}],
        "nodes": [
            {"name": "floor", "mesh": 0},
            {"name": "back", "mesh": 1, "translation": [0.0, 1.0, -1.0], "extras": {"reflector": true}},
            // Rotated +90° about y: the quad's +z normal turns to +x.
            {"name": "left", "mesh": 2, "translation": [-1.0, 1.0, 0.0], "rotation": [0.0, s, 0.0, s]},
            {"name": "eye", "camera": 0, "translation": [0.0, 1.0, 3.2]},
            {"name": "bulb", "translation": [0.3, 1.8, 0.5], "extensions": {"KHR_lights_punctual": {"light": 0}}}
        ],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.05, "aspectRatio": 1.333}}],
        "meshes": [
            {"name": "floor", "primitives": [{"attributes": {"POSITION": floor_pos, "NORMAL": floor_nrm, "TEXCOORD_0": floor_uv}, "indices": quad_idx, "material": 0}]},
            {"name": "back_wall", "primitives": [{"attributes": {"POSITION": quad_pos, "NORMAL": quad_nrm}, "indices": quad_idx, "material": 1}]},
            {"name": "left_wall", "extras": {"reflector": true}, "primitives": [{"attributes": {"POSITION": quad_pos}, "indices": quad_idx, "material": 2}]}
        ],
        "materials": [
            {"name": "checker", "extras": {"reflector": true}, "pbrMetallicRoughness": {
                "baseColorTexture": {"index": 0}, "metallicRoughnessTexture": {"index": 1},
                "metallicFactor": 1.0, "roughnessFactor": 1.0}},
            {"name": "green", "pbrMetallicRoughness": {"baseColorFactor": [0.1, 0.6, 0.2, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.5}},
            {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.08, 0.05, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.9}}
        ],
        "samplers": [{"wrapS": 10497, "wrapT": 10497}],
        "textures": [{"source": 0, "sampler": 0}, {"source": 1, "sampler": 0}],
        "images": [{"bufferView": checker, "mimeType": "image/png"}, {"bufferView": mr, "mimeType": "image/png"}],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": bin.len()}]
    });
    (doc, bin)
}

/// The scene as a binary glTF.
pub fn glb() -> Vec<u8> {
    let (doc, bin) = build();
    glb_of(&doc, &bin)
}

/// A document and its buffer as a binary glTF (header, JSON chunk, BIN chunk).
pub fn glb_of(doc: &Value, bin: &[u8]) -> Vec<u8> {
    let mut json = serde_json::to_vec(doc).unwrap();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = b"glTF".to_vec();
    for v in [2, total as u32, json.len() as u32] {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(bin);
    out
}

/// The scene as `room.gltf` with `room.bin` beside it in `dir`; returns the `.gltf` path.
pub fn write_gltf(dir: &std::path::Path) -> std::path::PathBuf {
    let (mut doc, bin) = build();
    doc["buffers"][0]["uri"] = json!("room.bin");
    std::fs::write(dir.join("room.bin"), &bin).unwrap();
    let path = dir.join("room.gltf");
    std::fs::write(&path, serde_json::to_vec_pretty(&doc).unwrap()).unwrap();
    path
}
