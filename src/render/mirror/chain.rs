//! The interreflection chain of `wgsl/interreflection.wgsl`, summed over the reflector
//! triangles as `wgsl/receiver.wgsl` sums it, in f64 for one receiver point: for tests of
//! the shader and for looking into single pixels.

use super::radiance::{diffuse_alpha as diffuse_alpha_of, Lobe, Radiance};
use crate::math::asg::Asg;
use crate::math::asg_method;
use crate::math::asg_table::AsgTable;
use crate::math::brdf::{diffuse_exitance, schlick, smith_g1_aniso, smith_g2, spec_albedo, spec_eval_cos};
use crate::math::frame;
use crate::math::method::{integrate, Method};
use crate::math::polygon::clip_upper;
use crate::math::polygon::Case;
use crate::math::sg::Sg;
use crate::math::sg_table::SgTable;
use crate::render::gpu_scene::Reflectors;
use glam::{DVec3, Vec3};
use std::f64::consts::PI;

/// A receiver point's BRDF parameters.
#[derive(Clone, Copy, Debug)]
pub struct Receiver {
    /// Position.
    pub x: DVec3,
    /// Unit normal.
    pub n: DVec3,
    /// Unit direction to the viewer.
    pub o: DVec3,
    /// Lambert albedo.
    pub albedo: DVec3,
    /// Schlick F0.
    pub f0: DVec3,
    /// GGX α (across `tangent`).
    pub alpha: f64,
    /// GGX α along `tangent`: `alpha` for an isotropic receiver.
    pub alpha_t: f64,
    /// Unit anisotropy tangent, across `n`.
    pub tangent: DVec3,
}

/// Polygons up to the first solid angle (sr) take the refined receiver, from the second on the
/// paper's form, blended linearly between (`REFINED_FULL_SOLID_ANGLE`, `REFINED_MAX_SOLID_ANGLE`
/// in `wgsl/consts.wgsl`, applied by `refined_weight` in `wgsl/refined.wgsl`): what the refined form takes as constant over a polygon is
/// not, over one that fills much of the view beside the receiver, and the paper's does better.
pub const REFINED_SOLID_ANGLES: [f64; 2] = [0.2, 0.4];

/// How much of the refined receiver's negative rest a polygon of solid angle `omega` takes
/// (`refined_negative_weight` in `wgsl/refined.wgsl`): all up to half the solid angle `2π/λ`
/// of the SG core of sharpness `lambda`, none from twice it.
pub fn negative_weight(omega: f64, lambda: f64) -> f64 {
    let core = 2.0 * PI / lambda.max(1e-4);
    ((2.0 * core - omega) / (1.5 * core)).clamp(0.0, 1.0)
}

/// The refined form's weight for a polygon of solid angle `omega`.
pub fn refined_weight(omega: f64) -> f64 {
    let [full, max] = REFINED_SOLID_ANGLES;
    ((max - omega) / (max - full)).clamp(0.0, 1.0)
}

/// One SG integral of the chain: the case, and the RGB factor it is multiplied by.
pub struct Term {
    /// The SG and the spherical polygon.
    pub case: Case,
    /// The SG's amplitude.
    pub amplitude: f64,
    /// RGB factor of the integral.
    pub weight: DVec3,
}

/// The receiver's GGX lobe as the chain sees it (`ir_receiver`): an SG, or for an anisotropic
/// receiver an ASG with its amplitude; and F G / (4 n·o) at the lobe's axis.
struct SpecLobe {
    sg: Sg,
    asg: Option<(Asg, f64)>,
    h: DVec3,
}

fn spec_lobe(r: &Receiver, o_local: DVec3) -> SpecLobe {
    let n_o = r.n.dot(r.o).max(1e-4);
    let sg = Sg::ggx_ndf(DVec3::Z, r.alpha).warp_ndf(o_local);
    if r.alpha_t == r.alpha {
        let h = (sg.axis + o_local).normalize();
        let g = smith_g2(sg.axis.z.max(1e-4), n_o, r.alpha);
        return SpecLobe { sg, asg: None, h: schlick(r.f0, h.dot(o_local)) * (g / (4.0 * n_o)) };
    }
    let t = frame::to_local(r.tangent, r.n);
    let warped =
        Asg::ggx_ndf(DVec3::Z, t, r.alpha_t, r.alpha).ok().and_then(|(ndf, amp)| Some((ndf.warp_ndf(o_local)?, amp)));
    let Some((lobe, amplitude)) = warped else { return SpecLobe { sg, asg: None, h: DVec3::ZERO } };
    let b = DVec3::Z.cross(t);
    let in_tangent_frame = |v: DVec3| DVec3::new(v.dot(t), v.dot(b), v.z);
    let axis = lobe.z;
    let l_t = DVec3::new(axis.dot(t), axis.dot(b), axis.z.max(1e-4));
    let g = smith_g1_aniso(l_t, r.alpha_t, r.alpha) * smith_g1_aniso(in_tangent_frame(o_local), r.alpha_t, r.alpha);
    let h = (axis + o_local).normalize();
    SpecLobe { sg, asg: Some((lobe, amplitude)), h: schlick(r.f0, h.dot(o_local)) * (g / (4.0 * n_o)) }
}

/// The ASG integral the shader takes for `method` (`ir_asg_integral`: the table's `best` for
/// `exact` too), times `amplitude`.
fn asg_integral(method: Method, lobe: &Asg, amplitude: f64, q: &[DVec3], table: &AsgTable) -> f64 {
    let m = if method == Method::Ltc { Method::Ltc } else { Method::Taylor };
    if amplitude > 0.0 {
        amplitude * asg_method::integrate(m, lobe, q, table)
    } else {
        0.0
    }
}

/// What the reflectors send, as the chain reads it: their radiance records, the lights they
/// carry, and each light's visibility at a reflector point (`shadow_at(light, y)`; on the GPU
/// the shadow maps'), which a lobe's footprint takes in place of the records' mean.
pub struct Lighting<'a> {
    /// One record per reflector triangle.
    pub radiance: &'a [Radiance],
    /// Lights (lobes per record) in use.
    pub lights: usize,
    /// Light `l`'s visibility at reflector point `y`, in [0, 1].
    pub shadow_at: &'a dyn Fn(usize, DVec3) -> f64,
}

/// `lobe_shadow` of `wgsl/lobe_shadow.wgsl`: the factor on a lobe's amplitude that
/// trades its triangle's mean shadow for the shadow over the lobe's footprint on it, as far as
/// the lobe's core is small beside the triangle's solid angle `omega` seen from `x`.
fn lobe_shadow(v: [DVec3; 3], nt: DVec3, x: DVec3, lobe: &Lobe, light: usize, omega: f64, lighting: &Lighting) -> f64 {
    let lambda = lobe.sharpness.max(1e-4);
    let w = (omega * lambda / (2.0 * PI)).clamp(0.0, 1.0);
    if lobe.shadow <= 0.0 || lobe.shadow >= 1.0 || w <= 0.0 {
        return 1.0;
    }
    let d = -lobe.axis;
    let sigma = lambda.sqrt().recip().min(1.0);
    let (t, b) = frame::basis(d);
    let meet = |dir: DVec3| {
        let toward = nt.dot(dir);
        (toward <= -1e-6).then(|| barycentric(x + dir * (nt.dot(v[0] - x) / toward), v))
    };
    let (mut sum, mut weight) = (0.0, 0.0);
    for k in 0..5 {
        let (dir, wk) = if k == 0 {
            (d, 1.0)
        } else {
            let phi = k as f64 * 0.5 * PI;
            let s = sigma.sin();
            (t * (s * phi.cos()) + b * (s * phi.sin()) + d * sigma.cos(), (-0.5f64).exp())
        };
        let Some(c) = meet(dir) else { continue };
        if c.min_element() < 0.0 {
            continue;
        }
        sum += wk * (lighting.shadow_at)(light, v[0] * c.x + v[1] * c.y + v[2] * c.z);
        weight += wk;
    }
    if weight <= 0.0 {
        // The footprint beside T: T sends from its part nearest it.
        let Some(c) = meet(d) else { return 1.0 };
        let c = c.max(DVec3::ZERO);
        sum = (lighting.shadow_at)(light, (v[0] * c.x + v[1] * c.y + v[2] * c.z) / (c.x + c.y + c.z));
        weight = 1.0;
    }
    1.0 + w * (sum / (weight * lobe.shadow) - 1.0)
}

/// A signed rest taken constant over a polygon of `count` vertices and solid angle `omega`
/// (`refined_rest_over` in `wgsl/refined.wgsl`), from its value at the mean direction and the
/// sum of its positive parts at the vertices: the positive part's mean over the mean direction
/// (weight 2) and the vertices, the negative part at the mean direction as far as the polygon
/// is small beside the core of an SG of sharpness `lambda`. The receiver's rest and the
/// reflector's take it so.
fn rest_over(at_mean: DVec3, positive_at_vertices: DVec3, count: usize, omega: f64, lambda: f64) -> DVec3 {
    (2.0 * at_mean.max(DVec3::ZERO) + positive_at_vertices) / (count + 2) as f64
        + negative_weight(omega, lambda) * at_mean.min(DVec3::ZERO)
}

/// The reflector's rest (`reflector_rest` in `wgsl/reflector_rest.wgsl`): how its true GGX
/// reflection of a point light exceeds its SG `lobe`, taken constant over the clipped polygon
/// `unit` (receiver frame, unit directions from the receiver, mean direction `mean`, solid
/// angle `omega`) of a triangle of normal `nt` (receiver frame; `axis` the lobe's there). The
/// light arrives from the lobe's axis mirrored about `nt`, with the irradiance the amplitude
/// carries at the axis. Zero for an area light's widened lobe and an anisotropic one.
#[allow(clippy::too_many_arguments)]
fn reflector_rest(
    lobe: &Lobe,
    nt: DVec3,
    axis: DVec3,
    f0: DVec3,
    alpha: f64,
    unit: &[DVec3],
    mean: DVec3,
    omega: f64,
) -> DVec3 {
    if lobe.shadow <= 0.0 || lobe.tangent_mu.is_some() || lobe.amplitude.max_element() <= 0.0 {
        return DVec3::ZERO;
    }
    let l = 2.0 * nt.dot(axis) * nt - axis;
    let cos_l = nt.dot(l).max(1e-3);
    let at_axis = schlick(f0, cos_l) * (smith_g2(cos_l, cos_l, alpha) / (4.0 * cos_l * PI * alpha * alpha));
    let e = lobe.amplitude / at_axis.max(DVec3::splat(1e-12));
    // Toward the receiver along -w.
    let rest_at = |w: DVec3| {
        spec_eval_cos(nt, l, -w, f0, alpha) * e - lobe.amplitude * (lobe.sharpness * (-axis.dot(w) - 1.0)).exp()
    };
    let positive = unit.iter().map(|v| rest_at(*v).max(DVec3::ZERO)).sum::<DVec3>();
    rest_over(rest_at(mean), positive, unit.len(), omega, lobe.sharpness)
}

/// Barycentric weights of point `p` of triangle `v`'s plane (`lobe_shadow_barycentric`).
fn barycentric(p: DVec3, v: [DVec3; 3]) -> DVec3 {
    let n = (v[1] - v[0]).cross(v[2] - v[0]);
    let inv = 1.0 / n.length_squared().max(1e-30);
    let a = (v[2] - v[1]).cross(p - v[1]).dot(n) * inv;
    let b = (v[0] - v[2]).cross(p - v[2]).dot(n) * inv;
    DVec3::new(a, b, 1.0 - a - b)
}

/// How many times a reflector triangle's pieces are at most halved (`SPLIT_DEPTH` in
/// `wgsl/interreflection.wgsl`).
pub const SPLIT_DEPTH: u32 = 5;
/// Splits one receiver invocation may make over a dispatch's triangles (`SPLIT_BUDGET`).
pub const SPLIT_BUDGET: u32 = 48;

/// A reflector triangle, or a piece of one, as the receiver sees it (`Seen`): its clipped
/// polygon `q` (receiver frame, from x), q's unit directions, their mean, their solid angle,
/// and the cosine of the angle from the mean to the farthest of them (`cap`).
struct Seen {
    q: Vec<DVec3>,
    unit: Vec<DVec3>,
    omega: f64,
    mean: DVec3,
    cap: f64,
}

impl Seen {
    /// The triangle `p` (receiver frame, from x, counter-clockwise seen from x) clipped to the
    /// receiver's hemisphere, or `None` below it.
    fn from(p: [DVec3; 3]) -> Option<Seen> {
        let q = clip_upper(&p);
        if q.len() < 3 {
            return None;
        }
        let unit: Vec<DVec3> = q.iter().map(|v| v.normalize()).collect();
        let omega = crate::math::broad::solid_angle(&unit).abs();
        let mean = unit.iter().sum::<DVec3>();
        let mean = mean / mean.length().max(1e-30);
        let cap = unit.iter().map(|u| u.dot(mean)).fold(1.0, f64::min);
        Some(Seen { q, unit, omega, mean, cap })
    }
}

/// `refined_split` of `wgsl/refined.wgsl`: whether the piece seen as `s` is cut in four, being
/// over the refined form's full solid angle, or for a receiver whose GGX is the SG `lobe`
/// (`sg_glossy`: glossy and isotropic) over half that lobe's core and within three standard
/// deviations of its axis.
fn refined_split(s: &Seen, sg_glossy: bool, lobe: &Sg) -> bool {
    if s.omega > REFINED_SOLID_ANGLES[0] {
        return true;
    }
    let lambda = lobe.sharpness.max(1e-4);
    if !sg_glossy || s.omega <= PI / lambda {
        return false;
    }
    let radius = s.cap.clamp(-1.0, 1.0).acos();
    lobe.axis.dot(s.mean).clamp(-1.0, 1.0).acos() - radius < 3.0 / lambda.sqrt()
}

/// The four children of triangle `t` (`refined_child`): its corners' three, then the middle one.
fn children([a, b, c]: [DVec3; 3]) -> [[DVec3; 3]; 4] {
    let (ab, bc, ca) = ((a + b) * 0.5, (b + c) * 0.5, (c + a) * 0.5);
    [[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]
}

/// The pieces of triangle `p` (seen as `whole`) the chain takes one by one, depth first as
/// `ir_triangle` walks them: a piece that `split` says is cut in four is, up to [`SPLIT_DEPTH`]
/// times, while `budget` has splits left.
fn pieces(p: [DVec3; 3], whole: Seen, split: impl Fn(&Seen) -> bool, budget: &mut u32) -> Vec<Seen> {
    let can = |s: &Seen, depth: u32, budget: u32| depth < SPLIT_DEPTH && budget > 0 && split(s);
    if !can(&whole, 0, *budget) {
        return vec![whole];
    }
    *budget -= 1;
    let mut out = Vec::new();
    let mut stack: Vec<([DVec3; 3], u32)> = children(p).into_iter().rev().map(|c| (c, 1)).collect();
    while let Some((t, depth)) = stack.pop() {
        let Some(s) = Seen::from(t) else { continue };
        if can(&s, depth, *budget) {
            *budget -= 1;
            stack.extend(children(t).into_iter().rev().map(|c| (c, depth + 1)));
        } else {
            out.push(s);
        }
    }
    out
}

/// The receiver point as every reflector triangle's pieces see it (`Receiver` of
/// `wgsl/interreflection.wgsl`), with the method and tables its SG integrals take.
struct Point<'a> {
    r: &'a Receiver,
    o_local: DVec3,
    spec: SpecLobe,
    glossy: bool,
    aniso: bool,
    /// Glossy and isotropic: the GGX is `spec.sg`, with a rest of its own (`sg_glossy`).
    sg_glossy: bool,
    /// The clamped cosine as an SG.
    cos_lobe: Sg,
    /// `REFINED` of the shader: every method but the paper's, for an isotropic receiver.
    refined: bool,
    /// The coupled diffuse term: its roughness, and albedo × its factor for the view.
    diffuse_alpha: f64,
    albedo_out: DVec3,
    method: Method,
    table: &'a SgTable,
    asg_table: &'a AsgTable,
}

/// A reflector triangle as each of its pieces takes it: its coupled diffuse radiance toward
/// the receiver, its lobes with their footprint shadows, its normal (receiver frame) and GGX.
struct Source<'a> {
    diffuse: DVec3,
    lobes: &'a [Lobe],
    shadows: Vec<f64>,
    nt_local: DVec3,
    f0: DVec3,
    alpha: f64,
}

/// The indirect radiance, with the diffuse-reflector form factors exact and every SG
/// integral by `method` (ASG integrals by the table, as the shader takes them); also returns
/// the SG terms.
pub fn indirect(
    r: &Receiver,
    reflectors: &Reflectors,
    lighting: &Lighting,
    method: Method,
    table: &SgTable,
    asg_table: &AsgTable,
) -> (DVec3, Vec<Term>) {
    let o_local = frame::to_local(r.o, r.n);
    let aniso = r.alpha_t != r.alpha;
    let diffuse_alpha = (r.alpha * r.alpha_t).sqrt();
    let point = Point {
        r,
        o_local,
        spec: spec_lobe(r, o_local),
        glossy: r.f0.max_element() > 0.0,
        aniso,
        sg_glossy: r.f0.max_element() > 0.0 && !aniso,
        cos_lobe: Sg::clamped_cosine(DVec3::Z),
        refined: method != Method::Ltc && !aniso,
        diffuse_alpha,
        albedo_out: r.albedo * diffuse_exitance(r.f0, diffuse_alpha, o_local.z),
        method,
        table,
        asg_table,
    };
    let mut sum = DVec3::ZERO;
    let mut terms = Vec::new();
    let d3 = |v: [f32; 4]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
    let mut budget = SPLIT_BUDGET;
    for (i, (tri, rad)) in reflectors.triangles.iter().zip(lighting.radiance).enumerate() {
        // Each dispatch of the receiver pass (`CHUNK` triangles) starts with its splits.
        if i % crate::render::passes::receiver::CHUNK as usize == 0 {
            budget = SPLIT_BUDGET;
        }
        let v = [d3(tri.v0), d3(tri.v1), d3(tri.v2)];
        let nt = d3(tri.normal_area);
        if nt.dot(r.x - v[0]) <= 1e-4 {
            continue;
        }
        // Listed in reverse: counter-clockwise seen from x (`ir_triangle`).
        let p = [v[0], v[2], v[1]].map(|v| frame::to_local(v - r.x, r.n));
        let Some(whole) = Seen::from(p) else { continue };
        // T's coupled diffuse term toward x, and each lobe's shadow over its footprint, found
        // on the whole of T.
        let m = &reflectors.materials[tri.v0[3] as usize];
        let to_x = (r.x - (v[0] + v[1] + v[2]) / 3.0).normalize();
        let lobes = &rad.lobes[..lighting.lights.min(rad.lobes.len())];
        let shadows = (lobes.iter().enumerate())
            .map(
                |(l, lobe)| {
                    if method != Method::Ltc {
                        lobe_shadow(v, nt, r.x, lobe, l, whole.omega, lighting)
                    } else {
                        1.0
                    }
                },
            )
            .collect();
        let source = Source {
            diffuse: rad.diffuse * diffuse_exitance(m.f0.as_dvec3(), diffuse_alpha_of(m, nt), nt.dot(to_x)),
            lobes,
            shadows,
            nt_local: frame::to_local(nt, r.n),
            f0: m.f0.as_dvec3(),
            alpha: m.roughness as f64,
        };
        // Refined, T piece by piece where it is large or across the receiver's GGX core.
        let split = |s: &Seen| method != Method::Ltc && refined_split(s, point.sg_glossy, &point.spec.sg);
        let c: DVec3 =
            (pieces(p, whole, split, &mut budget).iter()).map(|s| piece_light(&point, &source, s, &mut terms)).sum();
        // The rest is signed: each triangle's sum is kept non-negative (`ir_triangle`).
        sum += c.max(DVec3::ZERO);
    }
    (sum, terms)
}

/// What one piece of a reflector triangle (`source`), seen as `s`, sends to the receiver
/// (`ir_piece`); its SG integrals are pushed to `terms`.
fn piece_light(point: &Point, source: &Source, s: &Seen, terms: &mut Vec<Term>) -> DVec3 {
    let Point {
        r,
        o_local,
        ref spec,
        glossy,
        aniso,
        cos_lobe,
        refined,
        diffuse_alpha,
        albedo_out,
        method,
        table,
        asg_table,
        ..
    } = *point;
    let Seen { q, unit, omega, mean, cap } = s;
    let (omega, mean, cap) = (*omega, *mean, *cap);
    let ff = crate::math::ltc::clipped_integral(&crate::math::polygon::local_polygon(DVec3::Z, q), 1.0);
    let weight = if refined { refined_weight(omega) } else { 0.0 };
    // At the mean direction of q, the receiver's coupled diffuse term and (refined) the
    // rest of its GGX beyond the SG lobe.
    let cos_c = mean.z.max(0.0);
    let albedo = albedo_out * (DVec3::ONE - spec_albedo(r.f0, diffuse_alpha, cos_c));
    // `refined_rest` (`wgsl/refined.wgsl`): the rest's positive part averaged over the
    // mean direction (weight 2) and q's vertices, its negative part at the mean
    // direction, as far as the polygon is small beside the SG's core.
    let rest_at = |w: DVec3| spec_eval_cos(DVec3::Z, w, o_local, r.f0, r.alpha) - spec.h * spec.sg.eval(w);
    let rest = if weight > 0.0 && glossy {
        let positive = unit.iter().map(|v| rest_at(*v).max(DVec3::ZERO)).sum::<DVec3>();
        rest_over(rest_at(mean), positive, unit.len(), omega, spec.sg.sharpness)
    } else {
        DVec3::ZERO
    };
    // Refined, what the reflector's GGX is beyond its lobes, as uniform radiance over q.
    let mut diffuse = source.diffuse;
    let rest_weight = refined_weight(omega);
    if method != Method::Ltc && rest_weight > 0.0 {
        for lobe in source.lobes {
            let axis = frame::to_local(lobe.axis, r.n);
            diffuse +=
                rest_weight * reflector_rest(lobe, source.nt_local, axis, source.f0, source.alpha, unit, mean, omega);
        }
    }
    // Refined, an SG below e^-20 of its amplitude over all of q is left out.
    let mut add = |lobe: Sg, weight: DVec3| {
        if lobe.amplitude <= 0.0 || (method != Method::Ltc && lobe.negligible_in_cap(mean, cap)) {
            return DVec3::ZERO;
        }
        let Ok(case) = Case::new(lobe.sharpness, lobe.axis, q.clone()) else { return DVec3::ZERO };
        let v = lobe.amplitude * integrate(method, &case, table);
        terms.push(Term { case, amplitude: lobe.amplitude, weight });
        weight * v
    };
    let product = |p: Option<(Asg, f64)>, amplitude: f64| {
        p.map_or(0.0, |(lobe, a)| asg_integral(method, &lobe, amplitude * a, q, asg_table))
    };
    let mut c = DVec3::ZERO;
    if weight > 0.0 {
        let mut d = albedo * ff;
        if glossy {
            d += add(spec.sg, spec.h) + rest * (PI * ff / cos_c.max(1e-4));
        }
        c += weight * diffuse * d;
    }
    if weight < 1.0 {
        let mut d = albedo * ff;
        if glossy {
            match spec.asg {
                None if !aniso => d += crate::math::ggx_ltc::polygon_integral(q, o_local, r.alpha, r.f0),
                None => {}
                Some((lobe, amp)) => d += spec.h * asg_integral(method, &lobe, amp, q, asg_table),
            }
        }
        c += (1.0 - weight) * diffuse * d;
    }
    for (lobe, shadow) in source.lobes.iter().zip(&source.shadows) {
        let amp = lobe.amplitude * *shadow;
        if amp.max_element() <= 0.0 {
            continue;
        }
        let axis = -frame::to_local(lobe.axis, r.n);
        let incoming = Sg::new(axis, lobe.sharpness, 1.0);
        let incoming_asg =
            (lobe.tangent_mu).and_then(|(t, mu)| Asg::new(axis, frame::to_local(t, r.n), lobe.sharpness, mu).ok());
        // The Lambert term through the cosine SG; refined, the true cosine and the GGX's
        // rest at the mean direction, over that SG's value there.
        match incoming_asg {
            Some(a) => {
                let p = a.product_with_sg(cos_lobe.axis, cos_lobe.sharpness);
                c += amp * albedo / PI * product(p, cos_lobe.amplitude);
            }
            None => {
                let per_cosine_sg = (albedo * (cos_c / PI) + rest) / cos_lobe.eval(mean);
                let w = weight * per_cosine_sg + (1.0 - weight) * albedo / PI;
                c += add(incoming.product(&cos_lobe), amp * w);
            }
        }
        if !glossy {
            continue;
        }
        match (spec.asg, incoming_asg) {
            (Some((s, s_amp)), Some(a)) => c += amp * spec.h * product(s.product(&a), s_amp),
            (Some((s, s_amp)), None) => {
                c += amp * spec.h * product(s.product_with_sg(incoming.axis, incoming.sharpness), s_amp)
            }
            (None, _) if aniso => {}
            (None, Some(a)) => {
                let p = a.product_with_sg(spec.sg.axis, spec.sg.sharpness);
                c += amp * spec.h * product(p, spec.sg.amplitude);
            }
            (None, None) => c += add(incoming.product(&spec.sg), amp * spec.h),
        }
    }
    c
}

/// `Vec3` to `DVec3`.
pub fn d(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

/// The mirror's indirect light at pixel `(px, py)` of what `renderer` last drew (its G-buffer
/// read back) from the reflectors' `radiance` (e.g. [`super::radiance::all`] of
/// `renderer.gpu_units_scene()`), or `None` on background. Works in the renderer's GPU units.
#[cfg(not(target_arch = "wasm32"))]
pub fn pixel(
    renderer: &crate::render::Renderer,
    radiance: &[Radiance],
    px: u32,
    py: u32,
    method: Method,
    table: &SgTable,
    asg_table: &AsgTable,
) -> Result<Option<(DVec3, Vec<Term>)>, crate::render::RenderError> {
    // The G-buffer's material (its textures sampled on the GPU) is an input, like its position.
    let Some(g) = renderer.read_gbuffer_pixel(px, py)? else { return Ok(None) };
    let s = &renderer.gpu_units_scene();
    let rec = Receiver {
        x: d(g.position),
        n: d(g.normal).normalize(),
        o: (d(s.camera.eye) - d(g.position)).normalize(),
        albedo: d(g.albedo),
        f0: d(g.f0),
        alpha: g.alpha as f64,
        alpha_t: g.alpha_t as f64,
        tangent: d(g.tangent),
    };
    let reflectors = crate::render::gpu_scene::reflectors(s);
    let lights = (s.lights.len() + s.area_lights().len()).min(crate::render::gpu_scene::MAX_LIGHTS);
    let shadow_at = super::radiance::ray_cast_shadow(s);
    let lighting = Lighting { radiance, lights, shadow_at: &shadow_at };
    Ok(Some(indirect(&rec, &reflectors, &lighting, method, table, asg_table)))
}
