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
    /// The per-tile cut of the reflector hierarchy with budget ε (`wgsl/cull.wgsl`,
    /// docs/method.md §2.7): each cluster left in a tile's cut is estimated within ε of the
    /// tile's total; or off (every triangle at every pixel). [`DEFAULT_CULL`] unless chosen.
    pub cull: Option<f32>,
    /// The SG chain's approximations the `reference` mode makes (for the error budget);
    /// none by default.
    pub reference_approximations: Approximations,
    /// The reference also samples the receiver's BRDF, combined with the reflector samples by
    /// multiple importance sampling: converges where glossy receivers see glossy reflectors,
    /// at the cost of a ray walked through the scene's hierarchy per sample.
    pub reference_mis: bool,
    /// What stands between a reflector and a receiver casts its shadow: the reference casts
    /// a ray between each reflector point and the receiver (`wgsl/occlusion.wgsl`); the SG
    /// modes scale their light by the ratio of shadowed to unshadowed light, which the
    /// reference pass estimates from the same samples and the compose pass filters over alike
    /// pixels (`wgsl/visibility_ratio.wgsl`). Off, reflectors light receivers through anything.
    pub visibility: bool,
    /// The resolution the receiver passes shade at (the SG modes; the reference is always
    /// full): half shades one pixel of each 2×2 block and the compose pass upsamples.
    pub indirect_scale: IndirectScale,
}

/// The cut's budget ε unless one is chosen: with the cut's BRDF bound toward each cluster
/// (docs/method.md §2.7), at 1e-3 the default scene's `best` `indirect` image is about as far
/// from the uncut one as the cut before it was at 2e-4, with about as many evaluations, and
/// half as far with every surface reflecting at 160×120 (README, *The cut follows the
/// receiver's lobe*).
pub const DEFAULT_CULL: f32 = 1e-3;

/// Budgets the cut takes (one rule for the command line, the page and the bench; NaN is in no
/// range).
pub const CULL_RANGE: std::ops::Range<f32> = 0.0..1.0;

/// The cut as the command line and the page write it: a budget ε in [0, 1), or `off`.
pub fn parse_cull(s: &str) -> Result<Option<f32>, String> {
    if s.trim() == "off" {
        return Ok(None);
    }
    match s.trim().parse::<f32>() {
        Ok(e) if CULL_RANGE.contains(&e) => Ok(Some(e)),
        _ => Err(format!("invalid value {s:?} (a budget ε in [0, 1), e.g. 1e-3, or off)")),
    }
}

/// A switch as the command line writes it (`--visibility on|off`): `on` or `off`, exactly.
pub fn parse_on_off(s: &str) -> Option<bool> {
    match s {
        "on" => Some(true),
        "off" => Some(false),
        _ => None,
    }
}

/// The resolution of the interreflection, relative to the image (`--indirect-scale`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum IndirectScale {
    /// Every pixel shaded.
    #[default]
    Full,
    /// One pixel of each 2×2 block shaded (a quarter of the receiver work); the others
    /// rebuilt from the nearest shaded pixels on alike surfaces (`wgsl/upsample.wgsl`).
    Half,
}

impl IndirectScale {
    /// `1` or `0.5`, as the command line writes it.
    pub fn parse(s: &str) -> Option<IndirectScale> {
        IndirectScale::from_value(s.trim().parse().ok()?)
    }

    /// The scale of value 1 or 0.5 (as the page's options give it); none for any other.
    pub fn from_value(x: f64) -> Option<IndirectScale> {
        match x {
            1.0 => Some(IndirectScale::Full),
            0.5 => Some(IndirectScale::Half),
            _ => None,
        }
    }

    /// The scale as a number (1 or 0.5).
    pub fn value(self) -> f32 {
        match self {
            IndirectScale::Full => 1.0,
            IndirectScale::Half => 0.5,
        }
    }

    /// Image pixels per shaded pixel along each axis (`Frame::indirect_step`).
    pub fn step(self) -> u32 {
        match self {
            IndirectScale::Full => 1,
            IndirectScale::Half => 2,
        }
    }
}

/// A set of the SG chain's approximations (docs/method.md §2.4), which the `reference` mode
/// can make one by one, pointwise, in its integrand (`REF_APPROX_*` in `wgsl/reference.wgsl`):
/// the error budget of `sgltc error-budget` swaps each for its exact form.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Approximations(u32);

impl Approximations {
    /// None: the true reference.
    pub const NONE: Approximations = Approximations(0);
    /// The reflector's radiance and glossy lobe are its centroid's over the whole triangle.
    pub const CONSTANT_PER_TRIANGLE: Approximations = Approximations(1);
    /// The reflector's glossy lobe as one warped SG (its smooth factor per direction).
    pub const REFLECTOR_SG: Approximations = Approximations(2);
    /// The reflector lobe's smooth factor `F·G/(4 cos)` taken at its axis (with the SG).
    pub const REFLECTOR_AXIS: Approximations = Approximations(2 | 4);
    /// The receiver's lobes (clamped cosine, GGX NDF) as SGs for the reflector's glossy part.
    pub const RECEIVER_SG: Approximations = Approximations(8);
    /// The receiver lobe's smooth factor at its axis (with the SG).
    pub const RECEIVER_AXIS: Approximations = Approximations(8 | 16);
    /// The receiver's GGX for the reflector's diffuse part through the fitted LTC table.
    pub const RECEIVER_LTC: Approximations = Approximations(32);
    /// Every approximation the chain makes (the reference then converges to `exact` mode).
    pub const ALL: Approximations = Approximations(63);

    /// Each approximation, with a name and what it replaces, in the chain's order.
    pub const EACH: [(Approximations, &'static str, &'static str); 6] = [
        (Approximations::CONSTANT_PER_TRIANGLE, "constant", "radiance and lobe constant over a reflector triangle"),
        (Approximations(2), "reflector-sg", "the reflector's glossy lobe as one SG"),
        (Approximations(4), "reflector-axis", "the reflector lobe's smooth factor at its axis"),
        (
            Approximations(8),
            "receiver-sg",
            "the receiver's lobes for glossy reflectors as the chain has them (SG core and rest)",
        ),
        (Approximations(16), "receiver-axis", "the receiver lobe's smooth factor at its axis"),
        (
            Approximations::RECEIVER_LTC,
            "receiver-ltc",
            "the receiver's GGX for diffuse reflectors as the chain has it (SG core and rest; LTC beside it)",
        ),
    ];

    /// The bits of `Frame::reference_approx`.
    pub fn bits(self) -> u32 {
        self.0
    }

    /// Both sets.
    pub fn union(self, other: Approximations) -> Approximations {
        Approximations(self.0 | other.0)
    }

    /// This set without `other`'s approximations (and without the axis factors, which only
    /// exist with their SG).
    pub fn without(self, other: Approximations) -> Approximations {
        let mut bits = self.0 & !other.0;
        if bits & 2 == 0 {
            bits &= !4;
        }
        if bits & 8 == 0 {
            bits &= !16;
        }
        Approximations(bits)
    }
}

impl Settings {
    /// Whether the SG chain's light is scaled by the visibility ratio (a chain mode with
    /// [`Settings::visibility`], showing indirect light).
    pub fn chain_visibility(&self) -> bool {
        self.visibility && self.mode != Mode::Reference && self.output != Output::Direct
    }

    /// Whether frames add Monte Carlo samples to running sums (the reference, or the chain's
    /// visibility ratio), so that a still view converges over frames.
    pub fn accumulates(&self) -> bool {
        (self.mode == Mode::Reference && self.output != Output::Direct) || self.chain_visibility()
    }
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            mode: Mode::Taylor,
            output: Output::Full,
            exposure: 1.0,
            reference_samples_per_frame: 16,
            reference_seed: 0,
            cull: Some(DEFAULT_CULL),
            reference_approximations: Approximations::NONE,
            reference_mis: false,
            visibility: false,
            indirect_scale: IndirectScale::Full,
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
