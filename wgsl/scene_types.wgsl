// Scene data as the GPU sees it. Each struct has a Rust twin of the same layout
// (src/render/gpu_scene.rs, src/render/frame.rs); tests/gpu_layout.rs compares naga's layout
// of every struct with the Rust one, member by member.

// Point and area lights the renderer takes (src/scene/mod.rs `MAX_LIGHTS`).
const MAX_LIGHTS: u32 = 4u;
// Glossy lobes a cluster of the reflector hierarchy keeps (cluster.wgsl), whatever the lights:
// each costs the receiver two SG integrals. Two, not four: on the default scene the image
// moves by 3e-4 (relative RMSE), on the 4096-triangle panel field the cut at ε = 1e-3 goes
// from 1.05e-2 to 9.3e-3 off the uncut image, and a cut frame is about 5% cheaper.
const CLUSTER_LOBES: u32 = 2u;
// Triangles of all area lights together (src/scene/mod.rs `MAX_EMITTER_TRIANGLES`).
const MAX_EMITTER_TRIANGLES: u32 = 64u;
// Cube-map faces of all shadow maps.
const SHADOW_LAYERS: u32 = 6u * MAX_LIGHTS;
// Side of a culling tile in pixels (src/render/passes/cull.rs `CULL_TILE`).
const CULL_TILE: u32 = 8u;

// `Frame::output` (src/render/settings.rs `Output`).
const OUTPUT_FULL: u32 = 0u;
const OUTPUT_DIRECT: u32 = 1u;
const OUTPUT_INDIRECT: u32 = 2u;

// `Frame::indirect_source`: what the compose pass shows as interreflection.
const INDIRECT_SUM: u32 = 0u;       // the receiver passes' sum (the SG chain)
const INDIRECT_REFERENCE: u32 = 1u; // the Monte Carlo reference's running mean

// Receivers read albedo, F0 and α from the G-buffer (gbuffer_material.wgsl evaluates the
// textured ones); reflectors from here (a textured reflector triangle has its own entry
// holding the textures' means over it).
struct Material {
    albedo_roughness: vec4f, // Kd, GGX α (untextured)
    f0: vec4f,               // Ks (untextured)
    emission: vec4f,         // Ke
    base_metallic: vec4f,    // glTF base colour factor, metallic factor
    maps: vec4f,             // base colour layer, metallic-roughness layer (-1: none), roughness factor, textured (1/0)
    anisotropy: vec4f,       // tangent (scene space, unprojected), strength s (0: isotropic; material.wgsl)
}

// A (subdivided) reflector triangle; v0.w is its material index, v1.w its area.
struct Reflector {
    v0: vec4f,
    v1: vec4f,
    v2: vec4f,
    normal_area: vec4f,
}

// A node of the ray casts' bounding-volume hierarchy (src/render/occluders.rs
// `GpuOccluderNode`): its box and either two children (first, first + 1; count 0) or the
// triangles first..first + count of `occluders`.
struct OccluderNode {
    lo: vec3f,
    first: u32,
    hi: vec3f,
    count: u32,
}

// A triangle the ray casts meet (`GpuOccluder`); v0.w is the reflector piece it is, or -1 for
// a triangle that only blocks.
struct Occluder {
    v0: vec4f,
    v1: vec4f,
    v2: vec4f,
}

// Outgoing radiance of a reflector triangle: a diffuse part, and per light one lobe in the
// outgoing direction: an SG, L(ω_o) = amplitude · exp(λ(axis·ω_o - 1)), when tangent_mu.w is
// 0; else an anisotropic reflector's ASG (asg.wgsl) of sharpness λ along tangent_mu.xyz and
// μ = tangent_mu.w across it.
struct Lobe {
    axis_sharpness: vec4f,
    amplitude: vec4f,
    tangent_mu: vec4f,
}

struct ReflectorRadiance {
    diffuse: vec4f,
    lobes: array<Lobe, MAX_LIGHTS>,
}

// An inner node of the reflector hierarchy (src/render/hierarchy.rs `GpuCluster`): a box that
// holds its triangles and its representative triangle (the cluster pass moves the
// representative and widens the box to hold it); lo.w is its triangles' total area.
// Its children are entries: e < frame.reflector_count is reflector triangle e, any other e is
// cluster e - reflector_count, whose representative and radiance record sit at index e of
// `reflectors` and `radiance`.
struct Cluster {
    lo: vec4f, // w: its triangles' area
    hi: vec4f, // w: the lowest a·v over their vertices (a = facing.xyz)
    children: vec4u, // (first entry, second entry, depth, 0)
    facing: vec4f, // the cone of their normals: unit axis a, and max |n_t − a| in w
}

// What the host knows of a cluster's representative (src/render/hierarchy.rs
// `GpuClusterShape`): the box of its triangles alone, and the representative's corners
// relative to its centre (counter-clockwise about the normal it faces). The cluster pass
// places it at the centre of its triangles' light (cluster_radiance.wgsl).
struct ClusterShape {
    lo: vec4f,
    hi: vec4f,
    corners: array<vec4f, 3>,
}

// A symmetric 3×3 matrix: its diagonal (xx, yy, zz) and its off-diagonal (xy, xz, yz).
struct Sym3 {
    diagonal: vec4f,
    off: vec4f,
}

// The moments of what an entry sends, over its triangles weighted by area × radiance
// (cluster.wgsl `radiance_weight`): their total weight (w) and mean centroid (xyz); the
// weighted mean of their normals (xyz), of the normals' outer products, and the weighted
// covariance of their points. An unlit entry's are weighted by area (weight 0).
struct ClusterMoments {
    mean_weight: vec4f,
    normal: vec4f,
    normal_outer: Sym3,
    covariance: Sym3,
}

// What the cut left one tile (cull.wgsl): its list's length; a bound, per channel and at any
// pixel of the tile, on how far the list's clusters may be from the triangles they stand
// for (3e38: unbounded, the list was full); the sum of every entry's bound (what ε is
// relative to); how many clusters it opened.
struct TileCut {
    count: u32,
    error_bound: f32,
    bound_total: f32,
    opened: u32,
}

// Indices [first, last), read at a dynamic offset: a chunk of list entries, a level of clusters.
struct IndexRange {
    first: u32,
    last: u32,
}

// A point light, or an area light: an emitting mesh whose triangles are
// emitters[area.y .. area.y + area.z], lit as a uniform polygonal light and shadowed by the
// cube map drawn from `position` (its centroid, lifted off the surface).
struct Light {
    position: vec4f,
    intensity: vec4f, // point: radiant intensity per channel (W/sr); area: emitted radiance
    area: vec4u,      // (1 for an area light, first triangle, triangle count, 0)
}

// One triangle of an area light, counter-clockwise seen from the side that emits.
struct EmitterTriangle {
    v0: vec4f,
    v1: vec4f,
    v2: vec4f,
}

// What every pass of one frame shares (src/render/frame.rs `FrameUniform`).
struct Frame {
    view_proj: mat4x4f,
    eye: vec3f,
    light_count: u32,
    // Image width and height in pixels.
    size: vec2f,
    reflector_count: u32,
    // OUTPUT_FULL, OUTPUT_DIRECT or OUTPUT_INDIRECT.
    output: u32,
    // Seeds the reference's random numbers (frame index and the user's seed).
    reference_seed: u32,
    // Reference samples per pixel each reference pass adds.
    reference_samples: u32,
    // Shadow-map lift along the normal, in scene units.
    shadow_bias: f32,
    // Total area of the reflector triangles (the reference picks them by area).
    reflector_area: f32,
    // 1 when the receiver passes read the culling pass's tile lists.
    culling: u32,
    // The culling budget ε.
    cull_epsilon: f32,
    tiles_across: u32,
    // Entries per tile list.
    tile_capacity: u32,
    // INDIRECT_SUM or INDIRECT_REFERENCE.
    indirect_source: u32,
    // The SG chain's approximations the reference makes (REF_APPROX_* bits in
    // reference.wgsl; 0 for the true reference).
    reference_approx: u32,
    // 1 when the reference also samples the receiver's BRDF (multiple importance sampling).
    reference_mis: u32,
    // Image pixels per pixel the receiver passes shade, along each axis: 1, or 2 for
    // half-resolution indirect (upsample.wgsl).
    indirect_step: u32,
    // 1 when the reference casts rays between reflector and receiver (occlusion.wgsl).
    reference_visibility: u32,
    // 1 when the SG chain's light is scaled by the reference pass's ratio of shadowed to
    // unshadowed light (visibility_ratio.wgsl).
    chain_visibility: u32,
}
