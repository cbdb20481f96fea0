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

// What a cluster's representative (src/render/hierarchy.rs) sends toward x, as a factor on
// its triangles' mean radiance over its own area: its triangles of total area A show x the
// area f(w) = Σ A_t max(n_t·w, 0) = ½(Σ A_t |n_t·w| + S·w) (w the direction to x, S their
// vector area), with Σ A_t |n_t·w| ≈ √(A wᵀ(Σ A_t n_t n_tᵀ)w), that matrix taken symmetric
// about the normal (a share c along it, the rest across): exact for coplanar triangles and
// for two back to back. The representative shows x its own area times |n̄·w|, so the factor
// is f(w) / (area · |n̄·w|), kept within A / area so that the cut's bound holds
// (cull.wgsl).
//
// The triangles also spread in depth (variance σ² along the normal, normal_area.w) where
// the representative is flat, and the falloff with distance is convex, so they send more
// than it would: by 1 + 6 σ² cos²θ / d² to second order for the 1/d³ falloff of a receiver
// seeing them at grazing angles (what the panel field's floor sees; 1/d² would give 3).
fn ir_cluster_weight(tri: Reflector, x: vec3f) -> f32 {
    let to_x = x - (tri.v0.xyz + tri.v1.xyz + tri.v2.xyz) / 3.0;
    let d2 = max(dot(to_x, to_x), 1e-30);
    let cos_w = dot(tri.normal_area.xyz, to_x) * inverseSqrt(d2);
    let area = tri.v0.w;
    let c = tri.v1.w;
    let spread = sqrt(max(c * cos_w * cos_w + 0.5 * (1.0 - c) * (1.0 - cos_w * cos_w), 0.0));
    let shown = 0.5 * (area * spread + tri.v2.w * cos_w);
    let own = 0.5 * length(cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz));
    let depth = 1.0 + 6.0 * tri.normal_area.w * cos_w * cos_w / d2;
    return clamp(depth * shown / (own * max(abs(cos_w), 0.05)), 0.0, area / own);
}

// Radiance reflector triangle t sends to the receiver toward the viewer (t ≥
// frame.reflector_count: a cluster of the hierarchy, as its representative triangle).
fn ir_triangle(r: Receiver, t: u32) -> vec3f {
    let tri = reflectors[t];
    let x = r.x;
    let n = r.n;
    let side = dot(tri.normal_area.xyz, x - tri.v0.xyz);
    var weight = 1.0;
    if (t >= frame.reflector_count) {
        weight = ir_cluster_weight(tri, x);
        if (weight <= 0.0) {
            return vec3f(0.0);
        }
    } else if (side <= 1e-4) {
        // A reflector lights only its front side, and never its own plane.
        return vec3f(0.0);
    }
    // Seen from its front, T's counter-clockwise vertices look clockwise: listed in reverse
    // they wind counter-clockwise seen from outside the sphere around x (a representative
    // seen from behind is listed as it is).
    var p: Polygon;
    p.n = 3u;
    p.v[0] = frame_to_local(tri.v0.xyz - x, n);
    if (side > 0.0) {
        p.v[1] = frame_to_local(tri.v2.xyz - x, n);
        p.v[2] = frame_to_local(tri.v1.xyz - x, n);
    } else {
        p.v[1] = frame_to_local(tri.v1.xyz - x, n);
        p.v[2] = frame_to_local(tri.v2.xyz - x, n);
    }
    var q = polygon_clip(&p, true);
    if (q.n < 3u) {
        return vec3f(0.0);
    }
    var rad = radiance[t];
    if (weight != 1.0) {
        rad.diffuse *= weight;
        for (var l = 0u; l < MAX_LIGHTS; l++) {
            rad.lobes[l].amplitude *= weight;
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
