// #import bindings/tables
// #import ltc
//
// The SG -> LTC lookup: the fitted table interpolated linearly in log2 λ. Mirrors
// src/math/sg_table.rs; packed by src/gpu/sg_table.rs (layout in bindings/tables.wgsl).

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
