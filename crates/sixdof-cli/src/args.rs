//! Command-line arguments shared by several commands: the aircraft and the flight
//! condition, with quantities in any unit (`3000m`, `10000ft`, `250kt`, `3deg/s`).

use anyhow::{bail, Context, Result};
use clap::Args;
use sixdof::aircraft::builtin;
use sixdof::atmosphere::Atmosphere;
use sixdof::trim::{Request, Sideslip, TrimSpec};
use sixdof::units::{parse, Kind};
use sixdof::Aircraft;

/// A length, speed, angle ... read with its unit and kept in SI.
fn quantity(kind: Kind) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync + 'static {
    move |s: &str| parse(s, kind).map_err(|e| e.to_string())
}

pub fn length(s: &str) -> Result<f64, String> {
    quantity(Kind::Length)(s)
}
pub fn speed(s: &str) -> Result<f64, String> {
    quantity(Kind::Speed)(s)
}
pub fn angle(s: &str) -> Result<f64, String> {
    quantity(Kind::Angle)(s)
}
pub fn angular_rate(s: &str) -> Result<f64, String> {
    quantity(Kind::AngularRate)(s)
}
pub fn time(s: &str) -> Result<f64, String> {
    quantity(Kind::Time)(s)
}

/// A plain number (Mach, load factor, throttle): finite, or refused as not finite.
pub fn number(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        Ok(_) => Err(format!("'{s}' is not a finite number")),
        Err(_) => Err(format!("'{s}' is not a number")),
    }
}

/// The atmosphere as people read it (`US 1976`) and as `--atmosphere` and JSON name it
/// (`us1976`).
pub fn atmosphere_names(atmosphere: Atmosphere) -> (&'static str, &'static str) {
    match atmosphere {
        Atmosphere::Us1976 => ("US 1976", "us1976"),
        Atmosphere::StevensLewis => ("Stevens & Lewis", "stevens-lewis"),
    }
}

/// The `--help` of `--input` (simulate, response): the shapes and their arguments, as
/// `sixdof::simulate::inputs` reads them.
pub const INPUT_HELP: &str = "\
A control input added to the initial controls, CONTROL:SHAPE:ARGS; may be given more than \
once. CONTROL is elevator, aileron, rudder or throttle (de, da, dr, dt), or a further \
control the aircraft declares (flaps). Amplitudes are angles (bare numbers are degrees) \
or, for the throttle and other fractions, a fraction; for a length or a speed (a control \
law's command) a length (100ft) or a speed (5kt); times take a unit (bare numbers are \
seconds).
  step:AMPLITUDE:START            AMPLITUDE from START on
  pulse:AMPLITUDE:START:WIDTH     AMPLITUDE for WIDTH
  doublet:AMPLITUDE:START:WIDTH   +AMPLITUDE for WIDTH, then -AMPLITUDE for WIDTH
  ramp:AMPLITUDE:START:DURATION   rises linearly to AMPLITUDE over DURATION, then holds
  sine:AMPLITUDE:PERIOD[:START]   AMPLITUDE sin(2 pi (t - START) / PERIOD) from START
  table:FILE[:deg|rad]            a CSV of time,value (s, and 0..1 for the throttle; for
                                  a surface the unit given, or the header's, e.g.
                                  `time,elevator (deg)`, else rad), interpolated linearly
                                  and held at the ends
Example: elevator:doublet:2deg:1s:1s";

/// The options of [`AircraftArgs`] and [`ConditionArgs`], which a derivatives file
/// (`--derivatives`) replaces: given with it, they are refused, never ignored.
pub const AIRCRAFT_AND_CONDITION: [&str; 15] = [
    "aircraft",
    "xcg",
    "atmosphere",
    "set",
    "altitude",
    "speed",
    "mach",
    "gamma",
    "bank",
    "turn_rate",
    "load_factor",
    "sideslip",
    "pull_up_rate",
    "pull_up",
    "roll_rate",
];

/// `--aircraft NAME|FILE`, the atmosphere, and the settings of the aircraft's
/// parameters and held controls.
#[derive(Args, Debug, Clone)]
pub struct AircraftArgs {
    /// A built-in aircraft (see `sixdof aircraft list`) or the path of an aircraft file.
    #[arg(long, short, default_value = builtin::DEFAULT)]
    pub aircraft: String,
    /// CG position as a fraction of the mean chord, for an aircraft whose model has the
    /// parameter `xcg` (the f16: default 0.35, the data's); the same as `--set xcg=X`.
    /// `sixdof sweep` also takes a range START..END:COUNT.
    #[arg(long, allow_hyphen_values = true)]
    pub xcg: Option<String>,
    /// The atmosphere, `us1976` (default) or `stevens-lewis` (the exponential fit
    /// Stevens & Lewis publish with their F-16).
    #[arg(long, value_enum)]
    pub atmosphere: Option<AtmosphereArg>,
    /// NAME=VALUE: a parameter of the aircraft's model (`xcg=0.3`), or where trim holds a
    /// control without a role (`flaps=20deg`: angles with a unit or in degrees, fractions
    /// as numbers, lengths and speeds with a unit or in m and m/s); may be given more than
    /// once. `sixdof aircraft show` lists both.
    #[arg(long = "set", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
    /// For a JSBSim aircraft file: the JSBSim root directory whose `engine/` and
    /// `systems/` hold its engine, thruster and system files (by default `../../engine`
    /// and `../../systems` from the aircraft file, as JSBSim finds them).
    #[arg(long, value_name = "DIR")]
    pub jsbsim_root: Option<std::path::PathBuf>,
}

#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum AtmosphereArg {
    /// U.S. Standard Atmosphere 1976.
    Us1976,
    /// The exponential fit Stevens & Lewis publish with the F-16 model.
    StevensLewis,
}

impl AircraftArgs {
    /// `--xcg` as one value, if it is one.
    pub fn xcg_value(&self) -> Result<Option<f64>> {
        match &self.xcg {
            None => Ok(None),
            Some(text) if text.contains("..") => Ok(None),
            Some(text) => text.trim().parse::<f64>().map(Some).map_err(|_| {
                anyhow::anyhow!("--xcg takes a fraction of the chord, such as 0.30; got '{text}'")
            }),
        }
    }

    pub fn load(&self) -> Result<Aircraft> {
        if let Some(text) = self.xcg.as_ref().filter(|t| t.contains("..")) {
            bail!("--xcg {text}: a range of CG positions is for `sixdof sweep`");
        }
        self.load_base()
    }

    /// The aircraft with the atmosphere and settings applied, a range of `--xcg` left for
    /// the caller (a sweep) to apply.
    pub fn load_base(&self) -> Result<Aircraft> {
        let mut aircraft = match &self.jsbsim_root {
            None => builtin::load(&self.aircraft)?,
            Some(root) => {
                let path = std::path::Path::new(&self.aircraft);
                if !sixdof::jsbsim::is_jsbsim_file(path) {
                    bail!(
                        "--jsbsim-root is for a JSBSim aircraft file (.xml), not '{}'",
                        self.aircraft
                    );
                }
                sixdof::jsbsim::load_with(path, Some(root))?
            }
        };
        if let Some(atmosphere) = self.atmosphere {
            aircraft.environment.atmosphere = match atmosphere {
                AtmosphereArg::Us1976 => Atmosphere::Us1976,
                AtmosphereArg::StevensLewis => Atmosphere::StevensLewis,
            };
        }
        if let Some(xcg) = self.xcg_value()? {
            aircraft.set("xcg", xcg).context("--xcg")?;
        }
        for text in &self.set {
            let (name, value) = setting(&aircraft, text)?;
            aircraft
                .set(&name, value)
                .with_context(|| format!("--set {text}"))?;
        }
        Ok(aircraft)
    }
}

/// `NAME=VALUE` read for the aircraft: a control's position in its unit (an angle with
/// any angle unit, bare degrees; a length or speed with its unit, bare SI; a fraction as a
/// number), a parameter as a number.
fn setting(aircraft: &Aircraft, text: &str) -> Result<(String, f64)> {
    let Some((name, value)) = text.split_once('=') else {
        bail!("--set {text}: give NAME=VALUE, such as flaps=20deg or xcg=0.3");
    };
    let (name, value) = (name.trim(), value.trim());
    if let Some(error) = aircraft.unknown_setting(name) {
        bail!("--set {text}: {error}");
    }
    let parsed = match aircraft.controls.get(name).ok().and_then(|d| d.unit.kind()) {
        Some(kind) => sixdof::units::parse(value, kind).map_err(|e| e.to_string()),
        None => number(value),
    };
    let value = parsed
        .map_err(anyhow::Error::msg)
        .with_context(|| format!("--set {text}"))?;
    Ok((name.to_string(), value))
}

/// The flight condition: where, how fast, and which steady condition.
#[derive(Args, Debug, Clone, Default)]
pub struct ConditionArgs {
    /// Altitude (default: the aircraft's reference condition), e.g. 3000m, 10000ft.
    #[arg(long, value_parser = length, allow_hyphen_values = true)]
    pub altitude: Option<f64>,
    /// True airspeed (default: the reference condition), e.g. 120m/s, 250kt.
    #[arg(long, value_parser = speed, allow_hyphen_values = true, conflicts_with = "mach")]
    pub speed: Option<f64>,
    /// Mach number, instead of --speed.
    #[arg(long, value_parser = number, allow_hyphen_values = true)]
    pub mach: Option<f64>,
    /// Flight-path angle, positive climbing, e.g. 3deg (bare numbers are degrees).
    #[arg(long, value_parser = angle, default_value = "0", allow_hyphen_values = true)]
    pub gamma: f64,
    /// Steady turn at this roll angle (Euler phi), e.g. 30deg.
    #[arg(long, value_parser = angle, allow_hyphen_values = true, group = "turn")]
    pub bank: Option<f64>,
    /// Steady turn at this turn rate, e.g. 3deg/s (positive to the right).
    #[arg(long, value_parser = angular_rate, allow_hyphen_values = true, group = "turn")]
    pub turn_rate: Option<f64>,
    /// Steady turn (or, with --pull-up, pull-up) at this normal load factor.
    #[arg(long, value_parser = number, allow_hyphen_values = true, group = "turn")]
    pub load_factor: Option<f64>,
    /// Sideslip rule of a turn: `zero` (coordinated), `ball` (zero lateral
    /// acceleration) or an angle such as 2deg.
    #[arg(long, default_value = "zero", allow_hyphen_values = true)]
    pub sideslip: String,
    /// Steady pull-up at this pitch rate, e.g. 5deg/s.
    #[arg(long, value_parser = angular_rate, allow_hyphen_values = true, conflicts_with_all = ["bank", "turn_rate", "roll_rate"])]
    pub pull_up_rate: Option<f64>,
    /// With --load-factor: a pull-up, not a turn.
    #[arg(long, requires = "load_factor", conflicts_with_all = ["pull_up_rate", "roll_rate"])]
    pub pull_up: bool,
    /// Steady roll at this roll rate, e.g. 20deg/s.
    #[arg(long, value_parser = angular_rate, allow_hyphen_values = true, conflicts_with_all = ["bank", "turn_rate", "load_factor"])]
    pub roll_rate: Option<f64>,
}

impl ConditionArgs {
    /// The trim specification these options describe, for this aircraft.
    pub fn spec(&self, aircraft: &Aircraft) -> Result<TrimSpec> {
        let sideslip = match self.sideslip.as_str() {
            "zero" | "0" => Sideslip::Zero,
            "ball" => Sideslip::ZeroLateralAcceleration,
            text => Sideslip::Given(
                angle(text)
                    .map_err(anyhow::Error::msg)
                    .context("--sideslip takes zero, ball or an angle")?,
            ),
        };
        let request = Request {
            altitude: self.altitude,
            speed: self.speed,
            mach: self.mach,
            gamma: self.gamma,
            bank: self.bank,
            turn_rate: self.turn_rate,
            load_factor: self.load_factor,
            sideslip,
            pull_up_rate: self.pull_up_rate,
            pull_up: self.pull_up,
            roll_rate: self.roll_rate,
        };
        request.spec(aircraft).map_err(|e| match e.quantity {
            Some(q) => anyhow::anyhow!("--{}: {}", q.replace('_', "-"), e.message),
            None => anyhow::Error::msg(e.message),
        })
    }
}

/// The handling-quality rating: MIL-F-8785C class and flight-phase category.
#[derive(Args, Debug, Clone, Default)]
pub struct HandlingArgs {
    /// MIL-F-8785C aircraft class: I, II-L, II-C, III or IV (default: the aircraft file's).
    #[arg(long)]
    pub class: Option<String>,
    /// Flight-phase category: A (precision), B (cruise, the default) or C (terminal).
    #[arg(long, default_value = "B")]
    pub category: String,
}

impl HandlingArgs {
    pub fn options(&self) -> Result<sixdof::analysis::AnalysisOptions> {
        use sixdof::modes::handling::{AircraftClass, Category};
        let class = match &self.class {
            None => None,
            Some(text) => Some(AircraftClass::parse(text).with_context(|| {
                format!("--class '{text}' is not a MIL-F-8785C class (I, II-L, II-C, III or IV)")
            })?),
        };
        let category = Category::parse(&self.category).with_context(|| {
            format!(
                "--category '{}' is not a flight-phase category (A, B or C)",
                self.category
            )
        })?;
        Ok(sixdof::analysis::AnalysisOptions { class, category })
    }
}
