// #import bindings/scene
// #import brdf
// #import shadow
//
// Monte Carlo reference of the one-bounce interreflection, with the true BRDFs and no SGs:
// points y on the reflector triangles, each lit directly (with its shadow) and reflecting
// toward x. Same visibility assumptions as the SG chain: none
// between reflector and receiver.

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
    var hi = frame.reflector_count - 1u;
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

// Arvo's uniform sampling of the spherical triangle (a, b, c) (unit vectors; SIGGRAPH 1995).
fn ref_sample_spherical_triangle(a: vec3f, b: vec3f, c: vec3f, area: f32, u1: f32, u2: f32) -> vec3f {
    let nab = normalize(cross(a, b));
    let nac = normalize(cross(a, c));
    let cos_alpha = clamp(dot(nab, nac), -1.0, 1.0);
    let alpha = acos(cos_alpha);
    let sin_alpha = sin(alpha);
    let sub = area * u1;
    let s = sin(sub - alpha);
    let t = cos(sub - alpha);
    let u = t - cos_alpha;
    let v = s + sin_alpha * dot(a, b);
    let q = clamp(((v * t - u * s) * cos_alpha - v) / ((v * s + u * t) * sin_alpha), -1.0, 1.0);
    let c_hat = q * a + sqrt(max(1.0 - q * q, 0.0)) * normalize(c - dot(c, a) * a);
    let z = 1.0 - u2 * (1.0 - dot(c_hat, b));
    return z * b + sqrt(max(1.0 - z * z, 0.0)) * normalize(c_hat - dot(c_hat, b) * b);
}

// Radiance leaving reflector point y (normal nt, material m) toward direction -w:
// its direct lighting through its true BRDF.
fn ref_reflected(y: vec3f, nt: vec3f, w: vec3f, m: Material, seed: ptr<function, u32>) -> vec3f {
    var ly = vec3f(0.0);
    for (var i = 0u; i < frame.light_count; i++) {
        let lp = lights[i].position.xyz;
        if (lights[i].area.x != 0u) {
            ly += ref_area_light(i, y, nt, w, m, seed);
            continue;
        }
        let dl = lp - y;
        let dl2 = dot(dl, dl);
        let l = dl * inverseSqrt(dl2);
        if (dot(nt, l) <= 0.0) {
            continue;
        }
        let vis = shadow_visibility(i, lp, y, nt, frame.shadow_bias);
        ly += vis * lights[i].intensity.rgb / dl2 * brdf_eval_cos(nt, l, -w, m.albedo_roughness.rgb, m.f0.rgb, m.albedo_roughness.w);
    }
    return ly;
}

// One sample of what area light i sends from y toward -w: a point on the light, its triangle
// chosen by area, then uniform on it; shadowed like the SG chain (the cube map drawn from the
// light's centroid).
fn ref_area_light(i: u32, y: vec3f, nt: vec3f, w: vec3f, m: Material, seed: ptr<function, u32>) -> vec3f {
    let light = lights[i];
    var total = 0.0;
    for (var t = light.area.y; t < light.area.y + light.area.z; t++) {
        let e = emitters[t];
        total += 0.5 * length(cross(e.v1.xyz - e.v0.xyz, e.v2.xyz - e.v0.xyz));
    }
    let pick = ref_uniform(seed) * total;
    let u1 = ref_uniform(seed);
    let u2 = ref_uniform(seed);
    var run = 0.0;
    var chosen = light.area.y;
    for (var t = light.area.y; t < light.area.y + light.area.z; t++) {
        let e = emitters[t];
        run += 0.5 * length(cross(e.v1.xyz - e.v0.xyz, e.v2.xyz - e.v0.xyz));
        chosen = t;
        if (run >= pick) {
            break;
        }
    }
    let e = emitters[chosen];
    let r1 = sqrt(u1);
    let p = e.v0.xyz * (1.0 - r1) + e.v1.xyz * (r1 * (1.0 - u2)) + e.v2.xyz * (r1 * u2);
    let ne = normalize(cross(e.v1.xyz - e.v0.xyz, e.v2.xyz - e.v0.xyz));
    let d = p - y;
    let d2 = max(dot(d, d), 1e-12);
    let l = d * inverseSqrt(d2);
    let cos_e = -dot(ne, l);
    if (dot(nt, l) <= 0.0 || cos_e <= 0.0) {
        return vec3f(0.0);
    }
    let vis = shadow_visibility(i, light.position.xyz, y, nt, frame.shadow_bias);
    let f = brdf_eval_cos(nt, l, -w, m.albedo_roughness.rgb, m.f0.rgb, m.albedo_roughness.w);
    return vis * light.intensity.rgb * f * (cos_e / d2 * total);
}

// One sample of the indirect radiance toward o at x. A triangle is chosen with probability
// ∝ area; then, if it subtends more than 0.01 sr, a direction uniform in its solid angle
// (no 1/d² blow-up near the receiver), else a point uniform on it.
fn ref_sample(x: vec3f, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha: f32, seed: ptr<function, u32>) -> vec3f {
    let t = ref_pick_triangle(ref_uniform(seed));
    let tri = reflectors[t];
    let nt = tri.normal_area.xyz;
    if (dot(nt, x - tri.v0.xyz) <= 0.0) {
        return vec3f(0.0);
    }
    let u1 = ref_uniform(seed);
    let u2 = ref_uniform(seed);
    let m = materials[u32(tri.v0.w)];
    // 1 / P(triangle).
    let inv_pick = frame.reflector_area / tri.normal_area.w;
    let a = normalize(tri.v0.xyz - x);
    let b = normalize(tri.v1.xyz - x);
    let c = normalize(tri.v2.xyz - x);
    let omega = abs(2.0 * atan2(dot(a, cross(b, c)), 1.0 + dot(a, b) + dot(b, c) + dot(c, a)));
    var w: vec3f;
    var y: vec3f;
    var weight: f32; // 1 / pdf in solid angle, times 1 / P(triangle)
    if (omega > 0.01) {
        w = ref_sample_spherical_triangle(a, b, c, omega, u1, u2);
        let dist = dot(nt, tri.v0.xyz - x) / dot(nt, w);
        y = x + w * dist;
        weight = omega * inv_pick;
    } else {
        let r1 = sqrt(u1);
        y = tri.v0.xyz * (1.0 - r1) + tri.v1.xyz * (r1 * (1.0 - u2)) + tri.v2.xyz * (r1 * u2);
        let d = y - x;
        let dist2 = dot(d, d);
        w = d * inverseSqrt(dist2);
        // Area to solid angle: cos_y / d².
        weight = max(-dot(nt, w), 0.0) / dist2 * tri.normal_area.w * inv_pick;
    }
    if (dot(n, w) <= 0.0 || dot(nt, w) >= 0.0) {
        return vec3f(0.0);
    }
    return ref_reflected(y, nt, w, m, seed) * brdf_eval_cos(n, w, o, albedo, f0, alpha) * weight;
}
