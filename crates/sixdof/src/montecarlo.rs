//! Monte Carlo studies: an aircraft's mass, inertias, CG, aerodynamic coefficients,
//! model parameters and initial state dispersed about their nominal values, each run
//! trimmed, analysed as a sweep point is ([`analyze_envelope_point`]) and, where asked,
//! simulated from its trim.
//!
//! Each run draws its values from its own generator, PCG-64 seeded with the study's seed
//! on the stream of the run's index, one draw per dispersion in the order given, then the
//! seed of its turbulence: a run's result depends on the study's seed and its index only,
//! so the runs may be split among threads or machines in any way ([`run`]).

use rand_distr::{Distribution as _, StandardNormal, Uniform};
use rand_pcg::Pcg64;

use crate::aircraft::{Aircraft, COEFFICIENTS};
use crate::analysis::{analyze_envelope_point, AnalysisOptions, EnvelopePoint};
use crate::frames::wind_to_body;
use crate::simulate::{simulate_in, Options};
use crate::state::State;
use crate::trim::{trim, TrimError, TrimPoint, TrimSpec};
use crate::world::World;

/// The most runs a study may have.
pub const MAX_RUNS: usize = 100_000_000;

/// A quantity a study disperses.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub enum Quantity {
    /// Mass, kg (the inertias are dispersed on their own).
    Mass,
    /// Moment of inertia about x, kg m^2.
    Ixx,
    /// Moment of inertia about y, kg m^2.
    Iyy,
    /// Moment of inertia about z, kg m^2.
    Izz,
    /// Product of inertia `integral of x z dm`, kg m^2.
    Ixz,
    /// The CG's displacement along body axis 0, 1 or 2 (x forward, y right, z down), m;
    /// nominal 0 ([`crate::aircraft::LoadAdjustment::cg_offset`]).
    Cg(usize),
    /// The factor on a body-axis aerodynamic coefficient, `CX CY CZ Cl Cm Cn` by index;
    /// nominal 1 ([`crate::aircraft::LoadAdjustment::coefficient_factors`]).
    Coefficient(usize),
    /// A parameter of the aircraft's model (`xcg`), in its unit.
    Parameter(String),
    /// A quantity of the initial state, added to the trim's before the run is simulated.
    Initial(Initial),
}

/// A quantity of the initial state a study disperses.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// Airspeed, m/s, at the trim's alpha and beta.
    Speed,
    /// Angle of attack, rad, at the trim's airspeed and pitch angle.
    Alpha,
    /// Sideslip, rad, at the trim's airspeed.
    Beta,
    /// Roll rate, rad/s.
    P,
    /// Pitch rate, rad/s.
    Q,
    /// Yaw rate, rad/s.
    R,
    /// Roll angle, rad.
    Phi,
    /// Pitch angle, rad.
    Theta,
    /// Heading, rad.
    Psi,
}

impl Initial {
    /// Every one, in the order of [`Initial::name`].
    pub const ALL: [Initial; 9] = [
        Initial::Speed,
        Initial::Alpha,
        Initial::Beta,
        Initial::P,
        Initial::Q,
        Initial::R,
        Initial::Phi,
        Initial::Theta,
        Initial::Psi,
    ];

    /// The name on the command line and in the output (`speed`, `alpha`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Initial::Speed => "speed",
            Initial::Alpha => "alpha",
            Initial::Beta => "beta",
            Initial::P => "p",
            Initial::Q => "q",
            Initial::R => "r",
            Initial::Phi => "phi",
            Initial::Theta => "theta",
            Initial::Psi => "psi",
        }
    }
}

impl Quantity {
    /// The name on the command line and in the output columns: `mass`, `ixx`, `cg_x`,
    /// `CZ`, a parameter's name, `initial_alpha`.
    pub fn name(&self) -> String {
        match self {
            Quantity::Mass => "mass".into(),
            Quantity::Ixx => "ixx".into(),
            Quantity::Iyy => "iyy".into(),
            Quantity::Izz => "izz".into(),
            Quantity::Ixz => "ixz".into(),
            Quantity::Cg(axis) => format!("cg_{}", ["x", "y", "z"][*axis]),
            Quantity::Coefficient(i) => COEFFICIENTS[*i].into(),
            Quantity::Parameter(name) => name.clone(),
            Quantity::Initial(q) => format!("initial_{}", q.name()),
        }
    }

    /// The quantity of a name of [`Quantity::name`] (without `initial_` for the initial
    /// state's, which [`Quantity::initial`] reads), or a parameter of `aircraft`.
    pub fn parse(name: &str, aircraft: &Aircraft) -> Result<Self, String> {
        let fixed = match name {
            "mass" => Some(Quantity::Mass),
            "ixx" => Some(Quantity::Ixx),
            "iyy" => Some(Quantity::Iyy),
            "izz" => Some(Quantity::Izz),
            "ixz" => Some(Quantity::Ixz),
            "cg_x" => Some(Quantity::Cg(0)),
            "cg_y" => Some(Quantity::Cg(1)),
            "cg_z" => Some(Quantity::Cg(2)),
            _ => None,
        };
        if let Some(q) = fixed {
            return Ok(q);
        }
        if let Some(i) = COEFFICIENTS.iter().position(|c| *c == name) {
            return Ok(Quantity::Coefficient(i));
        }
        if let Some(q) = name
            .strip_prefix("initial_")
            .and_then(|n| Initial::ALL.into_iter().find(|q| q.name() == n))
        {
            return Ok(Quantity::Initial(q));
        }
        if aircraft.parameters().iter().any(|p| p.name == name) {
            return Ok(Quantity::Parameter(name.to_string()));
        }
        let parameters: Vec<String> = aircraft.parameters().into_iter().map(|p| p.name).collect();
        let initial: Vec<String> = Initial::ALL
            .iter()
            .map(|q| format!("initial_{}", q.name()))
            .collect();
        Err(format!(
            "no quantity '{name}' to disperse: mass, ixx, iyy, izz, ixz, cg_x, cg_y, cg_z, {}, {}{}",
            COEFFICIENTS.join(", "),
            initial.join(", "),
            if parameters.is_empty() {
                String::new()
            } else {
                format!(", or a parameter of {}: {}", aircraft.name, parameters.join(", "))
            }
        ))
    }

    /// The SI unit of its values.
    pub fn unit(&self, aircraft: &Aircraft) -> &'static str {
        match self {
            Quantity::Mass => "kg",
            Quantity::Ixx | Quantity::Iyy | Quantity::Izz | Quantity::Ixz => "kg m^2",
            Quantity::Cg(_) => "m",
            Quantity::Coefficient(_) => "1",
            Quantity::Parameter(name) => aircraft
                .parameters()
                .into_iter()
                .find(|p| &p.name == name)
                .map_or("1", |p| p.unit),
            Quantity::Initial(Initial::Speed) => "m/s",
            Quantity::Initial(Initial::P | Initial::Q | Initial::R) => "rad/s",
            Quantity::Initial(_) => "rad",
        }
    }

    /// Its nominal value: the aircraft's, 0 for a CG displacement and an initial
    /// perturbation, 1 for a coefficient's factor. A perturbation's percentage is of the
    /// trim's value ([`Study::nominal_initial`]).
    fn nominal(&self, aircraft: &Aircraft) -> f64 {
        let m = &aircraft.mass;
        match self {
            Quantity::Mass => m.mass,
            Quantity::Ixx => m.ixx,
            Quantity::Iyy => m.iyy,
            Quantity::Izz => m.izz,
            Quantity::Ixz => m.ixz,
            Quantity::Cg(_) | Quantity::Initial(_) => 0.0,
            Quantity::Coefficient(_) => 1.0,
            Quantity::Parameter(name) => aircraft
                .parameters()
                .into_iter()
                .find(|p| &p.name == name)
                .map_or(0.0, |p| p.value),
        }
    }
}

/// How a dispersion's values spread about the nominal.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Distribution {
    /// Normal, with this standard deviation.
    Normal,
    /// Uniform within plus or minus this half-width.
    Uniform,
}

/// The size of a spread: absolute (in the quantity's SI unit) or a percentage of the
/// nominal value.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spread {
    /// In the quantity's SI unit.
    Absolute(f64),
    /// Percent of the nominal value.
    Percent(f64),
}

/// One dispersed quantity: `value = nominal + size * n`, with `n` standard normal or
/// uniform in [-1, 1].
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct Dispersion {
    /// What is dispersed.
    pub quantity: Quantity,
    /// Normal (size is the standard deviation) or uniform (size is the half-width).
    pub distribution: Distribution,
    /// The size.
    pub spread: Spread,
}

impl Dispersion {
    /// A dispersion as the program and the Python package take it,
    /// `QUANTITY:normal|uniform:SIZE`: SIZE a percentage (`5%`) or a value in the
    /// quantity's unit (`50kg`, `0.05m`, `1deg/s`; a bare number SI, or degrees for an
    /// angle, [`crate::units::parse`]).
    pub fn parse(text: &str, aircraft: &Aircraft) -> Result<Self, String> {
        use crate::units::{parse, Kind};
        let fields: Vec<&str> = text.split(':').collect();
        let [name, distribution, size] = fields.as_slice() else {
            return Err(format!(
                "a dispersion is QUANTITY:normal|uniform:SIZE, e.g. mass:normal:5%; got '{text}'"
            ));
        };
        let quantity = Quantity::parse(name, aircraft).map_err(|e| format!("{text}: {e}"))?;
        let distribution = match *distribution {
            "normal" => Distribution::Normal,
            "uniform" => Distribution::Uniform,
            other => return Err(format!("{text}: '{other}' is not normal or uniform")),
        };
        let number = |s: &str| match s.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(format!("{text}: '{s}' is not a finite number")),
        };
        let spread = match size.strip_suffix('%') {
            Some(p) => Spread::Percent(number(p)?),
            None => {
                let kind = match &quantity {
                    Quantity::Mass => Some(Kind::Mass),
                    Quantity::Cg(_) => Some(Kind::Length),
                    Quantity::Initial(Initial::Speed) => Some(Kind::Speed),
                    Quantity::Initial(Initial::P | Initial::Q | Initial::R) => {
                        Some(Kind::AngularRate)
                    }
                    Quantity::Initial(_) => Some(Kind::Angle),
                    _ => None,
                };
                Spread::Absolute(match kind {
                    Some(kind) => parse(size, kind).map_err(|e| format!("{text}: {e}"))?,
                    None => number(size)?,
                })
            }
        };
        Ok(Self {
            quantity,
            distribution,
            spread,
        })
    }
}

/// Where the runs are simulated: for how long, with which inputs, in which world.
#[derive(Debug, Clone)]
pub struct Flight {
    /// Duration and step (RK4 or Dormand-Prince) and the control inputs.
    pub options: Options,
    /// The world: its turbulence's seed is each run's own.
    pub world: World,
}

/// A Monte Carlo study.
#[derive(Debug, Clone)]
pub struct Study {
    /// The nominal aircraft.
    pub aircraft: Aircraft,
    /// The flight condition each run is trimmed at.
    pub condition: TrimSpec,
    /// The dispersions, drawn in this order.
    pub dispersions: Vec<Dispersion>,
    /// Number of runs.
    pub runs: usize,
    /// The study's seed.
    pub seed: u64,
    /// How the handling qualities are rated.
    pub analysis: AnalysisOptions,
    /// The simulation of each run from its trim, if asked.
    pub flight: Option<Flight>,
}

/// What a simulated run did: the extremes of its flight.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct FlightSummary {
    /// The time flown, s (the duration, or where the run stopped early).
    pub time: f64,
    /// Why it stopped early, in words, if it did.
    pub stop: Option<String>,
    /// The largest angle of attack, rad.
    pub alpha_max: f64,
    /// The smallest angle of attack, rad.
    pub alpha_min: f64,
    /// The largest sideslip magnitude, rad.
    pub beta_max: f64,
    /// The largest load factor.
    pub load_factor_max: f64,
    /// The smallest load factor.
    pub load_factor_min: f64,
    /// The largest roll-angle magnitude, rad.
    pub phi_max: f64,
    /// The lowest altitude, m.
    pub altitude_min: f64,
    /// The airspeed at the end, m/s.
    pub airspeed_final: f64,
}

/// Why a run has no result.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RunError {
    /// The dispersed aircraft is not a physical one (a negative mass, an inertia tensor
    /// that is not positive definite, a parameter out of its range).
    #[error("{0}")]
    Aircraft(String),
    /// Its trim failed.
    #[error(transparent)]
    Trim(#[from] TrimError),
    /// Its simulation could not start.
    #[error("{0}")]
    Simulation(String),
}

/// One run of a study.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone)]
pub struct Run {
    /// Its index, 0-based.
    pub index: usize,
    /// The dispersed values, SI, in the order of the dispersions.
    pub values: Vec<f64>,
    /// The seed of its turbulence, if it is simulated in turbulence.
    pub turbulence_seed: Option<u64>,
    /// Its result.
    #[cfg_attr(
        feature = "serde",
        serde(serialize_with = "crate::sweep::serialize_outcome")
    )]
    pub outcome: Result<RunResult, RunError>,
}

/// The result of a run that trimmed.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The trim, its modes and handling qualities.
    pub point: EnvelopePoint,
    /// Its flight, if simulated.
    pub flight: Option<FlightSummary>,
}

impl Study {
    /// Why the study cannot run, if it cannot: no runs or too many, a spread that is not
    /// a finite number at least 0, a percentage of a quantity whose nominal is 0.
    pub fn check(&self) -> Result<(), String> {
        if self.runs == 0 || self.runs > MAX_RUNS {
            return Err(format!(
                "a study has 1 to {MAX_RUNS} runs, got {}",
                self.runs
            ));
        }
        for d in &self.dispersions {
            let (Spread::Absolute(size) | Spread::Percent(size)) = d.spread;
            if !(size.is_finite() && size >= 0.0) {
                return Err(format!(
                    "the spread of {} must be a finite number at least 0, got {size}",
                    d.quantity.name()
                ));
            }
            let zero_nominal = matches!(d.quantity, Quantity::Cg(_))
                || matches!(
                    d.quantity,
                    Quantity::Initial(
                        Initial::Beta | Initial::P | Initial::Q | Initial::R | Initial::Psi
                    )
                );
            if zero_nominal && matches!(d.spread, Spread::Percent(_)) {
                return Err(format!(
                    "{} is dispersed about 0: give its spread in its unit, not in percent",
                    d.quantity.name()
                ));
            }
            if matches!(d.quantity, Quantity::Initial(_)) && self.flight.is_none() {
                return Err(format!(
                    "{} disperses the start of a simulation: simulate the runs",
                    d.quantity.name()
                ));
            }
        }
        Ok(())
    }

    /// The nominal value of an initial-state quantity at a trim: the value a percentage
    /// is of.
    fn nominal_initial(q: Initial, point: &TrimPoint) -> f64 {
        let x = &point.state;
        match q {
            Initial::Speed => point.outputs.airspeed,
            Initial::Alpha => point.outputs.alpha,
            Initial::Beta => point.outputs.beta,
            Initial::P => x.p,
            Initial::Q => x.q,
            Initial::R => x.r,
            Initial::Phi => x.phi,
            Initial::Theta => x.theta,
            Initial::Psi => x.psi,
        }
    }
}

/// The standard draws of run `index` (one per dispersion: standard normal, or uniform
/// in [-1, 1]) and its turbulence seed.
fn draws(study: &Study, index: usize) -> (Vec<f64>, u64) {
    let mut generator = Pcg64::new(u128::from(study.seed), index as u128);
    let uniform = Uniform::new_inclusive(-1.0, 1.0).expect("a finite interval");
    let n = study
        .dispersions
        .iter()
        .map(|d| match d.distribution {
            Distribution::Normal => StandardNormal.sample(&mut generator),
            Distribution::Uniform => uniform.sample(&mut generator),
        })
        .collect();
    let seed = rand_distr::StandardUniform.sample(&mut generator);
    (n, seed)
}

/// `nominal + size n`.
fn dispersed(spread: Spread, nominal: f64, n: f64) -> f64 {
    match spread {
        Spread::Absolute(size) => nominal + size * n,
        Spread::Percent(p) => nominal + nominal.abs() * p / 100.0 * n,
    }
}

/// Run `index` of a study ([`Study::check`] it first): its aircraft dispersed, trimmed at
/// the study's condition, analysed and, where asked, simulated from its trim with its
/// initial state dispersed. The same for the same study and index wherever it runs.
pub fn run(study: &Study, index: usize) -> Run {
    let (n, seed) = draws(study, index);
    let mut values = vec![0.0; study.dispersions.len()];
    let turbulence_seed = study
        .flight
        .as_ref()
        .and_then(|f| f.world.turbulence.as_ref())
        .map(|_| seed);
    let outcome = evaluate(study, &n, &mut values, turbulence_seed);
    Run {
        index,
        values,
        turbulence_seed,
        outcome,
    }
}

/// The dispersed aircraft, its trim, analysis and flight; `values` gets the dispersed
/// values as they are known (an initial state's once the trim is).
fn evaluate(
    study: &Study,
    n: &[f64],
    values: &mut [f64],
    turbulence_seed: Option<u64>,
) -> Result<RunResult, RunError> {
    let base = &study.aircraft;
    let mut aircraft = base.clone();
    for (i, d) in study.dispersions.iter().enumerate() {
        if matches!(d.quantity, Quantity::Initial(_)) {
            continue;
        }
        let value = dispersed(d.spread, d.quantity.nominal(base), n[i]);
        values[i] = value;
        let m = &mut aircraft.mass;
        match &d.quantity {
            Quantity::Mass => m.mass = value,
            Quantity::Ixx => m.ixx = value,
            Quantity::Iyy => m.iyy = value,
            Quantity::Izz => m.izz = value,
            Quantity::Ixz => m.ixz = value,
            Quantity::Cg(axis) => aircraft.adjustment.cg_offset[*axis] = value,
            Quantity::Coefficient(c) => aircraft.adjustment.coefficient_factors[*c] = value,
            Quantity::Parameter(name) => aircraft
                .set(name, value)
                .map_err(|e| RunError::Aircraft(e.to_string()))?,
            Quantity::Initial(_) => {}
        }
    }
    aircraft
        .mass
        .check()
        .map_err(|(field, why)| RunError::Aircraft(format!("{field}: {why}")))?;
    let point = trim(&aircraft, &study.condition)?;
    let analysis = analyze_envelope_point(&aircraft, &point, &study.analysis);
    let flight = match &study.flight {
        None => None,
        Some(flight) => {
            let mut start = point.state;
            let mut perturb = [0.0; 9];
            for (i, d) in study.dispersions.iter().enumerate() {
                if let Quantity::Initial(q) = d.quantity {
                    let nominal = Study::nominal_initial(q, &point);
                    let value = dispersed(d.spread, nominal, n[i]);
                    values[i] = value;
                    perturb[q as usize] += value - nominal;
                }
            }
            perturbed(&mut start, &point, &perturb);
            let mut world = flight.world.clone();
            if let (Some(t), Some(seed)) = (world.turbulence.as_mut(), turbulence_seed) {
                t.seed = seed;
            }
            Some(fly(&aircraft, &world, &start, &point, &flight.options)?)
        }
    };
    Ok(RunResult {
        point: analysis,
        flight,
    })
}

/// The trim's state with perturbations added, in the order of [`Initial::ALL`]: the
/// airspeed, alpha and beta through the body velocity (`u v w` of the new airspeed and
/// air angles), the rates and Euler angles directly.
fn perturbed(x: &mut State<f64>, point: &TrimPoint, d: &[f64; 9]) {
    if d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0 {
        let speed = point.outputs.airspeed + d[0];
        let alpha = point.outputs.alpha + d[1];
        let beta = point.outputs.beta + d[2];
        let v = wind_to_body(alpha, beta, &[speed, 0.0, 0.0]);
        // The trim's velocity relative to the air is its velocity (still air).
        x.u = v[0];
        x.v = v[1];
        x.w = v[2];
    }
    x.p += d[3];
    x.q += d[4];
    x.r += d[5];
    x.phi += d[6];
    x.theta += d[7];
    x.psi += d[8];
}

/// Simulates a run from its start at its trim's controls and summarises the flight.
fn fly(
    aircraft: &Aircraft,
    world: &World,
    start: &State<f64>,
    point: &TrimPoint,
    options: &Options,
) -> Result<FlightSummary, RunError> {
    let ground = crate::simulate::default_ground(start.altitude);
    let history = simulate_in(aircraft, world, start, &point.controls, options, ground)
        .map_err(|e| RunError::Simulation(e.to_string()))?;
    let samples = &history.samples;
    let fold = |f: &dyn Fn(&crate::simulate::Sample) -> f64, max: bool| {
        samples.iter().map(f).fold(
            if max {
                f64::NEG_INFINITY
            } else {
                f64::INFINITY
            },
            |a, b| if max { a.max(b) } else { a.min(b) },
        )
    };
    let last = samples
        .last()
        .ok_or_else(|| RunError::Simulation("the simulation has no sample".into()))?;
    Ok(FlightSummary {
        time: last.time,
        stop: history.stop.as_ref().map(ToString::to_string),
        alpha_max: fold(&|s| s.outputs.alpha, true),
        alpha_min: fold(&|s| s.outputs.alpha, false),
        beta_max: fold(&|s| s.outputs.beta.abs(), true),
        load_factor_max: fold(&|s| s.outputs.load_factor, true),
        load_factor_min: fold(&|s| s.outputs.load_factor, false),
        phi_max: fold(&|s| s.state.phi.abs(), true),
        altitude_min: fold(&|s| s.state.altitude, false),
        airspeed_final: last.outputs.airspeed,
    })
}

/// Runs `range` of a study in parallel (rayon), in index order.
pub fn runs(study: &Study, range: std::ops::Range<usize>) -> Vec<Run> {
    use rayon::prelude::*;
    range.into_par_iter().map(|i| run(study, i)).collect()
}

/// The statistics of one output over the runs that have it.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct Statistics {
    /// How many runs have the value.
    pub count: usize,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (0 for one run).
    pub std: f64,
    /// Smallest.
    pub min: f64,
    /// 5th percentile (linear between order statistics).
    pub p05: f64,
    /// Median.
    pub p50: f64,
    /// 95th percentile.
    pub p95: f64,
    /// Largest.
    pub max: f64,
}

impl Statistics {
    /// The statistics of the finite values, none if there are none.
    pub fn of(values: impl IntoIterator<Item = f64>) -> Option<Self> {
        let mut v: Vec<f64> = values.into_iter().filter(|x| x.is_finite()).collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        let n = v.len();
        let mean = v.iter().sum::<f64>() / n as f64;
        let var = if n > 1 {
            v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64
        } else {
            0.0
        };
        let quantile = |p: f64| {
            let h = p * (n - 1) as f64;
            let lo = h.floor() as usize;
            let hi = (lo + 1).min(n - 1);
            v[lo] + (h - lo as f64) * (v[hi] - v[lo])
        };
        Some(Self {
            count: n,
            mean,
            std: var.sqrt(),
            min: v[0],
            p05: quantile(0.05),
            p50: quantile(0.5),
            p95: quantile(0.95),
            max: v[n - 1],
        })
    }
}

/// The columns of a simulated run's flight ([`FlightSummary`]), SI and radians.
pub const FLIGHT_COLUMNS: [&str; 9] = [
    "flight_time",
    "alpha_max",
    "alpha_min",
    "beta_max",
    "load_factor_max",
    "load_factor_min",
    "phi_max",
    "altitude_min",
    "airspeed_final",
];

/// The number columns of a study's table, after the run's index and turbulence seed:
/// the dispersed quantities, the sweep's [`crate::sweep::COLUMNS`] and, where the runs
/// are simulated, [`FLIGHT_COLUMNS`]; `status` and `reason` follow them.
pub fn columns(study: &Study) -> Vec<String> {
    let mut names: Vec<String> = study
        .dispersions
        .iter()
        .map(|d| d.quantity.name())
        .collect();
    names.extend(crate::sweep::COLUMNS.iter().map(|c| c.to_string()));
    if study.flight.is_some() {
        names.extend(FLIGHT_COLUMNS.iter().map(|c| c.to_string()));
    }
    names
}

/// A run as a row of its study's table: the numbers of [`columns`] (none where a value
/// is not there), its status and the reason. The status is `ok`, `stopped` (the flight
/// ended early, the reason says how), the sweep's for a failed trim ([`crate::sweep::status`]),
/// `invalid_aircraft` or `simulation_failed`.
pub fn row(study: &Study, run: &Run) -> (Vec<Option<f64>>, &'static str, String) {
    let mut numbers: Vec<Option<f64>> = run.values.iter().map(|v| Some(*v)).collect();
    let blank = |n: usize| std::iter::repeat_n(None, n);
    let (status, reason) = match &run.outcome {
        Ok(result) => {
            numbers.extend(crate::sweep::columns(&result.point));
            if let Some(f) = &result.flight {
                numbers.extend(
                    [
                        f.time,
                        f.alpha_max,
                        f.alpha_min,
                        f.beta_max,
                        f.load_factor_max,
                        f.load_factor_min,
                        f.phi_max,
                        f.altitude_min,
                        f.airspeed_final,
                    ]
                    .map(Some),
                );
            }
            match result.flight.as_ref().and_then(|f| f.stop.clone()) {
                Some(stop) => ("stopped", stop),
                None => ("ok", String::new()),
            }
        }
        Err(e) => {
            numbers.extend(blank(crate::sweep::COLUMNS.len()));
            match e {
                RunError::Trim(e) => crate::sweep::status(&Err::<(), _>(e.clone())),
                RunError::Aircraft(_) => ("invalid_aircraft", e.to_string()),
                RunError::Simulation(_) => ("simulation_failed", e.to_string()),
            }
        }
    };
    if study.flight.is_some() && numbers.len() < columns(study).len() {
        numbers.extend(blank(FLIGHT_COLUMNS.len()));
    }
    (numbers, status, reason)
}

/// How many runs are held at once while [`rows`] makes a study's rows.
const CHUNK: usize = 4096;

/// The rows of runs `range` of a study ([`row`]), in index order, handed to `each` with
/// their run: made a chunk of runs at a time (in parallel within a chunk), so that only
/// the rows are held, not every run's analysis.
pub fn rows(
    study: &Study,
    range: std::ops::Range<usize>,
    mut each: impl FnMut(&Run, Vec<Option<f64>>, &'static str, String),
) {
    let mut start = range.start;
    while start < range.end {
        let end = (start + CHUNK).min(range.end);
        for r in runs(study, start..end) {
            let (numbers, status, reason) = row(study, &r);
            each(&r, numbers, status, reason);
        }
        start = end;
    }
}

/// Why the table of `count` runs of a study would not fit in the memory available, if it
/// would not: its numbers, the status and the reason of each run.
pub fn check_memory(study: &Study, count: usize) -> Result<(), String> {
    let row = 8.0 * (2 + columns(study).len()) as f64 + 160.0;
    let bytes = count as f64 * row;
    let available = crate::io::available_memory();
    if bytes > available {
        return Err(format!(
            "the table of {count} runs would hold about {:.1} GB in memory, and {:.1} GB is \
             available: run fewer, or split them (a range of runs, a Dask study)",
            bytes / 1e9,
            available / 1e9
        ));
    }
    Ok(())
}
