// #import bindings/tables
// #import ltc
// #import asg_ltc
//
// The ASG -> LTC lookup: the fitted table interpolated bilinearly in log2 λ and log2 (μ/λ).
// Mirrors src/math/asg_table.rs; packed by src/gpu/asg_table.rs (layout in bindings/tables.wgsl).

struct AsgTableLocation {
    // The four rows' first index, λ-major: k00, k01 (next ratio), k10 (next λ), k11.
    k: vec4u,
    f: vec2f,
}

fn asg_table_axis(x: f32, count: f32) -> vec2f {
    let c = clamp(x, 0.0, count - 1.0);
    let i = min(floor(c), count - 2.0);
    return vec2f(i, c - i);
}

fn asg_table_locate(lambda: f32, mu: f32) -> AsgTableLocation {
    let h = asg_table.header;
    let row = asg_table_axis((log2(lambda) - h.x) * h.y, h.z);
    let col = asg_table_axis((1.0 - log2(mu / lambda) / asg_table.header2.x) * (h.w - 1.0), h.w);
    let ratios = u32(h.w);
    let k00 = 3u * (u32(row.x) * ratios + u32(col.x));
    return AsgTableLocation(vec4u(k00, k00 + 3u, k00 + 3u * ratios, k00 + 3u * ratios + 3u), vec2f(row.y, col.y));
}

// Row r (0, 1 or 2) of the cell, interpolated.
fn asg_table_row(loc: AsgTableLocation, r: u32) -> vec4f {
    let lo = mix(asg_table.rows[loc.k.x + r], asg_table.rows[loc.k.y + r], loc.f.y);
    let hi = mix(asg_table.rows[loc.k.z + r], asg_table.rows[loc.k.w + r], loc.f.y);
    return mix(lo, hi, loc.f.x);
}

// The paper-form LTC's u = (1/a_x², 1/a_y²).
fn asg_table_paper_u(lambda: f32, mu: f32) -> vec2f {
    let s = asg_table_row(asg_table_locate(lambda, mu), 0u).xy;
    return vec2f(lambda, mu) / (s * s);
}

struct AsgTaylorParams {
    line: AnisoLine,
    w: Series5,
    cosine_w: f32,
}

fn asg_table_taylor(lambda: f32, mu: f32) -> AsgTaylorParams {
    let loc = asg_table_locate(lambda, mu);
    let head = asg_table_row(loc, 0u);
    let w03 = asg_table_row(loc, 1u);
    let tail = asg_table_row(loc, 2u);
    let u0 = head.zw * vec2f(lambda, mu);
    var p: AsgTaylorParams;
    // The line from the clamped cosine (1, 1) through u0 (src/math/ltc.rs `through_cosine`).
    p.line = AnisoLine(u0, u0 - vec2f(1.0));
    p.w = Series5(w03, tail.x);
    p.cosine_w = tail.y;
    return p;
}
