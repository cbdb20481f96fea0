//! The per-tile cut of the reflector hierarchy (`Settings::cull`): a switch that can be turned
//! off, whose error against the uncut render is small, that lists far fewer entries than there
//! are triangles, whose frames are reproducible (each tile's cut is made by one invocation),
//! and whose stated bound holds at every pixel — and is nearly reached where it should be.

mod common;
use glam::Vec3;
use sgltc::render::{Mode, Output, Renderer, Settings, CULL_TILE};
use sgltc::scene::{synthetic, Camera, Material, Mesh, PointLight, Scene};

/// The largest |cut − uncut| / bound over the pixels and channels, and how many exceed the
/// bound (beyond f32 rounding).
fn against_bound(r: &Renderer, cut: &[[f32; 3]], uncut: &[[f32; 3]]) -> (f64, usize) {
    let (w, _) = r.size();
    let tiles = r.read_tile_cuts().unwrap();
    let across = w.div_ceil(CULL_TILE);
    let (mut worst, mut over) = (0.0f64, 0);
    for (i, (a, b)) in cut.iter().zip(uncut).enumerate() {
        let (x, y) = (i as u32 % w, i as u32 / w);
        let bound = tiles[((y / CULL_TILE) * across + x / CULL_TILE) as usize].0.error_bound as f64;
        for c in 0..3 {
            let d = (a[c] - b[c]).abs() as f64;
            if bound > 0.0 {
                worst = worst.max(d / bound);
            }
            if d > bound * (1.0 + 1e-3) + 1e-5 * (b[c].abs() as f64) + 1e-9 {
                over += 1;
            }
        }
    }
    (worst, over)
}

#[test]
fn the_cut_is_accurate_selective_reproducible_and_within_its_bound() {
    let gpu = common::gpu();
    let (w, h) = (48, 48);
    let mut r = common::renderer(&gpu, synthetic::panel_field(2048, 7), w, h);
    let full = common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1);
    let culled_settings = Settings { cull: Some(3e-4), ..common::settings(Mode::Taylor, Output::Indirect) };
    r.render_converged(&culled_settings, 1).unwrap();
    let culled = r.read_hdr().unwrap().rgb;
    let kept: f64 = r.read_tile_counts().unwrap().iter().map(|&(c, px)| c as f64 * px as f64).sum();
    let fraction = kept / (w * h * r.reflector_count()) as f64;
    let error = common::relative_rmse(&culled, &full);
    let (worst, over) = against_bound(&r, &culled, &full);
    eprintln!(
        "cut ε = 3e-4: {:.1}% of the pixel-triangle evaluations, relative RMSE {error:.2e}, \
         largest error / bound {worst:.2e}",
        100.0 * fraction
    );
    assert!(error <= 0.01, "cut error {error}");
    assert!(fraction < 0.3, "the cut should list far fewer entries than triangles, kept {fraction}");
    assert_eq!(over, 0, "pixels beyond the tile's error bound");
    r.invalidate_culling();
    r.render_converged(&culled_settings, 1).unwrap();
    assert_eq!(r.read_hdr().unwrap().rgb, culled, "cut frames are reproducible");
    // A coarse cut: a larger error, still within the bound.
    r.render_converged(&Settings { cull: Some(0.3), ..culled_settings }, 1).unwrap();
    let coarse = r.read_hdr().unwrap().rgb;
    assert_eq!(against_bound(&r, &coarse, &full).1, 0, "pixels beyond the coarse cut's bound");
    let again = common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1);
    assert_eq!(again, full, "turning the cut off restores the uncut image");
}

/// Two reflector triangles at one height above a white floor, lit from below: a tiny one
/// facing down, which sends light to the floor under it, and 3 m away a large one facing up,
/// which stays dark. Their cluster's representative stands where most of the area is, near
/// the dark one, with their mean radiance: under the tiny triangle the floor loses almost all
/// it receives — almost what the bound allows, since the cluster's box reaches down to the
/// tiny triangle and its power is all the tiny one's.
fn lit_speck_and_dark_sheet() -> Scene {
    let v = Vec3::new;
    let speck = [v(-0.025, 1.0, -0.025), v(0.0, 1.0, 0.025), v(0.025, 1.0, -0.025)];
    let sheet = [v(2.5, 1.0, -0.5), v(3.5, 1.0, -0.5), v(3.0, 1.0, 0.5)];
    let pair = Mesh {
        name: "pair".into(),
        material: 0,
        positions: [speck, sheet].concat(),
        normals: vec![-Vec3::Y, -Vec3::Y, -Vec3::Y, Vec3::Y, Vec3::Y, Vec3::Y],
        indices: vec![0, 1, 2, 3, 4, 5],
        reflector: true,
        uvs: Vec::new(),
        tangents: Vec::new(),
    };
    let f = 5.0;
    let floor = common::quad("floor", 1, [v(-f, 0.0, f), v(f, 0.0, f), v(f, 0.0, -f), v(-f, 0.0, -f)], false);
    let diffuse = |name: &str, albedo: f32| Material {
        name: name.into(),
        albedo: Vec3::splat(albedo),
        f0: Vec3::ZERO,
        roughness: 1.0,
        emission: Vec3::ZERO,
        maps: None,
        anisotropy: None,
    };
    Scene {
        meshes: vec![pair, floor],
        materials: vec![diffuse("reflector_pair", 0.9), diffuse("floor", 0.8)],
        camera: Camera { eye: v(0.0, 0.5, 1.5), target: Vec3::ZERO, up: Vec3::Y, fov_y: 40.0 },
        lights: vec![PointLight { position: v(0.4, 0.6, 0.0), color: Vec3::ONE, intensity: 4.0 }],
        reflector_edge: 2.0,
    }
}

#[test]
fn the_bound_holds_and_is_nearly_reached_where_a_representative_misses() {
    let gpu = common::gpu();
    let (w, h) = (64, 64);
    let mut r = common::renderer(&gpu, lit_speck_and_dark_sheet(), w, h);
    assert_eq!(r.reflector_count(), 2);
    let full = common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1);
    // A budget so large that the cut keeps the root: the cluster is spread far too wide for
    // the cut to choose it, which is what makes its representative miss.
    r.render_converged(&Settings { cull: Some(1e30), ..common::settings(Mode::Taylor, Output::Indirect) }, 1).unwrap();
    let culled = r.read_hdr().unwrap().rgb;
    let cuts = r.read_tile_cuts().unwrap();
    let seen: Vec<_> = cuts.iter().filter(|(c, _)| c.count > 0).collect();
    assert!(!seen.is_empty());
    assert!(
        seen.iter().all(|(c, _)| c.opened == 0 && c.count == 1),
        "every tile keeps the pair as one cluster: {cuts:?}"
    );
    let (worst, over) = against_bound(&r, &culled, &full);
    eprintln!("lit speck and dark sheet: largest error / bound {worst:.3}");
    assert_eq!(over, 0, "pixels beyond the tile's error bound");
    // The bound's BRDF factor carries the clamped-cosine SG's peak 1.17, and the floor point
    // right below the speck sees it at cos θ ≈ 1 from a distance close to the boxes' gap.
    assert!(worst >= 0.6, "the bound should be nearly reached below the speck: {worst}");
    let lost: f32 = full.iter().zip(&culled).map(|(a, b)| a[1] - b[1]).sum();
    assert!(lost > 0.9 * full.iter().map(|a| a[1]).sum::<f32>(), "the representative sends next to nothing");
}
