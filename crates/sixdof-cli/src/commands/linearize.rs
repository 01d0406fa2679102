//! `sixdof linearize`: the derivative ledger and the state-space models at a trim point
//! (or from a derivatives file).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use clap::{Args, ValueEnum};
use serde_json::{json, Map, Value};
use sixdof::linearize::{
    self, file, Axes, DimensionalDerivatives, Linearization, SmallDisturbanceModels,
};
use sixdof::lti::LinearModel;

use crate::args::{AircraftArgs, ConditionArgs};
use crate::report;

#[derive(Args, Debug)]
pub struct LinearizeArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    #[command(flatten)]
    pub condition: ConditionArgs,
    #[command(flatten)]
    pub derivatives: DerivativesArgs,
    /// Axes of the full model's velocity and rate states (the small-disturbance models
    /// are always in the stability axes of the trim).
    #[arg(long, value_enum, default_value_t = AxesArg::Stability, conflicts_with = "derivatives")]
    pub axes: AxesArg,
    /// Print one JSON document (SI units, radians) instead of the tables.
    #[arg(long, conflicts_with = "format")]
    pub json: bool,
    /// Write the matrices for another tool: `matlab` (a script of `ss` models) or `csv`
    /// (one file per matrix, into --out DIR).
    #[arg(long, value_enum)]
    pub format: Option<Format>,
    /// Where the matrices go: the script file (matlab; default stdout), the directory
    /// (--format csv, required), or the JSON file (--json). Without --format the format
    /// follows the extension: FILE.m a MATLAB script, FILE.json the JSON document,
    /// FILE.csv every matrix in one CSV file (model,matrix,row,column,value).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `--derivatives FILE`, which `linearize`, `modes`, `tf` and `analyze` take instead of
/// an aircraft.
#[derive(Args, Debug, Clone, Default)]
pub struct DerivativesArgs {
    /// Build the models from a derivatives file (TOML; see docs/linearize.md) instead of
    /// an aircraft and a flight condition.
    #[arg(long, conflicts_with_all = crate::args::AIRCRAFT_AND_CONDITION)]
    pub derivatives: Option<PathBuf>,
}

impl DerivativesArgs {
    /// The file's path and its derivatives, if a file was given.
    pub fn load(&self) -> Result<Option<(&Path, DimensionalDerivatives)>> {
        match &self.derivatives {
            Some(path) => Ok(Some((path, file::load(path)?))),
            None => Ok(None),
        }
    }
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum AxesArg {
    /// Stability axes of the trim (w0 = 0).
    Stability,
    /// Body axes.
    Body,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// A MATLAB/Octave script defining A, B and `ss` models with state and input names.
    Matlab,
    /// One CSV file per matrix, with state and input names in the header and first column.
    Csv,
}

/// What was linearized: an aircraft at a trim, or a derivatives file.
enum Source {
    Aircraft(Box<sixdof::Aircraft>, Box<Linearization>),
    File(
        PathBuf,
        Box<DimensionalDerivatives>,
        Box<SmallDisturbanceModels>,
    ),
}

pub fn run(args: LinearizeArgs) -> Result<()> {
    let source = match args.derivatives.load()? {
        Some((path, d)) => {
            let models = SmallDisturbanceModels::assemble(&d);
            Source::File(path.to_path_buf(), Box::new(d), Box::new(models))
        }
        None => {
            let aircraft = args.aircraft.load()?;
            let spec = args.condition.spec(&aircraft)?;
            let point = sixdof::trim::trim(&aircraft, &spec)?;
            let axes = match args.axes {
                AxesArg::Stability => Axes::Stability,
                AxesArg::Body => Axes::Body,
            };
            let lin = linearize::linearize(&aircraft, &point, axes);
            Source::Aircraft(Box::new(aircraft), Box::new(lin))
        }
    };
    match output(&args)? {
        Output::Matlab(Some(path)) => {
            crate::output::write(&path, matlab(&source))?;
            crate::emit(&format!("wrote {}\n", path.display()))
        }
        Output::Matlab(None) => crate::emit(&matlab(&source)),
        Output::CsvDirectory(dir) => {
            let written = write_csv(&source, &dir)?;
            crate::emit(&format!(
                "wrote {} to {}\n",
                crate::report::count(written.len(), "file"),
                dir.display()
            ))
        }
        Output::CsvFile(path) => {
            crate::output::write(&path, long_csv(&source)?)?;
            crate::emit(&format!("wrote {}\n", path.display()))
        }
        Output::Json(Some(path)) => {
            let text = serde_json::to_string_pretty(&to_json(&source))? + "\n";
            crate::output::write(&path, text)?;
            crate::emit(&format!("wrote {}\n", path.display()))
        }
        Output::Json(None) => crate::emit_json(&to_json(&source)),
        Output::Tables => crate::emit(&tables(&source)),
    }
}

/// Where and how the models are written.
#[derive(Debug, PartialEq)]
enum Output {
    /// The tables, on stdout.
    Tables,
    /// The JSON document, on stdout or to a file.
    Json(Option<PathBuf>),
    /// A MATLAB/Octave script, on stdout or to a file.
    Matlab(Option<PathBuf>),
    /// One CSV file per matrix, into a directory.
    CsvDirectory(PathBuf),
    /// Every matrix in one long-form CSV file.
    CsvFile(PathBuf),
}

/// The output `--format`, `--json` and `--out` ask for; the format of a bare `--out`
/// from its extension (any case), an extension that names none refused.
fn output(args: &LinearizeArgs) -> Result<Output> {
    let extension = args
        .out
        .as_ref()
        .and_then(|p| p.extension())
        .map(|e| e.to_string_lossy().to_lowercase());
    let out = args.out.clone();
    Ok(match (args.format, args.json, out) {
        (Some(Format::Matlab), _, out) => Output::Matlab(out),
        (Some(Format::Csv), _, Some(dir)) => Output::CsvDirectory(dir),
        (Some(Format::Csv), _, None) => {
            bail!("--format csv writes one file per matrix: give the directory with --out DIR")
        }
        (None, true, None) => Output::Json(None),
        (None, true, Some(path)) => match extension.as_deref() {
            Some("json") => Output::Json(Some(path)),
            _ => bail!(
                "--json --out writes a .json file, not '{}' (for a script or CSV give --format)",
                path.display()
            ),
        },
        (None, false, None) => Output::Tables,
        (None, false, Some(path)) => match extension.as_deref() {
            Some("m") => Output::Matlab(Some(path)),
            Some("json") => Output::Json(Some(path)),
            Some("csv") => Output::CsvFile(path),
            _ => bail!(
                "cannot tell the format of --out '{}' from its name: end it in .m (MATLAB \
                 script), .json or .csv, or give --format matlab or --format csv",
                path.display()
            ),
        },
    })
}

fn models(source: &Source) -> Vec<&LinearModel> {
    match source {
        Source::Aircraft(_, lin) => {
            let mut m = lin.models.all().to_vec();
            m.push(&lin.full);
            m
        }
        Source::File(_, _, models) => models.all().to_vec(),
    }
}

fn derivatives(source: &Source) -> &DimensionalDerivatives {
    match source {
        Source::Aircraft(_, lin) => &lin.derivatives,
        Source::File(_, d, _) => d,
    }
}

/// `{"name", "states": [...], "inputs": [...], "a": [[...]], "b": [[...]]}`.
pub fn model_json(m: &LinearModel) -> Value {
    report::to_json(m)
}

/// The ledger as `{"x_u": ..., ...}` and its units.
pub fn derivatives_json(d: &DimensionalDerivatives) -> (Value, Value) {
    let mut values = Map::new();
    let mut units = Map::new();
    for (name, value, unit) in d.entries() {
        values.insert(name.to_string(), json!(value));
        units.insert(name.to_string(), json!(unit));
    }
    (Value::Object(values), Value::Object(units))
}

/// The reference values of the ledger: `{"u0": ..., "theta0": ..., "g": ..., "ixx": ...}`.
pub fn reference_json(d: &DimensionalDerivatives) -> Value {
    report::to_json(&d.reference)
}

fn to_json(source: &Source) -> Value {
    let d = derivatives(source);
    let (values, units) = derivatives_json(d);
    let mut models_map = Map::new();
    for m in models(source) {
        models_map.insert(m.name.clone(), model_json(m));
    }
    match source {
        Source::Aircraft(aircraft, lin) => json!({
            "units": "SI",
            "trim": report::trim_json(aircraft, &lin.trim),
            "axes": lin.axes.name(),
            "reference": reference_json(d),
            "derivatives": values,
            "derivative_units": units,
            "models": models_map,
            "comparison": report::to_json(&lin.comparisons),
            "coupling": report::to_json(&lin.coupling),
        }),
        Source::File(path, _, _) => json!({
            "units": "SI",
            "derivatives_file": path.display().to_string(),
            "axes": "stability",
            "reference": reference_json(d),
            "derivatives": values,
            "derivative_units": units,
            "models": models_map,
        }),
    }
}

/// A matrix as text, rows and columns named. Entries below 1e-12 of the largest are
/// rounding noise of the trim and are shown as 0 (the JSON and the other formats keep
/// every digit).
pub fn matrix_text(
    name: &str,
    rows: &[String],
    columns: &[String],
    m: &nalgebra::DMatrix<f64>,
) -> String {
    let noise = 1e-12 * m.abs().max();
    let mut s = format!("  {name:<10}");
    for c in columns {
        let _ = write!(s, " {c:>12}");
    }
    s.push('\n');
    for (r, row) in rows.iter().enumerate() {
        let _ = write!(s, "  {row:<10}");
        for c in 0..m.ncols() {
            let x = m[(r, c)];
            if x.abs() <= noise {
                let _ = write!(s, " {:>12}", "0");
            } else {
                let _ = write!(s, " {x:>12.5e}");
            }
        }
        s.push('\n');
    }
    s
}

/// The derivative ledger as a table, three entries a line.
pub fn ledger_text(d: &DimensionalDerivatives) -> String {
    let mut s =
        String::from("dimensional derivatives (per unit mass or inertia, stability axes)\n");
    for (i, (name, value, unit)) in d.entries().iter().enumerate() {
        // Below 1e-12 (SI) a derivative is rounding noise of a zero.
        let value = if value.abs() < 1e-12 { 0.0 } else { *value };
        let _ = write!(s, "  {name:<12}{value:>13.5e} {unit:<11}");
        if i % 3 == 2 {
            s.push('\n');
        }
    }
    s.push_str("\n\n");
    s
}

/// A model's A and B as text, with its states and units.
pub fn model_text(m: &LinearModel) -> String {
    let units: Vec<String> = m
        .states
        .iter()
        .zip(&m.state_units)
        .map(|(s, u)| format!("{s} ({u})"))
        .collect();
    format!(
        "{} model, states {}\n{}{}",
        m.name,
        units.join(", "),
        matrix_text("A", &m.states, &m.states, &m.a),
        matrix_text("B", &m.states, &m.inputs, &m.b)
    )
}

/// The ledger's reference values, one line.
pub fn reference_text(d: &DimensionalDerivatives) -> String {
    let r = &d.reference;
    format!(
        "reference: u0 = {:.4} m/s, theta0 = {:.4} deg, g = {} m/s^2; stability-axis Ixx = {:.5e}, Iyy = {:.5e}, Izz = {:.5e}, Ixz = {:.5e} kg m^2\n",
        r.u0,
        r.theta0.to_degrees(),
        r.g,
        r.ixx,
        r.iyy,
        r.izz,
        r.ixz
    )
}

fn tables(source: &Source) -> String {
    let mut s = String::new();
    let d = derivatives(source);
    match source {
        Source::Aircraft(aircraft, lin) => {
            s.push_str(&format!(
                "linearization of {} at {}\n",
                aircraft.name,
                report::condition_text(&lin.trim)
            ));
            s.push_str(&format!(
                "small-disturbance models in the stability axes of the trim (alpha0 = {:.4} deg); full model in {} axes\n\n",
                lin.trim.outputs.alpha.to_degrees(),
                lin.axes.name()
            ));
        }
        Source::File(path, _, _) => {
            s.push_str(&format!(
                "models from the derivatives file {}\n\n",
                path.display()
            ));
        }
    }
    s.push_str(&reference_text(d));
    s.push('\n');
    s.push_str(&ledger_text(d));
    for m in models(source) {
        s.push_str(&model_text(m));
        s.push('\n');
    }
    if let Source::Aircraft(_, lin) = source {
        s.push_str("the seed's models against the full model (same states, stability axes)\n");
        for c in &lin.comparisons {
            s.push_str(&format!(
                "  {:<20} largest difference {:.3e} ({:.1e} of its row)\n",
                c.model, c.largest_difference, c.largest_relative_difference
            ));
            // Entries grouped by their reason, each reason said once.
            let mut reasons: Vec<&str> = c.differences.iter().map(|x| x.reason.as_str()).collect();
            reasons.dedup();
            for reason in reasons {
                for x in c.differences.iter().filter(|x| x.reason == reason) {
                    s.push_str(&format!(
                        "    {}[{}, {}]: seed {:.5e}, full {:.5e}\n",
                        x.matrix, x.row, x.column, x.seed, x.full
                    ));
                }
                s.push_str(&format!("      because {reason}\n"));
            }
        }
        let c = &lin.coupling;
        s.push_str(&format!(
            "\ncoupling: largest cross term of A {:.3e} (longitudinal rows) / {:.3e} (lateral rows); of B {:.3e} / {:.3e}; largest eigenvalue shift {:.3e} 1/s\n",
            c.a_longitudinal_from_lateral,
            c.a_lateral_from_longitudinal,
            c.b_longitudinal_from_lateral,
            c.b_lateral_from_longitudinal,
            c.largest_shift()
        ));
        for w in &c.warnings {
            s.push_str(&format!("warning: {w}\n"));
        }
    }
    s
}

fn matlab_matrix(m: &nalgebra::DMatrix<f64>) -> String {
    let rows: Vec<String> = (0..m.nrows())
        .map(|r| {
            (0..m.ncols())
                .map(|c| format!("{:.17e}", m[(r, c)]))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    format!("[{}]", rows.join(";\n     "))
}

fn matlab(source: &Source) -> String {
    let mut s = String::from("% sixdof linearize: state-space models, SI units and radians\n");
    match source {
        Source::Aircraft(aircraft, lin) => {
            let _ = writeln!(
                s,
                "% {} at {}",
                aircraft.name,
                report::condition_text(&lin.trim)
            );
        }
        Source::File(path, _, _) => {
            let _ = writeln!(s, "% from the derivatives file {}", path.display());
        }
    }
    for m in models(source) {
        let quoted = |v: &[String]| {
            v.iter()
                .map(|x| format!("'{x}'"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let n = m.states.len();
        let _ = writeln!(s, "\nA_{} = {};", m.name, matlab_matrix(&m.a));
        let _ = writeln!(s, "B_{} = {};", m.name, matlab_matrix(&m.b));
        let _ = writeln!(
            s,
            "sys_{0} = ss(A_{0}, B_{0}, eye({1}), zeros({1}, {2}), 'StateName', {{{3}}}, 'InputName', {{{4}}}, 'OutputName', {{{3}}});",
            m.name,
            n,
            m.inputs.len(),
            quoted(&m.states),
            quoted(&m.inputs)
        );
    }
    s
}

/// Every matrix of every model in one CSV file, one entry a line:
/// `model,matrix,row,column,value` (`matrix` is `A` or `B`; `row` a state, `column` a
/// state or an input; SI units, radians).
fn long_csv(source: &Source) -> Result<String> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(["model", "matrix", "row", "column", "value"])?;
    for m in models(source) {
        for (which, matrix, columns) in [("A", &m.a, &m.states), ("B", &m.b, &m.inputs)] {
            for (r, row) in m.states.iter().enumerate() {
                for (c, column) in columns.iter().enumerate() {
                    let value = matrix[(r, c)].to_string();
                    writer.write_record([m.name.as_str(), which, row, column, &value])?;
                }
            }
        }
    }
    Ok(String::from_utf8(writer.into_inner()?)?)
}

fn write_csv(source: &Source, dir: &Path) -> Result<Vec<PathBuf>> {
    crate::output::create_dir(dir)?;
    let mut written = Vec::new();
    for m in models(source) {
        for (which, matrix, columns) in [("A", &m.a, &m.states), ("B", &m.b, &m.inputs)] {
            let path = dir.join(format!("{}_{}.csv", m.name, which));
            let mut text = format!("state,{}\n", columns.join(","));
            for (r, row) in m.states.iter().enumerate() {
                let values: Vec<String> = (0..matrix.ncols())
                    .map(|c| format!("{:e}", matrix[(r, c)]))
                    .collect();
                let _ = writeln!(text, "{row},{}", values.join(","));
            }
            crate::output::write(&path, text)?;
            written.push(path);
        }
    }
    Ok(written)
}
