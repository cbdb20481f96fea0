//! `sgltc compare A B --out err.png` (each a PFM or an OpenEXR file): the error image |a − b|
//! with a colour map and a scale bar, and RMSE, relative RMSE and the ratio of the two images'
//! total light (against B, the reference).

use super::Failure;
use sgltc::plot::{write_png_atomic, Colormap, Heatmap};
use sgltc::render::output::HdrImage;
use std::path::Path;

/// RMSE and relative RMSE of `a` against the reference `b`.
pub fn rmse(a: &HdrImage, b: &HdrImage) -> (f64, f64) {
    sgltc::render::output::rmse(&a.rgb, &b.rgb)
}

fn load(path: &Path) -> Result<HdrImage, Failure> {
    let bytes = std::fs::read(path).map_err(|e| Failure::Input(format!("cannot read {}: {e}", path.display())))?;
    let label = path.display().to_string();
    // OpenEXR by its magic number, PFM otherwise.
    let img = if bytes.starts_with(&[0x76, 0x2f, 0x31, 0x01]) {
        HdrImage::from_exr(&bytes, &label).map_err(|e| Failure::Input(e.to_string()))?
    } else {
        HdrImage::from_pfm(&bytes, &label).map_err(|e| Failure::Input(e.to_string()))?
    };
    if let Some(i) = img.rgb.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
        let (x, y) = (i as u32 % img.width, i as u32 / img.width);
        return Err(Failure::Input(format!("{}: pixel ({x}, {y}) is NaN or infinite", path.display())));
    }
    Ok(img)
}

pub fn run(a: &Path, b: &Path, out: &Path, scale: Option<f64>) -> Result<(), Failure> {
    super::render::check_extension(out, "png", "--out")?;
    super::render::check_writable(out)?;
    let (ia, ib) = (load(a)?, load(b)?);
    if (ia.width, ia.height) != (ib.width, ib.height) {
        return Err(Failure::Input(format!(
            "{} is {}x{} but {} is {}x{}",
            a.display(),
            ia.width,
            ia.height,
            b.display(),
            ib.width,
            ib.height
        )));
    }
    let (rmse, rel) = rmse(&ia, &ib);
    // A black reference has no relative error: JSON null (JSON has no infinity), said on stderr.
    let rel_json = if rel.is_finite() { rel.to_string() } else { "null".into() };
    if !rel.is_finite() {
        eprintln!("sgltc: {} is black everywhere: the relative RMSE is undefined", b.display());
    }
    // How much light a carries relative to b, over the whole image (the bias RMSE hides).
    let total = |img: &HdrImage| img.rgb.iter().map(|p| p.iter().map(|c| *c as f64).sum::<f64>()).sum::<f64>();
    let ratio = total(&ia) / total(&ib);
    let ratio_json = if ratio.is_finite() { ratio.to_string() } else { "null".into() };
    println!("{{\"rmse\": {rmse}, \"relative_rmse\": {rel_json}, \"mean_ratio\": {ratio_json}}}");
    // Per pixel, the mean over channels of |a − b|.
    let err: Vec<f64> = ia
        .rgb
        .iter()
        .zip(&ib.rgb)
        .map(|(p, q)| (0..3).map(|c| (p[c] as f64 - q[c] as f64).abs()).sum::<f64>() / 3.0)
        .collect();
    let hi = scale.unwrap_or_else(|| err.iter().fold(0.0f64, |m, e| m.max(*e))).max(1e-12);
    let title = format!(
        "|a - b|, RMSE {}, relative {}",
        sgltc::plot::format_compact(rmse),
        if rel.is_finite() { sgltc::plot::format_compact(rel) } else { "undefined".into() }
    );
    let upscale = (512 / ia.width.max(ia.height)).clamp(1, 8);
    let img = Heatmap::new(&err, ia.width as usize, ia.height as usize)
        .map_err(|e| Failure::Runtime(e.to_string()))?
        .colormap(Colormap::Inferno)
        .range(0.0, hi)
        .title(title)
        .upscale(upscale)
        .render();
    write_png_atomic(out, &img).map_err(Failure::from)?;
    eprintln!("sgltc: wrote {}", out.display());
    Ok(())
}
