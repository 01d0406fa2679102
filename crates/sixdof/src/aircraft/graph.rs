//! Aerodynamics from a function graph ([`crate::graph`]): the graph's inputs are filled
//! from the flight state, the controls, the geometry and named parameters, and its
//! outputs are the body-axis coefficients or the body-axis forces and moments.
//!
//! The inputs a graph may declare, SI units and body axes:
//!
//! ```text
//! alpha, beta              rad          mach                     1
//! airspeed                 m/s          altitude                 m
//! qbar                     Pa           density                  kg/m^3
//! speed_of_sound           m/s          p, q, r                  rad/s (body)
//! p_hat = p b/2V, q_hat = q c/2V, r_hat = r b/2V                 1
//! phi, theta, psi          rad (Euler angles of the body relative to north-east-down)
//! north, east              m (from the origin)   latitude, longitude  rad (geodetic)
//! alpha_dot                rad/s        elevator, aileron, rudder  rad
//! throttle                 0..1         wing_area m^2, span m, chord m (geometry)
//! ```
//!
//! (the hat rates are 0 below 1e-6 m/s, [`FlightState::half_over_airspeed`]), and any
//! other input is a parameter given a value by name, or a further control of the
//! aircraft ([`GraphAerodynamics::with_controls`]). `alpha_dot` must enter
//! every output affinely (checked symbolically when the model is made): the loads are
//! then `F = F(alpha' = 0) + (F(alpha' = 1) - F(alpha' = 0)) alpha'`, which the equations
//! of motion solve for `alpha'` exactly.

use super::{ControlSet, DataRange, FlightState, ForceModel, Geometry, InternalState, Loads};
use crate::graph::{Cone, Graph, GraphError};
use crate::scalar::Scalar;
use crate::state::Controls;

/// What a graph's six outputs are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GraphOutputs {
    /// Body-axis coefficients `CX CY CZ Cl Cm Cn`: forces `qbar S (CX, CY, CZ)`, moments
    /// `qbar S (b Cl, c Cm, b Cn)`.
    BodyCoefficients,
    /// Body-axis forces `X Y Z` (N) and moments about the CG `L M N` (N m).
    BodyLoads,
}

impl GraphOutputs {
    /// The names of the six outputs, in force-then-moment order.
    pub fn names(self) -> [&'static str; 6] {
        match self {
            GraphOutputs::BodyCoefficients => ["CX", "CY", "CZ", "Cl", "Cm", "Cn"],
            GraphOutputs::BodyLoads => ["X", "Y", "Z", "L", "M", "N"],
        }
    }
}

/// A quantity of the flight state, controls or geometry a graph input can be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Flight {
    Alpha,
    Beta,
    Mach,
    Airspeed,
    Altitude,
    Qbar,
    Density,
    SpeedOfSound,
    P,
    Q,
    R,
    PHat,
    QHat,
    RHat,
    AlphaDot,
    Elevator,
    Aileron,
    Rudder,
    Throttle,
    WingArea,
    Span,
    Chord,
    Phi,
    Theta,
    Psi,
    North,
    East,
    Latitude,
    Longitude,
}

/// The standard input names (module docs).
const FLIGHT_INPUTS: [(&str, Flight); 29] = [
    ("alpha", Flight::Alpha),
    ("beta", Flight::Beta),
    ("mach", Flight::Mach),
    ("airspeed", Flight::Airspeed),
    ("altitude", Flight::Altitude),
    ("qbar", Flight::Qbar),
    ("density", Flight::Density),
    ("speed_of_sound", Flight::SpeedOfSound),
    ("p", Flight::P),
    ("q", Flight::Q),
    ("r", Flight::R),
    ("p_hat", Flight::PHat),
    ("q_hat", Flight::QHat),
    ("r_hat", Flight::RHat),
    ("alpha_dot", Flight::AlphaDot),
    ("elevator", Flight::Elevator),
    ("aileron", Flight::Aileron),
    ("rudder", Flight::Rudder),
    ("throttle", Flight::Throttle),
    ("wing_area", Flight::WingArea),
    ("span", Flight::Span),
    ("chord", Flight::Chord),
    ("phi", Flight::Phi),
    ("theta", Flight::Theta),
    ("psi", Flight::Psi),
    ("north", Flight::North),
    ("east", Flight::East),
    ("latitude", Flight::Latitude),
    ("longitude", Flight::Longitude),
];

/// Where a graph input's value comes from.
#[derive(Debug, Clone, PartialEq)]
enum Source {
    Flight(Flight),
    Parameter(f64),
    /// A control without a role, by its slot in [`Controls`].
    Control(usize),
    /// One of the model's own internal states, by its index.
    Internal(usize),
}

/// An internal state of a graph model (a filter's or an actuator's output, an engine's
/// spool speed): the graph input that reads it and the graph value that is its time
/// derivative, `x' = f(x, flight, controls)`. The simulation integrates it; trim solves
/// it for a zero rate.
#[derive(Debug, Clone, PartialEq)]
pub struct GraphState {
    /// Its name as an internal state (`actuator.position`).
    pub name: String,
    /// The graph input holding it.
    pub input: String,
    /// Its unit, for people (`rad`, `1`).
    pub unit: String,
    /// Where a simulation starts it where no trim gives one.
    pub initial: f64,
    /// The graph value that is its time derivative (unit per second).
    pub derivative: String,
    /// The graph value it rests at, where one is known (a lag's input, a spool's target):
    /// trim then asks `x = steady` of it, a residual that stays smooth where the rate is
    /// limited (a rate limit flattens the rate's slope). A value that reads the state
    /// itself is not one (an integrator's), and the rate is asked to vanish.
    pub steady: Option<String>,
}

/// Why a graph cannot be a force model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GraphAerodynamicsError {
    /// The graph itself (a missing output).
    #[error(transparent)]
    Graph(#[from] GraphError),
    /// An input that is neither a standard input nor a given parameter.
    #[error(
        "input '{name}' is neither a flight variable, a control, the geometry nor a parameter \
         given a value (the standard inputs are {})",
        FLIGHT_INPUTS.map(|(n, _)| n).join(", ")
    )]
    UnknownInput {
        /// The input's name.
        name: String,
    },
    /// A parameter the graph does not have, or that names a standard input.
    #[error("parameter '{name}': {reason}")]
    Parameter {
        /// The parameter's name.
        name: String,
        /// What is wrong.
        reason: String,
    },
    /// An internal state that cannot be one.
    #[error("internal state '{name}' {reason}")]
    State {
        /// The state's name.
        name: String,
        /// What is wrong.
        reason: String,
    },
    /// An output in which `alpha_dot` does not enter affinely.
    #[error("output '{output}' is not affine in alpha_dot (it may enter only through sums, products with factors free of it, and quotients by terms free of it)")]
    NotAffine {
        /// The output's name.
        output: String,
    },
}

/// Aerodynamics computed by a function graph (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct GraphAerodynamics {
    graph: Graph,
    /// Where each graph input comes from, in input order.
    sources: Vec<Source>,
    outputs: GraphOutputs,
    /// Value slots of the six outputs.
    output_slots: [usize; 6],
    /// Input slot of `alpha_dot`, if the graph has it, and the operations that depend
    /// on it (all a second evaluation at `alpha_dot = 1` recomputes).
    alpha_dot: Option<(usize, Cone)>,
    /// The internal states, and the value slot of each one's derivative.
    states: Vec<InternalState>,
    derivative_slots: Vec<usize>,
    /// Whether each state's rate is affine in it and reads no other state, so its steady
    /// value has a closed form ([`ForceModel::internal_equilibrium`]).
    steady_in_closed_form: bool,
    /// Whether an input is an Euler angle (a control law's feedback).
    reads_attitude: bool,
    /// Whether an input is where the vehicle is (a control law that navigates).
    reads_place: bool,
    /// Whether an input is the latitude or longitude.
    reads_geodetic: bool,
    data_range: DataRange,
    /// Lines for people that replace the generic description, where given.
    description: Vec<String>,
    /// What each parameter is, in words, where given.
    parameter_descriptions: Vec<(String, String)>,
    /// Values kept for people to read (a surface's position, an engine's spool speed),
    /// by name, and their value slots ([`GraphAerodynamics::observe`]).
    observed: Vec<(String, usize)>,
    /// The value slot of each state's steady value, where it has one ([`GraphState`]).
    steady_slots: Vec<Option<usize>>,
}

impl GraphAerodynamics {
    /// The model of `graph`, whose six outputs are `outputs`, with the given parameter
    /// values and the ranges its data hold over.
    pub fn new(
        graph: Graph,
        outputs: GraphOutputs,
        parameters: &[(&str, f64)],
        data_range: DataRange,
    ) -> Result<Self, GraphAerodynamicsError> {
        Self::with_controls(graph, outputs, parameters, data_range, None)
    }

    /// [`GraphAerodynamics::new`] for an aircraft with further controls: an input named
    /// after one of the controls without a role in `controls` (flaps) reads its position.
    pub fn with_controls(
        graph: Graph,
        outputs: GraphOutputs,
        parameters: &[(&str, f64)],
        data_range: DataRange,
        controls: Option<&ControlSet>,
    ) -> Result<Self, GraphAerodynamicsError> {
        Self::with_states(graph, outputs, parameters, data_range, controls, &[])
    }

    /// [`GraphAerodynamics::with_controls`] for a model with internal states of its own
    /// ([`GraphState`]; at most [`crate::state::MAX_INTERNAL_STATES`] over the aircraft).
    pub fn with_states(
        graph: Graph,
        outputs: GraphOutputs,
        parameters: &[(&str, f64)],
        data_range: DataRange,
        controls: Option<&ControlSet>,
        states: &[GraphState],
    ) -> Result<Self, GraphAerodynamicsError> {
        Self::observing(
            graph,
            outputs,
            parameters,
            data_range,
            controls,
            states,
            &[],
        )
    }

    /// [`GraphAerodynamics::with_states`] that also keeps the graph values named in
    /// `observed` for [`GraphAerodynamics::observe`].
    pub fn observing(
        graph: Graph,
        outputs: GraphOutputs,
        parameters: &[(&str, f64)],
        data_range: DataRange,
        controls: Option<&ControlSet>,
        states: &[GraphState],
        observed: &[&str],
    ) -> Result<Self, GraphAerodynamicsError> {
        let parameter_error = |name: &str, reason: String| GraphAerodynamicsError::Parameter {
            name: name.to_string(),
            reason,
        };
        for (i, &(name, value)) in parameters.iter().enumerate() {
            if FLIGHT_INPUTS.iter().any(|(n, _)| *n == name) {
                return Err(parameter_error(
                    name,
                    "is a standard input, not a parameter".into(),
                ));
            }
            if parameters[..i].iter().any(|(n, _)| *n == name) {
                return Err(parameter_error(name, "is given twice".into()));
            }
            if !value.is_finite() {
                return Err(parameter_error(
                    name,
                    format!("{value} is not a finite number"),
                ));
            }
            if graph.input(name).is_err() {
                return Err(parameter_error(name, "the graph has no such input".into()));
            }
        }
        let sources = graph
            .inputs()
            .iter()
            .map(|name| {
                if let Some(k) = states.iter().position(|s| &s.input == name) {
                    Ok(Source::Internal(k))
                } else if let Some((_, f)) = FLIGHT_INPUTS.iter().find(|(n, _)| n == name) {
                    Ok(Source::Flight(*f))
                } else if let Some((_, v)) = parameters.iter().find(|(n, _)| n == name) {
                    Ok(Source::Parameter(*v))
                } else if let Some(def) = controls
                    .and_then(|c| c.get(name).ok())
                    .filter(|d| d.role.is_none())
                {
                    Ok(Source::Control(def.slot()))
                } else {
                    Err(GraphAerodynamicsError::UnknownInput { name: name.clone() })
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        let mut output_slots = [0; 6];
        for (slot, name) in output_slots.iter_mut().zip(outputs.names()) {
            *slot = graph.index(name).map_err(|_| GraphError::Missing {
                what: "output",
                name: name.to_string(),
            })?;
        }
        let alpha_dot = graph.input("alpha_dot").ok();
        if let Some(input) = alpha_dot {
            for (&slot, name) in output_slots.iter().zip(outputs.names()) {
                if !graph.is_affine_in(input, slot) {
                    return Err(GraphAerodynamicsError::NotAffine {
                        output: name.to_string(),
                    });
                }
            }
        }
        let state_error = |name: &str, reason: &str| GraphAerodynamicsError::State {
            name: name.to_string(),
            reason: reason.to_string(),
        };
        let mut derivative_slots = Vec::with_capacity(states.len());
        for (k, s) in states.iter().enumerate() {
            if states[..k]
                .iter()
                .any(|o| o.name == s.name || o.input == s.input)
            {
                return Err(state_error(&s.name, "is declared twice"));
            }
            if !s.initial.is_finite() {
                return Err(state_error(&s.name, "needs a finite initial value"));
            }
            if graph.input(&s.input).is_err() {
                return Err(state_error(
                    &s.name,
                    &format!("reads '{}', no input of the graph", s.input),
                ));
            }
            let slot = graph.index(&s.derivative).map_err(|_| {
                state_error(
                    &s.name,
                    &format!("its derivative '{}' is no value of the graph", s.derivative),
                )
            })?;
            // The rates are taken with alpha_dot at 0: they must not read it.
            if alpha_dot.is_some_and(|a| graph.depends_on(a, slot)) {
                return Err(state_error(&s.name, "its derivative reads alpha_dot"));
            }
            derivative_slots.push(slot);
        }
        let state_inputs: Vec<usize> = states
            .iter()
            .map(|s| graph.input(&s.input).expect("checked above"))
            .collect();
        let steady_in_closed_form = derivative_slots.iter().enumerate().all(|(k, &slot)| {
            graph.is_affine_in(state_inputs[k], slot)
                && state_inputs
                    .iter()
                    .enumerate()
                    .all(|(j, &i)| j == k || !graph.depends_on(i, slot))
        });
        let observed_slots = observed
            .iter()
            .map(|name| {
                graph.index(name).map_err(|_| GraphError::Missing {
                    what: "observed value",
                    name: name.to_string(),
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let steady: Vec<Option<usize>> = states
            .iter()
            .zip(&state_inputs)
            .map(|(st, &input)| {
                let slot = graph.index(st.steady.as_deref()?).ok()?;
                (!graph.depends_on(input, slot)).then_some(slot)
            })
            .collect();
        let steady_keep: Vec<usize> = steady.iter().flatten().copied().collect();
        // Only what the six outputs, the states' rates and steady values and the observed
        // values need is evaluated.
        let keep: Vec<usize> = output_slots
            .iter()
            .chain(&derivative_slots)
            .chain(&observed_slots)
            .chain(&steady_keep)
            .copied()
            .collect();
        let (graph, kept) = graph.pruned(&keep);
        let output_slots = std::array::from_fn(|k| kept[k]);
        let derivative_slots = kept[6..6 + states.len()].to_vec();
        let n_observed = observed.len();
        let observed = observed
            .iter()
            .zip(&kept[6 + states.len()..])
            .map(|(name, &slot)| (name.to_string(), slot))
            .collect();
        let mut new_steady = kept[6 + states.len() + n_observed..].iter();
        let steady_slots = steady
            .iter()
            .map(|s| s.map(|_| *new_steady.next().expect("one slot each")))
            .collect();
        let reads_attitude = sources
            .iter()
            .any(|s| matches!(s, Source::Flight(Flight::Phi | Flight::Theta | Flight::Psi)));
        let reads_place = sources.iter().any(|s| {
            matches!(
                s,
                Source::Flight(Flight::North | Flight::East | Flight::Latitude | Flight::Longitude)
            )
        });
        let reads_geodetic = sources
            .iter()
            .any(|s| matches!(s, Source::Flight(Flight::Latitude | Flight::Longitude)));
        let alpha_dot = alpha_dot.map(|input| (input, graph.cone(input)));
        Ok(Self {
            graph,
            sources,
            outputs,
            output_slots,
            reads_attitude,
            reads_place,
            reads_geodetic,
            alpha_dot,
            states: states
                .iter()
                .map(|s| InternalState {
                    name: s.name.clone().into(),
                    unit: s.unit.clone().into(),
                    initial: s.initial,
                })
                .collect(),
            derivative_slots,
            steady_in_closed_form,
            data_range,
            description: Vec::new(),
            parameter_descriptions: Vec::new(),
            observed,
            steady_slots,
        })
    }

    /// The observed values ([`GraphAerodynamics::observing`]) at a flight state, in the
    /// order declared, each in its own unit.
    pub fn observe(
        &self,
        geometry: &Geometry,
        flight: &FlightState<f64>,
        controls: &Controls<f64>,
        internal: &[f64],
    ) -> Vec<(&str, f64)> {
        let g = &self.graph;
        with_workspace(g.value_count(), g.cell_count(), |values, cells| {
            self.fill(values, geometry, flight, controls, internal);
            g.eval_in(values, cells);
            self.observed
                .iter()
                .map(|(name, slot)| (name.as_str(), values[*slot]))
                .collect()
        })
    }

    /// The model with its own description for people (`aircraft show`) and what its
    /// parameters are, `(name, words)`.
    pub fn described(mut self, lines: Vec<String>, parameters: Vec<(String, String)>) -> Self {
        self.description = lines;
        self.parameter_descriptions = parameters;
        self
    }

    /// What parameter `name` is, in words, where the model says.
    pub fn parameter_description(&self, name: &str) -> Option<&str> {
        self.parameter_descriptions
            .iter()
            .find(|(n, d)| n == name && !d.is_empty())
            .map(|(_, d)| d.as_str())
    }

    /// Whether the model reads the attitude (`phi`, `theta` or `psi`).
    pub fn reads_attitude(&self) -> bool {
        self.reads_attitude
    }

    /// Whether the model reads where the vehicle is (`north`, `east`, `latitude`,
    /// `longitude`).
    pub fn reads_place(&self) -> bool {
        self.reads_place
    }

    /// Whether the model reads the latitude or longitude.
    pub fn reads_geodetic(&self) -> bool {
        self.reads_geodetic
    }

    /// The graph.
    pub fn graph(&self) -> &Graph {
        &self.graph
    }

    /// What the outputs are.
    pub fn outputs(&self) -> GraphOutputs {
        self.outputs
    }

    /// The ranges over which the model's data hold.
    pub fn data_range(&self) -> DataRange {
        self.data_range
    }

    /// The model in a few lines for people.
    pub fn describe(&self) -> Vec<String> {
        if !self.description.is_empty() {
            return self.description.clone();
        }
        let mut lines = vec![format!(
            "aerodynamics: function graph, outputs {}",
            self.outputs().names().join(" ")
        )];
        lines.extend(
            self.parameters()
                .map(|(name, value)| format!("  parameter {name} = {value}")),
        );
        lines
    }

    /// The parameters and their values, in input order.
    pub fn parameters(&self) -> impl Iterator<Item = (&str, f64)> {
        self.graph
            .inputs()
            .iter()
            .zip(&self.sources)
            .filter_map(|(name, s)| match s {
                Source::Parameter(v) => Some((name.as_str(), *v)),
                Source::Flight(_) | Source::Control(_) | Source::Internal(_) => None,
            })
    }

    /// Sets parameter `name` to `value`.
    pub fn set_parameter(&mut self, name: &str, value: f64) -> Result<(), GraphAerodynamicsError> {
        let slot = self
            .graph
            .input(name)
            .ok()
            .filter(|&i| matches!(self.sources[i], Source::Parameter(_)));
        match slot {
            Some(_) if !value.is_finite() => Err(GraphAerodynamicsError::Parameter {
                name: name.to_string(),
                reason: format!("{value} is not a finite number"),
            }),
            Some(i) => {
                self.sources[i] = Source::Parameter(value);
                Ok(())
            }
            None => Err(GraphAerodynamicsError::Parameter {
                name: name.to_string(),
                reason: "the model has no such parameter".into(),
            }),
        }
    }

    /// Writes the inputs into the first value slots.
    fn fill<T: Scalar>(
        &self,
        values: &mut [T],
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
    ) {
        let [p, q, r] = flight.omega;
        let half_over_v = flight.half_over_airspeed();
        for (value, source) in values.iter_mut().zip(&self.sources) {
            *value = match source {
                Source::Parameter(v) => T::cst(*v),
                Source::Control(slot) => controls.slot(*slot),
                Source::Internal(k) => internal[*k],
                Source::Flight(f) => match f {
                    Flight::Alpha => flight.alpha,
                    Flight::Beta => flight.beta,
                    Flight::Mach => flight.mach(),
                    Flight::Airspeed => flight.airspeed,
                    Flight::Altitude => flight.altitude,
                    Flight::Qbar => flight.dynamic_pressure,
                    Flight::Density => flight.density,
                    Flight::SpeedOfSound => flight.speed_of_sound,
                    Flight::P => p,
                    Flight::Q => q,
                    Flight::R => r,
                    Flight::PHat => p * half_over_v * geometry.span,
                    Flight::QHat => q * half_over_v * geometry.chord,
                    Flight::RHat => r * half_over_v * geometry.span,
                    Flight::AlphaDot => T::zero(),
                    Flight::Elevator => controls.elevator,
                    Flight::Aileron => controls.aileron,
                    Flight::Rudder => controls.rudder,
                    Flight::Throttle => controls.throttle,
                    Flight::WingArea => T::cst(geometry.wing_area),
                    Flight::Span => T::cst(geometry.span),
                    Flight::Chord => T::cst(geometry.chord),
                    Flight::Phi => flight.attitude[0],
                    Flight::Theta => flight.attitude[1],
                    Flight::Psi => flight.attitude[2],
                    Flight::North => flight.place.north,
                    Flight::East => flight.place.east,
                    Flight::Latitude => flight.place.latitude,
                    Flight::Longitude => flight.place.longitude,
                },
            }
        }
    }

    /// Each state's rate, or where `residuals` and its steady value is known, that
    /// value less the state ([`ForceModel::internal_residuals`]).
    fn per_state<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
        residuals: bool,
    ) {
        if self.states.is_empty() {
            return;
        }
        let g = &self.graph;
        with_workspace(g.value_count(), g.cell_count(), |values, cells| {
            self.fill(values, geometry, flight, controls, internal);
            g.eval_in(values, cells);
            self.read_states(values, internal, out, residuals)
        })
    }

    /// Each state's rate from a graph just evaluated at `values`, or where `residuals`
    /// and its steady value is known, that value less the state.
    fn read_states<T: Scalar>(&self, values: &[T], internal: &[T], out: &mut [T], residuals: bool) {
        for (k, o) in out.iter_mut().enumerate().take(self.states.len()) {
            *o = match self.steady_slots[k].filter(|_| residuals) {
                Some(slot) => values[slot] - internal[k],
                None => values[self.derivative_slots[k]],
            };
        }
    }

    /// The loads of a graph just evaluated at `values` (with `alpha_dot` 0): its outputs,
    /// and, where it reads `alpha_dot`, their change per unit of it (a second evaluation of
    /// the operations that depend on it).
    fn loads_in<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        values: &mut [T],
        cells: &mut [usize],
    ) -> Loads<T> {
        let out = self.output_slots.map(|s| values[s]);
        let (force, moment) = self.loads_of(geometry, flight.dynamic_pressure, out);
        let mut loads = Loads {
            force,
            moment,
            ..Loads::zero()
        };
        if let Some((input, cone)) = &self.alpha_dot {
            values[*input] = T::one();
            self.graph.reeval_in(cone, values, cells);
            let per = std::array::from_fn(|k| values[self.output_slots[k]] - out[k]);
            let (force, moment) = self.loads_of(geometry, flight.dynamic_pressure, per);
            loads.force_per_alpha_dot = force;
            loads.moment_per_alpha_dot = moment;
        }
        loads
    }

    /// Forces and moments of the six output values.
    fn loads_of<T: Scalar>(&self, geometry: &Geometry, qbar: T, out: [T; 6]) -> ([T; 3], [T; 3]) {
        let [x, y, z, l, m, n] = out;
        match self.outputs {
            GraphOutputs::BodyLoads => ([x, y, z], [l, m, n]),
            GraphOutputs::BodyCoefficients => {
                let qs = qbar * geometry.wing_area;
                (
                    [qs * x, qs * y, qs * z],
                    [
                        qs * l * geometry.span,
                        qs * m * geometry.chord,
                        qs * n * geometry.span,
                    ],
                )
            }
        }
    }
}

/// Runs `f` on zeroed value and cell slices of these lengths: for scalars of up to 64
/// bytes (`f64`, narrow dual numbers) on the stack for graphs of up to 512 values and
/// 128 cells (a JSBSim airliner's are about 400 and 13), else on the heap (one
/// allocation per call; a wide dual number's arithmetic costs more than its allocation,
/// and zeroing a stack array larger than the graph would cost more than both). The
/// cells have their own, short array: zeroing the values' length for them would double
/// the work.
fn with_workspace<T: Scalar, R>(
    values: usize,
    cells: usize,
    f: impl FnOnce(&mut [T], &mut [usize]) -> R,
) -> R {
    const SMALL: usize = 128;
    const MEDIUM: usize = 256;
    const LARGE: usize = 512;
    const CELLS: usize = 128;
    if std::mem::size_of::<T>() > 64 || values > LARGE || cells > CELLS {
        return f(&mut vec![T::zero(); values], &mut vec![0; cells]);
    }
    let mut c = [0; CELLS];
    let c = &mut c[..cells];
    if values <= SMALL {
        f(&mut [T::zero(); SMALL][..values], c)
    } else if values <= MEDIUM {
        f(&mut [T::zero(); MEDIUM][..values], c)
    } else {
        f(&mut [T::zero(); LARGE][..values], c)
    }
}

impl ForceModel for GraphAerodynamics {
    fn internal_states(&self) -> &[InternalState] {
        &self.states
    }

    fn loads<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
    ) -> Loads<T> {
        let g = &self.graph;
        with_workspace(g.value_count(), g.cell_count(), |values, cells| {
            self.fill(values, geometry, flight, controls, internal);
            g.eval_in(values, cells);
            self.loads_in(geometry, flight, values, cells)
        })
    }

    fn loads_and_derivatives<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) -> Loads<T> {
        let g = &self.graph;
        with_workspace(g.value_count(), g.cell_count(), |values, cells| {
            self.fill(values, geometry, flight, controls, internal);
            g.eval_in(values, cells);
            // The rates are taken with alpha_dot at 0 (they do not read it, checked).
            for (o, &slot) in out.iter_mut().zip(&self.derivative_slots) {
                *o = values[slot];
            }
            self.loads_in(geometry, flight, values, cells)
        })
    }

    fn loads_rates_and_residuals<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        rates: &mut [T],
        residuals: &mut [T],
    ) -> Loads<T> {
        let g = &self.graph;
        with_workspace(g.value_count(), g.cell_count(), |values, cells| {
            self.fill(values, geometry, flight, controls, internal);
            g.eval_in(values, cells);
            // Both with alpha_dot at 0 (neither reads it, checked).
            self.read_states(values, internal, rates, false);
            self.read_states(values, internal, residuals, true);
            self.loads_in(geometry, flight, values, cells)
        })
    }

    fn internal_residuals<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) {
        self.per_state(geometry, flight, controls, internal, out, true)
    }

    fn internal_derivatives<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) {
        self.per_state(geometry, flight, controls, internal, out, false)
    }

    /// Where each state's rate is affine in it, `x' = a + b x`, and reads no other state
    /// (a first-order lag, an actuator, a spool's time constant), the steady value
    /// `x = -a / b` from the rates at `x = 0` and `x = 1`; trim then uses it and the
    /// small-disturbance derivatives take the state as following quasi-steadily (the
    /// elevator's effect through its actuator). Otherwise, or where `b = 0` (an
    /// integrator), the states are unknowns of trim, solved for a zero rate.
    fn internal_equilibrium<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        out: &mut [T],
    ) -> bool {
        if self.states.is_empty() {
            return true;
        }
        if !self.steady_in_closed_form {
            return false;
        }
        let g = &self.graph;
        let n = self.states.len();
        let rates_at = |x: T| -> Vec<T> {
            with_workspace(g.value_count(), g.cell_count(), |values, cells| {
                self.fill(values, geometry, flight, controls, &vec![x; n]);
                g.eval_in(values, cells);
                self.derivative_slots.iter().map(|&s| values[s]).collect()
            })
        };
        let (a, at_one) = (rates_at(T::zero()), rates_at(T::one()));
        let b: Vec<T> = at_one.iter().zip(&a).map(|(r1, r0)| *r1 - *r0).collect();
        if b.iter().any(|b| b.value() == 0.0 || !b.value().is_finite()) {
            return false;
        }
        for ((o, a), b) in out.iter_mut().zip(&a).zip(&b) {
            *o = -*a / *b;
        }
        true
    }
}
