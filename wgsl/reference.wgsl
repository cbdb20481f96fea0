// #import bindings/scene
// #import brdf_coupled
// #import shadow
// #import sg
// #import frame
// #import ggx_table
// #import polygon_light
// #import refined
// #import material
// #import broad
// #import occlusion
// #import lobe_shadow
// #import reflector_rest
//
// Monte Carlo reference of the one-bounce interreflection, with the true BRDFs and no SGs:
// points y on the reflector triangles, each lit directly (with its shadow) and reflecting
// toward x. Between reflector and receiver, the SG chain's assumption (none: reflectors light
// receivers through anything), or with frame.reference_visibility a ray cast through the
// scene's hierarchy for each sample (occlusion.wgsl).
//
// For the error budget (`sgltc error-budget`, docs/method.md §2.7) the reference can make
// any of the SG chain's approximations, chosen by the bits of `frame.reference_approx`, each
// one evaluated pointwise in the same integrand (so the sum of them all converges to the
// `exact` mode's image, and none of them to the true reference).

// The reflector's radiance and glossy lobe are its centroid's, over the whole triangle.
const REF_APPROX_CONSTANT: u32 = 1u;
// The reflector's glossy lobe as the chain's SG (warped NDF SG), smooth factor per direction,
// plus the chain's rest of it (`best`, `exact`: reflector_rest.wgsl, ref_reflector_rest).
const REF_APPROX_REFLECTOR_SG: u32 = 2u;
// With REF_APPROX_REFLECTOR_SG: the smooth factor F·G/(4 cos) at the lobe's axis.
const REF_APPROX_REFLECTOR_AXIS: u32 = 4u;
// The receiver's lobes for the reflector's glossy part as the chain has them: the refined
// receiver's (ref_refined: Lambert and the GGX's rest at the mean direction, the warped NDF SG
// with its factor at the axis), or beside the receiver the paper's (cosine SG, warped NDF SG,
// the smooth factor per direction).
const REF_APPROX_RECEIVER_SG: u32 = 8u;
// With REF_APPROX_RECEIVER_SG: the receiver's smooth factor at its lobe's axis.
const REF_APPROX_RECEIVER_AXIS: u32 = 16u;
// The receiver's GGX for the reflector's diffuse part as the chain has it: the refined
// receiver's SG lobe plus its rest, or beside the receiver the fitted LTC table.
const REF_APPROX_RECEIVER_LTC: u32 = 32u;

fn ref_approx(bit: u32) -> bool {
    return (frame.reference_approx & bit) != 0u;
}

// Radiance a reflector point sends along one direction, in the two parts the chain treats
// differently.
struct RefReflected {
    diffuse: vec3f,
    glossy: vec3f,
}

// PCG hash (Jarzynski & Olano 2020).
fn ref_hash(v: u32) -> u32 {
    let state = v * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

fn ref_uniform(seed: ptr<function, u32>) -> f32 {
    *seed = ref_hash(*seed);
    return f32(*seed >> 8u) * (1.0 / 16777216.0);
}

fn ref_pick_triangle(u: f32) -> u32 {
    var lo = 0u;
    var hi = frame.reflector_count - 1u;
    while (lo < hi) {
        let mid = (lo + hi) / 2u;
        if (reflector_cdf[mid] < u) {
            lo = mid + 1u;
        } else {
            hi = mid;
        }
    }
    return lo;
}

// Arvo's uniform sampling of the spherical triangle (a, b, c) (unit vectors; SIGGRAPH 1995).
fn ref_sample_spherical_triangle(a: vec3f, b: vec3f, c: vec3f, area: f32, u1: f32, u2: f32) -> vec3f {
    let nab = normalize(cross(a, b));
    let nac = normalize(cross(a, c));
    let cos_alpha = clamp(dot(nab, nac), -1.0, 1.0);
    let alpha = acos(cos_alpha);
    let sin_alpha = sin(alpha);
    let sub = area * u1;
    let s = sin(sub - alpha);
    let t = cos(sub - alpha);
    let u = t - cos_alpha;
    let v = s + sin_alpha * dot(a, b);
    let q = clamp(((v * t - u * s) * cos_alpha - v) / ((v * s + u * t) * sin_alpha), -1.0, 1.0);
    let c_hat = q * a + sqrt(max(1.0 - q * q, 0.0)) * normalize(c - dot(c, a) * a);
    let z = 1.0 - u2 * (1.0 - dot(c_hat, b));
    return z * b + sqrt(max(1.0 - z * z, 0.0)) * normalize(c_hat - dot(c_hat, b) * b);
}

// The glossy radiance that reflector point y (normal nt, material m) sends along v when lit
// from l with irradiance e per unit cos (e n·l the irradiance): the true GGX, or the chain's
// SG lobe (radiance.wgsl), widened to sharpness λλ_e/(λ + λ_e) when lambda_e > 0. The true
// GGX is anisotropic for an anisotropic material; the chain's approximations are isotropic
// (the error budget refuses anisotropic scenes).
fn ref_glossy(nt: vec3f, l: vec3f, v: vec3f, m: Material, e: vec3f, lambda_e: f32) -> vec3f {
    let alpha = m.albedo_roughness.w;
    let n_l = dot(nt, l);
    let n_v = dot(nt, v);
    if (n_l <= 0.0 || n_v <= 0.0) {
        return vec3f(0.0);
    }
    let h = normalize(l + v);
    // F G2 / (4 n·v): with D, e n·l f_spec = e D F G2 / (4 n·v).
    var fg = brdf_schlick(m.f0.rgb, dot(h, v)) * brdf_smith_g2(n_l, n_v, alpha) / (4.0 * n_v);
    if (!ref_approx(REF_APPROX_REFLECTOR_SG)) {
        let an = material_aniso(m, nt);
        if (an.on) {
            let tf = brdf_tangent_frame(nt, an.t);
            let g = brdf_smith_g1_aniso(l * tf, an.alpha_t, alpha) * brdf_smith_g1_aniso(v * tf, an.alpha_t, alpha);
            return e * brdf_ggx_d_aniso(h * tf, an.alpha_t, alpha) * brdf_schlick(m.f0.rgb, dot(h, v)) * g / (4.0 * n_v);
        }
        return e * brdf_ggx_d(max(dot(nt, h), 0.0), alpha) * fg;
    }
    var lobe = sg_warp_ndf(sg_ggx_ndf(nt, alpha), l);
    if (lambda_e > 0.0) {
        let sharpness = lobe.sharpness * lambda_e / (lobe.sharpness + lambda_e);
        lobe.amplitude *= sharpness / lobe.sharpness;
        lobe.sharpness = sharpness;
    }
    if (ref_approx(REF_APPROX_REFLECTOR_AXIS)) {
        let cos_l = max(n_l, 1e-3);
        fg = brdf_schlick(m.f0.rgb, cos_l) * brdf_smith_g2(cos_l, cos_l, alpha) / (4.0 * cos_l);
    }
    return e * (lobe.amplitude * exp(lobe.sharpness * (dot(lobe.axis, v) - 1.0))) * fg;
}

// The reflector's coupled diffuse albedo (brdf.wgsl) for light arriving at cos_i and leaving
// along v.
fn ref_diffuse(m: Material, nt: vec3f, cos_i: f32, v: vec3f) -> vec3f {
    let kd = brdf_diffuse_coupling(m.f0.rgb, material_diffuse_alpha(m, nt), cos_i, dot(nt, v));
    return m.albedo_roughness.rgb * kd;
}

// Radiance leaving reflector point y (normal nt, material m) toward direction -w:
// its direct lighting through its true BRDF (or the chain's lobe, see ref_glossy).
// With `whole` (REF_APPROX_CONSTANT: y is the centroid of reflector triangle t) each light's
// shadow is the triangle's mean, as the radiance pass takes it, and a point light's glossy
// part takes it over the lobe's footprint seen from receiver point x as the refined chain
// does (lobe_shadow.wgsl; omega the solid angle of t clipped to x's hemisphere).
fn ref_reflected(y: vec3f, nt: vec3f, w: vec3f, m: Material, t: u32, whole: bool, x: vec3f, omega: f32, seed: ptr<function, u32>) -> RefReflected {
    var out = RefReflected(vec3f(0.0), vec3f(0.0));
    for (var i = 0u; i < frame.light_count; i++) {
        let lp = lights[i].position.xyz;
        if (lights[i].area.x != 0u) {
            let a = ref_area_light(i, y, nt, w, m, ref_visibility(i, y, nt, t, whole), seed);
            out.diffuse += a.diffuse;
            out.glossy += a.glossy;
            continue;
        }
        let dl = lp - y;
        let dl2 = dot(dl, dl);
        let l = dl * inverseSqrt(dl2);
        let n_l = dot(nt, l);
        if (n_l <= 0.0) {
            continue;
        }
        let vis = ref_visibility(i, y, nt, t, whole);
        let e = vis * lights[i].intensity.rgb / dl2;
        out.diffuse += e * ref_diffuse(m, nt, n_l, -w) * (n_l / PI);
        var glossy = ref_glossy(nt, l, -w, m, e, 0.0);
        if (whole) {
            let lobe = sg_warp_ndf(sg_ggx_ndf(nt, m.albedo_roughness.w), l);
            glossy *= lobe_shadow(reflectors[t], x, lobe.axis, lobe.sharpness, vis, i, omega);
        }
        out.glossy += glossy;
    }
    return out;
}

// Light i's shadow at reflector point y, or with `whole` reflector triangle t's mean.
fn ref_visibility(i: u32, y: vec3f, nt: vec3f, t: u32, whole: bool) -> f32 {
    let lp = lights[i].position.xyz;
    if (whole) {
        let tri = reflectors[t];
        return shadow_visibility_triangle(i, lp, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, nt, frame.shadow_bias);
    }
    return shadow_visibility(i, lp, y, nt, frame.shadow_bias);
}

// One sample of what area light i sends from y toward -w: a point on the light, its triangle
// chosen by area, then uniform on it; shadowed like the SG chain (the cube map drawn from the
// light's centroid). With REF_APPROX_REFLECTOR_SG the glossy part is the chain's widened lobe
// toward the light's centroid instead (the diffuse part stays the sample's: same mean).
fn ref_area_light(i: u32, y: vec3f, nt: vec3f, w: vec3f, m: Material, vis: f32, seed: ptr<function, u32>) -> RefReflected {
    let light = lights[i];
    var total = 0.0;
    for (var t = light.area.y; t < light.area.y + light.area.z; t++) {
        let e = emitters[t];
        total += 0.5 * length(cross(e.v1.xyz - e.v0.xyz, e.v2.xyz - e.v0.xyz));
    }
    let pick = ref_uniform(seed) * total;
    let u1 = ref_uniform(seed);
    let u2 = ref_uniform(seed);
    var run = 0.0;
    var chosen = light.area.y;
    for (var t = light.area.y; t < light.area.y + light.area.z; t++) {
        let e = emitters[t];
        run += 0.5 * length(cross(e.v1.xyz - e.v0.xyz, e.v2.xyz - e.v0.xyz));
        chosen = t;
        if (run >= pick) {
            break;
        }
    }
    var out = RefReflected(vec3f(0.0), vec3f(0.0));
    if (vis <= 0.0) {
        return out;
    }
    let e = emitters[chosen];
    let r1 = sqrt(u1);
    let p = e.v0.xyz * (1.0 - r1) + e.v1.xyz * (r1 * (1.0 - u2)) + e.v2.xyz * (r1 * u2);
    let ne = normalize(cross(e.v1.xyz - e.v0.xyz, e.v2.xyz - e.v0.xyz));
    let d = p - y;
    let d2 = max(dot(d, d), 1e-12);
    let l = d * inverseSqrt(d2);
    let cos_e = -dot(ne, l);
    let n_l = dot(nt, l);
    if (n_l > 0.0 && cos_e > 0.0) {
        // Irradiance per unit cos from this sample: L_e cos_e / d² / pdf.
        let per_cos = vis * light.intensity.rgb * (cos_e / d2 * total);
        out.diffuse = per_cos * ref_diffuse(m, nt, n_l, -w) * (n_l / PI);
        out.glossy = ref_glossy(nt, l, -w, m, per_cos, 0.0);
    }
    if (ref_approx(REF_APPROX_REFLECTOR_SG)) {
        let a = emitter_irradiance(i, y, nt);
        let lc = normalize(light.position.xyz - y);
        let cos_l = max(dot(nt, lc), 1e-3);
        out.glossy = ref_glossy(nt, lc, -w, m, vis * a.rgb / cos_l, 2.0 * PI / max(a.w, 1e-6));
    }
    return out;
}

// The piece of reflector triangle t that holds its point y, as the chain cuts the triangle for
// the receiver at x (normal n, view o, F0 f0, roughness alpha; refined_split), seen from x in
// n's frame: the chain's splits taken as if they never ran out (ir_triangle's SPLIT_BUDGET).
// Empty (unit.n = 0) when x does not see it.
fn ref_piece(t: u32, y: vec3f, x: vec3f, n: vec3f, o: vec3f, f0: vec3f, alpha: f32) -> Seen {
    let tri = reflectors[t];
    var corners: Polygon;
    corners.n = 3u;
    corners.v[0] = tri.v0.xyz;
    corners.v[1] = tri.v1.xyz;
    corners.v[2] = tri.v2.xyz;
    var seen: Seen;
    let sg_glossy = max(f0.r, max(f0.g, f0.b)) > 0.0;
    let lobe = sg_warp_ndf(sg_ggx_ndf(vec3f(0.0, 0.0, 1.0), alpha), frame_to_local(o, n));
    for (var depth = 0u; depth <= SPLIT_DEPTH; depth++) {
        var q = front_triangle(corners.v[0], corners.v[1], corners.v[2], x, n);
        if (q.n < 3u) {
            seen.unit.n = 0u;
            break;
        }
        seen = refined_seen(&q, true);
        if (depth == SPLIT_DEPTH || !refined_split(&seen, sg_glossy, lobe)) {
            break;
        }
        let bary = lobe_shadow_barycentric(y, corners.v[0], corners.v[1], corners.v[2]);
        refined_child(&corners, refined_child_holding(bary));
    }
    return seen;
}

// What the refined receiver (interreflection.wgsl, `best` and `exact`) takes constant over the
// piece of a reflector triangle that holds the sample (ref_piece): its coupled diffuse albedo
// and its GGX's rest beyond the SG lobe, at the clipped polygon's mean direction (`rest`
// averaged as ir_triangle does); `weight` the refined form's share, as the chain blends it with
// the paper's by the polygon's solid angle.
struct RefRefined {
    weight: f32,
    cos_c: f32,
    albedo: vec3f,
    rest: vec3f,
}

fn ref_refined(piece: ptr<function, Seen>, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha: f32) -> RefRefined {
    var out = RefRefined(0.0, 0.0, vec3f(0.0), vec3f(0.0));
    if ((*piece).unit.n < 3u) {
        return out;
    }
    out.weight = refined_weight((*piece).omega);
    out.cos_c = max((*piece).mean.z, 0.0);
    let o_local = frame_to_local(o, n);
    let n_o = max(o_local.z, 1e-4);
    out.albedo = brdf_coupled_albedo(albedo * brdf_diffuse_exitance(f0, alpha, o_local.z), f0, alpha, out.cos_c);
    if (max(f0.r, max(f0.g, f0.b)) > 0.0) {
        let up = vec3f(0.0, 0.0, 1.0);
        let lobe = sg_warp_ndf(sg_ggx_ndf(up, alpha), o_local);
        let h = normalize(lobe.axis + o_local);
        let spec_h = brdf_schlick(f0, dot(h, o_local)) * (brdf_smith_g2(max(lobe.axis.z, 1e-4), n_o, alpha) / (4.0 * n_o));
        out.rest = refined_rest(piece, o_local, f0, alpha, spec_h, lobe);
    }
    return out;
}

// The receiver's BRDF · cos for light from w: exact, or as the chain weighs the reflector's
// diffuse part (`for_glossy` false: Lambert exact, GGX through the LTC table, or for the
// refined receiver its SG lobe plus the rest per unit cosine) or its glossy part (`for_glossy`
// true: cosine SG and warped NDF SG, or for the refined receiver the Lambert term and the rest
// at the mean direction and the warped NDF SG).
fn ref_receiver(n: vec3f, w: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha: f32, for_glossy: bool, refined: RefRefined) -> vec3f {
    let sg = select(ref_approx(REF_APPROX_RECEIVER_LTC), ref_approx(REF_APPROX_RECEIVER_SG), for_glossy);
    if (!sg) {
        return brdf_eval_cos(n, w, o, albedo, f0, alpha);
    }
    let n_w = dot(n, w);
    let n_o = max(dot(n, o), 1e-4);
    if (n_w <= 0.0 || dot(n, o) <= 0.0) {
        return vec3f(0.0);
    }
    let glossy = max(f0.r, max(f0.g, f0.b)) > 0.0;
    let kd = albedo * brdf_diffuse_coupling(f0, alpha, n_w, n_o);
    let lobe = sg_warp_ndf(sg_ggx_ndf(n, alpha), o);
    var fine = vec3f(0.0);
    if (refined.weight > 0.0) {
        var spec = vec3f(0.0);
        if (glossy) {
            let h = normalize(lobe.axis + o);
            let spec_h = brdf_schlick(f0, dot(h, o)) * (brdf_smith_g2(max(dot(lobe.axis, n), 1e-4), n_o, alpha) / (4.0 * n_o));
            spec = spec_h * sg_eval(lobe, w);
        }
        if (!for_glossy) {
            fine = refined.albedo * (n_w / PI) + spec + refined.rest * (n_w / max(refined.cos_c, 1e-4));
        } else {
            fine = refined.albedo * (refined.cos_c / PI) + spec + refined.rest;
        }
        if (refined.weight >= 1.0) {
            return fine;
        }
    }
    return refined.weight * fine + (1.0 - refined.weight) * ref_receiver_paper(n, w, o, kd, f0, alpha, for_glossy);
}

// The paper's receiver for ref_receiver (n·w > 0, n·o > 0; kd the coupled diffuse albedo).
fn ref_receiver_paper(n: vec3f, w: vec3f, o: vec3f, kd: vec3f, f0: vec3f, alpha: f32, for_glossy: bool) -> vec3f {
    let n_w = dot(n, w);
    let n_o = max(dot(n, o), 1e-4);
    let glossy = max(f0.r, max(f0.g, f0.b)) > 0.0;
    let lobe = sg_warp_ndf(sg_ggx_ndf(n, alpha), o);
    if (!for_glossy) {
        var spec = vec3f(0.0);
        if (glossy) {
            let o_local = frame_to_local(o, n);
            let w_local = frame_to_local(w, n);
            let r = length(o_local.xy);
            let cs = select(vec2f(1.0, 0.0), o_local.xy / r, r > 0.0);
            let v = vec3f(cs.x * w_local.x + cs.y * w_local.y, cs.x * w_local.y - cs.y * w_local.x, w_local.z);
            let t = ggx_table_lookup(alpha, o_local.z);
            let mv = vec3f(t.minv.x * v.x + t.minv.y * v.z, v.y, t.minv.z * v.x + t.minv.w * v.z);
            let det = t.minv.x * t.minv.w - t.minv.y * t.minv.z;
            let l2 = dot(mv, mv);
            let density = select(0.0, mv.z * det / (PI * l2 * l2), mv.z > 0.0);
            spec = (f0 * (t.scale.x - t.scale.y) + vec3f(brdf_f90(f0) * t.scale.y)) * density;
        }
        return kd * (n_w / PI) + spec;
    }
    let cos_lobe = sg_clamped_cosine(n);
    var c = kd / PI * (cos_lobe.amplitude * exp(cos_lobe.sharpness * (n_w - 1.0)));
    if (glossy) {
        var fg: vec3f;
        if (ref_approx(REF_APPROX_RECEIVER_AXIS)) {
            let n_l = max(dot(lobe.axis, n), 1e-4);
            let h = normalize(lobe.axis + o);
            fg = brdf_schlick(f0, dot(h, o)) * (brdf_smith_g2(n_l, n_o, alpha) / (4.0 * n_o));
        } else {
            let h = normalize(w + o);
            fg = brdf_schlick(f0, dot(h, o)) * (brdf_smith_g2(n_w, n_o, alpha) / (4.0 * n_o));
        }
        c += fg * (lobe.amplitude * exp(lobe.sharpness * (dot(lobe.axis, w) - 1.0)));
    }
    return c;
}

// The integrand in solid angle: what reflector triangle t sends to x along -w from its point
// y, through the receiver's BRDF · cos.
fn ref_integrand(t: u32, y: vec3f, x: vec3f, n: vec3f, o: vec3f, w: vec3f, albedo: vec3f, f0: vec3f, alpha: f32, aniso: vec4f, seed: ptr<function, u32>) -> vec3f {
    let tri = reflectors[t];
    var at = y;
    var omega = 0.0;
    if (ref_approx(REF_APPROX_CONSTANT)) {
        at = (tri.v0.xyz + tri.v1.xyz + tri.v2.xyz) / 3.0;
        var q = front_triangle(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, x, n);
        if (q.n >= 3u) {
            omega = refined_seen(&q, true).omega;
        }
    }
    var r = ref_reflected(at, tri.normal_area.xyz, w, materials[u32(tri.v0.w)], t, ref_approx(REF_APPROX_CONSTANT), x, omega, seed);
    // The piece of t holding y, as the chain cuts t, for the rests and the refined receiver.
    var piece: Seen;
    if (ref_approx(REF_APPROX_REFLECTOR_SG | REF_APPROX_RECEIVER_SG | REF_APPROX_RECEIVER_LTC)) {
        piece = ref_piece(t, y, x, n, o, f0, alpha);
    }
    if (ref_approx(REF_APPROX_REFLECTOR_SG)) {
        r.diffuse += ref_reflector_rest(t, &piece, at, n, ref_approx(REF_APPROX_CONSTANT));
    }
    if (frame.reference_approx == 0u) {
        return (r.diffuse + r.glossy) * brdf_eval_cos_aniso(brdf_tangent_frame(n, aniso.xyz), w, o, albedo, f0, aniso.w, alpha);
    }
    // The chain's refined receiver (`best`, `exact`), for the receiver approximations.
    var refined = RefRefined(0.0, 0.0, vec3f(0.0), vec3f(0.0));
    if (ref_approx(REF_APPROX_RECEIVER_SG | REF_APPROX_RECEIVER_LTC)) {
        refined = ref_refined(&piece, n, o, albedo, f0, alpha);
    }
    return r.diffuse * ref_receiver(n, w, o, albedo, f0, alpha, false, refined)
        + r.glossy * ref_receiver(n, w, o, albedo, f0, alpha, true, refined);
}

// The rest the chain adds to reflector triangle t's point-light lobes, as it takes them at
// reflector point `at` (ir_reflector_rest in interreflection.wgsl): the GGX beyond the SG
// lobe with its smooth factor at the axis, uniform radiance over t's piece `piece` (ref_piece)
// as the receiver (normal n) sees it, as far as the piece's polygon is small there. `whole`:
// the light's shadow is t's mean.
fn ref_reflector_rest(t: u32, piece: ptr<function, Seen>, at: vec3f, n: vec3f, whole: bool) -> vec3f {
    let tri = reflectors[t];
    let m = materials[u32(tri.v0.w)];
    let nt = tri.normal_area.xyz;
    if ((*piece).unit.n < 3u || material_aniso(m, nt).on) {
        return vec3f(0.0);
    }
    let alpha = m.albedo_roughness.w;
    var rest = vec3f(0.0);
    for (var i = 0u; i < frame.light_count; i++) {
        if (lights[i].area.x != 0u) {
            continue;
        }
        let dl = lights[i].position.xyz - at;
        let dl2 = dot(dl, dl);
        let l = dl * inverseSqrt(dl2);
        let n_l = dot(nt, l);
        if (n_l <= 0.0) {
            continue;
        }
        let e = ref_visibility(i, at, nt, t, whole) * lights[i].intensity.rgb / dl2;
        let lobe = sg_warp_ndf(sg_ggx_ndf(nt, alpha), l);
        let cos_l = max(n_l, 1e-3);
        let amplitude = e * lobe.amplitude * brdf_schlick(m.f0.rgb, cos_l) * (brdf_smith_g2(cos_l, cos_l, alpha) / (4.0 * cos_l));
        rest += reflector_rest(amplitude, frame_to_local(lobe.axis, n), lobe.sharpness, frame_to_local(nt, n), m.f0.rgb, alpha, piece);
    }
    return refined_weight((*piece).omega) * rest;
}

// The solid angle of the spherical triangle of unit vectors a, b, c (Van Oosterom & Strackee).
fn ref_solid_angle(a: vec3f, b: vec3f, c: vec3f) -> f32 {
    return abs(2.0 * atan2(dot(a, cross(b, c)), 1.0 + dot(a, b) + dot(b, c) + dot(c, a)));
}

// Density per solid angle with which the reflector strategy of ref_sample draws direction w
// toward triangle t from x: the triangle by area, then a direction uniform in its solid angle
// if it subtends more than 0.01 sr, else a point uniform on it.
fn ref_pdf_reflector(t: u32, x: vec3f, w: vec3f) -> f32 {
    let tri = reflectors[t];
    let pick = tri.normal_area.w / frame.reflector_area;
    let omega = ref_solid_angle(normalize(tri.v0.xyz - x), normalize(tri.v1.xyz - x), normalize(tri.v2.xyz - x));
    if (omega > 0.01) {
        return pick / omega;
    }
    let nt = tri.normal_area.xyz;
    let cos_y = max(-dot(nt, w), 1e-12);
    let dist = dot(nt, tri.v0.xyz - x) / -cos_y;
    return pick * dist * dist / (cos_y * tri.normal_area.w);
}

// How often the BRDF strategy draws from the GGX lobe rather than the cosine.
fn ref_spec_probability(albedo: vec3f, f0: vec3f) -> f32 {
    let s = max(f0.r, max(f0.g, f0.b));
    if (s <= 0.0) {
        return 0.0;
    }
    return clamp(s / (s + max(albedo.r, max(albedo.g, albedo.b))), 0.1, 0.9);
}

// Density per solid angle of the BRDF strategy (local frame, z = n).
fn ref_pdf_brdf(w: vec3f, o: vec3f, alpha: f32, p_spec: f32) -> f32 {
    var p = (1.0 - p_spec) * max(w.z, 0.0) / PI;
    if (p_spec > 0.0) {
        p += p_spec * brdf_vndf_pdf(w, o, alpha);
    }
    return p;
}

// Rays leave and stop this far from their ends: 1e-4 of the scene's diagonal (the shadow
// bias is 0.002 of it), so that a ray meets neither the surface it leaves nor the one it ends on.
fn ref_ray_epsilon() -> f32 {
    return 0.05 * frame.shadow_bias;
}

// Whether a surface stands between receiver point x and reflector point y.
fn ref_occluded(x: vec3f, y: vec3f) -> bool {
    let d = y - x;
    let dist = length(d);
    let eps = ref_ray_epsilon();
    if (dist <= 2.0 * eps) {
        return false;
    }
    return occlusion_blocked(x, d / dist, eps, dist - eps);
}

// One sample of the reflector strategy toward x: a triangle chosen by area; in it a direction
// uniform in its solid angle, or a point uniform on it when it subtends at most 0.01 sr, so no
// 1/d² blow-up near the receiver. `value` is the integrand over the density (with `mis`, the
// balance heuristic's sum of both strategies' densities), 0 when the point lights nothing;
// with `visible`, also when a surface stands between x and `y` (tested before the integrand,
// which draws random numbers only for a point that counts).
struct RefLightSample {
    value: vec3f,
    y: vec3f,
}

fn ref_light_strategy(r: RefReceiver, visible: bool, seed: ptr<function, u32>) -> RefLightSample {
    var out = RefLightSample(vec3f(0.0), r.x);
    let x = r.x;
    let t = ref_pick_triangle(ref_uniform(seed));
    let tri = reflectors[t];
    let nt = tri.normal_area.xyz;
    if (dot(nt, x - tri.v0.xyz) <= 0.0) {
        return out;
    }
    let u1 = ref_uniform(seed);
    let u2 = ref_uniform(seed);
    let a = normalize(tri.v0.xyz - x);
    let b = normalize(tri.v1.xyz - x);
    let c = normalize(tri.v2.xyz - x);
    let omega = ref_solid_angle(a, b, c);
    var w: vec3f;
    var y: vec3f;
    if (omega > 0.01) {
        w = ref_sample_spherical_triangle(a, b, c, omega, u1, u2);
        y = x + w * (dot(nt, tri.v0.xyz - x) / dot(nt, w));
    } else {
        let r1 = sqrt(u1);
        y = tri.v0.xyz * (1.0 - r1) + tri.v1.xyz * (r1 * (1.0 - u2)) + tri.v2.xyz * (r1 * u2);
        w = normalize(y - x);
    }
    out.y = y;
    if (dot(r.n, w) > 0.0 && dot(nt, w) < 0.0 && !(visible && ref_occluded(x, y))) {
        var pdf = ref_pdf_reflector(t, x, w);
        if (r.mis) {
            pdf += ref_pdf_brdf(frame_to_local(w, r.n), r.o_local, r.alpha, r.p_spec);
        }
        out.value = ref_integrand(t, y, x, r.n, r.o, w, r.albedo, r.f0, r.alpha_b, r.aniso, seed) / pdf;
    }
    return out;
}

// The receiver as both strategies see it. `aniso` is its unit tangent and its roughness α_t
// along it (α_t = alpha_b: isotropic); the BRDF strategy samples the isotropic VNDF of
// roughness `alpha` = √(alpha_b α_t), any density being unbiased under the balance heuristic.
struct RefReceiver {
    x: vec3f,
    n: vec3f,
    o: vec3f,
    albedo: vec3f,
    f0: vec3f,
    alpha_b: f32,
    aniso: vec4f,
    alpha: f32,
    mis: bool,
    // Only the BRDF strategy needs these (none of it runs per sample without MIS).
    o_local: vec3f,
    p_spec: f32,
}

fn ref_receiver_at(x: vec3f, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha_b: f32, aniso: vec4f, mis: bool) -> RefReceiver {
    var r = RefReceiver(x, n, o, albedo, f0, alpha_b, aniso, sqrt(alpha_b * aniso.w), mis, vec3f(0.0, 0.0, 1.0), 0.0);
    if (mis) {
        r.o_local = frame_to_local(o, n);
        r.p_spec = ref_spec_probability(albedo, f0);
    }
    return r;
}

// The BRDF strategy's direction (world) and its density; density 0: none this sample.
struct RefBrdfSample {
    w: vec3f,
    pdf: f32,
}

fn ref_brdf_strategy(r: RefReceiver, seed: ptr<function, u32>) -> RefBrdfSample {
    let u0 = ref_uniform(seed);
    let u3 = ref_uniform(seed);
    let u4 = ref_uniform(seed);
    var wl: vec3f;
    if (u0 < r.p_spec) {
        let h = brdf_sample_vndf(r.o_local, r.alpha, u3, u4);
        wl = 2.0 * dot(r.o_local, h) * h - r.o_local;
    } else {
        let u = sqrt(u3);
        let phi = 2.0 * PI * u4;
        wl = vec3f(u * cos(phi), u * sin(phi), sqrt(max(1.0 - u3, 0.0)));
    }
    let pdf = ref_pdf_brdf(wl, r.o_local, r.alpha, r.p_spec);
    if (wl.z <= 0.0 || pdf <= 0.0) {
        return RefBrdfSample(vec3f(0.0, 0.0, 1.0), 0.0);
    }
    return RefBrdfSample(normalize(frame_to_world(wl, r.n)), pdf);
}

// What the BRDF strategy's direction s gets from a hit of the occluders' walk: reflector piece
// hit.reflector's light along s, weighted by the balance heuristic; 0 for a surface that only
// blocks, or a piece facing away from x.
fn ref_brdf_hit(r: RefReceiver, s: RefBrdfSample, hit: OcclusionHit, seed: ptr<function, u32>) -> vec3f {
    if (hit.reflector < 0) {
        return vec3f(0.0);
    }
    let k = u32(hit.reflector);
    if (dot(reflectors[k].normal_area.xyz, s.w) >= 0.0) {
        return vec3f(0.0);
    }
    let f = ref_integrand(k, r.x + s.w * hit.t, r.x, r.n, r.o, s.w, r.albedo, r.f0, r.alpha_b, r.aniso, seed);
    return f / (s.pdf + ref_pdf_reflector(k, r.x, s.w));
}

// One sample of the indirect radiance toward o at x: one direction from the reflectors
// (ref_light_strategy) and, when frame.reference_mis is set, one from the receiver's BRDF,
// combined by the balance heuristic (multiple importance sampling, Veach 1997). Without
// visibility the BRDF strategy takes every reflector piece along its direction (none shadows
// another, as in the chain), found through the scene's hierarchy; with visibility a reflector
// sample counts only when no surface stands between, and the BRDF strategy takes the first
// surface its ray meets.
fn ref_sample(x: vec3f, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha_b: f32, aniso: vec4f, seed: ptr<function, u32>) -> vec3f {
    let visibility = frame.reference_visibility != 0u;
    let r = ref_receiver_at(x, n, o, albedo, f0, alpha_b, aniso, frame.reference_mis != 0u);
    var sum = ref_light_strategy(r, visibility, seed).value;
    if (!r.mis) {
        return sum;
    }
    let s = ref_brdf_strategy(r, seed);
    if (s.pdf <= 0.0) {
        return sum;
    }
    if (visibility) {
        // The first surface along w, if it is a reflector piece facing x.
        return sum + ref_brdf_hit(r, s, occlusion_closest(x, s.w, ref_ray_epsilon(), 3.0e38), seed);
    }
    // Every reflector piece along w facing x, whatever stands before it.
    var walk = occlusion_walk(x, s.w, 0.0, 3.0e38);
    loop {
        let hit = occlusion_walk_next(&walk);
        if (hit.t < 0.0) {
            return sum;
        }
        sum += ref_brdf_hit(r, s, hit, seed);
    }
    return sum;
}

// One sample of the light with and without what stands between reflector and receiver, from
// the same random numbers (both strategies, balance heuristic): the chain's visibility is the
// ratio of their sums (compose.wgsl, visibility_ratio.wgsl; Heitz, Hill & McGuire 2018). Its
// BRDF strategy walks every surface along its direction once: every reflector piece met counts
// toward the unshadowed sum, and the nearest surface, if a reflector piece facing x, toward the
// shadowed one.
struct RefPair {
    shadowed: vec3f,
    unshadowed: vec3f,
}

fn ref_sample_pair(x: vec3f, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha_b: f32, aniso: vec4f, seed: ptr<function, u32>) -> RefPair {
    let r = ref_receiver_at(x, n, o, albedo, f0, alpha_b, aniso, true);
    let light = ref_light_strategy(r, false, seed);
    var pair = RefPair(vec3f(0.0), light.value);
    if (max(light.value.r, max(light.value.g, light.value.b)) > 0.0 && !ref_occluded(x, light.y)) {
        pair.shadowed = light.value;
    }
    let s = ref_brdf_strategy(r, seed);
    if (s.pdf <= 0.0) {
        return pair;
    }
    let eps = ref_ray_epsilon();
    var nearest = 3.0e38;
    var at_nearest = vec3f(0.0);
    var walk = occlusion_walk(x, s.w, 0.0, 3.0e38);
    loop {
        let hit = occlusion_walk_next(&walk);
        if (hit.t < 0.0) {
            break;
        }
        let f = ref_brdf_hit(r, s, hit, seed);
        pair.unshadowed += f;
        if (hit.t > eps && hit.t < nearest) {
            nearest = hit.t;
            at_nearest = f;
        }
    }
    pair.shadowed += at_nearest;
    return pair;
}
