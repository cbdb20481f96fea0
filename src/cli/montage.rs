//! `sgltc montage`: finished PNGs side by side with captions, for the figures in `docs/`
//! (`scripts/docs_figures.sh` makes them all).

use super::Failure;
use sgltc::plot::{side_by_side, write_png_atomic};
use std::path::Path;

/// `images` are `FILE.png` or `FILE.png=caption`.
pub fn run(images: &[String], out: &Path) -> Result<(), Failure> {
    if images.is_empty() {
        return Err(Failure::Input("montage needs at least one image".into()));
    }
    super::render::check_extension(out, "png", "--out")?;
    let mut loaded = Vec::new();
    for arg in images {
        let (file, caption) = arg.split_once('=').unwrap_or((arg, ""));
        let img = image::open(file).map_err(|e| Failure::Input(format!("cannot read {file}: {e}")))?.to_rgb8();
        loaded.push((caption.to_string(), img));
    }
    let refs: Vec<(&str, &image::RgbImage)> = loaded.iter().map(|(c, i)| (c.as_str(), i)).collect();
    write_png_atomic(out, &side_by_side(&refs, 12)).map_err(Failure::from)
}
