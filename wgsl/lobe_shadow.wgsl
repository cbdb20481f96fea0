// #import bindings/scene
// #import consts
// #import frame
// #import shadow
//
// A reflector lobe's shadow over its footprint on the triangle seen from the receiver
// (docs/method.md §2.1), shared by the chain (interreflection.wgsl, `best` and `exact`) and the
// reference's `constant` switch (reference.wgsl). Mirrored in f64 by `lobe_shadow` in
// src/render/mirror/chain.rs.

// What a triangle's lobe (unit axis, sharpness) for point light l carries of its light's
// shadow, as a factor on its amplitude. The radiance pass took the shadow's `mean` over the
// triangle (the lobe's amplitude.w, radiance.wgsl), but a lobe narrower than the triangle seen
// from x comes from the part of it about where its axis leaves toward x: a glossy floor half
// in a sphere's shadow otherwise sends the light's mirror image from the shadowed half too (9
// times the reference's light at the sphere's underside).
// So the shadow is taken over the lobe's footprint on T: where the directions at the axis and
// at one standard deviation 1/√λ about it meet T (weights 1 and e^(-1/2), as the SG has them;
// those outside T send nothing), over the mean, as far as the lobe's core (solid angle 2π/λ)
// is small beside the triangle's solid angle omega. Point lights only: an area light's soft
// shadow, which the map drawn from its centroid makes hard, stays the mean (on the glossy
// Cornell box taking it at the footprint raised best's error against the reference 0.038 →
// 0.060); its lobe has no mean (amplitude.w = 0). A triangle lit at all seven points of its
// mean (shadow_visibility_triangle) is taken as lit throughout: its footprint's five
// shadow-map reads were 9% of `best`'s frame with the cut on the default scene, where most
// triangles see the light whole.
fn lobe_shadow(tri: Reflector, x: vec3f, axis: vec3f, sharpness: f32, mean: f32, l: u32, omega: f32) -> f32 {
    let lambda = max(sharpness, 1e-4);
    let w = clamp(omega * lambda / (2.0 * PI), 0.0, 1.0);
    if (mean <= 0.0 || mean >= 1.0 || w <= 0.0) {
        return 1.0;
    }
    let nt = tri.normal_area.xyz;
    let lp = lights[l].position.xyz;
    // From x against the lobe's axis, toward T.
    let d = -axis;
    let sigma = min(inverseSqrt(lambda), 1.0);
    let ring = vec2f(sin(sigma), cos(sigma));
    var sum = 0.0;
    var weight = 0.0;
    for (var k = 0u; k < 5u; k++) {
        var dir = d;
        var wk = 1.0;
        if (k > 0u) {
            let phi = f32(k) * 0.5 * PI;
            dir = frame_to_world(vec3f(ring.x * cos(phi), ring.x * sin(phi), ring.y), d);
            wk = 0.60653066;
        }
        let toward = dot(nt, dir);
        if (toward > -1e-6) {
            continue;
        }
        let b = lobe_shadow_barycentric(x + dir * (dot(nt, tri.v0.xyz - x) / toward), tri.v0.xyz, tri.v1.xyz, tri.v2.xyz);
        if (min(b.x, min(b.y, b.z)) < 0.0) {
            continue;
        }
        let y = b.x * tri.v0.xyz + b.y * tri.v1.xyz + b.z * tri.v2.xyz;
        sum += wk * shadow_visibility(l, lp, y, nt, frame.shadow_bias);
        weight += wk;
    }
    if (weight <= 0.0) {
        // The footprint beside T: T sends from its part nearest it.
        let toward = dot(nt, d);
        if (toward > -1e-6) {
            return 1.0;
        }
        let b = max(lobe_shadow_barycentric(x + d * (dot(nt, tri.v0.xyz - x) / toward), tri.v0.xyz, tri.v1.xyz, tri.v2.xyz), vec3f(0.0));
        let y = (b.x * tri.v0.xyz + b.y * tri.v1.xyz + b.z * tri.v2.xyz) / (b.x + b.y + b.z);
        sum = shadow_visibility(l, lp, y, nt, frame.shadow_bias);
        weight = 1.0;
    }
    return mix(1.0, sum / (weight * mean), w);
}

// Barycentric weights of point p of triangle (a, b, c)'s plane.
fn lobe_shadow_barycentric(p: vec3f, a: vec3f, b: vec3f, c: vec3f) -> vec3f {
    let n = cross(b - a, c - a);
    let inv = 1.0 / max(dot(n, n), 1e-30);
    let u = dot(cross(c - b, p - b), n) * inv;
    let v = dot(cross(a - c, p - c), n) * inv;
    return vec3f(u, v, 1.0 - u - v);
}
