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

// How the true GGX reflection exceeds the SG lobe (amplitude, unit axis, sharpness) of a
// reflector of normal nt, F0 f0 and roughness alpha toward unit w (leaving it; any one frame):
// the lobe's light arrives from its axis mirrored about nt (radiance.wgsl warps the NDF so),
// with the irradiance its amplitude carries at the axis. Signed: positive in the GGX's tails,
// which an SG lacks, negative at its shoulders, where the SG is too full.
fn reflector_rest_at(amplitude: vec3f, axis: vec3f, sharpness: f32, nt: vec3f, f0: vec3f, alpha: f32, w: vec3f) -> vec3f {
    let l = 2.0 * dot(nt, axis) * nt - axis;
    let cos_l = max(dot(nt, l), 1e-3);
    let at_axis = brdf_schlick(f0, cos_l) * (brdf_smith_g2(cos_l, cos_l, alpha) / (4.0 * cos_l * PI * alpha * alpha));
    let e = amplitude / max(at_axis, vec3f(1e-12));
    return brdf_spec_eval_cos(nt, l, w, f0, alpha) * e - amplitude * exp(sharpness * (dot(axis, w) - 1.0));
}

// That rest taken constant over the polygon of unit directions `unit` from the receiver (mean
// direction `mean`, solid angle omega), as the receiver's own rest is (refined_rest): the
// positive part's mean over the mean direction (weight 2) and the vertices, the negative part
// at the mean direction as far as the polygon is small beside the lobe's core.
fn reflector_rest(amplitude: vec3f, axis: vec3f, sharpness: f32, nt: vec3f, f0: vec3f, alpha: f32, unit: ptr<function, Polygon>, mean: vec3f, omega: f32) -> vec3f {
    let at_mean = reflector_rest_at(amplitude, axis, sharpness, nt, f0, alpha, -mean);
    var positive = 2.0 * max(at_mean, vec3f(0.0));
    for (var k = 0u; k < (*unit).n; k++) {
        positive += max(reflector_rest_at(amplitude, axis, sharpness, nt, f0, alpha, -(*unit).v[k]), vec3f(0.0));
    }
    return positive / f32((*unit).n + 2u) + refined_negative_weight(omega, sharpness) * min(at_mean, vec3f(0.0));
}
