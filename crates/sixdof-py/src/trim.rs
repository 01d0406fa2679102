//! `sixdof.TrimPoint`: a trimmed flight condition, and what follows from it: the
//! linearization, the modes, the handling qualities.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use sixdof::analysis::{analyze_point, AnalysisOptions};
use sixdof::linearize::{linearize, Axes};
use sixdof::modes::handling::{AircraftClass, Category};
use sixdof::trim::{Request, Sideslip, TrimPoint};

use crate::aircraft::PyAircraft;
use crate::convert;
use crate::errors::{input, ToPy};

/// What was asked of a trim: the condition and a held throttle, kept to remake it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Asked {
    pub request: Request,
    pub throttle: Option<f64>,
}

/// A sideslip rule from Python: `"zero"`, `"ball"` or an angle, rad.
pub fn sideslip(value: Option<&Bound<'_, PyAny>>) -> PyResult<Sideslip> {
    let Some(value) = value else {
        return Ok(Sideslip::Zero);
    };
    if let Ok(text) = value.extract::<String>() {
        return match text.as_str() {
            "zero" => Ok(Sideslip::Zero),
            "ball" => Ok(Sideslip::ZeroLateralAcceleration),
            _ => Err(input(format!(
                "sideslip '{text}': give zero, ball or an angle (rad)"
            ))),
        };
    }
    value
        .extract::<f64>()
        .map(Sideslip::Given)
        .map_err(|_| input("sideslip takes zero, ball or an angle (rad)"))
}

/// Every number of a request is finite, or the error names it.
pub fn check_finite(asked: &Asked) -> PyResult<()> {
    let r = &asked.request;
    let given = [
        ("altitude", r.altitude),
        ("speed", r.speed),
        ("mach", r.mach),
        ("gamma", Some(r.gamma)),
        ("bank", r.bank),
        ("turn_rate", r.turn_rate),
        ("load_factor", r.load_factor),
        ("pull_up_rate", r.pull_up_rate),
        ("roll_rate", r.roll_rate),
        ("throttle", asked.throttle),
    ];
    match given
        .iter()
        .find(|(_, v)| v.is_some_and(|x| !x.is_finite()))
    {
        Some((name, Some(v))) => Err(input(format!("{name} must be a finite number, got {v}"))),
        _ => Ok(()),
    }
}

/// Trims the aircraft as asked, the GIL released while it solves.
pub fn solve(py: Python<'_>, aircraft: &PyAircraft, asked: Asked) -> PyResult<PyTrimPoint> {
    check_finite(&asked)?;
    let a = aircraft.aircraft.clone();
    let spec = asked.request.spec(&a).map_err(|e| input(e.message))?;
    let point = py
        .detach(move || match asked.throttle {
            Some(t) => sixdof::trim::trim_at_throttle(&a, &spec, t, None),
            None => sixdof::trim::trim(&a, &spec),
        })
        .map_err(|e| e.to_py())?;
    Ok(PyTrimPoint {
        aircraft: aircraft.clone(),
        point,
        asked,
    })
}

/// A trimmed flight condition (SI units, radians; body axes, heading 0).
#[pyclass(module = "sixdof", name = "TrimPoint", frozen)]
pub struct PyTrimPoint {
    pub aircraft: PyAircraft,
    pub point: TrimPoint,
    asked: Asked,
}

/// The analysis options from Python: a MIL-F-8785C class (None: the aircraft's) and a
/// flight-phase category.
pub fn options(aircraft_class: Option<&str>, category: &str) -> PyResult<AnalysisOptions> {
    let class = match aircraft_class {
        None => None,
        Some(text) => Some(AircraftClass::parse(text).ok_or_else(|| {
            input(format!(
                "class '{text}' is not a MIL-F-8785C class (I, II-L, II-C, III or IV)"
            ))
        })?),
    };
    let category = Category::parse(category).ok_or_else(|| {
        input(format!(
            "category '{category}' is not a flight-phase category (A, B or C)"
        ))
    })?;
    Ok(AnalysisOptions { class, category })
}

impl PyTrimPoint {
    /// The keywords that remake this trim.
    fn kwargs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let r = &self.asked.request;
        let d = PyDict::new(py);
        d.set_item("altitude", r.altitude)?;
        d.set_item("speed", r.speed)?;
        d.set_item("mach", r.mach)?;
        d.set_item("gamma", r.gamma)?;
        d.set_item("bank", r.bank)?;
        d.set_item("turn_rate", r.turn_rate)?;
        d.set_item("load_factor", r.load_factor)?;
        match r.sideslip {
            Sideslip::Zero => d.set_item("sideslip", "zero")?,
            Sideslip::ZeroLateralAcceleration => d.set_item("sideslip", "ball")?,
            Sideslip::Given(beta) => d.set_item("sideslip", beta)?,
        }
        d.set_item("pull_up_rate", r.pull_up_rate)?;
        d.set_item("pull_up", r.pull_up)?;
        d.set_item("roll_rate", r.roll_rate)?;
        d.set_item("throttle", self.asked.throttle)?;
        Ok(d)
    }
}

#[pymethods]
impl PyTrimPoint {
    /// The aircraft trimmed.
    #[getter]
    fn aircraft(&self) -> PyAircraft {
        self.aircraft.clone()
    }
    /// Angle of attack, rad.
    #[getter]
    fn alpha(&self) -> f64 {
        self.point.outputs.alpha
    }
    /// Sideslip, rad.
    #[getter]
    fn beta(&self) -> f64 {
        self.point.outputs.beta
    }
    /// True airspeed, m/s.
    #[getter]
    fn airspeed(&self) -> f64 {
        self.point.outputs.airspeed
    }
    /// Mach number.
    #[getter]
    fn mach(&self) -> f64 {
        self.point.outputs.mach
    }
    /// Dynamic pressure, Pa.
    #[getter]
    fn dynamic_pressure(&self) -> f64 {
        self.point.outputs.dynamic_pressure
    }
    /// Altitude, m.
    #[getter]
    fn altitude(&self) -> f64 {
        self.point.spec.altitude
    }
    /// Flight-path angle gamma, rad.
    #[getter]
    fn flight_path_angle(&self) -> f64 {
        self.point.flight_path_angle
    }
    /// Bank angle of the lift (wind-axis roll angle mu), rad.
    #[getter]
    fn bank_angle(&self) -> f64 {
        self.point.flight_path_bank
    }
    /// Turn rate psi', rad/s.
    #[getter]
    fn turn_rate(&self) -> f64 {
        self.point.turn_rate
    }
    /// Normal load factor.
    #[getter]
    fn load_factor(&self) -> f64 {
        self.point.outputs.load_factor
    }
    /// Lateral load factor (body y force per unit weight).
    #[getter]
    fn lateral_load_factor(&self) -> f64 {
        self.point.outputs.lateral_load_factor
    }
    /// Largest translational (m/s^2) or rotational (rad/s^2) acceleration left.
    #[getter]
    fn residual(&self) -> f64 {
        self.point.residual
    }
    /// Iterations the solver took.
    #[getter]
    fn iterations(&self) -> usize {
        self.point.iterations
    }
    /// True for a pull-up or a steady roll, whose accelerations are zero at one instant.
    #[getter]
    fn instantaneous(&self) -> bool {
        self.point.spec.condition.is_instantaneous()
    }
    /// The held throttle where the flight-path angle was solved instead, else None.
    #[getter]
    fn fixed_throttle(&self) -> Option<f64> {
        self.point.fixed_throttle
    }
    /// What the user should know about this trim, in words.
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.point.notes.iter().map(|n| n.to_string()).collect()
    }
    /// The condition: its kind (`wings_level`, `turn`, `pull_up`, `roll`), altitude (m),
    /// airspeed (m/s), gamma (rad) and its own parameters.
    #[getter]
    fn condition<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        use sixdof::trim::{Condition, PullUpBy, TurnBy};
        let spec = &self.point.spec;
        let d = PyDict::new(py);
        d.set_item("kind", spec.condition.kind())?;
        d.set_item("altitude", spec.altitude)?;
        d.set_item("airspeed", spec.airspeed)?;
        d.set_item("gamma", spec.condition.gamma())?;
        match spec.condition {
            Condition::WingsLevel { .. } => {}
            Condition::Turn { by, sideslip, .. } => {
                match by {
                    TurnBy::Rate(w) => d.set_item("turn_rate", w)?,
                    TurnBy::Bank(phi) => d.set_item("bank", phi)?,
                    TurnBy::LoadFactor(n) => d.set_item("load_factor", n)?,
                }
                match sideslip {
                    Sideslip::Zero => d.set_item("sideslip", "zero")?,
                    Sideslip::ZeroLateralAcceleration => {
                        d.set_item("sideslip", "zero_lateral_acceleration")?
                    }
                    Sideslip::Given(beta) => d.set_item("sideslip", beta)?,
                }
            }
            Condition::PullUp { by, .. } => match by {
                PullUpBy::Rate(q) => d.set_item("pitch_rate", q)?,
                PullUpBy::LoadFactor(n) => d.set_item("load_factor", n)?,
            },
            Condition::Roll { rate, .. } => d.set_item("roll_rate", rate)?,
        }
        Ok(d)
    }
    /// The trimmed state by name: `u v w` (m/s), `p q r` (rad/s), `phi theta psi`
    /// (rad), `north east altitude` (m), then any internal states.
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let (states, _) = convert::names(&self.aircraft.aircraft);
        let x = self.point.state.to_array();
        let d = PyDict::new(py);
        for (name, value) in states.iter().zip(x) {
            d.set_item(name, value)?;
        }
        Ok(d)
    }
    /// The trimmed controls by name: surfaces in rad, the throttle and other fractions
    /// 0..1.
    #[getter]
    fn controls<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let (_, controls) = convert::names(&self.aircraft.aircraft);
        let d = PyDict::new(py);
        for (name, slot) in controls {
            d.set_item(name, self.point.controls.slot(slot))?;
        }
        Ok(d)
    }

    /// Linearizes at this trim (in `axes`, `"stability"` or `"body"`): the derivative
    /// ledger, the four small-disturbance models and the full model.
    #[pyo3(signature = (axes="stability"))]
    fn linearize<'py>(slf: &Bound<'py, Self>, axes: &str) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let axes = match axes {
            "stability" => Axes::Stability,
            "body" => Axes::Body,
            other => return Err(input(format!("axes '{other}': give stability or body"))),
        };
        let this = slf.get();
        let aircraft = this.aircraft.aircraft.clone();
        let point = this.point.clone();
        let lin = py.detach(move || linearize(&aircraft, &point, axes));
        let derivatives = PyDict::new(py);
        let units = PyDict::new(py);
        for (name, value, unit) in lin.derivatives.entries() {
            derivatives.set_item(name, value)?;
            units.set_item(name, unit)?;
        }
        let models = PyDict::new(py);
        let m = &lin.models;
        for model in [
            &m.longitudinal,
            &m.longitudinal_alpha,
            &m.lateral,
            &m.lateral_beta,
            &lin.full,
        ] {
            models.set_item(&model.name, convert::model(py, model)?)?;
        }
        let coupling: Vec<String> = lin
            .coupling
            .warnings
            .iter()
            .map(|w| w.to_string())
            .collect();
        let class = py.import("sixdof._results")?.getattr("Linearization")?;
        class.call1((slf, axes.name(), derivatives, units, models, coupling))
    }

    /// The modes: those of the seed's decoupled longitudinal and lateral models, or of
    /// one model (`longitudinal`, `longitudinal_alpha`, `lateral`, `lateral_beta`,
    /// `full`).
    #[pyo3(signature = (model=None))]
    fn modes<'py>(&self, py: Python<'py>, model: Option<&str>) -> PyResult<Bound<'py, PyAny>> {
        let aircraft = self.aircraft.aircraft.clone();
        let point = self.point.clone();
        let analysis =
            py.detach(move || analyze_point(&aircraft, &point, &AnalysisOptions::default()));
        if let Some(note) = analysis
            .notes
            .iter()
            .find(|n| matches!(n, sixdof::analysis::AnalysisNote::NoModes(_)))
        {
            return Err(crate::errors::ModesError::new_err(note.to_string()));
        }
        let modes = match model {
            None => analysis.decoupled_modes(),
            Some(name) => match analysis.model_modes(name) {
                Some(a) => a.modes.clone(),
                None => {
                    let names: Vec<&str> =
                        analysis.modes.iter().map(|a| a.model.as_str()).collect();
                    return Err(input(format!(
                        "model '{name}': the models are {}",
                        names.join(", ")
                    )));
                }
            },
        };
        let results = py.import("sixdof._results")?;
        let class = results.getattr("Mode")?;
        let list = PyList::empty(py);
        for m in &modes {
            list.append(class.call((), Some(&convert::mode(py, m)?))?)?;
        }
        results.getattr("Modes")?.call1((list,))
    }

    /// The whole report at this trim: the trim, the linearization, the modes and the
    /// handling qualities (see `handling` for the keywords).
    #[pyo3(signature = (aircraft_class=None, category="B"))]
    fn analyze<'py>(
        slf: &Bound<'py, Self>,
        aircraft_class: Option<&str>,
        category: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let this = slf.get();
        let report = py.import("sixdof._results")?.getattr("Report")?;
        report.call1((
            slf,
            Self::linearize(slf, "stability")?,
            this.modes(py, None)?,
            this.handling(py, aircraft_class, category)?,
        ))
    }

    fn _repr_html_<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        py.import("sixdof._results")?
            .getattr("trim_html")?
            .call1((slf,))
    }

    /// The MIL-F-8785C handling qualities of the decoupled modes: each criterion's
    /// value, Level and margin to its boundary. `aircraft_class` I, II-L, II-C, III or
    /// IV (default: the aircraft's); `category` A, B (default) or C.
    #[pyo3(signature = (aircraft_class=None, category="B"))]
    fn handling<'py>(
        &self,
        py: Python<'py>,
        aircraft_class: Option<&str>,
        category: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let options = options(aircraft_class, category)?;
        let aircraft = self.aircraft.aircraft.clone();
        let point = self.point.clone();
        let analysis = py.detach(move || analyze_point(&aircraft, &point, &options));
        let notes: Vec<String> = analysis.notes.iter().map(|n| n.to_string()).collect();
        let d = PyDict::new(py);
        d.set_item("notes", notes)?;
        let criteria = PyList::empty(py);
        match &analysis.handling {
            None => {
                d.set_item("level", None::<u8>)?;
                d.set_item("aircraft_class", None::<&str>)?;
                d.set_item("category", options.category.name())?;
                d.set_item("n_alpha", None::<f64>)?;
                d.set_item("cap", None::<f64>)?;
            }
            Some(h) => {
                d.set_item("level", h.level().number())?;
                d.set_item("aircraft_class", h.class.name())?;
                d.set_item("category", h.category.name())?;
                d.set_item("n_alpha", h.n_alpha)?;
                d.set_item("cap", h.cap)?;
                for c in &h.criteria {
                    let e = PyDict::new(py);
                    e.set_item("name", c.name)?;
                    e.set_item("mode", &c.mode)?;
                    e.set_item("paragraph", c.paragraph)?;
                    e.set_item("unit", c.unit)?;
                    e.set_item("value", c.value)?;
                    e.set_item("level", c.level.number())?;
                    e.set_item("boundary", c.boundary)?;
                    e.set_item("boundary_level", c.boundary_level.and_then(|l| l.number()))?;
                    e.set_item("margin", c.margin)?;
                    e.set_item("note", c.note.clone())?;
                    criteria.append(e)?;
                }
            }
        }
        d.set_item("criteria", criteria)?;
        let class = py.import("sixdof._results")?.getattr("Handling")?;
        class.call((), Some(&d))
    }

    fn __repr__(&self) -> String {
        let p = &self.point;
        format!(
            "<sixdof.TrimPoint {} {} at {:.0} m, {:.2} m/s: alpha {:.3} deg, elevator {:.3} deg, throttle {:.3}>",
            self.aircraft.aircraft.name,
            p.spec.condition.kind(),
            p.spec.altitude,
            p.spec.airspeed,
            p.outputs.alpha.to_degrees(),
            p.controls.elevator.to_degrees(),
            p.controls.throttle
        )
    }

    /// Pickles as the aircraft and the keywords of the trim: unpickled, it is trimmed
    /// again (the same point: the solver is deterministic).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let restore = py.import("sixdof")?.getattr("_restore_trim")?;
        let args = (self.aircraft.clone(), self.kwargs(py)?).into_pyobject(py)?;
        PyTuple::new(py, [restore.into_any(), args.into_any()])
    }
}

/// The request of `Aircraft.trim`'s keywords.
#[allow(clippy::too_many_arguments)]
pub fn asked(
    altitude: Option<f64>,
    speed: Option<f64>,
    mach: Option<f64>,
    gamma: f64,
    bank: Option<f64>,
    turn_rate: Option<f64>,
    load_factor: Option<f64>,
    sideslip_rule: Option<&Bound<'_, PyAny>>,
    pull_up_rate: Option<f64>,
    pull_up: bool,
    roll_rate: Option<f64>,
    throttle: Option<f64>,
) -> PyResult<Asked> {
    Ok(Asked {
        request: Request {
            altitude,
            speed,
            mach,
            gamma,
            bank,
            turn_rate,
            load_factor,
            sideslip: sideslip(sideslip_rule)?,
            pull_up_rate,
            pull_up,
            roll_rate,
        },
        throttle,
    })
}

/// Seconds one trim of `aircraft` at `altitude` (m) and `speed` (m/s) takes in Rust, the
/// median of `repeat` calls, with the spec made once as `Aircraft.trim` makes it: what
/// the Python call's overhead is measured against (`bench/python_overhead.py`).
#[pyfunction]
pub fn rust_trim_seconds(
    py: Python<'_>,
    aircraft: &PyAircraft,
    altitude: f64,
    speed: f64,
    repeat: usize,
) -> PyResult<f64> {
    let a = aircraft.aircraft.clone();
    let request = Request {
        altitude: Some(altitude),
        speed: Some(speed),
        ..Request::default()
    };
    let spec = request.spec(&a).map_err(|e| input(e.message))?;
    py.detach(move || {
        let mut times: Vec<f64> = (0..repeat.max(1))
            .map(|_| {
                let start = std::time::Instant::now();
                let point = sixdof::trim::trim(&a, &spec);
                let t = start.elapsed().as_secs_f64();
                std::hint::black_box(point)
                    .map(|_| t)
                    .map_err(|e| e.to_py())
            })
            .collect::<PyResult<_>>()?;
        times.sort_by(f64::total_cmp);
        Ok(times[times.len() / 2])
    })
}
