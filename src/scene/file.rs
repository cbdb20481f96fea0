//! The scene file: JSON naming an OBJ, a camera, point lights and which meshes reflect.
//!
//! ```json
//! {
//!   "obj": "room.obj",
//!   "camera": {"eye": [0, 1.5, 6], "target": [0, 1.2, 0], "up": [0, 1, 0], "fov_y": 45},
//!   "lights": [{"position": [0.5, 2.6, 0.5], "color": [1, 0.95, 0.9], "intensity": 6}],
//!   "reflectors": ["floor"],
//!   "reflector_edge": 0.5
//! }
//! ```
//!
//! Only `obj` is required (relative paths are relative to the scene file). Without a camera,
//! one is framed on the scene's bounds; without lights, one white light sits above the centre;
//! `reflectors` adds object or material names to the `reflector*` material rule;
//! `reflector_edge` (default: an eighth of the bounds' diagonal) is the largest edge of a
//! reflector triangle after subdivision. An OBJ given directly gets all the defaults.

use super::{obj, Camera, Material, Mesh, PointLight, Scene, SceneError};
use glam::Vec3;
use serde::Deserialize;
use std::path::Path;

/// A scene file as parsed from JSON (see the module docs); unknown fields are errors.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// Path of the OBJ (a relative one is relative to the scene file); the one required field.
    pub obj: String,
    /// The camera; `None` frames one on the scene's bounds.
    pub camera: Option<CameraDesc>,
    /// Point lights; `None` puts one white light above the centre of the bounds, unless a mesh
    /// emits (then the scene's emitters are its lights).
    pub lights: Option<Vec<LightDesc>>,
    /// Object or material names whose meshes are reflectors, besides the `reflector*` material rule.
    #[serde(default)]
    pub reflectors: Vec<String>,
    /// Largest reflector edge after subdivision (scene units); `None`: an eighth of the bounds' diagonal.
    pub reflector_edge: Option<f32>,
}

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

/// Loads a scene file (`.json`) or an OBJ with defaults.
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    let label = path.display().to_string();
    let is_json = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let (desc, meshes, materials) = if is_json {
        let text = std::fs::read_to_string(path)
            .map_err(|e| SceneError::Read { path: label.clone(), cause: e.to_string() })?;
        let desc: SceneFile = serde_json::from_str(&text)
            .map_err(|e| SceneError::SceneFile { path: label.clone(), cause: e.to_string() })?;
        let obj_path = path.parent().unwrap_or(Path::new("")).join(&desc.obj);
        let (meshes, materials) = obj::load_file(&obj_path, &desc.reflectors)?;
        (desc, meshes, materials)
    } else {
        let (meshes, materials) = obj::load_file(path, &[])?;
        (SceneFile::default(), meshes, materials)
    };
    assemble(&label, desc, meshes, materials)
}

/// Applies the scene file (and defaults for what it leaves out) to loaded geometry.
pub fn assemble(
    label: &str,
    desc: SceneFile,
    meshes: Vec<Mesh>,
    materials: Vec<Material>,
) -> Result<Scene, SceneError> {
    let mut scene = Scene {
        meshes,
        materials,
        camera: Camera { eye: Vec3::Z, target: Vec3::ZERO, up: Vec3::Y, fov_y: 45.0 },
        lights: Vec::new(),
        reflector_edge: 1.0,
    };
    let (lo, hi) = scene.bounds();
    if !(lo.is_finite() && hi.is_finite()) {
        scene.validate(label)?;
        return Err(SceneError::Invalid(format!("{label} contains no finite vertices")));
    }
    let centre = 0.5 * (lo + hi);
    let diagonal = (hi - lo).length();
    scene.camera = match desc.camera {
        Some(c) => Camera { eye: c.eye.into(), target: c.target.into(), up: c.up.into(), fov_y: c.fov_y },
        None => Camera { eye: centre + Vec3::new(0.0, 0.15, 1.2) * diagonal, target: centre, up: Vec3::Y, fov_y: 45.0 },
    };
    scene.lights = match desc.lights {
        Some(ls) => ls
            .iter()
            .map(|l| PointLight { position: l.position.into(), color: l.color.into(), intensity: l.intensity })
            .collect(),
        // A scene that brings its own light (an emitting mesh) gets no default one.
        None if !scene.area_lights().is_empty() => Vec::new(),
        None => vec![PointLight {
            position: centre + Vec3::new(0.1, 0.35, 0.1) * (hi - lo),
            color: Vec3::ONE,
            intensity: diagonal * diagonal * 0.4,
        }],
    };
    scene.reflector_edge = desc.reflector_edge.unwrap_or(diagonal / 8.0);
    scene.validate(label)?;
    Ok(scene)
}
