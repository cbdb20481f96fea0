//! WGSL modules, composed at load time.
//!
//! Each file in `wgsl/` is a small module that names what it needs with `// #import name`
//! lines; [`compose`] prepends those modules (depth first, each once), so an entry shader
//! lists only its direct dependencies. Bindings shared by several passes live in the
//! `bindings/*` modules, one per bind group (see [`super::bind`]).
//!
//! A [`ShaderSpec`] is an entry module plus the values of some of its tree's `const`
//! declarations: `SG_METHOD` picks the chain's integrator, `MAX_POLY_VERTS = 3u` specialises
//! the polygon code for triangles. Every spec the code uses is listed by its owner
//! (`render::passes::SHADERS`, [`super::batch::SHADERS`], the viewer's error view) so that
//! `tests/wgsl_modules.rs` validates each one.

use std::borrow::Cow;
use thiserror::Error;

/// Every WGSL module, by name. Sources are embedded so that the browser build needs no files.
pub const MODULES: &[(&str, &str)] = &[
    ("consts", include_str!("../../wgsl/consts.wgsl")),
    ("frame", include_str!("../../wgsl/frame.wgsl")),
    ("polygon", include_str!("../../wgsl/polygon.wgsl")),
    ("ltc", include_str!("../../wgsl/ltc.wgsl")),
    ("broad", include_str!("../../wgsl/broad.wgsl")),
    ("exact", include_str!("../../wgsl/exact.wgsl")),
    ("bindings/tables", include_str!("../../wgsl/bindings/tables.wgsl")),
    ("sg_table", include_str!("../../wgsl/sg_table.wgsl")),
    ("ggx_table", include_str!("../../wgsl/ggx_table.wgsl")),
    ("sg_integrals", include_str!("../../wgsl/sg_integrals.wgsl")),
    ("asg", include_str!("../../wgsl/asg.wgsl")),
    ("asg_ltc", include_str!("../../wgsl/asg_ltc.wgsl")),
    ("asg_table", include_str!("../../wgsl/asg_table.wgsl")),
    ("asg_integrals", include_str!("../../wgsl/asg_integrals.wgsl")),
    ("brdf", include_str!("../../wgsl/brdf.wgsl")),
    ("brdf_coupled", include_str!("../../wgsl/brdf_coupled.wgsl")),
    ("sg", include_str!("../../wgsl/sg.wgsl")),
    ("ggx_ltc", include_str!("../../wgsl/ggx_ltc.wgsl")),
    ("scene_types", include_str!("../../wgsl/scene_types.wgsl")),
    ("bindings/scene", include_str!("../../wgsl/bindings/scene.wgsl")),
    ("bindings/derived", include_str!("../../wgsl/bindings/derived.wgsl")),
    ("shadow", include_str!("../../wgsl/shadow.wgsl")),
    ("direct", include_str!("../../wgsl/direct.wgsl")),
    ("surface", include_str!("../../wgsl/surface.wgsl")),
    ("polygon_light", include_str!("../../wgsl/polygon_light.wgsl")),
    ("refined", include_str!("../../wgsl/refined.wgsl")),
    ("lobe_shadow", include_str!("../../wgsl/lobe_shadow.wgsl")),
    ("reflector_rest", include_str!("../../wgsl/reflector_rest.wgsl")),
    ("interreflection", include_str!("../../wgsl/interreflection.wgsl")),
    ("upsample", include_str!("../../wgsl/upsample.wgsl")),
    ("visibility_ratio", include_str!("../../wgsl/visibility_ratio.wgsl")),
    ("cluster", include_str!("../../wgsl/cluster.wgsl")),
    ("cluster_radiance", include_str!("../../wgsl/cluster_radiance.wgsl")),
    ("bindings/occluders", include_str!("../../wgsl/bindings/occluders.wgsl")),
    ("occlusion", include_str!("../../wgsl/occlusion.wgsl")),
    ("reference", include_str!("../../wgsl/reference.wgsl")),
    ("fullscreen", include_str!("../../wgsl/fullscreen.wgsl")),
    ("material", include_str!("../../wgsl/material.wgsl")),
    // Entry modules: one per pass or batch kernel.
    ("shadow_depth", include_str!("../../wgsl/shadow_depth.wgsl")),
    ("radiance", include_str!("../../wgsl/radiance.wgsl")),
    ("gbuffer", include_str!("../../wgsl/gbuffer.wgsl")),
    ("gbuffer_material", include_str!("../../wgsl/gbuffer_material.wgsl")),
    ("cull", include_str!("../../wgsl/cull.wgsl")),
    ("receiver", include_str!("../../wgsl/receiver.wgsl")),
    ("compose", include_str!("../../wgsl/compose.wgsl")),
    ("reference_accumulate", include_str!("../../wgsl/reference_accumulate.wgsl")),
    ("tonemap", include_str!("../../wgsl/tonemap.wgsl")),
    ("batch", include_str!("../../wgsl/batch.wgsl")),
    ("ggx_batch", include_str!("../../wgsl/ggx_batch.wgsl")),
    ("error_view", include_str!("../../wgsl/error_view.wgsl")),
];

/// Why a shader could not be composed or read.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ShaderError {
    /// No module of that name in [`MODULES`].
    #[error("no WGSL module named {0:?}")]
    UnknownModule(String),
    /// A module imports one that does not exist.
    #[error("WGSL module {module:?} imports unknown module {import:?}")]
    UnknownImport {
        /// The importing module.
        module: String,
        /// The name it imports.
        import: String,
    },
    /// Modules import each other in a circle.
    #[error("WGSL import cycle through {0:?}")]
    ImportCycle(String),
    /// A specialisation names a constant that the composed tree declares not once.
    #[error(
        "{shader}: `const {name}` is declared {count} times in the composed tree (a specialisation needs exactly one)"
    )]
    Constant {
        /// The entry module.
        shader: String,
        /// The constant's name.
        name: String,
        /// How many declarations were found.
        count: usize,
    },
    /// naga could not parse or validate the composed source.
    #[error("{shader}: {message}")]
    Invalid {
        /// The spec's label.
        shader: String,
        /// naga's report, with the source lines it points at.
        message: String,
    },
    /// A binding whose WGSL type the bind-group code does not handle.
    #[error("{shader}: binding `{name}` has a type sgltc does not bind ({what})")]
    UnsupportedBinding {
        /// The spec's label.
        shader: String,
        /// The global's name.
        name: String,
        /// What it is.
        what: String,
    },
}

/// An entry module and the constants it is specialised with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ShaderSpec {
    /// The entry module's name in [`MODULES`].
    pub module: &'static str,
    /// `(name, WGSL value)` pairs, e.g. `("MAX_POLY_VERTS", "3u")`, replacing the value of
    /// the one `const name: T = …;` line in the composed tree.
    pub constants: &'static [(&'static str, &'static str)],
}

impl ShaderSpec {
    /// `module` as written.
    pub const fn new(module: &'static str) -> ShaderSpec {
        ShaderSpec { module, constants: &[] }
    }

    /// `module` with `constants` replaced.
    pub const fn with(module: &'static str, constants: &'static [(&'static str, &'static str)]) -> ShaderSpec {
        ShaderSpec { module, constants }
    }

    /// A readable name: `receiver[SG_METHOD=0u]`.
    pub fn label(&self) -> String {
        if self.constants.is_empty() {
            return self.module.to_string();
        }
        let c: Vec<String> = self.constants.iter().map(|(n, v)| format!("{n}={v}")).collect();
        format!("{}[{}]", self.module, c.join(","))
    }

    /// The composed, specialised WGSL source.
    pub fn source(&self) -> Result<String, ShaderError> {
        compose_with(self.module, self.constants)
    }
}

thread_local! {
    /// Module sources that replace the embedded ones on this thread (see [`with_module_source`]).
    static OVERRIDES: std::cell::RefCell<Vec<(&'static str, String)>> = const { std::cell::RefCell::new(Vec::new()) };
    /// Whether wgpu bounds the loops of the shader modules made on this thread (see
    /// [`without_loop_bounding`]).
    static LOOP_BOUNDING: std::cell::Cell<bool> = const { std::cell::Cell::new(true) };
}

/// Runs `f` with the shader modules it makes on this thread compiled without wgpu's runtime
/// loop bounding (`ShaderRuntimeChecks::force_loop_bounding`; bounds checks stay on), for
/// `sgltc bench` to measure what the bounding costs. Every loop in `wgsl/` ends by its own
/// bound (a count, a list length, a fixed number of iterations), which is what wgpu asks of
/// an unbounded module; the renderer itself always keeps the bounding on, since a driver may
/// miscompile a loop it cannot prove finite.
pub fn without_loop_bounding<T>(f: impl FnOnce() -> T) -> T {
    let before = LOOP_BOUNDING.with(|b| b.replace(false));
    let out = f();
    LOOP_BOUNDING.with(|b| b.set(before));
    out
}

/// Whether modules made now on this thread get wgpu's runtime loop bounding.
pub fn loop_bounding() -> bool {
    LOOP_BOUNDING.with(|b| b.get())
}

/// Runs `f` with module `name` composed from `source` instead of its embedded text, on this
/// thread: for trying a shader change without rebuilding, and for the tests that alter a
/// binding to show the mismatch is caught (`tests/bindings.rs`).
pub fn with_module_source<T>(name: &str, source: &str, f: impl FnOnce() -> T) -> Result<T, ShaderError> {
    let (name, _) =
        MODULES.iter().find(|(n, _)| *n == name).copied().ok_or_else(|| ShaderError::UnknownModule(name.into()))?;
    OVERRIDES.with(|o| o.borrow_mut().push((name, source.to_string())));
    let out = f();
    OVERRIDES.with(|o| o.borrow_mut().retain(|(n, _)| *n != name));
    Ok(out)
}

fn module(name: &str) -> Result<(&'static str, Cow<'static, str>), ShaderError> {
    let (name, embedded) = MODULES
        .iter()
        .find(|(n, _)| *n == name)
        .copied()
        .ok_or_else(|| ShaderError::UnknownModule(name.to_string()))?;
    let replaced = OVERRIDES.with(|o| o.borrow().iter().rev().find(|(n, _)| *n == name).map(|(_, s)| s.clone()));
    Ok((name, replaced.map_or(Cow::Borrowed(embedded), Cow::Owned)))
}

fn imports(src: &str) -> impl Iterator<Item = &str> {
    src.lines().filter_map(|l| l.trim().strip_prefix("// #import ").map(str::trim))
}

/// The full WGSL source of entry module `entry`.
pub fn compose(entry: &str) -> Result<String, ShaderError> {
    compose_with(entry, &[])
}

/// [`compose`], with the values of some `const` declarations of the composed tree replaced:
/// e.g. `("MAX_POLY_VERTS", "3u")` specialises the polygon code for triangles.
pub fn compose_with(entry: &str, constants: &[(&str, &str)]) -> Result<String, ShaderError> {
    let (entry, _) = module(entry)?;
    let mut order = Vec::new();
    visit(entry, &mut order, &mut Vec::new())?;
    let mut lines = Vec::new();
    for name in order {
        lines.push(format!("// ---- module {name} ----"));
        lines.extend(module(name)?.1.lines().map(str::to_string));
    }
    for (name, value) in constants {
        let prefix = format!("const {name}:");
        let hits: Vec<usize> = (0..lines.len()).filter(|&i| lines[i].trim_start().starts_with(&prefix)).collect();
        if hits.len() != 1 {
            return Err(ShaderError::Constant { shader: entry.into(), name: name.to_string(), count: hits.len() });
        }
        let line = &mut lines[hits[0]];
        let ty = line.split(':').nth(1).and_then(|r| r.split('=').next()).unwrap_or("").trim().to_string();
        *line = format!("const {name}: {ty} = {value};");
    }
    let mut out = lines.join("\n");
    out.push('\n');
    Ok(out)
}

fn visit(name: &'static str, order: &mut Vec<&'static str>, stack: &mut Vec<&'static str>) -> Result<(), ShaderError> {
    if order.contains(&name) {
        return Ok(());
    }
    if stack.contains(&name) {
        return Err(ShaderError::ImportCycle(name.to_string()));
    }
    stack.push(name);
    let (_, source) = module(name)?;
    for dep in imports(&source) {
        let (dep, _) = module(dep)
            .map_err(|_| ShaderError::UnknownImport { module: name.to_string(), import: dep.to_string() })?;
        visit(dep, order, stack)?;
    }
    stack.pop();
    order.push(name);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batch_imports_every_integrator_once() {
        let code = compose("batch").unwrap();
        for m in ["frame", "polygon", "ltc", "broad", "sg_table", "exact", "sg_integrals", "bindings/tables"] {
            assert_eq!(code.matches(&format!("// ---- module {m} ----\n")).count(), 1, "{m}");
        }
        assert!(matches!(compose("nope"), Err(ShaderError::UnknownModule(_))));
        // MAX_POLY_VERTS lives in polygon.wgsl, which batch.wgsl reaches through sg_integrals.
        let tri = ShaderSpec::with("batch", &[("MAX_POLY_VERTS", "3u")]).source().unwrap();
        assert!(tri.contains("const MAX_POLY_VERTS: u32 = 3u;"));
        assert!(!tri.contains("const MAX_POLY_VERTS: u32 = 16u;"));
        assert!(matches!(compose_with("batch", &[("NO_SUCH", "1u")]), Err(ShaderError::Constant { count: 0, .. })));
    }
}
