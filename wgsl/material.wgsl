// #import scene_types
//
// glTF's metallic-roughness model as sgltc's BRDF parameters (src/scene/texture.rs
// `MetallicRoughness::params_of`): albedo = b (1 - m), F0 = mix(0.04, b, m), α = r².

const MIN_ALPHA: f32 = 1e-3;

struct BrdfParams {
    albedo: vec3f,
    f0: vec3f,
    alpha: f32,
}

fn material_params(b: vec3f, m: f32, r: f32) -> BrdfParams {
    let base = clamp(b, vec3f(0.0), vec3f(1.0));
    let metal = clamp(m, 0.0, 1.0);
    let rough = clamp(r, 0.0, 1.0);
    return BrdfParams(base * (1.0 - metal), mix(vec3f(0.04), base, metal), max(rough * rough, MIN_ALPHA));
}

// KHR_materials_anisotropy's roughness along the tangent for strength s: mix(α, 1, s²)
// (src/scene/mod.rs `Anisotropy::alpha_t`).
fn material_alpha_t(alpha: f32, s: f32) -> f32 {
    return mix(alpha, 1.0, s * s);
}

// An untextured material's anisotropic GGX on a surface of normal n (a reflector triangle):
// its tangent projected across n, α_t along it; `on` false for an isotropic one (or a
// tangent along the normal).
struct MaterialAniso {
    t: vec3f,
    alpha_t: f32,
    on: bool,
}

fn material_aniso(m: Material, n: vec3f) -> MaterialAniso {
    let d = m.anisotropy.xyz - dot(m.anisotropy.xyz, n) * n;
    let on = m.anisotropy.w > 0.0 && dot(d, d) > 1e-12;
    let t = select(vec3f(1.0, 0.0, 0.0), normalize(d), on);
    return MaterialAniso(t, material_alpha_t(m.albedo_roughness.w, m.anisotropy.w), on);
}

// The roughness of the coupled diffuse term's albedo (brdf.wgsl) on a reflector of normal n:
// an anisotropic material's √(α_t α).
fn material_diffuse_alpha(m: Material, n: vec3f) -> f32 {
    let an = material_aniso(m, n);
    return select(m.albedo_roughness.w, sqrt(an.alpha_t * m.albedo_roughness.w), an.on);
}
