// #import consts
// #import frame
//
// Anisotropic spherical Gaussians A(v) = max(v·z, 0) exp(−λ (v·x)² − μ (v·y)²), λ ≥ μ, of unit
// amplitude (an amplitude travels beside them): the anisotropic GGX lobe, its warp to
// reflected directions, and products with SGs and ASGs by Laplace's method. Mirrors
// src/math/asg.rs (docs/method.md §5.6, §5.7).

struct Asg {
    x: vec3f,
    y: vec3f,
    z: vec3f,
    lambda: f32,
    mu: f32,
}

// The lobe about the unit `axis` with sharpness `lambda` along `tangent` (projected across the
// axis; not parallel to it) and `mu` across; swapped to keep λ ≥ μ (Asg::new).
fn asg_new(axis: vec3f, tangent: vec3f, lambda: f32, mu: f32) -> Asg {
    let x = normalize(tangent - dot(tangent, axis) * axis);
    let y = cross(axis, x);
    if (mu > lambda) {
        return Asg(y, -x, axis, mu, lambda);
    }
    return Asg(x, y, axis, lambda, mu);
}

// Anisotropic GGX about n, α_t along the unit tangent t (across n), α_b across it:
// D ≈ asg_ggx_amplitude · A with sharpness 1/α² in each direction (Asg::ggx_ndf).
fn asg_ggx_ndf(n: vec3f, t: vec3f, alpha_t: f32, alpha_b: f32) -> Asg {
    return asg_new(n, t, 1.0 / (alpha_t * alpha_t), 1.0 / (alpha_b * alpha_b));
}

fn asg_ggx_amplitude(alpha_t: f32, alpha_b: f32) -> f32 {
    return 1.0 / (PI * alpha_t * alpha_b);
}

// The lobe about `axis` whose exponent is −(m.x s² + 2 m.y s t + m.z t²) in coordinates (s, t)
// along e1, e2; its sharpnesses the form's eigenvalues. `ok` false unless positive definite.
struct AsgResult {
    lobe: Asg,
    amplitude: f32,
    ok: bool,
}

fn asg_from_form(axis: vec3f, e1: vec3f, e2: vec3f, m: vec3f) -> AsgResult {
    let mean = 0.5 * (m.x + m.z);
    let half_gap = sqrt(0.25 * (m.x - m.z) * (m.x - m.z) + m.y * m.y);
    let big = mean + half_gap;
    let small = mean - half_gap;
    var v = select(vec2f(0.0, 1.0), vec2f(1.0, 0.0), m.x >= m.z);
    if (abs(m.y) > 1e-30) {
        v = vec2f(m.y, big - m.x);
    }
    let ok = small > 0.0;
    return AsgResult(asg_new(axis, e1 * v.x + e2 * v.y, big, max(small, 1e-30)), 1.0, ok);
}

// The NDF lobe warped to reflected directions for o (unit, away from the surface), through
// the warp's Jacobian at h = n (Asg::warp_ndf).
fn asg_warp_ndf(ndf: Asg, o: vec3f) -> AsgResult {
    let n = ndf.z;
    let n_o = dot(n, o);
    let r = normalize(2.0 * n_o * n - o);
    let no = max(n_o, 1e-4);
    let across = o - n_o * n;
    let e1 = select(ndf.x, normalize(across), length(across) > 1e-6);
    let e2 = cross(n, e1);
    let xa = dot(ndf.x, e1);
    let xb = dot(ndf.x, e2);
    let ya = dot(ndf.y, e1);
    let yb = dot(ndf.y, e2);
    let q = vec3f(ndf.lambda * xa * xa + ndf.mu * ya * ya, ndf.lambda * xa * xb + ndf.mu * ya * yb,
        ndf.lambda * xb * xb + ndf.mu * yb * yb);
    let j1 = 0.5;
    let j2 = 0.5 / no;
    let u1 = normalize(dot(o, e1) * n + n_o * e1);
    return asg_from_form(r, u1, e2, vec3f(q.x * j1 * j1, q.y * j1 * j2, q.z * j2 * j2));
}

// A factor of a product, as its logarithm c ln(z·ω) + s (z·ω − 1) − λ (x·ω)² − μ (y·ω)²: an
// ASG is c = 1, s = 0; the SG exp(λ_s (a·ω − 1)) is c = 0, s = λ_s, λ = μ = 0 about a.
struct LogFactor {
    x: vec3f,
    y: vec3f,
    z: vec3f,
    // (c, s, λ, μ)
    k: vec4f,
}

fn asg_factor(a: Asg) -> LogFactor {
    return LogFactor(a.x, a.y, a.z, vec4f(1.0, 0.0, a.lambda, a.mu));
}

fn asg_sg_factor(axis: vec3f, sharpness: f32) -> LogFactor {
    return LogFactor(axis, axis, axis, vec4f(0.0, sharpness, 0.0, 0.0));
}

fn asg_factor_value(f: LogFactor, w: vec3f) -> f32 {
    let z0 = dot(f.z, w);
    let s = dot(f.x, w);
    let t = dot(f.y, w);
    let cos = select(0.0, f.k.x * log(max(z0, 1e-30)), f.k.x != 0.0);
    return cos + f.k.y * (z0 - 1.0) - f.k.z * s * s - f.k.w * t * t;
}

// Gradient (xy) and Hessian (m11, m12, m22) at w in the tangent coordinates along e1, e2.
struct FactorDerivatives {
    grad: vec2f,
    hess: vec3f,
    ok: bool,
}

fn asg_factor_derivatives(f: LogFactor, w: vec3f, e1: vec3f, e2: vec3f) -> FactorDerivatives {
    let x0 = dot(f.x, w);
    let x = vec2f(dot(f.x, e1), dot(f.x, e2));
    let y0 = dot(f.y, w);
    let y = vec2f(dot(f.y, e1), dot(f.y, e2));
    let z0 = dot(f.z, w);
    let z = vec2f(dot(f.z, e1), dot(f.z, e2));
    let ok = f.k.x == 0.0 || z0 > 1e-6;
    let c_over = select(0.0, f.k.x / max(z0, 1e-6), f.k.x != 0.0);
    let lin = c_over + f.k.y;
    let grad = lin * z - 2.0 * f.k.z * x0 * x - 2.0 * f.k.w * y0 * y;
    let zz = vec3f(z.x * z.x, z.x * z.y, z.y * z.y);
    let xx = vec3f(x.x * x.x, x.x * x.y, x.y * x.y);
    let yy = vec3f(y.x * y.x, y.x * y.y, y.y * y.y);
    let d = vec3f(1.0, 0.0, 1.0);
    let hess = -lin * z0 * d - c_over * zz / max(z0, 1e-6) - 2.0 * f.k.z * (xx - x0 * x0 * d)
        - 2.0 * f.k.w * (yy - y0 * y0 * d);
    return FactorDerivatives(grad, hess, ok);
}

// The product of an ASG (factor a) with an SG or ASG (factor b) as amplitude · A' by
// Laplace's method: Newton steps to the peak, then A' with the curvature there
// (src/math/asg.rs `laplace_product`).
fn asg_product(a: LogFactor, b: LogFactor) -> AsgResult {
    let wa = a.k.y + 0.5 * (a.k.z + a.k.w);
    let wb = b.k.y + 0.5 * (b.k.z + b.k.w);
    var w = wa * a.z + wb * b.z;
    w = select(a.z, normalize(w), length(w) > 1e-20);
    if (dot(w, a.z) <= 1e-6) {
        w = a.z;
    }
    var peak = w;
    var e1 = vec3f(1.0, 0.0, 0.0);
    var e2 = vec3f(0.0, 1.0, 0.0);
    var hess = vec3f(0.0);
    var failed = AsgResult(asg_new(a.z, a.x, 1.0, 1.0), 0.0, false);
    for (var i = 0u; i < 8u; i++) {
        let basis = frame_basis(w);
        let f1 = asg_factor_derivatives(a, w, basis[0], basis[1]);
        let f2 = asg_factor_derivatives(b, w, basis[0], basis[1]);
        if (!(f1.ok && f2.ok)) {
            return failed;
        }
        let g = f1.grad + f2.grad;
        hess = f1.hess + f2.hess;
        let det = hess.x * hess.z - hess.y * hess.y;
        if (!(det > 0.0 && hess.x < 0.0)) {
            return failed;
        }
        let d1 = -(hess.z * g.x - hess.y * g.y) / det;
        let d2 = -(-hess.y * g.x + hess.x * g.y) / det;
        peak = w;
        e1 = basis[0];
        e2 = basis[1];
        w = normalize(w + d1 * e1 + d2 * e2);
        if (d1 * d1 + d2 * d2 < 1e-12) {
            break;
        }
    }
    var out = asg_from_form(peak, e1, e2, -0.5 * hess - vec3f(0.5, 0.0, 0.5));
    out.amplitude = exp(asg_factor_value(a, peak) + asg_factor_value(b, peak));
    return out;
}
