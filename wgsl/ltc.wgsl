// Clamped-cosine integrals under M = diag(a, a, 1), u = 1/a², and their Taylor series in u.
// Mirrors src/math/ltc.rs, where the formulas are derived. For an edge a -> b with
// c = a x b, h² = c.x² + c.y²:  S(u) = h² u + c.z² u²,  X(u) = (a.x b.x + a.y b.y) u + a.z b.z,
// and the edge term is atan2(√S, X) c.z u / √S.

const LTC_INV_TWO_PI: f32 = 0.15915494309189535;
const LTC_TERMS: u32 = 5u;

fn ltc_edge(a: vec3f, b: vec3f, u: f32) -> f32 {
    let c = cross(a, b);
    let s0 = (c.x * c.x + c.y * c.y) * u + c.z * c.z * u * u;
    if (!(s0 > 0.0)) {
        return 0.0;
    }
    let x0 = (a.x * b.x + a.y * b.y) * u + a.z * b.z;
    let r = inverseSqrt(s0);
    return atan2(s0 * r, x0) * c.z * u * r;
}

// E(P; u): the normalised LTC lobe integrated over a clipped (upper) polygon.
fn ltc_integral(p: Polygon, u: f32) -> f32 {
    var sum = 0.0;
    for (var i = 0u; i < p.n; i++) {
        sum += ltc_edge(p.v[i], p.v[(i + 1u) % p.n], u);
    }
    return sum * LTC_INV_TWO_PI;
}

// Taylor coefficients in t of the edge term at u = u0 (1 + t) (src/math/ltc.rs::edge_series).
fn ltc_edge_series(a: vec3f, b: vec3f, u0: f32) -> array<f32, LTC_TERMS> {
    var out: array<f32, LTC_TERMS>;
    let c = cross(a, b);
    let h2 = c.x * c.x + c.y * c.y;
    let cz2 = c.z * c.z;
    let p = a.x * b.x + a.y * b.y;
    let q = a.z * b.z;
    let s = vec3f(h2 * u0 + cz2 * u0 * u0, h2 * u0 + 2.0 * cz2 * u0 * u0, cz2 * u0 * u0);
    if (!(s.x > 0.0)) {
        return out;
    }
    let x0 = p * u0 + q;
    let x1 = p * u0;
    // r = S^(-1/2): k s0 r_k = (-1/2 - (k-1)) s1 r_{k-1} + (-1 - (k-2)) s2 r_{k-2}.
    let inv_s0 = 1.0 / s.x;
    var r: array<f32, LTC_TERMS>;
    r[0] = sqrt(inv_s0);
    for (var k = 1u; k < LTC_TERMS; k++) {
        let kf = f32(k);
        var acc = (0.5 - kf) * s.y * r[k - 1u];
        if (k >= 2u) {
            acc += (1.0 - kf) * s.z * r[k - 2u];
        }
        r[k] = acc * inv_s0 / kf;
    }
    // w = 1 / (X² + S).
    let qq = vec3f(x0 * x0 + s.x, 2.0 * x0 * x1 + s.y, x1 * x1 + s.z);
    let inv_q0 = 1.0 / qq.x;
    var w: array<f32, LTC_TERMS>;
    for (var k = 0u; k < LTC_TERMS; k++) {
        var acc = select(0.0, 1.0, k == 0u);
        if (k >= 1u) {
            acc -= qq.y * w[k - 1u];
        }
        if (k >= 2u) {
            acc -= qq.z * w[k - 2u];
        }
        w[k] = acc * inv_q0;
    }
    // dθ/dt = u0 L w r with L = (q h² + (2 q c.z² - p h²) u) / 2; θ = θ0 + ∫.
    let l1 = (2.0 * q * cz2 - p * h2) * u0 * 0.5;
    let l = vec2f(u0 * (q * h2 * 0.5 + l1), u0 * l1);
    var lw: array<f32, LTC_TERMS>;
    for (var k = 0u; k < LTC_TERMS; k++) {
        lw[k] = l.x * w[k];
        if (k >= 1u) {
            lw[k] += l.y * w[k - 1u];
        }
    }
    var theta: array<f32, LTC_TERMS>;
    theta[0] = atan2(s.x * r[0], x0);
    for (var k = 1u; k < LTC_TERMS; k++) {
        var d = 0.0;
        for (var j = 0u; j < k; j++) {
            d += lw[j] * r[k - 1u - j];
        }
        theta[k] = d / f32(k);
    }
    // term = c.z u0 (1 + t) θ r.
    var prev = 0.0;
    for (var k = 0u; k < LTC_TERMS; k++) {
        var m = 0.0;
        for (var j = 0u; j <= k; j++) {
            m += theta[j] * r[k - j];
        }
        out[k] = c.z * u0 * (m + prev);
        prev = m;
    }
    return out;
}

fn ltc_series(p: Polygon, u0: f32) -> array<f32, LTC_TERMS> {
    var sum: array<f32, LTC_TERMS>;
    for (var i = 0u; i < p.n; i++) {
        let e = ltc_edge_series(p.v[i], p.v[(i + 1u) % p.n], u0);
        for (var k = 0u; k < LTC_TERMS; k++) {
            sum[k] += e[k];
        }
    }
    for (var k = 0u; k < LTC_TERMS; k++) {
        sum[k] *= LTC_INV_TWO_PI;
    }
    return sum;
}
