//! The renderer's GPU stages against their f64 mirrors (`render::mirror`): the radiance pass
//! per reflector triangle, and the receiver passes pixel by pixel, fed with the mirror's own
//! radiance, on the default scene and on a synthetic scene of 4096 reflector triangles (which
//! needs 16 chunked receiver passes: lavapipe stops an invocation's loops after 65535
//! iterations in all, so an unchunked sum would silently lose triangles).
//!
//! Light visibility at the reflectors is the one input the mirror cannot always compute as
//! the GPU does: the mirror casts rays, the GPU reads shadow maps, each at seven points of a
//! triangle. They disagree where a point's ray grazes an occluder's silhouette — on the default
//! scene at 4% of its triangles, the pieces that contact refinement lays along the box's and the
//! sphere's feet (checked below: those agree given the shadow maps' visibility). So the pixel
//! checks take the visibility the GPU's radiance implies (`radiance::gpu_visibility`) and the
//! mirror computes everything else itself.

mod common;
use sgltc::math::method::Method;
use sgltc::math::sg_table::SgTable;
use sgltc::render::mirror::{chain, radiance};
use sgltc::render::{Mode, Output};
use sgltc::scene::{default_scene, synthetic};

/// Where the mirror's light visibility comes from.
#[derive(Clone, Copy, PartialEq)]
enum Visibility {
    RayCast,
    FromShadowMaps,
}

fn check(name: &str, scene: sgltc::scene::Scene, visibility: Visibility, pixels: &[(u32, u32)]) {
    let gpu = common::gpu();
    let table = SgTable::embedded().unwrap();
    let asg_table = sgltc::math::asg_table::AsgTable::embedded().unwrap();
    let (w, h) = (48, 36);
    let mut r = common::renderer(&gpu, scene.clone(), w, h);
    r.render(&common::settings(Mode::Taylor, Output::Direct)).unwrap();
    let scene = r.gpu_units_scene();
    let radiance = match visibility {
        Visibility::RayCast => radiance::all(&scene),
        Visibility::FromShadowMaps => {
            let vis = radiance::gpu_visibility(&scene, &r.read_radiance().unwrap());
            radiance::all_with(&scene, |t, l| vis[t][l])
        }
    };
    let mut checked = 0;
    for (mode, method) in [(Mode::Ltc, Method::Ltc), (Mode::Taylor, Method::Taylor), (Mode::Exact, Method::Exact)] {
        let img = common::hdr(&mut r, mode, Output::Indirect, 1);
        for &(x, y) in pixels {
            let Some((mirror, _)) = chain::pixel(&r, &radiance, x, y, method, &table, &asg_table).unwrap() else {
                continue;
            };
            let shader = img[(y * w + x) as usize];
            checked += 1;
            // 2e-3 before triangles were split: a piece whose solid angle, or distance from the
            // receiver's lobe, lies at a split threshold can be cut in f64 and not in f32, and
            // the split changes its light by what the approximations differ (measured 2.5e-3).
            for c in 0..3 {
                let (a, b) = (shader[c] as f64, mirror[c]);
                assert!(
                    (a - b).abs() <= 4e-3 * b.abs() + 1e-6,
                    "{name} {}: pixel ({x}, {y}) channel {c}: shader {a} vs mirror {b}",
                    mode.name()
                );
            }
        }
    }
    assert!(checked >= 3 * (pixels.len() - 1), "{name}: most pixels should show a surface");
}

#[test]
fn shader_matches_mirror_on_the_brushed_scene() {
    // The floor is an anisotropic receiver and reflector: ASG lobes, Laplace products (ASG x SG
    // and ASG x ASG) and the ASG table's integrators, against their f64 mirrors.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/default_scene/brushed.json");
    check(
        "brushed",
        sgltc::scene::file::load(&path).unwrap(),
        Visibility::FromShadowMaps,
        &[(6, 29), (35, 22), (24, 18), (40, 30), (24, 33), (12, 31)],
    );
}

#[test]
fn shader_matches_mirror_on_the_default_scene() {
    check(
        "default",
        default_scene::load().unwrap(),
        Visibility::FromShadowMaps,
        // (4, 28), (6, 28), (3, 27): the floor at the red wall's foot, whose pieces are split.
        &[(6, 29), (35, 22), (24, 18), (40, 30), (10, 10), (4, 28), (6, 28), (3, 27)],
    );
}

#[test]
fn shader_matches_mirror_with_thousands_of_reflectors() {
    check(
        "synthetic-4096",
        synthetic::panel_field(4096, 7),
        Visibility::FromShadowMaps,
        &[(14, 26), (24, 20), (30, 30)],
    );
}

/// The radiance pass against its mirror, triangle by triangle, the mirror with ray-cast
/// visibility (or the visibility the shadow maps gave): every record agrees to 1e-4 (the
/// diffuse part of the dimmest, to 5e-6 of the brightest). With ray casts, a shadow point whose
/// ray grazes an occluder's silhouette may be lit in the shadow map and not in the ray cast
/// (or the reverse): such a triangle must then agree with the mirror given the shadow map's
/// visibility, and at most 5% of the triangles may be such (the default scene: 53 of 1345, with
/// before contact refinement and the seven points none of 418).
fn radiance_agrees(name: &str, scene: sgltc::scene::Scene, visibility: Visibility) {
    let gpu = common::gpu();
    let mut r = common::renderer(&gpu, scene.clone(), 16, 12);
    r.render(&common::settings(Mode::Taylor, Output::Direct)).unwrap();
    let shader = r.read_radiance().unwrap();
    let scene = r.gpu_units_scene();
    let vis = radiance::gpu_visibility(&scene, &shader);
    let with_shadow_maps = radiance::all_with(&scene, |t, l| vis[t][l]);
    let mirror = match visibility {
        Visibility::RayCast => radiance::all(&scene),
        Visibility::FromShadowMaps => with_shadow_maps.clone(),
    };
    assert_eq!(shader.len(), mirror.len());
    // An emitter just above a reflector's horizon gives a sliver whose form factor is a small
    // difference of edge terms of order one: f32 keeps it to 5e-6 of the brightest
    // reflector's diffuse, not to 1e-4 of its own.
    let brightest = mirror.iter().map(|m| m.diffuse.max_element()).fold(0.0, f64::max);
    let mut at_shadow_edges = Vec::new();
    for (t, g) in shader.iter().enumerate() {
        if let Err(e) = radiance_matches(g, &mirror[t], brightest) {
            match radiance_matches(g, &with_shadow_maps[t], brightest) {
                Ok(()) => at_shadow_edges.push(t),
                Err(_) => panic!("{name}: triangle {t}: {e}"),
            }
        }
    }
    eprintln!("{name}: shadow map and ray cast disagree at triangles {at_shadow_edges:?} of {}", shader.len());
    assert!(at_shadow_edges.len() * 20 <= shader.len(), "{name}: too many: {at_shadow_edges:?}");
}

/// One reflector's radiance record against the mirror's: the diffuse part to 1e-4 of itself
/// (or of 5% of the brightest), each lobe's axis, sharpness and amplitude to 1e-4.
fn radiance_matches(g: &radiance::Radiance, m: &radiance::Radiance, brightest: f64) -> Result<(), String> {
    let rel = |a: glam::DVec3, b: glam::DVec3| (a - b).abs().max_element() / b.abs().max_element().max(1e-12);
    let err = (g.diffuse - m.diffuse).abs().max_element();
    if err > 1e-4 * m.diffuse.max_element().max(brightest * 0.05).max(1e-12) {
        return Err(format!("diffuse {:?} vs {:?}", g.diffuse, m.diffuse));
    }
    for (lg, lm) in g.lobes.iter().zip(&m.lobes) {
        let mut worst = rel(lg.amplitude, lm.amplitude)
            .max((lg.axis - lm.axis).length())
            .max((lg.sharpness - lm.sharpness).abs() / lm.sharpness);
        match (lg.tangent_mu, lm.tangent_mu) {
            (None, None) => {}
            (Some((tg, mg)), Some((tm, mm))) if lm.amplitude.max_element() > 0.0 => {
                // The tangent's sign is free.
                worst = worst.max(tg.cross(tm).length()).max((mg - mm).abs() / mm);
            }
            (Some(_), Some(_)) => {}
            _ => return Err(format!("one lobe is an ASG, the other not: {lg:?} vs {lm:?}")),
        }
        if worst > 1e-4 {
            return Err(format!("lobe differs by {worst}: {lg:?} vs {lm:?}"));
        }
    }
    Ok(())
}

#[test]
fn radiance_pass_matches_its_mirror() {
    radiance_agrees("default", default_scene::load().unwrap(), Visibility::RayCast);
    let brushed = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/default_scene/brushed.json");
    radiance_agrees("brushed", sgltc::scene::file::load(&brushed).unwrap(), Visibility::RayCast);
    radiance_agrees("synthetic-4096", synthetic::panel_field(4096, 7), Visibility::FromShadowMaps);
}

#[test]
fn radiance_pass_matches_its_mirror_under_an_area_light() {
    // The glossy Cornell box: its only light is its own emitter (Ke of the `light` material).
    let scene = sgltc::scene::file::load(std::path::Path::new("assets/cornell/glossy.json")).unwrap();
    assert!(scene.lights.is_empty() && scene.area_lights().len() == 1);
    radiance_agrees("cornell-glossy", scene, Visibility::FromShadowMaps);
}
