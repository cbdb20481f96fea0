//! What a frame shows and how it is computed: the user's choices, independent of the scene.

/// How the interreflection is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Mode {
    /// The paper: one LTC per λ.
    #[cfg_attr(feature = "cli", value(alias = "paper"))]
    Ltc,
    /// sgltc's `taylor` method, the recommended one (`best`).
    #[cfg_attr(feature = "cli", value(alias = "best"))]
    Taylor,
    /// The same SG chain with the SG integrals exact.
    Exact,
    /// Monte Carlo with the true BRDFs and no SGs, progressive.
    Reference,
}

impl Mode {
    /// Every mode.
    pub const ALL: [Mode; 4] = [Mode::Ltc, Mode::Taylor, Mode::Exact, Mode::Reference];

    /// The name the command line and the scene files use.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Ltc => "ltc",
            Mode::Taylor => "taylor",
            Mode::Exact => "exact",
            Mode::Reference => "reference",
        }
    }

    /// A name or alias (`paper` = `ltc`, `best` = `taylor`).
    pub fn parse(s: &str) -> Option<Mode> {
        match s {
            "ltc" | "paper" => Some(Mode::Ltc),
            "taylor" | "best" => Some(Mode::Taylor),
            "exact" => Some(Mode::Exact),
            "reference" => Some(Mode::Reference),
            _ => None,
        }
    }

    /// `SG_METHOD` of `wgsl/interreflection.wgsl` (`SG_METHOD_LTC`, `_TAYLOR`, `_EXACT`), or
    /// `None` for the reference, which has no SGs.
    pub fn sg_method(self) -> Option<u32> {
        match self {
            Mode::Ltc => Some(0),
            Mode::Taylor => Some(1),
            Mode::Exact => Some(2),
            Mode::Reference => None,
        }
    }
}

/// Which part of the light is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Output {
    /// Direct plus indirect.
    Full,
    /// Direct light only.
    Direct,
    /// The one-bounce interreflection only.
    Indirect,
}

impl Output {
    /// Every output.
    pub const ALL: [Output; 3] = [Output::Full, Output::Direct, Output::Indirect];

    /// The name the command line uses.
    pub fn name(self) -> &'static str {
        match self {
            Output::Full => "full",
            Output::Direct => "direct",
            Output::Indirect => "indirect",
        }
    }

    /// A name.
    pub fn parse(s: &str) -> Option<Output> {
        match s {
            "full" => Some(Output::Full),
            "direct" => Some(Output::Direct),
            "indirect" => Some(Output::Indirect),
            _ => None,
        }
    }

    /// `Frame::output` of `wgsl/scene_types.wgsl` (`OUTPUT_FULL`, `_DIRECT`, `_INDIRECT`).
    pub fn index(self) -> u32 {
        match self {
            Output::Full => 0,
            Output::Direct => 1,
            Output::Indirect => 2,
        }
    }
}

/// The choices of one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// How the interreflection is computed.
    pub mode: Mode,
    /// What is shown.
    pub output: Output,
    /// Multiplies linear radiance before the display transform.
    pub exposure: f32,
    /// Reference samples per pixel added by each frame.
    pub reference_samples_per_frame: u32,
    /// Seeds the reference's random numbers: two seeds give independent estimates.
    pub reference_seed: u32,
    /// Per-tile culling of reflector triangles with budget ε (`wgsl/cull.wgsl`), or off.
    pub cull: Option<f32>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            mode: Mode::Taylor,
            output: Output::Full,
            exposure: 1.0,
            reference_samples_per_frame: 16,
            reference_seed: 0,
            cull: None,
        }
    }
}

/// How long a frame took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameTime {
    /// Submit to completion, on the CPU clock.
    pub wall: std::time::Duration,
    /// Culling, reference samples, receiver and compose passes on the GPU clock, where the
    /// device has timestamp queries.
    pub gpu: Option<std::time::Duration>,
}
