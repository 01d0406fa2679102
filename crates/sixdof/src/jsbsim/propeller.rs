//! JSBSim's propeller (`<propeller>`, `FGPropeller` of JSBSim 1.3.3), compiled into the
//! function graph with its speed as an internal state.
//!
//! With `n` the propeller's speed (rev/s), `D` its diameter (ft), `rho` the density
//! (slug/ft^3) and `V` the air's speed along the thruster's axis at the propeller (ft/s):
//!
//! ```text
//! J = V / (n D)   (V / D where n <= 0.01)       advance ratio
//! M_tip = sqrt((pi n D)^2 + V^2) / a           helical tip Mach
//! C_T = C_THRUST(J [, pitch]) ct_factor CT_MACH(M_tip)     T = C_T n^2 D^4 rho   (lbf)
//! C_P = C_POWER(J [, pitch]) cp_factor CP_MACH(M_tip)      P = C_P max(n, 0.01)^3 D^5 rho
//! d(omega)/dt = (P_engine - P) / (omega I_xx)   (P_engine - P) / I_xx where omega <= 0.01
//! ```
//!
//! `omega = 2 pi n` is the propeller's speed, `I_xx` its inertia (slug ft^2, the engine's
//! own inertia is not in JSBSim's model) and `P_engine` the engine's shaft power
//! (ft lbf/s) at the engine speed `gearratio n`: the gear passes the power, so the
//! propeller shaft carries `gearratio` times the engine's torque. JSBSim steps this with
//! Euler at its time step (`n += dt (P_engine - P) / (omega I_xx) / (2 pi)`) and keeps
//! `n >= 0`; sixdof integrates the same rate as an ODE (RK4) and holds the rate at zero
//! where `n <= 0` would go lower. JSBSim's trim finds the speed by stepping the engine
//! until its thrust changes by less than 1e-4 lbf for 120 steps; sixdof's solves the
//! rate for zero, the root that stepping approaches. The torque the engine puts on the airframe, about the
//! thruster's axis, is `-sense P_engine / max(omega, 0.01)` (ft lbf): JSBSim takes the
//! engine's torque, not the propeller's absorbed one (they are equal in steady state).
//!
//! Induced velocity (momentum theory, McCormick eqn 6.15, as JSBSim):
//! `v_i = (-V + sqrt(V|V| + 2 T / (rho A))) / 2` (with the signs handled apart where the
//! sum under the root is negative), and `v_i = -V / 2` where `(V + 2 v_i) V < 0`.
//!
//! A propeller whose `minpitch` and `maxpitch` differ has a variable pitch: its tables
//! are 2-D (rows J, columns the blade angle, deg). With `maxrpm` (or `constspeed`
//! non-zero) it is a constant-speed propeller: the governor moves the blade angle
//! `beta` at `d(beta)/dt = rpm - rpm_req` (deg/s, rpm_req = minrpm + (maxrpm - minrpm)
//! advance, the pilot's `fcs/advance-pos-norm[i]`) where the propeller turns faster
//! than 200 rpm, within `[minpitch, maxpitch]`: a second internal state, which JSBSim
//! steps with Euler and clamps; sixdof reads the tables at the clamped angle and holds
//! the rate at zero at a limit it pushes against. A variable pitch without a governor
//! (the blade angle set by a system) is refused.
//!
//! What the propeller adds beyond thrust and torque, for `<propulsion>` to place:
//! the P-factor as a shift of the thrust's point of action, in structural inches added
//! to the thruster's structural y and z location (JSBSim adds them there whatever the
//! thruster's orientation): `factor w` and `factor v`, `factor = sense p_factor
//! atan2(sqrt(v^2 + w^2), V + v_i) / sqrt(v^2 + w^2)` where that speed exceeds 1e-4 ft/s
//! and `p_factor` 1e-4, else 0 (`v`, `w` the air's velocity across the shaft):
//! `propulsion/engine[i]/p-factor-shift-y-in`, `-z-in`; and the angular momentum
//! `I_xx omega sense` (times -1 for a file of `version` above 1), slug ft^2/s along the
//! thruster's axis, whose gyroscopic moment is `pqr_inertial x h` in body axes:
//! `propulsion/engine[i]/angular-momentum-slugft2_sec`.

use std::path::Path;

use roxmltree::Node;

use super::units::{factor, Quantity};
use super::xml::{elements, is_documentation, JsbsimError, Source};
use crate::aircraft::graph::GraphState;
use crate::graph::table::{Breakpoints, Dimension, Extrapolation, Table};
use crate::graph::{Binary, Expr};
use crate::units::FOOT;

/// The governor of a constant-speed propeller: the speed range the pilot's advance
/// lever spans, rpm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Governor {
    /// At advance 0, rpm.
    pub min_rpm: f64,
    /// At advance 1, rpm.
    pub max_rpm: f64,
}

/// A `<propeller>` file, in JSBSim's units (module docs).
#[derive(Debug, Clone)]
pub struct Propeller {
    /// The file, as given.
    pub file: String,
    /// `propeller name`.
    pub name: String,
    /// Moment of inertia about the shaft, slug ft^2.
    pub ixx: f64,
    /// Diameter, ft.
    pub diameter: f64,
    /// Engine speed over propeller speed.
    pub gear_ratio: f64,
    /// Blade angle range, deg (equal: a fixed pitch).
    pub pitch: [f64; 2],
    /// The governor of a constant-speed propeller.
    pub governor: Option<Governor>,
    /// `C_THRUST` over J (and the blade angle, deg).
    pub c_thrust: Table,
    /// `C_POWER` over J (and the blade angle, deg).
    pub c_power: Table,
    /// `CT_MACH`, `CP_MACH` over the helical tip Mach, where given.
    pub mach: [Option<Table>; 2],
    /// `ct_factor`, `cp_factor`.
    pub factors: [f64; 2],
    /// -1 for a file of `version` above 1 (its angular momentum's sign), else 1.
    pub sense_multiplier: f64,
    /// What was read but cannot change the flight, with `file:line`.
    pub notes: Vec<String>,
}

/// The air at the propeller, each in the property's JSBSim unit.
#[derive(Debug, Clone)]
pub struct Air {
    /// The air's velocity relative to the propeller in the thruster's axes (x along the
    /// shaft, forward), ft/s: JSBSim's `localAeroVel`, `T^T (uvw_aero + pqr x r)` with
    /// `r` the thruster's place from the CG.
    pub velocity: [Expr; 3],
    /// Density, slug/ft^3.
    pub density: Expr,
    /// Speed of sound, ft/s.
    pub sound: Expr,
}

/// JSBSim's `localAeroVel` of a thruster at `location` (m, body axes from the CG)
/// whose axes `to_body` turns into body axes (columns: the thruster's x, y, z in body
/// axes): `T^T (uvw + pqr x r)`, ft/s, over the graph inputs `airspeed`, `alpha`,
/// `beta`, `p`, `q`, `r` ([`Air::velocity`]).
pub fn inflow(location: [f64; 3], to_body: [[f64; 3]; 3]) -> [Expr; 3] {
    use crate::graph::Unary::{Cos, Sin};
    let v = Expr::var;
    let (sa, ca) = (v("alpha").unary(Sin), v("alpha").unary(Cos));
    let (sb, cb) = (v("beta").unary(Sin), v("beta").unary(Cos));
    let [x, y, z] = location;
    let body = [
        v("airspeed") * ca * cb.clone() + v("q") * c(z) - v("r") * c(y),
        v("airspeed") * sb + v("r") * c(x) - v("p") * c(z),
        v("airspeed") * sa * cb + v("p") * c(y) - v("q") * c(x),
    ];
    [0, 1, 2].map(|k| {
        Expr::Sum(
            (0..3)
                .map(|i| body[i].clone() * c(to_body[i][k] / FOOT))
                .collect(),
        )
    })
}

/// The name of property `name` of engine `i`.
pub(crate) fn engine_property(i: usize, name: &str) -> String {
    format!("propulsion/engine[{i}]/{name}")
}

fn c(x: f64) -> Expr {
    Expr::Const(x)
}

fn gt(a: Expr, b: Expr) -> Expr {
    a.binary(Binary::Gt, b)
}

/// The value of a one-number element in `quantity`'s `unit` (converted from its
/// `unit=`), or in the file's own number where `quantity` is `None`.
fn number(src: &Source, node: Node, to: Option<(Quantity, &str)>) -> Result<f64, JsbsimError> {
    let x = src.number(node)?;
    match to {
        None => match node.attribute("unit") {
            None => Ok(x),
            Some(u) => Err(src.error(
                node,
                &format!("'{}' takes no unit, got '{u}'", node.tag_name().name()),
            )),
        },
        Some((quantity, unit)) => {
            let si =
                factor(node.attribute("unit"), unit, quantity).map_err(|m| src.error(node, &m))?;
            let to = factor(Some(unit), unit, quantity).map_err(|m| src.error(node, &m))?;
            Ok(x * si / to)
        }
    }
}

/// The numbers of a `<tableData>`, line by line, with each line's number in the file.
fn rows(src: &Source, node: Node) -> Result<Vec<(u32, Vec<f64>)>, JsbsimError> {
    let mut rows = Vec::new();
    for t in node.children().filter(|n| n.is_text()) {
        let start = src.line(t);
        for (k, line) in t.text().unwrap_or("").lines().enumerate() {
            let at = start + k as u32;
            let numbers = line
                .split_whitespace()
                .map(|w| {
                    w.parse::<f64>()
                        .ok()
                        .filter(|x| x.is_finite())
                        .ok_or_else(|| {
                            src.error_at(node, at, &format!("'{w}' is not a finite number"))
                        })
                })
                .collect::<Result<Vec<f64>, _>>()?;
            if !numbers.is_empty() {
                rows.push((at, numbers));
            }
        }
    }
    Ok(rows)
}

/// An internal `<table>` (no independent variable: JSBSim looks it up at its own
/// arguments) of `dims` dimensions: 1-D as `key value` lines, 2-D as a line of column
/// breakpoints and one line per row. Clamped at the ends in every dimension, as
/// `FGTable` is.
pub(crate) fn internal_table(src: &Source, node: Node, dims: usize) -> Result<Table, JsbsimError> {
    let name = node.attribute("name").unwrap_or("table");
    let mut data = None;
    for e in elements(node) {
        match e.tag_name().name() {
            "tableData" if data.is_none() => data = Some(e),
            "tableData" => {
                return Err(src.error(
                    e,
                    "a second tableData: the table is looked up at one or two arguments",
                ))
            }
            "independentVar" => {
                return Err(src.error(
                    e,
                    "this table is looked up at the arguments JSBSim gives it, not at a property",
                ))
            }
            _ if is_documentation(e) => {}
            other => return Err(src.error(e, &format!("'{other}' is not an element of <table>"))),
        }
    }
    let data = data.ok_or_else(|| src.error(node, "<tableData> is missing"))?;
    let rows = rows(src, data)?;
    let dimension = |what: &str, keys: Vec<f64>| {
        Breakpoints::new(what, keys)
            .map(|breakpoints| Dimension {
                breakpoints,
                extrapolation: Extrapolation::Neither,
            })
            .map_err(|e| src.error(data, &e.to_string()))
    };
    let (dimensions, values) = if dims == 1 {
        let mut keys = Vec::new();
        let mut values = Vec::new();
        for (line, row) in &rows {
            if row.len() != 2 {
                return Err(src.error_at(
                    data,
                    *line,
                    &format!(
                        "a row of this 1-D table is a breakpoint and a value, got {} numbers",
                        row.len()
                    ),
                ));
            }
            keys.push(row[0]);
            values.push(row[1]);
        }
        (vec![dimension("row", keys)?], values)
    } else {
        let Some(((_, columns), rest)) = rows.split_first() else {
            return Err(src.error(data, "the table has no data"));
        };
        let mut keys = Vec::new();
        let mut values = Vec::new();
        for (line, row) in rest {
            if row.len() != columns.len() + 1 {
                return Err(src.error_at(
                    data,
                    *line,
                    &format!(
                        "the row has {} values for {} column breakpoints",
                        row.len().saturating_sub(1),
                        columns.len()
                    ),
                ));
            }
            keys.push(row[0]);
            values.extend_from_slice(&row[1..]);
        }
        (
            vec![
                dimension("row", keys)?,
                dimension("column", columns.clone())?,
            ],
            values,
        )
    };
    Table::new(name, dimensions, values).map_err(|e| src.error(node, &e.to_string()))
}

impl Propeller {
    /// Reads a `<propeller>` file (size-capped).
    pub fn read(path: &Path) -> Result<Self, JsbsimError> {
        let text = crate::io::read_capped(path).map_err(|e| JsbsimError::Read {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Parses the text of a `<propeller>` file; `file` names it in messages.
    pub fn parse(text: &str, file: &str) -> Result<Self, JsbsimError> {
        let doc = super::xml::parse(text, file)?;
        let src = Source { file, doc: &doc };
        let root = doc.root_element();
        if root.tag_name().name() != "propeller" {
            return Err(src.error(root, "a propeller file's root element is propeller"));
        }
        let sense_multiplier = match root.attribute("version") {
            None => 1.0,
            Some(v) => match v.trim().parse::<f64>() {
                Ok(x) if x > 1.0 => -1.0,
                Ok(_) => 1.0,
                Err(_) => return Err(src.error(root, &format!("version '{v}' is not a number"))),
            },
        };
        let mut notes = Vec::new();
        let mut ixx = None;
        let mut diameter = None;
        let mut gear_ratio = 1.0;
        let mut pitch = [0.0, 0.0];
        let mut rpm: [Option<f64>; 2] = [None, None];
        let mut constspeed: Option<(f64, Node)> = None;
        let mut factors = [1.0, 1.0];
        let mut tables: [Option<Node>; 4] = [None; 4];
        let mut seen = std::collections::HashSet::new();
        for e in elements(root) {
            let tag = e.tag_name().name();
            if is_documentation(e) {
                continue;
            }
            if tag != "table" && !seen.insert(tag) {
                return Err(src.error(e, &format!("'{tag}' is given twice")));
            }
            match tag {
                "ixx" => {
                    let x = number(&src, e, Some((Quantity::Inertia, "SLUG*FT2")))?;
                    // JSBSim takes at least 1e-6 slug ft^2.
                    ixx = Some(x.max(1e-6));
                }
                "diameter" => {
                    diameter = Some(number(&src, e, Some((Quantity::Length, "FT")))?.max(0.001))
                }
                "numblades" => {
                    number(&src, e, None)?;
                    notes.push(format!(
                        "{}: <numblades> is read; JSBSim 1.3.3's propeller does not use it",
                        src.place(e)
                    ));
                }
                "gearratio" => gear_ratio = number(&src, e, None)?.max(0.001),
                "minpitch" => pitch[0] = number(&src, e, None)?,
                "maxpitch" => pitch[1] = number(&src, e, None)?,
                "minrpm" => rpm[0] = Some(number(&src, e, None)?),
                "maxrpm" => rpm[1] = Some(number(&src, e, None)?),
                "constspeed" => constspeed = Some((number(&src, e, None)?, e)),
                "reversepitch" => {
                    number(&src, e, None)?;
                    notes.push(format!(
                        "{}: <reversepitch> is read; a piston engine never reverses its propeller",
                        src.place(e)
                    ));
                }
                "sense" | "p_factor" => notes.push(format!(
                    "{}: <{tag}> in a propeller file is not read: JSBSim takes it from the aircraft's <thruster>",
                    src.place(e)
                )),
                "ct_factor" => factors[0] = number(&src, e, None)?,
                "cp_factor" => factors[1] = number(&src, e, None)?,
                "table" => {
                    let k = match e.attribute("name").unwrap_or("") {
                        "C_THRUST" => 0,
                        "C_POWER" => 1,
                        "CT_MACH" => 2,
                        "CP_MACH" => 3,
                        other => {
                            return Err(src.error(
                                e,
                                &format!("a propeller's tables are C_THRUST, C_POWER, CT_MACH and CP_MACH, got '{other}'"),
                            ))
                        }
                    };
                    if tables[k].is_some() {
                        return Err(src.error(e, "the table is given twice"));
                    }
                    tables[k] = Some(e);
                }
                other => {
                    return Err(src.error(e, &format!("'{other}' is not an element of <propeller>")))
                }
            }
        }
        let ixx = ixx.ok_or_else(|| src.error(root, "<ixx> is missing"))?;
        let diameter = diameter.ok_or_else(|| src.error(root, "<diameter> is missing"))?;
        let fixed = pitch[0] == pitch[1];
        // JSBSim: `maxrpm` makes a constant-speed propeller, `constspeed` decides.
        let constant_speed = match constspeed {
            Some((x, _)) => x as i64 != 0,
            None => rpm[1].is_some(),
        };
        let governor = if fixed {
            if let Some((_, e)) = constspeed.filter(|_| constant_speed) {
                notes.push(format!(
                    "{}: <constspeed> has no effect on a fixed-pitch propeller",
                    src.place(e)
                ));
            }
            None
        } else if constant_speed {
            notes.push(format!(
                "{}: the propeller is never feathered (a piston engine's governor keeps it turning)",
                src.place(root)
            ));
            Some(Governor {
                min_rpm: rpm[0].unwrap_or(0.0),
                max_rpm: rpm[1].unwrap_or(0.0),
            })
        } else {
            return Err(src.error(
                root,
                "a variable-pitch propeller without a governor (its blade angle set by a system) is not read",
            ));
        };
        let dims = if fixed { 1 } else { 2 };
        let table = |k: usize, what: &str, dims: usize| -> Result<Option<Table>, JsbsimError> {
            tables[k]
                .map(|n| internal_table(&src, n, dims))
                .transpose()
                .map_err(|e| match e {
                    JsbsimError::Invalid {
                        file,
                        line,
                        element,
                        message,
                    } => JsbsimError::Invalid {
                        file,
                        line,
                        element,
                        message: format!("{message} ({what})"),
                    },
                    other => other,
                })
        };
        let shape = if fixed {
            "over the advance ratio: the propeller has a fixed pitch"
        } else {
            "over the advance ratio (rows) and the blade angle (columns)"
        };
        let c_thrust = table(0, shape, dims)?
            .ok_or_else(|| src.error(root, "the C_THRUST table is missing"))?;
        let c_power = table(1, shape, dims)?
            .ok_or_else(|| src.error(root, "the C_POWER table is missing"))?;
        let mach = [
            table(2, "over the helical tip Mach", 1)?,
            table(3, "over the helical tip Mach", 1)?,
        ];
        Ok(Self {
            file: file.to_string(),
            name: root.attribute("name").unwrap_or("").to_string(),
            ixx,
            diameter,
            gear_ratio,
            pitch,
            governor,
            c_thrust,
            c_power,
            mach,
            factors,
            sense_multiplier,
            notes,
        })
    }

    /// The propeller of engine `i` in the graph: its definitions (JSBSim's
    /// `propulsion/engine[i]/...` properties, module docs) and states, with
    /// `engine_power` the engine's shaft power (ft lbf/s, an expression of the
    /// propeller's speed `propulsion/engine[i]/propeller-rpm`), `advance` the governor's
    /// lever (for a constant-speed propeller), `sense` 1 or -1 and `p_factor`
    /// (structural inches per radian) from the aircraft's `<thruster>`, and
    /// `initial_rpm` where a simulation starts the propeller without a trim.
    #[allow(clippy::too_many_arguments)]
    pub fn model(
        &self,
        i: usize,
        air: &Air,
        engine_power: Expr,
        advance: Option<Expr>,
        sense: f64,
        p_factor: f64,
        initial_rpm: f64,
    ) -> (Vec<(String, Expr)>, Vec<GraphState>) {
        let p = |name: &str| engine_property(i, name);
        let var = |name: &str| Expr::var(&p(name));
        let d = self.diameter;
        let [vel, v, w] = air.velocity.clone();
        let mut defs: Vec<(String, Expr)> = Vec::new();
        let mut states = Vec::new();
        let rpm = var("propeller-rpm");
        let rps = || rpm.clone() * c(1.0 / 60.0);
        states.push(GraphState {
            name: p("propeller-rpm"),
            input: p("propeller-rpm"),
            unit: "rpm".into(),
            initial: initial_rpm,
            derivative: p("propeller-rpm-rate"),
            steady: None,
        });
        match self.governor {
            None => defs.push((p("blade-angle"), c(self.pitch[0]))),
            Some(g) => {
                let [lo, hi] = self.pitch;
                let beta = Expr::var(&p("blade-angle-state"));
                let required = c(g.min_rpm) + c(g.max_rpm - g.min_rpm) * advance.unwrap_or(c(0.0));
                let rate = Expr::piecewise(
                    vec![(gt(rpm.clone(), c(200.0)), rpm.clone() - required)],
                    c(0.0),
                );
                let r = Expr::var(&p("blade-angle-rate-free"));
                let stopped = gt(beta.clone(), c(hi - 1e-12))
                    .binary(Binary::And, gt(r.clone(), c(0.0)))
                    .binary(
                        Binary::Or,
                        beta.clone()
                            .lt(c(lo + 1e-12))
                            .binary(Binary::And, r.clone().lt(c(0.0))),
                    );
                defs.push((p("blade-angle-rate-free"), rate));
                defs.push((
                    p("blade-angle-rate"),
                    Expr::piecewise(vec![(stopped, c(0.0))], r),
                ));
                defs.push((p("blade-angle"), beta.max(c(lo)).min(c(hi))));
                states.push(GraphState {
                    name: p("blade-angle"),
                    input: p("blade-angle-state"),
                    unit: "deg".into(),
                    initial: lo,
                    derivative: p("blade-angle-rate"),
                    steady: None,
                });
            }
        }
        let lookup = |t: &Table, j: Expr| match self.governor {
            None => Expr::table(t, vec![j]),
            Some(_) => Expr::table(t, vec![j, var("blade-angle")]),
        };
        defs.push((
            p("advance-ratio"),
            Expr::piecewise(
                vec![(gt(rps(), c(0.01)), vel.clone() / (rps() * c(d)))],
                vel.clone() * c(1.0 / d),
            ),
        ));
        let tip = rps() * c(std::f64::consts::PI * d);
        defs.push((
            p("helical-tip-Mach"),
            (tip.clone() * tip + vel.clone() * vel.clone()).unary(crate::graph::Unary::Sqrt)
                / air.sound.clone(),
        ));
        let with_mach = |x: Expr, k: usize| match &self.mach[k] {
            Some(t) => x * Expr::table(t, vec![var("helical-tip-Mach")]),
            None => x,
        };
        let j = var("advance-ratio");
        defs.push((
            p("thrust-coefficient"),
            with_mach(lookup(&self.c_thrust, j.clone()) * c(self.factors[0]), 0),
        ));
        defs.push((
            p("power-coefficient"),
            with_mach(lookup(&self.c_power, j) * c(self.factors[1]), 1),
        ));
        let rho = air.density.clone();
        defs.push((
            p("thrust-lbs"),
            var("thrust-coefficient") * rps() * rps() * c(d.powi(4)) * rho.clone(),
        ));
        let n = || rps().max(c(0.01));
        defs.push((
            p("propeller-power-ftlbps"),
            var("power-coefficient") * n() * n() * n() * c(d.powi(5)) * rho.clone(),
        ));
        // Momentum theory, signs apart (module docs).
        let area = 0.25 * d * d * std::f64::consts::PI;
        let sum = vel.clone() * vel.clone().abs() + c(2.0) * var("thrust-lbs") / (rho * c(area));
        defs.push((p("prop-induced-velocity-sum"), sum));
        let s = var("prop-induced-velocity-sum");
        let momentum = Expr::piecewise(
            vec![(
                gt(s.clone(), c(0.0)),
                c(0.5) * (s.clone().unary(crate::graph::Unary::Sqrt) - vel.clone()),
            )],
            c(-0.5) * (vel.clone() + (-s).unary(crate::graph::Unary::Sqrt)),
        );
        defs.push((p("prop-induced-velocity-momentum"), momentum));
        let vi = var("prop-induced-velocity-momentum");
        defs.push((
            p("prop-induced-velocity_fps"),
            Expr::piecewise(
                vec![(
                    ((vel.clone() + c(2.0) * vi.clone()) * vel.clone()).lt(c(0.0)),
                    c(-0.5) * vel.clone(),
                )],
                vi,
            ),
        ));
        let omega = || rps() * c(2.0 * std::f64::consts::PI);
        defs.push((p("shaft-power-ftlbps"), engine_power));
        let pe = var("shaft-power-ftlbps");
        defs.push((
            p("propeller-torque-ftlb"),
            c(-sense) * pe.clone() / omega().max(c(0.01)),
        ));
        let excess = pe - var("propeller-power-ftlbps");
        let torque = Expr::piecewise(
            vec![(gt(omega(), c(0.01)), excess.clone() / omega())],
            excess,
        );
        // d(rpm)/dt = 60 (Q / I_xx) / (2 pi).
        let rate = torque * c(60.0 / (2.0 * std::f64::consts::PI * self.ixx));
        defs.push((p("propeller-rpm-rate-free"), rate));
        let r = var("propeller-rpm-rate-free");
        defs.push((
            p("propeller-rpm-rate"),
            Expr::piecewise(
                vec![(
                    gt(c(1e-12), rpm.clone()).binary(Binary::And, r.clone().lt(c(0.0))),
                    c(0.0),
                )],
                r,
            ),
        ));
        defs.push((p("engine-rpm"), rpm.clone() * c(self.gear_ratio)));
        defs.push((p("propeller-sense"), c(sense)));
        // P-factor: the thrust acts off the shaft (module docs).
        let tangential =
            (v.clone() * v.clone() + w.clone() * w.clone()).unary(crate::graph::Unary::Sqrt);
        defs.push((p("p-factor-tangential-fps"), tangential));
        let t = var("p-factor-tangential-fps");
        let shift = |along: Expr| {
            if p_factor <= 0.0001 {
                return c(0.0);
            }
            let angle = t.clone().binary(
                Binary::Atan2,
                vel.clone() + var("prop-induced-velocity_fps"),
            );
            Expr::piecewise(
                vec![(
                    gt(t.clone(), c(0.0001)),
                    c(sense * p_factor) * angle / t.clone() * along,
                )],
                c(0.0),
            )
        };
        defs.push((p("p-factor-shift-y-in"), shift(w)));
        defs.push((p("p-factor-shift-z-in"), shift(v)));
        defs.push((
            p("angular-momentum-slugft2_sec"),
            omega() * c(self.ixx * sense * self.sense_multiplier),
        ));
        (defs, states)
    }
}

/// A foot-pound, N m.
pub const FOOT_POUND: f64 = super::units::LBF * FOOT;
