// Scene data as the GPU sees it (laid out by src/render/gpu_scene.rs).

const MAX_LIGHTS: u32 = 4u;

struct Material {
    albedo_roughness: vec4f, // Kd, GGX α
    f0: vec4f,               // Ks
}

// A (subdivided) reflector triangle; v0.w is its material index.
struct Reflector {
    v0: vec4f,
    v1: vec4f,
    v2: vec4f,
    normal_area: vec4f,
}

// Outgoing radiance of a reflector triangle: a diffuse part, and per light one SG in the
// outgoing direction, L(ω_o) = amplitude · exp(λ(axis·ω_o - 1)).
struct Lobe {
    axis_sharpness: vec4f,
    amplitude: vec4f,
}

struct ReflectorRadiance {
    diffuse: vec4f,
    lobes: array<Lobe, MAX_LIGHTS>,
}

struct Light {
    position: vec4f,
    intensity: vec4f, // radiant intensity per channel (W/sr)
}

struct Frame {
    view_proj: mat4x4f,
    inv_view_proj: mat4x4f,
    camera: vec4f,
    size: vec4f,   // width, height, 1/width, 1/height
    counts: vec4u, // lights, reflectors, output (0 full, 1 direct, 2 indirect), reference seed
    params: vec4f, // exposure, shadow bias, reference samples per frame, reflector area
    cull: vec4f,   // culling on (1) or off (0), ε, tiles per row, list capacity per tile
}

// Side of a culling tile in pixels.
const CULL_TILE: u32 = 16u;
