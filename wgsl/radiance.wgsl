// #import bindings/scene
// #import brdf_coupled
// #import sg
// #import shadow
// #import polygon_light
// #import asg
// #import material
//
// Outgoing radiance of each reflector triangle (docs/method.md §2): irradiance at its
// centroid from each light (with its shadow's mean over the triangle), giving a diffuse part (as a Lambert surface of
// the coupled diffuse term's exitance sends it; diffuse.w its peak) and, per light, the
// GGX lobe as an SG warped to outgoing directions, times F G / (4 cos) at the lobe's axis
// (amplitude.w a point light's shadow's mean, which the receiver trades for the shadow where
// the lobe leaves the triangle toward it, `lobe_shadow` in lobe_shadow.wgsl; 0 for an
// area light, whose soft shadow a map drawn from its centroid does not give at a point);
// an anisotropic reflector's lobe is the anisotropic GGX as an ASG (asg.wgsl) warped through
// the Jacobian. Mirrored in f64 by src/render/mirror/radiance.rs.

// The glossy lobe for light from l (n·l = cos_l), times `scale`, widened by an emitter's
// sharpness lambda_e (0: a point light) as area_light_radiance explains.
fn reflector_lobe(m: Material, n: vec3f, l: vec3f, cos_l: f32, scale: vec3f, lambda_e: f32) -> Lobe {
    let alpha = m.albedo_roughness.w;
    let f = brdf_schlick(m.f0.rgb, cos_l);
    let an = material_aniso(m, n);
    if (an.on) {
        let w = asg_warp_ndf(asg_ggx_ndf(n, an.t, an.alpha_t, alpha), l);
        if (!w.ok) {
            return Lobe(vec4f(n, 1.0), vec4f(0.0), vec4f(0.0));
        }
        var lobe = w.lobe;
        var amp = asg_ggx_amplitude(an.alpha_t, alpha);
        if (lambda_e > 0.0) {
            let lambda = lobe.lambda * lambda_e / (lobe.lambda + lambda_e);
            let mu = lobe.mu * lambda_e / (lobe.mu + lambda_e);
            // The total π/√(λμ) (sharp lobes) kept.
            amp *= sqrt(lambda * mu / (lobe.lambda * lobe.mu));
            lobe.lambda = lambda;
            lobe.mu = mu;
        }
        var tl = l * brdf_tangent_frame(n, an.t);
        tl.z = cos_l;
        let g1 = brdf_smith_g1_aniso(tl, an.alpha_t, alpha);
        return Lobe(vec4f(lobe.z, lobe.lambda), vec4f(amp * f * g1 * g1 / (4.0 * cos_l) * scale, 0.0), vec4f(lobe.x, lobe.mu));
    }
    var lobe = sg_warp_ndf(sg_ggx_ndf(n, alpha), l);
    if (lambda_e > 0.0) {
        let sharpness = lobe.sharpness * lambda_e / (lobe.sharpness + lambda_e);
        lobe.amplitude *= sharpness / lobe.sharpness;
        lobe.sharpness = sharpness;
    }
    let g = brdf_smith_g2(cos_l, cos_l, alpha);
    return Lobe(vec4f(lobe.axis, lobe.sharpness), vec4f(lobe.amplitude * f * g / (4.0 * cos_l) * scale, 0.0), vec4f(0.0));
}

// One record per reflector triangle; read by later passes through bindings/derived.wgsl.
@group(3) @binding(0) var<storage, read_write> radiance: array<ReflectorRadiance>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let t = id.x;
    if (t >= frame.reflector_count) {
        return;
    }
    let tri = reflectors[t];
    let m = materials[u32(tri.v0.w)];
    let n = tri.normal_area.xyz;
    let c = (tri.v0.xyz + tri.v1.xyz + tri.v2.xyz) / 3.0;
    var out: ReflectorRadiance;
    out.diffuse = vec4f(0.0);
    for (var i = 0u; i < MAX_LIGHTS; i++) {
        out.lobes[i] = Lobe(vec4f(n, 1.0), vec4f(0.0), vec4f(0.0));
    }
    for (var i = 0u; i < frame.light_count; i++) {
        let lp = lights[i].position.xyz;
        let d = lp - c;
        let dist2 = max(dot(d, d), 1e-8);
        let l = d * inverseSqrt(dist2);
        let n_l = dot(n, l);
        if (lights[i].area.x != 0u) {
            out = area_light_radiance(out, i, m, tri, c, l, n_l);
            continue;
        }
        if (n_l <= 0.0) {
            continue;
        }
        let vis = shadow_visibility_triangle(i, lp, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, n, frame.shadow_bias);
        let e = vis * lights[i].intensity.rgb / dist2; // irradiance / cos
        out.diffuse += vec4f(diffuse_in(m, n, n_l) * e * n_l, 0.0);
        // D F G / (4 n·l n·o) · E with E = I n·l / d², n·o = n·l at the mirror direction.
        out.lobes[i] = reflector_lobe(m, n, l, max(n_l, 1e-3), e, 0.0);
        out.lobes[i].amplitude.w = vis;
    }
    // The diffuse part's largest radiance in any direction, for the cut's bound (cluster.wgsl).
    let peak = out.diffuse.rgb * brdf_diffuse_exitance_peak(m.f0.rgb, material_diffuse_alpha(m, n));
    out.diffuse.w = max(peak.r, max(peak.g, peak.b));
    radiance[t] = out;
}

// The diffuse part's outgoing radiance per irradiance for light arriving at cos_i, as a
// Lambert surface of the same exitance would send it: (ρ/π)(1 − E(μ_i)). The coupled term
// sends it along ω_o times brdf_diffuse_exitance(μ_o), which the receiver applies.
fn diffuse_in(m: Material, n: vec3f, cos_i: f32) -> vec3f {
    let e = brdf_spec_albedo(m.f0.rgb, material_diffuse_alpha(m, n), max(cos_i, 0.0));
    return m.albedo_roughness.rgb / PI * (vec3f(1.0) - e);
}

// The radiance that area light i (seen along l from the centroid c) adds to `out`: the
// diffuse part from its exact irradiance, and its glossy lobe as for a point light along l,
// widened by the light's own extent: its radiance arrives over a solid angle Ω, taken as an
// SG of sharpness 2π/Ω (the SG of that effective solid angle) convolved with the lobe, whose
// sharpness then becomes λλ'/(λ + λ'), its integral kept (docs/method.md §2.1).
fn area_light_radiance(acc: ReflectorRadiance, i: u32, m: Material, tri: Reflector, c: vec3f, l: vec3f, n_l: f32) -> ReflectorRadiance {
    var out = acc;
    let n = tri.normal_area.xyz;
    let vis = shadow_visibility_triangle(i, lights[i].position.xyz, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, n, frame.shadow_bias);
    let a = emitter_irradiance(i, c, n);
    let irradiance = vis * a.rgb;
    // (1 − E) at the direction to the light's centroid, for all of it.
    out.diffuse += vec4f(diffuse_in(m, n, n_l) * irradiance, 0.0);
    if (n_l <= 0.0 || max(irradiance.r, max(irradiance.g, irradiance.b)) <= 0.0) {
        return out;
    }
    let cos_l = max(n_l, 1e-3);
    let lambda_e = 2.0 * PI / max(a.w, 1e-6);
    out.lobes[i] = reflector_lobe(m, n, l, cos_l, irradiance / cos_l, lambda_e);
    return out;
}
