// Monte Carlo reference of the one-bounce interreflection, with the true BRDFs and no SGs:
// points y sampled uniformly by area on the reflector triangles, each lit directly (with
// its shadow) and reflecting toward x. Same visibility assumptions as the SG chain: none
// between reflector and receiver. Uses the entry's `frame`, `lights`, `materials`,
// `reflectors` and `reflector_cdf` (cumulative areas).

// PCG hash (Jarzynski & Olano 2020).
fn ref_hash(v: u32) -> u32 {
    let state = v * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

fn ref_uniform(seed: ptr<function, u32>) -> f32 {
    *seed = ref_hash(*seed);
    return f32(*seed >> 8u) * (1.0 / 16777216.0);
}

fn ref_pick_triangle(u: f32) -> u32 {
    var lo = 0u;
    var hi = frame.counts.y - 1u;
    while (lo < hi) {
        let mid = (lo + hi) / 2u;
        if (reflector_cdf[mid] < u) {
            lo = mid + 1u;
        } else {
            hi = mid;
        }
    }
    return lo;
}

// One sample of the indirect radiance toward o at x.
fn ref_sample(x: vec3f, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha: f32, seed: ptr<function, u32>) -> vec3f {
    let t = ref_pick_triangle(ref_uniform(seed));
    let tri = reflectors[t];
    let r1 = sqrt(ref_uniform(seed));
    let r2 = ref_uniform(seed);
    let y = tri.v0.xyz * (1.0 - r1) + tri.v1.xyz * (r1 * (1.0 - r2)) + tri.v2.xyz * (r1 * r2);
    let nt = tri.normal_area.xyz;
    let d = y - x;
    let dist2 = dot(d, d);
    let w = d * inverseSqrt(dist2);
    let cos_x = dot(n, w);
    let cos_y = -dot(nt, w);
    if (cos_x <= 0.0 || cos_y <= 0.0) {
        return vec3f(0.0);
    }
    let m = materials[u32(tri.v0.w)];
    let alpha_t = m.albedo_roughness.w;
    // Radiance leaving y toward x: its direct lighting through its true BRDF.
    var ly = vec3f(0.0);
    for (var i = 0u; i < frame.counts.x; i++) {
        let lp = lights[i].position.xyz;
        let dl = lp - y;
        let dl2 = dot(dl, dl);
        let l = dl * inverseSqrt(dl2);
        if (dot(nt, l) <= 0.0) {
            continue;
        }
        let vis = shadow_visibility(i, lp, y, nt, frame.params.y);
        ly += vis * lights[i].intensity.rgb / dl2 * brdf_eval_cos(nt, l, -w, m.albedo_roughness.rgb, m.f0.rgb, alpha_t);
    }
    // pdf = 1 / total area; the geometry term turns area into solid angle.
    let fx = brdf_eval_cos(n, w, o, albedo, f0, alpha);
    return ly * fx * (cos_y / dist2) * frame.params.w;
}
