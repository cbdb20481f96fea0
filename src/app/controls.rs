//! Everything the panel edits. The viewport compares it with what the renderer has and makes
//! only the calls a change needs: lights and materials are buffer writes, the camera a new
//! G-buffer, the reflector edge a new subdivision, the size new targets.

use super::options::{ViewOutput, ViewerOptions};
use super::orbit::Orbit;
use crate::render::{IndirectScale, Mode, Output, Settings};
use crate::scene::{Material, PointLight, Scene};

/// Everything the panel edits; the viewport turns each change into the renderer calls it needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Controls {
    /// How the interreflection is computed (image A of the error view).
    pub mode: Mode,
    /// What the image panel shows.
    pub output: ViewOutput,
    /// The second image of the error view.
    pub error_reference: Mode,
    /// The error mapped to the top of the colour map (linear radiance).
    pub error_scale: f32,
    /// Multiplies linear radiance before the display transform.
    pub exposure: f32,
    /// The scene's point lights, as edited.
    pub lights: Vec<PointLight>,
    /// The scene's materials, as edited (indexed like [`Scene::materials`]).
    pub materials: Vec<Material>,
    /// Which materials belong to reflector meshes (for the panel's labels).
    pub reflector_material: Vec<bool>,
    /// Largest reflector edge after subdivision (scene units); a change subdivides anew.
    pub reflector_edge: f32,
    /// Times a reflector piece near another surface is halved again; a change subdivides anew.
    pub contact_levels: u32,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The camera, as an orbit about a target.
    pub orbit: Orbit,
    /// Reference samples per pixel added per frame.
    pub samples_per_frame: u32,
    /// The reference stops accumulating here, so an idle viewer goes idle.
    pub reference_cap: u32,
    /// λ of the lobe plot.
    pub plot_lambda: f64,
    /// Show the image scaled to the viewport (else at one texel per physical pixel, smaller
    /// only if it does not fit).
    pub fit_to_view: bool,
    /// The per-tile cut of the reflector hierarchy with this budget ε, or none.
    pub cull: Option<f32>,
    /// The interreflection's resolution.
    pub indirect_scale: IndirectScale,
    /// What stands between reflector and receiver casts its shadow ([`Settings::visibility`]).
    pub visibility: bool,
}

/// How a frame is made besides its mode and output ([`Controls::choices`]): the cut's ε (as
/// bits), the indirect scale and the reference's visibility. A frame made with others is out
/// of date.
pub type Choices = (Option<u32>, IndirectScale, bool);

impl Controls {
    /// The start state for `scene`: view settings from `options`; lights, materials and camera from the scene.
    pub fn new(scene: &Scene, options: &ViewerOptions) -> Controls {
        let mut c = Controls {
            mode: options.mode,
            output: options.output,
            error_reference: options.error_reference,
            error_scale: 0.05,
            exposure: options.exposure,
            lights: Vec::new(),
            materials: Vec::new(),
            reflector_material: Vec::new(),
            reflector_edge: 1.0,
            contact_levels: 0,
            width: options.width,
            height: options.height,
            orbit: Orbit::from_camera(&scene.camera),
            samples_per_frame: 16,
            reference_cap: 1024,
            plot_lambda: 10.0,
            fit_to_view: false,
            cull: options.cull,
            indirect_scale: options.indirect_scale,
            visibility: options.visibility,
        };
        c.take_scene(scene);
        c
    }

    /// Adopts a newly loaded scene's lights, materials, subdivision and camera; keeps the
    /// view settings.
    pub fn take_scene(&mut self, scene: &Scene) {
        self.lights = scene.lights.clone();
        self.materials = scene.materials.clone();
        self.reflector_material =
            (0..scene.materials.len()).map(|i| scene.meshes.iter().any(|m| m.reflector && m.material == i)).collect();
        self.reflector_edge = scene.reflector_edge;
        self.contact_levels = scene.contact_levels;
        self.orbit = Orbit::from_camera(&scene.camera);
    }

    /// The renderer settings of a frame of `mode` and `output`.
    pub fn settings(&self, mode: Mode, output: Output) -> Settings {
        Settings {
            mode,
            output,
            exposure: self.exposure,
            reference_samples_per_frame: self.samples_per_frame.max(1),
            cull: self.cull,
            indirect_scale: self.indirect_scale,
            visibility: self.visibility,
            ..Default::default()
        }
    }

    /// What the frames are made with.
    pub fn choices(&self) -> Choices {
        (self.cull.map(f32::to_bits), self.indirect_scale, self.visibility)
    }
}
