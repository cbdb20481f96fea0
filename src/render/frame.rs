//! The per-frame uniform every pass reads (`Frame` in `wgsl/scene_types.wgsl`, bound as
//! `frame` by `wgsl/bindings/scene.wgsl`). `tests/gpu_layout.rs` checks that this struct and
//! naga's layout of the WGSL one agree member by member.

use super::settings::{Mode, Settings};
use bytemuck::{Pod, Zeroable};

/// `Frame` of `wgsl/scene_types.wgsl`, field for field (plus the padding WGSL adds at the end).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct FrameUniform {
    /// Camera view-projection (WebGPU clip space).
    pub view_proj: [[f32; 4]; 4],
    /// Camera position.
    pub eye: [f32; 3],
    /// Point lights in use.
    pub light_count: u32,
    /// Image width and height in pixels.
    pub size: [f32; 2],
    /// Reflector triangles after subdivision.
    pub reflector_count: u32,
    /// `Output::index`.
    pub output: u32,
    /// Seeds the reference's random numbers.
    pub reference_seed: u32,
    /// Reference samples per pixel per reference pass.
    pub reference_samples: u32,
    /// Shadow-map lift along the normal (scene units).
    pub shadow_bias: f32,
    /// Total reflector area.
    pub reflector_area: f32,
    /// 1 when the receiver passes read the tile lists.
    pub culling: u32,
    /// The culling budget ε.
    pub cull_epsilon: f32,
    /// Culling tiles per image row.
    pub tiles_across: u32,
    /// Entries per tile list.
    pub tile_capacity: u32,
    /// `INDIRECT_SUM` (0) or `INDIRECT_REFERENCE` (1).
    pub indirect_source: u32,
    /// [`super::Approximations::bits`] of the reference.
    pub reference_approx: u32,
    /// 1 when the reference also samples the receiver's BRDF.
    pub reference_mis: u32,
    /// Image pixels per shaded pixel of the receiver passes, along each axis (1 or 2).
    pub indirect_step: u32,
    /// 1 when the reference casts rays between reflector and receiver.
    pub reference_visibility: u32,
    /// 1 when the SG chain's light is scaled by the visibility ratio the reference pass sums.
    pub chain_visibility: u32,
    /// WGSL's padding of the struct to 16 bytes.
    pub _pad: [u32; 2],
}

/// What the frame uniform is made from besides the settings.
#[derive(Clone, Copy, Debug)]
pub struct FrameInputs {
    /// Camera view-projection.
    pub view_proj: glam::Mat4,
    /// Camera position.
    pub eye: glam::Vec3,
    /// Image size.
    pub size: (u32, u32),
    /// Point lights.
    pub light_count: u32,
    /// Reflector triangles.
    pub reflector_count: u32,
    /// Their total area.
    pub reflector_area: f32,
    /// Diagonal of the scene's bounds: the shadow bias is a fixed fraction of it.
    pub extent: f32,
    /// Reference frames accumulated so far.
    pub reference_frames: u32,
    /// Culling tiles per row and entries per list.
    pub tiles_across: u32,
    /// Entries per tile list.
    pub tile_capacity: u32,
}

impl FrameUniform {
    /// The uniform for `settings` over `inputs`.
    pub fn new(inputs: &FrameInputs, settings: &Settings) -> FrameUniform {
        let (w, h) = inputs.size;
        FrameUniform {
            view_proj: inputs.view_proj.to_cols_array_2d(),
            eye: inputs.eye.to_array(),
            light_count: inputs.light_count,
            size: [w as f32, h as f32],
            reflector_count: inputs.reflector_count,
            output: settings.output.index(),
            reference_seed: inputs.reference_frames.wrapping_add(settings.reference_seed.wrapping_mul(0x9E37_79B9)),
            reference_samples: reference_samples_per_pass(settings),
            shadow_bias: inputs.extent * 0.002,
            reflector_area: inputs.reflector_area,
            culling: settings.cull.is_some() as u32,
            cull_epsilon: settings.cull.unwrap_or(0.0),
            tiles_across: inputs.tiles_across,
            tile_capacity: inputs.tile_capacity,
            indirect_source: (settings.mode == Mode::Reference) as u32,
            reference_approx: settings.reference_approximations.bits(),
            reference_mis: settings.reference_mis as u32,
            indirect_step: settings.indirect_scale.step(),
            reference_visibility: (settings.visibility && settings.mode == Mode::Reference) as u32,
            chain_visibility: settings.chain_visibility() as u32,
            _pad: [0; 2],
        }
    }
}

/// Reference samples one pass adds per pixel at most when it casts rays: with visibility
/// (two rays per sample) or with multiple importance sampling (the BRDF strategy's ray walks
/// the scene's hierarchy to every reflector piece along it).
pub const REF_RAY_SAMPLES_PER_PASS: u32 = 8;

/// Reference samples one pass adds per pixel: as many as asked for, but no more than
/// [`REF_RAY_SAMPLES_PER_PASS`] when the samples cast rays, so that one invocation's loop
/// iterations stay in the low thousands. lavapipe silently ends long loops early: when the BRDF
/// strategy still tested every reflector triangle, 32 samples a pass on the default scene with
/// 418 reflectors (about 14000 iterations) lost 40% of the light while 16 (about 7000) lost
/// none (`tests/render_error_budget.rs` checks the mean).
pub fn reference_samples_per_pass(settings: &Settings) -> u32 {
    let requested = settings.reference_samples_per_frame.max(1);
    if settings.visibility || settings.reference_mis {
        return requested.min(REF_RAY_SAMPLES_PER_PASS);
    }
    requested
}
