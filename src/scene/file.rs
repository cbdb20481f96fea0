//! The scene file: JSON naming a model (OBJ or glTF), a camera, point lights and which
//! meshes reflect.
//!
//! ```json
//! {
//!   "model": "room.obj",
//!   "camera": {"eye": [0, 1.5, 6], "target": [0, 1.2, 0], "up": [0, 1, 0], "fov_y": 45},
//!   "lights": [{"position": [0.5, 2.6, 0.5], "color": [1, 0.95, 0.9], "intensity": 6}],
//!   "reflectors": ["floor"],
//!   "reflector_edge": 0.5
//! }
//! ```
//!
//! Only `model` (or its older name `obj`) is required; relative paths are relative to the
//! scene file, and `.gltf`/`.glb` models are glTF, anything else OBJ. Without a camera, the
//! glTF's own is used, else one is framed on the scene's bounds; without lights, the glTF's
//! point lights, else the scene's emitters alone, else one white light just above the camera
//! (a headlight: a light inside the bounds would sit inside a closed object);
//! `reflectors` adds object, node, mesh or material names to the `reflector*` material rule
//! (and glTF's `"reflector": true` extras), `"*"` every mesh. Where neither the list nor the
//! model marks a reflector, every mesh reflects (light bounces off every surface; a scene that
//! wants fewer reflectors, for speed, names them). `reflector_edge` (default: an
//! eighth of the bounds' diagonal) is the largest edge of a reflector triangle after
//! subdivision, and `contact_levels` (default 1, at most 8; 0 for none) how many times a piece
//! near another surface is halved again (`scene::refine`). A model given directly gets all the defaults.

use super::{gltf, obj, Camera, Model, PointLight, Scene, SceneError};
use glam::Vec3;
use serde::Deserialize;
use std::path::Path;

/// A scene file as parsed from JSON (see the module docs); unknown fields are errors.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// Path of the OBJ or glTF (a relative one is relative to the scene file); the one
    /// required field (`obj` is accepted for it too).
    #[serde(alias = "obj")]
    pub model: String,
    /// The camera; `None` frames one on the scene's bounds.
    pub camera: Option<CameraDesc>,
    /// Point lights; `None` puts one white light just above the camera, unless a mesh
    /// emits (then the scene's emitters are its lights).
    pub lights: Option<Vec<LightDesc>>,
    /// Object or material names whose meshes are reflectors, besides the `reflector*` material
    /// rule; `"*"` ([`super::EVERY_MESH`]) makes every mesh one.
    #[serde(default)]
    pub reflectors: Vec<String>,
    /// Largest reflector edge after subdivision (scene units); `None`: an eighth of the bounds' diagonal.
    pub reflector_edge: Option<f32>,
    /// Times a reflector piece near another surface is halved again (`scene::refine`);
    /// `None`: [`DEFAULT_CONTACT_LEVELS`].
    pub contact_levels: Option<u32>,
}

/// A scene file's contact refinement unless it says otherwise: pieces near other surfaces
/// halved once (on the default scene, 418 reflector triangles become 1345; a second level,
/// 3502, gained a tenth as much again in the image).
pub const DEFAULT_CONTACT_LEVELS: u32 = 1;

/// The most contact levels a scene file may ask for (each may multiply a piece by four).
pub const MAX_CONTACT_LEVELS: u32 = 8;

/// The scene file's camera.
#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
pub struct CameraDesc {
    /// Camera position (scene units).
    pub eye: [f32; 3],
    /// The point looked at (scene units).
    pub target: [f32; 3],
    /// Up direction; default `[0, 1, 0]`.
    #[serde(default = "default_up")]
    pub up: [f32; 3],
    /// Vertical field of view in degrees; default 45.
    #[serde(default = "default_fov")]
    pub fov_y: f32,
}

/// The scene file's point light.
#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
pub struct LightDesc {
    /// Position (scene units).
    pub position: [f32; 3],
    /// Linear RGB colour; default white, `[1, 1, 1]`.
    #[serde(default = "default_color")]
    pub color: [f32; 3],
    /// Intensity scale (W/sr per channel with `color`).
    pub intensity: f32,
}

fn default_up() -> [f32; 3] {
    [0.0, 1.0, 0.0]
}
fn default_fov() -> f32 {
    45.0
}
fn default_color() -> [f32; 3] {
    [1.0, 1.0, 1.0]
}

/// Whether `path` names a glTF file (`.gltf`, `.glb`).
pub fn is_gltf(path: &Path) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("gltf") || e.eq_ignore_ascii_case("glb"))
}

/// Loads a model file: glTF by its extension, else OBJ.
pub fn load_model(path: &Path, reflectors: &[String]) -> Result<Model, SceneError> {
    if is_gltf(path) {
        gltf::load_file(path, reflectors)
    } else {
        let (meshes, materials) = obj::load_file(path, reflectors)?;
        Ok(Model::new(meshes, materials))
    }
}

/// Loads a scene file (`.json`) or a model with defaults.
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    load_with_notes(path).map(|(scene, _)| scene)
}

/// [`load`], with what the model's loader left out or approximated (one line each).
pub fn load_with_notes(path: &Path) -> Result<(Scene, Vec<String>), SceneError> {
    let label = path.display().to_string();
    let is_json = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let (desc, model) = if is_json {
        let text = std::fs::read_to_string(path)
            .map_err(|e| SceneError::Read { path: label.clone(), cause: e.to_string() })?;
        let desc: SceneFile = serde_json::from_str(&text)
            .map_err(|e| SceneError::SceneFile { path: label.clone(), cause: e.to_string() })?;
        let model_path = path.parent().unwrap_or(Path::new("")).join(&desc.model);
        let model = load_model(&model_path, &desc.reflectors)?;
        (desc, model)
    } else {
        (SceneFile::default(), load_model(path, &[])?)
    };
    let mut notes = model.notes.clone();
    if reflects_by_default(&desc, &model.meshes) {
        notes.push(format!(
            "{label}: no mesh is marked as a reflector, so every mesh reflects (name the ones that should in the \
             scene file's \"reflectors\", or give their materials names starting with \"reflector\")"
        ));
    }
    Ok((assemble(&label, desc, model)?, notes))
}

/// Whether every mesh reflects because neither the scene file's `reflectors` nor the model
/// (`reflector*` materials, glTF extras) marks any with triangles.
pub fn reflects_by_default(desc: &SceneFile, meshes: &[super::Mesh]) -> bool {
    desc.reflectors.is_empty() && !meshes.iter().any(|m| m.reflector && !m.indices.is_empty())
}

/// Applies the scene file (and defaults for what it leaves out) to a loaded model.
pub fn assemble(label: &str, desc: SceneFile, model: Model) -> Result<Scene, SceneError> {
    let every = reflects_by_default(&desc, &model.meshes);
    let Model { mut meshes, materials, camera, lights, .. } = model;
    if every {
        meshes.iter_mut().for_each(|m| m.reflector = true);
    }
    let mut scene = Scene {
        meshes,
        materials,
        camera: Camera { eye: Vec3::Z, target: Vec3::ZERO, up: Vec3::Y, fov_y: 45.0 },
        lights: Vec::new(),
        reflector_edge: 1.0,
        contact_levels: 0,
    };
    let (lo, hi) = scene.bounds();
    if !(lo.is_finite() && hi.is_finite()) {
        scene.validate(label)?;
        return Err(SceneError::Invalid(format!("{label} contains no finite vertices")));
    }
    let centre = 0.5 * (lo + hi);
    let diagonal = (hi - lo).length();
    scene.camera = match (desc.camera, camera) {
        (Some(c), _) => Camera { eye: c.eye.into(), target: c.target.into(), up: c.up.into(), fov_y: c.fov_y },
        (None, Some(c)) => c,
        (None, None) => {
            Camera { eye: centre + Vec3::new(0.0, 0.15, 1.2) * diagonal, target: centre, up: Vec3::Y, fov_y: 45.0 }
        }
    };
    scene.lights = match desc.lights {
        Some(ls) => ls
            .iter()
            .map(|l| PointLight { position: l.position.into(), color: l.color.into(), intensity: l.intensity })
            .collect(),
        None if !lights.is_empty() => lights,
        // A scene that brings its own light (an emitting mesh) gets no default one.
        None if !scene.area_lights().is_empty() => Vec::new(),
        None => vec![PointLight {
            position: scene.camera.eye + scene.camera.up.normalize_or(Vec3::Y) * (0.1 * diagonal),
            color: Vec3::ONE,
            intensity: diagonal * diagonal * 0.4,
        }],
    };
    scene.reflector_edge = desc.reflector_edge.unwrap_or(diagonal / 8.0);
    scene.contact_levels = desc.contact_levels.unwrap_or(DEFAULT_CONTACT_LEVELS);
    if scene.contact_levels > MAX_CONTACT_LEVELS {
        return Err(SceneError::Invalid(format!(
            "{label}: contact_levels {} is more than {MAX_CONTACT_LEVELS}",
            scene.contact_levels
        )));
    }
    scene.validate(label)?;
    Ok(scene)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROOM: &str = "mtllib m.mtl\no floor\nusemtl white\nv 0 0 0\nv 1 0 0\nv 0 0 -1\nf 1 2 3\n\
                        o wall\nusemtl MAT\nv 0 0 -1\nv 1 0 -1\nv 0 1 -1\nf 4 5 6\n";

    /// Which meshes of ROOM reflect, its wall's material named `mat`, with `reflectors` listed.
    fn reflecting(mat: &str, reflectors: &[&str]) -> Vec<bool> {
        let mtl = format!("newmtl white\nKd 0.8 0.8 0.8\nnewmtl {mat}\nKd 0.5 0.1 0.1\n");
        let text = ROOM.replace("MAT", mat);
        let list: Vec<String> = reflectors.iter().map(|r| r.to_string()).collect();
        let (meshes, materials) = obj::load_text("room.obj", &text, &|_| Ok(mtl.clone()), &list).unwrap();
        let desc = SceneFile { reflectors: list, ..SceneFile::default() };
        let scene = assemble("room.obj", desc, Model::new(meshes, materials)).unwrap();
        scene.meshes.iter().map(|m| m.reflector).collect()
    }

    #[test]
    fn every_mesh_reflects_unless_the_file_or_the_model_says_which() {
        assert_eq!(reflecting("red", &[]), [true, true], "nothing marked: every mesh");
        assert_eq!(reflecting("reflector_red", &[]), [false, true], "the model's reflector* material");
        assert_eq!(reflecting("red", &["floor"]), [true, false], "the scene file's list");
        assert_eq!(reflecting("reflector_red", &["floor"]), [true, true], "both");
    }
}
