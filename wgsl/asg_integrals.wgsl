// #import consts
// #import polygon
// #import ltc
// #import asg_ltc
// #import asg_table
//
// Integrals of an anisotropic SG A(v) = max(v·z, 0) exp(−λ (v·x)² − μ (v·y)²) over polygons:
// the paper-form LTC and sgltc's best. Mirrors src/math/asg_method.rs and asg.rs.

// 1 − e^(−k(ψ)), k(ψ) = λμ / (μ cos²ψ + λ sin²ψ); `k` = (λμ, μ, λ).
fn asg_total_integrand(psi: f32, k: vec3f) -> f32 {
    let c = cos(psi);
    let s = sin(psi);
    let q = k.x / (k.y * c * c + k.z * s * s);
    // 1 − e^(−q) without cancellation for small q (WGSL has no expm1).
    return select(1.0 - exp(-q), q * (1.0 - 0.5 * q), q < 1e-3);
}

fn asg_total_pair(c: f32, d: f32, k: vec3f) -> f32 {
    return asg_total_integrand(c - d, k) + asg_total_integrand(c + d, k);
}

// The lobe's total by one 15-point Gauss–Kronrod panel (the nodes of src/math/exact.rs) in ψ,
// where tan φ = √(λ/μ) tan ψ: (2/√(λμ)) ∫₀^(π/2) (1 − e^(−k(ψ))) dψ (src/math/asg.rs
// `Asg::total_fast`).
fn asg_total(lambda: f32, mu: f32) -> f32 {
    // Sharp across the tangent (μ > SHARP_MU of src/math/asg.rs): 1 − e^(−k) is 1 at every node.
    if (mu > 40.0) {
        return PI * inverseSqrt(lambda * mu);
    }
    let k = vec3f(lambda * mu, mu, lambda);
    let c = 0.25 * PI;
    let h = 0.25 * PI;
    var sum = 0.20948214108472782 * asg_total_integrand(c, k);
    sum += 0.022935322010529224 * asg_total_pair(c, h * 0.9914553711208126, k);
    sum += 0.06309209262997856 * asg_total_pair(c, h * 0.9491079123427585, k);
    sum += 0.10479001032225019 * asg_total_pair(c, h * 0.8648644233597691, k);
    sum += 0.14065325971552592 * asg_total_pair(c, h * 0.7415311855993945, k);
    sum += 0.1690047266392679 * asg_total_pair(c, h * 0.5860872354676911, k);
    sum += 0.19035057806478542 * asg_total_pair(c, h * 0.4058451513773972, k);
    sum += 0.20443294007529889 * asg_total_pair(c, h * 0.20778495500789848, k);
    return 2.0 * inverseSqrt(lambda * mu) * sum * h;
}

// The part of `world` above the lobe's equator, in its frame (x, z × x, z).
fn asg_upper(world: ptr<function, Polygon>, x: vec3f, z: vec3f) -> Polygon {
    var local = polygon_in_frame(world, mat3x3f(x, cross(z, x), z));
    return polygon_clip(&local, true);
}

// The paper's construction one dimension up: one LTC diag(a_x, a_y, 1), normalised by the total.
fn asg_integral_ltc(lambda: f32, mu: f32, x: vec3f, z: vec3f, world: ptr<function, Polygon>) -> f32 {
    var up = asg_upper(world, x, z);
    if (up.n < 3u) {
        return 0.0;
    }
    let total = asg_total(lambda, mu);
    return clamp(total * asg_ltc_integral(&up, asg_table_paper_u(lambda, mu)), 0.0, total);
}

// best: five Taylor lobes along the fitted line of LTCs, and the clamped cosine where fitted.
fn asg_integral_taylor(lambda: f32, mu: f32, x: vec3f, z: vec3f, world: ptr<function, Polygon>) -> f32 {
    var up = asg_upper(world, x, z);
    if (up.n < 3u) {
        return 0.0;
    }
    let p = asg_table_taylor(lambda, mu);
    let e = asg_ltc_series(&up, p.line);
    var v = dot(p.w.lo, e.lo) + p.w.hi * e.hi;
    if (p.cosine_w != 0.0) {
        v += p.cosine_w * ltc_integral(&up, 1.0);
    }
    let total = asg_total(lambda, mu);
    return clamp(total * v, 0.0, total);
}
