// #import bindings/scene
// #import frame
// #import polygon
// #import ltc
// #import ggx_ltc
// #import broad
// #import brdf_coupled
// #import consts
//
// Uniform polygonal lights, with the exact tools and no SG: a diffuse reflector triangle's
// outgoing radiance (interreflection.wgsl) and an emitting triangle's (direct.wgsl) are both
// a constant L over a polygon, whose reflection by a Lambert receiver is albedo · L · the form
// factor (the clamped-cosine integral) and by a GGX one L · ∫ f_spec F cos through the fitted
// LTC (ggx_ltc.wgsl). Mirrored in f64 by src/render/mirror/.

// What a receiver of albedo, F0 and α, viewed along o_local (receiver frame), reflects of a
// polygon `q` of radiance L (q: clipped to the receiver's hemisphere, receiver frame; `ff` its
// form factor, ltc_integral(q, 1), which the chain has beside). `albedo` is the coupled
// diffuse term's for this polygon (brdf_coupled_albedo at its mean direction).
fn polygon_light(l: vec3f, q: ptr<function, Polygon>, ff: f32, o_local: vec3f, albedo: vec3f, f0: vec3f, alpha: f32, glossy: bool) -> vec3f {
    var c = albedo * l * ff;
    if (glossy) {
        c += l * ggx_ltc_integral(q, o_local, alpha, f0);
    }
    return c;
}

// The mean of a polygon's unit directions (q relative to the shading point, receiver frame),
// normalised: where the chain takes what varies slowly over it (the coupled diffuse term's
// factor, the receiver's BRDF beyond its SG; docs/method.md §2.2).
fn polygon_mean_direction(q: ptr<function, Polygon>) -> vec3f {
    var s = vec3f(0.0);
    for (var k = 0u; k < (*q).n; k++) {
        s += normalize((*q).v[k]);
    }
    return s / max(length(s), 1e-30);
}

// The triangle (a, b, c), counter-clockwise seen from its front, as the spherical polygon it
// subtends at x in the frame of n, clipped to n's hemisphere; empty (n = 0) when x is not in
// front of it (by more than 1e-4, in units of a scene of extent ~1).
fn front_triangle(a: vec3f, b: vec3f, c: vec3f, x: vec3f, n: vec3f) -> Polygon {
    var p: Polygon;
    p.n = 0u;
    let normal = cross(b - a, c - a);
    if (dot(normal, x - a) <= 1e-4 * length(normal)) {
        return p;
    }
    // Seen from x in front, the front's counter-clockwise vertices look clockwise: reversed,
    // they wind counter-clockwise seen from outside the sphere around x.
    p.n = 3u;
    p.v[0] = frame_to_local(a - x, n);
    p.v[1] = frame_to_local(c - x, n);
    p.v[2] = frame_to_local(b - x, n);
    return polygon_clip(&p, true);
}

// Emitter triangle t of the area lights, from x.
fn emitter_polygon(t: u32, x: vec3f, n: vec3f) -> Polygon {
    let e = emitters[t];
    return front_triangle(e.v0.xyz, e.v1.xyz, e.v2.xyz, x, n);
}

// What area light i sends to a surface at x with normal n: rgb the irradiance (radiance ×
// π × the form factor of its triangles above n's horizon), w their solid angle.
fn emitter_irradiance(i: u32, x: vec3f, n: vec3f) -> vec4f {
    let light = lights[i];
    var ff = 0.0;
    var omega = 0.0;
    for (var t = light.area.y; t < light.area.y + light.area.z; t++) {
        var q = emitter_polygon(t, x, n);
        if (q.n >= 3u) {
            ff += ltc_integral(&q, 1.0);
            for (var k = 0u; k < q.n; k++) {
                q.v[k] = normalize(q.v[k]);
            }
            omega += abs(broad_solid_angle(&q));
        }
    }
    return vec4f(light.intensity.rgb * (PI * ff), omega);
}
