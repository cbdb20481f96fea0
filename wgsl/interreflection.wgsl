// #import bindings/scene
// #import bindings/derived
// #import frame
// #import polygon
// #import ltc
// #import sg
// #import sg_integrals
// #import ggx_ltc
// #import polygon_light
// #import refined
// #import broad
// #import asg
// #import asg_integrals
// #import material
// #import consts
// #import lobe_shadow
// #import reflector_rest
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
//   over T by the chosen method. In `best` and `exact` (REFINED) what a point light's true GGX
//   reflection sends beyond its SG joins the diffuse radiance as the reflector's rest
//   (reflector_rest.wgsl), and the lobe takes its shadow over its footprint (lobe_shadow.wgsl).
// Anisotropic lobes are ASGs (asg.wgsl; docs/method.md §5.7): an anisotropic receiver's GGX
// lobe is the ASG of its NDF warped through the Jacobian (it also stands for the GGX LTC on
// T's diffuse part), an anisotropic reflector's lobe arrives as an ASG, and a product with an
// ASG is the ASG of Laplace's method, integrated by the ASG table (`exact` mode too: there is
// no exact ASG integrator on the GPU).

// How the chain's SG integrals are computed (src/render/settings.rs `Mode`); each pipeline
// specialises SG_METHOD.
const SG_METHOD_LTC: u32 = 0u;    // the paper: one LTC per λ
const SG_METHOD_TAYLOR: u32 = 1u; // sgltc's `taylor` (`best`)
const SG_METHOD_EXACT: u32 = 2u;  // exact boundary integrals
const SG_METHOD: u32 = SG_METHOD_TAYLOR;
// Whether the receiver takes its GGX as its SG lobe plus the rest of the true GGX at each
// polygon's mean direction, and its Lambert term exactly over the reflector's lobes (`best`,
// `exact`); false for the paper's chain (`ltc`): the GGX LTC for a diffuse reflector, the
// cosine SG for a glossy one. docs/method.md §2.2.
const REFINED: bool = SG_METHOD != SG_METHOD_LTC;
// Whether the scene has anisotropic materials: the ASG paths below are compiled only then
// (src/render/passes/receiver.rs specialises it): untaken, they still cost llvmpipe 40%.
const ANISOTROPIC: bool = true;

// `prepared` is `poly` as sg_polygon prepares it, for the Taylor method.
fn ir_sg_integral(lobe: Sg, poly: ptr<function, Polygon>, prepared: ptr<function, SgPolygon>) -> f32 {
    if (lobe.amplitude <= 0.0) {
        return 0.0;
    }
    var i: f32;
    switch (SG_METHOD) {
        case SG_METHOD_LTC: {
            i = sg_integral_ltc(lobe.sharpness, lobe.axis, poly);
        }
        case SG_METHOD_TAYLOR: {
            i = sg_integral_taylor_prepared(lobe.sharpness, lobe.axis, prepared);
        }
        default: {
            i = sg_integral_exact(lobe.sharpness, lobe.axis, poly);
        }
    }
    return lobe.amplitude * i;
}

// An ASG integral over the polygon by the chosen method, times `amplitude`.
fn ir_asg_integral(lobe: Asg, amplitude: f32, poly: ptr<function, Polygon>) -> f32 {
    if (!(amplitude > 0.0)) {
        return 0.0;
    }
    if (SG_METHOD == SG_METHOD_LTC) {
        return amplitude * asg_integral_ltc(lobe.lambda, lobe.mu, lobe.x, lobe.z, poly);
    }
    return amplitude * asg_integral_taylor(lobe.lambda, lobe.mu, lobe.x, lobe.z, poly);
}

// The integral of a Laplace product (asg_product), zero when it has no lobe.
fn ir_product_integral(p: AsgResult, poly: ptr<function, Polygon>) -> f32 {
    if (!p.ok) {
        return 0.0;
    }
    return ir_asg_integral(p.lobe, p.amplitude, poly);
}

// What the chain needs of the receiver point, computed once per pixel: its BRDF lobes in
// its local frame (z = n). An anisotropic one's GGX lobe is `spec_asg` times
// `spec_asg_amplitude` (`aniso`), an isotropic one's `spec_lobe`.
struct Receiver {
    x: vec3f,
    n: vec3f,
    o_local: vec3f,
    albedo: vec3f,
    f0: vec3f,
    alpha: f32,
    glossy: bool,
    // Glossy and isotropic: its GGX is the warped SG spec_lobe, with a rest of its own (an
    // anisotropic one's is spec_asg, without).
    sg_glossy: bool,
    spec_lobe: Sg,
    spec_h: vec3f,
    cos_lobe: Sg,
    aniso: bool,
    spec_asg: Asg,
    spec_asg_amplitude: f32,
    // The coupled diffuse term (brdf.wgsl): its roughness, and albedo × its factor for the
    // view, ρ (1 − E(μ_o)) / (1 − Ē); each triangle adds its factor for light arriving.
    diffuse_alpha: f32,
    albedo_out: vec3f,
}

// The receiver of roughness alpha across the unit tangent t and alpha_t along it.
fn ir_receiver(x: vec3f, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha: f32, alpha_t: f32, t: vec3f) -> Receiver {
    let n_o = max(dot(n, o), 1e-4);
    let o_local = frame_to_local(o, n);
    let up = vec3f(0.0, 0.0, 1.0);
    let glossy = max(f0.r, max(f0.g, f0.b)) > 0.0;
    let spec_lobe = sg_warp_ndf(sg_ggx_ndf(up, alpha), o_local);
    let diffuse_alpha = sqrt(alpha * alpha_t);
    let albedo_out = albedo * brdf_diffuse_exitance(f0, diffuse_alpha, o_local.z);
    var r = Receiver(x, n, o_local, albedo, f0, alpha, glossy, glossy, spec_lobe, vec3f(0.0), sg_clamped_cosine(up), false,
        asg_new(up, vec3f(1.0, 0.0, 0.0), 1.0, 1.0), 0.0, diffuse_alpha, albedo_out);
    var axis = spec_lobe.axis;
    var g2 = 0.0;
    if (ANISOTROPIC && alpha_t != alpha) {
        let t_local = frame_to_local(t, n);
        let w = asg_warp_ndf(asg_ggx_ndf(up, t_local, alpha_t, alpha), o_local);
        r.aniso = true;
        r.sg_glossy = false;
        r.spec_asg = w.lobe;
        r.spec_asg_amplitude = select(0.0, asg_ggx_amplitude(alpha_t, alpha), w.ok);
        axis = w.lobe.z;
        let tf = brdf_tangent_frame(up, t_local);
        var l_t = axis * tf;
        l_t.z = max(l_t.z, 1e-4);
        g2 = brdf_smith_g1_aniso(l_t, alpha_t, alpha) * brdf_smith_g1_aniso(o_local * tf, alpha_t, alpha);
    } else {
        g2 = brdf_smith_g2(max(axis.z, 1e-4), n_o, alpha);
    }
    let h = normalize(axis + o_local);
    r.spec_h = brdf_schlick(f0, dot(h, o_local)) * (g2 / (4.0 * n_o));
    return r;
}

// One light's glossy lobe of a reflector arriving at the receiver (its local frame): what
// left along −ω arrives along ω. An SG (`sg`), or an ASG (`asg`) when is_asg.
struct Incoming {
    sg: Sg,
    asg: Asg,
    is_asg: bool,
}

// Whether a reflector's lobe arrives as an ASG (an anisotropic reflector's; ANISOTROPIC only).
fn ir_lobe_is_asg(lobe: Lobe) -> bool {
    return ANISOTROPIC && lobe.tangent_mu.w > 0.0;
}

fn ir_incoming(lobe: Lobe, n: vec3f) -> Incoming {
    let axis = -frame_to_local(lobe.axis_sharpness.xyz, n);
    let sg = Sg(axis, lobe.axis_sharpness.w, 1.0);
    if (ir_lobe_is_asg(lobe)) {
        let tangent = frame_to_local(lobe.tangent_mu.xyz, n);
        return Incoming(sg, asg_new(axis, tangent, lobe.axis_sharpness.w, lobe.tangent_mu.w), true);
    }
    return Incoming(sg, asg_new(vec3f(0.0, 0.0, 1.0), vec3f(1.0, 0.0, 0.0), 1.0, 1.0), false);
}

// One integral of a piece: an SG's, or (ANISOTROPIC, is_asg) a Laplace product of ASGs
// times `scale`. The piece takes all of its integrals through one call of ir_term_integral
// (ir_piece), as the triangle takes its pieces through one call of ir_piece.
struct Term {
    sg: Sg,
    asg: AsgResult,
    scale: f32,
    is_asg: bool,
}

fn ir_sg_term(sg: Sg) -> Term {
    return Term(sg, AsgResult(asg_new(vec3f(0.0, 0.0, 1.0), vec3f(1.0, 0.0, 0.0), 1.0, 1.0), 0.0, false), 0.0, false);
}

fn ir_asg_term(p: AsgResult, scale: f32) -> Term {
    return Term(Sg(vec3f(0.0, 0.0, 1.0), 1.0, 0.0), p, scale, true);
}

fn ir_term_integral(t: Term, q: ptr<function, Polygon>, prepared: ptr<function, SgPolygon>) -> f32 {
    if (ANISOTROPIC && t.is_asg) {
        return t.scale * ir_product_integral(t.asg, q);
    }
    return ir_sg_integral(t.sg, q, prepared);
}

// Incoming × the clamped-cosine SG.
fn ir_cosine_term(inc: Incoming, r: Receiver) -> Term {
    if (ANISOTROPIC && inc.is_asg) {
        return ir_asg_term(asg_product(asg_factor(inc.asg), asg_sg_factor(r.cos_lobe.axis, r.cos_lobe.sharpness)), r.cos_lobe.amplitude);
    }
    return ir_sg_term(sg_product(inc.sg, r.cos_lobe));
}

// Incoming × the receiver's GGX lobe (without spec_h).
fn ir_spec_term(inc: Incoming, r: Receiver) -> Term {
    if (ANISOTROPIC && r.aniso) {
        var other = asg_sg_factor(inc.sg.axis, inc.sg.sharpness);
        if (ANISOTROPIC && inc.is_asg) {
            other = asg_factor(inc.asg);
        }
        return ir_asg_term(asg_product(asg_factor(r.spec_asg), other), r.spec_asg_amplitude);
    }
    if (ANISOTROPIC && inc.is_asg) {
        return ir_asg_term(asg_product(asg_factor(inc.asg), asg_sg_factor(r.spec_lobe.axis, r.spec_lobe.sharpness)), r.spec_lobe.amplitude);
    }
    return ir_sg_term(sg_product(inc.sg, r.spec_lobe));
}

// What a cluster's representative (src/render/hierarchy.rs) sends toward x, as factors on its
// record (cluster.wgsl) over its own area. Its diffuse part is its triangles' mean radiance:
// the triangles of total area A show x the area f(w) = Σ A_t max(n_t·w, 0) = ½(Σ A_t |n_t·w|
// + S·w) (w the direction to x, S their vector area), with Σ A_t |n_t·w| ≈ √(A wᵀ(Σ A_t n_t
// n_tᵀ)w), that matrix taken symmetric about the normal (a share c along it, the rest across):
// exact for coplanar triangles and for two back to back. The representative shows x its own
// area times |n̄·w|, so the diffuse factor is f(w) / (area · |n̄·w|), kept within A / area so
// that the cut's bound holds (cull.wgsl). Its lobes are intensities, so their factor is
// 1 / (area · |n̄·w|) (`lobe`, times 1/area) on their intensity toward x (ir_cluster_lobe).
//
// The triangles also spread in depth (variance σ² along the normal, normal_area.w) where
// the representative is flat, and the falloff with distance is convex, so they send more
// than it would: by 1 + 6 σ² cos²θ / d² to second order for the 1/d³ falloff of a receiver
// seeing them at grazing angles (what the panel field's floor sees; 1/d² would give 3).
struct ClusterView {
    diffuse: f32,
    lobe: f32,
    own: f32,
    w: vec3f,
}

fn ir_cluster_view(tri: Reflector, x: vec3f) -> ClusterView {
    let to_x = x - (tri.v0.xyz + tri.v1.xyz + tri.v2.xyz) / 3.0;
    let d2 = max(dot(to_x, to_x), 1e-30);
    let cos_w = dot(tri.normal_area.xyz, to_x) * inverseSqrt(d2);
    let area = tri.v0.w;
    let c = tri.v1.w;
    let spread = sqrt(max(c * cos_w * cos_w + 0.5 * (1.0 - c) * (1.0 - cos_w * cos_w), 0.0));
    let shown = 0.5 * (area * spread + tri.v2.w * cos_w);
    let own = 0.5 * length(cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz));
    let depth = 1.0 + 6.0 * tri.normal_area.w * cos_w * cos_w / d2;
    let facing = max(abs(cos_w), 0.05);
    return ClusterView(clamp(depth * shown / (own * facing), 0.0, area / own), depth / facing, own, to_x * inverseSqrt(d2));
}

// A cluster's lobe l as an SG of radiance over its representative, seen as `view` says: its
// intensity toward x, amplitude (N̄·w)⁺ (cluster.wgsl), over the representative's projected
// area, kept within its Σ A_t peak_t over that area.
fn ir_cluster_lobe(l: Lobe, view: ClusterView) -> Lobe {
    let peak = max(l.amplitude.r, max(l.amplitude.g, l.amplitude.b));
    let shown = max(dot(l.tangent_mu.xyz, view.w), 0.0) * view.lobe;
    let k = min(shown, l.tangent_mu.w / max(peak, 1e-30)) / view.own;
    return Lobe(l.axis_sharpness, vec4f(l.amplitude.rgb * k, 0.0), vec4f(0.0));
}

// The rest of reflector triangle tri's point-light lobes (its radiance record `rad`;
// reflector_rest.wgsl) over the polygon it subtends at the receiver of normal n (its frame),
// seen as `seen`. An anisotropic lobe (an ASG) and an area light's widened one
// (amplitude.w 0: its light arrives over the emitter, not from the axis's mirror image) have
// none.
fn ir_reflector_rest(tri: Reflector, rad: ptr<function, ReflectorRadiance>, n: vec3f, seen: ptr<function, Seen>) -> vec3f {
    let m = materials[u32(tri.v0.w)];
    let nt = frame_to_local(tri.normal_area.xyz, n);
    var rest = vec3f(0.0);
    for (var l = 0u; l < frame.light_count; l++) {
        let lobe = (*rad).lobes[l];
        if (lobe.amplitude.w <= 0.0 || lobe.tangent_mu.w > 0.0) {
            continue;
        }
        let axis = frame_to_local(lobe.axis_sharpness.xyz, n);
        rest += reflector_rest(lobe.amplitude.rgb, axis, lobe.axis_sharpness.w, nt, m.f0.rgb, m.albedo_roughness.w, seen);
    }
    return rest;
}

// Splits an invocation may make over all its triangles: lavapipe ends an invocation's loops at
// 65535 iterations (receiver.wgsl), and each split adds up to three pieces. Past it, a piece is
// taken whole, as before there were splits.
const SPLIT_BUDGET: u32 = 48u;
var<private> ir_split_budget: u32 = SPLIT_BUDGET;

// Whether the receiver cuts a piece in four (refined_split) and has splits left for it.
// (No call within a short-circuit && or ||: naga 30's SPIR-V writer fails on those.)
fn ir_split(r: Receiver, seen: ptr<function, Seen>, depth: u32) -> bool {
    if (depth >= SPLIT_DEPTH || ir_split_budget == 0u) {
        return false;
    }
    return refined_split(seen, r.sg_glossy, r.spec_lobe);
}

// Radiance reflector triangle t sends to the receiver toward the viewer (t ≥
// frame.reflector_count: a cluster of the hierarchy, as its representative triangle). Refined,
// a triangle whose polygon is large, or small and across the receiver's GGX core, is taken
// piece by piece (refined_split): its radiance record stays the triangle's, and so do its
// lobes' shadows.
fn ir_triangle(r: Receiver, t: u32) -> vec3f {
    let tri = reflectors[t];
    let x = r.x;
    let n = r.n;
    let side = dot(tri.normal_area.xyz, x - tri.v0.xyz);
    let cluster = t >= frame.reflector_count;
    var view = ClusterView(1.0, 1.0, 1.0, vec3f(0.0, 0.0, 1.0));
    if (cluster) {
        view = ir_cluster_view(tri, x);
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
    if (max(p.v[0].z, max(p.v[1].z, p.v[2].z)) <= 0.0) {
        // Below the receiver's horizon (polygon_clip would leave nothing).
        return vec3f(0.0);
    }
    var rad = radiance[t];
    // A triangle has a lobe per light; a cluster up to CLUSTER_LOBES, whatever the lights.
    var lobes = frame.light_count;
    if (cluster) {
        rad.diffuse *= view.diffuse;
        for (var l = 0u; l < CLUSTER_LOBES; l++) {
            rad.lobes[l] = ir_cluster_lobe(rad.lobes[l], view);
        }
        lobes = CLUSTER_LOBES;
    } else {
        // The coupled diffuse term of T sends its mean radiance times its factor toward x (a
        // cluster's mean stands for its triangles' over all directions).
        let m = materials[u32(tri.v0.w)];
        let nt = tri.normal_area.xyz;
        let to_x = normalize(x - (tri.v0.xyz + tri.v1.xyz + tri.v2.xyz) / 3.0);
        rad.diffuse = vec4f(rad.diffuse.rgb * brdf_diffuse_exitance(m.f0.rgb, material_diffuse_alpha(m, nt), dot(nt, to_x)), 0.0);
    }
    // Each lobe's shadow over its footprint on the whole of T (at depth 0, below).
    var shadow: array<f32, MAX_LIGHTS>;
    // T's pieces depth first, without a stack: `path` holds a child index (2 bits) per level,
    // and depth 0 is T whole. (One call of each large function: lavapipe's compiler makes a
    // second inlined copy of ir_piece cost more than the splits themselves.)
    var c = vec3f(0.0);
    var path = 0u;
    var depth = 0u;
    loop {
        var piece = p;
        for (var d = 0u; d < depth; d++) {
            refined_child(&piece, (path >> (2u * (depth - 1u - d))) & 3u);
        }
        var pq = polygon_clip(&piece, true);
        var seen: Seen;
        if (pq.n >= 3u) {
            seen = refined_seen(&pq, REFINED);
        }
        if (depth == 0u) {
            for (var l = 0u; l < lobes; l++) {
                shadow[l] = 1.0;
                let lobe = rad.lobes[l];
                if (pq.n >= 3u && REFINED && !cluster && max(lobe.amplitude.r, max(lobe.amplitude.g, lobe.amplitude.b)) > 0.0) {
                    shadow[l] = lobe_shadow(tri, x, lobe.axis_sharpness.xyz, lobe.axis_sharpness.w, lobe.amplitude.w, l, seen.omega);
                }
            }
        }
        if (pq.n >= 3u) {
            var split = false;
            if (REFINED && !cluster) {
                split = ir_split(r, &seen, depth);
            }
            if (split) {
                ir_split_budget -= 1u;
                path = path << 2u;
                depth += 1u;
                continue;
            }
            c += ir_piece(r, tri, &rad, lobes, &shadow, &pq, &seen, cluster);
        }
        // The next piece: up past last children, then the next sibling.
        while (depth > 0u && (path & 3u) == 3u) {
            path = path >> 2u;
            depth -= 1u;
        }
        if (depth == 0u) {
            break;
        }
        path += 1u;
    }
    // The rest is signed (refined.wgsl): taken constant over a piece, it may take more than
    // the SG core gave; the triangle's sum is kept non-negative.
    return max(c, vec3f(0.0));
}

// Most integrals a piece takes: its receiver's GGX lobe, and two per lobe.
const MAX_PIECE_TERMS: u32 = 2u * MAX_LIGHTS + 1u;

// What one piece of reflector triangle tri (its clipped polygon q, seen as `seen` says) sends
// to the receiver, from tri's radiance record `rad` with its first `lobes` lobes and their
// shadows over their footprints.
fn ir_piece(r: Receiver, tri: Reflector, rad: ptr<function, ReflectorRadiance>, lobes: u32, shadow: ptr<function, array<f32, MAX_LIGHTS>>, q: ptr<function, Polygon>, seen: ptr<function, Seen>, cluster: bool) -> vec3f {
    let n = r.n;
    let mean = (*seen).mean;
    let omega = (*seen).omega;
    // What varies slowly over the piece is taken at the mean direction of q: the receiver's
    // coupled diffuse term, and (REFINED) what its GGX is beyond its SG lobe.
    let cos_c = max(mean.z, 0.0);
    let albedo = brdf_coupled_albedo(r.albedo_out, r.f0, r.diffuse_alpha, cos_c);
    var refined = 0.0;
    if (REFINED) {
        refined = select(refined_weight(omega), 0.0, ANISOTROPIC && r.aniso);
    }
    let rest_weight = refined_weight(omega);
    var diffuse = (*rad).diffuse.rgb;
    if (REFINED && !cluster && rest_weight > 0.0) {
        // What T's GGX sends beyond its SG lobes, as uniform radiance over q: as far as q is
        // small enough for it to be constant there (beside a wall, the tails at q's vertices
        // sent a floor point at the wall's foot 5.6 times its light).
        diffuse += rest_weight * ir_reflector_rest(tri, rad, n, seen);
    }
    var rest = vec3f(0.0);
    if (refined > 0.0 && r.glossy) {
        rest = refined_rest(seen, r.o_local, r.f0, r.alpha, r.spec_h, r.spec_lobe);
    }
    var c = vec3f(0.0);
    // The SG integral of the receiver's GGX lobe over T's diffuse part (refined, glossy), to
    // be weighed in below with the lobes' integrals.
    var spec_weight = vec3f(0.0);
    // q prepared once for all its SG integrals (sg_polygon: its unit directions, solid angle
    // and first moment); its first moment's z over π is its form factor, which both forms of
    // T's diffuse part take (one computation: on llvmpipe the branch a piece does not take
    // costs as much as the one it takes).
    var prepared = sg_polygon(q);
    let ff = prepared.moment.z / PI;
    if (refined > 0.0) {
        // Diffuse part of T: Lambert exactly (the form factor), GGX as its SG lobe plus the
        // rest, constant over q per unit cosine.
        var d = albedo * ff;
        if (r.glossy) {
            spec_weight = refined * diffuse * r.spec_h;
            d += rest * (PI * ff / max(cos_c, 1e-4));
        }
        c = refined * diffuse * d;
    }
    if (refined < 1.0) {
        // The paper's chain: the diffuse part of T a uniform polygonal light through the
        // receiver's Lambert lobe and its GGX LTC (polygon_light.wgsl); for an anisotropic
        // receiver, its GGX part through the receiver's ASG lobe.
        var d = polygon_light(diffuse, q, ff, r.o_local, albedo, r.f0, r.alpha, r.sg_glossy);
        if (ANISOTROPIC && r.glossy && r.aniso) {
            d += diffuse * r.spec_h * ir_asg_integral(r.spec_asg, r.spec_asg_amplitude, q);
        }
        c += (1.0 - refined) * d;
    }
    // The Lambert term through the cosine SG (the paper's); refined, the true cosine and the
    // GGX's rest at the mean direction in its place, as that SG's value there scales them (the
    // product's integral is better conditioned than the lobe's own, whose axis may lie below
    // the horizon, where q is clipped). The same for every lobe.
    let per_cosine_sg = (albedo * (cos_c / PI) + rest) / sg_eval(r.cos_lobe, mean);
    // Term 0 is that GGX lobe; then, per lobe l of T, its product with the receiver's cosine SG
    // (2l + 1) and with its GGX lobe (2l + 2): the glossy part of T, light arriving along ω
    // that left T along −ω. The terms that carry weight are picked first and only they are
    // integrated: on a SIMD CPU adapter (llvmpipe) an iteration skipped by `continue` still
    // costs its whole body, an integral, where a shorter loop costs nothing (a diffuse
    // receiver needs one integral a lobe, not three). Refined, a term whose SG is below
    // e^-SG_NEGLIGIBLE of its amplitude all over q is left out too (sg_negligible_in_cap, for
    // the cap about q's mean that holds it): 43% of the default scene's integrals at 64×48.
    // A picked term is built again from its index below rather than stored: an array of
    // Terms made llvmpipe's frame 24% slower.
    var picked: array<u32, MAX_PIECE_TERMS>;
    var weights: array<vec3f, MAX_PIECE_TERMS>;
    var count = 0u;
    for (var k = 0u; k < 2u * lobes + 1u; k++) {
        var weight = spec_weight;
        var term = ir_sg_term(r.spec_lobe);
        if (k > 0u) {
            let l = (k - 1u) / 2u;
            let lobe = (*rad).lobes[l];
            let amp = lobe.amplitude.rgb * (*shadow)[l];
            let incoming = ir_incoming(lobe, n);
            if (k % 2u == 1u) {
                let w = select(refined, 0.0, ir_lobe_is_asg(lobe));
                weight = amp * (w * per_cosine_sg + (1.0 - w) * albedo / PI);
                term = ir_cosine_term(incoming, r);
            } else {
                weight = select(vec3f(0.0), amp * r.spec_h, r.glossy);
                term = ir_spec_term(incoming, r);
            }
            weight = select(vec3f(0.0), weight, max(amp.r, max(amp.g, amp.b)) > 0.0);
        }
        let far = sg_negligible_in_cap(term.sg, mean, (*seen).cap);
        let negligible = REFINED && !term.is_asg && far;
        if (any(weight != vec3f(0.0)) && !negligible) {
            picked[count] = k;
            weights[count] = weight;
            count++;
        }
    }
    for (var j = 0u; j < count; j++) {
        let k = picked[j];
        var term = ir_sg_term(r.spec_lobe);
        if (k > 0u) {
            let incoming = ir_incoming((*rad).lobes[(k - 1u) / 2u], n);
            if (k % 2u == 1u) {
                term = ir_cosine_term(incoming, r);
            } else {
                term = ir_spec_term(incoming, r);
            }
        }
        c += weights[j] * ir_term_integral(term, q, &prepared);
    }
    return c;
}
