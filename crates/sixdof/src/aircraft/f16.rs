//! The subsonic F-16 of Stevens & Lewis, *Aircraft Control and Simulation* (2nd ed.
//! 2003), Appendix A: table-driven aerodynamics in body axes and an afterburning engine
//! with a first-order power lag. The tables are the files in `aircraft/f16/` (embedded),
//! whose README states the model; `docs/f16.md` describes how sixdof uses it.
//!
//! Aerodynamic build-up, body axes (alpha, beta and the surfaces `de da dr` in degrees
//! inside the tables and formulas, `q`, `p`, `r` in rad/s):
//!
//! ```text
//! CX = CX(alpha, de) + (cbar q / 2V) CXq(alpha)
//! CY = -0.02 beta + 0.021 (da/20) + 0.086 (dr/30) + (b/2V) (CYr(alpha) r + CYp(alpha) p)
//! CZ = CZ(alpha) (1 - (beta/57.3)^2) - 0.19 (de/25) + (cbar q / 2V) CZq(alpha)
//! Cl = Cl(alpha, beta) + dLda(alpha, beta) (da/20) + dLdr(alpha, beta) (dr/30) + (b/2V) (Clr r + Clp p)
//! Cm = Cm(alpha, de) + (cbar q / 2V) Cmq(alpha) + CZ (xcg_ref - xcg)
//! Cn = Cn(alpha, beta) + dNda(alpha, beta) (da/20) + dNdr(alpha, beta) (dr/30) + (b/2V) (Cnr r + Cnp p)
//!      - CY (xcg_ref - xcg) cbar / b
//! ```
//!
//! with `Cl(alpha, beta) = Cl(alpha, |beta|) sign(beta)` and the same for `Cn`. Forces
//! `qbar S (CX, CY, CZ)`, moments `qbar S (b Cl, cbar Cm, b Cn)`. The model has no
//! `alpha'` terms.
//!
//! Control signs: the book's `de`, `da`, `dr` are sixdof's elevator, aileron and rudder
//! converted to degrees, with no change of sign. Its tables say so (`Cm` falls with
//! `de`, `dLda < 0`, `dNdr < 0`, `CY` rises with `dr`: trailing edge down, right aileron
//! down and trailing edge left positive, as in sixdof), and the book's check case
//! (Table 3.5-2, `tests/f16.rs`), which deflects all three surfaces, is reproduced with
//! the signs unchanged.
//!
//! Everything outside the tables is SI: the conversions to degrees, feet and pounds are
//! made here, at the boundary. The piecewise parts (`|beta|`, the engine's branches)
//! branch on the value part of their arguments and compute in the generic scalar, so
//! dual numbers carry exact derivatives; at a table breakpoint or a branch point they
//! are one-sided (see [`super::tables`]).

use super::graph::{GraphAerodynamics, GraphOutputs};
use super::tables::{Columns, Table1, Table2, TableError};
use super::{DataRange, FlightState, ForceModel, Geometry, InternalState, Loads};
use crate::graph::table::{BreakpointPool, Located};
use crate::graph::{Expr, GraphBuilder};
use crate::scalar::Scalar;
use crate::state::Controls;
use crate::units::{DEGREE, FOOT, POUND_FORCE};

/// Weight, lbf (the 25 000 lb printed with some listings is not the check case's).
pub const WEIGHT_LBF: f64 = 20_490.445_9;
/// The model's acceleration of gravity, ft/s^2 (part of the published model).
pub const GRAVITY_FT_S2: f64 = 32.17;
/// Mass, slug: weight over gravity, 636.942 68 (quoted as 636.94). The unrounded value
/// is the one that reproduces the book's check case: with 636.94, VT' and alpha' are off
/// by 3.2e-6 and 1.6e-6 relative.
pub const MASS_SLUG: f64 = WEIGHT_LBF / GRAVITY_FT_S2;
/// Moments of inertia `Ixx, Iyy, Izz` and product `Ixz` (`integral of x z dm`),
/// body axes, slug ft^2.
pub const INERTIA_SLUG_FT2: [f64; 4] = [9496.0, 55_814.0, 63_100.0, 982.0];
/// Wing area S, ft^2.
pub const WING_AREA_FT2: f64 = 300.0;
/// Span b, ft.
pub const SPAN_FT: f64 = 30.0;
/// Mean aerodynamic chord cbar, ft.
pub const CHORD_FT: f64 = 11.32;
/// CG position of the moment data, fraction of cbar.
pub const XCG_REF: f64 = 0.35;
/// Angular momentum of the engine's rotor, along body +x, slug ft^2/s.
pub const ENGINE_MOMENTUM_SLUG_FT2_S: f64 = 160.0;
/// Control limits, degrees: elevator, aileron, rudder (each symmetric, +-).
pub const SURFACE_LIMITS_DEG: [f64; 3] = [25.0, 21.5, 30.0];
/// How far past the last alpha breakpoint (45 deg) trims may extrapolate, deg: half a
/// 5-deg cell. The book's own low-speed trims reach 45.6 deg this way.
pub const ALPHA_EXTRAPOLATION_DEG: f64 = 2.5;
/// The Mach range of the data: the model is subsonic, the engine tables end at Mach 1.
pub const MACH_RANGE: [f64; 2] = [0.0, 1.0];

/// `(path, text)` of a file in `aircraft/f16/`.
macro_rules! f16_file {
    ($name:literal) => {
        (
            concat!("aircraft/f16/", $name),
            include_str!(concat!("../../../../aircraft/f16/", $name)),
        )
    };
}
/// The embedded table files, `(name, text)`, as copied from the book's transcription.
const CX: (&str, &str) = f16_file!("cx_rows-elevator_cols-alpha.csv");
const CZ: (&str, &str) = f16_file!("cz_alpha.csv");
const CM: (&str, &str) = f16_file!("cm_rows-elevator_cols-alpha.csv");
const CL: (&str, &str) = f16_file!("cl_rows-absbeta_cols-alpha.csv");
const CN: (&str, &str) = f16_file!("cn_rows-absbeta_cols-alpha.csv");
const DLDA: (&str, &str) = f16_file!("dlda_rows-beta_cols-alpha.csv");
const DLDR: (&str, &str) = f16_file!("dldr_rows-beta_cols-alpha.csv");
const DNDA: (&str, &str) = f16_file!("dnda_rows-beta_cols-alpha.csv");
const DNDR: (&str, &str) = f16_file!("dndr_rows-beta_cols-alpha.csv");
const DAMPING: (&str, &str) = f16_file!("damping_alpha.csv");
const THRUST_IDLE: (&str, &str) = f16_file!("thrust-idle_rows-mach_cols-altitude.csv");
const THRUST_MIL: (&str, &str) = f16_file!("thrust-mil_rows-mach_cols-altitude.csv");
const THRUST_MAX: (&str, &str) = f16_file!("thrust-max_rows-mach_cols-altitude.csv");

/// The axis names of the files' headers.
const ALPHA: &str = "alpha_deg";
const BETA: &str = "beta_deg";
const ABS_BETA: &str = "abs_beta_deg";
const ELEVATOR: &str = "elevator_deg";
const MACH: &str = "mach";
const ALTITUDE: &str = "altitude_ft";

/// Degrees per radian.
const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;

fn table2((name, text): (&str, &str), rows: &str, columns: &str) -> Result<Table2, TableError> {
    Table2::parse(text, name)?.oriented(rows, columns)
}

/// A 1-D file whose breakpoints must be alpha.
fn alpha_columns((name, text): (&str, &str)) -> Result<Columns, TableError> {
    let columns = Columns::parse(text, name)?;
    if columns.axis() == ALPHA {
        Ok(columns)
    } else {
        Err(TableError::Axes {
            table: name.to_string(),
            expected: ALPHA.to_string(),
            found: columns.axis().to_string(),
        })
    }
}

/// An embedded table; they are checked by the tests, so a failure is a build defect.
fn embedded<T>(result: Result<T, TableError>) -> T {
    result.unwrap_or_else(|e| panic!("embedded F-16 table is invalid (a build defect): {e}"))
}

/// The nine damping coefficients against alpha (deg), per unit `q cbar/2V`, `p b/2V`
/// or `r b/2V`.
#[derive(Debug, Clone, PartialEq)]
pub struct F16Damping {
    /// `CXq`.
    pub cxq: Table1,
    /// `CYr`.
    pub cyr: Table1,
    /// `CYp`.
    pub cyp: Table1,
    /// `CZq`.
    pub czq: Table1,
    /// `Clr`.
    pub clr: Table1,
    /// `Clp`.
    pub clp: Table1,
    /// `Cmq`.
    pub cmq: Table1,
    /// `Cnr`.
    pub cnr: Table1,
    /// `Cnp`.
    pub cnp: Table1,
}

/// The F-16's aerodynamics (module docs). Every 2-D table is oriented with alpha
/// (deg) as its rows.
#[derive(Debug, Clone, PartialEq)]
pub struct F16Aerodynamics {
    /// CG position, fraction of cbar (the data are for [`XCG_REF`]).
    pub xcg: f64,
    /// `CX(alpha, de)`.
    pub cx: Table2,
    /// `CZ(alpha)`, before the sideslip and elevator terms.
    pub cz: Table1,
    /// `Cm(alpha, de)`.
    pub cm: Table2,
    /// `Cl(alpha, |beta|)`.
    pub cl: Table2,
    /// `Cn(alpha, |beta|)`.
    pub cn: Table2,
    /// Rolling moment per unit `da/20`, `(alpha, beta)`.
    pub dlda: Table2,
    /// Rolling moment per unit `dr/30`, `(alpha, beta)`.
    pub dldr: Table2,
    /// Yawing moment per unit `da/20`, `(alpha, beta)`.
    pub dnda: Table2,
    /// Yawing moment per unit `dr/30`, `(alpha, beta)`.
    pub dndr: Table2,
    /// Damping coefficients.
    pub damping: F16Damping,
}

impl F16Aerodynamics {
    /// The book's tables with the CG at `xcg` (fraction of cbar).
    pub fn new(xcg: f64) -> Self {
        embedded(Self::from_embedded(xcg))
    }

    /// The tables read from their files, every alpha, beta and elevator axis one
    /// shared breakpoint set, so that [`F16Aerodynamics::loads`] places each once.
    fn from_embedded(xcg: f64) -> Result<Self, TableError> {
        let pool = &mut BreakpointPool::default();
        let damping = alpha_columns(DAMPING)?;
        let cz = alpha_columns(CZ)?;
        let t2 = |file, columns, pool: &mut BreakpointPool| {
            table2(file, ALPHA, columns).map(|t| t.shared(pool))
        };
        let d = |name: &str, pool: &mut BreakpointPool| damping.table(name).map(|t| t.shared(pool));
        Ok(Self {
            xcg,
            cx: t2(CX, ELEVATOR, pool)?,
            cz: cz.table("CZ_base")?.shared(pool),
            cm: t2(CM, ELEVATOR, pool)?,
            cl: t2(CL, ABS_BETA, pool)?,
            cn: t2(CN, ABS_BETA, pool)?,
            dlda: t2(DLDA, BETA, pool)?,
            dldr: t2(DLDR, BETA, pool)?,
            dnda: t2(DNDA, BETA, pool)?,
            dndr: t2(DNDR, BETA, pool)?,
            damping: F16Damping {
                cxq: d("CXq", pool)?,
                cyr: d("CYr", pool)?,
                cyp: d("CYp", pool)?,
                czq: d("CZq", pool)?,
                clr: d("Clr", pool)?,
                clp: d("Clp", pool)?,
                cmq: d("Cmq", pool)?,
                cnr: d("Cnr", pool)?,
                cnp: d("Cnp", pool)?,
            },
        })
    }

    /// The CG position as a vehicle parameter.
    pub fn xcg_parameter(&self) -> super::Parameter {
        super::Parameter {
            name: "xcg".into(),
            unit: "1",
            description: format!(
                "CG position aft of the leading edge, fraction of the mean chord (the data's: {XCG_REF})"
            ),
            value: self.xcg,
        }
    }

    /// Moves the CG to `xcg` (fraction of cbar, 0 to 1), or says why not.
    pub fn set_xcg(&mut self, xcg: f64) -> Result<(), String> {
        if !(0.0..1.0).contains(&xcg) {
            return Err(format!(
                "the CG position is a fraction of the mean chord, between 0 and 1; got {xcg}"
            ));
        }
        self.xcg = xcg;
        Ok(())
    }

    /// The model in a few lines for people.
    pub fn describe(&self) -> Vec<String> {
        let range = self.data_range();
        vec![
            format!(
                "aerodynamics: F-16 lookup tables (Stevens & Lewis App. A), body axes, CG at {} cbar",
                self.xcg
            ),
            format!(
                "  data: alpha {:.0} to {:.0} deg, beta {:.0} to {:.0} deg, Mach {} to {}",
                range.alpha[0] / DEGREE,
                range.alpha[1] / DEGREE,
                range.beta[0] / DEGREE,
                range.beta[1] / DEGREE,
                range.mach[0],
                range.mach[1]
            ),
        ]
    }

    /// The ranges of the tables: alpha -10..45 deg, beta -30..30 deg, and
    /// [`MACH_RANGE`]. Outside them the tables extrapolate.
    pub fn data_range(&self) -> DataRange {
        let ends = |b: &[f64]| [b[0] * DEGREE, b[b.len() - 1] * DEGREE];
        DataRange {
            alpha: ends(self.cx.rows()),
            beta: ends(self.dlda.columns()),
            mach: MACH_RANGE,
            alpha_extrapolation: ALPHA_EXTRAPOLATION_DEG * DEGREE,
        }
    }
}

impl F16Aerodynamics {
    /// The same aerodynamics as a function graph on the same tables ([`crate::graph`]),
    /// with the CG position as the parameter `xcg` (fraction of cbar): the module docs'
    /// build-up, term for term and in the same order of operations.
    pub fn graph(&self) -> GraphAerodynamics {
        let v = Expr::var;
        let c = Expr::cst;
        let t1 = |t: &Table1, x: Expr| Expr::table(t.table(), vec![x]);
        let t2 = |t: &Table2, x: Expr, y: Expr| Expr::table(t.table(), vec![x, y]);
        let odd = |t: &Table2| {
            Expr::piecewise(
                vec![(
                    v("beta_deg").ge(c(0.0)),
                    t2(t, v("alpha_deg"), v("beta_deg")),
                )],
                -t2(t, v("alpha_deg"), -v("beta_deg")),
            )
        };
        let d = &self.damping;
        let a = || v("alpha_deg");
        let mut g = GraphBuilder::new();
        for input in [
            "alpha", "beta", "elevator", "aileron", "rudder", "p", "q", "r", "airspeed", "chord",
            "span", "xcg",
        ] {
            g.input(input);
        }
        g.define("alpha_deg", v("alpha") * c(DEG_PER_RAD))
            .define("beta_deg", v("beta") * c(DEG_PER_RAD))
            .define("de", v("elevator") * c(DEG_PER_RAD))
            .define("da", v("aileron") * c(DEG_PER_RAD))
            .define("dr", v("rudder") * c(DEG_PER_RAD))
            .define("half_over_v", c(1.0) / v("airspeed") * c(0.5))
            .define("cq", v("q") * v("half_over_v") * v("chord"))
            .define("b2v", v("half_over_v") * v("span"))
            .define("da20", v("da") / c(20.0))
            .define("dr30", v("dr") / c(30.0))
            .define("beta_57", v("beta_deg") / c(57.3))
            .define("cg_shift", c(XCG_REF) - v("xcg"))
            .define("CX", t2(&self.cx, a(), v("de")) + v("cq") * t1(&d.cxq, a()))
            .define(
                "CY",
                v("beta_deg") * c(-0.02)
                    + v("da20") * c(0.021)
                    + v("dr30") * c(0.086)
                    + v("b2v") * (t1(&d.cyr, a()) * v("r") + t1(&d.cyp, a()) * v("p")),
            )
            .define(
                "CZ",
                t1(&self.cz, a()) * (c(1.0) - v("beta_57") * v("beta_57"))
                    - v("de") / c(25.0) * c(0.19)
                    + v("cq") * t1(&d.czq, a()),
            )
            .define(
                "Cl",
                odd(&self.cl)
                    + t2(&self.dlda, a(), v("beta_deg")) * v("da20")
                    + t2(&self.dldr, a(), v("beta_deg")) * v("dr30")
                    + v("b2v") * (t1(&d.clr, a()) * v("r") + t1(&d.clp, a()) * v("p")),
            )
            .define(
                "Cm",
                t2(&self.cm, a(), v("de")) + v("cq") * t1(&d.cmq, a()) + v("CZ") * v("cg_shift"),
            )
            .define(
                "Cn",
                odd(&self.cn)
                    + t2(&self.dnda, a(), v("beta_deg")) * v("da20")
                    + t2(&self.dndr, a(), v("beta_deg")) * v("dr30")
                    + v("b2v") * (t1(&d.cnr, a()) * v("r") + t1(&d.cnp, a()) * v("p"))
                    - v("CY") * (v("cg_shift") * v("chord") / v("span")),
            );
        let defect = |e: &dyn std::fmt::Display| -> ! {
            panic!("the F-16 graph is invalid (a build defect): {e}")
        };
        let graph = g.compile().unwrap_or_else(|e| defect(&e));
        GraphAerodynamics::new(
            graph,
            GraphOutputs::BodyCoefficients,
            &[("xcg", self.xcg)],
            self.data_range(),
        )
        .unwrap_or_else(|e| defect(&e))
    }
}

/// `|beta|`, branching on the value part (so a dual number's slope flips sign with it).
fn abs_beta<T: Scalar>(beta: T) -> T {
    if beta.value() >= 0.0 {
        beta
    } else {
        -beta
    }
}

/// `f(alpha, |beta|) sign(beta)` at `alpha` and `|beta|` placed among the table's
/// breakpoints, differentiable through `beta = 0` where `f` is zero.
fn odd_in_beta<T: Scalar>(
    table: &Table2,
    alpha: &Located<'_, T>,
    abs_beta: &Located<'_, T>,
    beta: T,
) -> T {
    let f = table.eval_located(alpha, abs_beta);
    if beta.value() >= 0.0 {
        f
    } else {
        -f
    }
}

impl ForceModel for F16Aerodynamics {
    fn loads<T: Scalar>(
        &self,
        geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        _internal: &[T],
    ) -> Loads<T> {
        let Geometry {
            wing_area,
            span,
            chord,
        } = *geometry;
        let alpha = flight.alpha * DEG_PER_RAD;
        let beta = flight.beta * DEG_PER_RAD;
        let de = controls.elevator * DEG_PER_RAD;
        let da = controls.aileron * DEG_PER_RAD;
        let dr = controls.rudder * DEG_PER_RAD;
        let [p, q, r] = flight.omega;
        let half_over_v = flight.half_over_airspeed();
        let (cq, b2v) = (q * half_over_v * chord, half_over_v * span);
        let (da20, dr30) = (da / 20.0, dr / 30.0);
        let d = &self.damping;
        // Alpha, beta and de placed among the breakpoints once for all the tables on
        // them (every table gives the same value as its own `eval`).
        let at_alpha = self.cx.locate_row(alpha);
        let at_beta = self.dlda.locate_column(beta);
        let at_de = self.cx.locate_column(de);
        let at_abs_beta = self.cl.locate_column(abs_beta(beta));

        let cx = self.cx.eval_located(&at_alpha, &at_de) + cq * d.cxq.eval_located(&at_alpha);
        let cy = beta * -0.02
            + da20 * 0.021
            + dr30 * 0.086
            + b2v * (d.cyr.eval_located(&at_alpha) * r + d.cyp.eval_located(&at_alpha) * p);
        let beta_57 = beta / 57.3;
        let cz = self.cz.eval_located(&at_alpha) * (T::one() - beta_57 * beta_57)
            - de / 25.0 * 0.19
            + cq * d.czq.eval_located(&at_alpha);
        let cl = odd_in_beta(&self.cl, &at_alpha, &at_abs_beta, beta)
            + self.dlda.eval_located(&at_alpha, &at_beta) * da20
            + self.dldr.eval_located(&at_alpha, &at_beta) * dr30
            + b2v * (d.clr.eval_located(&at_alpha) * r + d.clp.eval_located(&at_alpha) * p);
        let cm = self.cm.eval_located(&at_alpha, &at_de)
            + cq * d.cmq.eval_located(&at_alpha)
            + cz * (XCG_REF - self.xcg);
        let cn = odd_in_beta(&self.cn, &at_alpha, &at_abs_beta, beta)
            + self.dnda.eval_located(&at_alpha, &at_beta) * da20
            + self.dndr.eval_located(&at_alpha, &at_beta) * dr30
            + b2v * (d.cnr.eval_located(&at_alpha) * r + d.cnp.eval_located(&at_alpha) * p)
            - cy * ((XCG_REF - self.xcg) * chord / span);

        let qs = flight.dynamic_pressure * wing_area;
        Loads {
            force: [qs * cx, qs * cy, qs * cz],
            moment: [qs * cl * span, qs * cm * chord, qs * cn * span],
            ..Loads::zero()
        }
    }
}

/// The F-16's engine: thrust from the idle, military and maximum (afterburner) tables at
/// the current Mach and altitude, blended by the power `P` (percent), an internal state
/// that lags the power commanded by the throttle. Thrust acts along body +x through the
/// CG; the rotor's angular momentum is in the aircraft's
/// [`super::MassProperties::rotor_momentum`].
#[derive(Debug, Clone, PartialEq)]
pub struct F16Engine {
    /// Idle thrust, lbf, `(Mach, altitude ft)`.
    pub idle: Table2,
    /// Military thrust, lbf, `(Mach, altitude ft)`.
    pub mil: Table2,
    /// Maximum (afterburner) thrust, lbf, `(Mach, altitude ft)`.
    pub max: Table2,
}

impl F16Engine {
    /// The book's thrust tables.
    pub fn new() -> Self {
        embedded(Self::from_embedded())
    }

    /// The tables read from their files on one shared Mach and one altitude breakpoint
    /// set, so that [`F16Engine::thrust`] places each once.
    fn from_embedded() -> Result<Self, TableError> {
        let pool = &mut BreakpointPool::default();
        Ok(Self {
            idle: table2(THRUST_IDLE, MACH, ALTITUDE)?.shared(pool),
            mil: table2(THRUST_MIL, MACH, ALTITUDE)?.shared(pool),
            max: table2(THRUST_MAX, MACH, ALTITUDE)?.shared(pool),
        })
    }

    /// Thrust, N, at a power (percent), Mach number and altitude (m):
    /// `Tidle + (Tmil - Tidle) P/50` below 50 %, `Tmil + (Tmax - Tmil) (P - 50)/50` above.
    pub fn thrust<T: Scalar>(&self, power: T, mach: T, altitude: T) -> T {
        let mach = self.mil.locate_row(mach);
        let altitude_ft = self.mil.locate_column(altitude / FOOT);
        let mil = self.mil.eval_located(&mach, &altitude_ft);
        let pounds = if power.value() < 50.0 {
            let idle = self.idle.eval_located(&mach, &altitude_ft);
            idle + (mil - idle) * power * 0.02
        } else {
            let max = self.max.eval_located(&mach, &altitude_ft);
            mil + (max - mil) * (power - 50.0) * 0.02
        };
        pounds * POUND_FORCE
    }
}

impl Default for F16Engine {
    fn default() -> Self {
        Self::new()
    }
}

/// Commanded power, percent, of a throttle setting 0..1 (the book's `TGEAR`).
pub fn commanded_power<T: Scalar>(throttle: T) -> T {
    if throttle.value() <= 0.77 {
        throttle * 64.94
    } else {
        throttle * 217.38 - 117.38
    }
}

/// `P'`, percent/s, of the power `P` towards the commanded power `Pc` (the book's
/// `PDOT`): the engine lights or leaves the afterburner through 60 % or 40 %, with a
/// time constant that lengthens with the gap below 50 %.
pub fn power_rate<T: Scalar>(power: T, commanded: T) -> T {
    let (target, inverse_tau) = match (commanded.value() >= 50.0, power.value() >= 50.0) {
        (true, true) => (commanded, T::cst(5.0)),
        (true, false) => {
            let target = T::cst(60.0);
            (target, inverse_time_constant(target - power))
        }
        (false, true) => (T::cst(40.0), T::cst(5.0)),
        (false, false) => (commanded, inverse_time_constant(commanded - power)),
    };
    inverse_tau * (target - power)
}

/// `1/tau`, 1/s, of a power gap in percent (the book's `RTAU`).
fn inverse_time_constant<T: Scalar>(gap: T) -> T {
    let g = gap.value();
    if g <= 25.0 {
        T::one()
    } else if g >= 50.0 {
        T::cst(0.1)
    } else {
        T::cst(1.9) - gap * 0.036
    }
}

impl F16Engine {
    /// The model in a few lines for people.
    pub fn describe(&self) -> Vec<String> {
        vec![
            "propulsion: F-16 engine, thrust tables (idle, military, maximum) in Mach and".into(),
            "  altitude; first-order power lag, internal state 'power' (percent)".into(),
        ]
    }
}

impl ForceModel for F16Engine {
    fn internal_states(&self) -> &[InternalState] {
        static POWER: [InternalState; 1] = [InternalState::new("power", "percent", 0.0)];
        &POWER
    }

    fn loads<T: Scalar>(
        &self,
        _geometry: &Geometry,
        flight: &FlightState<T>,
        _controls: &Controls<T>,
        internal: &[T],
    ) -> Loads<T> {
        let thrust = self.thrust(internal[0], flight.mach(), flight.altitude);
        Loads {
            force: [thrust, T::zero(), T::zero()],
            ..Loads::zero()
        }
    }

    fn internal_derivatives<T: Scalar>(
        &self,
        _geometry: &Geometry,
        _flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) {
        out[0] = power_rate(internal[0], commanded_power(controls.throttle));
    }

    fn internal_equilibrium<T: Scalar>(
        &self,
        _geometry: &Geometry,
        _flight: &FlightState<T>,
        controls: &Controls<T>,
        out: &mut [T],
    ) -> bool {
        out[0] = commanded_power(controls.throttle);
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;

    #[test]
    fn the_embedded_tables_are_read_and_oriented_by_their_headers() {
        let a = F16Aerodynamics::from_embedded(XCG_REF).unwrap();
        let e = F16Engine::from_embedded().unwrap();
        for t in [
            &a.cx, &a.cm, &a.cl, &a.cn, &a.dlda, &a.dldr, &a.dnda, &a.dndr,
        ] {
            assert_eq!(t.row_axis(), ALPHA, "{}", t.name());
            assert_eq!(t.rows().len(), 12, "{}", t.name());
        }
        for t in [&e.idle, &e.mil, &e.max] {
            assert_eq!((t.row_axis(), t.column_axis()), (MACH, ALTITUDE));
        }
        // Entries picked from the files, so a transposed table shows.
        assert_eq!(a.cx.eval(15.0, 12.0), 0.062);
        assert_eq!(a.cm.eval(-10.0, 24.0), -0.259);
        assert_eq!(a.cl.eval(35.0, 10.0), -0.002);
        assert_eq!(a.dlda.eval(20.0, 30.0), -0.003);
        assert_eq!(a.dndr.eval(-10.0, -30.0), -0.018);
        assert_eq!(a.damping.cmq.eval(40.0), -6.6);
        assert_eq!(e.mil.eval(0.6, 10_000.0), 9839.0);
    }

    #[test]
    fn data_range_is_the_tables_ends() {
        let r = F16Aerodynamics::new(XCG_REF).data_range();
        assert_eq!(r.alpha, [-10.0 * DEGREE, 45.0 * DEGREE]);
        assert_eq!(r.beta, [-30.0 * DEGREE, 30.0 * DEGREE]);
        assert_eq!(r.mach, [0.0, 1.0]);
    }

    /// [`odd_in_beta`] at arguments not yet placed among the breakpoints.
    fn odd<T: Scalar>(table: &Table2, alpha: T, beta: T) -> T {
        let at_alpha = table.locate_row(alpha);
        let at_abs_beta = table.locate_column(abs_beta(beta));
        odd_in_beta(table, &at_alpha, &at_abs_beta, beta)
    }

    #[test]
    fn rolling_and_yawing_tables_are_odd_in_sideslip_and_smooth_through_zero() {
        let a = F16Aerodynamics::new(XCG_REF);
        for beta in [2.0, 7.5, 33.0] {
            assert_eq!(odd(&a.cl, 12.0, -beta), -odd(&a.cl, 12.0, beta));
            assert_eq!(odd(&a.cl, 12.0, beta), a.cl.eval(12.0, beta));
        }
        // At beta = 0 the slope is the first cell's from either side.
        let slope = |b: f64| odd(&a.cn, Dual64::from(5.0), Dual64::new(b, 1.0)).eps;
        assert!((slope(0.0) - 0.019 / 5.0).abs() < 1e-15);
        assert!((slope(-1e-9) - slope(0.0)).abs() < 1e-15);
    }

    #[test]
    fn throttle_gearing_and_power_lag_are_the_books() {
        assert_eq!(commanded_power(0.5), 32.47);
        assert!((commanded_power(0.9_f64) - 78.262).abs() < 1e-12);
        // Both above 50 %: 5/s towards the command.
        assert!((power_rate(90.0_f64, 78.262) - 5.0 * (78.262 - 90.0)).abs() < 1e-12);
        // Lighting the afterburner from 30 %: towards 60 %, 1/tau = 1.9 - 0.036 * 30.
        assert!((power_rate(30.0_f64, 78.262) - 0.82 * 30.0).abs() < 1e-12);
        // Leaving it from 80 %: towards 40 % at 5/s.
        assert_eq!(power_rate(80.0, 20.0), -200.0);
        // Both below: a small gap at 1/s, a big one at 0.1/s.
        assert_eq!(power_rate(20.0, 30.0), 10.0);
        assert!((power_rate(-20.0_f64, 40.0) - 6.0).abs() < 1e-12);
        let mut out = [0.0];
        let c = Controls::new(0.0, 0.0, 0.0, 0.9);
        let flight = FlightState {
            airspeed: 150.0,
            alpha: 0.0,
            beta: 0.0,
            omega: [0.0; 3],
            altitude: 0.0,
            density: 1.225,
            speed_of_sound: 340.0,
            dynamic_pressure: 0.5 * 1.225 * 150.0 * 150.0,
            attitude: [0.0; 3],
            place: crate::aircraft::Place::zero(),
        };
        assert!(F16Engine::new().internal_equilibrium(&Geometry::default(), &flight, &c, &mut out));
        assert_eq!(out[0], commanded_power(0.9));
        assert_eq!(power_rate(out[0], commanded_power(0.9)), 0.0);
    }

    #[test]
    fn thrust_blends_the_tables_by_power() {
        let e = F16Engine::new();
        let h = 20_000.0 * FOOT;
        let at = |p: f64| e.thrust(p, 0.4, h) / POUND_FORCE;
        assert!((at(0.0) - 345.0).abs() < 1e-9);
        assert!((at(50.0) - 6610.0).abs() < 1e-9);
        assert!((at(100.0) - 12_250.0).abs() < 1e-9);
        assert!((at(25.0) - (345.0 + 6610.0) / 2.0).abs() < 1e-9);
    }
}
