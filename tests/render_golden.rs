//! Golden images of the default scene, every mode and output, on the software adapter; the
//! chain uncut (`common::settings`), whose images the per-tile cut's thresholds would tie to
//! rounding (render_culling holds the cut to its bound).
//!
//! Tolerance (8-bit display images): at most 0.5% of pixels may differ at all, and none by
//! more than 2 levels in any channel. lavapipe renders byte-identically run to run; the
//! slack only absorbs another LLVM's rounding. `indirect` images are shown at exposure 4,
//! so that a change of a few percent in the interreflection moves them by several levels. On failure the actual image and a diff
//! (×8) are written to `target/golden-diff/`. Regenerate with `SGLTC_UPDATE_GOLDEN=1` — and
//! look at every image before committing it.

mod common;
use sgltc::render::{Mode, Output};
use sgltc::scene::default_scene;
use std::path::Path;

const W: u32 = 64;
const H: u32 = 48;
const REFERENCE_SPP: u32 = 64;

#[test]
fn default_scene_matches_golden_images() {
    let gpu = common::gpu();
    eprintln!("adapter: {}", gpu.describe());
    let mut r = common::renderer(&gpu, default_scene::load().unwrap(), W, H);
    let update = std::env::var_os("SGLTC_UPDATE_GOLDEN").is_some();
    let mut failures = Vec::new();
    for mode in Mode::ALL {
        for output in Output::ALL {
            let mut settings = common::settings(mode, output);
            settings.exposure = if output == Output::Indirect { 4.0 } else { 1.0 };
            r.render_converged(&settings, REFERENCE_SPP).unwrap();
            let actual = image::DynamicImage::ImageRgba8(r.read_ldr().unwrap()).to_rgb8();
            let name = format!("{}_{}.png", mode.name(), output.name());
            let path = Path::new("tests/golden").join(&name);
            if update {
                sgltc::plot::write_png_atomic(&path, &actual).unwrap();
                continue;
            }
            let expected = image::open(&path)
                .unwrap_or_else(|e| panic!("{}: {e} (SGLTC_UPDATE_GOLDEN=1 writes it)", path.display()))
                .to_rgb8();
            if let Some(why) = compare(&actual, &expected) {
                let dir = Path::new("target/golden-diff");
                std::fs::create_dir_all(dir).unwrap();
                sgltc::plot::write_png_atomic(&dir.join(&name), &actual).unwrap();
                sgltc::plot::write_png_atomic(&dir.join(format!("diff_{name}")), &diff(&actual, &expected)).unwrap();
                failures.push(format!("{name}: {why}"));
            }
        }
    }
    assert!(failures.is_empty(), "golden images differ (see target/golden-diff/):\n{}", failures.join("\n"));
}

fn compare(a: &image::RgbImage, b: &image::RgbImage) -> Option<String> {
    if a.dimensions() != b.dimensions() {
        return Some(format!("size {:?} vs {:?}", a.dimensions(), b.dimensions()));
    }
    let mut differing = 0;
    let mut worst = 0;
    for (p, q) in a.pixels().zip(b.pixels()) {
        let d = (0..3).map(|c| (p[c] as i32 - q[c] as i32).abs()).max().unwrap_or(0);
        worst = worst.max(d);
        if d > 0 {
            differing += 1;
        }
    }
    let limit = (a.width() * a.height()) as f64 * 0.005;
    (differing as f64 > limit || worst > 2).then(|| format!("{differing} pixels differ, worst by {worst} levels"))
}

fn diff(a: &image::RgbImage, b: &image::RgbImage) -> image::RgbImage {
    image::RgbImage::from_fn(a.width(), a.height(), |x, y| {
        let (p, q) = (a.get_pixel(x, y), b.get_pixel(x, y));
        image::Rgb([0, 1, 2].map(|c| ((p[c] as i32 - q[c] as i32).abs() * 8).min(255) as u8))
    })
}
