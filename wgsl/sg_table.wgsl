// The SG -> LTC lookup: the fitted table (assets/sg_table.json) interpolated linearly
// in log2 λ. Mirrors src/math/table.rs; packed by src/gpu/table.rs. The entry module
// declares `const SG_TABLE_GROUP: u32` and `const SG_TABLE_BINDING: u32`.
//
// Row layout per entry i (three vec4 rows):
//   rows[3i]     = (a √λ, u0 / λ, solid_w, moment_w)
//   rows[3i + 1] = (w0, w1, w2, w3)
//   rows[3i + 2] = (w4, 0, 0, 0)
// header = (log2_lambda_min, samples_per_octave, entry count, 0).

const SG_TABLE_MAX_ENTRIES: u32 = 192u;

struct SgTable {
    header: vec4f,
    rows: array<vec4f, 576>,
}

@group(SG_TABLE_GROUP) @binding(SG_TABLE_BINDING) var<uniform> sg_table: SgTable;

struct TableLocation {
    i: u32,
    f: f32,
}

fn sg_table_locate(lambda: f32) -> TableLocation {
    let last = sg_table.header.z - 1.0;
    let x = clamp((log2(lambda) - sg_table.header.x) * sg_table.header.y, 0.0, last);
    let i = min(u32(floor(x)), u32(last) - 1u);
    return TableLocation(i, x - f32(i));
}

// The paper's a(λ) for M = diag(a, a, 1).
fn sg_table_paper_a(lambda: f32) -> f32 {
    let loc = sg_table_locate(lambda);
    let s = mix(sg_table.rows[3u * loc.i].x, sg_table.rows[3u * loc.i + 3u].x, loc.f);
    return s * inverseSqrt(lambda);
}

struct TaylorParams {
    u0: f32,
    w: Series5,
    solid_w: f32,
    moment_w: f32,
}

fn sg_table_taylor(lambda: f32) -> TaylorParams {
    let loc = sg_table_locate(lambda);
    let j = 3u * loc.i;
    let head = mix(sg_table.rows[j], sg_table.rows[j + 3u], loc.f);
    let w03 = mix(sg_table.rows[j + 1u], sg_table.rows[j + 4u], loc.f);
    let w4 = mix(sg_table.rows[j + 2u].x, sg_table.rows[j + 5u].x, loc.f);
    var p: TaylorParams;
    p.u0 = head.y * lambda;
    p.w = Series5(w03, w4);
    p.solid_w = head.z;
    p.moment_w = head.w;
    return p;
}
