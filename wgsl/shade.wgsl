// #import scene_types
// #import fullscreen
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
// #import ggx_ltc
// #import interreflection
//
// The receiver passes. `fs_indirect` adds the one-bounce interreflection from reflector
// triangles [chunk.first, chunk.last) (or those entries of the pixel's culled tile list) to
// `indirect_sum`, by SG_METHOD (0 ltc, 1 taylor, 2 exact); the renderer issues one such pass
// per chunk of triangles. The chunks exist because lavapipe (Mesa's llvmpipe) stops every
// loop of an invocation once their iterations together reach 65535, silently. `fs_compose`
// then writes direct lighting plus the interreflection (or, in reference mode, the Monte
// Carlo estimate of reference_accumulate.wgsl) as linear HDR radiance.

const SG_METHOD: u32 = 1u;
const MAX_POLY_VERTS: u32 = 3u;
const SG_TABLE_GROUP: u32 = 0u;
const SG_TABLE_BINDING: u32 = 0u;
const GGX_TABLE_GROUP: u32 = 0u;
const GGX_TABLE_BINDING: u32 = 16u;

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
@group(0) @binding(12) var<storage, read> tile_counts: array<u32>;
@group(0) @binding(13) var<storage, read> tile_lists: array<u32>;
@group(0) @binding(14) var<storage, read_write> indirect_sum: array<vec4f>;
@group(0) @binding(15) var<uniform> chunk: Chunk;

struct Chunk {
    first: u32,
    last: u32,
    reference: u32,
    pad: u32,
}

struct Surface {
    x: vec3f,
    n: vec3f,
    o: vec3f,
    albedo: vec3f,
    f0: vec3f,
    alpha: f32,
    index: u32,
    background: bool,
}

fn surface(pixel: vec4f) -> Surface {
    let px = vec2i(pixel.xy);
    let g = textureLoad(gbuffer_position, px, 0);
    let index = u32(px.y) * u32(frame.size.x) + u32(px.x);
    if (g.w < 0.0) {
        return Surface(vec3f(0.0), vec3f(0.0, 0.0, 1.0), vec3f(0.0, 0.0, 1.0), vec3f(0.0), vec3f(0.0), 1.0, index, true);
    }
    let m = materials[u32(g.w)];
    let n = normalize(textureLoad(gbuffer_normal, px, 0).xyz);
    return Surface(g.xyz, n, normalize(frame.camera.xyz - g.xyz), m.albedo_roughness.rgb, m.f0.rgb, m.albedo_roughness.w, index, false);
}

@fragment
fn fs_indirect(@builtin(position) pixel: vec4f) -> @location(0) vec4f {
    let s = surface(pixel);
    if (s.background) {
        return vec4f(0.0);
    }
    var add: vec3f;
    if (frame.cull.x > 0.0) {
        add = ir_indirect_culled(s.x, s.n, s.o, s.albedo, s.f0, s.alpha, vec2u(pixel.xy), chunk.first, chunk.last);
    } else {
        add = ir_indirect(s.x, s.n, s.o, s.albedo, s.f0, s.alpha, chunk.first, chunk.last);
    }
    indirect_sum[s.index] += vec4f(add, 0.0);
    return vec4f(0.0);
}

@fragment
fn fs_compose(@builtin(position) pixel: vec4f) -> @location(0) vec4f {
    let s = surface(pixel);
    if (s.background) {
        return vec4f(0.0, 0.0, 0.0, 1.0);
    }
    let output = frame.counts.z;
    var direct = vec3f(0.0);
    if (output != 2u) {
        direct = direct_light(s.x, s.n, s.o, s.albedo, s.f0, s.alpha);
    }
    var indirect = vec3f(0.0);
    if (output != 1u) {
        if (chunk.reference != 0u) {
            let r = reference_sum[s.index];
            indirect = r.rgb / max(r.w, 1.0);
        } else {
            indirect = indirect_sum[s.index].rgb;
        }
    }
    return vec4f(direct + indirect, 1.0);
}
