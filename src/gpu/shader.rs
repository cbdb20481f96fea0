//! WGSL modules, composed at load time.
//!
//! Each file in `wgsl/` is a small module; an entry shader lists what it needs with
//! `// #import name` lines, and [`compose`] prepends those modules (depth first, each once).
//! WGSL's module-scope declarations are order-independent, so a module may use constants
//! that its importer declares (`MAX_POLY_VERTS`, the table's binding).

use std::fmt;

/// Every WGSL module, by name. Sources are embedded so that the browser build needs no files.
pub const MODULES: &[(&str, &str)] = &[
    ("frame", include_str!("../../wgsl/frame.wgsl")),
    ("polygon", include_str!("../../wgsl/polygon.wgsl")),
    ("ltc", include_str!("../../wgsl/ltc.wgsl")),
    ("broad", include_str!("../../wgsl/broad.wgsl")),
    ("sg_table", include_str!("../../wgsl/sg_table.wgsl")),
    ("exact", include_str!("../../wgsl/exact.wgsl")),
    ("sg_integrals", include_str!("../../wgsl/sg_integrals.wgsl")),
    ("batch", include_str!("../../wgsl/batch.wgsl")),
    ("brdf", include_str!("../../wgsl/brdf.wgsl")),
    ("sg", include_str!("../../wgsl/sg.wgsl")),
    ("scene_types", include_str!("../../wgsl/scene_types.wgsl")),
    ("shadow", include_str!("../../wgsl/shadow.wgsl")),
    ("direct", include_str!("../../wgsl/direct.wgsl")),
    ("interreflection", include_str!("../../wgsl/interreflection.wgsl")),
    ("reference", include_str!("../../wgsl/reference.wgsl")),
    ("gbuffer", include_str!("../../wgsl/gbuffer.wgsl")),
    ("shadow_depth", include_str!("../../wgsl/shadow_depth.wgsl")),
    ("radiance", include_str!("../../wgsl/radiance.wgsl")),
    ("shade", include_str!("../../wgsl/shade.wgsl")),
    ("reference_accumulate", include_str!("../../wgsl/reference_accumulate.wgsl")),
    ("tonemap", include_str!("../../wgsl/tonemap.wgsl")),
    ("ggx_ltc", include_str!("../../wgsl/ggx_ltc.wgsl")),
    ("ggx_batch", include_str!("../../wgsl/ggx_batch.wgsl")),
    ("cull", include_str!("../../wgsl/cull.wgsl")),
    ("fullscreen", include_str!("../../wgsl/fullscreen.wgsl")),
    ("error_view", include_str!("../../wgsl/error_view.wgsl")),
];

/// The modules that are entry shaders (they declare what the library modules expect).
pub const ENTRY_POINTS: &[&str] = &[
    "batch",
    "gbuffer",
    "shadow_depth",
    "radiance",
    "shade",
    "reference_accumulate",
    "tonemap",
    "cull",
    "ggx_batch",
    "error_view",
];

#[derive(Debug, PartialEq)]
pub struct ShaderError(pub String);

impl fmt::Display for ShaderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "WGSL composition: {}", self.0)
    }
}

impl std::error::Error for ShaderError {}

fn source(name: &str) -> Result<&'static str, ShaderError> {
    MODULES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, s)| *s)
        .ok_or_else(|| ShaderError(format!("no WGSL module named {name:?}")))
}

fn imports(src: &str) -> impl Iterator<Item = &str> {
    src.lines().filter_map(|l| l.trim().strip_prefix("// #import ").map(str::trim))
}

/// The full WGSL source of entry module `entry`.
pub fn compose(entry: &str) -> Result<String, ShaderError> {
    compose_with(entry, &[])
}

/// [`compose`], with the values of some of the entry module's `const` declarations
/// replaced: e.g. `("MAX_POLY_VERTS", "3u")` specialises polygon code for triangles.
pub fn compose_with(entry: &str, constants: &[(&str, &str)]) -> Result<String, ShaderError> {
    let entry = MODULES
        .iter()
        .find(|(n, _)| *n == entry)
        .map(|(n, _)| *n)
        .ok_or_else(|| ShaderError(format!("no WGSL module named {entry:?}")))?;
    let mut order = Vec::new();
    visit(entry, &mut order, &mut Vec::new())?;
    let mut out = String::new();
    for name in order {
        out.push_str(&format!("// ---- module {name} ----\n"));
        if name == entry {
            out.push_str(&override_constants(source(name)?, constants)?);
        } else {
            out.push_str(source(name)?);
        }
        out.push('\n');
    }
    Ok(out)
}

fn override_constants(src: &str, constants: &[(&str, &str)]) -> Result<String, ShaderError> {
    let mut lines: Vec<String> = src.lines().map(str::to_string).collect();
    for (name, value) in constants {
        let prefix = format!("const {name}:");
        let line = lines
            .iter_mut()
            .find(|l| l.trim_start().starts_with(&prefix))
            .ok_or_else(|| ShaderError(format!("no const {name} to override")))?;
        let ty = line.split(':').nth(1).and_then(|r| r.split('=').next()).unwrap_or("").trim().to_string();
        *line = format!("const {name}: {ty} = {value};");
    }
    Ok(lines.join("\n"))
}

fn visit(name: &'static str, order: &mut Vec<&'static str>, stack: &mut Vec<&'static str>) -> Result<(), ShaderError> {
    if order.contains(&name) {
        return Ok(());
    }
    if stack.contains(&name) {
        return Err(ShaderError(format!("import cycle through {name:?}")));
    }
    stack.push(name);
    let src = source(name)?;
    for dep in imports(src) {
        let dep = MODULES
            .iter()
            .find(|(n, _)| *n == dep)
            .map(|(n, _)| *n)
            .ok_or_else(|| ShaderError(format!("{name:?} imports unknown module {dep:?}")))?;
        visit(dep, order, stack)?;
    }
    stack.pop();
    order.push(name);
    Ok(())
}

/// Creates a shader module from a composed entry.
pub fn create_module(
    device: &wgpu::Device,
    entry: &str,
    constants: &[(&str, &str)],
) -> Result<wgpu::ShaderModule, ShaderError> {
    let code = compose_with(entry, constants)?;
    Ok(device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(entry),
        source: wgpu::ShaderSource::Wgsl(code.into()),
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batch_imports_every_integrator_once() {
        let code = compose("batch").unwrap();
        for m in ["frame", "polygon", "ltc", "broad", "sg_table", "exact", "sg_integrals"] {
            assert_eq!(code.matches(&format!("// ---- module {m} ----")).count(), 1, "{m}");
        }
        assert!(compose("nope").is_err());
        let tri = compose_with("batch", &[("MAX_POLY_VERTS", "3u")]).unwrap();
        assert!(tri.contains("const MAX_POLY_VERTS: u32 = 3u;"));
        assert!(compose_with("batch", &[("NO_SUCH", "1u")]).is_err());
    }
}
