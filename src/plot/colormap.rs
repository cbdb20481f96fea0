//! Colormaps for scalar fields: perceptually uniform sequential maps for
//! magnitudes and a diverging map for signed errors.
//!
//! Each map is a piecewise-linear interpolation of sRGB control points
//! sampled from the published map: matplotlib's 256-entry viridis and
//! inferno tables at entries 0, 16, ..., 240, 255 (plus entry 200 of
//! inferno, where its blue channel turns sharply), which keeps the error to
//! one or two 8-bit steps; and ColorBrewer's 11-class RdBu, reversed so that
//! negative is blue, for the diverging map.

/// Colour used for NaN values so missing data is never mistaken for a
/// legitimate value at either end of a map.
pub const NAN_COLOR: [u8; 3] = [255, 0, 255];

/// Available colormaps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Colormap {
    /// Dark blue to yellow; the default for non-negative magnitudes.
    #[default]
    Viridis,
    /// Black through red to pale yellow; high contrast for sparse peaks.
    Inferno,
    /// Blue (negative) through white (zero) to red (positive), for signed
    /// quantities such as errors against a reference.
    Diverging,
}

impl Colormap {
    /// Whether zero should sit in the middle of the value range.
    pub fn is_diverging(self) -> bool {
        matches!(self, Colormap::Diverging)
    }

    fn control_points(self) -> &'static [(f64, [f64; 3])] {
        match self {
            Colormap::Viridis => &VIRIDIS,
            Colormap::Inferno => &INFERNO,
            Colormap::Diverging => &DIVERGING,
        }
    }
}

/// sRGB colour of `cm` at `t`, with `t` clamped to [0, 1] and NaN mapped to
/// [`NAN_COLOR`].
pub fn colormap(cm: Colormap, t: f64) -> [u8; 3] {
    if t.is_nan() {
        return NAN_COLOR;
    }
    let t = t.clamp(0.0, 1.0);
    let points = cm.control_points();
    // Index of the first control point at or beyond t (at least 1).
    let upper = points.iter().position(|&(pt, _)| pt >= t).unwrap_or(points.len() - 1).max(1);
    let (t0, c0) = points[upper - 1];
    let (t1, c1) = points[upper];
    let f = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
    let channel = |i: usize| ((c0[i] + (c1[i] - c0[i]) * f) * 255.0).round().clamp(0.0, 255.0) as u8;
    [channel(0), channel(1), channel(2)]
}

/// Position of entry `i` of a 256-entry table.
const fn at(i: u32) -> f64 {
    i as f64 / 255.0
}

#[rustfmt::skip]
const VIRIDIS: [(f64, [f64; 3]); 17] = [
    (at(0),   [0.267004, 0.004874, 0.329415]),
    (at(16),  [0.282327, 0.094955, 0.417331]),
    (at(32),  [0.278826, 0.175490, 0.483397]),
    (at(48),  [0.258965, 0.251537, 0.524736]),
    (at(64),  [0.229739, 0.322361, 0.545706]),
    (at(80),  [0.199430, 0.387607, 0.554642]),
    (at(96),  [0.172719, 0.448791, 0.557885]),
    (at(112), [0.149039, 0.508051, 0.557250]),
    (at(128), [0.127568, 0.566949, 0.550556]),
    (at(144), [0.120638, 0.625828, 0.533488]),
    (at(160), [0.157851, 0.683765, 0.501686]),
    (at(176), [0.246070, 0.738910, 0.452024]),
    (at(192), [0.369214, 0.788888, 0.382914]),
    (at(208), [0.515992, 0.831158, 0.294279]),
    (at(224), [0.678489, 0.863742, 0.189503]),
    (at(240), [0.845561, 0.887322, 0.099702]),
    (at(255), [0.993248, 0.906157, 0.143936]),
];

#[rustfmt::skip]
const INFERNO: [(f64, [f64; 3]); 18] = [
    (at(0),   [0.001462, 0.000466, 0.013866]),
    (at(16),  [0.042253, 0.028139, 0.141141]),
    (at(32),  [0.129285, 0.047293, 0.290788]),
    (at(48),  [0.238273, 0.036621, 0.396353]),
    (at(64),  [0.341500, 0.062325, 0.429425]),
    (at(80),  [0.441207, 0.099338, 0.431594]),
    (at(96),  [0.540920, 0.134729, 0.415123]),
    (at(112), [0.640135, 0.171438, 0.381065]),
    (at(128), [0.735683, 0.215906, 0.330245]),
    (at(144), [0.822386, 0.275197, 0.266085]),
    (at(160), [0.894305, 0.353399, 0.193584]),
    (at(176), [0.946965, 0.449191, 0.115272]),
    (at(192), [0.978422, 0.557937, 0.034931]),
    (at(200), [0.985952, 0.615750, 0.025592]),
    (at(208), [0.987874, 0.675267, 0.065257]),
    (at(224), [0.974638, 0.797692, 0.206332]),
    (at(240), [0.947594, 0.917399, 0.410665]),
    (at(255), [0.988362, 0.998364, 0.644924]),
];

/// Byte triple to the unit-range form used by the tables.
const fn rgb(r: u8, g: u8, b: u8) -> [f64; 3] {
    [r as f64 / 255.0, g as f64 / 255.0, b as f64 / 255.0]
}

#[rustfmt::skip]
const DIVERGING: [(f64, [f64; 3]); 11] = [
    (0.0, rgb(5, 48, 97)),
    (0.1, rgb(33, 102, 172)),
    (0.2, rgb(67, 147, 195)),
    (0.3, rgb(146, 197, 222)),
    (0.4, rgb(209, 229, 240)),
    (0.5, rgb(247, 247, 247)),
    (0.6, rgb(253, 219, 199)),
    (0.7, rgb(244, 165, 130)),
    (0.8, rgb(214, 96, 77)),
    (0.9, rgb(178, 24, 43)),
    (1.0, rgb(103, 0, 31)),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn near(a: [u8; 3], b: [u8; 3], tol: i32) -> bool {
        a.iter().zip(b).all(|(&x, y)| (i32::from(x) - i32::from(y)).abs() <= tol)
    }

    fn luminance(c: [u8; 3]) -> f64 {
        0.2126 * f64::from(c[0]) + 0.7152 * f64::from(c[1]) + 0.0722 * f64::from(c[2])
    }

    #[test]
    fn endpoints_match_published_maps() {
        assert_eq!(colormap(Colormap::Viridis, 0.0), [68, 1, 84]);
        assert_eq!(colormap(Colormap::Viridis, 1.0), [253, 231, 37]);
        assert_eq!(colormap(Colormap::Inferno, 0.0), [0, 0, 4]);
        assert_eq!(colormap(Colormap::Inferno, 1.0), [252, 255, 164]);
        assert_eq!(colormap(Colormap::Diverging, 0.0), [5, 48, 97]);
        assert_eq!(colormap(Colormap::Diverging, 0.5), [247, 247, 247]);
        assert_eq!(colormap(Colormap::Diverging, 1.0), [103, 0, 31]);
    }

    #[test]
    fn interpolation_tracks_full_tables() {
        // Entries of the 256-entry matplotlib tables that are not control points.
        assert!(near(colormap(Colormap::Viridis, at(200)), [112, 207, 87], 2));
        assert!(near(colormap(Colormap::Viridis, at(40)), [69, 55, 129], 2));
        assert!(near(colormap(Colormap::Inferno, at(196)), [251, 150, 6], 2));
        assert!(near(colormap(Colormap::Inferno, at(88)), [125, 30, 109], 2));
    }

    #[test]
    fn clamps_and_flags_nan() {
        for cm in [Colormap::Viridis, Colormap::Inferno, Colormap::Diverging] {
            assert_eq!(colormap(cm, -3.0), colormap(cm, 0.0));
            assert_eq!(colormap(cm, 7.0), colormap(cm, 1.0));
            assert_eq!(colormap(cm, f64::INFINITY), colormap(cm, 1.0));
            assert_eq!(colormap(cm, f64::NAN), NAN_COLOR);
        }
    }

    #[test]
    fn sequential_maps_brighten_monotonically() {
        for cm in [Colormap::Viridis, Colormap::Inferno] {
            let mut last = -1.0;
            for i in 0..=100 {
                let l = luminance(colormap(cm, f64::from(i) / 100.0));
                assert!(l >= last - 0.5, "{cm:?} darkens at {i}");
                last = l;
            }
        }
    }

    #[test]
    fn diverging_is_blue_below_and_red_above_zero() {
        let [r, _, b] = colormap(Colormap::Diverging, 0.25);
        assert!(b > r);
        let [r, _, b] = colormap(Colormap::Diverging, 0.75);
        assert!(r > b);
        assert!(Colormap::Diverging.is_diverging() && !Colormap::Viridis.is_diverging());
    }
}
