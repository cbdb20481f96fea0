// #import brdf
// #import ggx_table
//
// The diffuse term coupled to GGX (Kelemen and Szirmay-Kalos 2001), f_d = (ρ/π)(1 − E(μ_i))
// (1 − E(μ_o)) / (1 − Ē), E the lobe's directional albedo from the GGX table's moments, so
// that no surface reflects more than it receives (src/math/brdf.rs explains it); and the
// true BRDFs, used by direct lighting and by the Monte Carlo reference. Apart from brdf.wgsl
// because it reads the tables (bind group 0). Mirrors src/math/brdf.rs.

// The GGX lobe's directional albedo E(μ) per channel at cos θ = `cos` (brdf::spec_albedo).
fn brdf_spec_albedo(f0: vec3f, alpha: f32, cos: f32) -> vec3f {
    let a = ggx_table_albedo(alpha, cos);
    return f0 * a.x + vec3f(brdf_f90(f0) * a.y);
}

// Ē, its cosine-weighted mean over the hemisphere (brdf::spec_albedo_mean).
fn brdf_spec_albedo_mean(f0: vec3f, alpha: f32) -> vec3f {
    let a = ggx_table_albedo_mean(alpha);
    return f0 * a.x + vec3f(brdf_f90(f0) * a.y);
}

// (1 − E(μ_o)) / (1 − Ē): what the coupled diffuse term sends along cos θ_o relative to a
// Lambert surface of the same exitance (brdf::diffuse_exitance).
fn brdf_diffuse_exitance(f0: vec3f, alpha: f32, cos_o: f32) -> vec3f {
    let rest = vec3f(1.0) - brdf_spec_albedo_mean(f0, alpha);
    let out = vec3f(1.0) - brdf_spec_albedo(f0, alpha, cos_o);
    return select(vec3f(0.0), out / max(rest, vec3f(1e-6)), rest > vec3f(1e-6));
}

// The largest brdf_diffuse_exitance over all directions: at one of the table's columns
// (brdf::diffuse_exitance_peak).
fn brdf_diffuse_exitance_peak(f0: vec3f, alpha: f32) -> vec3f {
    let n = u32(ggx_table.header.z);
    var peak = vec3f(0.0);
    for (var j = 0u; j < n; j++) {
        let v = f32(j) / f32(n);
        peak = max(peak, brdf_diffuse_exitance(f0, alpha, 1.0 - v * v));
    }
    return peak;
}

// The coupled diffuse term's factor on ρ/π for light arriving at cos θ_i and leaving at
// cos θ_o (brdf::diffuse_coupling).
fn brdf_diffuse_coupling(f0: vec3f, alpha: f32, cos_i: f32, cos_o: f32) -> vec3f {
    return (vec3f(1.0) - brdf_spec_albedo(f0, alpha, cos_i)) * brdf_diffuse_exitance(f0, alpha, cos_o);
}

// The coupled diffuse term's albedo for light arriving at cos θ_i, given `albedo_out` = ρ (1 −
// E(μ_o)) / (1 − Ē) for the view (brdf_diffuse_exitance): ρ (1 − E(μ_i)) (1 − E(μ_o)) / (1 − Ē).
fn brdf_coupled_albedo(albedo_out: vec3f, f0: vec3f, alpha: f32, cos_i: f32) -> vec3f {
    return albedo_out * (vec3f(1.0) - brdf_spec_albedo(f0, alpha, max(cos_i, 0.0)));
}

// f(l, v) · (n·l) for unit n, l, v: the coupled diffuse term + GGX; zero below either horizon.
fn brdf_eval_cos(n: vec3f, l: vec3f, v: vec3f, albedo: vec3f, f0: vec3f, alpha: f32) -> vec3f {
    let n_l = dot(n, l);
    let n_v = dot(n, v);
    if (n_l <= 0.0 || n_v <= 0.0) {
        return vec3f(0.0);
    }
    return albedo * brdf_diffuse_coupling(f0, alpha, n_l, n_v) * (n_l / PI) + brdf_spec_eval_cos(n, l, v, f0, alpha);
}

// f(l, v) · (n·l) of the coupled diffuse term plus anisotropic GGX in the tangent frame `tf`
// (brdf::eval_cos_aniso); zero below either horizon.
fn brdf_eval_cos_aniso(tf: mat3x3f, l: vec3f, v: vec3f, albedo: vec3f, f0: vec3f, alpha_t: f32, alpha_b: f32) -> vec3f {
    let ll = l * tf;
    let vl = v * tf;
    if (ll.z <= 0.0 || vl.z <= 0.0) {
        return vec3f(0.0);
    }
    let h = normalize(ll + vl);
    let g = brdf_smith_g1_aniso(ll, alpha_t, alpha_b) * brdf_smith_g1_aniso(vl, alpha_t, alpha_b);
    let spec = brdf_ggx_d_aniso(h, alpha_t, alpha_b) * g / (4.0 * vl.z);
    let kd = brdf_diffuse_coupling(f0, sqrt(alpha_t * alpha_b), ll.z, vl.z);
    return albedo * kd * (ll.z / PI) + brdf_schlick(f0, dot(h, vl)) * spec;
}
