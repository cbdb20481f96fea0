// #import scene_types
//
// The ray casts' geometry (src/render/occluders.rs), in the own group of the pass that casts
// them (the reference's: src/render/passes/reference.rs binds it after its running sums).

@group(3) @binding(1) var<storage, read> occluder_nodes: array<OccluderNode>;
@group(3) @binding(2) var<storage, read> occluders: array<Occluder>;
