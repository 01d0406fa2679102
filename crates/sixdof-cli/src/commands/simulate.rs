//! `sixdof simulate`: a time history of the nonlinear equations of motion.

use std::io::Write;
use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use serde_json::json;
use sixdof::aircraft::{Aerodynamics, ControlRole};
use sixdof::frames::{air_angles, wind_to_body};
use sixdof::simulate::inputs::{table_unit, InputError, UnitSource};
use sixdof::simulate::stiffness::{
    fastest_rate, rk4_step_refusal, unstable_roots, RK4_STABILITY_LIMIT,
};
use sixdof::simulate::{
    default_ground, simulate_in, Input, Method, Options, Sample, TimeHistory, Tolerances,
};
use sixdof::state::{CONTROL_NAMES, STATE_NAMES};
use sixdof::trim::{EarthFrame, TrimPoint, TrimSpec};
use sixdof::world::{
    Gust, GustAxis, Intensity, Turbulence, TurbulenceModel, Wind, WindProfile, World,
};
use sixdof::{Aircraft, Controls, State};

use super::earth::{self, CsvColumns, EarthArgs};
use crate::args::{angle, angular_rate, length, speed, time, AircraftArgs, ConditionArgs};
use crate::{plot, report};

#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// Read the options from a scenario file (TOML; docs/scenario.md): its keys are these
    /// options, in sections. Options given beside it replace the file's.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    /// Start from the trim of the condition options (--gamma, --bank, --turn-rate, ...),
    /// the default (but see --untrimmed). From a trim each start option given is added to
    /// the trimmed state: --p, --q, --r, --beta, --psi, --speed-offset, --north, --east,
    /// and, with --trim given explicitly, --alpha, --theta and --phi.
    #[arg(long, conflicts_with = "untrimmed")]
    pub trim: bool,
    /// Start untrimmed, from the state the start options give (--alpha, --beta, --theta,
    /// --phi, --psi, --p, --q, --r, --north, --east) at the condition's altitude and
    /// speed, with --elevator and --throttle. Without --trim, any of --alpha, --theta,
    /// --phi or --elevator, a zero speed (a trim needs airflow) or an aircraft without
    /// aerodynamics imply it.
    #[arg(long)]
    pub untrimmed: bool,
    #[command(flatten)]
    pub condition: ConditionArgs,
    /// Angle of attack. Untrimmed: the initial value (default 0); with --trim: added to
    /// the trim's, at the trim's pitch angle (a vertical gust's step in alpha).
    #[arg(long, value_parser = angle, allow_hyphen_values = true)]
    pub alpha: Option<f64>,
    /// Sideslip angle. Untrimmed: the initial value (default 0), the velocity
    /// u = V cos(alpha) cos(beta), v = V sin(beta), w = V sin(alpha) cos(beta); from a
    /// trim: added to the trim's.
    #[arg(long, value_parser = angle, allow_hyphen_values = true)]
    pub beta: Option<f64>,
    /// Pitch angle. Untrimmed: the initial value (default: alpha, so level flight); with
    /// --trim: added to the trim's.
    #[arg(long, value_parser = angle, allow_hyphen_values = true)]
    pub theta: Option<f64>,
    /// Roll angle. Untrimmed: the initial value (default 0); with --trim: added to the
    /// trim's.
    #[arg(long, value_parser = angle, allow_hyphen_values = true)]
    pub phi: Option<f64>,
    /// Heading. Untrimmed: the initial value; from a trim: added to the trim's (0).
    #[arg(long, value_parser = angle, allow_hyphen_values = true, default_value = "0")]
    pub psi: f64,
    /// Body roll rate, e.g. 10deg/s. Untrimmed: the initial value (default 0); from a
    /// trim: added to the trim's.
    #[arg(long, value_parser = angular_rate, allow_hyphen_values = true)]
    pub p: Option<f64>,
    /// Body pitch rate, e.g. 2deg/s. Untrimmed: the initial value (default 0); from a
    /// trim: added to the trim's (a pitch-rate kick excites the short period).
    #[arg(long, value_parser = angular_rate, allow_hyphen_values = true)]
    pub q: Option<f64>,
    /// Body yaw rate, e.g. 5deg/s. Untrimmed: the initial value (default 0); from a trim:
    /// added to the trim's.
    #[arg(long, value_parser = angular_rate, allow_hyphen_values = true)]
    pub r: Option<f64>,
    /// From a trim: an airspeed added to the trim's at its alpha and beta, e.g. 2m/s (a
    /// speed change excites the phugoid). --speed is the trim's own airspeed.
    #[arg(long, value_parser = speed, allow_hyphen_values = true)]
    pub speed_offset: Option<f64>,
    /// Initial position north of the origin, e.g. 100m (default 0; from a trim, added to
    /// the trim's, 0).
    #[arg(long, value_parser = length, allow_hyphen_values = true, default_value = "0")]
    pub north: f64,
    /// Initial position east of the origin, e.g. -50m (default 0; from a trim, added to
    /// the trim's, 0).
    #[arg(long, value_parser = length, allow_hyphen_values = true, default_value = "0")]
    pub east: f64,
    /// Throttle, 0..1. Untrimmed start: the initial throttle (default 0.5, or none for an
    /// aircraft without a throttle). Trimmed
    /// start: the throttle held while the trim solves the flight-path angle (a steady
    /// glide or climb at that throttle).
    #[arg(long, value_parser = crate::args::number, allow_hyphen_values = true)]
    pub throttle: Option<f64>,
    /// Untrimmed start: initial elevator (default 0), an angle (bare numbers are
    /// degrees), or a fraction where the aircraft's elevator is a normalized command
    /// (a JSBSim flight control system's stick).
    #[arg(long, allow_hyphen_values = true)]
    pub elevator: Option<String>,
    /// Length of the simulation, e.g. 60s.
    #[arg(long, value_parser = time, default_value = "60s")]
    pub duration: f64,
    /// Output step, and the step of RK4, e.g. 0.01s.
    #[arg(long, value_parser = time, default_value = "0.01s")]
    pub dt: f64,
    /// Integration method.
    #[arg(long, value_enum, default_value_t = MethodArg::Rk4)]
    pub method: MethodArg,
    /// A control input added to the initial controls, CONTROL:SHAPE:ARGS, e.g.
    /// elevator:doublet:2deg:1s:1s (shapes: step, pulse, doublet, ramp, sine, table).
    /// May be given more than once.
    #[arg(long = "input", allow_hyphen_values = true, long_help = crate::args::INPUT_HELP)]
    pub inputs: Vec<InputArg>,
    /// Elevation of the ground, where the run stops, e.g. 300m, or `none`. Default: sea
    /// level under a start above it, none under a start at or below sea level (a
    /// sea-level reference condition is flight in sea-level air).
    #[arg(long, allow_hyphen_values = true)]
    pub ground_elevation: Option<String>,
    #[command(flatten)]
    pub air: Box<WindArgs>,
    #[command(flatten)]
    pub earth: Box<EarthArgs>,
    /// Write the time history here: every state, the controls, alpha, beta, airspeed,
    /// Mach, dynamic pressure and load factor (SI units, radians).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Draw the time history (FILE.png or FILE.svg).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print a JSON summary instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// The motion of the air: a steady wind or one varying with altitude, and gusts.
#[derive(Args, Debug)]
pub struct WindArgs {
    /// A steady wind FROM@SPEED: the true direction it blows from (deg by default) and its
    /// speed with a unit, e.g. 270deg@20ft/s (from the west, blowing east), 90@15kt. The
    /// start (the trim, or --speed) is relative to the air.
    #[arg(long, value_parser = wind_arg, conflicts_with = "wind_at", value_name = "FROM@SPEED")]
    pub wind: Option<[f64; 3]>,
    /// A point of a wind varying with altitude, ALT:FROM@SPEED, e.g. 0ft:270@20ft/s: the
    /// wind is linear in altitude between the points given and held beyond the highest and
    /// lowest. Give it once per altitude.
    #[arg(long = "wind-at", value_parser = wind_at_arg, value_name = "ALT:FROM@SPEED")]
    pub wind_at: Vec<(f64, [f64; 3])>,
    /// A discrete 1-cosine gust (MIL-F-8785C), AXIS:start=T:duration=T:amplitude=SPEED,
    /// e.g. w:start=1s:duration=2s:amplitude=5m/s: the air's speed along AXIS rises as
    /// (A/2)(1 - cos(2 pi (t - start)/duration)) to A at the middle and back to 0. AXIS is
    /// a body axis, u, v or w, or north, east or down; like the wind, the air moves towards
    /// +AXIS (a w gust pushes the nose down: an up-gust has a negative amplitude). May be
    /// given more than once.
    #[arg(long = "gust", value_parser = gust_arg, allow_hyphen_values = true, value_name = "AXIS:start=T:duration=T:amplitude=SPEED")]
    pub gusts: Vec<Gust>,
    /// Continuous turbulence: light, moderate or severe (MIL-F-8785C: the wind at 20 ft
    /// below 1000 ft, the probability-of-exceedance curves 1e-2, 1e-3 and 1e-5 above 2000
    /// ft), or one RMS intensity for every axis and height, e.g. 1.5m/s.
    #[arg(long, value_parser = intensity_arg, allow_hyphen_values = true, value_name = "light|moderate|severe|SPEED")]
    pub turbulence: Option<Intensity>,
    /// The form of the turbulence's spectra.
    #[arg(long, value_enum, default_value_t = TurbulenceModelArg::Dryden, requires = "turbulence")]
    pub turbulence_model: TurbulenceModelArg,
    /// The seed of the turbulence's noise: the same seed gives the same turbulence at any
    /// --dt that divides 0.01 s.
    #[arg(long, default_value_t = 1, requires = "turbulence")]
    pub seed: u64,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum TurbulenceModelArg {
    /// Dryden's rational spectra, exact filters.
    Dryden,
    /// Von Karman's spectra, through rational filters within 5 % of them.
    VonKarman,
}

/// A turbulence intensity: a severity or an RMS speed.
pub(crate) fn intensity_arg(text: &str) -> Result<Intensity, String> {
    match text.trim() {
        "light" => Ok(Intensity::Light),
        "moderate" => Ok(Intensity::Moderate),
        "severe" => Ok(Intensity::Severe),
        other => match speed(other) {
            Ok(sigma) if sigma >= 0.0 => Ok(Intensity::Sigma(sigma)),
            Ok(sigma) => Err(format!("an RMS intensity of {sigma} m/s is negative")),
            Err(_) => Err(format!(
                "'{other}' is not light, moderate, severe or an RMS speed such as 1.5m/s"
            )),
        },
    }
}

/// An `--input` as given and as read: on one of the four controls with a role at
/// once, on another control once the aircraft is known ([`InputArg::resolve`]).
#[derive(Debug, Clone)]
pub struct InputArg {
    /// The text on the command line.
    pub text: String,
    /// The input it describes, where its control has a role.
    input: Option<Input>,
}

impl std::str::FromStr for InputArg {
    type Err = InputError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let control = text.split(':').next().unwrap_or("").trim();
        let standard = [
            "elevator", "aileron", "rudder", "throttle", "de", "da", "dr", "dt",
        ];
        Ok(Self {
            text: text.to_string(),
            input: match standard.contains(&control) {
                true => Some(text.parse()?),
                false => None,
            },
        })
    }
}

impl InputArg {
    /// The input on the aircraft's controls.
    pub fn resolve(&self, aircraft: &Aircraft) -> Result<Input> {
        match &self.input {
            Some(input) => {
                let slot = input.control.index();
                if !aircraft.controls.defs().iter().any(|d| d.slot() == slot) {
                    bail!(
                        "--input {}: {} has no {}",
                        self.text,
                        aircraft.name,
                        input.control.name()
                    );
                }
                // Read again in the unit the aircraft gives the control (a flight control
                // system's stick command is a fraction, not an angle).
                Ok(Input::parse_for(&self.text, &aircraft.controls)
                    .with_context(|| format!("--input for {}", aircraft.name))?)
            }
            None => Ok(Input::parse_for(&self.text, &aircraft.controls)
                .with_context(|| format!("--input for {}", aircraft.name))?),
        }
    }
}

/// Every `--input` on the aircraft's controls.
pub fn resolve_inputs(args: &[InputArg], aircraft: &Aircraft) -> Result<Vec<Input>> {
    args.iter().map(|a| a.resolve(aircraft)).collect()
}

/// A wind FROM@SPEED as north-east-down components, m/s: `-speed [cos from, sin from, 0]`.
fn wind_arg(text: &str) -> Result<[f64; 3], String> {
    let Some((from, speed)) = text.split_once('@') else {
        return Err(format!(
            "'{text}' is not FROM@SPEED: give the direction the wind blows from and its speed, e.g. 270deg@20ft/s"
        ));
    };
    let from = crate::args::angle(from).map_err(|e| format!("the direction: {e}"))?;
    let speed = crate::args::speed(speed).map_err(|e| format!("the speed: {e}"))?;
    if speed < 0.0 {
        return Err(format!("the speed must not be negative, got {speed} m/s"));
    }
    let Wind::Steady(w) = Wind::from_direction(from, speed) else {
        unreachable!("Wind::from_direction gives a steady wind")
    };
    Ok(w)
}

/// A point ALT:FROM@SPEED of a wind profile: the altitude (m) and the wind there
/// (north-east-down, m/s).
fn wind_at_arg(text: &str) -> Result<(f64, [f64; 3]), String> {
    let Some((altitude, wind)) = text.split_once(':') else {
        return Err(format!(
            "'{text}' is not ALT:FROM@SPEED, e.g. 1000ft:270deg@20ft/s"
        ));
    };
    let altitude = length(altitude).map_err(|e| format!("the altitude: {e}"))?;
    Ok((altitude, wind_arg(wind)?))
}

/// A gust AXIS:start=T:duration=T:amplitude=SPEED.
fn gust_arg(text: &str) -> Result<Gust, String> {
    let form =
        "AXIS:start=T:duration=T:amplitude=SPEED, e.g. w:start=1s:duration=2s:amplitude=5m/s";
    let mut parts = text.split(':').map(str::trim);
    let axis = match parts.next().unwrap_or("") {
        "u" => GustAxis::BodyX,
        "v" => GustAxis::BodyY,
        "w" => GustAxis::BodyZ,
        "north" => GustAxis::North,
        "east" => GustAxis::East,
        "down" => GustAxis::Down,
        other => {
            return Err(format!(
                "'{other}' is not a gust axis (u, v, w, north, east or down): give {form}"
            ))
        }
    };
    let (mut start, mut duration, mut amplitude) = (None, None, None);
    for part in parts {
        let Some((key, value)) = part.split_once('=') else {
            return Err(format!("'{part}' is not KEY=VALUE: give {form}"));
        };
        let (slot, value) = match key.trim() {
            "start" => (&mut start, time(value)),
            "duration" => (&mut duration, time(value)),
            "amplitude" => (&mut amplitude, speed(value)),
            other => {
                return Err(format!(
                    "'{other}' is not start, duration or amplitude: give {form}"
                ))
            }
        };
        if slot.is_some() {
            return Err(format!("{key} is given twice"));
        }
        *slot = Some(value.map_err(|e| format!("{key}: {e}"))?);
    }
    let (Some(start), Some(duration), Some(amplitude)) = (start, duration, amplitude) else {
        return Err(format!(
            "a gust needs start, duration and amplitude: give {form}"
        ));
    };
    Gust::new(axis, start, duration, amplitude).map_err(|e| e.to_string())
}

/// The world of a run over the ground at `ground` (m, or none: sea level for the
/// turbulence's height): the aircraft's gravity and atmosphere, the wind of --wind or
/// --wind-at, the gusts of --gust and the turbulence of --turbulence; with a sentence for
/// each of them.
fn world_of(
    aircraft: &Aircraft,
    args: &SimulateArgs,
    ground: Option<f64>,
) -> Result<(World, Vec<String>)> {
    let mut texts = Vec::new();
    let speed_from = |w: &[f64; 3]| {
        let speed = w[0].hypot(w[1]);
        let from = (-w[1]).atan2(-w[0]).to_degrees().rem_euclid(360.0);
        format!("from {from:.1} deg at {speed:.2} m/s")
    };
    let wind = if let Some(w) = args.air.wind {
        texts.push(format!("wind {}", speed_from(&w)));
        Wind::Steady(w)
    } else if !args.air.wind_at.is_empty() {
        let mut points = args.air.wind_at.clone();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        if let Some(pair) = points.windows(2).find(|p| p[0].0 == p[1].0) {
            bail!(
                "--wind-at is given twice at {} m: give one wind per altitude",
                pair[0].0
            );
        }
        let profile = WindProfile::new(&points).context("--wind-at")?;
        let at: Vec<String> = points
            .iter()
            .map(|(h, w)| format!("{} at {h:.0} m", speed_from(w)))
            .collect();
        texts.push(format!(
            "wind varying with altitude: {} (linear between, held beyond)",
            at.join(", ")
        ));
        Wind::Profile(profile)
    } else {
        Wind::Calm
    };
    texts.extend(args.air.gusts.iter().map(|g| g.to_string()));
    let mut world = aircraft
        .world()
        .with_wind(wind)
        .with_gusts(args.air.gusts.clone());
    if let Some(intensity) = args.air.turbulence {
        let (model, name) = match args.air.turbulence_model {
            TurbulenceModelArg::Dryden => (TurbulenceModel::Dryden, "Dryden"),
            TurbulenceModelArg::VonKarman => (TurbulenceModel::VonKarman, "von Karman"),
        };
        let turbulence = Turbulence::new(model, intensity, args.air.seed)
            .and_then(|t| t.over_ground(ground.unwrap_or(0.0)))
            .context("--turbulence")?;
        let strength = match intensity {
            Intensity::Light => "light".to_string(),
            Intensity::Moderate => "moderate".to_string(),
            Intensity::Severe => "severe".to_string(),
            Intensity::Sigma(sigma) => format!("RMS {sigma:.2} m/s"),
        };
        texts.push(format!(
            "{name} turbulence, {strength} (MIL-F-8785C), seed {}",
            args.air.seed
        ));
        world = world.with_turbulence(turbulence);
    }
    Ok((world, texts))
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum MethodArg {
    /// Classical Runge-Kutta 4, fixed step --dt.
    Rk4,
    /// Dormand-Prince 5(4), adaptive (relative and absolute tolerance 1e-9).
    Dp45,
}

pub fn run(args: SimulateArgs) -> Result<()> {
    let aircraft = args.aircraft.load()?;
    // On a round Earth the flat-Earth checks of the start see the gravity felt at it.
    let planet = args.earth.world(World::default(), args.north, args.east)?;
    let altitude = args
        .condition
        .altitude
        .unwrap_or(aircraft.reference.altitude);
    let aircraft = earth::with_local_gravity(aircraft, &planet, altitude);
    let inputs = resolve_inputs(&args.inputs, &aircraft)?;
    let Start {
        state: initial,
        controls,
        text: start,
        trim: trimmed,
        inertial_rates,
    } = initial_state(&aircraft, &args, &planet)?;
    let ground = match args.ground_elevation.as_deref() {
        None => default_ground(initial.altitude),
        Some("none") => None,
        Some(text) => Some(
            length(text)
                .map_err(anyhow::Error::msg)
                .context("--ground-elevation takes an elevation such as 300m, or none")?,
        ),
    };
    let method = match args.method {
        MethodArg::Rk4 => Method::Rk4,
        MethodArg::Dp45 => Method::DormandPrince(Tolerances::default()),
    };
    if method == Method::Rk4 {
        if let Some(refusal) =
            rk4_step_refusal(fastest_rate(&aircraft, &initial, &controls), args.dt)
        {
            bail!("{refusal}");
        }
    }
    if let Some(point) = &trimmed {
        warn_unstable(&aircraft, point, args.duration);
    }
    let options = Options {
        duration: args.duration,
        dt: args.dt,
        method,
        inputs: inputs.clone(),
    };
    let (world, world_texts) = world_of(&aircraft, &args, ground)?;
    let world = args.earth.world(world, args.north, args.east)?;
    let earth_text = args.earth.text(inertial_rates);
    if let (Method::Rk4, Some(turbulence)) = (method, &world.turbulence) {
        let (airspeed, _, _) = air_angles(initial.u, initial.v, initial.w);
        let fastest = turbulence.fastest_rate(airspeed, initial.altitude);
        if fastest * args.dt > RK4_STABILITY_LIMIT {
            bail!(
                "--turbulence: its fastest filter, |lambda| = {fastest:.2} 1/s at the start \
                 (its scale lengths shrink near the ground), is beyond RK4's stability at dt \
                 = {} s: use dt below {:.4} s",
                args.dt,
                RK4_STABILITY_LIMIT / fastest
            );
        }
    }
    // The start is relative to the air; the simulation's state is relative to the Earth.
    // The start is relative to the air; the simulation's state is relative to the Earth,
    // over a round one its rates relative to inertial space.
    let initial = world.earth_relative(0.0, &initial);
    // A round-Earth trim's rates are inertial already (a perturbation is the same in any
    // frame).
    let initial = if inertial_rates {
        initial
    } else {
        earth::inertial_start(&world, &initial, args.earth.rates_frame())?
    };
    let history = simulate_in(&aircraft, &world, &initial, &controls, &options, ground)?;
    match (&args.csv, args.earth.csv_columns) {
        (Some(path), CsvColumns::Nesc) => earth::write_nesc_csv(&world, &history, path)?,
        (Some(path), CsvColumns::Sixdof) => write_csv(&aircraft, &history, path)?,
        (None, _) => {}
    }
    if let Some(path) = &args.plot {
        let title = format!("{}: {}", aircraft.name, start);
        plot::time_history(path, &title, &history)?;
    }
    let tables = table_units(&aircraft, &args.inputs, &inputs)?;
    if args.json {
        crate::emit_json(&summary_json(
            &aircraft,
            &history,
            &args,
            &start,
            ground,
            &tables,
            &world_texts,
            earth_text.as_deref(),
        ))?;
    } else {
        let notes: Vec<String> = earth_text
            .iter()
            .chain(&world_texts)
            .chain(&tables)
            .cloned()
            .collect();
        crate::emit(&summary_table(&aircraft, &history, &args, &start, &notes))?;
    }
    for warning in &history.warnings {
        eprintln!("warning: {warning}");
    }
    match &history.stop {
        Some(stop) if stop.is_failure() => bail!("{stop}"),
        Some(stop) => eprintln!("note: the run ended early: {stop}"),
        None => {}
    }
    Ok(())
}

/// Warns, before a run of `duration` s from a trim, of each unstable root of the trim's
/// linearization that at least doubles a disturbance within the run.
pub fn warn_unstable(aircraft: &Aircraft, point: &TrimPoint, duration: f64) {
    for root in unstable_roots(aircraft, &point.state, &point.controls) {
        if root.time_to_double < duration {
            eprintln!("warning: {root}");
        }
    }
}

/// The unit each table input's values are read in, as a sentence.
fn table_units(aircraft: &Aircraft, args: &[InputArg], inputs: &[Input]) -> Result<Vec<String>> {
    let mut out = Vec::new();
    for (arg, input) in args.iter().zip(inputs) {
        let parts: Vec<&str> = arg.text.split(':').map(str::trim).collect();
        let Some(kind) = input.control.unit_on(Some(&aircraft.controls)).kind() else {
            continue;
        };
        if parts.get(1) != Some(&"table") {
            continue;
        }
        let (scale, source) = table_unit(
            Some(kind),
            std::path::Path::new(parts[2]),
            parts.get(3).copied(),
        )
        .map_err(anyhow::Error::msg)?;
        let unit = kind.unit_of(scale);
        let why = match source {
            UnitSource::Given => "as the input gives",
            UnitSource::Header => "as the file's header names",
            UnitSource::Default => {
                "by default: name the unit in the header, e.g. `time,elevator (deg)`, or as table:FILE:deg"
            }
        };
        out.push(format!("input {}: values in {unit}, {why}", arg.text));
    }
    Ok(out)
}

/// Where a run starts.
struct Start {
    state: State<f64>,
    controls: Controls<f64>,
    /// A phrase saying where the start came from.
    text: String,
    /// The trim point of a trimmed start.
    trim: Option<TrimPoint>,
    /// Whether the rates are relative to inertial space already: those of a trim over a
    /// round Earth (the rates that hold its attitude in the local frame).
    inertial_rates: bool,
}

/// `--elevator`, read in the unit of the aircraft's elevator.
fn elevator_position(aircraft: &Aircraft, text: &str) -> Result<f64> {
    let unit = aircraft
        .controls
        .role(ControlRole::Elevator)
        .map_or(sixdof::aircraft::ControlUnit::Angle, |d| d.unit);
    match unit.kind() {
        Some(kind) => {
            sixdof::units::parse(text, kind).map_err(|e| anyhow::anyhow!("--elevator: {e}"))
        }
        None => crate::args::number(text).map_err(|e| anyhow::anyhow!("--elevator: {e}")),
    }
}

/// The start of a run: a trim (over the round Earth of `planet`, at its start, where it
/// is one), perturbed by the start options, or the untrimmed state they give.
fn initial_state(aircraft: &Aircraft, args: &SimulateArgs, planet: &World) -> Result<Start> {
    let spec = args.condition.spec(aircraft)?;
    let untrimmed_options = args.alpha.is_some()
        || args.theta.is_some()
        || args.phi.is_some()
        || args.elevator.is_some();
    let no_aerodynamics = aircraft.aerodynamics == Aerodynamics::None;
    let at_rest = spec.airspeed == 0.0;
    if args.trim {
        if at_rest {
            bail!(
                "--speed 0 with --trim: a trim needs airflow; leave out --trim (or give \
                 --untrimmed) to start at rest"
            );
        }
        if args.elevator.is_some() {
            bail!("--elevator sets an untrimmed start: leave it out with --trim (an --input moves the elevator from the trim)");
        }
    }
    let trimmed = args.trim || !(args.untrimmed || untrimmed_options || at_rest || no_aerodynamics);
    if trimmed {
        return trimmed_start(aircraft, args, &spec, planet);
    }
    if args.speed_offset.is_some() {
        bail!("--speed-offset is added to a trim's airspeed: an untrimmed start takes --speed");
    }
    let c = &args.condition;
    if c.bank.is_some()
        || c.turn_rate.is_some()
        || c.load_factor.is_some()
        || c.pull_up_rate.is_some()
        || c.roll_rate.is_some()
        || c.gamma != 0.0
    {
        let (why, remedy) = if args.untrimmed {
            (
                "--untrimmed gives",
                "leave them out, or leave out --untrimmed",
            )
        } else if untrimmed_options {
            (
                "--alpha, --theta, --phi or --elevator give",
                "leave them out, or give --trim to add --alpha, --theta and --phi to the trim",
            )
        } else if no_aerodynamics {
            ("an aircraft without aerodynamics has", "leave them out")
        } else {
            (
                "a zero speed gives",
                "leave them out, or give a speed (a trim needs airflow)",
            )
        };
        bail!("the condition options (--gamma, --bank, --turn-rate, --load-factor, --pull-up-rate, --roll-rate) describe a trim, and {why} an untrimmed start: {remedy}");
    }
    let alpha = args.alpha.unwrap_or(0.0);
    let beta = args.beta.unwrap_or(0.0);
    let [u, v, w] = wind_to_body(alpha, beta, &[spec.airspeed, 0.0, 0.0]);
    let state = State {
        u,
        v,
        w,
        p: args.p.unwrap_or(0.0),
        q: args.q.unwrap_or(0.0),
        r: args.r.unwrap_or(0.0),
        theta: args.theta.unwrap_or(alpha),
        phi: args.phi.unwrap_or(0.0),
        psi: args.psi,
        north: args.north,
        east: args.east,
        altitude: spec.altitude,
        ..State::zero()
    };
    let has = |role: ControlRole| aircraft.controls.role(role).is_some();
    for (given, role, option) in [
        (args.elevator.is_some(), ControlRole::Elevator, "--elevator"),
        (args.throttle.is_some(), ControlRole::Throttle, "--throttle"),
    ] {
        if given && !has(role) {
            bail!("{option}: {} has no {role}", aircraft.name);
        }
    }
    let default_throttle = if has(ControlRole::Throttle) { 0.5 } else { 0.0 };
    let controls = Controls {
        elevator: match &args.elevator {
            Some(text) => elevator_position(aircraft, text)?,
            None => 0.0,
        },
        throttle: args.throttle.unwrap_or(default_throttle),
        ..aircraft.controls.settings()
    };
    let mut start = format!(
        "untrimmed start at {:.0} m, {:.2} m/s, alpha {:.2} deg",
        spec.altitude,
        spec.airspeed,
        alpha.to_degrees()
    );
    let given: Vec<String> = [
        ("beta", args.beta, "deg"),
        ("p", args.p, "deg/s"),
        ("q", args.q, "deg/s"),
        ("r", args.r, "deg/s"),
    ]
    .iter()
    .filter_map(|(name, value, unit)| value.map(|x| format!("{name} {:.2} {unit}", x.to_degrees())))
    .collect();
    for text in given {
        start.push_str(", ");
        start.push_str(&text);
    }
    Ok(Start {
        state,
        controls,
        text: start,
        trim: None,
        inertial_rates: false,
    })
}

/// The start from the trim of the condition options, with each start option given
/// added to the trimmed state: p, q, r, alpha, beta, the airspeed (--speed-offset),
/// theta, phi, psi, north and east.
fn trimmed_start(
    aircraft: &Aircraft,
    args: &SimulateArgs,
    spec: &TrimSpec,
    planet: &World,
) -> Result<Start> {
    let frame = EarthFrame::of(planet, spec.altitude, args.psi).map(|frame| EarthFrame {
        longitudinal_only: args.earth.longitudinal_trim,
        ..frame
    });
    if frame.is_none() && args.earth.longitudinal_trim {
        bail!("--longitudinal-trim is a trim over a round Earth: give --earth round, round-rotating or wgs84");
    }
    let point = match (args.throttle, &frame) {
        (Some(_), Some(_)) => {
            bail!("over a round Earth the trim solves the throttle: leave out --throttle")
        }
        (Some(throttle), None) => sixdof::trim::trim_at_throttle(aircraft, spec, throttle, None)
            .context("cannot trim at the --throttle given")?,
        (None, Some(frame)) => sixdof::trim::trim_over(aircraft, spec, frame).context(
            "cannot trim the start over the round Earth (--untrimmed starts without a trim)",
        )?,
        (None, None) => sixdof::trim::trim(aircraft, spec)
            .context("cannot trim the start (--untrimmed starts without a trim)")?,
    };
    let trim = &point.state;
    // The velocity is rebuilt from V, alpha and beta only where one of them is perturbed,
    // so that an unperturbed start is the trim to the last bit.
    let [u, v, w] = if args.alpha.is_some() || args.beta.is_some() || args.speed_offset.is_some() {
        let (airspeed, alpha, beta) = air_angles(trim.u, trim.v, trim.w);
        let offset = args.speed_offset.unwrap_or(0.0);
        if airspeed + offset < 0.0 {
            bail!("--speed-offset {offset} m/s takes the trim's {airspeed:.2} m/s below zero");
        }
        wind_to_body(
            alpha + args.alpha.unwrap_or(0.0),
            beta + args.beta.unwrap_or(0.0),
            &[airspeed + offset, 0.0, 0.0],
        )
    } else {
        [trim.u, trim.v, trim.w]
    };
    let state = State {
        u,
        v,
        w,
        p: trim.p + args.p.unwrap_or(0.0),
        q: trim.q + args.q.unwrap_or(0.0),
        r: trim.r + args.r.unwrap_or(0.0),
        phi: trim.phi + args.phi.unwrap_or(0.0),
        theta: trim.theta + args.theta.unwrap_or(0.0),
        // A round-Earth trim is at the heading already.
        psi: if frame.is_some() {
            trim.psi
        } else {
            trim.psi + args.psi
        },
        north: trim.north + args.north,
        east: trim.east + args.east,
        ..*trim
    };
    let mut start = format!("trimmed {}", report::condition_text(&point));
    let perturbations: Vec<String> = [
        ("alpha", args.alpha, "deg"),
        ("beta", args.beta, "deg"),
        ("theta", args.theta, "deg"),
        ("phi", args.phi, "deg"),
        ("p", args.p, "deg/s"),
        ("q", args.q, "deg/s"),
        ("r", args.r, "deg/s"),
    ]
    .iter()
    .filter_map(|(name, value, unit)| {
        value.map(|x| format!("{name} {:+.2} {unit}", x.to_degrees()))
    })
    .chain(args.speed_offset.map(|dv| format!("airspeed {dv:+.2} m/s")))
    .collect();
    if !perturbations.is_empty() {
        start.push_str(&format!(", perturbed by {}", perturbations.join(", ")));
    }
    Ok(Start {
        state,
        controls: point.controls,
        text: start,
        trim: Some(point),
        inertial_rates: frame.is_some(),
    })
}

/// Column names of the CSV, in order; a run in turbulence ends with its velocity.
fn csv_header(aircraft: &Aircraft, history: &TimeHistory) -> Vec<String> {
    let mut names = vec!["time".to_string()];
    names.extend(STATE_NAMES.iter().map(|s| s.to_string()));
    names.extend(
        aircraft
            .internal_states()
            .iter()
            .map(|(n, _)| n.to_string()),
    );
    names.extend(CONTROL_NAMES.iter().map(|s| s.to_string()));
    names.extend(further_controls(aircraft).map(|d| d.name.clone()));
    names.extend(
        [
            "alpha",
            "beta",
            "airspeed",
            "mach",
            "dynamic_pressure",
            "load_factor",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    if !history.turbulence.is_empty() {
        names.extend(TURBULENCE_COLUMNS.iter().map(|s| s.to_string()));
    }
    names
}

/// The controls without a role, which follow the four with one in the time history.
fn further_controls(aircraft: &Aircraft) -> impl Iterator<Item = &sixdof::aircraft::ControlDef> {
    aircraft.controls.defs().iter().filter(|d| d.role.is_none())
}

/// The turbulence velocity's columns: body axes, m/s.
const TURBULENCE_COLUMNS: [&str; 3] = ["turbulence_u", "turbulence_v", "turbulence_w"];

/// One row of the CSV: a sample, and the turbulence there in a run with it.
fn csv_row(aircraft: &Aircraft, s: &Sample, turbulence: Option<&[f64; 3]>) -> Vec<f64> {
    let mut row = vec![s.time];
    let x = s.state.to_array();
    row.extend_from_slice(&x[..STATE_NAMES.len()]);
    row.extend_from_slice(&s.state.internal[..aircraft.internal_states().len()]);
    row.extend_from_slice(&s.controls.to_array());
    row.extend(further_controls(aircraft).map(|d| s.controls.slot(d.slot())));
    let o = &s.outputs;
    row.extend_from_slice(&[
        o.alpha,
        o.beta,
        o.airspeed,
        o.mach,
        o.dynamic_pressure,
        o.load_factor,
    ]);
    row.extend(turbulence.into_iter().flatten());
    row
}

fn write_csv(aircraft: &Aircraft, history: &TimeHistory, path: &PathBuf) -> Result<()> {
    let mut out = crate::output::create(path)?;
    writeln!(out, "{}", csv_header(aircraft, history).join(","))?;
    for (i, s) in history.samples.iter().enumerate() {
        let row: Vec<String> = csv_row(aircraft, s, history.turbulence.get(i))
            .iter()
            .map(|x| format!("{x}"))
            .collect();
        writeln!(out, "{}", row.join(","))?;
    }
    out.flush()?;
    Ok(())
}

/// `(name, unit, value of a sample)` of the summary rows; angles shown in degrees.
type Column = (&'static str, &'static str, fn(&Sample) -> f64);
const SUMMARY: [Column; 7] = [
    ("airspeed", "m/s", |s| s.outputs.airspeed),
    ("alpha", "deg", |s| s.outputs.alpha.to_degrees()),
    ("beta", "deg", |s| s.outputs.beta.to_degrees()),
    ("pitch rate q", "deg/s", |s| s.state.q.to_degrees()),
    ("theta", "deg", |s| s.state.theta.to_degrees()),
    ("altitude", "m", |s| s.state.altitude),
    ("load factor", "-", |s| s.outputs.load_factor),
];

/// The lateral rows, shown when the lateral states move.
const LATERAL: [Column; 5] = [
    ("roll rate p", "deg/s", |s| s.state.p.to_degrees()),
    ("yaw rate r", "deg/s", |s| s.state.r.to_degrees()),
    ("phi", "deg", |s| s.state.phi.to_degrees()),
    ("heading psi", "deg", |s| s.state.psi.to_degrees()),
    ("east", "m", |s| s.state.east),
];

/// True where beta, p, r, phi or the heading leave their initial values (by more than
/// rounding, 1e-9 rad or rad/s).
fn lateral_motion(history: &TimeHistory) -> bool {
    let first = &history.samples[0];
    let of = |s: &Sample| {
        [
            s.outputs.beta,
            s.state.p,
            s.state.r,
            s.state.phi,
            s.state.psi,
        ]
    };
    history.samples.iter().any(|s| {
        of(s)
            .iter()
            .zip(of(first))
            .any(|(x, x0)| (x - x0).abs() > 1e-9)
    })
}

/// The end of a run that stopped before its duration, as a sentence.
fn ended_early(history: &TimeHistory, duration: f64) -> Option<String> {
    history.stop.as_ref().map(|stop| {
        format!(
            "the run ended early, at {:.2} s of the {duration:.2} s asked: {stop}",
            stop.time
        )
    })
}

fn summary_table(
    aircraft: &Aircraft,
    history: &TimeHistory,
    args: &SimulateArgs,
    start: &str,
    tables: &[String],
) -> String {
    let first = &history.samples[0];
    let last = history
        .samples
        .last()
        .expect("the initial sample is always there");
    let mut s = format!(
        "simulated {} for {:.2} s ({}, {}, dt {} s) from {}\n",
        aircraft.name,
        last.time,
        crate::report::count(history.samples.len(), "sample"),
        match args.method {
            MethodArg::Rk4 => "RK4",
            MethodArg::Dp45 => "Dormand-Prince 5(4)",
        },
        args.dt,
        crate::report::with_article(start)
    );
    if let Some(text) = ended_early(history, args.duration) {
        s.push_str(&text);
        s.push('\n');
    }
    for text in tables {
        s.push_str(text);
        s.push('\n');
    }
    s.push('\n');
    s.push_str(&format!(
        "  {:<14} {:>6} {:>12} {:>12} {:>12} {:>12}\n",
        "", "unit", "initial", "final", "min", "max"
    ));
    let lateral: &[Column] = if lateral_motion(history) {
        &LATERAL
    } else {
        &[]
    };
    for (name, unit, value) in SUMMARY.iter().chain(lateral) {
        let value = |s: &Sample| report::tidy(value(s));
        let values: Vec<f64> = history.samples.iter().map(value).collect();
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        s.push_str(&format!(
            "  {name:<14} {unit:>6} {:>12.4} {:>12.4} {min:>12.4} {max:>12.4}\n",
            value(first),
            value(last)
        ));
    }
    if let Some(path) = &args.csv {
        let columns = match args.earth.csv_columns {
            CsvColumns::Nesc => earth::NESC_COLUMNS.len(),
            CsvColumns::Sixdof => csv_header(aircraft, history).len(),
        };
        s.push_str(&format!("\nwrote {} ({columns} columns)\n", path.display()));
    }
    if let Some(path) = &args.plot {
        s.push_str(&format!("drew {}\n", path.display()));
    }
    s
}

#[allow(clippy::too_many_arguments)]
fn summary_json(
    aircraft: &Aircraft,
    history: &TimeHistory,
    args: &SimulateArgs,
    start: &str,
    ground: Option<f64>,
    tables: &[String],
    world: &[String],
    earth: Option<&str>,
) -> serde_json::Value {
    let last = history
        .samples
        .last()
        .expect("the initial sample is always there");
    let header = csv_header(aircraft, history);
    let row = csv_row(aircraft, last, history.turbulence.last());
    let final_values: serde_json::Map<String, serde_json::Value> = header
        .into_iter()
        .zip(row)
        .map(|(k, v)| (k, json!(v)))
        .collect();
    let mut summary = json!({
        "units": "SI",
        "aircraft": aircraft.name,
        "start": start,
        "samples": history.samples.len(),
        "duration": last.time,
        "requested_duration": args.duration,
        "ended_early": history.stop.is_some(),
        "ground_elevation": ground,
        "stop": history.stop.as_ref().map(|s| s.to_string()),
        "warnings": history.warnings,
        "table_units": tables,
        "wind": world,
        "final": final_values,
    });
    if let (Some(text), Some(last)) = (earth, history.earth.last()) {
        summary["earth"] = json!({ "model": text, "final": last });
    }
    summary
}
