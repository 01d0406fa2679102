//! `sixdof simulate`: a time history of the nonlinear equations of motion.

use std::io::Write;
use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use serde_json::json;
use sixdof::simulate::{simulate, Input, Method, Options, Sample, TimeHistory, Tolerances};
use sixdof::state::{CONTROL_NAMES, STATE_NAMES};
use sixdof::{Aircraft, Controls, State};

use crate::args::{angle, time, AircraftArgs, ConditionArgs};
use crate::{plot, report};

#[derive(Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    /// Start from the trim of the condition options (--gamma, --bank, --turn-rate, ...).
    #[arg(long)]
    pub trim: bool,
    #[command(flatten)]
    pub condition: ConditionArgs,
    /// Without --trim: initial angle of attack.
    #[arg(long, value_parser = angle, allow_hyphen_values = true)]
    pub alpha: Option<f64>,
    /// Without --trim: initial pitch angle (default: alpha, so level flight).
    #[arg(long, value_parser = angle, allow_hyphen_values = true)]
    pub theta: Option<f64>,
    /// Without --trim: initial roll angle.
    #[arg(long, value_parser = angle, allow_hyphen_values = true, default_value = "0")]
    pub phi: f64,
    /// Initial heading.
    #[arg(long, value_parser = angle, allow_hyphen_values = true, default_value = "0")]
    pub psi: f64,
    /// Without --trim: throttle, 0..1.
    #[arg(long, default_value_t = 0.5, value_parser = crate::args::number, allow_hyphen_values = true)]
    pub throttle: f64,
    /// Without --trim: elevator.
    #[arg(long, value_parser = angle, allow_hyphen_values = true, default_value = "0")]
    pub elevator: f64,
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
    pub inputs: Vec<Input>,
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

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum MethodArg {
    /// Classical Runge-Kutta 4, fixed step --dt.
    Rk4,
    /// Dormand-Prince 5(4), adaptive (relative and absolute tolerance 1e-9).
    Dp45,
}

pub fn run(args: SimulateArgs) -> Result<()> {
    let aircraft = args.aircraft.load()?;
    let (initial, controls, start) = initial_state(&aircraft, &args)?;
    let options = Options {
        duration: args.duration,
        dt: args.dt,
        method: match args.method {
            MethodArg::Rk4 => Method::Rk4,
            MethodArg::Dp45 => Method::DormandPrince(Tolerances::default()),
        },
        inputs: args.inputs.clone(),
    };
    let history = simulate(&aircraft, &initial, &controls, &options)?;
    if let Some(path) = &args.csv {
        write_csv(&aircraft, &history, path)?;
    }
    if let Some(path) = &args.plot {
        let title = format!("{}: {}", aircraft.name, start);
        plot::time_history(path, &title, &history)?;
    }
    if args.json {
        crate::emit_json(&summary_json(&aircraft, &history, &start))?;
    } else {
        crate::emit(&summary_table(&aircraft, &history, &args, &start))?;
    }
    for warning in &history.warnings {
        eprintln!("warning: {warning}");
    }
    match &history.stop {
        Some(stop) if stop.is_failure() => bail!("{stop}"),
        Some(stop) => eprintln!("note: {stop}"),
        None => {}
    }
    Ok(())
}

/// The initial state and controls, and a phrase saying where they came from.
fn initial_state(
    aircraft: &Aircraft,
    args: &SimulateArgs,
) -> Result<(State<f64>, Controls<f64>, String)> {
    if args.trim {
        if args.alpha.is_some() || args.theta.is_some() || args.phi != 0.0 {
            bail!("--alpha, --theta and --phi set an untrimmed start: leave them out with --trim");
        }
        let spec = args.condition.spec(aircraft)?;
        let point = sixdof::trim::trim(aircraft, &spec).context("cannot trim for --trim")?;
        let mut state = point.state;
        state.psi = args.psi;
        return Ok((
            state,
            point.controls,
            format!("trimmed {}", report::condition_text(&point)),
        ));
    }
    let c = &args.condition;
    if c.bank.is_some()
        || c.turn_rate.is_some()
        || c.load_factor.is_some()
        || c.pull_up_rate.is_some()
        || c.roll_rate.is_some()
        || c.gamma != 0.0
    {
        bail!("the condition options (--gamma, --bank, --turn-rate, --load-factor, --pull-up-rate, --roll-rate) need --trim");
    }
    let spec = c.spec(aircraft)?;
    let alpha = args.alpha.unwrap_or(0.0);
    let state = State {
        u: spec.airspeed * alpha.cos(),
        w: spec.airspeed * alpha.sin(),
        theta: args.theta.unwrap_or(alpha),
        phi: args.phi,
        psi: args.psi,
        altitude: spec.altitude,
        ..State::zero()
    };
    let controls = Controls {
        elevator: args.elevator,
        aileron: 0.0,
        rudder: 0.0,
        throttle: args.throttle,
    };
    let start = format!(
        "untrimmed start at {:.0} m, {:.2} m/s, alpha {:.2} deg",
        spec.altitude,
        spec.airspeed,
        alpha.to_degrees()
    );
    Ok((state, controls, start))
}

/// Column names of the CSV, in order.
fn csv_header(aircraft: &Aircraft) -> Vec<String> {
    let mut names = vec!["time".to_string()];
    names.extend(STATE_NAMES.iter().map(|s| s.to_string()));
    names.extend(
        aircraft
            .internal_states()
            .iter()
            .map(|(n, _)| n.to_string()),
    );
    names.extend(CONTROL_NAMES.iter().map(|s| s.to_string()));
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
    names
}

fn csv_row(aircraft: &Aircraft, s: &Sample) -> Vec<f64> {
    let mut row = vec![s.time];
    let x = s.state.to_array();
    row.extend_from_slice(&x[..STATE_NAMES.len()]);
    row.extend_from_slice(&s.state.internal[..aircraft.internal_states().len()]);
    row.extend_from_slice(&s.controls.to_array());
    let o = &s.outputs;
    row.extend_from_slice(&[
        o.alpha,
        o.beta,
        o.airspeed,
        o.mach,
        o.dynamic_pressure,
        o.load_factor,
    ]);
    row
}

fn write_csv(aircraft: &Aircraft, history: &TimeHistory, path: &PathBuf) -> Result<()> {
    let mut out = crate::output::create(path)?;
    writeln!(out, "{}", csv_header(aircraft).join(","))?;
    for s in &history.samples {
        let row: Vec<String> = csv_row(aircraft, s)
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

fn summary_table(
    aircraft: &Aircraft,
    history: &TimeHistory,
    args: &SimulateArgs,
    start: &str,
) -> String {
    let first = &history.samples[0];
    let last = history
        .samples
        .last()
        .expect("the initial sample is always there");
    let mut s = format!(
        "simulated {} for {:.2} s ({}, {}, dt {} s) from {}\n\n",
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
    s.push_str(&format!(
        "  {:<14} {:>6} {:>12} {:>12} {:>12} {:>12}\n",
        "", "unit", "initial", "final", "min", "max"
    ));
    for (name, unit, value) in SUMMARY {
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
        s.push_str(&format!(
            "\nwrote {} ({} columns)\n",
            path.display(),
            csv_header(aircraft).len()
        ));
    }
    if let Some(path) = &args.plot {
        s.push_str(&format!("drew {}\n", path.display()));
    }
    s
}

fn summary_json(aircraft: &Aircraft, history: &TimeHistory, start: &str) -> serde_json::Value {
    let last = history
        .samples
        .last()
        .expect("the initial sample is always there");
    let header = csv_header(aircraft);
    let row = csv_row(aircraft, last);
    let final_values: serde_json::Map<String, serde_json::Value> = header
        .into_iter()
        .zip(row)
        .map(|(k, v)| (k, json!(v)))
        .collect();
    json!({
        "units": "SI",
        "aircraft": aircraft.name,
        "start": start,
        "samples": history.samples.len(),
        "duration": last.time,
        "stop": history.stop.as_ref().map(|s| s.to_string()),
        "warnings": history.warnings,
        "final": final_values,
    })
}
