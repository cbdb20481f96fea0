//! The vendored Cornell boxes (`assets/cornell/`) through `sgltc render --scene`, each lit
//! only by its own emitter: a finite picture, the emitter its brightest spot, the red wall on
//! the left, and light that bounced (the ceiling, which the downward emitter cannot reach, is
//! lit in the `indirect` output).

mod common;
use sgltc::render::output::HdrImage;

fn render(scene: &str, output: &str) -> HdrImage {
    let dir = common::scratch("render-scenes", &format!("{scene}-{output}"));
    let (png, pfm) = (dir.join("out.png"), dir.join("out.pfm"));
    let path = format!("assets/cornell/{scene}.json");
    let args = ["render", "--scene", &path, "--output", output, "--size", "48x48", "--hdr"];
    let out = common::sgltc(&[&args[..], &[pfm.to_str().unwrap(), "--out", png.to_str().unwrap()]].concat());
    assert!(out.status.success(), "{scene}: {}", String::from_utf8_lossy(&out.stderr));
    HdrImage::from_pfm(&std::fs::read(&pfm).unwrap(), "render").unwrap()
}

#[test]
fn each_cornell_box_renders_under_its_own_emitter() {
    for scene in ["original", "glossy", "sphere", "mirror"] {
        let full = render(scene, "full");
        let at = |img: &HdrImage, x: u32, y: u32| img.rgb[(y * img.width + x) as usize];
        assert!(full.rgb.iter().flatten().all(|v| v.is_finite() && *v >= 0.0), "{scene}: finite, non-negative");
        let brightest = (0..full.rgb.len()).max_by(|&a, &b| full.rgb[a][0].total_cmp(&full.rgb[b][0])).unwrap();
        assert!(
            (brightest as u32 / full.width) < full.height / 4,
            "{scene}: the emitter, at the top, is brightest, not pixel {brightest}"
        );
        let left = at(&full, 3, 24);
        assert!(left[0] > 2.0 * left[1] && left[0] > 2.0 * left[2], "{scene}: red wall on the left: {left:?}");
        let indirect = render(scene, "indirect");
        let ceiling = at(&indirect, 24, 3);
        let direct_ceiling = at(&full, 24, 3)[1] - ceiling[1];
        assert!(ceiling[1] > 1e-3, "{scene}: the ceiling gets bounced light: {ceiling:?}");
        assert!(direct_ceiling.abs() <= 1e-3 * ceiling[1].max(1.0), "{scene}: and only bounced light");
    }
}
