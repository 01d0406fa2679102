//! `sixdof sweep`: trim and analyse every point of a grid over the flight envelope.
//!
//! The points stream: each is written to `--out` and `--json` as its part of the grid is
//! done and then dropped, so only `--plot` (which needs the whole grid) keeps a small
//! record per point. Before starting, the memory the sweep will hold is estimated and a
//! sweep that would not fit is refused.

use std::collections::BTreeMap;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::{json, Map, Value};
use sixdof::analysis::{analyze_envelope_point, EnvelopePoint};
use sixdof::atmosphere::Atmosphere;
use sixdof::modes::handling::Level;
use sixdof::sweep::{
    build_aircraft, grid_values, held_points, plan, significant, sweep_each, Axis, SweepPoint,
    SweepSpec, Variable, COLUMNS,
};
use sixdof::trim::{TrimError, TrimPoint};
use sixdof::units::{split, Kind};
use sixdof::Aircraft;

use crate::args::{atmosphere_names, AircraftArgs, HandlingArgs};
use crate::plot;

#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    #[command(flatten)]
    pub handling: HandlingArgs,
    /// Altitude: a value (3000m) or a range START..END:COUNT (0m..12000m:25).
    #[arg(long, allow_hyphen_values = true)]
    pub altitude: Option<String>,
    /// True airspeed: a value or a range (60m/s..260m/s:41).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "mach")]
    pub speed: Option<String>,
    /// Mach number: a value or a range (0.2..0.8:13).
    #[arg(long, allow_hyphen_values = true)]
    pub mach: Option<String>,
    /// Flight-path angle: a value or a range (-3deg..3deg:7).
    #[arg(long, allow_hyphen_values = true)]
    pub gamma: Option<String>,
    /// Steady turns at this bank angle (value or range).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "load_factor")]
    pub bank: Option<String>,
    /// Steady turns at this load factor (value or range).
    #[arg(long, allow_hyphen_values = true)]
    pub load_factor: Option<String>,
    /// Mass: a value or a range (kg, lb); inertias scale with it.
    #[arg(long, allow_hyphen_values = true)]
    pub mass: Option<String>,
    /// Write every point as it is done: FILE.csv or FILE.json.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print one JSON document instead of the summary (and no progress bar).
    #[arg(long)]
    pub json: bool,
    /// Draw maps over the grid into this directory (one or two swept quantities): trim
    /// alpha, elevator and throttle, each mode's frequency and damping, the
    /// handling-quality level, and where trim fails coloured by the reason. A sweep of
    /// one quantity draws each value as a line against it.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// The most points along one axis.
const MAX_AXIS_POINTS: usize = 100_000;

/// The values of an axis or a fixed quantity, as given and in SI.
#[derive(Debug, Clone)]
struct Given {
    /// The unit the values were given in (`ft`, `deg`; empty for a plain number).
    unit: &'static str,
    /// Factor from that unit to SI.
    factor: f64,
    /// The values in that unit.
    values: Vec<f64>,
}

impl Given {
    /// The values in SI, rid of the conversion's last-bit noise (15 significant figures).
    fn si(&self) -> Vec<f64> {
        self.values
            .iter()
            .map(|v| significant(v * self.factor, 15))
            .collect()
    }

    /// `-3..3 deg (7)`, or `3000 m` for one value.
    fn text(&self) -> String {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        match self.values.as_slice() {
            [one] => format!("{one}{unit}"),
            values => format!(
                "{}..{}{unit} ({})",
                values[0],
                values[values.len() - 1],
                values.len()
            ),
        }
    }
}

/// A quantity or a range `START..END:COUNT`: the values in the unit of `START`, evenly
/// spaced, `start + i (end - start) / (count - 1)`, rounded to 12 significant figures,
/// so a grid of round numbers reads round.
fn values(text: &str, kind: Option<Kind>, name: &str) -> Result<Given> {
    let number = |s: &str| -> Result<(f64, &'static str, f64)> {
        match kind {
            Some(kind) => {
                let q = split(s, kind).map_err(anyhow::Error::msg)?;
                Ok((q.value, q.unit, q.factor))
            }
            None => Ok((crate::args::number(s).map_err(anyhow::Error::msg)?, "", 1.0)),
        }
    };
    let context = || format!("--{name} takes a value or START..END:COUNT, got '{text}'");
    if text.contains("...") {
        bail!("--{name} '{text}': a range is START..END:COUNT, with two dots, not three");
    }
    let Some((start, rest)) = text.split_once("..") else {
        let (value, unit, factor) = number(text).with_context(context)?;
        return Ok(Given {
            unit,
            factor,
            values: vec![value],
        });
    };
    let (end, count) = rest.rsplit_once(':').with_context(context)?;
    let count: usize = count
        .trim()
        .parse()
        .ok()
        .filter(|&n| n >= 1)
        .with_context(context)?;
    if count > MAX_AXIS_POINTS {
        bail!("--{name}: {count} points is too many for one axis (at most {MAX_AXIS_POINTS})");
    }
    let (start, unit, factor) = number(start).with_context(context)?;
    let (end, _, end_factor) = number(end).with_context(context)?;
    // The end in the start's unit.
    let end = significant(end * end_factor / factor, 12);
    let values = grid_values(start, end, count);
    Ok(Given {
        unit,
        factor,
        values,
    })
}

/// What is kept of an analysed point: the [`COLUMNS`] and the handling level.
pub(crate) struct Analysed {
    pub(crate) columns: Vec<Option<f64>>,
    pub(crate) level: Option<Level>,
}

/// A point as the sweep hands it on.
type Point = SweepPoint<Analysed>;

pub fn run(args: SweepArgs) -> Result<()> {
    let base = args.aircraft.load_base()?;
    sixdof::sweep::trimmable(&base).map_err(anyhow::Error::msg)?;
    let xcg_range = args.aircraft.xcg.clone().filter(|t| t.contains(".."));
    let options = args.handling.options()?;
    let mut axes = Vec::new();
    let mut given_axes = Vec::new();
    let mut fixed: Vec<(Variable, f64)> = Vec::new();
    let mut given_fixed: Vec<(Variable, Given)> = Vec::new();
    for (text, variable, kind) in [
        (&args.altitude, Variable::Altitude, Some(Kind::Length)),
        (&args.speed, Variable::Speed, Some(Kind::Speed)),
        (&args.mach, Variable::Mach, None),
        (&args.gamma, Variable::Gamma, Some(Kind::Angle)),
        (&args.bank, Variable::Bank, Some(Kind::Angle)),
        (&args.load_factor, Variable::LoadFactor, None),
        (&args.mass, Variable::Mass, Some(Kind::Mass)),
        (&xcg_range, Variable::Xcg, None),
    ] {
        let Some(text) = text else { continue };
        let given = values(text, kind, variable.name())?;
        let si = given.si();
        if si.len() == 1 {
            fixed.push((variable, si[0]));
            given_fixed.push((variable, given));
        } else {
            axes.push(Axis {
                variable,
                values: si,
            });
            given_axes.push(given);
        }
    }
    if axes.is_empty() {
        bail!("give one to three ranges to sweep, e.g. --altitude 0m..12000m:25 --speed 60m/s..260m/s:41");
    }
    let out_format = args.out.as_deref().map(out_format).transpose()?;
    if args.plot.is_some() && axes.len() > 2 {
        bail!(
            "--plot draws maps over one or two swept quantities, not {}",
            axes.len()
        );
    }
    // The fixed values: the base condition and aircraft.
    let (base, spec) = plan(&base, &fixed, axes).map_err(anyhow::Error::msg)?;
    let total: usize = spec.axes.iter().map(|a| a.values.len()).product();
    check_memory(&spec, args.plot.is_some())?;

    let header = Header {
        aircraft: &base,
        axes: &spec.axes,
        given_axes: &given_axes,
        given_fixed: &given_fixed,
    };
    let mut out = match (&args.out, out_format) {
        (Some(path), Some(format)) => Some(Writer::new(
            path,
            format,
            crate::output::create(path)?,
            &header,
        )?),
        _ => None,
    };
    let mut stdout = if args.json {
        Some(Writer::new(
            Path::new("standard output"),
            Format::Json,
            std::io::stdout().lock(),
            &header,
        )?)
    } else {
        None
    };
    let mut cells: Vec<Cell> = Vec::new();
    let mut counts = BTreeMap::<String, usize>::new();

    let began = Instant::now();
    let show_progress = !args.json && std::io::stderr().is_terminal();
    let bar: OnceLock<ProgressBar> = OnceLock::new();
    let progress = |done: usize, total: usize| {
        if !show_progress || began.elapsed() < Duration::from_secs(1) {
            return;
        }
        let bar = bar.get_or_init(|| {
            let bar =
                ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template("sweeping {bar:40} {pos}/{len} points, {eta} left")
                    .expect("a valid template"),
            );
            bar
        });
        bar.set_position(done as u64);
    };
    let streamed = sweep_each(
        &spec,
        |values| build_aircraft(&base, values),
        |aircraft, point| analysed(&analyze_envelope_point(aircraft, point, &options)),
        progress,
        |point: Point| -> Result<()> {
            *counts.entry(count_key(&point.outcome)).or_default() += 1;
            if let Some(out) = &mut out {
                out.point(&point)?;
            }
            if let Some(stdout) = &mut stdout {
                stdout.point(&point)?;
            }
            if args.plot.is_some() {
                cells.push(Cell::of(&point));
            }
            Ok(())
        },
    );
    if let Some(bar) = bar.get() {
        bar.finish_and_clear();
    }
    let finished = streamed.and_then(|()| {
        if let Some(out) = out.take() {
            out.finish()?;
        }
        if let Some(stdout) = stdout.take() {
            stdout.finish()?;
        }
        Ok(())
    });
    match finished {
        Err(e) if is_broken_pipe(&e) => return Ok(()),
        other => other?,
    }
    let elapsed = began.elapsed();
    if let Some(dir) = &args.plot {
        draw_maps(&base, &spec.axes, &cells, dir)?;
    }
    if args.json {
        Ok(())
    } else {
        crate::emit(&summary(
            &header,
            &counts,
            total,
            elapsed,
            args.out.as_ref(),
        ))
    }
}

/// True when the error is a closed standard output (`sixdof sweep --json | head`).
fn is_broken_pipe(error: &anyhow::Error) -> bool {
    error
        .chain()
        .filter_map(|e| e.downcast_ref::<std::io::Error>())
        .any(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
}

/// Bytes a point takes while its chunk of lines is held: the point, its columns, its
/// index and values, and for a failed trim the boxed best point with its messages.
fn held_point_bytes(axes: usize) -> usize {
    std::mem::size_of::<Point>()
        + std::mem::size_of::<Option<f64>>() * COLUMNS.len()
        + 2 * axes * std::mem::size_of::<f64>()
        + std::mem::size_of::<TrimPoint>()
        + 512
}

/// Bytes a point takes in the grid `--plot` keeps.
fn cell_bytes() -> usize {
    std::mem::size_of::<Cell>() + std::mem::size_of::<Option<f64>>() * MAPS.len() + 32
}

/// Refuses a sweep whose held points (and, with `--plot`, its whole grid) would not fit
/// in the memory available.
fn check_memory(spec: &SweepSpec, plot: bool) -> Result<()> {
    let total: usize = spec.axes.iter().map(|a| a.values.len()).product();
    let held = held_points(&spec.axes)?;
    let mut bytes = held as f64 * held_point_bytes(spec.axes.len()) as f64;
    if plot {
        bytes += total as f64 * cell_bytes() as f64;
    }
    let available = sixdof::io::available_memory();
    if bytes > available {
        let why = if plot {
            "--plot keeps every point of the grid"
        } else if held == total {
            "a grid whose lines run along its first axis is held whole"
        } else {
            "each chunk of lines is held until it is done"
        };
        bail!(
            "this sweep of {total} points would hold about {} in memory ({why}), and {} is \
             available: sweep fewer points{}",
            bytes_text(bytes),
            bytes_text(available),
            if plot { ", or leave out --plot" } else { "" }
        );
    }
    Ok(())
}

/// `4.3 GB`.
fn bytes_text(bytes: f64) -> String {
    let (value, unit) = [(1e12, "TB"), (1e9, "GB"), (1e6, "MB"), (1e3, "kB")]
        .into_iter()
        .find(|(scale, _)| bytes >= *scale)
        .map_or((bytes, "bytes"), |(scale, unit)| (bytes / scale, unit));
    format!("{value:.1} {unit}")
}

/// The file formats of `--out`.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Format {
    Csv,
    Json,
}

fn out_format(path: &Path) -> Result<Format> {
    match path
        .extension()
        .map(|e| e.to_string_lossy().to_lowercase())
        .as_deref()
    {
        Some("csv") => Ok(Format::Csv),
        Some("json") => Ok(Format::Json),
        _ => bail!(
            "--out writes FILE.csv or FILE.json, got '{}'",
            path.display()
        ),
    }
}

/// What the output says of the sweep besides its points.
struct Header<'a> {
    aircraft: &'a Aircraft,
    axes: &'a [Axis],
    given_axes: &'a [Given],
    given_fixed: &'a [(Variable, Given)],
}

impl Header<'_> {
    /// The CG position parameter `xcg` (fraction of the mean chord) where the aircraft
    /// has one and it is not swept.
    fn xcg(&self) -> Option<f64> {
        if self.axes.iter().any(|a| a.variable == Variable::Xcg) {
            return None;
        }
        self.aircraft
            .parameters()
            .into_iter()
            .find_map(|p| (p.name == "xcg").then_some(p.value))
    }

    /// The JSON document's keys before `points`.
    fn json(&self) -> Map<String, Value> {
        let mut doc = Map::new();
        doc.insert("units".into(), json!("SI"));
        doc.insert("aircraft".into(), json!(self.aircraft.name));
        doc.insert("xcg".into(), json!(self.xcg()));
        doc.insert(
            "atmosphere".into(),
            json!(atmosphere_names(self.aircraft.environment.atmosphere).1),
        );
        doc.insert(
            "axes".into(),
            self.axes
                .iter()
                .zip(self.given_axes)
                .map(|(a, g)| {
                    json!({
                        "name": a.variable.name(),
                        "unit": a.variable.unit(),
                        "values": a.values,
                        "given_unit": g.unit,
                        "given_values": g.values,
                    })
                })
                .collect(),
        );
        let fixed: Map<String, Value> = self
            .given_fixed
            .iter()
            .map(|(v, g)| (v.name().to_string(), json!(g.si()[0])))
            .collect();
        doc.insert("fixed".into(), fixed.into());
        doc
    }
}

/// A streamed output: CSV rows, or a JSON document with one point a line.
struct Writer<'a> {
    path: &'a Path,
    format: Format,
    sink: Box<dyn Write + 'a>,
    first: bool,
}

impl<'a> Writer<'a> {
    /// Starts the output: the CSV header, or the JSON document up to its points.
    fn new(path: &'a Path, format: Format, sink: impl Write + 'a, header: &Header) -> Result<Self> {
        let mut writer = Self {
            path,
            format,
            sink: Box::new(sink),
            first: true,
        };
        let text = match format {
            Format::Csv => csv_line(header_row(header.axes))?,
            Format::Json => {
                let head = serde_json::to_string_pretty(&Value::Object(header.json()))?;
                let head = head.strip_suffix("\n}").unwrap_or(&head);
                format!("{head},\n  \"points\": [")
            }
        };
        writer.write(&text)?;
        Ok(writer)
    }

    fn write(&mut self, text: &str) -> Result<()> {
        let path = self.path;
        self.sink
            .write_all(text.as_bytes())
            .with_context(|| format!("cannot write '{}'", path.display()))
    }

    fn point(&mut self, point: &Point) -> Result<()> {
        let text = match self.format {
            Format::Csv => csv_line(csv_row(point))?,
            Format::Json => {
                let separator = if self.first { "\n    " } else { ",\n    " };
                format!("{separator}{}", point_json(point))
            }
        };
        self.first = false;
        self.write(&text)
    }

    /// Ends the JSON document and flushes.
    fn finish(mut self) -> Result<()> {
        if self.format == Format::Json {
            let close = if self.first { "]\n}\n" } else { "\n  ]\n}\n" };
            self.write(close)?;
        }
        let path = self.path;
        self.sink
            .flush()
            .with_context(|| format!("cannot write '{}'", path.display()))
    }
}

/// One CSV record, quoted where needed, with its line end.
fn csv_line(fields: Vec<String>) -> Result<String> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(fields)?;
    Ok(String::from_utf8(writer.into_inner()?)?)
}

fn header_row(axes: &[Axis]) -> Vec<String> {
    let mut h: Vec<String> = axes.iter().map(|a| a.variable.name().to_string()).collect();
    h.extend(["status", "reason", "limiting"].map(String::from));
    h.extend(COLUMNS.iter().map(|c| c.to_string()));
    h
}

fn csv_row(point: &Point) -> Vec<String> {
    let (status, reason) = status(&point.outcome);
    let mut row: Vec<String> = point.values.iter().map(|v| v.to_string()).collect();
    row.push(status.to_string());
    row.push(reason);
    row.push(limiting(&point.outcome).to_string());
    row.extend(
        columns(&point.outcome)
            .iter()
            .map(|v| v.map_or(String::new(), |x| x.to_string())),
    );
    row
}

fn point_json(point: &Point) -> Value {
    let (status, reason) = status(&point.outcome);
    let values: Map<String, Value> = COLUMNS
        .iter()
        .zip(columns(&point.outcome))
        .map(|(c, v)| (c.to_string(), json!(v)))
        .collect();
    json!({ "index": point.index, "values": point.values, "status": status, "reason": reason, "limiting": limiting(&point.outcome), "result": values })
}

/// The summary's category of a point: `trimmed`, or `failed: ` and what stops it.
fn count_key(outcome: &Result<Analysed, TrimError>) -> String {
    match outcome {
        Ok(_) => "trimmed".to_string(),
        Err(_) => format!(
            "failed: {}",
            match limiting(outcome) {
                "" => status(outcome).0,
                q => q,
            }
        ),
    }
}

/// Degrees in a radian.
const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The maps of `--plot DIR`: file, column, factor to the unit shown, label.
const MAPS: [(&str, &str, f64, &str); 11] = [
    ("alpha", "alpha", DEG, "trim alpha (deg)"),
    ("elevator", "elevator", DEG, "trim elevator (deg)"),
    ("throttle", "throttle", 1.0, "trim throttle (-)"),
    (
        "short_period_frequency",
        "short_period_frequency",
        1.0,
        "short-period natural frequency (rad/s)",
    ),
    (
        "short_period_damping",
        "short_period_damping",
        1.0,
        "short-period damping ratio (-)",
    ),
    (
        "phugoid_frequency",
        "phugoid_frequency",
        1.0,
        "phugoid natural frequency (rad/s)",
    ),
    (
        "phugoid_damping",
        "phugoid_damping",
        1.0,
        "phugoid damping ratio (-)",
    ),
    (
        "dutch_roll_frequency",
        "dutch_roll_frequency",
        1.0,
        "Dutch-roll natural frequency (rad/s)",
    ),
    (
        "dutch_roll_damping",
        "dutch_roll_damping",
        1.0,
        "Dutch-roll damping ratio (-)",
    ),
    (
        "roll_time_constant",
        "roll_time_constant",
        1.0,
        "roll time constant (s)",
    ),
    (
        "spiral_time_to_double",
        "spiral_time_to_double",
        1.0,
        "spiral time to double (s)",
    ),
];

/// What `--plot` keeps of a point: the mapped values (in the units shown), the trim's
/// outcome and the handling level.
struct Cell {
    values: Vec<Option<f64>>,
    outcome: String,
    level: Option<&'static str>,
}

impl Cell {
    fn of(point: &Point) -> Self {
        let columns = columns(&point.outcome);
        let values = MAPS
            .iter()
            .map(|(_, name, scale, _)| {
                let i = COLUMNS.iter().position(|c| c == name).expect("a column");
                columns[i].map(|v| v * scale)
            })
            .collect();
        let outcome = match &point.outcome {
            Ok(_) => "trimmed".to_string(),
            Err(_) => match limiting(&point.outcome) {
                "" => status(&point.outcome).0.replace('_', " "),
                q => format!("{q} limit"),
            },
        };
        let level = point
            .outcome
            .as_ref()
            .ok()
            .and_then(|a| a.level)
            .map(Level::name);
        Self {
            values,
            outcome,
            level,
        }
    }
}

/// The maps of `--plot DIR`, PNG files named after what they show; over one swept
/// quantity each value is drawn as a line against it.
fn draw_maps(aircraft: &Aircraft, axes: &[Axis], cells: &[Cell], dir: &Path) -> Result<()> {
    let (x, y) = match axes {
        [x] => (x, None),
        [y, x] => (x, Some(y)),
        _ => bail!(
            "--plot draws maps over one or two swept quantities, not {}",
            axes.len()
        ),
    };
    crate::output::create_dir(dir)?;
    let title = |what: &str| format!("{}: {what}", aircraft.name);
    for (k, (file, _, _, label)) in MAPS.iter().enumerate() {
        let values: Vec<Option<f64>> = cells.iter().map(|c| c.values[k]).collect();
        let path = dir.join(format!("{file}.png"));
        match y {
            None => plot::profile(&path, &title(label), x, &values, label)?,
            Some(_) => plot::map(&path, &title(label), x, y, &values, label)?,
        }
    }
    let reasons: Vec<Option<String>> = cells.iter().map(|c| Some(c.outcome.clone())).collect();
    plot::category_map(
        &dir.join("trim.png"),
        &title("where the trim holds, and what stops it"),
        x,
        y,
        &reasons,
    )?;
    let levels: Vec<Option<String>> = cells.iter().map(|c| c.level.map(str::to_string)).collect();
    plot::category_map(
        &dir.join("handling_level.png"),
        &title("MIL-F-8785C level (worst criterion)"),
        x,
        y,
        &levels,
    )?;
    Ok(())
}

/// `ok`, `limit`, `no_convergence` or `invalid`, and the reason.
fn status(outcome: &Result<Analysed, TrimError>) -> (&'static str, String) {
    sixdof::sweep::status(outcome)
}

/// The quantity that stops a failed trim: a control, `alpha`, or empty.
fn limiting(outcome: &Result<Analysed, TrimError>) -> &'static str {
    sixdof::sweep::limiting(outcome)
}

/// The values of [`COLUMNS`] at a point: none where its trim failed.
fn columns(outcome: &Result<Analysed, TrimError>) -> Vec<Option<f64>> {
    match outcome {
        Ok(a) => a.columns.clone(),
        Err(_) => vec![None; COLUMNS.len()],
    }
}

/// The summary: what was swept, over what, and how each point came out.
fn summary(
    header: &Header,
    counts: &BTreeMap<String, usize>,
    total: usize,
    elapsed: Duration,
    out: Option<&PathBuf>,
) -> String {
    let axes: Vec<String> = header
        .axes
        .iter()
        .zip(header.given_axes)
        .map(|(a, g)| format!("{} {}", a.variable.name(), g.text()))
        .collect();
    let mut fixed: Vec<String> = header
        .given_fixed
        .iter()
        .map(|(v, g)| format!("{} {}", v.name(), g.text()))
        .collect();
    // The vehicle's parameters and the atmosphere, where the aircraft has parameters or
    // flies in another atmosphere than US 1976.
    let atmosphere = header.aircraft.environment.atmosphere;
    if !header.aircraft.parameters().is_empty() || atmosphere != Atmosphere::Us1976 {
        if let Some(xcg) = header.xcg() {
            fixed.push(format!("xcg {xcg}"));
        }
        fixed.push(format!("atmosphere {}", atmosphere_names(atmosphere).0));
    }
    let fixed = if fixed.is_empty() {
        String::new()
    } else {
        format!("; {}", fixed.join(", "))
    };
    let mut s = format!(
        "swept {} over {} in {:.3} s ({:.1} us a point): {}{fixed}\n",
        header.aircraft.name,
        crate::report::count(total, "point"),
        elapsed.as_secs_f64(),
        elapsed.as_secs_f64() * 1e6 / total as f64,
        axes.join(" x ")
    );
    for (k, n) in counts {
        s.push_str(&format!("  {k:<24} {n}\n"));
    }
    if let Some(path) = out {
        s.push_str(&format!("wrote {}\n", path.display()));
    }
    s
}

/// The values of [`COLUMNS`] at an analysed point and its handling level.
fn analysed(a: &EnvelopePoint) -> Analysed {
    Analysed {
        columns: sixdof::sweep::columns(a),
        level: a.handling.as_ref().map(|h| h.level()),
    }
}
