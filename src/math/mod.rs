//! The mathematics of sgltc, in f64, with no GPU dependency (the crate builds this with no
//! features at all).
//!
//! Everything the WGSL shaders compute has its mirror here, formula for formula, so the
//! two can be tested against each other (`tests/gpu_integrators.rs`, `tests/ggx_ltc.rs`,
//! `tests/render_chain.rs`). The pieces, each beside the WGSL module of the same name:
//!
//! - [`sg`]: spherical Gaussians (evaluation, product, sphere integral, NDF warp);
//! - [`asg`]: anisotropic spherical Gaussians, their total and their integral over a
//!   polygon to rounding (a boundary form), and the fitted integrators;
//! - [`asg_method`]: the ASG integrators by name (`exact`, `ltc`, `best`);
//! - [`asg_table`]: the fitted ASG→LTC table (paper form and `best`) and its lookup;
//! - [`frame`]: the orthonormal frame whose z axis is a lobe axis;
//! - [`polygon`]: input validation, orientation and horizon clipping of polygons;
//! - [`ltc`]: the clamped-cosine integral of a polygon under `M = diag(a, a, 1)`, with
//!   its Taylor expansion in the LTC parameter (the basis of the `best` method);
//! - [`exact`]: the SG integral over a spherical polygon to rounding (edge integrals);
//! - [`broad`]: solid angle and first moment of a polygon (broad-lobe terms);
//! - [`sg_table`]: the fitted SG→LTC table and its interpolated lookup;
//! - [`method`]: the integrators users call (`exact`, `ltc`, `best`, ...);
//! - [`brdf`]: Lambert + GGX with Smith masking and Schlick's Fresnel (the F90 rule);
//! - [`ggx_table`] and [`ggx_ltc`]: the fitted GGX LTC table, and a glossy receiver's
//!   integral over a uniform polygonal light through it;
//! - [`jet`]: truncated Taylor series arithmetic, for the LTC expansion.

pub mod asg;
pub mod asg_method;
pub mod asg_table;
pub mod brdf;
pub mod broad;
pub mod exact;
pub mod frame;
pub mod ggx_ltc;
pub mod ggx_table;
pub mod jet;
pub mod ltc;
pub mod method;
pub mod polygon;
pub mod sg;
pub mod sg_table;
