// #import fullscreen
// #import surface
// #import direct
//
// The compose pass: emission and direct lighting plus the interreflection — the receiver passes' sum, or
// in reference mode the Monte Carlo running mean of reference_accumulate.wgsl — as linear
// HDR radiance, by `frame.output`.

@group(3) @binding(0) var<storage, read> indirect_sum: array<vec4f>;
// rgb: summed samples, w: their count.
@group(3) @binding(1) var<storage, read> reference_sum: array<vec4f>;

@fragment
fn fs(@builtin(position) pixel: vec4f) -> @location(0) vec4f {
    let s = surface_at(vec2i(pixel.xy));
    if (s.background) {
        return vec4f(0.0, 0.0, 0.0, 1.0);
    }
    var direct = vec3f(0.0);
    if (frame.output != OUTPUT_INDIRECT) {
        direct = s.emission + direct_light(s.x, s.n, s.o, s.albedo, s.f0, s.alpha);
    }
    var indirect = vec3f(0.0);
    if (frame.output != OUTPUT_DIRECT) {
        if (frame.indirect_source == INDIRECT_REFERENCE) {
            let r = reference_sum[s.index];
            indirect = r.rgb / max(r.w, 1.0);
        } else {
            indirect = indirect_sum[s.index].rgb;
        }
    }
    return vec4f(direct + indirect, 1.0);
}
