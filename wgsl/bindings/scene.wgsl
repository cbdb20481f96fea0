// #import scene_types
//
// Bind group 1, "scene": the frame's uniforms and the scene's buffers, read-only, shared by
// every pass but the shadow maps' (which write `shadow_maps`). Bound by
// src/render/resources.rs.

@group(1) @binding(0) var<uniform> frame: Frame;
@group(1) @binding(1) var<storage, read> lights: array<Light>;
@group(1) @binding(2) var<storage, read> materials: array<Material>;
@group(1) @binding(3) var<storage, read> reflectors: array<Reflector>;
// Cumulative reflector areas, normalised to 1 (the reference picks triangles by area).
@group(1) @binding(4) var<storage, read> reflector_cdf: array<f32>;
// Six cube faces per light (src/render/passes/shadow.rs).
@group(1) @binding(5) var shadow_maps: texture_depth_2d_array;
@group(1) @binding(6) var shadow_sampler: sampler_comparison;
@group(1) @binding(7) var<uniform> shadow_matrices: array<mat4x4f, SHADOW_LAYERS>;
// The area lights' triangles (a uniform: the storage buffers per stage are counted).
@group(1) @binding(8) var<uniform> emitters: array<EmitterTriangle, MAX_EMITTER_TRIANGLES>;
