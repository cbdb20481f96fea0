//! `sgltc debug-pixel`: one pixel's interreflection, from the shader and from the f64 mirror
//! of its chain (`render::mirror`), with every SG integral written out as `integrate` input.

use super::render::{load_scene, parse_size};
use super::Failure;
use sgltc::gpu::Gpu;
use sgltc::math::method::Method;
use sgltc::math::sg_table::SgTable;
use sgltc::render::mirror::chain;
use sgltc::render::{Mode, Output, Renderer, RendererOptions, Settings};
use std::path::Path;

pub fn run(scene: Option<&Path>, size: &str, x: u32, y: u32, cases: Option<&Path>) -> Result<(), Failure> {
    let (w, h) = parse_size(size)?;
    if x >= w || y >= h {
        return Err(Failure::Input(format!("pixel ({x}, {y}) is outside the {w}x{h} image")));
    }
    let scene = load_scene(scene)?;
    let table = SgTable::embedded().map_err(|e| Failure::Runtime(e.to_string()))?;
    let asg_table = sgltc::math::asg_table::AsgTable::embedded().map_err(|e| Failure::Runtime(e.to_string()))?;
    let gpu = Gpu::new_blocking().map_err(|e| Failure::Runtime(e.to_string()))?;
    let mut r = Renderer::new(&gpu.device, &gpu.queue, RendererOptions::new(scene, w, h))
        .map_err(|e| Failure::Input(e.to_string()))?;
    let run = |e: sgltc::render::RenderError| Failure::Runtime(e.to_string());
    let mut shader = Vec::new();
    for mode in [Mode::Ltc, Mode::Taylor, Mode::Exact] {
        r.render_converged(&Settings { mode, output: Output::Indirect, cull: None, ..Default::default() }, 1)
            .map_err(run)?;
        let hdr = r.read_hdr().map_err(run)?;
        shader.push((mode, hdr.rgb[(y * w + x) as usize]));
    }
    let Some(g) = r.read_gbuffer_pixel(x, y).map_err(run)? else {
        println!("pixel ({x}, {y}) shows the background");
        return Ok(());
    };
    let (p, n) = (g.position, g.normal);
    println!("pixel ({x}, {y}): x = {p}, n = {n}");
    for (mode, v) in shader {
        println!("shader {:>6}: {:?}", mode.name(), v);
    }
    let radiance = sgltc::render::mirror::radiance::all(&r.gpu_units_scene());
    let mut terms = Vec::new();
    for method in [Method::Ltc, Method::Taylor, Method::Exact] {
        if let Some((v, t)) = chain::pixel(&r, &radiance, x, y, method, &table, &asg_table).map_err(run)? {
            println!("mirror {:>6}: {:?}", method.name(), v.to_array());
            terms = t;
        }
    }
    if let Some(path) = cases {
        let json: Vec<serde_json::Value> = terms
            .iter()
            .map(|t| {
                let v: Vec<[f64; 3]> = t.case.vertices.iter().map(|v| v.to_array()).collect();
                serde_json::json!({"lambda": t.case.lambda, "axis": t.case.axis.to_array(), "vertices": v, "amplitude": t.amplitude, "weight": (t.weight).to_array()})
            })
            .collect();
        let text = serde_json::to_string_pretty(&json).map_err(|e| Failure::Runtime(e.to_string()))?;
        super::write_atomic(path, text.as_bytes())?;
        println!("wrote {} SG integrals to {}", terms.len(), path.display());
    }
    Ok(())
}
