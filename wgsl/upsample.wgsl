// #import bindings/scene
// #import bindings/derived
//
// Half-resolution indirect (Frame::indirect_step = 2): the receiver pass shades one pixel of
// each 2×2 block, its top-left, into a grid of ⌈w/2⌉×⌈h/2⌉ sums; the compose pass rebuilds
// every pixel from the four nearest shaded ones, weighted bilinearly and by how alike the
// surfaces are (joint bilateral upsampling, Kopf et al. 2007): the same material, normals
// close, and the shaded point near the pixel's tangent plane. At step 1 every pixel is its
// own sample and nothing is blended.

// Cosine exponent of the normal weight: 0.5 at 17° apart.
const UPSAMPLE_NORMAL_POWER: f32 = 16.0;
// Distance from the pixel's tangent plane, as a fraction of the pixel's distance to the eye,
// at which the plane weight is 1/e.
const UPSAMPLE_PLANE_TOLERANCE: f32 = 0.01;

// Index of shaded pixel `grid` in the per-pixel sums: row-major over the grid's columns.
fn indirect_index(grid: vec2u) -> u32 {
    let step = frame.indirect_step;
    let columns = (u32(frame.size.x) + step - 1u) / step;
    return grid.y * columns + grid.x;
}

// A pixel's G-buffer as the upsampling compares it: world position and material index
// (negative: background), shading normal.
struct UpsampleTexel {
    position: vec4f,
    normal: vec3f,
}

fn upsample_texel(px: vec2i) -> UpsampleTexel {
    return UpsampleTexel(textureLoad(gbuffer_position, px, 0), textureLoad(gbuffer_normal, px, 0).xyz);
}

// How well shaded pixel q stands in for pixel p: x, the weight in [0, 1] — 0 for the
// background or another material; y, the rank to fall back on when no weight is left — a
// sample on the same material first, then the closer normal, the background never.
fn upsample_compare(p: UpsampleTexel, q: UpsampleTexel) -> vec2f {
    if (q.position.w < 0.0) {
        return vec2f(0.0, -10.0);
    }
    let facing = dot(p.normal, q.normal);
    let rank = select(0.0, 2.0, q.position.w == p.position.w) + facing;
    if (q.position.w != p.position.w) {
        return vec2f(0.0, rank);
    }
    let off_plane = abs(dot(p.normal, q.position.xyz - p.position.xyz))
        / (UPSAMPLE_PLANE_TOLERANCE * length(frame.eye - p.position.xyz));
    return vec2f(pow(max(facing, 0.0), UPSAMPLE_NORMAL_POWER) * exp(-off_plane * off_plane), rank);
}
