// #import fullscreen
// #import surface
// #import direct
// #import upsample
// #import visibility_ratio
//
// The compose pass: emission and direct lighting plus the interreflection — the receiver passes' sum, or
// in reference mode the Monte Carlo running mean of reference_accumulate.wgsl — as linear
// HDR radiance, by `frame.output`. At half resolution (frame.indirect_step = 2) the sum holds
// one pixel in four and `indirect_at` upsamples it (upsample.wgsl). With the chain's
// visibility (frame.chain_visibility) the sum is scaled by the share of its light no surface
// hides (visibility_ratio.wgsl).

@group(3) @binding(0) var<storage, read> indirect_sum: array<vec4f>;
// rgb: summed samples, w: their count; per pixel, then per pixel again the unshadowed sums of
// the chain's visibility (reference_accumulate.wgsl).
@group(3) @binding(1) var<storage, read> reference_sum: array<vec4f>;

// The receiver passes' interreflection at pixel `px` (surface `s`).
fn indirect_at(s: Surface, px: vec2i) -> vec3f {
    let step = frame.indirect_step;
    if (step <= 1u) {
        return indirect_sum[s.index].rgb;
    }
    let last = (vec2u(frame.size) - 1u) / step;
    let base = vec2u(px) / step;
    let f = vec2f(vec2u(px) - base * step) / f32(step);
    var sum = vec3f(0.0);
    var weight = 0.0;
    var fallback = vec3f(0.0);
    var fallback_rank = -1e9;
    let here = upsample_texel(px);
    for (var k = 0u; k < 4u; k++) {
        let corner = vec2u(k & 1u, k >> 1u);
        let grid = min(base + corner, last);
        let bilinear = select(1.0 - f.x, f.x, corner.x == 1u) * select(1.0 - f.y, f.y, corner.y == 1u);
        let value = indirect_sum[indirect_index(grid)].rgb;
        let alike = upsample_compare(here, upsample_texel(vec2i(grid * step)));
        let w = bilinear * alike.x;
        sum += w * value;
        weight += w;
        let rank = alike.y + bilinear;
        if (rank > fallback_rank) {
            fallback_rank = rank;
            fallback = value;
        }
    }
    if (weight > 1e-4) {
        return sum / weight;
    }
    // No alike neighbour (a silhouette, a thin object): the most alike one.
    return fallback;
}

// The share of the chain's light no surface hides at pixel px (visibility_ratio.wgsl): the
// reference pass's shadowed and unshadowed means, filtered over the alike pixels around.
fn visibility_at(px: vec2i) -> vec3f {
    let here = upsample_texel(px);
    let size = vec2i(frame.size);
    let pixels = u32(size.x * size.y);
    let radius = visibility_radius(reference_sum[pixels + u32(px.y * size.x + px.x)].w);
    var shadowed = vec3f(0.0);
    var unshadowed = vec3f(0.0);
    for (var dy = -radius; dy <= radius; dy++) {
        for (var dx = -radius; dx <= radius; dx++) {
            let q = px + vec2i(dx, dy);
            if (any(q < vec2i(0)) || any(q >= size)) {
                continue;
            }
            let w = upsample_compare(here, upsample_texel(q)).x;
            if (w <= 0.0) {
                continue;
            }
            let index = u32(q.y * size.x + q.x);
            let s = reference_sum[index];
            let u = reference_sum[pixels + index];
            // Each pixel's mean, so that pixels with more samples weigh no more.
            shadowed += w * s.rgb / max(s.w, 1.0);
            unshadowed += w * u.rgb / max(u.w, 1.0);
        }
    }
    return visibility_share(shadowed, unshadowed);
}

@fragment
fn fs(@builtin(position) pixel: vec4f) -> @location(0) vec4f {
    let s = surface_at(vec2i(pixel.xy));
    if (s.background) {
        return vec4f(0.0, 0.0, 0.0, 1.0);
    }
    var direct = vec3f(0.0);
    if (frame.output != OUTPUT_INDIRECT) {
        direct = s.emission + direct_light(s.x, s.n, s.o, s.albedo, s.f0, s.alpha, s.alpha_t, s.tangent);
    }
    var indirect = vec3f(0.0);
    if (frame.output != OUTPUT_DIRECT) {
        if (frame.indirect_source == INDIRECT_REFERENCE) {
            let r = reference_sum[s.index];
            indirect = r.rgb / max(r.w, 1.0);
        } else {
            indirect = indirect_at(s, vec2i(pixel.xy));
            if (frame.chain_visibility != 0u) {
                indirect *= visibility_at(vec2i(pixel.xy));
            }
        }
    }
    return vec4f(direct + indirect, 1.0);
}
