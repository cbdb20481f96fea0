//! Axis ranges and "nice" tick positions.
//!
//! Tick values are chosen so that labels are round numbers: multiples of
//! 1, 2 or 5 times a power of ten on linear axes, and decades (optionally
//! with 2 and 5 in between) on log axes.

/// Largest number of ticks ever generated; protects against pathological
/// ranges where float precision makes the step meaningless.
const MAX_TICKS: usize = 200;

/// A data range plus its scale, mapping data values to [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Axis {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
}

impl Axis {
    /// Position of `v` along the axis (0 at `lo`, 1 at `hi`), or `None` when
    /// the value cannot be shown (non-finite, or non-positive on a log axis).
    pub fn unit(&self, v: f64) -> Option<f64> {
        let (v, lo, hi) = if self.log {
            if v <= 0.0 {
                return None;
            }
            (v.log10(), self.lo.log10(), self.hi.log10())
        } else {
            (v, self.lo, self.hi)
        };
        let u = (v - lo) / (hi - lo);
        u.is_finite().then_some(u)
    }

    /// Major ticks for roughly `target` labels.
    pub fn ticks(&self, target: usize) -> Vec<f64> {
        if self.log {
            log_ticks(self.lo, self.hi, target)
        } else {
            linear_ticks(self.lo, self.hi, target)
        }
    }

    /// Unlabelled minor ticks (2..9 within each decade) for log axes whose
    /// major ticks are consecutive decades; empty otherwise.
    pub fn minor_ticks(&self, major: &[f64]) -> Vec<f64> {
        if !self.log || major.len() < 2 {
            return Vec::new();
        }
        let ratio = major[1] / major[0];
        if (ratio - 10.0).abs() > 1e-6 {
            return Vec::new();
        }
        let first = self.lo.log10().floor() as i32;
        let last = self.hi.log10().ceil() as i32;
        (first..=last)
            .flat_map(|e| (2..10).map(move |m| f64::from(m) * 10f64.powi(e)))
            .filter(|&v| v >= self.lo && v <= self.hi)
            .collect()
    }
}

/// Smallest step from the 1-2-5 sequence that is at least `raw`.
pub fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let magnitude = 10f64.powf(raw.log10().floor());
    let norm = raw / magnitude;
    let factor = if norm <= 1.0 + 1e-9 {
        1.0
    } else if norm <= 2.0 + 1e-9 {
        2.0
    } else if norm <= 5.0 + 1e-9 {
        5.0
    } else {
        10.0
    };
    factor * magnitude
}

/// Tick values on a linear axis: all multiples of a 1-2-5 step inside
/// [lo, hi], with the step chosen to give at most about `target` ticks.
/// Returns an empty list for an empty or non-finite range.
pub fn linear_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi < lo {
        return Vec::new();
    }
    if hi == lo {
        return vec![lo];
    }
    let step = nice_step((hi - lo) / target.max(1) as f64);
    let first = (lo / step - 1e-9).ceil();
    let last = (hi / step + 1e-9).floor();
    // Beyond 2^53 consecutive multiples are no longer distinct floats.
    if !(first.abs() < 9e15 && last.abs() < 9e15) || last - first > MAX_TICKS as f64 {
        return Vec::new();
    }
    let (first, last) = (first as i64, last as i64);
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            // Exact zero instead of e.g. 5.5e-17 from accumulated rounding.
            if v.abs() < step * 1e-9 {
                0.0
            } else {
                v
            }
        })
        .collect()
}

/// Tick values on a log axis over [lo, hi] (both > 0), aiming for at most
/// about `target` labels.
///
/// Wide ranges get decades (every n-th decade if needed); ranges of up to
/// three decades get 1, 2, 5 multiples when they fit; ranges too narrow for
/// either fall back to linear ticks, which still read correctly on a log axis.
pub fn log_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi >= lo) {
        return Vec::new();
    }
    let target = target.max(1);
    let (d0, d1) = (lo.log10(), hi.log10());
    let first = (d0 - 1e-9).ceil() as i64;
    let last = (d1 + 1e-9).floor() as i64;
    let decades = (last - first + 1).max(0) as usize;

    let in_range = |v: f64| v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9);
    let one_two_five: Vec<f64> = ((d0.floor() as i64)..=(d1.ceil() as i64))
        .flat_map(|e| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(e as i32)))
        .filter(|&v| in_range(v))
        .collect();

    if decades <= 3 && one_two_five.len() >= 2 && one_two_five.len() <= target {
        return one_two_five;
    }
    if decades >= 2 {
        let stride = decades.div_ceil(target).max(1) as i64;
        // Prefer decades aligned to the stride (1e-4, 1e-2, 1e0, ...).
        let aligned_start = first.div_euclid(stride) * stride;
        let aligned_start = if aligned_start < first { aligned_start + stride } else { aligned_start };
        let mut ticks: Vec<f64> =
            (aligned_start..=last).step_by(stride as usize).map(|e| 10f64.powi(e as i32)).collect();
        if ticks.len() < 2 {
            ticks = (first..=last).step_by(stride as usize).map(|e| 10f64.powi(e as i32)).collect();
        }
        return ticks;
    }
    if one_two_five.len() >= 2 {
        return one_two_five;
    }
    linear_ticks(lo, hi, target)
}

/// Range covering `values` with a 5% margin on each side (in log space for
/// log axes). Non-finite values, and non-positive ones on log axes, are
/// ignored; with no usable values a unit range is returned.
pub(crate) fn auto_range(values: impl IntoIterator<Item = f64>, log: bool) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for v in values {
        let v = if log {
            if v > 0.0 {
                v.log10()
            } else {
                continue;
            }
        } else {
            v
        };
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    let (lo, hi) = if lo > hi {
        (0.0, 1.0)
    } else if lo == hi {
        let pad = if log || lo == 0.0 { 0.5 } else { lo.abs() * 0.1 };
        (lo - pad, hi + pad)
    } else {
        let margin = (hi - lo) * 0.05;
        (lo - margin, hi + margin)
    };
    if log {
        (10f64.powf(lo), 10f64.powf(hi))
    } else {
        (lo, hi)
    }
}

/// Whether an explicit range is usable for the given scale.
pub(crate) fn valid_range(lo: f64, hi: f64, log: bool) -> bool {
    lo.is_finite() && hi.is_finite() && lo < hi && (!log || lo > 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-9 * x.abs().max(y.abs()).max(1e-300))
    }

    #[test]
    fn nice_steps_follow_one_two_five() {
        assert_eq!(nice_step(0.9), 1.0);
        assert_eq!(nice_step(1.0), 1.0);
        assert_eq!(nice_step(1.3), 2.0);
        assert_eq!(nice_step(3.0), 5.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert!((nice_step(0.023) - 0.05).abs() < 1e-15);
        assert_eq!(nice_step(f64::NAN), 1.0);
    }

    #[test]
    fn linear_ticks_for_several_ranges() {
        assert!(close(&linear_ticks(0.0, 1.0, 5), &[0.0, 0.2, 0.4, 0.6, 0.8, 1.0]));
        assert!(close(&linear_ticks(-0.07, 1.07, 5), &[0.0, 0.5, 1.0]));
        assert!(close(&linear_ticks(-3.0, 3.0, 6), &[-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0]));
        assert!(close(&linear_ticks(0.0012, 0.0047, 4), &[0.002, 0.003, 0.004]));
        assert!(close(&linear_ticks(95.0, 1020.0, 5), &[200.0, 400.0, 600.0, 800.0, 1000.0]));
        let t = linear_ticks(-0.3, 0.3, 6);
        assert!(t.contains(&0.0), "zero must be exact: {t:?}");
    }

    #[test]
    fn linear_ticks_degenerate_inputs() {
        assert!(linear_ticks(1.0, 0.0, 5).is_empty());
        assert!(linear_ticks(f64::NAN, 1.0, 5).is_empty());
        assert_eq!(linear_ticks(2.0, 2.0, 5), vec![2.0]);
        assert!(linear_ticks(1e16, 1e16 + 4.0, 5).len() <= MAX_TICKS + 1);
        assert!(linear_ticks(0.0, 1.0, 0).len() <= 2);
    }

    #[test]
    fn log_ticks_use_decades() {
        assert!(close(&log_ticks(0.9, 1.1e4, 8), &[1.0, 10.0, 100.0, 1e3, 1e4]));
        assert!(close(&log_ticks(1e-6, 1e6, 5), &[1e-6, 1e-3, 1.0, 1e3, 1e6]));
        assert!(close(&log_ticks(1e-6, 1e6, 4), &[1e-4, 1.0, 1e4]));
        // Narrow log ranges get intermediate 2 and 5 ticks.
        assert!(close(&log_ticks(0.8, 12.0, 8), &[1.0, 2.0, 5.0, 10.0]));
        // Too narrow even for 1-2-5: linear fallback still yields ticks.
        let t = log_ticks(3.0, 4.5, 5);
        assert!(t.len() >= 2 && t.iter().all(|&v| (3.0..=4.5).contains(&v)), "{t:?}");
        assert!(log_ticks(-1.0, 10.0, 5).is_empty());
    }

    #[test]
    fn minor_ticks_only_between_consecutive_decades() {
        let axis = Axis { lo: 1.0, hi: 100.0, log: true };
        let major = axis.ticks(5);
        let minor = axis.minor_ticks(&major);
        assert_eq!(minor.len(), 16);
        let wide = Axis { lo: 1e-9, hi: 1e9, log: true };
        assert!(wide.minor_ticks(&wide.ticks(4)).is_empty());
    }

    #[test]
    fn auto_range_adds_margin_and_skips_bad_values() {
        let (lo, hi) = auto_range([0.0, 10.0, f64::NAN, f64::INFINITY], false);
        assert!((lo + 0.5).abs() < 1e-12 && (hi - 10.5).abs() < 1e-12);
        assert_eq!(auto_range([], false), (0.0, 1.0));
        let (lo, hi) = auto_range([5.0, 5.0], false);
        assert!(lo < 5.0 && hi > 5.0);
        let (lo, hi) = auto_range([-1.0, 0.0, 1.0, 100.0], true);
        assert!(lo < 1.0 && lo > 0.5 && hi > 100.0 && hi < 200.0);
    }

    #[test]
    fn axis_unit_mapping() {
        let lin = Axis { lo: 0.0, hi: 4.0, log: false };
        assert_eq!(lin.unit(1.0), Some(0.25));
        assert_eq!(lin.unit(f64::NAN), None);
        let log = Axis { lo: 1.0, hi: 100.0, log: true };
        assert_eq!(log.unit(10.0), Some(0.5));
        assert_eq!(log.unit(0.0), None);
        assert_eq!(log.unit(-5.0), None);
    }
}
