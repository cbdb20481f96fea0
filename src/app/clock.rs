//! Wall time in seconds on both platforms, from `web_time::Instant` (`std::time::Instant`
//! natively, `performance.now()` in the browser, where the std one panics).

use std::sync::OnceLock;
use web_time::Instant;

/// Seconds since the first call, monotonic.
pub fn now() -> f64 {
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed().as_secs_f64()
}
