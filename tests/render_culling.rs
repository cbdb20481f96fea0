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

/// What a user gets without choosing: the cut at `DEFAULT_CULL`, in the library's settings and
/// so in the CLI, the viewer and the page; on the default scene a few per cent from the uncut
/// image: 5.4e-2 at 64×48 with every surface reflecting when written (2.6e-2 with its three
/// reflectors; 64×48 is the hardest size, its tiles each span metres of the room), where the
/// reference is 0.036 from the uncut `best` at 40×30.
#[test]
fn the_default_is_the_cut_at_its_budget() {
    use sgltc::render::settings::DEFAULT_CULL;
    assert_eq!(Settings::default().cull, Some(DEFAULT_CULL));
    assert_eq!(sgltc::app::options::ViewerOptions::default().cull, Some(DEFAULT_CULL));
    let gpu = common::gpu();
    let (w, h) = (64, 48);
    let mut r = common::renderer(&gpu, sgltc::scene::default_scene::load().unwrap(), w, h);
    let uncut = common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1);
    r.render_converged(&Settings { mode: Mode::Taylor, output: Output::Indirect, ..Default::default() }, 1).unwrap();
    let cut = r.read_hdr().unwrap().rgb;
    let kept: f64 = r.read_tile_counts().unwrap().iter().map(|&(c, px)| c as f64 * px as f64).sum();
    let fraction = kept / (w * h * r.reflector_count()) as f64;
    let error = common::relative_rmse(&cut, &uncut);
    eprintln!("default cut: {:.1}% of the evaluations, relative RMSE {error:.2e} from uncut", 100.0 * fraction);
    assert!(error > 0.0 && error < 0.07, "the default cut is {error} from the uncut image");
    assert!(fraction < 0.5, "the default cut keeps {fraction} of the evaluations");
}

/// Two reflector triangles at one height above a white floor, facing down: a glossy speck
/// right above the light, whose sharp reflected lobe points straight down at the floor under
/// it, and 3 m away a large, dim diffuse sheet. The speck has nearly all the cluster's power
/// bound (its lobe's peak: 89%), the sheet most of its light (the lobe's integral is small:
/// 76% by `radiance_weight`), so the cluster's representative, which stands at the centre of
/// its light, is 2.3 m from the speck: under the speck the floor loses almost
/// all it receives — almost what the bound allows, since the cluster's box reaches down to the
/// speck and its power is nearly all the speck's.
fn glossy_speck_and_dim_sheet() -> Scene {
    let v = Vec3::new;
    let speck = Mesh {
        name: "speck".into(),
        material: 0,
        positions: vec![v(-0.025, 1.0, -0.025), v(0.0, 1.0, 0.025), v(0.025, 1.0, -0.025)],
        normals: vec![-Vec3::Y; 3],
        indices: vec![0, 1, 2],
        reflector: true,
        uvs: Vec::new(),
        tangents: Vec::new(),
    };
    let sheet = Mesh {
        name: "sheet".into(),
        material: 1,
        positions: vec![v(2.0, 1.0, -1.0), v(3.0, 1.0, 1.0), v(4.0, 1.0, -1.0)],
        normals: vec![-Vec3::Y; 3],
        indices: vec![0, 1, 2],
        reflector: true,
        uvs: Vec::new(),
        tangents: Vec::new(),
    };
    let f = 5.0;
    let floor = common::quad("floor", 2, [v(-f, 0.0, f), v(f, 0.0, f), v(f, 0.0, -f), v(-f, 0.0, -f)], false);
    let material = |name: &str, albedo: f32, f0: f32, roughness: f32| Material {
        name: name.into(),
        albedo: Vec3::splat(albedo),
        f0: Vec3::splat(f0),
        roughness,
        emission: Vec3::ZERO,
        maps: None,
        anisotropy: None,
    };
    Scene {
        meshes: vec![speck, sheet, floor],
        materials: vec![
            material("speck", 0.0, 1.0, 0.1),
            material("sheet", 0.9, 0.0, 1.0),
            material("floor", 0.8, 0.0, 1.0),
        ],
        camera: Camera { eye: v(0.0, 0.5, 1.5), target: Vec3::ZERO, up: Vec3::Y, fov_y: 40.0 },
        lights: vec![PointLight { position: v(0.0, 0.6, 0.0), color: Vec3::ONE, intensity: 4.0 }],
        reflector_edge: 10.0,
        contact_levels: 0,
    }
}

#[test]
fn the_bound_holds_and_is_nearly_reached_where_a_representative_misses() {
    let gpu = common::gpu();
    let (w, h) = (64, 64);
    let mut r = common::renderer(&gpu, glossy_speck_and_dim_sheet(), w, h);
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
    eprintln!("glossy speck and dim sheet: largest error / bound {worst:.3}");
    assert_eq!(over, 0, "pixels beyond the tile's error bound");
    // The bound's BRDF factor carries the clamped-cosine SG's peak 1.17, and the floor point
    // right below the speck sees it at cos θ ≈ 1 from a distance close to the boxes' gap.
    assert!(worst >= 0.6, "the bound should be nearly reached below the speck: {worst}");
    let lost: f32 = full.iter().zip(&culled).map(|(a, b)| a[1] - b[1]).sum();
    assert!(lost > 0.9 * full.iter().map(|a| a[1]).sum::<f32>(), "the representative sends next to nothing");
}

/// The representatives stand at the centre of their triangles' light, and glossy clusters
/// send intensity lobes with the facing of what they merged. On the panel field made diffuse,
/// whose nearer panels are brighter (lit from the centre) and nearer the receivers,
/// area-weighted representatives made this cut send too little (relative RMSE 1.5e-2, −1.6% of
/// the image's light, when they were); weighted by light, 3.4e-3 and −0.2%. On the glossy
/// field, one radiance lobe per light left the cut at 2.2e-2 (−0.8% of the light); four
/// intensity lobes, 1.45e-2 (−1.5%: what is left of the cut's error is a deficit,
/// docs/method.md §2.7). With the coupled diffuse term and the refined receiver, 2.1e-2
/// (−2.3%): a triangle's diffuse part reaches each receiver through its exitance factor
/// toward it, a cluster's is its triangles' mean over directions (docs/method.md §1.2). With
/// the cut ranking clusters by the square of their inexactness (cheaper fine cuts, coarser
/// coarse ones: wgsl/cull.wgsl) and two lobes a cluster, 3.0e-2 (−1.6%). With the bound's BRDF
/// toward each cluster and the glossy floor's lobe widths in the key, 1.33e-2 (−0.4%); the
/// diffuse field 4.4e-3 (−0.2%).
#[test]
fn a_coarse_cut_follows_bright_near_and_glossy_clusters() {
    let gpu = common::gpu();
    let (w, h) = (48, 48);
    for (glossy, rmse_max, light_max) in [(false, 1e-2, 5e-3), (true, 3.5e-2, 3e-2)] {
        let mut scene = synthetic::panel_field(2048, 7);
        if !glossy {
            scene.materials[0].f0 = Vec3::ZERO;
        }
        let mut r = common::renderer(&gpu, scene, w, h);
        let full = common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1);
        let cut_settings = Settings { cull: Some(1e-2), ..common::settings(Mode::Taylor, Output::Indirect) };
        r.render_converged(&cut_settings, 1).unwrap();
        let cut = r.read_hdr().unwrap().rgb;
        let total = |img: &[[f32; 3]]| img.iter().map(|p| (p[0] + p[1] + p[2]) as f64).sum::<f64>();
        let light = total(&cut) / total(&full) - 1.0;
        let error = common::relative_rmse(&cut, &full);
        eprintln!(
            "{} field, ε = 1e-2: relative RMSE {error:.2e}, light {light:+.2e}",
            if glossy { "glossy" } else { "diffuse" }
        );
        assert!(light.abs() < light_max, "the cut's image has {light:+} of the uncut one's light");
        assert!(error < rmse_max, "cut error {error}");
    }
}
