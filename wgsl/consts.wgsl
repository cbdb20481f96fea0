// Numbers every module shares (one PI for the whole shader tree).

const PI: f32 = 3.141592653589793;
const INV_TWO_PI: f32 = 0.15915494309189535;

// Polygons up to REFINED_FULL_SOLID_ANGLE (sr) take the chain's refined receiver
// (interreflection.wgsl), from REFINED_MAX_SOLID_ANGLE on the paper's (polygon_light.wgsl),
// blended between: over a large polygon (beside the receiver) what the refined form takes as
// constant is not, and the paper's does better (src/render/mirror/chain.rs
// `REFINED_SOLID_ANGLES`). Here because the cut's BRDF bound (cull.wgsl) depends on the first.
const REFINED_FULL_SOLID_ANGLE: f32 = 0.2;
const REFINED_MAX_SOLID_ANGLE: f32 = 0.4;
