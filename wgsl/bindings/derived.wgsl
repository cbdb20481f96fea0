// #import scene_types
//
// Bind group 2, "derived": what earlier passes of the frame made, read-only: the G-buffer
// and the reflectors' outgoing radiance. The passes that write these (the G-buffer pass,
// radiance.wgsl) do not bind this group. Bound by src/render/resources.rs.

// World position (xyz) and material index (w; negative on background).
@group(2) @binding(0) var gbuffer_position: texture_2d<f32>;
// Shading normal, facing the viewer.
@group(2) @binding(1) var gbuffer_normal: texture_2d<f32>;
@group(2) @binding(2) var<storage, read> radiance: array<ReflectorRadiance>;
// Albedo (rgb) and GGX α (w), textures applied (gbuffer_material.wgsl).
@group(2) @binding(3) var gbuffer_albedo: texture_2d<f32>;
// F0 (rgb), textures applied.
@group(2) @binding(4) var gbuffer_f0: texture_2d<f32>;
