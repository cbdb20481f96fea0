//! Side-by-side composition of finished figures, e.g. reference, result and
//! error heatmaps in one PNG for quick visual comparison.

use image::{imageops, Rgb, RgbImage};

use super::font::{draw_text, text_height, text_width};
use super::style::{INK, WHITE};

/// Places `images` left to right, top-aligned, `gap` pixels apart and
/// around the edges, each with its caption centred underneath. Columns
/// widen to fit long captions.
pub fn side_by_side(images: &[(&str, &RgbImage)], gap: u32) -> RgbImage {
    let tallest = images.iter().map(|(_, img)| img.height()).max().unwrap_or(0);
    let scale = if tallest >= 160 { 2 } else { 1 };
    let gap = i64::from(gap);
    let any_caption = images.iter().any(|(c, _)| !c.is_empty());
    let caption_h = if any_caption { i64::from(text_height(scale)) + gap.max(4) } else { 0 };
    let columns: Vec<i64> =
        images.iter().map(|(c, img)| i64::from(img.width()).max(i64::from(text_width(c, scale)))).collect();
    let width = gap + columns.iter().map(|w| w + gap).sum::<i64>();
    let height = gap + i64::from(tallest) + caption_h + gap;
    let mut out = RgbImage::from_pixel(clamp_dim(width), clamp_dim(height), Rgb(WHITE));
    let mut x = gap;
    for ((caption, img), col_w) in images.iter().zip(&columns) {
        imageops::replace(&mut out, *img, x + (col_w - i64::from(img.width())) / 2, gap);
        let cw = i64::from(text_width(caption, scale));
        let cy = gap + i64::from(tallest) + gap.max(4);
        draw_text(&mut out, x + (col_w - cw) / 2, cy, caption, scale, INK);
        x += col_w + gap;
    }
    out
}

fn clamp_dim(v: i64) -> u32 {
    u32::try_from(v.max(1)).unwrap_or(u32::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lays_out_images_with_gaps_and_captions() {
        let a = RgbImage::from_pixel(30, 20, Rgb([255, 0, 0]));
        let b = RgbImage::from_pixel(10, 40, Rgb([0, 0, 255]));
        let out = side_by_side(&[("a", &a), ("a very long caption", &b)], 5);
        let caption_w = i64::from(text_width("a very long caption", 1));
        assert_eq!(i64::from(out.width()), 5 + 30 + 5 + caption_w + 5);
        assert!(out.height() > 5 + 40 + 5);
        assert_eq!(out.get_pixel(5, 5).0, [255, 0, 0]);
        assert_eq!(out.get_pixel(4, 5).0, WHITE);
        assert!(out.pixels().any(|p| p.0 == INK));
    }

    #[test]
    fn empty_input_gives_small_blank_image() {
        let out = side_by_side(&[], 0);
        assert_eq!(out.dimensions(), (1, 1));
    }
}
