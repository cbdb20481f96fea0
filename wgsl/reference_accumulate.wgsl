// #import scene_types
// #import brdf
// #import shadow
// #import reference
//
// Progressive Monte Carlo reference: each dispatch adds `frame.params.z` samples per pixel
// to a running sum (rgb, sample count).

@group(0) @binding(1) var<uniform> frame: Frame;
@group(0) @binding(2) var<storage, read> lights: array<Light>;
@group(0) @binding(3) var<storage, read> materials: array<Material>;
@group(0) @binding(4) var<storage, read> reflectors: array<Reflector>;
@group(0) @binding(5) var<storage, read> reflector_cdf: array<f32>;
@group(0) @binding(6) var gbuffer_position: texture_2d<f32>;
@group(0) @binding(7) var gbuffer_normal: texture_2d<f32>;
@group(0) @binding(8) var shadow_maps: texture_depth_2d_array;
@group(0) @binding(9) var shadow_sampler: sampler_comparison;
@group(0) @binding(10) var<uniform> shadow_matrices: array<mat4x4f, 24>;
@group(0) @binding(11) var<storage, read_write> reference_sum: array<vec4f>;

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let w = u32(frame.size.x);
    let h = u32(frame.size.y);
    if (id.x >= w || id.y >= h) {
        return;
    }
    let px = vec2i(id.xy);
    let g = textureLoad(gbuffer_position, px, 0);
    let index = id.y * w + id.x;
    if (g.w < 0.0 || frame.counts.y == 0u) {
        return;
    }
    let x = g.xyz;
    let n = normalize(textureLoad(gbuffer_normal, px, 0).xyz);
    let m = materials[u32(g.w)];
    let o = normalize(frame.camera.xyz - x);
    var seed = ref_hash(index ^ ref_hash(frame.counts.w * 9781u + 1u));
    let samples = u32(frame.params.z);
    var sum = vec3f(0.0);
    for (var s = 0u; s < samples; s++) {
        sum += ref_sample(x, n, o, m.albedo_roughness.rgb, m.f0.rgb, m.albedo_roughness.w, &seed);
    }
    reference_sum[index] += vec4f(sum, f32(samples));
}
