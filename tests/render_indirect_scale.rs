//! Half-resolution indirect (`Settings::indirect_scale`): the receiver passes shade one pixel
//! of each 2×2 block and the compose pass rebuilds the rest from alike neighbours
//! (`wgsl/upsample.wgsl`). The shaded pixels must come out exactly as at full resolution and
//! the image close to the full-resolution one (its error on the bench's scenes is in the
//! README).

mod common;
use sgltc::render::{IndirectScale, Mode, Output, Settings};
use sgltc::scene::default_scene;

#[test]
fn half_resolution_indirect_keeps_its_samples_and_stays_close() {
    let gpu = common::gpu();
    // Odd sizes: the last column and row have no shaded neighbour beyond them. (The error
    // grows as pixels get coarser: 0.12 at 61×47, 0.047 here, 0.022 at 320×240, before contact
    // refinement. What is left is where no shaded pixel lies on the surface: a face seen
    // edge-on, one pixel wide; and since contact refinement lit it, the highlight at the sphere's
    // bottom — the glossy floor's reflection of the light, a few pixels wide — whose 10 worst
    // pixels are 57% of the squared error: 0.086 here.)
    let (w, h) = (161, 121);
    let mut r = common::renderer(&gpu, default_scene::load().unwrap(), w, h);
    let full = common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1);
    let half_settings =
        Settings { indirect_scale: IndirectScale::Half, ..common::settings(Mode::Taylor, Output::Indirect) };
    r.render_converged(&half_settings, 1).unwrap();
    let half = r.read_hdr().unwrap().rgb;
    let mut worst_sample = 0.0f32;
    for y in (0..h).step_by(2) {
        for x in (0..w).step_by(2) {
            let i = (y * w + x) as usize;
            for c in 0..3 {
                worst_sample = worst_sample.max((half[i][c] - full[i][c]).abs());
            }
        }
    }
    let error = common::relative_rmse(&half, &full);
    eprintln!(
        "half-resolution indirect: relative RMSE {error:.3e} against full; shaded pixels off by {worst_sample:e}"
    );
    assert_eq!(worst_sample, 0.0, "the shaded pixels are the full-resolution ones");
    assert!(error < 0.1, "half-resolution indirect is {error} off the full-resolution image");
    assert!(half.iter().flatten().all(|v| v.is_finite() && *v >= 0.0), "finite, non-negative radiance");
    // Back to full resolution: the same image as before.
    assert_eq!(common::hdr(&mut r, Mode::Taylor, Output::Indirect, 1), full, "full resolution restored");
}
