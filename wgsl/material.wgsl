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
