//! Wall time in seconds on both platforms: `std::time::Instant` panics in the browser, where
//! `performance.now()` is the clock.

/// Seconds since the first call, from a monotonic `std::time::Instant`.
#[cfg(not(target_arch = "wasm32"))]
pub fn now() -> f64 {
    use std::sync::OnceLock;
    static START: OnceLock<std::time::Instant> = OnceLock::new();
    START.get_or_init(std::time::Instant::now).elapsed().as_secs_f64()
}

/// Seconds since the page started loading, from `performance.now()`; 0 without a window.
#[cfg(target_arch = "wasm32")]
pub fn now() -> f64 {
    web_sys::window().and_then(|w| w.performance()).map(|p| p.now() / 1000.0).unwrap_or(0.0)
}
