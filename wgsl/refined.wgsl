// #import polygon
// #import polygon_light
// #import sg
// #import brdf
//
// The refined receiver's two constants over a reflector polygon (docs/method.md §2.2), shared
// by the chain (interreflection.wgsl) and the reference's switches that make its
// approximations (reference.wgsl): the share of the refined form, and the receiver's GGX
// beyond its SG lobe. Mirrored in f64 by src/render/mirror/chain.rs.

// The refined form's weight for a polygon of solid angle omega: 1 up to
// REFINED_FULL_SOLID_ANGLE, 0 from REFINED_MAX_SOLID_ANGLE, linear between (a switch would
// draw seams where a triangle crosses it).
fn refined_weight(omega: f32) -> f32 {
    return clamp((REFINED_MAX_SOLID_ANGLE - omega) / (REFINED_MAX_SOLID_ANGLE - REFINED_FULL_SOLID_ANGLE), 0.0, 1.0);
}

// The receiver's GGX · cos at unit w (receiver frame: view o_local, F0, α) beyond its warped
// SG `lobe` times spec_h, where positive (the tails). w is lifted 1e-3 off the horizon, where
// clipped vertices lie: GGX·cos does not vanish there (G1 is clamped), and a vertex on either
// side of it must agree.
fn refined_rest_at(w: vec3f, o_local: vec3f, f0: vec3f, alpha: f32, spec_h: vec3f, lobe: Sg) -> vec3f {
    let l = normalize(vec3f(w.xy, max(w.z, 0.0) + 1e-3));
    let g = brdf_spec_eval_cos(vec3f(0.0, 0.0, 1.0), l, o_local, f0, alpha);
    return max(g - spec_h * sg_eval(lobe, l), vec3f(0.0));
}

// That rest taken constant over the polygon of unit directions `unit` with mean direction
// `mean`: its mean over the mean direction (weight 2) and the vertices (one each; the polygon
// can be large beside the receiver). Near the lobe's core, where the SG is the larger and
// neither is smooth, it is nothing.
fn refined_rest(unit: ptr<function, Polygon>, mean: vec3f, o_local: vec3f, f0: vec3f, alpha: f32, spec_h: vec3f, lobe: Sg) -> vec3f {
    var rest = 2.0 * refined_rest_at(mean, o_local, f0, alpha, spec_h, lobe);
    for (var k = 0u; k < (*unit).n; k++) {
        rest += refined_rest_at((*unit).v[k], o_local, f0, alpha, spec_h, lobe);
    }
    return rest / f32((*unit).n + 2u);
}
