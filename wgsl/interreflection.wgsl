// #import bindings/scene
// #import bindings/derived
// #import frame
// #import polygon
// #import ltc
// #import sg
// #import sg_integrals
// #import ggx_ltc
// #import polygon_light
// #import consts
//
// One-bounce interreflection at a receiver point from one reflector triangle: the SG chain
// of docs/method.md §2 (the receiver pass, receiver.wgsl, sums it over the triangles).
// Mirrored in f64 by src/render/mirror/chain.rs.
//
// Per triangle T, the polygon T subtends is clipped to the receiver's hemisphere, then:
// - T's diffuse radiance L_d is a uniform polygonal light (polygon_light.wgsl): for the
//   diffuse receiver, the exact Lambert form factor; for the glossy receiver, the GGX BRDF
//   through its fitted LTC (Heitz et al. 2016, wgsl/ggx_ltc.wgsl) — no SG on this path;
// - T's glossy radiance, one SG per light, times the receiver's lobe: for the diffuse
//   receiver the clamped-cosine SG, for the glossy one the warped GGX lobe, whose smooth
//   factor F G / (4 n·o) is taken at the lobe's axis. Each product is one SG, integrated
//   over T by the chosen method.

// How the chain's SG integrals are computed (src/render/settings.rs `Mode`); each pipeline
// specialises SG_METHOD.
const SG_METHOD_LTC: u32 = 0u;    // the paper: one LTC per λ
const SG_METHOD_TAYLOR: u32 = 1u; // sgltc's `taylor` (`best`)
const SG_METHOD_EXACT: u32 = 2u;  // exact boundary integrals
const SG_METHOD: u32 = SG_METHOD_TAYLOR;

fn ir_sg_integral(lobe: Sg, poly: ptr<function, Polygon>) -> f32 {
    if (lobe.amplitude <= 0.0) {
        return 0.0;
    }
    var i: f32;
    switch (SG_METHOD) {
        case SG_METHOD_LTC: {
            i = sg_integral_ltc(lobe.sharpness, lobe.axis, poly);
        }
        case SG_METHOD_TAYLOR: {
            i = sg_integral_taylor(lobe.sharpness, lobe.axis, poly);
        }
        default: {
            i = sg_integral_exact(lobe.sharpness, lobe.axis, poly);
        }
    }
    return lobe.amplitude * i;
}

// What the chain needs of the receiver point, computed once per pixel: its BRDF lobes in
// its local frame (z = n).
struct Receiver {
    x: vec3f,
    n: vec3f,
    o_local: vec3f,
    albedo: vec3f,
    f0: vec3f,
    alpha: f32,
    glossy: bool,
    spec_lobe: Sg,
    spec_h: vec3f,
    cos_lobe: Sg,
}

fn ir_receiver(x: vec3f, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha: f32) -> Receiver {
    let n_o = max(dot(n, o), 1e-4);
    let o_local = frame_to_local(o, n);
    let up = vec3f(0.0, 0.0, 1.0);
    let spec_lobe = sg_warp_ndf(sg_ggx_ndf(up, alpha), o_local);
    let n_l = max(spec_lobe.axis.z, 1e-4);
    let h = normalize(spec_lobe.axis + o_local);
    let spec_h = brdf_schlick(f0, dot(h, o_local)) * (brdf_smith_g2(n_l, n_o, alpha) / (4.0 * n_o));
    let glossy = max(f0.r, max(f0.g, f0.b)) > 0.0;
    return Receiver(x, n, o_local, albedo, f0, alpha, glossy, spec_lobe, spec_h, sg_clamped_cosine(up));
}

// Radiance reflector triangle t sends to the receiver toward the viewer (t ≥
// frame.reflector_count: a cluster of the hierarchy, as its representative triangle).
fn ir_triangle(r: Receiver, t: u32) -> vec3f {
    let tri = reflectors[t];
    let x = r.x;
    let n = r.n;
    // A reflector lights only its front side, and never its own plane.
    if (dot(tri.normal_area.xyz, x - tri.v0.xyz) <= 1e-4) {
        return vec3f(0.0);
    }
    // x is in front of T, where T's counter-clockwise vertices look clockwise: listed in
    // reverse they wind counter-clockwise seen from outside the sphere around x.
    var p: Polygon;
    p.n = 3u;
    p.v[0] = frame_to_local(tri.v0.xyz - x, n);
    p.v[1] = frame_to_local(tri.v2.xyz - x, n);
    p.v[2] = frame_to_local(tri.v1.xyz - x, n);
    var q = polygon_clip(&p, true);
    if (q.n < 3u) {
        return vec3f(0.0);
    }
    var rad = radiance[t];
    // A cluster's representative sends its triangles' mean radiance scaled by v2.w, its
    // vector area over its own (src/render/hierarchy.rs): the power they send together.
    if (t >= frame.reflector_count) {
        rad.diffuse *= tri.v2.w;
        for (var l = 0u; l < MAX_LIGHTS; l++) {
            rad.lobes[l].amplitude *= tri.v2.w;
        }
    }
    // Diffuse part of T: a uniform polygonal light (polygon_light.wgsl).
    var c = polygon_light(rad.diffuse.rgb, &q, r.o_local, r.albedo, r.f0, r.alpha, r.glossy);
    // Glossy part of T: light arriving along ω left T along -ω.
    for (var l = 0u; l < frame.light_count; l++) {
        let lobe = rad.lobes[l];
        let amp = lobe.amplitude.rgb;
        if (max(amp.r, max(amp.g, amp.b)) <= 0.0) {
            continue;
        }
        let incoming = Sg(-frame_to_local(lobe.axis_sharpness.xyz, n), lobe.axis_sharpness.w, 1.0);
        c += amp * r.albedo * (ir_sg_integral(sg_product(incoming, r.cos_lobe), &q) / PI);
        if (r.glossy) {
            c += amp * r.spec_h * ir_sg_integral(sg_product(incoming, r.spec_lobe), &q);
        }
    }
    return c;
}
