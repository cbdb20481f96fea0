//! Packs the SG→LTC table ([`crate::math::sg_table`]) into the uniform `sg_table` of
//! `wgsl/bindings/tables.wgsl`, which `wgsl/sg_table.wgsl` looks up.

use super::GpuError;
use crate::math::sg_table::SgTable;

/// Entries the uniform can hold (`SG_TABLE_MAX_ENTRIES` in `wgsl/bindings/tables.wgsl`).
pub const MAX_ENTRIES: usize = 192;

/// `header` then three `vec4` rows per entry, padded to the WGSL array's fixed length.
pub fn pack(table: &SgTable) -> Result<Vec<[f32; 4]>, GpuError> {
    let n = table.entries.len();
    if n > MAX_ENTRIES {
        return Err(GpuError::Unsupported(format!("SG→LTC table has {n} entries; the GPU layout holds {MAX_ENTRIES}")));
    }
    let mut rows = vec![[0.0f32; 4]; 1 + 3 * MAX_ENTRIES];
    rows[0] = [table.log2_lambda_min as f32, table.samples_per_octave as f32, n as f32, 0.0];
    for (i, e) in table.entries.iter().enumerate() {
        let base = 1 + 3 * i;
        rows[base] = [
            (e.paper_a * e.lambda.sqrt()) as f32,
            (e.taylor_u0 / e.lambda) as f32,
            e.solid_w as f32,
            e.moment_w as f32,
        ];
        rows[base + 1] = [e.taylor_w[0] as f32, e.taylor_w[1] as f32, e.taylor_w[2] as f32, e.taylor_w[3] as f32];
        rows[base + 2] = [e.taylor_w[4] as f32, 0.0, 0.0, 0.0];
    }
    Ok(rows)
}
