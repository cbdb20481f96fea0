// #import bindings/scene
// #import bindings/derived
// #import reference
// #import surface
//
// Progressive Monte Carlo reference: each dispatch adds `frame.reference_samples` samples per
// pixel to a running sum (rgb, sample count) that compose.wgsl divides out. For the chain's
// visibility (frame.chain_visibility) it sums instead the light with and without what stands
// between reflector and receiver, from the same samples (ref_sample_pair), whose ratio
// compose.wgsl takes.

// Per pixel: the reference's sums (with visibility, the shadowed ones) in the first half; the
// unshadowed ones of the chain's visibility in the second.
@group(3) @binding(0) var<storage, read_write> reference_sum: array<vec4f>;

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
    if (g.w < 0.0 || frame.reflector_count == 0u) {
        return;
    }
    let sf = surface_at(px);
    var seed = ref_hash(index ^ ref_hash(frame.reference_seed * 9781u + 1u));
    let samples = frame.reference_samples;
    let aniso = vec4f(sf.tangent, sf.alpha_t);
    if (frame.chain_visibility != 0u) {
        var pair = RefPair(vec3f(0.0), vec3f(0.0));
        for (var s = 0u; s < samples; s++) {
            let p = ref_sample_pair(sf.x, sf.n, sf.o, sf.albedo, sf.f0, sf.alpha, aniso, &seed);
            pair.shadowed += p.shadowed;
            pair.unshadowed += p.unshadowed;
        }
        reference_sum[index] += vec4f(pair.shadowed, f32(samples));
        reference_sum[w * h + index] += vec4f(pair.unshadowed, f32(samples));
        return;
    }
    var sum = vec3f(0.0);
    for (var s = 0u; s < samples; s++) {
        sum += ref_sample(sf.x, sf.n, sf.o, sf.albedo, sf.f0, sf.alpha, aniso, &seed);
    }
    reference_sum[index] += vec4f(sum, f32(samples));
}
