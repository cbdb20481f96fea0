//! `sgltc integrate`: JSON cases in, one integral per case out.

use super::json::{self, Value};
use super::{Backend, Failure};
use glam::DVec3;
use sgltc::gpu::batch::{BatchIntegrator, ASG_METHODS, ASG_SHARPNESS_RANGE};
use sgltc::gpu::Gpu;
use sgltc::math::asg::{Asg, AsgError};
use sgltc::math::asg_method;
use sgltc::math::asg_table::AsgTable;
use sgltc::math::method::{integrate, Method, MAX_LAMBDA, MIN_LAMBDA};
use sgltc::math::polygon::Case;
use sgltc::math::sg_table::SgTable;
use std::io::Read;
use std::path::Path;

/// The lobe the cases integrate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Lobe {
    /// `exp(λ(μ·ω − 1))`.
    Sg,
    /// An anisotropic SG, `max(ω·z, 0) exp(−λ(ω·x)² − μ(ω·y)²)` (`src/math/asg.rs`).
    Asg,
}

/// Smallest μ/λ an ASG case may have: sharper ridges than this are beyond the boundary
/// quadrature's resolution.
pub const ASG_MIN_RATIO: f64 = 1e-6;

pub fn run(method: Method, backend: Backend, input: Option<&Path>, lobe: Lobe) -> Result<(), Failure> {
    if lobe == Lobe::Asg {
        return run_asg(method, backend, input);
    }
    let gpu = backend == Backend::Gpu;
    let text = read_input(input)?;
    let cases = parse_cases(&text)?;
    if gpu {
        check_gpu_range(&cases)?;
    }
    let table = SgTable::embedded().map_err(|e| Failure::Runtime(e.to_string()))?;
    let values: Vec<f64> = if gpu {
        let gpu = Gpu::new_blocking().map_err(|e| Failure::Runtime(e.to_string()))?;
        eprintln!("sgltc: adapter {}", gpu.describe());
        let batch = BatchIntegrator::new(&gpu, &table).map_err(|e| Failure::Runtime(e.to_string()))?;
        batch.run(&gpu, method, &cases).map_err(|e| Failure::Runtime(e.to_string()))?.values
    } else {
        cases.iter().map(|c| integrate(method, c, &table)).collect()
    };
    let out: Vec<String> = values.iter().map(|v| format!("{v}")).collect();
    println!("[{}]", out.join(", "));
    Ok(())
}

/// ASG cases: every method on the CPU; `ltc` and `best` on the GPU (there is no WGSL exact
/// ASG integrator).
fn run_asg(method: Method, backend: Backend, input: Option<&Path>) -> Result<(), Failure> {
    let gpu = backend == Backend::Gpu;
    if gpu && !ASG_METHODS.contains(&method) {
        return Err(Failure::Input(format!(
            "--lobe asg --backend gpu takes --method ltc or best; {} is CPU only",
            method.name()
        )));
    }
    let text = read_input(input)?;
    let cases = parse_all(&text, parse_asg_case)?;
    if gpu {
        check_asg_gpu_range(&cases)?;
    }
    let table = AsgTable::embedded().map_err(|e| Failure::Runtime(e.to_string()))?;
    let values: Vec<f64> = if gpu {
        let gpu = Gpu::new_blocking().map_err(|e| Failure::Runtime(e.to_string()))?;
        eprintln!("sgltc: adapter {}", gpu.describe());
        let sg = SgTable::embedded().map_err(|e| Failure::Runtime(e.to_string()))?;
        let batch = BatchIntegrator::new(&gpu, &sg).map_err(|e| Failure::Runtime(e.to_string()))?;
        batch.run_asg(&gpu, method, &cases).map_err(|e| Failure::Runtime(e.to_string()))?.values
    } else {
        cases.iter().map(|(asg, vertices)| asg_method::integrate(method, asg, vertices, &table)).collect()
    };
    let out: Vec<String> = values.iter().map(|v| format!("{v}")).collect();
    println!("[{}]", out.join(", "));
    Ok(())
}

/// The GPU ASG integrators' sharpness range and vertex limit, checked before any device is
/// opened: every case outside them named, as bad input.
fn check_asg_gpu_range(cases: &[(Asg, Vec<DVec3>)]) -> Result<(), Failure> {
    let (lo, hi) = ASG_SHARPNESS_RANGE;
    check_gpu_cases(cases.iter().map(|(a, v)| {
        let inside = (lo..=hi).contains(&a.lambda) && (lo..=hi).contains(&a.mu);
        let why = (!inside).then(|| {
            format!(
                "lambda {:e} and mu {:e} must be in the GPU ASG integrators' range [{lo:e}, {hi:e}]",
                a.lambda, a.mu
            )
        });
        (why, v.len())
    }))
}

/// The GPU integrators' λ range and vertex limit, checked before any device is opened:
/// every case outside them named, as bad input.
fn check_gpu_range(cases: &[Case]) -> Result<(), Failure> {
    let (lo, hi) = sgltc::gpu::batch::LAMBDA_RANGE;
    check_gpu_cases(cases.iter().map(|c| {
        let why = (!(lo..=hi).contains(&c.lambda))
            .then(|| format!("lambda {:e} is outside the GPU integrators' range [{lo:e}, {hi:e}]", c.lambda));
        (why, c.vertices.len())
    }))
}

/// Each case as (why its sharpness is out of range, if it is; its vertex count): an error
/// naming every case out of range or with more vertices than the GPU takes.
fn check_gpu_cases(cases: impl Iterator<Item = (Option<String>, usize)>) -> Result<(), Failure> {
    let max = sgltc::gpu::batch::MAX_POLY_VERTS;
    let errors: Vec<String> = cases
        .enumerate()
        .filter_map(|(i, (why, vertices))| {
            if let Some(why) = why {
                Some(format!("case {i}: {why}"))
            } else if vertices > max {
                Some(format!("case {i}: {vertices} vertices; the GPU backend takes at most {max}"))
            } else {
                None
            }
        })
        .collect();
    if errors.is_empty() {
        Ok(())
    } else {
        Err(Failure::Input(summarise(&errors)))
    }
}

/// The first 20 of `errors`, one per line, and how many more.
fn summarise(errors: &[String]) -> String {
    let shown = errors.len().min(20);
    let mut msg = errors[..shown].join("\n");
    if errors.len() > shown {
        msg.push_str(&format!("\n... and {} more invalid cases", errors.len() - shown));
    }
    msg
}

fn read_input(input: Option<&Path>) -> Result<String, Failure> {
    match input {
        Some(path) => {
            std::fs::read_to_string(path).map_err(|e| Failure::Input(format!("cannot read {}: {e}", path.display())))
        }
        None => {
            let mut s = String::new();
            std::io::stdin()
                .read_to_string(&mut s)
                .map_err(|e| Failure::Input(format!("cannot read standard input: {e}")))?;
            Ok(s)
        }
    }
}

/// Parses and validates every case; all problems are reported, each with its case index.
pub fn parse_cases(text: &str) -> Result<Vec<Case>, Failure> {
    parse_all(text, parse_case)
}

/// Every case of the JSON array `text` through `parse`; all problems reported, each with its
/// case index.
fn parse_all<T>(text: &str, parse: impl Fn(&Value) -> Result<T, CaseInputError>) -> Result<Vec<T>, Failure> {
    let doc = json::parse(text).map_err(|e| Failure::Input(e.to_string()))?;
    let Value::Array(items) = doc else {
        return Err(Failure::Input(format!("input must be a JSON array of cases, not {}", doc.kind())));
    };
    let mut cases = Vec::with_capacity(items.len());
    let mut errors = Vec::new();
    for (i, item) in items.iter().enumerate() {
        match parse(item) {
            Ok(c) => cases.push(c),
            Err(e) => errors.push(format!("case {i}: {e}")),
        }
    }
    if !errors.is_empty() {
        return Err(Failure::Input(summarise(&errors)));
    }
    Ok(cases)
}

/// What is wrong with one case of the input.
#[derive(Debug, thiserror::Error)]
enum CaseInputError {
    /// A field of the wrong shape or missing.
    #[error("{0}")]
    Shape(String),
    /// Well-formed, but not a valid integration case.
    #[error(transparent)]
    Case(#[from] sgltc::math::polygon::CaseError),
    /// Well-formed, but not a valid ASG.
    #[error(transparent)]
    Asg(#[from] AsgError),
}

fn shape(msg: String) -> CaseInputError {
    CaseInputError::Shape(msg)
}

fn number(v: &Value, what: &str) -> Result<f64, CaseInputError> {
    match v {
        Value::Number(x) => Ok(*x),
        other => Err(shape(format!("{what} must be a number, not {}", other.kind()))),
    }
}

fn vec3(v: &Value, what: &str) -> Result<DVec3, CaseInputError> {
    match v {
        Value::Array(xs) if xs.len() == 3 => {
            Ok(DVec3::new(number(&xs[0], what)?, number(&xs[1], what)?, number(&xs[2], what)?))
        }
        Value::Array(xs) => Err(shape(format!("{what} must have 3 components, not {}", xs.len()))),
        other => Err(shape(format!("{what} must be an array [x, y, z], not {}", other.kind()))),
    }
}

fn parse_case(item: &Value) -> Result<Case, CaseInputError> {
    if !matches!(item, Value::Object(_)) {
        return Err(shape(format!("must be an object with lambda, axis and vertices, not {}", item.kind())));
    }
    let field = |k: &str| item.get(k).ok_or_else(|| shape(format!("missing field \"{k}\"")));
    let lambda = number(field("lambda")?, "lambda")?;
    let axis = vec3(field("axis")?, "axis")?;
    let vertices = match field("vertices")? {
        Value::Array(vs) => {
            vs.iter().enumerate().map(|(j, v)| vec3(v, &format!("vertex {j}"))).collect::<Result<Vec<_>, _>>()?
        }
        other => return Err(shape(format!("vertices must be an array of [x, y, z], not {}", other.kind()))),
    };
    Ok(Case::new(lambda, axis, vertices)?)
}

/// `{"lambda", "mu", "axis", "tangent", "vertices"}`: the axis, λ and the vertices checked as
/// for an SG case, μ in the same range and at least `ASG_MIN_RATIO` λ, the tangent projected
/// across the axis (an error when parallel to it).
fn parse_asg_case(item: &Value) -> Result<(Asg, Vec<DVec3>), CaseInputError> {
    if !matches!(item, Value::Object(_)) {
        return Err(shape(format!(
            "must be an object with lambda, mu, axis, tangent and vertices, not {}",
            item.kind()
        )));
    }
    let field = |k: &str| item.get(k).ok_or_else(|| shape(format!("missing field \"{k}\"")));
    let mu = number(field("mu")?, "mu")?;
    let tangent = vec3(field("tangent")?, "tangent")?;
    let case = parse_case(item)?;
    if !(MIN_LAMBDA..=MAX_LAMBDA).contains(&mu) {
        return Err(shape(format!("mu must be in [{MIN_LAMBDA:e}, {MAX_LAMBDA:e}], got {mu}")));
    }
    let (lo, hi) = (mu.min(case.lambda), mu.max(case.lambda));
    if lo < ASG_MIN_RATIO * hi {
        return Err(shape(format!(
            "the smaller sharpness must be at least {ASG_MIN_RATIO:e} of the larger, got lambda {} and mu {mu}",
            case.lambda
        )));
    }
    Ok((Asg::new(case.axis, tangent, case.lambda, mu)?, case.vertices))
}
