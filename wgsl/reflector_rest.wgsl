// #import consts
// #import polygon
// #import brdf
// #import refined
//
// The reflector's rest (docs/method.md §2.2): what a point light's true GGX reflection off a
// reflector triangle sends beyond the one SG the radiance pass keeps of it, taken as uniform
// radiance over the triangle seen from the receiver. Shared by the chain
// (interreflection.wgsl, `best` and `exact`) and the reference's `reflector-sg` switch
// (reference.wgsl). Mirrored in f64 by `reflector_rest` in src/render/mirror/chain.rs.

// A point light's lobe of a reflector, as its rest needs it: the light's direction (the lobe's
// axis mirrored about the normal nt: radiance.wgsl warps the NDF so) and the irradiance per
// unit cosine its amplitude carries at the axis, found once per lobe.
struct ReflectorLight {
    l: vec3f,
    e: vec3f,
}

fn reflector_light(amplitude: vec3f, axis: vec3f, nt: vec3f, f0: vec3f, alpha: f32) -> ReflectorLight {
    let l = 2.0 * dot(nt, axis) * nt - axis;
    let cos_l = max(dot(nt, l), 1e-3);
    let at_axis = brdf_schlick(f0, cos_l) * (brdf_smith_g2(cos_l, cos_l, alpha) / (4.0 * cos_l * PI * alpha * alpha));
    return ReflectorLight(l, amplitude / max(at_axis, vec3f(1e-12)));
}

// How the true GGX reflection exceeds the SG lobe (amplitude, unit axis, sharpness) of a
// reflector of normal nt, F0 f0 and roughness alpha lit as `light` says, toward unit w
// (leaving it; any one frame). Signed: positive in the GGX's tails, which an SG lacks,
// negative at its shoulders, where the SG is too full.
fn reflector_rest_at(light: ReflectorLight, amplitude: vec3f, axis: vec3f, sharpness: f32, nt: vec3f, f0: vec3f, alpha: f32, w: vec3f) -> vec3f {
    return brdf_spec_eval_cos(nt, light.l, w, f0, alpha) * light.e - amplitude * exp(sharpness * (dot(axis, w) - 1.0));
}

// That rest taken constant over the polygon the receiver sees as `seen` (refined.wgsl), as the
// receiver's own rest is (refined_rest_over).
fn reflector_rest(amplitude: vec3f, axis: vec3f, sharpness: f32, nt: vec3f, f0: vec3f, alpha: f32, seen: ptr<function, Seen>) -> vec3f {
    let light = reflector_light(amplitude, axis, nt, f0, alpha);
    let at_mean = reflector_rest_at(light, amplitude, axis, sharpness, nt, f0, alpha, -(*seen).mean);
    var positive = vec3f(0.0);
    for (var k = 0u; k < (*seen).unit.n; k++) {
        positive += max(reflector_rest_at(light, amplitude, axis, sharpness, nt, f0, alpha, -(*seen).unit.v[k]), vec3f(0.0));
    }
    return refined_rest_over(at_mean, positive, (*seen).unit.n, (*seen).omega, sharpness);
}
