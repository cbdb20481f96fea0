//! The built-in scene, written by code: a room whose glossy red wall and glossy floor throw
//! coloured glossy reflections onto a diffuse box and a glossy sphere. Every surface reflects
//! (none of its materials is named `reflector*`, and its scene file lists none: the rule of
//! [`crate::scene::file`]), so the box, the sphere and the white walls light the room too.
//! Two variants: the brushed one, the same room with a floor of brushed metal (anisotropic
//! GGX, rougher across the room than along it), whose stretched highlights carry the red and
//! blue walls' light; and `three_reflectors.json`, where only the floor and the red and blue
//! walls reflect, as the default scene did until every surface could (the README's earlier
//! figures are of it).
//!
//! `sgltc make-default-scene DIR` writes these files; the copies in `assets/default_scene/`
//! are its output (a test regenerates them) and are embedded for the browser and the CLI.

use super::{file, obj, Scene, SceneError};
use glam::Vec3;
use std::f32::consts::PI;
use std::fmt::Write;

/// File name of the generated OBJ.
pub const OBJ_NAME: &str = "room.obj";
/// File name of the generated MTL, which the OBJ's `mtllib` names.
pub const MTL_NAME: &str = "room.mtl";
/// File name of the generated scene file, which names the OBJ.
pub const SCENE_NAME: &str = "scene.json";

/// `assets/default_scene/room.obj`, compiled into the binary.
pub const EMBEDDED_OBJ: &str = include_str!("../../assets/default_scene/room.obj");
/// `assets/default_scene/room.mtl`, compiled into the binary.
pub const EMBEDDED_MTL: &str = include_str!("../../assets/default_scene/room.mtl");
/// `assets/default_scene/scene.json`, compiled into the binary.
pub const EMBEDDED_SCENE: &str = include_str!("../../assets/default_scene/scene.json");

/// The embedded default scene, loaded.
pub fn load() -> Result<Scene, SceneError> {
    load_with(&[])
}

/// The embedded default scene with only [`THREE_REFLECTORS`] reflecting: what
/// `assets/default_scene/three_reflectors.json` loads, without the file.
pub fn load_three_reflectors() -> Result<Scene, SceneError> {
    load_with(&THREE_REFLECTORS.map(String::from))
}

fn load_with(reflectors: &[String]) -> Result<Scene, SceneError> {
    let (meshes, materials) =
        obj::load_text("default scene", EMBEDDED_OBJ, &|_| Ok(EMBEDDED_MTL.to_string()), reflectors)?;
    let mut desc: file::SceneFile = serde_json::from_str(EMBEDDED_SCENE)
        .map_err(|e| SceneError::SceneFile { path: "default scene".into(), cause: e.to_string() })?;
    desc.reflectors = reflectors.to_vec();
    file::assemble("default scene", desc, crate::scene::Model::new(meshes, materials))
}

/// File names of the brushed variant's OBJ, MTL and scene file (not embedded: `--scene
/// assets/default_scene/brushed.json`).
pub const BRUSHED_NAMES: [&str; 3] = ["brushed.obj", "brushed.mtl", "brushed.json"];
/// File name of the variant in which only the floor and the red and blue walls reflect (not
/// embedded: `--scene assets/default_scene/three_reflectors.json`).
pub const THREE_REFLECTORS_NAME: &str = "three_reflectors.json";
/// The objects that reflect in it.
pub const THREE_REFLECTORS: [&str; 3] = ["floor", "red_wall", "blue_wall"];
/// The floor's anisotropy in the brushed variant: strength 0.5, so `α_t = 0.1 + 0.9 · 0.25 =
/// 0.325` across the room (x) against `α = 0.1` along it.
const BRUSHED_FLOOR: &str = "aniso 0.5\naniso_dir 1 0 0\n";

/// `(file name, contents)` of the seven files: the default scene's three, the brushed
/// variant's three, and the three-reflector variant's scene file.
pub fn generate() -> Vec<(&'static str, String)> {
    let brushed_obj = obj_text()
        .replacen("mtllib room.mtl", "mtllib brushed.mtl", 1)
        .replace("usemtl polished_floor\n", "usemtl brushed_floor\n");
    let brushed_mtl = mtl_text().replacen("newmtl polished_floor\n", "newmtl brushed_floor\n", 1);
    let brushed_mtl = brushed_mtl.replacen("Pr 0.1\n", &format!("Pr 0.1\n{BRUSHED_FLOOR}"), 1);
    let brushed_scene = scene_text().replacen(&format!("\"{OBJ_NAME}\""), &format!("\"{}\"", BRUSHED_NAMES[0]), 1);
    vec![
        (OBJ_NAME, obj_text()),
        (MTL_NAME, mtl_text()),
        (SCENE_NAME, scene_text()),
        (BRUSHED_NAMES[0], brushed_obj),
        (BRUSHED_NAMES[1], brushed_mtl),
        (BRUSHED_NAMES[2], brushed_scene),
        (THREE_REFLECTORS_NAME, three_reflectors_text()),
    ]
}

fn mtl_text() -> String {
    let mats = [
        // name, Kd, Ks, Pr
        ("red_paint", [0.50, 0.05, 0.04], [0.45, 0.08, 0.05], 0.25),
        ("polished_floor", [0.08, 0.08, 0.07], [0.70, 0.70, 0.70], 0.10),
        ("white_paint", [0.75, 0.75, 0.72], [0.0, 0.0, 0.0], 1.0),
        ("blue_paint", [0.14, 0.22, 0.55], [0.10, 0.12, 0.25], 0.35),
        ("white_box", [0.80, 0.80, 0.80], [0.0, 0.0, 0.0], 1.0),
        ("glossy_sphere", [0.25, 0.25, 0.28], [0.55, 0.55, 0.55], 0.12),
    ];
    let mut s = String::from("# sgltc default scene materials (written by `sgltc make-default-scene`)\n");
    for (name, kd, ks, pr) in mats {
        let _ =
            writeln!(s, "\nnewmtl {name}\nKd {} {} {}\nKs {} {} {}\nPr {pr}", kd[0], kd[1], kd[2], ks[0], ks[1], ks[2]);
    }
    s
}

fn scene_text() -> String {
    pretty(scene_doc())
}

fn three_reflectors_text() -> String {
    let mut doc = scene_doc();
    doc["reflectors"] = serde_json::json!(THREE_REFLECTORS);
    pretty(doc)
}

fn pretty(doc: serde_json::Value) -> String {
    serde_json::to_string_pretty(&doc).unwrap_or_default() + "\n"
}

fn scene_doc() -> serde_json::Value {
    serde_json::json!({
        "obj": OBJ_NAME,
        "camera": {"eye": [0.0, 1.6, 5.6], "target": [0.0, 0.95, 0.0], "up": [0.0, 1.0, 0.0], "fov_y": 45.0},
        "lights": [{"position": [0.0, 2.5, 0.6], "color": [1.0, 0.95, 0.88], "intensity": 14.0}],
        "reflector_edge": 0.8,
    })
}

struct ObjWriter {
    text: String,
    vertices: usize,
}

impl ObjWriter {
    fn object(&mut self, name: &str, material: &str) {
        let _ = write!(self.text, "\no {name}\nusemtl {material}\n");
    }

    /// Adds triangles `(p, n)` with their own vertices and normals.
    fn triangles(&mut self, tris: &[[(Vec3, Vec3); 3]]) {
        for t in tris {
            for (p, n) in t {
                let _ = writeln!(self.text, "v {} {} {}\nvn {} {} {}", r(p.x), r(p.y), r(p.z), r(n.x), r(n.y), r(n.z));
            }
            let b = self.vertices;
            let _ = writeln!(self.text, "f {0}//{0} {1}//{1} {2}//{2}", b + 1, b + 2, b + 3);
            self.vertices += 3;
        }
    }

    /// A quad `a b c d` (counter-clockwise seen from where `n` points) as two flat triangles.
    fn quad(&mut self, a: Vec3, b: Vec3, c: Vec3, d: Vec3) {
        let n = (b - a).cross(c - a).normalize();
        self.triangles(&[[(a, n), (b, n), (c, n)], [(a, n), (c, n), (d, n)]]);
    }
}

/// Rounds to 6 decimals so the text is stable and short.
fn r(x: f32) -> f32 {
    (x * 1e6).round() / 1e6 + 0.0
}

fn obj_text() -> String {
    let mut w = ObjWriter {
        text: String::from("# sgltc default scene (written by `sgltc make-default-scene`)\nmtllib room.mtl\n"),
        vertices: 0,
    };
    let (x0, x1, y0, y1, z0, z1) = (-2.0, 2.0, 0.0, 3.0, -2.0, 3.0);
    let v = Vec3::new;
    w.object("floor", "polished_floor");
    w.quad(v(x0, y0, z1), v(x1, y0, z1), v(x1, y0, z0), v(x0, y0, z0));
    w.object("red_wall", "red_paint");
    w.quad(v(x0, y0, z0), v(x0, y1, z0), v(x0, y1, z1), v(x0, y0, z1));
    w.object("back_wall", "white_paint");
    w.quad(v(x0, y0, z0), v(x1, y0, z0), v(x1, y1, z0), v(x0, y1, z0));
    w.object("ceiling", "white_paint");
    w.quad(v(x0, y1, z0), v(x1, y1, z0), v(x1, y1, z1), v(x0, y1, z1));
    w.object("blue_wall", "blue_paint");
    w.quad(v(x1, y0, z1), v(x1, y1, z1), v(x1, y1, z0), v(x1, y0, z0));
    // A box turned 25° about the vertical, near the red wall.
    w.object("box", "white_box");
    let (c, h, half, turn) = (v(-0.95, 0.0, -0.35), 0.9, 0.45, 25f32.to_radians());
    let rot = |x: f32, z: f32| v(x * turn.cos() + z * turn.sin(), 0.0, -x * turn.sin() + z * turn.cos());
    let corners: Vec<Vec3> =
        [(-half, -half), (half, -half), (half, half), (-half, half)].iter().map(|&(x, z)| c + rot(x, z)).collect();
    let up = v(0.0, h, 0.0);
    for i in 0..4 {
        let (a, b) = (corners[i], corners[(i + 1) % 4]);
        w.quad(b, a, a + up, b + up);
    }
    w.quad(corners[3] + up, corners[2] + up, corners[1] + up, corners[0] + up);
    // A UV sphere with smooth normals.
    w.object("sphere", "glossy_sphere");
    let (centre, radius, rings, segments) = (v(0.75, 0.62, 0.25), 0.62, 14, 24);
    let point = |i: usize, j: usize| {
        let theta = PI * i as f32 / rings as f32;
        let phi = 2.0 * PI * j as f32 / segments as f32;
        let n = v(theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin());
        (centre + n * radius, n)
    };
    let mut tris = Vec::new();
    for i in 0..rings {
        for j in 0..segments {
            let (a, b, c2, d) = (point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1));
            if i > 0 {
                tris.push([a, d, c2]);
            }
            if i + 1 < rings {
                tris.push([a, c2, b]);
            }
        }
    }
    w.triangles(&tris);
    w.text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn committed_assets_are_what_the_generator_writes() {
        let g = generate();
        assert_eq!(
            g[0].1, EMBEDDED_OBJ,
            "assets/default_scene/room.obj: run `sgltc make-default-scene assets/default_scene`"
        );
        assert_eq!(g[1].1, EMBEDDED_MTL, "assets/default_scene/room.mtl is stale");
        assert_eq!(g[2].1, EMBEDDED_SCENE, "assets/default_scene/scene.json is stale");
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/default_scene");
        for (name, text) in &g[3..] {
            let committed = std::fs::read_to_string(dir.join(name)).unwrap_or_default();
            assert_eq!(text, &committed, "assets/default_scene/{name} is stale");
        }
        let scene = load().unwrap();
        assert!(scene.meshes.iter().all(|m| m.reflector), "every surface reflects");
        let three = crate::scene::file::load(&dir.join(THREE_REFLECTORS_NAME)).unwrap();
        let reflecting: Vec<&str> = three.meshes.iter().filter(|m| m.reflector).map(|m| m.name.as_str()).collect();
        assert_eq!(reflecting, THREE_REFLECTORS, "the three-reflector variant");
        assert_eq!(load_three_reflectors().unwrap(), three, "the file and the embedded copy agree");
        let brushed = crate::scene::file::load(&dir.join(BRUSHED_NAMES[2])).unwrap();
        let floor = &brushed.materials[brushed.meshes[0].material];
        assert_eq!(floor.anisotropy.map(|a| (a.strength, a.direction)), Some((0.5, Vec3::X)), "{floor:?}");
        assert!(brushed.meshes[0].reflector);
    }
}
