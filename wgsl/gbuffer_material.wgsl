// #import bindings/scene
// #import material
//
// The G-buffer's material targets: every receiver's albedo, GGX α and F0 at each pixel (F0's w
// the roughness along the anisotropy tangent, α where isotropic), its
// textures sampled here (with derivatives, so mip-mapped), drawn after gbuffer.wgsl over
// its depth (an equal test: the same vertex shader, `@invariant`). Untextured materials
// write their values as they are.

// Every material texture, one layer each (src/render/gpu_scene.rs `MaterialTextures`).
@group(3) @binding(0) var material_textures: texture_2d_array<f32>;
@group(3) @binding(1) var material_sampler: sampler;

struct VertexIn {
    @location(0) position: vec3f,
    @location(2) material: u32,
    @location(3) uv: vec2f,
}

struct VertexOut {
    @invariant @builtin(position) clip: vec4f,
    @location(0) uv: vec2f,
    @location(1) @interpolate(flat) material: u32,
}

@vertex
fn vs(v: VertexIn) -> VertexOut {
    var out: VertexOut;
    out.clip = frame.view_proj * vec4f(v.position, 1.0);
    out.uv = v.uv;
    out.material = v.material;
    return out;
}

struct MaterialTargets {
    @location(0) albedo_roughness: vec4f,
    @location(1) f0: vec4f,
}

@fragment
fn fs(v: VertexOut) -> MaterialTargets {
    let m = materials[v.material];
    // Sampled in uniform control flow (layer 0 stands in for "none"), then chosen.
    let base = textureSample(material_textures, material_sampler, v.uv, max(i32(m.maps.x), 0));
    let mr = textureSample(material_textures, material_sampler, v.uv, max(i32(m.maps.y), 0));
    if (m.maps.w == 0.0) {
        let alpha = m.albedo_roughness.w;
        return MaterialTargets(m.albedo_roughness, vec4f(m.f0.rgb, material_alpha_t(alpha, m.anisotropy.w)));
    }
    let b = m.base_metallic.rgb * select(vec3f(1.0), base.rgb, m.maps.x >= 0.0);
    let k = select(vec2f(1.0), mr.bg, m.maps.y >= 0.0);
    let p = material_params(b, m.base_metallic.w * k.x, m.maps.z * k.y);
    return MaterialTargets(vec4f(p.albedo, p.alpha), vec4f(p.f0, material_alpha_t(p.alpha, m.anisotropy.w)));
}
