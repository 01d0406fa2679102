//! `sixdof montecarlo`: a Monte Carlo study. Each run's aircraft dispersed, trimmed,
//! analysed and, with `--simulate`, flown; one row a run to CSV or Parquet, and a summary
//! of the distributions.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Args;
use serde_json::{json, Map, Value};
use sixdof::montecarlo::{
    check_memory, columns, rows, Dispersion, Distribution, Flight, Spread, Statistics, Study,
    FLIGHT_COLUMNS,
};
use sixdof::simulate::{Method, Options};
use sixdof::world::{Turbulence, TurbulenceModel};
use sixdof::Aircraft;

use super::simulate::{intensity_arg, resolve_inputs, InputArg, TurbulenceModelArg};
use crate::args::{time, AircraftArgs, ConditionArgs, HandlingArgs};

#[derive(Args, Debug)]
pub struct MontecarloArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    #[command(flatten)]
    pub condition: ConditionArgs,
    #[command(flatten)]
    pub handling: HandlingArgs,
    /// Number of runs.
    #[arg(long, default_value_t = 100)]
    pub runs: usize,
    /// The study's seed: run i draws from the stream i of a generator seeded with it, so
    /// its result does not depend on how the runs are split.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// QUANTITY:normal|uniform:SIZE, e.g. mass:normal:5% (a standard deviation of 5 %),
    /// Cm:uniform:10% (within +-10 %), cg_x:normal:0.05m, initial_q:normal:1deg/s;
    /// may be given more than once. Quantities: mass, ixx, iyy, izz, ixz, cg_x, cg_y, cg_z
    /// (the CG's displacement, body axes), CX CY CZ Cl Cm Cn (factors on the body-axis
    /// aerodynamic coefficients), a parameter of the aircraft (xcg), and with --simulate
    /// initial_speed, initial_alpha, initial_beta, initial_p, initial_q, initial_r,
    /// initial_phi, initial_theta, initial_psi (added to the trim).
    #[arg(long = "disperse", value_name = "QUANTITY:DISTRIBUTION:SIZE")]
    pub dispersions: Vec<String>,
    /// Simulate each run from its trim for --duration, with --input and --turbulence.
    #[arg(long)]
    pub simulate: bool,
    /// Length of each run's simulation.
    #[arg(long, value_parser = time, default_value = "20s", requires = "simulate")]
    pub duration: f64,
    /// Step of each run's RK4 simulation.
    #[arg(long, value_parser = time, default_value = "0.01s", requires = "simulate")]
    pub dt: f64,
    /// A control input, as `sixdof simulate --input`; may be given more than once.
    #[arg(long = "input", allow_hyphen_values = true, requires = "simulate")]
    pub inputs: Vec<InputArg>,
    /// Continuous turbulence in each run's simulation, with the run's own seed.
    #[arg(long, value_parser = intensity_arg, requires = "simulate", value_name = "light|moderate|severe|SPEED")]
    pub turbulence: Option<sixdof::world::Intensity>,
    /// The form of the turbulence's spectra.
    #[arg(long, value_enum, default_value_t = TurbulenceModelArg::Dryden, requires = "turbulence")]
    pub turbulence_model: TurbulenceModelArg,
    /// Write one row a run: FILE.csv or FILE.parquet.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
}

/// A `--disperse` of the command line.
fn dispersion(text: &str, aircraft: &Aircraft) -> Result<Dispersion> {
    Dispersion::parse(text, aircraft).map_err(|e| anyhow::anyhow!("--disperse {e}"))
}

pub fn run(args: MontecarloArgs) -> Result<()> {
    let aircraft = args.aircraft.load()?;
    if aircraft.aerodynamics == sixdof::aircraft::Aerodynamics::None {
        bail!(
            "{} has no aerodynamics: each run is trimmed, and a rigid body under gravity has no trim",
            aircraft.name
        );
    }
    let condition = args.condition.spec(&aircraft)?;
    let dispersions = args
        .dispersions
        .iter()
        .map(|t| dispersion(t, &aircraft))
        .collect::<Result<Vec<_>>>()?;
    let flight = if args.simulate {
        let mut world = aircraft.world();
        if let Some(intensity) = args.turbulence {
            let model = match args.turbulence_model {
                TurbulenceModelArg::Dryden => TurbulenceModel::Dryden,
                TurbulenceModelArg::VonKarman => TurbulenceModel::VonKarman,
            };
            let ground = sixdof::simulate::default_ground(condition.altitude).unwrap_or(0.0);
            let turbulence = Turbulence::new(model, intensity, 0)
                .and_then(|t| t.over_ground(ground))
                .context("--turbulence")?;
            world = world.with_turbulence(turbulence);
        }
        Some(Flight {
            options: Options {
                duration: args.duration,
                dt: args.dt,
                method: Method::Rk4,
                inputs: resolve_inputs(&args.inputs, &aircraft)?,
            },
            world,
        })
    } else {
        None
    };
    let study = Study {
        aircraft,
        condition,
        dispersions,
        runs: args.runs,
        seed: args.seed,
        analysis: args.handling.options()?,
        flight,
    };
    study.check().map_err(anyhow::Error::msg)?;
    let format = args.out.as_deref().map(out_format).transpose()?;
    check_memory(&study, study.runs).map_err(anyhow::Error::msg)?;
    let began = Instant::now();
    let table = Table::of(&study);
    let elapsed = began.elapsed();
    if let (Some(path), Some(format)) = (&args.out, format) {
        match format {
            Format::Csv => table.write_csv(path)?,
            Format::Parquet => table.write_parquet(path)?,
        }
    }
    let summary = Summary::of(&study, &table);
    if args.json {
        crate::emit_json(&summary.json(&study, elapsed.as_secs_f64()))
    } else {
        let mut text = summary.text(&study, elapsed.as_secs_f64());
        if let Some(path) = &args.out {
            text.push_str(&format!("wrote {}\n", path.display()));
        }
        crate::emit(&text)
    }
}

/// The file formats of `--out`.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Format {
    Csv,
    Parquet,
}

fn out_format(path: &Path) -> Result<Format> {
    match path
        .extension()
        .map(|e| e.to_string_lossy().to_lowercase())
        .as_deref()
    {
        Some("csv") => Ok(Format::Csv),
        Some("parquet") => Ok(Format::Parquet),
        _ => bail!(
            "--out writes FILE.csv or FILE.parquet, got '{}'",
            path.display()
        ),
    }
}

/// One row a run: its index, turbulence seed, dispersed values, status and reason, the
/// sweep's columns and the flight's ([`sixdof::montecarlo::columns`]).
struct Table {
    /// The names of the number columns.
    names: Vec<String>,
    index: Vec<u64>,
    turbulence_seed: Vec<Option<u64>>,
    status: Vec<String>,
    reason: Vec<String>,
    /// Column-major numbers.
    numbers: Vec<Vec<Option<f64>>>,
    /// The handling level of each run that trimmed.
    levels: Vec<Option<u8>>,
}

impl Table {
    /// The table of every run of a study, made a chunk of runs at a time.
    fn of(study: &Study) -> Self {
        let names = columns(study);
        let level = names.iter().position(|c| c == "handling_level");
        let mut t = Table {
            numbers: vec![Vec::with_capacity(study.runs); names.len()],
            names,
            index: Vec::new(),
            turbulence_seed: Vec::new(),
            status: Vec::new(),
            reason: Vec::new(),
            levels: Vec::new(),
        };
        rows(study, 0..study.runs, |r, numbers, status, reason| {
            t.index.push(r.index as u64);
            t.turbulence_seed.push(r.turbulence_seed);
            t.status.push(status.to_string());
            t.reason.push(reason);
            t.levels
                .push(level.and_then(|i| numbers[i]).map(|l| l as u8));
            for (column, value) in t.numbers.iter_mut().zip(numbers) {
                column.push(value);
            }
        });
        t
    }

    fn write_csv(&self, path: &Path) -> Result<()> {
        let mut w = csv::Writer::from_writer(crate::output::create(path)?);
        let mut header = vec!["run".to_string(), "turbulence_seed".into()];
        header.extend(self.names.iter().cloned());
        header.extend(["status".to_string(), "reason".into()]);
        w.write_record(&header)?;
        for i in 0..self.index.len() {
            let mut row = vec![
                self.index[i].to_string(),
                self.turbulence_seed[i].map_or(String::new(), |s| s.to_string()),
            ];
            row.extend(
                self.numbers
                    .iter()
                    .map(|c| c[i].map_or(String::new(), |x| x.to_string())),
            );
            row.push(self.status[i].clone());
            row.push(self.reason[i].clone());
            w.write_record(&row)?;
        }
        w.flush()
            .with_context(|| format!("cannot write '{}'", path.display()))
    }

    fn write_parquet(&self, path: &Path) -> Result<()> {
        use arrow_array::{ArrayRef, Float64Array, RecordBatch, StringArray, UInt64Array};
        use arrow_schema::{DataType, Field, Schema};
        let mut fields = vec![
            Field::new("run", DataType::UInt64, false),
            Field::new("turbulence_seed", DataType::UInt64, true),
        ];
        let mut columns: Vec<ArrayRef> = vec![
            Arc::new(UInt64Array::from(self.index.clone())),
            Arc::new(UInt64Array::from(self.turbulence_seed.clone())),
        ];
        for (name, column) in self.names.iter().zip(&self.numbers) {
            fields.push(Field::new(name, DataType::Float64, true));
            columns.push(Arc::new(Float64Array::from(column.clone())));
        }
        fields.push(Field::new("status", DataType::Utf8, false));
        columns.push(Arc::new(StringArray::from(self.status.clone())));
        fields.push(Field::new("reason", DataType::Utf8, false));
        columns.push(Arc::new(StringArray::from(self.reason.clone())));
        let schema = Arc::new(Schema::new(fields));
        let batch = RecordBatch::try_new(schema.clone(), columns)?;
        let file = crate::output::create(path)?;
        let mut writer = parquet::arrow::ArrowWriter::try_new(file, schema, None)?;
        writer.write(&batch)?;
        writer
            .close()
            .with_context(|| format!("cannot write '{}'", path.display()))?;
        Ok(())
    }
}

/// The distributions of a study's results.
struct Summary {
    counts: BTreeMap<String, usize>,
    levels: BTreeMap<String, usize>,
    statistics: Vec<(String, Option<Statistics>)>,
}

impl Summary {
    fn of(study: &Study, table: &Table) -> Self {
        let mut counts = BTreeMap::new();
        for s in &table.status {
            *counts.entry(s.clone()).or_insert(0) += 1;
        }
        let mut levels = BTreeMap::new();
        for (s, l) in table.status.iter().zip(&table.levels) {
            if s == "ok" || s == "stopped" {
                let key = l.map_or("not rated".to_string(), |l| format!("level {l}"));
                *levels.entry(key).or_insert(0) += 1;
            }
        }
        let shown: Vec<&str> = [
            "alpha",
            "elevator",
            "throttle",
            "short_period_frequency",
            "short_period_damping",
            "phugoid_frequency",
            "phugoid_damping",
            "dutch_roll_frequency",
            "dutch_roll_damping",
            "roll_time_constant",
            "spiral_time_to_double",
        ]
        .into_iter()
        .chain(if study.flight.is_some() {
            FLIGHT_COLUMNS[1..].to_vec()
        } else {
            Vec::new()
        })
        .collect();
        let names: Vec<String> = study
            .dispersions
            .iter()
            .map(|d| d.quantity.name())
            .chain(shown.iter().map(|s| s.to_string()))
            .collect();
        let statistics = names
            .into_iter()
            .map(|name| {
                let i = table
                    .names
                    .iter()
                    .position(|n| *n == name)
                    .expect("a column of the table");
                let stats = Statistics::of(table.numbers[i].iter().flatten().copied());
                (name, stats)
            })
            .collect();
        Self {
            counts,
            levels,
            statistics,
        }
    }

    fn text(&self, study: &Study, seconds: f64) -> String {
        let mut s = format!(
            "{} runs of {} in {seconds:.3} s ({:.1} us a run), seed {}\n",
            study.runs,
            study.aircraft.name,
            seconds * 1e6 / study.runs as f64,
            study.seed
        );
        for d in &study.dispersions {
            let unit = d.quantity.unit(&study.aircraft);
            let size = match d.spread {
                Spread::Percent(p) => format!("{p} %"),
                Spread::Absolute(x) => {
                    let shown = format!("{x:.6}");
                    let shown = shown.trim_end_matches('0').trim_end_matches('.');
                    format!("{shown} {unit}")
                }
            };
            let what = match d.distribution {
                Distribution::Normal => "normal, standard deviation",
                Distribution::Uniform => "uniform, within +-",
            };
            s.push_str(&format!("  {:<16} {what} {size}\n", d.quantity.name()));
        }
        if let Some(flight) = &study.flight {
            let o = &flight.options;
            s.push_str(&format!(
                "  each simulated for {} s from its trim (RK4, dt {} s), {} input{}",
                o.duration,
                o.dt,
                o.inputs.len(),
                if o.inputs.len() == 1 { "" } else { "s" }
            ));
            if flight.world.turbulence.is_some() {
                s.push_str(", in turbulence of its own seed");
            }
            s.push('\n');
        }
        s.push('\n');
        for (k, n) in &self.counts {
            s.push_str(&format!("  {k:<24} {n}\n"));
        }
        for (k, n) in &self.levels {
            s.push_str(&format!("  {k:<24} {n}\n"));
        }
        s.push_str(&format!(
            "\n  {:<24} {:>6} {:>12} {:>12} {:>12} {:>12} {:>12}\n",
            "(SI, rad)", "runs", "mean", "std", "5 %", "median", "95 %"
        ));
        for (name, stats) in &self.statistics {
            match stats {
                Some(t) => s.push_str(&format!(
                    "  {name:<24} {:>6} {:>12.5} {:>12.5} {:>12.5} {:>12.5} {:>12.5}\n",
                    t.count, t.mean, t.std, t.p05, t.p50, t.p95
                )),
                None => s.push_str(&format!("  {name:<24} {:>6}   (no run has it)\n", 0)),
            }
        }
        s
    }

    fn json(&self, study: &Study, seconds: f64) -> Value {
        let statistics: Map<String, Value> = self
            .statistics
            .iter()
            .map(|(name, stats)| (name.clone(), json!(stats)))
            .collect();
        json!({
            "aircraft": study.aircraft.name,
            "runs": study.runs,
            "seed": study.seed,
            "seconds": seconds,
            "dispersions": study.dispersions,
            "status": self.counts,
            "handling": self.levels,
            "statistics": statistics,
        })
    }
}
