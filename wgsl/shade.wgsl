// #import scene_types
// #import frame
// #import polygon
// #import ltc
// #import broad
// #import sg_table
// #import exact
// #import sg_integrals
// #import brdf
// #import sg
// #import shadow
// #import direct
// #import interreflection
//
// The receiver pass: for every pixel of the G-buffer, direct lighting plus the one-bounce
// interreflection from the reflectors, by SG_METHOD (0 ltc, 1 taylor, 2 exact) or, with
// SG_METHOD = 3, the Monte Carlo reference accumulated by reference_accumulate.wgsl.
// Writes linear HDR radiance.

const SG_METHOD: u32 = 1u;
const MAX_POLY_VERTS: u32 = 3u;
const SG_TABLE_GROUP: u32 = 0u;
const SG_TABLE_BINDING: u32 = 0u;

@group(0) @binding(1) var<uniform> frame: Frame;
@group(0) @binding(2) var<storage, read> lights: array<Light>;
@group(0) @binding(3) var<storage, read> materials: array<Material>;
@group(0) @binding(4) var<storage, read> reflectors: array<Reflector>;
@group(0) @binding(5) var<storage, read> radiance: array<ReflectorRadiance>;
@group(0) @binding(6) var gbuffer_position: texture_2d<f32>;
@group(0) @binding(7) var gbuffer_normal: texture_2d<f32>;
@group(0) @binding(8) var shadow_maps: texture_depth_2d_array;
@group(0) @binding(9) var shadow_sampler: sampler_comparison;
@group(0) @binding(10) var<uniform> shadow_matrices: array<mat4x4f, 24>;
@group(0) @binding(11) var<storage, read> reference_sum: array<vec4f>;

@vertex
fn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4f {
    let uv = vec2f(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4f(uv * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs(@builtin(position) pixel: vec4f) -> @location(0) vec4f {
    let px = vec2i(pixel.xy);
    let g = textureLoad(gbuffer_position, px, 0);
    if (g.w < 0.0) {
        return vec4f(0.0, 0.0, 0.0, 1.0);
    }
    let x = g.xyz;
    let n = normalize(textureLoad(gbuffer_normal, px, 0).xyz);
    let m = materials[u32(g.w)];
    let albedo = m.albedo_roughness.rgb;
    let alpha = m.albedo_roughness.w;
    let f0 = m.f0.rgb;
    let o = normalize(frame.camera.xyz - x);
    let output = frame.counts.z;
    var direct = vec3f(0.0);
    if (output != 2u) {
        direct = direct_light(x, n, o, albedo, f0, alpha);
    }
    var indirect = vec3f(0.0);
    if (output != 1u) {
        if (SG_METHOD == 3u) {
            let s = reference_sum[u32(px.y) * u32(frame.size.x) + u32(px.x)];
            indirect = s.rgb / max(s.w, 1.0);
        } else {
            indirect = ir_indirect(x, n, o, albedo, f0, alpha);
        }
    }
    return vec4f(direct + indirect, 1.0);
}
