//! `sixdof.Aircraft`: a built-in aircraft or an aircraft file, with what remakes it on
//! another machine (its files' texts travel with it when pickled).

use std::cell::RefCell;
use std::path::Path;
use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use sixdof::aircraft::{builtin, file};
use sixdof::atmosphere::Atmosphere;
use sixdof::Aircraft;

use crate::errors::{input, FileError, ToPy};
use crate::trim::PyTrimPoint;

/// Where an aircraft came from: what remakes it.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// A built-in aircraft, by name.
    Builtin(String),
    /// An aircraft file: the name it is shown by, its text and the DAVE-ML files it
    /// reads, each `(name as the file gives it, text, name shown)`.
    File {
        file: String,
        text: String,
        components: Vec<(String, String, String)>,
    },
}

/// An aircraft, ready to trim, linearize, simulate and sweep.
///
/// `Aircraft.builtin(name)` or `Aircraft.load(path)` (any file the program reads; a
/// built-in name too), each with an optional atmosphere (`"us1976"`,
/// `"stevens-lewis"`) and settings `{name: value}` of the model's parameters (`xcg`,
/// fraction of the mean chord) and held controls (`flaps`: rad for an angle, else a
/// fraction), SI.
#[pyclass(module = "sixdof", name = "Aircraft", frozen)]
#[derive(Clone)]
pub struct PyAircraft {
    pub aircraft: Arc<Aircraft>,
    source: Arc<Source>,
    atmosphere: Option<String>,
    settings: Vec<(String, f64)>,
}

impl PyAircraft {
    fn make(
        source: Source,
        base: Aircraft,
        atmosphere: Option<String>,
        settings: Vec<(String, f64)>,
    ) -> PyResult<Self> {
        let mut aircraft = base;
        if let Some(name) = &atmosphere {
            aircraft.environment.atmosphere = match name.as_str() {
                "us1976" => Atmosphere::Us1976,
                "stevens-lewis" => Atmosphere::StevensLewis,
                other => {
                    return Err(input(format!(
                        "atmosphere '{other}': the atmospheres are us1976 and stevens-lewis"
                    )))
                }
            };
        }
        for (name, value) in &settings {
            if !value.is_finite() {
                return Err(input(format!("{name}: {value} is not a finite number")));
            }
            aircraft
                .set(name, *value)
                .map_err(|e| input(format!("{name}={value}: {e}")))?;
        }
        Ok(Self {
            aircraft: Arc::new(aircraft),
            source: Arc::new(source),
            atmosphere,
            settings,
        })
    }

    /// A copy with another aircraft (a swept mass or CG), remade the same way.
    pub fn with_aircraft(&self, aircraft: Aircraft) -> Self {
        Self {
            aircraft: Arc::new(aircraft),
            ..self.clone()
        }
    }
}

/// The settings dict as `(name, value)` pairs, in the dict's order.
fn settings_of(settings: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, f64)>> {
    let Some(dict) = settings else {
        return Ok(Vec::new());
    };
    dict.iter()
        .map(|(k, v)| {
            let name: String = k.extract()?;
            let value: f64 = v
                .extract()
                .map_err(|_| input(format!("setting {name}: give a number (SI)")))?;
            Ok((name, value))
        })
        .collect()
}

/// Reads an aircraft file as the program does, keeping the texts of it and of every
/// file it reads.
fn read_file(path: &str) -> Result<Source, sixdof::aircraft::file::FileError> {
    let text = sixdof::io::read_capped(Path::new(path)).map_err(|reason| {
        sixdof::aircraft::file::FileError::Read {
            path: path.to_string(),
            reason,
        }
    })?;
    Ok(Source::File {
        file: path.to_string(),
        text,
        components: Vec::new(),
    })
}

/// Parses a file source: the first time (`from_disk`) its DAVE-ML files are read from
/// beside it and recorded in the source; afterwards they come from the record.
fn parse_file(source: &mut Source, from_disk: bool) -> PyResult<Aircraft> {
    let Source::File {
        file,
        text,
        components,
    } = source
    else {
        return Err(input("not a file"));
    };
    let dir = Path::new(file.as_str())
        .parent()
        .unwrap_or(Path::new("."))
        .to_path_buf();
    let read = RefCell::new(Vec::new());
    let recorded = components.clone();
    let resolve = |name: &str| -> Result<(String, String), String> {
        if from_disk {
            let path = dir.join(name);
            let text = sixdof::io::read_capped(&path)
                .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            let shown = path.display().to_string();
            read.borrow_mut()
                .push((name.to_string(), text.clone(), shown.clone()));
            Ok((text, shown))
        } else {
            recorded
                .iter()
                .find(|(n, _, _)| n == name)
                .map(|(_, t, s)| (t.clone(), s.clone()))
                .ok_or_else(|| format!("{name} did not travel with the aircraft"))
        }
    };
    let aircraft = file::parse_with(text, file, &resolve).map_err(|e| e.to_py())?;
    if from_disk {
        *components = read.into_inner();
    }
    Ok(aircraft)
}

#[pymethods]
impl PyAircraft {
    /// A built-in aircraft by name (`navion`, `b747`, `aerosonde`, `f16-nesc`, `f16`).
    #[staticmethod]
    #[pyo3(signature = (name, atmosphere=None, settings=None))]
    fn builtin(
        name: &str,
        atmosphere: Option<String>,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let base = builtin::get(name).ok_or_else(|| {
            FileError::new_err(format!(
                "no built-in aircraft named '{name}' (built-in: {})",
                builtin::names().join(", ")
            ))
        })?;
        Self::make(
            Source::Builtin(name.to_string()),
            base,
            atmosphere,
            settings_of(settings)?,
        )
    }

    /// A built-in aircraft by name, or else the aircraft file at that path: whatever the
    /// program's `--aircraft` reads.
    #[staticmethod]
    #[pyo3(signature = (path, atmosphere=None, settings=None))]
    fn load(
        path: &str,
        atmosphere: Option<String>,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let settings = settings_of(settings)?;
        if let Some(base) = builtin::get(path) {
            return Self::make(
                Source::Builtin(path.to_string()),
                base,
                atmosphere,
                settings,
            );
        }
        if !Path::new(path).exists() {
            return Err(builtin::load(path)
                .err()
                .map_or_else(|| input(format!("cannot load '{path}'")), |e| e.to_py()));
        }
        let mut source = read_file(path).map_err(|e| e.to_py())?;
        let base = parse_file(&mut source, true)?;
        Self::make(source, base, atmosphere, settings)
    }

    /// The aircraft's name.
    #[getter]
    fn name(&self) -> &str {
        &self.aircraft.name
    }

    /// What the aircraft is.
    #[getter]
    fn description(&self) -> &str {
        &self.aircraft.description
    }

    /// Mass, kg.
    #[getter]
    fn mass(&self) -> f64 {
        self.aircraft.mass.mass
    }

    /// The names of its controls: `elevator aileron rudder throttle`, then any further
    /// ones (`flaps`).
    #[getter]
    fn controls(&self) -> Vec<String> {
        self.aircraft
            .controls
            .names()
            .into_iter()
            .map(String::from)
            .collect()
    }

    /// The unit of each control: `rad` for a surface, `1` for a fraction or a switch, `m`
    /// or `m/s` for a control law's length or speed command.
    #[getter]
    fn control_units(&self) -> Vec<(String, String)> {
        self.aircraft
            .controls
            .defs()
            .iter()
            .map(|d| (d.name.clone(), d.unit.symbol().to_string()))
            .collect()
    }

    /// The names of the states: the 12 rigid-body states, then the force models'
    /// internal states.
    #[getter]
    fn states(&self) -> Vec<String> {
        sixdof::state::STATE_NAMES
            .iter()
            .map(|s| s.to_string())
            .chain(
                self.aircraft
                    .internal_states()
                    .iter()
                    .map(|(n, _)| n.to_string()),
            )
            .collect()
    }

    /// The reference condition: `(altitude m, speed m/s)`, the default of a trim.
    #[getter]
    fn reference(&self) -> (f64, f64) {
        (
            self.aircraft.reference.altitude,
            self.aircraft.reference.speed,
        )
    }

    /// Trims for a steady condition (SI, radians): altitude (m) and speed (m/s) or
    /// mach (defaults: the reference condition), gamma (rad); a turn by bank (rad),
    /// turn_rate (rad/s) or load_factor, with sideslip `"zero"`, `"ball"` or an angle;
    /// a pull-up by pull_up_rate (rad/s) or load_factor with pull_up=True; a roll by
    /// roll_rate (rad/s); throttle (0..1) held, the flight-path angle solved instead.
    #[pyo3(signature = (altitude=None, speed=None, *, mach=None, gamma=0.0, bank=None, turn_rate=None, load_factor=None, sideslip=None, pull_up_rate=None, pull_up=false, roll_rate=None, throttle=None))]
    #[allow(clippy::too_many_arguments)]
    fn trim(
        &self,
        py: Python<'_>,
        altitude: Option<f64>,
        speed: Option<f64>,
        mach: Option<f64>,
        gamma: f64,
        bank: Option<f64>,
        turn_rate: Option<f64>,
        load_factor: Option<f64>,
        sideslip: Option<&Bound<'_, PyAny>>,
        pull_up_rate: Option<f64>,
        pull_up: bool,
        roll_rate: Option<f64>,
        throttle: Option<f64>,
    ) -> PyResult<PyTrimPoint> {
        let asked = crate::trim::asked(
            altitude,
            speed,
            mach,
            gamma,
            bank,
            turn_rate,
            load_factor,
            sideslip,
            pull_up_rate,
            pull_up,
            roll_rate,
            throttle,
        )?;
        crate::trim::solve(py, self, asked)
    }

    /// Simulates the nonlinear equations for `duration` s at output (and RK4) step `dt`
    /// s from a trim (default: the reference condition's), with control inputs in the
    /// program's `--input` form (`elevator:doublet:2deg:1s:1s`); method `rk4` or `dp45`.
    /// A `History`.
    #[pyo3(signature = (duration, dt=0.01, trim=None, inputs=Vec::new(), method="rk4"))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        duration: f64,
        dt: f64,
        trim: Option<&Bound<'py, PyTrimPoint>>,
        inputs: Vec<String>,
        method: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        crate::simulate::run(py, self, duration, dt, trim, inputs, method)
    }

    fn __repr__(&self) -> String {
        format!(
            "<sixdof.Aircraft {}: {}>",
            self.aircraft.name, self.aircraft.description
        )
    }

    /// Pickles as the source (a built-in name, or the file's text and the texts of the
    /// DAVE-ML files it reads), the atmosphere and the settings.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let source = match self.source.as_ref() {
            Source::Builtin(name) => ("builtin", name.clone(), String::new(), Vec::new()),
            Source::File {
                file,
                text,
                components,
            } => ("file", file.clone(), text.clone(), components.clone()),
        };
        let restore = py.import("sixdof")?.getattr("_restore_aircraft")?;
        let state = (source, self.atmosphere.clone(), self.settings.clone());
        PyTuple::new(
            py,
            [restore.into_any(), (state,).into_pyobject(py)?.into_any()],
        )
    }

    /// Remakes a pickled aircraft (see `__reduce__`).
    #[staticmethod]
    #[allow(clippy::type_complexity)]
    fn _restore(
        state: (
            (String, String, String, Vec<(String, String, String)>),
            Option<String>,
            Vec<(String, f64)>,
        ),
    ) -> PyResult<Self> {
        let ((kind, name, text, components), atmosphere, settings) = state;
        let (source, base) = match kind.as_str() {
            "builtin" => {
                let base = builtin::get(&name)
                    .ok_or_else(|| input(format!("no built-in aircraft named '{name}'")))?;
                (Source::Builtin(name), base)
            }
            _ => {
                let mut source = Source::File {
                    file: name,
                    text,
                    components,
                };
                let base = parse_file(&mut source, false)?;
                (source, base)
            }
        };
        Self::make(source, base, atmosphere, settings)
    }
}
