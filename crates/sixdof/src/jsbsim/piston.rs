//! JSBSim's piston engine (`<piston_engine>`, `FGPiston` of JSBSim 1.3.3) driving its
//! propeller ([`super::propeller`]), compiled into the function graph.
//!
//! The running engine at engine speed `N` (rpm, the propeller's speed times the gear
//! ratio), throttle `th` and mixture `mix`, in JSBSim's units and constants (Pa, K, m^3,
//! hp; `psftopa` 47.88, `inhgtopa` 3386.38, `in3tom3` 1.6387064e-5, `R_air` 287.3):
//!
//! ```text
//! S = N stroke / 360                                 mean piston speed, ft/s
//! Z_e = S_peak / S (999999 at rest)   Z_t = (1 - th)^2 Z_throttle
//! p_ram = p + ram_air_factor (p_t - p)               p_t the pitot total pressure
//! d(MAP)/dt = (p_ram Z_e / (Z_e + Z_airbox + Z_t) - MAP) / man_press_lag
//! PMEP = (MAP - p) VE                                pumping mean effective pressure
//! r = min(p / MAP, CR)   ve = 0.3 / 1.3 + (CR - r) / (1.3 (CR - 1))
//! m_air = (V_d N / 120) VE ve MAP / (R_air T)        kg/s
//! phi = 1.3 mix 101325 / p     m_fuel = m_air phi / 14.7   (kg/s; lb/s times 2.2046)
//! IHP = 3600 (2.2046 m_fuel) / ISFC MIXTURE(phi / 14.7) - static_friction
//! FMEP = -(fmep_dynamic S 0.3048 + fmep_static)
//! HP = IHP + (PMEP + FMEP) V_d N / (cycles 22371)
//! ```
//!
//! with `Z_airbox = 101320.73 Z_e,rated / maxMAP - Z_e,rated` and
//! `Z_throttle = (S_peak / S_idle) (101320.73 / minMAP - 1) - Z_airbox` (the rated and
//! idle piston speeds at `maxrpm` and `idlerpm`), and where the file gives no `bsfc`,
//! `ISFC = 1.1 V_in3 maxrpm VE (maxmp / 29.92) / (9411 (maxhp + hp_loss - static_friction))`
//! with `hp_loss` the pumping and friction loss at `maxrpm` and `maxmp`. The shaft power
//! `550 HP` (ft lbf/s; not below zero where `N <= 0.1`) drives the propeller.
//!
//! The manifold pressure is an internal state where `man-press-lag` is positive (its
//! default 1 s): JSBSim steps it with Euler at its time step, and where the lag is not
//! above that step it follows at once, as it does here for a lag of zero. The engine
//! runs: JSBSim starts it with `propulsion/set-running` (both magnetos on), and it
//! stops there where the indicated power falls below 0.125 hp or the speed below 80 %
//! of `idlerpm`; sixdof's engine does not stop, so its model is that of the running
//! engine. The exhaust gas, cylinder head and oil temperatures and the oil pressure
//! JSBSim integrates only feed its gauges (`egt-degF`, `cht-degF`,
//! `oil-temperature-degF`, `oil-pressure-psi`), not the power: they are not modelled,
//! and a property that reads one is refused where it is read. The fuel flow
//! (`fuel-flow-rate-pps`) is defined; the fuel it burns is not taken from the tanks.
//! Supercharging (`numboostspeeds` above 0) is refused.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use roxmltree::Node;

use super::engine::EngineModel;
use super::function::Resolver;
use super::propeller::{engine_property, internal_table, Air, Propeller, FOOT_POUND};
use super::units::LBF;
use super::xml::{elements, is_documentation, JsbsimError, Source};
use crate::aircraft::graph::GraphState;
use crate::graph::table::{Breakpoints, Dimension, Extrapolation, Table};
use crate::graph::{Binary, Expr};

/// JSBSim's `psftopa`, Pa per lbf/ft^2 (it rounds 47.880259).
const PSF_TO_PA: f64 = 47.88;
/// JSBSim's `inhgtopa`, Pa per inch of mercury.
const INHG_TO_PA: f64 = 3386.38;
/// JSBSim's `in3tom3`.
const IN3_TO_M3: f64 = 1.638_706_4e-5;
/// JSBSim's `fttom`.
const FT_TO_M: f64 = 0.3048;
/// FGPiston's gas constant of air, J/(kg K).
const R_AIR: f64 = 287.3;
/// FGPiston's standard pressure, Pa.
const STANDARD_PRESSURE: f64 = 101_320.73;
/// ft lbf/s per hp.
const HP: f64 = 550.0;

/// FGPiston's default mixture efficiency over the fuel/air ratio.
const MIXTURE: [(f64, f64); 15] = [
    (0.05000, 0.00000),
    (0.05137, 0.00862),
    (0.05179, 0.21552),
    (0.05430, 0.48276),
    (0.05842, 0.70690),
    (0.06312, 0.83621),
    (0.06942, 0.93103),
    (0.07786, 1.00000),
    (0.08845, 1.00000),
    (0.09270, 0.98276),
    (0.10120, 0.93103),
    (0.11455, 0.72414),
    (0.12158, 0.45690),
    (0.12435, 0.23276),
    (0.12500, 0.00000),
];

/// A `<piston_engine>` file, in JSBSim's units, with the constants FGPiston derives
/// (module docs).
#[derive(Debug, Clone)]
pub struct PistonEngine {
    /// The file, as given.
    pub file: String,
    /// `piston_engine name`.
    pub name: String,
    /// The line of `<piston_engine>`, where a property it cannot read is named.
    pub line: u32,
    /// Manifold pressure at idle and at full throttle, Pa (`minmp`, `maxmp`; the
    /// latter at most 29.9 inHg).
    pub map_range: [f64; 2],
    /// Displacement, m^3.
    pub displacement: f64,
    /// `maxhp`, hp.
    pub max_hp: f64,
    /// Crank revolutions per power stroke times 2 (`cycles`).
    pub cycles: f64,
    /// `idlerpm`, `maxrpm`.
    pub rpm: [f64; 2],
    /// Stroke, in.
    pub stroke: f64,
    /// `compression-ratio`.
    pub compression_ratio: f64,
    /// `ram-air-factor`.
    pub ram_air_factor: f64,
    /// `man-press-lag`, s.
    pub map_lag: f64,
    /// `volumetric-efficiency`.
    pub volumetric_efficiency: f64,
    /// `static-friction`, hp.
    pub static_friction: f64,
    /// Indicated specific fuel consumption, lb/(hp h) (`bsfc`, or derived).
    pub isfc: f64,
    /// `dynamic-fmep` (Pa per m/s of piston speed) and `static-fmep` (Pa).
    pub fmep: [f64; 2],
    /// `peak-piston-speed`, ft/s.
    pub peak_piston_speed: f64,
    /// The air box's and the throttle's impedance constants.
    pub impedance: [f64; 2],
    /// The mixture efficiency over the fuel/air ratio.
    pub mixture: Table,
    /// What was read but cannot change the flight, with `file:line`.
    pub notes: Vec<String>,
}

/// The value of `node` converted from its `unit=` to `unit`, which JSBSim's
/// conversion table holds for these elements: only `unit` itself is read.
fn value(src: &Source, node: Node, unit: Option<&str>) -> Result<f64, JsbsimError> {
    let x = src.number(node)?;
    match (node.attribute("unit"), unit) {
        (None, _) => Ok(x),
        (Some(u), Some(want)) if u.trim() == want => Ok(x),
        (Some(u), Some(want)) => Err(src.error(
            node,
            &format!("unit '{u}' is not read here: give the value in {want}"),
        )),
        (Some(u), None) => Err(src.error(node, &format!("this value takes no unit, got '{u}'"))),
    }
}

impl PistonEngine {
    /// Reads a `<piston_engine>` file (size-capped).
    pub fn read(path: &Path) -> Result<Self, JsbsimError> {
        let text = crate::io::read_capped(path).map_err(|e| JsbsimError::Read {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Parses the text of a `<piston_engine>` file; `file` names it in messages.
    pub fn parse(text: &str, file: &str) -> Result<Self, JsbsimError> {
        let doc = super::xml::parse(text, file)?;
        let src = Source { file, doc: &doc };
        let root = doc.root_element();
        if root.tag_name().name() != "piston_engine" {
            return Err(src.error(root, "a piston engine file's root element is piston_engine"));
        }
        let mut notes = Vec::new();
        let mut note = |e: Node, why: &str| {
            notes.push(format!(
                "{}: <{}> is read; {why}",
                src.place(e),
                e.tag_name().name()
            ));
        };
        // FGPiston's defaults (a Lycoming O-360, more or less).
        let (mut min_mp, mut max_mp) = (6.5, 28.5);
        let mut displacement = 360.0;
        let mut max_hp = 200.0;
        let mut cycles = 4.0;
        let (mut idle_rpm, mut max_rpm) = (600.0, 2800.0);
        let mut stroke = 4.375;
        let mut compression_ratio = 8.5;
        let mut ram_air_factor = 1.0;
        let mut map_lag = 1.0;
        let mut volumetric_efficiency = 0.85;
        let mut static_friction = 1.5;
        let mut isfc = None;
        let mut fmep = [18_400.0, 46_500.0];
        let mut peak_piston_speed = 100.0;
        let mut z_airbox = -999.0;
        let mut mixture = None;
        let mut seen = HashSet::new();
        for e in elements(root) {
            let tag = e.tag_name().name();
            if is_documentation(e) {
                continue;
            }
            if tag != "table" && !seen.insert(tag) {
                return Err(src.error(e, &format!("'{tag}' is given twice")));
            }
            let num = |unit: Option<&str>| value(&src, e, unit);
            match tag {
                "minmp" => min_mp = num(Some("INHG"))?,
                "maxmp" => max_mp = num(Some("INHG"))?,
                "man-press-lag" => map_lag = num(None)?,
                "displacement" => displacement = num(Some("IN3"))?,
                "maxhp" => max_hp = num(Some("HP"))?,
                "static-friction" => static_friction = num(Some("HP"))?,
                "cycles" => cycles = num(None)?,
                "idlerpm" => idle_rpm = num(None)?,
                "maxrpm" => max_rpm = num(None)?,
                "bsfc" => isfc = Some(num(Some("LBS/HP*HR"))?),
                "volumetric-efficiency" => volumetric_efficiency = num(None)?,
                "compression-ratio" => compression_ratio = num(None)?,
                "stroke" => stroke = num(Some("IN"))?,
                "air-intake-impedance-factor" => z_airbox = num(None)?,
                "ram-air-factor" => ram_air_factor = num(None)?,
                "dynamic-fmep" => fmep[0] = num(Some("PA"))?,
                "static-fmep" => fmep[1] = num(Some("PA"))?,
                "peak-piston-speed" => peak_piston_speed = num(None)?,
                "sparkfaildrop" => {
                    num(None)?;
                    note(
                        e,
                        "it drops the power only with one magneto off, and the engine runs on both",
                    );
                }
                "maxthrottle" | "minthrottle" => {
                    num(None)?;
                    note(e, "JSBSim 1.3.3's piston engine does not use it");
                }
                "bore" => {
                    num(Some("IN"))?;
                    note(e, "JSBSim 1.3.3's piston engine does not use it");
                }
                "cylinders" | "cylinder-head-mass" | "cooling-factor" => {
                    num(if tag == "cylinder-head-mass" {
                        Some("KG")
                    } else {
                        None
                    })?;
                    note(e, "it sets the cylinder head temperature, a gauge");
                }
                "oil-pressure-relief-valve-psi"
                | "design-oil-temp-degK"
                | "oil-pressure-rpm-max"
                | "oil-viscosity-index" => {
                    num(match tag {
                        "oil-pressure-relief-valve-psi" => Some("PSI"),
                        "design-oil-temp-degK" => Some("DEGK"),
                        _ => None,
                    })?;
                    note(e, "it sets the oil pressure and temperature, gauges");
                }
                "starter-rpm" | "starter-torque" => {
                    num(None)?;
                    note(
                        e,
                        "the starter cranks a stopped engine, and the engine runs",
                    );
                }
                "numboostspeeds" => {
                    if num(None)? as i64 > 0 {
                        return Err(src.error(e, "supercharging is not read"));
                    }
                    note(e, "no supercharger speeds");
                }
                "boostoverride" | "boostmanual" | "takeoffboost" | "boost-loss-factor"
                | "ratedboost1" | "ratedboost2" | "ratedboost3" | "ratedpower1" | "ratedpower2"
                | "ratedpower3" | "ratedrpm1" | "ratedrpm2" | "ratedrpm3" | "ratedaltitude1"
                | "ratedaltitude2" | "ratedaltitude3" => {
                    if elements(root).any(|n| n.tag_name().name() == "numboostspeeds") {
                        note(e, "the engine has no supercharger speed (numboostspeeds 0)");
                    } else {
                        note(e, "JSBSim reads it only with <numboostspeeds>, which the file does not give");
                    }
                }
                "table" => match e.attribute("name").unwrap_or("") {
                    "MIXTURE" => {
                        if mixture.is_some() {
                            return Err(src.error(e, "the table is given twice"));
                        }
                        mixture = Some(internal_table(&src, e, 1)?);
                    }
                    "COMBUSTION" => {
                        internal_table(&src, e, 1)?;
                        note(
                            e,
                            "the combustion efficiency sets the exhaust gas temperature, a gauge",
                        );
                    }
                    other => {
                        return Err(src.error(
                            e,
                            &format!(
                            "a piston engine's tables are MIXTURE and COMBUSTION, got '{other}'"
                        ),
                        ))
                    }
                },
                other => {
                    return Err(src.error(
                        e,
                        &format!("'{other}' is not an element of <piston_engine>"),
                    ))
                }
            }
        }
        let positive = |x: f64, what: &str| {
            if x > 0.0 {
                Ok(x)
            } else {
                Err(src.error(root, &format!("{what} is {x}: it must be above zero")))
            }
        };
        positive(displacement, "the displacement")?;
        positive(cycles, "cycles")?;
        positive(idle_rpm, "idlerpm")?;
        positive(max_rpm, "maxrpm")?;
        positive(stroke, "the stroke")?;
        positive(min_mp, "minmp")?;
        positive(max_mp, "maxmp")?;
        if compression_ratio <= 1.0 {
            return Err(src.error(root, "the compression ratio must be above 1"));
        }
        let displacement_si = displacement * IN3_TO_M3;
        let rated_piston_speed = max_rpm * stroke / 360.0;
        let isfc = match isfc {
            Some(x) => x,
            None => {
                let pmep = (29.92 - max_mp) * INHG_TO_PA * volumetric_efficiency;
                let fmep = fmep[0] * rated_piston_speed * FT_TO_M + fmep[1];
                let hp_loss = (pmep + fmep) * displacement_si * max_rpm / (cycles * 22_371.0);
                1.1 * displacement * max_rpm * volumetric_efficiency * (max_mp / 29.92)
                    / (9411.0 * (max_hp + hp_loss - static_friction))
            }
        };
        positive(isfc, "the specific fuel consumption")?;
        let max_mp = max_mp.min(29.9);
        let map_range = [min_mp * INHG_TO_PA, max_mp * INHG_TO_PA];
        if z_airbox < 0.0 {
            let ze = peak_piston_speed / rated_piston_speed;
            z_airbox = STANDARD_PRESSURE * ze / map_range[1] - ze;
        }
        let z_throttle = (peak_piston_speed / (idle_rpm * stroke / 360.0))
            * (STANDARD_PRESSURE / map_range[0] - 1.0)
            - z_airbox;
        let mixture = match mixture {
            Some(t) => t,
            None => {
                let b = Breakpoints::new("fuel/air ratio", MIXTURE.iter().map(|r| r.0).collect())
                    .expect("increasing");
                Table::new(
                    "MIXTURE",
                    vec![Dimension {
                        breakpoints: b,
                        extrapolation: Extrapolation::Neither,
                    }],
                    MIXTURE.iter().map(|r| r.1).collect(),
                )
                .expect("one value per breakpoint")
            }
        };
        Ok(Self {
            file: file.to_string(),
            name: root.attribute("name").unwrap_or("").to_string(),
            line: src.line(root),
            map_range,
            displacement: displacement_si,
            max_hp,
            cycles,
            rpm: [idle_rpm, max_rpm],
            stroke,
            compression_ratio,
            ram_air_factor,
            map_lag,
            volumetric_efficiency,
            static_friction,
            isfc,
            fmep,
            peak_piston_speed,
            impedance: [z_airbox, z_throttle],
            mixture,
            notes,
        })
    }
}

/// A file an aircraft's `<engine>` or `<thruster>` names, with its place in the
/// aircraft file (for the error when it cannot be read).
#[derive(Debug, Clone)]
pub struct FileRef {
    /// The file.
    pub path: PathBuf,
    /// The aircraft file.
    pub file: String,
    /// The line of the element naming it.
    pub line: u32,
    /// The element (`engine file="eng_io320"`).
    pub element: String,
}

impl FileRef {
    fn refuse(&self, e: JsbsimError) -> JsbsimError {
        match e {
            JsbsimError::Read { path, reason } => JsbsimError::Invalid {
                file: self.file.clone(),
                line: self.line,
                element: self.element.clone(),
                message: format!("cannot read {path}: {reason}"),
            },
            other => other,
        }
    }
}

/// A piston engine with its propeller as the aircraft's `<propulsion>` holds it.
#[derive(Debug, Clone)]
pub struct Installation {
    /// The engine's number `i` (`propulsion/engine[i]`).
    pub index: usize,
    /// The `<piston_engine>` file.
    pub engine: FileRef,
    /// The `<propeller>` file.
    pub thruster: FileRef,
    /// The `<thruster>`'s `<sense>` sign: 1 clockwise seen from behind, -1 counter.
    pub sense: f64,
    /// The `<thruster>`'s `<p_factor>`, structural inches per radian (0 where absent).
    pub p_factor: f64,
    /// The air's velocity at the propeller in the thruster's axes, ft/s
    /// ([`Air::velocity`]).
    pub velocity: [Expr; 3],
}

/// Reads a piston engine and its propeller into what they add to the vehicle's graph:
/// the definitions of `propulsion/engine[i]/...` (`power-hp`, `map-pa`, `map-inhg`,
/// `engine-rpm`, `thrust-lbs`, `propeller-torque-ftlb`, `prop-induced-velocity_fps`,
/// `advance-ratio`, `blade-angle`, `thrust-coefficient`, `helical-tip-Mach`,
/// `fuel-flow-rate-pps` ... and the P-factor shift and angular momentum of
/// [`super::propeller`]), the states (the propeller's speed `propeller-rpm`, the
/// manifold pressure `map-pa` where it lags, a governed propeller's blade angle), the
/// thrust along the thruster's axis (N) and the engine's torque on the airframe about
/// it (N m). `resolve` gives `fcs/throttle-pos-norm[i]`, `fcs/mixture-pos-norm[i]`,
/// `fcs/advance-pos-norm[i]` (a governed propeller), `atmosphere/P-psf`,
/// `atmosphere/T-R`, `atmosphere/rho-slugs_ft3`, `atmosphere/a-fps` and
/// `propulsion/pt-lbs_sqft`; a property it cannot give is refused at the engine file.
pub fn read(at: &Installation, resolve: &mut Resolver) -> Result<EngineModel, JsbsimError> {
    let engine = PistonEngine::read(&at.engine.path).map_err(|e| at.engine.refuse(e))?;
    let propeller = Propeller::read(&at.thruster.path).map_err(|e| at.thruster.refuse(e))?;
    model(&engine, &propeller, at, resolve)
}

/// The graph of `engine` driving `propeller` ([`read`]).
pub fn model(
    engine: &PistonEngine,
    propeller: &Propeller,
    at: &Installation,
    resolve: &mut Resolver,
) -> Result<EngineModel, JsbsimError> {
    let i = at.index;
    let p = |name: &str| engine_property(i, name);
    let var = |name: &str| Expr::var(&p(name));
    let c = Expr::Const;
    let mut get = |name: &str| {
        resolve(name).map_err(|m| JsbsimError::Invalid {
            file: engine.file.clone(),
            line: engine.line,
            element: format!("piston_engine name=\"{}\"", engine.name),
            message: format!("reading '{name}': {m}"),
        })
    };
    let throttle = get(&format!("fcs/throttle-pos-norm[{i}]"))?;
    let mixture = get(&format!("fcs/mixture-pos-norm[{i}]"))?;
    let advance = match propeller.governor {
        Some(_) => Some(get(&format!("fcs/advance-pos-norm[{i}]"))?),
        None => None,
    };
    let pressure = get("atmosphere/P-psf")?;
    let temperature = get("atmosphere/T-R")?;
    let air = Air {
        velocity: at.velocity.clone(),
        density: get("atmosphere/rho-slugs_ft3")?,
        sound: get("atmosphere/a-fps")?,
    };
    let total = if engine.ram_air_factor != 0.0 {
        Some(get("propulsion/pt-lbs_sqft")?)
    } else {
        None
    };
    let mut defs: Vec<(String, Expr)> = Vec::new();
    let mut states: Vec<GraphState> = Vec::new();
    let gt = |a: Expr, b: Expr| a.binary(Binary::Gt, b);
    let rpm = || var("engine-rpm");
    defs.push((p("ambient-pressure-pa"), pressure * c(PSF_TO_PA)));
    let p_amb = || var("ambient-pressure-pa");
    defs.push((p("ambient-temperature-K"), temperature * c(1.0 / 1.8)));
    let p_ram = match total {
        Some(pt) => (pt * c(PSF_TO_PA) - p_amb()) * c(engine.ram_air_factor) + p_amb(),
        None => p_amb(),
    };
    defs.push((p("mean-piston-speed-fps"), rpm() * c(engine.stroke / 360.0)));
    let s = var("mean-piston-speed-fps");
    let ze = Expr::piecewise(
        vec![(
            gt(s.clone(), c(0.0)),
            c(engine.peak_piston_speed) / s.clone(),
        )],
        c(999_999.0),
    );
    let open = c(1.0) - throttle;
    let zt = open.clone() * open * c(engine.impedance[1]);
    defs.push((p("engine-impedance"), ze));
    let ze = var("engine-impedance");
    defs.push((
        p("map-target-pa"),
        p_ram * ze.clone() / (ze + c(engine.impedance[0]) + zt),
    ));
    if engine.map_lag > 0.0 {
        defs.push((
            p("map-pa-rate"),
            (var("map-target-pa") - var("map-pa")) * c(1.0 / engine.map_lag),
        ));
        states.push(GraphState {
            name: p("map-pa"),
            input: p("map-pa"),
            unit: "Pa".into(),
            initial: 101_325.0,
            derivative: p("map-pa-rate"),
            steady: Some(p("map-target-pa")),
        });
    } else {
        defs.push((p("map-pa"), var("map-target-pa")));
    }
    let map = || var("map-pa");
    defs.push((p("map-inhg"), map() * c(1.0 / INHG_TO_PA)));
    let cr = engine.compression_ratio;
    let ratio = Expr::piecewise(vec![(map().lt(c(1.0)), c(cr))], p_amb() / map()).min(c(cr));
    let gamma = 1.3;
    let ve = c((gamma - 1.0) / gamma) + (c(cr) - ratio) * c(1.0 / (gamma * (cr - 1.0)));
    defs.push((
        p("air-flow-kg_sec"),
        c(engine.displacement / 60.0 / 2.0 * engine.volumetric_efficiency) * rpm() * ve * map()
            / (c(R_AIR) * var("ambient-temperature-K")),
    ));
    defs.push((
        p("equivalence-ratio"),
        mixture * c(1.3 * 101_325.0) / p_amb(),
    ));
    defs.push((
        p("fuel-flow-rate-pps"),
        var("air-flow-kg_sec") * var("equivalence-ratio") * c(2.2046 / 14.7),
    ));
    let efficiency = Expr::table(
        &engine.mixture,
        vec![var("equivalence-ratio") * c(1.0 / 14.7)],
    );
    defs.push((
        p("indicated-power-hp"),
        var("fuel-flow-rate-pps") * c(3600.0 / engine.isfc) * efficiency
            - c(engine.static_friction),
    ));
    let pmep = (map() - p_amb()) * c(engine.volumetric_efficiency);
    let fmep = c(-engine.fmep[0] * FT_TO_M) * s - c(engine.fmep[1]);
    defs.push((
        p("power-hp"),
        var("indicated-power-hp")
            + (pmep + fmep) * rpm() * c(engine.displacement / (engine.cycles * 22_371.0)),
    ));
    let shaft = var("power-hp") * c(HP);
    let shaft = Expr::piecewise(vec![(gt(rpm(), c(0.1)), shaft.clone())], shaft.max(c(0.0)));
    let (prop_defs, prop_states) = propeller.model(
        i,
        &air,
        shaft,
        advance,
        if at.sense >= 0.0 { 1.0 } else { -1.0 },
        at.p_factor,
        2.0 * engine.rpm[0] / propeller.gear_ratio,
    );
    defs.extend(prop_defs);
    states.splice(0..0, prop_states);
    let mut notes = engine.notes.clone();
    notes.extend(propeller.notes.iter().cloned());
    notes.push(format!(
        "{}: the engine runs (as after propulsion/set-running), on both magnetos, and does not stop; its temperatures and oil pressure, gauges, are not modelled, nor the fuel it burns",
        engine.file
    ));
    Ok(EngineModel {
        definitions: defs,
        states,
        thrust: var("thrust-lbs") * c(LBF),
        torque: var("propeller-torque-ftlb") * c(FOOT_POUND),
        notes,
    })
}
