// #import consts
//
// Surface reflection, the parts that need no table: GGX with separable Smith masking and
// Schlick Fresnel, and GGX sampling. brdf_coupled.wgsl adds the diffuse term coupled to it
// and the whole BRDF. Mirrors src/math/brdf.rs, function for function.

// F90 = saturate(BRDF_F90_PER_F0 · mean(F0)) (src/math/brdf.rs `F90_PER_F0`).
const BRDF_F90_PER_F0: f32 = 50.0;

fn brdf_ggx_d(n_h: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let d = n_h * n_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// Smith G1 for GGX: 2 n·v / (n·v + sqrt(α² + (1 - α²)(n·v)²)).
fn brdf_smith_g1(n_v: f32, alpha: f32) -> f32 {
    let c = max(n_v, 1e-4);
    let a2 = alpha * alpha;
    return 2.0 * c / (c + sqrt(a2 + (1.0 - a2) * c * c));
}

fn brdf_smith_g2(n_l: f32, n_v: f32, alpha: f32) -> f32 {
    return brdf_smith_g1(n_l, alpha) * brdf_smith_g1(n_v, alpha);
}

// Schlick's grazing reflectance, as in Unreal Engine 4: F0 = 0 (MTL `Ks 0 0 0`) means no
// specular reflection at all, even at grazing angles.
fn brdf_f90(f0: vec3f) -> f32 {
    return clamp(BRDF_F90_PER_F0 * (f0.r + f0.g + f0.b) / 3.0, 0.0, 1.0);
}

// Schlick's Fresnel F0 + (F90 - F0)(1 - cos θ_d)^5.
fn brdf_schlick(f0: vec3f, cos_d: f32) -> vec3f {
    let m = 1.0 - clamp(cos_d, 0.0, 1.0);
    let m2 = m * m;
    return f0 + (vec3f(brdf_f90(f0)) - f0) * (m2 * m2 * m);
}

// The GGX part of f(l, v) · (n·l) for unit n, l, v; zero below either horizon
// (brdf::spec_eval_cos).
fn brdf_spec_eval_cos(n: vec3f, l: vec3f, v: vec3f, f0: vec3f, alpha: f32) -> vec3f {
    let n_l = dot(n, l);
    let n_v = dot(n, v);
    if (n_l <= 0.0 || n_v <= 0.0) {
        return vec3f(0.0);
    }
    let h = normalize(l + v);
    let spec = brdf_ggx_d(max(dot(n, h), 0.0), alpha) * brdf_smith_g2(n_l, n_v, alpha) / (4.0 * n_v);
    return brdf_schlick(f0, dot(h, v)) * spec;
}

// Anisotropic GGX D(h) for unit h in the tangent frame (x the tangent, z the normal), α_t
// along the tangent and α_b across (brdf::ggx_d_aniso).
fn brdf_ggx_d_aniso(h: vec3f, alpha_t: f32, alpha_b: f32) -> f32 {
    if (h.z <= 0.0) {
        return 0.0;
    }
    let s = h.x / alpha_t;
    let t = h.y / alpha_b;
    let q = s * s + t * t + h.z * h.z;
    return 1.0 / (PI * alpha_t * alpha_b * q * q);
}

// Smith G1 of anisotropic GGX, v unit in the tangent frame (brdf::smith_g1_aniso).
fn brdf_smith_g1_aniso(v: vec3f, alpha_t: f32, alpha_b: f32) -> f32 {
    let c = max(v.z, 1e-4);
    let s = alpha_t * v.x;
    let t = alpha_b * v.y;
    return 2.0 * c / (c + sqrt(s * s + t * t + c * c));
}

// The tangent frame (columns: tangent, n × tangent, n) of normal n and tangent t (unit,
// across n).
fn brdf_tangent_frame(n: vec3f, t: vec3f) -> mat3x3f {
    return mat3x3f(t, cross(n, t), n);
}

// A half vector from GGX's distribution of visible normals for view o (local frame, z = n,
// unit, o.z > 0), Heitz 2018 (JCGT 7(4)); density brdf_vndf_pdf. Mirrors brdf::sample_vndf.
fn brdf_sample_vndf(o: vec3f, alpha: f32, u1: f32, u2: f32) -> vec3f {
    let vh = normalize(vec3f(alpha * o.x, alpha * o.y, o.z));
    let lensq = vh.x * vh.x + vh.y * vh.y;
    let t1 = select(vec3f(1.0, 0.0, 0.0), vec3f(-vh.y, vh.x, 0.0) * inverseSqrt(lensq), lensq > 0.0);
    let t2 = cross(vh, t1);
    let r = sqrt(u1);
    let phi = 2.0 * PI * u2;
    let p1 = r * cos(phi);
    let s = 0.5 * (1.0 + vh.z);
    let p2 = (1.0 - s) * sqrt(max(1.0 - p1 * p1, 0.0)) + s * r * sin(phi);
    let nh = p1 * t1 + p2 * t2 + sqrt(max(1.0 - p1 * p1 - p2 * p2, 0.0)) * vh;
    return normalize(vec3f(alpha * nh.x, alpha * nh.y, max(nh.z, 0.0)));
}

// Density per solid angle of the reflected direction i = reflect(o, h) of brdf_sample_vndf:
// G1(o) D(h) / (4 o.z), h = normalize(i + o) (local frame). Mirrors brdf::vndf_pdf.
fn brdf_vndf_pdf(i: vec3f, o: vec3f, alpha: f32) -> f32 {
    let h = i + o;
    let len = length(h);
    if (!(h.z > 0.0)) {
        return 0.0;
    }
    return brdf_ggx_d(h.z / len, alpha) * brdf_smith_g1(o.z, alpha) / (4.0 * o.z);
}
