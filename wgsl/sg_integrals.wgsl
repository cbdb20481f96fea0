// #import consts
// #import polygon
// #import ltc
// #import broad
// #import exact
// #import sg_table
//
// I = ∫_P exp(λ(μ·ω - 1)) dω by each method (src/math/method.rs). `world` holds the
// polygon's points relative to the shading point; `axis` is unit length.

// 2π/λ (1 - e^{-2λ}): the SG's sphere integral, the methods' normalisation.
fn sg_lobe_total(lambda: f32) -> f32 {
    let x = 2.0 * lambda;
    var one_minus_exp = 1.0 - exp(-x);
    if (x < 1e-3) {
        one_minus_exp = x * (1.0 - 0.5 * x);
    }
    return 2.0 * PI * one_minus_exp / lambda;
}

// The integral of a positive function over part of the sphere lies in [0, total]; a model
// (a fit, a quadrature in f32) may stray past either end by its error
// (src/math/method.rs `integrate` clamps the same way).
fn sg_clamp_to_lobe(v: f32, lambda: f32) -> f32 {
    return clamp(v, 0.0, sg_lobe_total(lambda));
}

// The paper: one LTC diag(a, a, 1) with a from the table.
fn sg_integral_ltc(lambda: f32, axis: vec3f, world: ptr<function, Polygon>) -> f32 {
    var local = polygon_local(world, axis);
    if (local.n == 0u) {
        return 0.0;
    }
    var up = polygon_clip(&local, true);
    let a = sg_table_paper_a(lambda);
    return sg_clamp_to_lobe(sg_lobe_total(lambda) * ltc_integral(&up, 1.0 / (a * a)), lambda);
}

// A polygon prepared once for several SG integrals over it (the chain's terms over one
// piece): its unit directions counter-clockwise (n = 0 when its plane holds the shading
// point; polygon_in_frame), and what the broad terms need of it, which no rotation changes:
// its solid angle and first-moment vector.
struct SgPolygon {
    unit: Polygon,
    solid_angle: f32,
    moment: vec3f,
}

fn sg_polygon(world: ptr<function, Polygon>) -> SgPolygon {
    var unit = polygon_in_frame(world, mat3x3f(vec3f(1.0, 0.0, 0.0), vec3f(0.0, 1.0, 0.0), vec3f(0.0, 0.0, 1.0)));
    return SgPolygon(unit, broad_solid_angle(&unit), broad_first_moment(&unit));
}

// sgltc's method: five Taylor lobes, plus broad-lobe terms where the table has them.
fn sg_integral_taylor(lambda: f32, axis: vec3f, world: ptr<function, Polygon>) -> f32 {
    var p = sg_polygon(world);
    return sg_integral_taylor_prepared(lambda, axis, &p);
}

// The same over a prepared polygon: only the rotation into the lobe's frame, the clip and the
// series are the lobe's own.
fn sg_integral_taylor_prepared(lambda: f32, axis: vec3f, prepared: ptr<function, SgPolygon>) -> f32 {
    let n = (*prepared).unit.n;
    if (n == 0u) {
        return 0.0;
    }
    let basis = frame_basis(axis);
    var local: Polygon;
    local.n = n;
    for (var i = 0u; i < n; i++) {
        local.v[i] = (*prepared).unit.v[i] * basis;
    }
    var up = polygon_clip(&local, true);
    let p = sg_table_taylor(lambda);
    let e = ltc_series(&up, p.u0);
    let broad = p.solid_w * (*prepared).solid_angle / (4.0 * PI) + p.moment_w * dot((*prepared).moment, axis) / PI;
    let v = dot(p.w.lo, e.lo) + p.w.hi * e.hi + broad;
    return sg_clamp_to_lobe(sg_lobe_total(lambda) * v, lambda);
}

fn sg_integral_exact(lambda: f32, axis: vec3f, world: ptr<function, Polygon>) -> f32 {
    var local = polygon_local(world, axis);
    if (local.n == 0u) {
        return 0.0;
    }
    return sg_clamp_to_lobe(exact_integral(&local, lambda), lambda);
}
