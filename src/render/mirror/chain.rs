//! The interreflection chain of `wgsl/interreflection.wgsl`, summed over the reflector
//! triangles as `wgsl/receiver.wgsl` sums it, in f64 for one receiver point: for tests of
//! the shader and for looking into single pixels.

use super::radiance::Radiance;
use crate::math::brdf::{schlick, smith_g2};
use crate::math::frame;
use crate::math::method::{integrate, Method};
use crate::math::polygon::clip_upper;
use crate::math::polygon::Case;
use crate::math::sg::Sg;
use crate::math::sg_table::SgTable;
use crate::render::gpu_scene::GpuReflector;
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
    /// GGX α.
    pub alpha: f64,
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

/// The indirect radiance, with the diffuse-reflector form factors exact and every SG
/// integral by `method`; also returns the SG terms.
pub fn indirect(
    r: &Receiver,
    reflectors: &[GpuReflector],
    radiance: &[Radiance],
    lights: usize,
    method: Method,
    table: &SgTable,
) -> (DVec3, Vec<Term>) {
    let n_o = r.n.dot(r.o).max(1e-4);
    let glossy = r.f0.max_element() > 0.0;
    let o_local = frame::to_local(r.o, r.n);
    let spec_lobe = Sg::ggx_ndf(DVec3::Z, r.alpha).warp_ndf(o_local);
    let n_l = spec_lobe.axis.z.max(1e-4);
    let h = (spec_lobe.axis + o_local).normalize();
    let spec_h = schlick(r.f0, h.dot(o_local)) * (smith_g2(n_l, n_o, r.alpha) / (4.0 * n_o));
    let cos_lobe = Sg::clamped_cosine(DVec3::Z);
    let mut sum = DVec3::ZERO;
    let mut terms = Vec::new();
    let d3 = |v: [f32; 4]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
    for (tri, rad) in reflectors.iter().zip(radiance) {
        let (v0, v1, v2) = (d3(tri.v0), d3(tri.v1), d3(tri.v2));
        if d3(tri.normal_area).dot(r.x - v0) <= 1e-4 {
            continue;
        }
        let local: Vec<DVec3> = [v0, v2, v1].iter().map(|v| frame::to_local(*v - r.x, r.n)).collect();
        let q = clip_upper(&local);
        if q.len() < 3 {
            continue;
        }
        let ff = crate::math::ltc::clipped_integral(&crate::math::polygon::local_polygon(DVec3::Z, &q), 1.0);
        let mut c = r.albedo * rad.diffuse * ff;
        let mut add = |lobe: Sg, weight: DVec3| {
            if lobe.amplitude <= 0.0 {
                return DVec3::ZERO;
            }
            let Ok(case) = Case::new(lobe.sharpness, lobe.axis, q.clone()) else { return DVec3::ZERO };
            let v = lobe.amplitude * integrate(method, &case, table);
            terms.push(Term { case, amplitude: lobe.amplitude, weight });
            weight * v
        };
        if glossy {
            c += rad.diffuse * crate::math::ggx_ltc::polygon_integral(&q, o_local, r.alpha, r.f0);
        }
        for &(axis, lambda, amp) in rad.lobes.iter().take(lights) {
            if amp.max_element() <= 0.0 {
                continue;
            }
            let incoming = Sg::new(-frame::to_local(axis, r.n), lambda, 1.0);
            c += add(incoming.product(&cos_lobe), amp * r.albedo / PI);
            if glossy {
                c += add(incoming.product(&spec_lobe), amp * spec_h);
            }
        }
        sum += c;
    }
    (sum, terms)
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
    };
    let reflectors = crate::render::gpu_scene::reflector_triangles(s);
    let lights = (s.lights.len() + s.area_lights().len()).min(crate::render::gpu_scene::MAX_LIGHTS);
    Ok(Some(indirect(&rec, &reflectors, radiance, lights, method, table)))
}
