// Bind group 0, "tables": the fitted tables, read by every shader that integrates. The same
// three uniforms serve the renderer and the batch integrators. Laid out by src/gpu/sg_table.rs,
// src/gpu/ggx_table.rs and src/gpu/asg_table.rs, whose `MAX_ENTRIES` and `MAX_CELLS` equal the
// sizes below.

// The SG -> LTC table (assets/sg_table.json), three vec4 rows per λ entry i:
//   rows[3i]     = (a √λ, u0 / λ, solid_w, moment_w)
//   rows[3i + 1] = (w0, w1, w2, w3)
//   rows[3i + 2] = (w4, 0, 0, 0)
// header = (log2_lambda_min, samples_per_octave, entry count, 0).
const SG_TABLE_MAX_ENTRIES: u32 = 192u;

struct SgTable {
    header: vec4f,
    rows: array<vec4f, 3u * SG_TABLE_MAX_ENTRIES>,
}

// The GGX LTC table (assets/ggx_table.json): header = (√α_min, alpha_count, view_count, 0);
// cell k = i · view_count + j (row i of √α, column j of v = √(1 − cos θ_o)) has two rows:
//   rows[2k]     = (m00, m02, m20, m22) of M⁻¹ (m11 = 1), in the frame where o is in the xz-plane
//   rows[2k + 1] = (n1 / u, n2 / u, n1, n2)
// and per row i the cosine-weighted means over the hemisphere of the interpolated albedo's
// two parts (the coupled diffuse term, brdf.wgsl): albedo_means[i] = (mean of n1 − n2,
// mean of n2, 0, 0).
const GGX_TABLE_MAX_CELLS: u32 = 1024u;
const GGX_TABLE_MAX_ROWS: u32 = 64u;

struct GgxTable {
    header: vec4f,
    rows: array<vec4f, 2u * GGX_TABLE_MAX_CELLS>,
    albedo_means: array<vec4f, GGX_TABLE_MAX_ROWS>,
}

// The ASG -> LTC table (assets/asg_table.json): header = (log2_lambda_min, lambda_per_octave,
// lambda_count, ratio_count), header2 = (log2_ratio_min, 0, 0, 0); cell k = i · ratio_count + j
// (row i of λ, column j of μ/λ) has three rows:
//   rows[3k]     = (a_x √λ, a_y √μ, ux0 / λ, uy0 / μ)
//   rows[3k + 1] = (w0, w1, w2, w3)
//   rows[3k + 2] = (w4, cosine_w, 0, 0)
const ASG_TABLE_MAX_CELLS: u32 = 320u;

struct AsgTable {
    header: vec4f,
    header2: vec4f,
    rows: array<vec4f, 3u * ASG_TABLE_MAX_CELLS>,
}

@group(0) @binding(0) var<uniform> sg_table: SgTable;
@group(0) @binding(1) var<uniform> ggx_table: GgxTable;
@group(0) @binding(2) var<uniform> asg_table: AsgTable;
