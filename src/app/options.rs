//! What the viewer is asked to show at start: from `sgltc view`'s flags natively, from a
//! JSON string the page passes in the browser. Bad values are errors, never panics.

use super::error::AppError;
use crate::render::{Mode, Output};
use crate::scene::Scene;
use serde::Deserialize;

/// What the image panel shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewOutput {
    /// One of the renderer's outputs.
    Light(Output),
    /// `|a − b|` of the indirect light of the current mode and a reference mode.
    Error,
}

impl ViewOutput {
    /// Every choice, in the panel's order: full, direct, indirect, error.
    pub const ALL: [ViewOutput; 4] = [
        ViewOutput::Light(Output::Full),
        ViewOutput::Light(Output::Direct),
        ViewOutput::Light(Output::Indirect),
        ViewOutput::Error,
    ];

    /// The name the options and the panel use: `full`, `direct`, `indirect` or `error`.
    pub fn name(self) -> &'static str {
        match self {
            ViewOutput::Light(o) => o.name(),
            ViewOutput::Error => "error",
        }
    }

    /// A name as [`ViewOutput::name`] gives it; `None` for any other.
    pub fn parse(s: &str) -> Option<ViewOutput> {
        match s {
            "error" => Some(ViewOutput::Error),
            _ => Output::parse(s).map(ViewOutput::Light),
        }
    }
}

/// A change applied every frame, so that every frame renders anew (frame-time measurements).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Animate {
    /// Nothing changes; frames render only when something does.
    None,
    /// The camera turns: G-buffer and receiver pass each frame.
    Orbit,
    /// The light moves: shadows, reflector radiance and receiver pass each frame.
    Light,
    /// The exposure changes: only the display transform each frame.
    Exposure,
}

impl Animate {
    /// An animation by name (`none`, `orbit`, `light`, `exposure`); `None` for any other.
    pub fn parse(s: &str) -> Option<Animate> {
        match s {
            "none" => Some(Animate::None),
            "orbit" => Some(Animate::Orbit),
            "light" => Some(Animate::Light),
            "exposure" => Some(Animate::Exposure),
            _ => None,
        }
    }
}

/// What the viewer shows at start and how it runs; [`ViewerOptions::validate`] checks it.
#[derive(Clone, Debug)]
pub struct ViewerOptions {
    /// The scene; the built-in room when `None`.
    pub scene: Option<Scene>,
    /// Where the scene came from, for the panel.
    pub scene_label: String,
    /// Image width in pixels, 1 to `render::MAX_SIZE`.
    pub width: u32,
    /// Image height in pixels, 1 to `render::MAX_SIZE`.
    pub height: u32,
    /// How the interreflection is computed.
    pub mode: Mode,
    /// What the image panel shows.
    pub output: ViewOutput,
    /// The second mode of the error view.
    pub error_reference: Mode,
    /// Multiplies linear radiance before the display transform; positive.
    pub exposure: f32,
    /// Stop after this many frames with an image on screen (tests and measurements); run
    /// until closed when `None`.
    pub frames: Option<u32>,
    /// With `frames`: the image as shown on screen, written as PNG before exiting (native).
    pub screenshot: Option<std::path::PathBuf>,
    /// With `frames`: the whole window, written as PNG before exiting (native).
    pub window_shot: Option<std::path::PathBuf>,
    /// The change applied every frame, if any (frame-time measurements).
    pub animate: Animate,
    /// Budget ε of the per-tile cut of the reflector hierarchy (as `sgltc render --cull`), or none.
    pub cull: Option<f32>,
    /// The interreflection's resolution (as `sgltc render --indirect-scale`).
    pub indirect_scale: crate::render::IndirectScale,
    /// Visibility between reflector and receiver (as `sgltc render --visibility`).
    pub visibility: bool,
}

impl Default for ViewerOptions {
    fn default() -> Self {
        ViewerOptions {
            scene: None,
            scene_label: "default scene".into(),
            width: 320,
            height: 240,
            mode: Mode::Taylor,
            output: ViewOutput::Light(Output::Full),
            error_reference: Mode::Exact,
            exposure: 1.0,
            frames: None,
            screenshot: None,
            window_shot: None,
            animate: Animate::None,
            cull: crate::render::Settings::default().cull,
            indirect_scale: crate::render::IndirectScale::Full,
            visibility: false,
        }
    }
}

/// The page's options, e.g. `{"width": 160, "height": 120, "mode": "taylor"}`; every field
/// may be left out.
#[derive(Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
struct PageOptions {
    width: Option<u32>,
    height: Option<u32>,
    mode: Option<String>,
    output: Option<String>,
    reference: Option<String>,
    exposure: Option<f32>,
    animate: Option<String>,
    cull: Option<PageCull>,
    indirect_scale: Option<f32>,
    visibility: Option<String>,
}

/// The page's `cull`: a budget ε, or `"off"`.
#[derive(Deserialize)]
#[serde(untagged)]
enum PageCull {
    Budget(f32),
    Text(String),
}

impl ViewerOptions {
    /// Checks what flags and pages can get wrong; `Err` says which value and why.
    pub fn validate(&self) -> Result<(), AppError> {
        let bad = |option, problem: String| Err(AppError::Option { option, problem });
        if self.width == 0
            || self.height == 0
            || self.width > crate::render::MAX_SIZE
            || self.height > crate::render::MAX_SIZE
        {
            let max = crate::render::MAX_SIZE;
            return bad("size", format!("image size {}x{} is not within 1x1 to {max}x{max}", self.width, self.height));
        }
        if !(self.exposure.is_finite() && self.exposure > 0.0) {
            return bad("exposure", format!("must be a positive number, got {}", self.exposure));
        }
        if self.cull.is_some_and(|e| !crate::render::settings::CULL_RANGE.contains(&e)) {
            return bad("cull", format!("the culling budget must be in [0, 1), got {:?}", self.cull));
        }
        if self.frames == Some(0) {
            return bad("frames", "must be at least 1".into());
        }
        Ok(())
    }

    /// Options from the page's JSON (an empty string means all defaults).
    pub fn from_json(text: &str) -> Result<ViewerOptions, AppError> {
        let page: PageOptions = if text.trim().is_empty() {
            PageOptions::default()
        } else {
            serde_json::from_str(text)
                .map_err(|e| AppError::OptionsJson(culprit(text).unwrap_or_default() + &e.to_string()))?
        };
        let mut o = ViewerOptions::default();
        o.width = page.width.unwrap_or(o.width);
        o.height = page.height.unwrap_or(o.height);
        if let Some(m) = page.mode {
            o.mode = parse_mode("mode", &m)?;
        }
        if let Some(m) = page.reference {
            o.error_reference = parse_mode("reference", &m)?;
        }
        if let Some(s) = page.output {
            o.output = ViewOutput::parse(&s).ok_or_else(|| AppError::Option {
                option: "output",
                problem: format!("unknown output {s:?} (full, direct, indirect, error)"),
            })?;
        }
        if let Some(a) = page.animate {
            o.animate = Animate::parse(&a).ok_or_else(|| AppError::Option {
                option: "animate",
                problem: format!("unknown animation {a:?} (none, orbit, light, exposure)"),
            })?;
        }
        o.exposure = page.exposure.unwrap_or(o.exposure);
        match page.cull {
            Some(PageCull::Budget(e)) => o.cull = Some(e),
            Some(PageCull::Text(t)) => {
                o.cull = crate::render::settings::parse_cull(&t)
                    .map_err(|problem| AppError::Option { option: "cull", problem })?
            }
            None => {}
        }
        if let Some(x) = page.indirect_scale {
            o.indirect_scale = crate::render::IndirectScale::from_value(x.into()).ok_or_else(|| AppError::Option {
                option: "indirect_scale",
                problem: format!("must be 1 or 0.5, got {x}"),
            })?;
        }
        if let Some(v) = page.visibility {
            o.visibility = crate::render::settings::parse_on_off(&v).ok_or_else(|| AppError::Option {
                option: "visibility",
                problem: format!("must be on or off, got {v:?}"),
            })?;
        }
        o.validate()?;
        Ok(o)
    }
}

/// Which field of the page's options JSON is wrong, as `"name": ` (serde names a field only
/// when it is unknown, not when its value has the wrong type): each field parsed alone.
fn culprit(text: &str) -> Option<String> {
    let serde_json::Value::Object(fields) = serde_json::from_str(text).ok()? else { return None };
    fields.into_iter().find_map(|(k, v)| {
        let alone = serde_json::Value::Object([(k.clone(), v)].into_iter().collect());
        serde_json::from_value::<PageOptions>(alone).is_err().then(|| format!("{k:?}: "))
    })
}

/// A mode by name, for option `option`.
pub fn parse_mode(option: &'static str, s: &str) -> Result<Mode, AppError> {
    Mode::parse(s).ok_or_else(|| AppError::Option {
        option,
        problem: format!("unknown mode {s:?} (ltc, taylor, best, exact, reference)"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn page_options() {
        let o =
            ViewerOptions::from_json(r#"{"width": 160, "height": 120, "mode": "best", "output": "error"}"#).unwrap();
        assert_eq!((o.width, o.height, o.mode, o.output), (160, 120, Mode::Taylor, ViewOutput::Error));
        assert!(ViewerOptions::from_json("").is_ok());
        assert!(ViewerOptions::from_json(r#"{"mode": "fast"}"#).unwrap_err().to_string().contains("fast"));
        assert!(ViewerOptions::from_json(r#"{"width": 0}"#).is_err());
        assert!(ViewerOptions::from_json(r#"{"colour": 1}"#).is_err());
        assert!(ViewerOptions::from_json(r#"{"visibility": "on"}"#).unwrap().visibility);
        assert!(ViewerOptions::from_json(r#"{"visibility": "yes"}"#).unwrap_err().to_string().contains("on or off"));
        let half = ViewerOptions::from_json(r#"{"indirect_scale": 0.5}"#).unwrap();
        assert_eq!(half.indirect_scale, crate::render::IndirectScale::Half);
        assert!(ViewerOptions::from_json(r#"{"indirect_scale": 0.3}"#).unwrap_err().to_string().contains("0.3"));
        let text = ViewerOptions::from_json(r#"{"width": 64, "cull": "abc"}"#).unwrap_err().to_string();
        assert!(text.starts_with("cull") && text.contains("abc"), "{text}");
        assert_eq!(ViewerOptions::default().cull, Some(crate::render::settings::DEFAULT_CULL));
        assert_eq!(ViewerOptions::from_json(r#"{"cull": "off"}"#).unwrap().cull, None);
        assert_eq!(ViewerOptions::from_json(r#"{"cull": 0.001}"#).unwrap().cull, Some(0.001));
        let text = ViewerOptions::from_json(r#"{"cull": [1]}"#).unwrap_err().to_string();
        assert!(text.contains("cull"), "{text}");
    }
}
