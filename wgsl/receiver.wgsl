// #import surface
// #import interreflection
// #import upsample
//
// The receiver pass (compute, one invocation per pixel): adds the one-bounce
// interreflection from reflector triangles [chunk.first, chunk.last) — or from those entries
// of the pixel's tile list when culling (cull.wgsl: triangles, and clusters of the hierarchy
// as their representative triangles) — to `indirect_sum`, by SG_METHOD. The
// renderer dispatches it once per chunk of triangles (src/render/passes/receiver.rs): lavapipe
// (Mesa's llvmpipe) silently ends every loop of an invocation once their iterations together
// reach 65535. It is a compute pass because it only accumulates into a buffer; the compose
// pass (compose.wgsl) then turns the sum into the image. At half resolution
// (frame.indirect_step = 2) an invocation shades the top-left pixel of its 2×2 block and the
// compose pass upsamples (upsample.wgsl).

// Pixels per workgroup side.
const RECEIVER_WORKGROUP: u32 = 8u;

// The culling pass's output (cull.wgsl), read-only here.
@group(3) @binding(0) var<storage, read> tile_cuts: array<TileCut>;
@group(3) @binding(1) var<storage, read> tile_lists: array<u32>;
// Linear RGB interreflection per pixel, summed over the chunks (w unused).
@group(3) @binding(2) var<storage, read_write> indirect_sum: array<vec4f>;
// This dispatch's range, at a dynamic offset.
@group(3) @binding(3) var<uniform> chunk: IndexRange;

// Σ over this dispatch's range [first, last) of the reflector triangles, or with the cut of
// the entries of the pixel's tile list. One call of ir_receiver and of ir_triangle for both:
// lavapipe's compiler makes each inlined copy of the chain cost time.
fn receiver_sum(s: Surface, pixel: vec2u, first: u32, last: u32) -> vec3f {
    let culled = frame.culling != 0u;
    var count = min(last, frame.reflector_count);
    var list = 0u;
    if (culled) {
        let tile = (pixel.y / CULL_TILE) * frame.tiles_across + pixel.x / CULL_TILE;
        let capacity = frame.tile_capacity;
        count = min(min(tile_cuts[tile].count, capacity), last);
        list = tile * capacity;
    }
    if (first >= count) {
        return vec3f(0.0);
    }
    let r = ir_receiver(s.x, s.n, s.o, s.albedo, s.f0, s.alpha, s.alpha_t, s.tangent);
    var sum = vec3f(0.0);
    for (var i = first; i < count; i++) {
        var t = i;
        if (culled) {
            t = tile_lists[list + i];
        }
        sum += ir_triangle(r, t);
    }
    return sum;
}

@compute @workgroup_size(RECEIVER_WORKGROUP, RECEIVER_WORKGROUP)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let pixel = id.xy * frame.indirect_step;
    if (pixel.x >= u32(frame.size.x) || pixel.y >= u32(frame.size.y)) {
        return;
    }
    let s = surface_at(vec2i(pixel));
    if (s.background) {
        return;
    }
    indirect_sum[indirect_index(id.xy)] += vec4f(receiver_sum(s, pixel, chunk.first, chunk.last), 0.0);
}
