// #import polygon
// #import polygon_light
// #import broad
// #import sg
// #import brdf
//
// The refined receiver's two constants over a reflector polygon (docs/method.md §2.2), shared
// by the chain (interreflection.wgsl) and the reference's switches that make its
// approximations (reference.wgsl): the share of the refined form, and the receiver's GGX
// beyond its SG lobe; and the pieces a reflector triangle is cut into for them to hold.
// Mirrored in f64 by src/render/mirror/chain.rs.

// A reflector triangle, or a piece of one, as the receiver sees it: its clipped polygon's unit
// directions, their mean, and their solid angle (what the refined form and the rests are
// weighed by); `cap` the cosine of the angle from the mean to the farthest of them, the cap
// about the mean that holds the polygon (where that angle is under 90°).
struct Seen {
    unit: Polygon,
    mean: vec3f,
    omega: f32,
    cap: f32,
}

// The clipped polygon q (receiver frame, from the receiver) as Seen; its solid angle only
// when `solid_angle` (the paper's chain weighs nothing by it), else 0.
fn refined_seen(q: ptr<function, Polygon>, solid_angle: bool) -> Seen {
    // (A pointer into a struct, as a call's argument, fails naga 30's SPIR-V writer: the
    // polygon is its own variable until the end.)
    var unit = *q;
    for (var k = 0u; k < unit.n; k++) {
        unit.v[k] = normalize(unit.v[k]);
    }
    var omega = 0.0;
    if (solid_angle) {
        omega = abs(broad_solid_angle(&unit));
    }
    let mean = polygon_mean_direction(&unit);
    var cap = 1.0;
    for (var k = 0u; k < unit.n; k++) {
        cap = min(cap, dot(unit.v[k], mean));
    }
    return Seen(unit, mean, omega, cap);
}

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

// That rest taken constant over the polygon `seen`: its positive part's mean over the mean direction (weight 2)
// and the vertices (one each; the polygon can be large beside the receiver), its negative part
// at the mean direction alone, as far as the polygon is small (refined_negative_weight; at the
// vertices, which clipping lays on the horizon where the SG is largest beside the GGX, it
// followed the f32 rounding of their positions). The chain keeps each triangle's sum
// non-negative.
fn refined_rest(seen: ptr<function, Seen>, o_local: vec3f, f0: vec3f, alpha: f32, spec_h: vec3f, lobe: Sg) -> vec3f {
    let at_mean = refined_rest_at((*seen).mean, o_local, f0, alpha, spec_h, lobe);
    var positive = vec3f(0.0);
    for (var k = 0u; k < (*seen).unit.n; k++) {
        positive += max(refined_rest_at((*seen).unit.v[k], o_local, f0, alpha, spec_h, lobe), vec3f(0.0));
    }
    return refined_rest_over(at_mean, positive, (*seen).unit.n, (*seen).omega, lobe.sharpness);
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

// Whether the chain cuts a piece of a reflector triangle in four (interreflection.wgsl), seen
// as `seen`: when it is over REFINED_FULL_SOLID_ANGLE, where the refined form gives way to the
// paper's and the rests to nothing; or, for a receiver whose GGX is the SG `lobe` (`sg_glossy`:
// glossy and isotropic), when it is larger than half the lobe's core (solid angle 2π/λ) and
// reaches within three standard deviations 1/√λ of its axis, where the rest's negative part
// lies and refined_negative_weight leaves it out. Beside a wall both held the floor's light
// 0.66–1.62 of a quadrature's; cut to a few millimetres, 0.99–1.21 (docs/method.md §2.2).
fn refined_split(seen: ptr<function, Seen>, sg_glossy: bool, lobe: Sg) -> bool {
    let omega = (*seen).omega;
    if (omega > REFINED_FULL_SOLID_ANGLE) {
        return true;
    }
    let lambda = max(lobe.sharpness, 1e-4);
    if (!sg_glossy || omega <= PI / lambda) {
        return false;
    }
    let radius = acos(clamp((*seen).cap, -1.0, 1.0));
    return acos(clamp(dot(lobe.axis, (*seen).mean), -1.0, 1.0)) - radius < 3.0 * inverseSqrt(lambda);
}

// Child k of the triangle `piece` (in place), cut at its edges' midpoints: the corners' three
// (the child holding corner k), then the middle one.
fn refined_child(piece: ptr<function, Polygon>, k: u32) {
    let a = (*piece).v[0];
    let b = (*piece).v[1];
    let c = (*piece).v[2];
    let ab = 0.5 * (a + b);
    let bc = 0.5 * (b + c);
    let ca = 0.5 * (c + a);
    switch (k) {
        case 0u: { (*piece).v[1] = ab; (*piece).v[2] = ca; }
        case 1u: { (*piece).v[0] = ab; (*piece).v[2] = bc; }
        case 2u: { (*piece).v[0] = ca; (*piece).v[1] = bc; }
        default: { (*piece).v[0] = ab; (*piece).v[1] = bc; (*piece).v[2] = ca; }
    }
}

// Which child (refined_child) holds the point of barycentric weights `bary`: a corner's, where
// its weight is over one half, else the middle one.
fn refined_child_holding(bary: vec3f) -> u32 {
    if (bary.x >= 0.5) {
        return 0u;
    }
    if (bary.y >= 0.5) {
        return 1u;
    }
    if (bary.z >= 0.5) {
        return 2u;
    }
    return 3u;
}
