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

// The receiver's GGX · cos at unit w (receiver frame: view o_local, F0, α) minus its warped
// SG `lobe` times spec_h: the tails where positive, and where negative what the SG has too
// much (at grazing views the isotropic warp overshoots the GGX beside its core: left out, that
// excess sent a glossy floor 27% too much of a diffuse wall's light, whatever the
// subdivision). w is lifted 1e-3 off the horizon, where clipped vertices lie: GGX·cos does not
// vanish there (G1 is clamped), and a vertex on either side of it must agree.
fn refined_rest_at(w: vec3f, o_local: vec3f, f0: vec3f, alpha: f32, spec_h: vec3f, lobe: Sg) -> vec3f {
    let l = normalize(vec3f(w.xy, max(w.z, 0.0) + 1e-3));
    return brdf_spec_eval_cos(vec3f(0.0, 0.0, 1.0), l, o_local, f0, alpha) - spec_h * sg_eval(lobe, l);
}

// How much of the rest's negative part a polygon of solid angle omega takes, for an SG of
// `sharpness`: that excess lies about the SG's core, of solid angle 2π/λ, and a few
// directions of a polygon much larger than the core cannot stand for it (beside a wall they
// took 39% of the floor's light). All of it up to half the core's solid angle, none from
// twice it, linear between.
fn refined_negative_weight(omega: f32, sharpness: f32) -> f32 {
    let core = 2.0 * PI / max(sharpness, 1e-4);
    return clamp((2.0 * core - omega) / (1.5 * core), 0.0, 1.0);
}

// That rest taken constant over the polygon of unit directions `unit` with mean direction
// `mean` and solid angle `omega`: its positive part's mean over the mean direction (weight 2)
// and the vertices (one each; the polygon can be large beside the receiver), its negative part
// at the mean direction alone, as far as the polygon is small (refined_negative_weight; at the
// vertices, which clipping lays on the horizon where the SG is largest beside the GGX, it
// followed the f32 rounding of their positions). The chain keeps each triangle's sum
// non-negative.
fn refined_rest(unit: ptr<function, Polygon>, mean: vec3f, omega: f32, o_local: vec3f, f0: vec3f, alpha: f32, spec_h: vec3f, lobe: Sg) -> vec3f {
    let at_mean = refined_rest_at(mean, o_local, f0, alpha, spec_h, lobe);
    var positive = vec3f(0.0);
    for (var k = 0u; k < (*unit).n; k++) {
        positive += max(refined_rest_at((*unit).v[k], o_local, f0, alpha, spec_h, lobe), vec3f(0.0));
    }
    return refined_rest_over(at_mean, positive, (*unit).n, omega, lobe.sharpness);
}

// A signed rest taken constant over a polygon of `count` vertices and solid angle omega, from
// its value at the mean direction and the sum of its positive parts at the vertices: the
// positive part's mean over the mean direction (weight 2) and the vertices, the negative part
// at the mean direction as far as the polygon is small beside the core of an SG of
// `sharpness` (refined_negative_weight). The receiver's rest and the reflector's
// (reflector_rest.wgsl) take it so.
fn refined_rest_over(at_mean: vec3f, positive_at_vertices: vec3f, count: u32, omega: f32, sharpness: f32) -> vec3f {
    let positive = 2.0 * max(at_mean, vec3f(0.0)) + positive_at_vertices;
    return positive / f32(count + 2u) + refined_negative_weight(omega, sharpness) * min(at_mean, vec3f(0.0));
}

// How many times the chain halves a reflector triangle's pieces at most (refined_split): to
// 1/32 of its edges, a few millimetres for the default scene's contact-refined pieces.
const SPLIT_DEPTH: u32 = 5u;

// Whether the chain cuts a piece of a reflector triangle in four (interreflection.wgsl), from
// its clipped polygon of unit directions `unit` (mean direction `mean`, solid angle omega):
// when it is over REFINED_FULL_SOLID_ANGLE, where the refined form gives way to the paper's
// and the rests to nothing; or, for a glossy receiver, when it is larger than half the core
// (solid angle 2π/λ) of the receiver's SG `lobe` and reaches within three standard deviations
// 1/√λ of its axis, where the rest's negative part lies and refined_negative_weight leaves it
// out. Beside a wall both held the floor's light 0.66–1.62 of a quadrature's; cut to a few
// millimetres, 0.99–1.21 (docs/method.md §2.2).
fn refined_split(unit: ptr<function, Polygon>, mean: vec3f, omega: f32, glossy: bool, lobe: Sg) -> bool {
    if (omega > REFINED_FULL_SOLID_ANGLE) {
        return true;
    }
    let lambda = max(lobe.sharpness, 1e-4);
    if (!glossy || omega <= PI / lambda) {
        return false;
    }
    var radius = 0.0;
    for (var k = 0u; k < (*unit).n; k++) {
        radius = max(radius, acos(clamp(dot((*unit).v[k], mean), -1.0, 1.0)));
    }
    return acos(clamp(dot(lobe.axis, mean), -1.0, 1.0)) - radius < 3.0 * inverseSqrt(lambda);
}
