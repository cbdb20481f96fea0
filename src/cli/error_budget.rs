//! `sgltc error-budget`: the SG chain's approximations, one at a time, against the
//! reference (`render::error_budget`), as a table on stdout and optionally JSON.

use super::render::{check_extension, check_writable, load_scene, parse_size};
use super::Failure;
use sgltc::gpu::Gpu;
use sgltc::render::error_budget::{self, ErrorBudget};
use sgltc::render::{Renderer, RendererOptions};
use std::path::Path;

pub fn run(scene: Option<&Path>, size: &str, spp: u32, json: Option<&Path>) -> Result<(), Failure> {
    let (w, h) = parse_size(size)?;
    if !(1..=1 << 20).contains(&spp) {
        return Err(Failure::Input(format!("--spp takes 1 to 1048576 samples per pixel, got {spp}")));
    }
    if let Some(p) = json {
        check_extension(p, "json", "--json")?;
        check_writable(p)?;
    }
    let scene = load_scene(scene)?;
    if scene.has_anisotropy() {
        // The reference's per-approximation variants are the isotropic chain's
        // (docs/method.md §5.7): they would measure the wrong approximations.
        return Err(Failure::Input(
            "error-budget measures the isotropic chain's approximations; this scene has anisotropic materials".into(),
        ));
    }
    let gpu = Gpu::new_blocking().map_err(|e| Failure::Runtime(e.to_string()))?;
    eprintln!("sgltc: adapter {}", gpu.describe());
    let mut r = Renderer::new(&gpu.device, &gpu.queue, RendererOptions::new(scene, w, h))
        .map_err(|e| Failure::Input(e.to_string()))?;
    eprintln!("sgltc: {} reflector triangles, {w}x{h}, {spp} samples per pixel per variant", r.reflector_count());
    let bar = sgltc::progress::Progress::new(16, "renders");
    let budget = error_budget::measure(&mut r, spp, |done, total| {
        bar.set(done as u64, total as u64);
        bar.note(&format!("sgltc: render {done} of {total}"));
    })
    .map_err(|e| Failure::Runtime(e.to_string()))?;
    bar.finish();
    print!("{}", table(&budget));
    if let Some(p) = json {
        let text = serde_json::to_string_pretty(&to_json(&budget)).map_err(|e| Failure::Runtime(e.to_string()))?;
        super::write_atomic(p, (text + "\n").as_bytes())?;
        eprintln!("sgltc: wrote {}", p.display());
    }
    Ok(())
}

/// The budget as a Markdown table.
fn table(b: &ErrorBudget) -> String {
    let mut out = format!(
        "relative RMSE of the indirect image, {} spp per variant\n\
         chain (exact mode) vs reference: {:.4}\n\
         reference with every approximation vs the chain: {:.4} (noise only if each is the chain's)\n\
         reference noise: {:.4}\n\
         reference with every approximation vs the true reference, same random numbers: {:.4}\n\n\
         | approximation | alone | chain with it exact |\n|---|---|---|\n",
        b.spp, b.chain, b.all_vs_chain, b.noise, b.all_vs_truth
    );
    for r in &b.rows {
        out += &format!("| {} ({}) | {:.4} | {:.4} |\n", r.what, r.name, r.alone, r.all_but);
    }
    out
}

fn to_json(b: &ErrorBudget) -> serde_json::Value {
    let rows: Vec<serde_json::Value> = b
        .rows
        .iter()
        .map(
            |r| serde_json::json!({"name": r.name, "what": r.what, "alone": r.alone, "chain_with_it_exact": r.all_but}),
        )
        .collect();
    serde_json::json!({
        "spp": b.spp, "chain_vs_reference": b.chain, "all_approximations_vs_chain": b.all_vs_chain,
        "reference_noise": b.noise, "all_approximations_vs_reference": b.all_vs_truth, "approximations": rows,
    })
}
