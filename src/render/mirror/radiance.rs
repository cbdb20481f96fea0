//! The reflector-radiance pass (`wgsl/radiance.wgsl`) in f64: per reflector triangle, the
//! irradiance at its centroid from each point light (its shadow the triangle's mean), a diffuse part and one SG per light in
//! the outgoing direction. Visibility is an input (the GPU's comes from its shadow maps).

use super::visibility::{occluded, triangles};
use crate::math::asg::Asg;
use crate::math::brdf::{schlick, smith_g1_aniso, smith_g2, spec_albedo};
use crate::math::broad::solid_angle;
use crate::math::ltc::clipped_integral;
use crate::math::polygon::local_polygon;
use crate::math::sg::Sg;
use crate::render::gpu_scene::{
    area_shadow_origin, reflector_triangles, reflectors, GpuRadiance, GpuReflector, MAX_LIGHTS,
};
use crate::scene::{AreaLight, Material, Scene};
use glam::DVec3;
use std::f64::consts::PI;

/// One light's glossy lobe of a reflector, in outgoing directions: an SG, or an anisotropic
/// reflector's ASG.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lobe {
    /// Unit axis.
    pub axis: DVec3,
    /// Sharpness (an ASG's along its tangent).
    pub sharpness: f64,
    /// RGB amplitude.
    pub amplitude: DVec3,
    /// An ASG's tangent and its sharpness μ across it; `None` for an SG.
    pub tangent_mu: Option<(DVec3, f64)>,
    /// A point light's shadow, the mean over the triangle the amplitude carries
    /// (`amplitude.w`); 0 for an area light (its soft shadow stays the mean).
    pub shadow: f64,
}

impl Lobe {
    fn sg(axis: DVec3, sharpness: f64, amplitude: DVec3) -> Lobe {
        Lobe { axis, sharpness, amplitude, tangent_mu: None, shadow: 0.0 }
    }
}

/// One reflector's outgoing radiance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Radiance {
    /// Diffuse outgoing radiance (RGB).
    pub diffuse: DVec3,
    /// One glossy lobe per light.
    pub lobes: [Lobe; MAX_LIGHTS],
}

impl Radiance {
    /// Decodes one record of the GPU's radiance buffer.
    pub fn from_gpu(r: &GpuRadiance) -> Radiance {
        let v = |a: [f32; 4]| DVec3::new(a[0] as f64, a[1] as f64, a[2] as f64);
        Radiance {
            diffuse: v(r.diffuse),
            lobes: r.lobes.map(|l| Lobe {
                axis: v(l.axis_sharpness),
                sharpness: l.axis_sharpness[3] as f64,
                amplitude: v(l.amplitude),
                tangent_mu: (l.tangent_mu[3] > 0.0).then(|| (v(l.tangent_mu), l.tangent_mu[3] as f64)),
                shadow: l.amplitude[3] as f64,
            }),
        }
    }
}

/// `material_aniso` of `wgsl/material.wgsl`: a material's tangent projected across `n` and
/// its roughness along it, or `None` when isotropic there.
pub fn material_aniso(m: &Material, n: DVec3) -> Option<(DVec3, f64)> {
    let a = m.anisotropy.filter(|a| a.strength > 0.0)?;
    let d = a.direction.as_dvec3();
    let across = d - d.dot(n) * n;
    (across.length_squared() > 1e-12).then(|| (across.normalize(), a.alpha_t(m.roughness) as f64))
}

/// `reflector_lobe` of `wgsl/radiance.wgsl`: the glossy lobe for light from `l`, times `scale`,
/// widened by an emitter's sharpness `lambda_e` (0: a point light).
fn reflector_lobe(m: &Material, n: DVec3, l: DVec3, cos_l: f64, scale: DVec3, lambda_e: f64) -> Lobe {
    let (f0, alpha) = (m.f0.as_dvec3(), m.roughness as f64);
    let f = schlick(f0, cos_l);
    if let Some((t, alpha_t)) = material_aniso(m, n) {
        let warped = Asg::ggx_ndf(n, t, alpha_t, alpha).ok().and_then(|(ndf, amp)| Some((ndf.warp_ndf(l)?, amp)));
        let Some((mut lobe, mut amp)) = warped else { return Lobe::sg(n, 1.0, DVec3::ZERO) };
        if lambda_e > 0.0 {
            let lambda = lobe.lambda * lambda_e / (lobe.lambda + lambda_e);
            let mu = lobe.mu * lambda_e / (lobe.mu + lambda_e);
            amp *= (lambda * mu / (lobe.lambda * lobe.mu)).sqrt();
            (lobe.lambda, lobe.mu) = (lambda, mu);
        }
        let tl = DVec3::new(l.dot(t), l.dot(n.cross(t)), cos_l);
        let g1 = smith_g1_aniso(tl, alpha_t, alpha);
        return Lobe {
            axis: lobe.z,
            sharpness: lobe.lambda,
            amplitude: amp * f * g1 * g1 / (4.0 * cos_l) * scale,
            tangent_mu: Some((lobe.x, lobe.mu)),
            shadow: 0.0,
        };
    }
    let mut lobe = Sg::ggx_ndf(n, alpha).warp_ndf(l);
    if lambda_e > 0.0 {
        let sharpness = lobe.sharpness * lambda_e / (lobe.sharpness + lambda_e);
        lobe.amplitude *= sharpness / lobe.sharpness;
        lobe.sharpness = sharpness;
    }
    let g = smith_g2(cos_l, cos_l, alpha);
    Lobe::sg(lobe.axis, lobe.sharpness, lobe.amplitude * f * g / (4.0 * cos_l) * scale)
}

/// The spherical polygon front-facing triangle `t` (counter-clockwise seen from its front)
/// subtends at `x`, in the frame of `n`, clipped to `n`'s hemisphere: `front_triangle` of
/// `wgsl/polygon_light.wgsl`.
pub fn front_triangle(t: &[glam::Vec3; 3], x: DVec3, n: DVec3) -> Vec<DVec3> {
    let [a, b, c] = t.map(|v| v.as_dvec3());
    let normal = (b - a).cross(c - a);
    if normal.dot(x - a) <= 1e-4 * normal.length() {
        return Vec::new();
    }
    let local: Vec<DVec3> = [a, c, b].iter().map(|v| crate::math::frame::to_local(*v - x, n)).collect();
    crate::math::polygon::clip_upper(&local)
}

/// What area light `a` sends to a surface at `x` with normal `n`: the irradiance (RGB) and
/// the solid angle of its triangles above `n`'s horizon (`emitter_irradiance` in WGSL).
pub fn emitter_irradiance(a: &AreaLight, x: DVec3, n: DVec3) -> (DVec3, f64) {
    let (mut ff, mut omega) = (0.0, 0.0);
    for t in &a.triangles {
        let q = front_triangle(t, x, n);
        if q.len() >= 3 {
            let unit = local_polygon(DVec3::Z, &q);
            ff += clipped_integral(&unit, 1.0);
            omega += solid_angle(&unit).abs();
        }
    }
    (a.radiance.as_dvec3() * (PI * ff), omega)
}

/// `material_diffuse_alpha` of `wgsl/material.wgsl`: the coupled diffuse term's roughness on
/// a reflector of normal `n` (an anisotropic material's `√(α_t α)`).
pub fn diffuse_alpha(m: &Material, n: DVec3) -> f64 {
    let alpha = m.roughness as f64;
    material_aniso(m, n).map_or(alpha, |(_, alpha_t)| (alpha_t * alpha).sqrt())
}

/// `diffuse_in` of `wgsl/radiance.wgsl`: the diffuse part's radiance per irradiance for light
/// arriving at `cos_i`, as a Lambert surface of the coupled term's exitance sends it,
/// `(ρ/π)(1 − E(μ_i))`.
fn diffuse_in(m: &Material, n: DVec3, cos_i: f64) -> DVec3 {
    let e = spec_albedo(m.f0.as_dvec3(), diffuse_alpha(m, n), cos_i.max(0.0));
    m.albedo.as_dvec3() / PI * (DVec3::ONE - e)
}

/// `main` of `wgsl/radiance.wgsl` for reflector `tri` of `scene` (in GPU units; `tri.v0.w`
/// indexes `materials`, the [`reflectors`] set's), with
/// `visibility(light)` in place of `shadow_visibility`; lights are the point lights, then the
/// scene's area lights.
pub fn reflector(
    scene: &Scene,
    materials: &[Material],
    tri: &GpuReflector,
    visibility: impl Fn(usize) -> f64,
) -> Radiance {
    let d3 = |v: [f32; 4]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
    let m = &materials[tri.v0[3] as usize];
    let n = d3(tri.normal_area);
    let c = (d3(tri.v0) + d3(tri.v1) + d3(tri.v2)) / 3.0;
    let mut out = Radiance { diffuse: DVec3::ZERO, lobes: [Lobe::sg(n, 1.0, DVec3::ZERO); MAX_LIGHTS] };
    for (i, light) in scene.lights.iter().enumerate().take(MAX_LIGHTS) {
        let d = light.position.as_dvec3() - c;
        let dist2 = d.length_squared().max(1e-8);
        let l = d / dist2.sqrt();
        let n_l = n.dot(l);
        if n_l <= 0.0 {
            continue;
        }
        // Irradiance over cos: E / (n·l).
        let e = visibility(i) * (light.color * light.intensity).as_dvec3() / dist2;
        out.diffuse += diffuse_in(m, n, n_l) * e * n_l;
        // D F G / (4 n·l n·o) · E with E = I n·l / d², n·o = n·l at the mirror direction.
        out.lobes[i] = reflector_lobe(m, n, l, n_l.max(1e-3), e, 0.0);
        out.lobes[i].shadow = visibility(i);
    }
    let extent = scene.extent();
    for (j, a) in scene.area_lights().iter().enumerate() {
        let i = scene.lights.len() + j;
        if i >= MAX_LIGHTS {
            break;
        }
        let origin = area_shadow_origin(a, extent).as_dvec3();
        let l = (origin - c).normalize();
        let n_l = n.dot(l);
        let (irr, omega) = emitter_irradiance(a, c, n);
        let irradiance = visibility(i) * irr;
        out.diffuse += diffuse_in(m, n, n_l) * irradiance;
        if n_l <= 0.0 || irradiance.max_element() <= 0.0 {
            continue;
        }
        let cos_l = n_l.max(1e-3);
        out.lobes[i] = reflector_lobe(m, n, l, cos_l, irradiance / cos_l, 2.0 * PI / omega.max(1e-6));
    }
    out
}

/// Every reflector's radiance, with `visibility(triangle, light)` its shadow's mean over it.
pub fn all_with(scene: &Scene, visibility: impl Fn(usize, usize) -> f64) -> Vec<Radiance> {
    let set = reflectors(scene);
    set.triangles
        .iter()
        .enumerate()
        .map(|(t, tri)| reflector(scene, &set.materials, tri, |l| visibility(t, l)))
        .collect()
}

/// Where the radiance pass samples a reflector triangle's shadow, as barycentric weights
/// (`shadow_visibility_triangle` in `wgsl/shadow.wgsl`): its centroid, and halfway from it to
/// each corner and to each edge's midpoint.
pub const TRIANGLE_SHADOW_POINTS: [[f64; 3]; 7] = [
    [1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0],
    [2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0],
    [1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0],
    [1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0],
    [5.0 / 12.0, 5.0 / 12.0, 1.0 / 6.0],
    [1.0 / 6.0, 5.0 / 12.0, 5.0 / 12.0],
    [5.0 / 12.0, 1.0 / 6.0, 5.0 / 12.0],
];

/// Every reflector's radiance, each light's visibility the fraction of
/// [`TRIANGLE_SHADOW_POINTS`] a ray cast finds unblocked.
pub fn all(scene: &Scene) -> Vec<Radiance> {
    let shadow = ray_cast_shadow(scene);
    let tris = reflector_triangles(scene);
    all_with(scene, |t, l| {
        let tri = &tris[t];
        let v = [tri.v0, tri.v1, tri.v2].map(|v| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64));
        let lit: f64 = TRIANGLE_SHADOW_POINTS.iter().map(|w| shadow(l, v[0] * w[0] + v[1] * w[1] + v[2] * w[2])).sum();
        lit / TRIANGLE_SHADOW_POINTS.len() as f64
    })
}

/// Light visibility at any point of the scene by a ray cast (1 or 0): what the chain's
/// `lobe_shadow` (`wgsl/lobe_shadow.wgsl`) reads from the shadow maps at a lobe's footprint.
pub fn ray_cast_shadow(scene: &Scene) -> impl Fn(usize, DVec3) -> f64 {
    let blockers = triangles(scene);
    let (lo, hi) = scene.bounds();
    let eps = 1e-5 * (hi - lo).length().max(1e-3) as f64;
    let extent = scene.extent();
    let sources: Vec<DVec3> = scene
        .lights
        .iter()
        .map(|l| l.position.as_dvec3())
        .chain(scene.area_lights().iter().map(|a| area_shadow_origin(a, extent).as_dvec3()))
        .collect();
    move |l, y| if occluded(&blockers, y, sources[l], eps) { 0.0 } else { 1.0 }
}

/// The light visibility the GPU's shadow maps gave over each reflector (its mean), recovered
/// from the GPU's radiance `gpu`: per light the ratio of its lobe's amplitude to the
/// unshadowed mirror's, or (for a reflector without a lobe) the diffuse part's ratio when
/// there is one light. What the mirror cannot compute itself where shadow maps and ray casts
/// disagree (their texels against a thin occluder); every formula after it is the mirror's.
pub fn gpu_visibility(scene: &Scene, gpu: &[Radiance]) -> Vec<[f64; MAX_LIGHTS]> {
    let lit = all_with(scene, |_, _| 1.0);
    let lights = (scene.lights.len() + scene.area_lights().len()).min(MAX_LIGHTS);
    let ratio = |a: DVec3, b: DVec3| {
        if b.max_element() > 0.0 {
            (a.max_element() / b.max_element()).clamp(0.0, 1.0)
        } else {
            1.0
        }
    };
    gpu.iter()
        .zip(&lit)
        .map(|(g, m)| {
            let mut v = [1.0; MAX_LIGHTS];
            for (l, vis) in v.iter_mut().enumerate().take(lights) {
                *vis = if m.lobes[l].amplitude.max_element() > 0.0 {
                    ratio(g.lobes[l].amplitude, m.lobes[l].amplitude)
                } else if lights == 1 {
                    ratio(g.diffuse, m.diffuse)
                } else {
                    1.0
                };
            }
            v
        })
        .collect()
}
