//! Packs the GGX LTC table ([`crate::math::ggx_table`]) into the uniform `ggx_table` of
//! `wgsl/bindings/tables.wgsl`, which `wgsl/ggx_table.wgsl` looks up: a header
//! `(√α_min, alpha_count, view_count, 0)`, then two `vec4` rows per cell
//! `k = i · view_count + j`: `(m00, m02, m20, m22)` of `M⁻¹` and `(n1 / u, n2 / u, n1, n2)`,
//! padded to the WGSL array's fixed length, then per row `i` the albedo's means
//! `(Ā, B̄, 0, 0)` ([`GgxTable::row_albedo_average`], for the coupled diffuse term), padded
//! likewise (33 KiB in all, within WebGPU's 64 KiB uniform binding).

use super::GpuError;
use crate::math::ggx_table::GgxTable;

/// Cells the uniform can hold (`GGX_TABLE_MAX_CELLS` in `wgsl/bindings/tables.wgsl`).
pub const MAX_CELLS: usize = 1024;
/// Rows in α the uniform can hold (`GGX_TABLE_MAX_ROWS`).
pub const MAX_ROWS: usize = 64;

/// The rows of the uniform.
pub fn pack(table: &GgxTable) -> Result<Vec<[f32; 4]>, GpuError> {
    let n = table.cells.len();
    if n > MAX_CELLS {
        return Err(GpuError::Unsupported(format!("GGX LTC table has {n} cells; the GPU layout holds {MAX_CELLS}")));
    }
    if table.alpha_count > MAX_ROWS {
        let rows = table.alpha_count;
        return Err(GpuError::Unsupported(format!(
            "GGX LTC table has {rows} rows in α; the GPU layout holds {MAX_ROWS}"
        )));
    }
    let mut rows = vec![[0.0f32; 4]; 1 + 2 * MAX_CELLS + MAX_ROWS];
    rows[0] = [table.sqrt_alpha_min() as f32, table.alpha_count as f32, table.view_count as f32, 0.0];
    for (k, c) in table.cells.iter().enumerate() {
        rows[1 + 2 * k] = c.minv.map(|m| m as f32);
        rows[2 + 2 * k] = [(c.n1 / c.upper) as f32, (c.n2 / c.upper) as f32, c.n1 as f32, c.n2 as f32];
    }
    for i in 0..table.alpha_count {
        let [a, b] = table.row_albedo_average(i);
        rows[1 + 2 * MAX_CELLS + i] = [a as f32, b as f32, 0.0, 0.0];
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packs_the_embedded_table() {
        let t = GgxTable::embedded().unwrap();
        let rows = pack(&t).unwrap();
        assert_eq!(rows.len(), 1 + 2 * MAX_CELLS + MAX_ROWS);
        assert_eq!(rows[0][1] as usize * rows[0][2] as usize, t.cells.len());
        let k = 5 * t.view_count + 7;
        assert_eq!(rows[1 + 2 * k][3], t.cells[k].minv[3] as f32);
    }
}
