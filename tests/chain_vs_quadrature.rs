//! The chain against the integral it stands for, at single receiver points of the default
//! room with its three reflectors (`default_scene::load_three_reflectors`), with no GPU and
//! no noise: the f64 mirror of the receiver pass (`render::mirror::chain`) against a
//! quadrature of the true one-bounce integrand — every reflector triangle cut into k² pieces,
//! each point lit by the point light through the true BRDF (ray-cast shadows), seen by the
//! receiver through its true BRDF. What it shows is the refined chain's error
//! (docs/method.md §2.2): the receiver's lobes, and the reflector's SG lobes with their rest,
//! each constant per triangle.
//!
//! Run with `-- --nocapture` for the table (README, *The refined receiver*).

use glam::DVec3;
use sgltc::math::asg_table::AsgTable;
use sgltc::math::brdf::eval_cos;
use sgltc::math::method::Method;
use sgltc::math::sg_table::SgTable;
use sgltc::render::gpu_scene::reflectors;
use sgltc::render::mirror::chain::{indirect, Lighting, Receiver};
use sgltc::render::mirror::radiance::{all, ray_cast_shadow};
use sgltc::render::mirror::visibility::{occluded, triangles};
use sgltc::scene::Scene;

/// The true indirect light at `r` from every reflector of `scene`, by the midpoint rule on each
/// triangle cut into `k²` similar pieces, or more for a triangle near `r`: four pieces per
/// distance to it, up to 96² (1 cm from a wall, doubling that changes the sum by under 1%).
fn quadrature(scene: &Scene, r: &Receiver, k: usize) -> DVec3 {
    let set = reflectors(scene);
    let blockers = triangles(scene);
    let d3 = |v: [f32; 4]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
    let mut sum = DVec3::ZERO;
    for tri in &set.triangles {
        let (a, b, c) = (d3(tri.v0), d3(tri.v1), d3(tri.v2));
        let nt = d3(tri.normal_area);
        if nt.dot(r.x - a) <= 1e-4 {
            continue;
        }
        let m = &set.materials[tri.v0[3] as usize];
        let size = (b - a).length().max((c - a).length()).max((c - b).length());
        let apart = ((a + b + c) / 3.0 - r.x).length() - size;
        let k = ((4.0 * size / apart.max(1e-3)).ceil() as usize).clamp(k, 96);
        let piece = tri.normal_area[3] as f64 / (k * k) as f64;
        // The centroids of the k² pieces: (i + 1/3, j + 1/3) / k and, pointing the other
        // way, (i + 2/3, j + 2/3) / k.
        for i in 0..k {
            for j in 0..k - i {
                for (up, o) in [(false, 1.0 / 3.0), (true, 2.0 / 3.0)] {
                    if up && i + j + 1 >= k {
                        continue;
                    }
                    let (u, v) = ((i as f64 + o) / k as f64, (j as f64 + o) / k as f64);
                    let y = a + (b - a) * u + (c - a) * v;
                    let d = y - r.x;
                    let d2 = d.length_squared();
                    let w = d / d2.sqrt();
                    let cos_y = -nt.dot(w);
                    if r.n.dot(w) <= 0.0 || cos_y <= 0.0 {
                        continue;
                    }
                    let mut leaving = DVec3::ZERO;
                    for light in &scene.lights {
                        let lp = light.position.as_dvec3();
                        let l = (lp - y).normalize();
                        if nt.dot(l) <= 0.0 || occluded(&blockers, y, lp, 1e-5) {
                            continue;
                        }
                        let e = (light.color * light.intensity).as_dvec3() / (lp - y).length_squared();
                        leaving += e * eval_cos(nt, l, -w, m.albedo.as_dvec3(), m.f0.as_dvec3(), m.roughness as f64);
                    }
                    let seen = eval_cos(r.n, w, r.o, r.albedo, r.f0, r.alpha);
                    sum += leaving * seen * (cos_y / d2 * piece);
                }
            }
        }
    }
    sum
}

#[test]
fn the_refined_receiver_carries_the_light_the_papers_loses() {
    let scene = sgltc::scene::default_scene::load_three_reflectors().unwrap();
    let set = reflectors(&scene);
    let radiance = all(&scene);
    let shadow_at = ray_cast_shadow(&scene);
    let (table, asg) = (SgTable::embedded().unwrap(), AsgTable::embedded().unwrap());
    let (lo, hi) = scene.bounds();
    let eye = scene.camera.eye.as_dvec3();
    let material = |name: &str| {
        let mesh = scene.meshes.iter().find(|m| m.name == name).unwrap();
        scene.materials[mesh.material].clone()
    };
    // (surface, point, normal, how far the refined chain may be from the quadrature).
    let points = [
        ("floor", DVec3::new(0.3, 0.0, 0.8), DVec3::Y, 0.05),
        ("floor", DVec3::new(-0.9, 0.0, 1.2), DVec3::Y, 0.12),
        ("floor", DVec3::new(1.0, 0.0, -0.5), DVec3::Y, 0.05),
        ("floor", DVec3::new(0.0, 0.0, 1.6), DVec3::Y, 0.05),
        // Beside a wall: 1.224 and 1.067 with each wall piece taken whole, 1.037 and 0.993 now
        // that the pieces large or across the floor's GGX core are split (the paper's 1.02 and
        // 0.91).
        ("floor", DVec3::new(1.9, 0.0, 2.0), DVec3::Y, 0.06),
        ("floor", DVec3::new(-1.85, 0.0, 2.2), DVec3::Y, 0.06),
        // 1.019 before the reflector's rest, 0.975 with it.
        ("back_wall", DVec3::new(0.3, 1.0, lo.z as f64 + 1e-3), DVec3::Z, 0.03),
        ("ceiling", DVec3::new(0.3, hi.y as f64 - 1e-3, 0.5), -DVec3::Y, 0.03),
    ];
    let sum = |v: DVec3| v.x + v.y + v.z;
    eprintln!("| point | quadrature | refined (`exact`) / quadrature | paper's (`ltc` form) / quadrature |");
    for (name, x, n, tolerance) in points {
        let m = material(name);
        let (albedo, f0, alpha) = (m.albedo.as_dvec3(), m.f0.as_dvec3(), m.roughness as f64);
        let r = Receiver { x, n, o: (eye - x).normalize(), albedo, f0, alpha, alpha_t: alpha, tangent: DVec3::ZERO };
        let truth = sum(quadrature(&scene, &r, 12));
        let lighting = Lighting { radiance: &radiance, lights: scene.lights.len(), shadow_at: &shadow_at };
        let refined = sum(indirect(&r, &set, &lighting, Method::Exact, &table, &asg).0) / truth;
        let paper = sum(indirect(&r, &set, &lighting, Method::Ltc, &table, &asg).0) / truth;
        eprintln!("| {name} {x} | {truth:.4e} | {refined:.3} | {paper:.3} |");
        assert!((refined - 1.0).abs() <= tolerance, "{name} {x}: refined chain {refined} of the quadrature");
        if name == "floor" && x.x.abs() < 1.5 {
            // The floor sees the coloured walls through its GGX lobe's tails: the paper's
            // receiver (an SG, and the LTC for diffuse walls) loses near half of it.
            assert!(paper < 0.7, "{name} {x}: the paper's chain {paper} of the quadrature");
        }
    }
}

#[test]
fn a_box_on_the_floor_gets_its_light_with_and_without_contact_refinement() {
    // The white box's front face 13 cm above the glossy floor. The floor triangles it sees lie
    // partly in the box's shadow or under it: with uniform subdivision the chain carried a
    // fifth of the light with the centroid's shadow (0.21), 0.41 with the triangle's mean
    // shadow, and 0.89 once contact refinement halved them near other surfaces. Taking each
    // lobe's shadow over its footprint (`lobe_shadow` (`wgsl/lobe_shadow.wgsl`)) gives 0.90 without the refinement
    // and 0.89 with it; the chain's split pieces (`refined_split`), 0.978 and 0.934.
    let mut scene = sgltc::scene::default_scene::load_three_reflectors().unwrap();
    assert_eq!(scene.contact_levels, 1, "the default scene refines once");
    let (table, asg) = (SgTable::embedded().unwrap(), AsgTable::embedded().unwrap());
    let m = {
        let mesh = scene.meshes.iter().find(|m| m.name == "box").unwrap();
        scene.materials[mesh.material].clone()
    };
    let (x, n) = (DVec3::new(-0.745, 0.127, 0.051), DVec3::new(0.42261797, 0.0, 0.90630794));
    let r = Receiver {
        x,
        n,
        o: (scene.camera.eye.as_dvec3() - x).normalize(),
        albedo: m.albedo.as_dvec3(),
        f0: m.f0.as_dvec3(),
        alpha: m.roughness as f64,
        alpha_t: m.roughness as f64,
        tangent: DVec3::ZERO,
    };
    let sum = |v: DVec3| v.x + v.y + v.z;
    let truth = sum(quadrature(&scene, &r, 12));
    let mut ratios = Vec::new();
    for levels in [0, 1] {
        scene.contact_levels = levels;
        let set = reflectors(&scene);
        let (radiance, shadow_at) = (all(&scene), ray_cast_shadow(&scene));
        let lighting = Lighting { radiance: &radiance, lights: scene.lights.len(), shadow_at: &shadow_at };
        let chain = indirect(&r, &set, &lighting, Method::Exact, &table, &asg).0;
        ratios.push(sum(chain) / truth);
        eprintln!(
            "contact levels {levels}: {} reflectors, chain / quadrature {:.3}",
            set.triangles.len(),
            ratios[levels as usize]
        );
    }
    assert!((ratios[0] - 1.0).abs() < 0.15, "uniform subdivision: {}", ratios[0]);
    assert!((ratios[1] - 1.0).abs() < 0.15, "contact refinement: {}", ratios[1]);
}

/// Floor points of a scene against the quadrature: the chain (`exact`) over the true light.
struct FloorProbe {
    scene: Scene,
    set: sgltc::render::gpu_scene::Reflectors,
    radiance: Vec<sgltc::render::mirror::radiance::Radiance>,
    shadow_at: Box<dyn Fn(usize, DVec3) -> f64>,
    tables: (SgTable, AsgTable),
    floor: sgltc::scene::Material,
}

impl FloorProbe {
    fn new(scene: Scene) -> FloorProbe {
        let floor = {
            let mesh = scene.meshes.iter().find(|m| m.name == "floor").unwrap();
            scene.materials[mesh.material].clone()
        };
        FloorProbe {
            set: reflectors(&scene),
            radiance: all(&scene),
            shadow_at: Box::new(ray_cast_shadow(&scene)),
            tables: (SgTable::embedded().unwrap(), AsgTable::embedded().unwrap()),
            floor,
            scene,
        }
    }

    /// The chain's light at floor point `x` over the quadrature's (`k²` pieces a triangle).
    fn ratio(&self, x: DVec3, k: usize) -> f64 {
        let r = Receiver {
            x,
            n: DVec3::Y,
            o: (self.scene.camera.eye.as_dvec3() - x).normalize(),
            albedo: self.floor.albedo.as_dvec3(),
            f0: self.floor.f0.as_dvec3(),
            alpha: self.floor.roughness as f64,
            alpha_t: self.floor.roughness as f64,
            tangent: DVec3::ZERO,
        };
        let sum = |v: DVec3| v.x + v.y + v.z;
        let lighting =
            Lighting { radiance: &self.radiance, lights: self.scene.lights.len(), shadow_at: &*self.shadow_at };
        let (table, asg) = &self.tables;
        sum(indirect(&r, &self.set, &lighting, Method::Exact, table, asg).0) / sum(quadrature(&self.scene, &r, k))
    }
}

#[test]
fn the_reflectors_rest_sends_the_walls_ggx_tails() {
    // The walls' glossy part alone (their albedo 0): one SG per light under-sent across the
    // floor (0.84 of the quadrature at (-0.9, 0, 1.2), docs/method.md §2.2), which the rest of
    // the true GGX beyond it, uniform over each polygon, makes up.
    let mut scene = sgltc::scene::default_scene::load_three_reflectors().unwrap();
    for m in scene.materials.iter_mut().filter(|m| m.name == "red_paint" || m.name == "blue_paint") {
        m.albedo = glam::Vec3::ZERO;
    }
    let probe = FloorProbe::new(scene);
    for x in
        [DVec3::new(0.3, 0.0, 0.8), DVec3::new(-0.9, 0.0, 1.2), DVec3::new(1.0, 0.0, -0.5), DVec3::new(0.0, 0.0, 1.6)]
    {
        let ratio = probe.ratio(x, 12);
        eprintln!("walls' glossy part alone, floor {x}: chain / quadrature {ratio:.3}");
        assert!((ratio - 1.0).abs() < 0.05, "floor {x}: chain {ratio} of the quadrature");
    }
}

#[test]
fn split_pieces_light_the_floor_at_the_walls_foot() {
    // Floor points 3 and 10 cm from the red wall, where its pieces subtend large polygons or
    // lie across the floor's sharp GGX core (α = 0.1): taken whole they carried 0.66–1.62 of the
    // quadrature's light (the rest's negative part left out over polygons larger than the core,
    // the paper's form over large ones); split (`refined_split`), 0.98–1.22. At 1 cm, 0.85–1.26.
    let probe = FloorProbe::new(sgltc::scene::default_scene::load_three_reflectors().unwrap());
    let mut worst: f64 = 0.0;
    for (d, z) in [(0.03, 0.6), (0.03, 1.7), (0.03, 2.6), (0.1, 0.6), (0.1, 1.7), (0.1, 2.6)] {
        let ratio = probe.ratio(DVec3::new(-2.0 + d, 0.0, z), 6);
        eprintln!("floor {d} m from the red wall, z = {z}: chain / quadrature {ratio:.3}");
        worst = worst.max((ratio - 1.0).abs());
    }
    assert!(worst <= 0.25, "at the wall's foot the chain is {worst} off the quadrature");
}
