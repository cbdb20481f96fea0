// #import bindings/scene
// #import bindings/derived
//
// Half-resolution indirect (Frame::indirect_step = 2): the receiver pass shades one pixel of
// each 2×2 block, its top-left, into a grid of ⌈w/2⌉×⌈h/2⌉ sums; the compose pass rebuilds
// every pixel from the four nearest shaded ones, weighted bilinearly and by how alike the
// surfaces are (joint bilateral upsampling, Kopf et al. 2007): the same material, normals
// close, and the shaded point near the pixel's tangent plane. At step 1 every pixel is its
// own sample and nothing is blended.

// Cosine exponent of the normal weight: 0.5 at 19° apart.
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

// How well the shaded pixel `sample` stands in for pixel `px`: in [0, 1], 0 for the
// background or another material.
fn upsample_similarity(px: vec2i, sample: vec2i) -> f32 {
    let p = textureLoad(gbuffer_position, px, 0);
    let q = textureLoad(gbuffer_position, sample, 0);
    if (q.w < 0.0 || q.w != p.w) {
        return 0.0;
    }
    let n = textureLoad(gbuffer_normal, px, 0).xyz;
    let m = textureLoad(gbuffer_normal, sample, 0).xyz;
    let facing = pow(max(dot(n, m), 0.0), UPSAMPLE_NORMAL_POWER);
    let off_plane = abs(dot(n, q.xyz - p.xyz)) / (UPSAMPLE_PLANE_TOLERANCE * length(frame.eye - p.xyz));
    return facing * exp(-off_plane * off_plane);
}

// Which of two shaded pixels to fall back on when none is alike: a sample on the same
// material first, then the closer normal; the background never.
fn upsample_rank(px: vec2i, sample: vec2i) -> f32 {
    let p = textureLoad(gbuffer_position, px, 0);
    let q = textureLoad(gbuffer_position, sample, 0);
    if (q.w < 0.0) {
        return -10.0;
    }
    let facing = dot(textureLoad(gbuffer_normal, px, 0).xyz, textureLoad(gbuffer_normal, sample, 0).xyz);
    return select(0.0, 2.0, q.w == p.w) + facing;
}
