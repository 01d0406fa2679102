//! `sixdof aircraft list`, `sixdof aircraft show NAME` and `sixdof aircraft check FILE`.

use anyhow::Result;
use clap::Subcommand;
use serde_json::{json, Value};
use sixdof::aircraft::derivatives::{LateralCoefficients, LongitudinalCoefficients};
use sixdof::aircraft::graph::GraphOutputs;
use sixdof::aircraft::{builtin, Aerodynamics, ControlUnit, Propulsion};
use sixdof::daveml::DaveModel;
use sixdof::units::DEGREE;

use crate::args::atmosphere_names;

#[derive(Subcommand, Debug)]
pub enum AircraftCommand {
    /// The built-in aircraft, one a line.
    List {
        /// Print one JSON document: `{"aircraft": [{"name", "description"}, ...]}`.
        #[arg(long)]
        json: bool,
    },
    /// The parameters of an aircraft, with units.
    Show {
        /// A built-in name or an aircraft file.
        name: String,
        /// Print the aircraft file itself (built-in aircraft only), to start one of your own.
        #[arg(long, conflicts_with = "json")]
        file: bool,
        /// Print one JSON document of the parameters (SI units, radians).
        #[arg(long)]
        json: bool,
    },
    /// Evaluate a DAVE-ML file's own check data (every staticShot) and compare, output by
    /// output; exits non-zero if any value misses its tolerance.
    Check {
        /// A DAVE-ML file (`.dml`).
        file: std::path::PathBuf,
        /// Print one JSON document of the comparisons.
        #[arg(long)]
        json: bool,
    },
    /// Read every JSBSim aircraft under a JSBSim root directory (`ROOT/aircraft/NAME/NAME.xml`,
    /// as the PyPI package `jsbsim` installs them) and say whether each loads, trims (wings
    /// level at its reference condition) and linearizes, and why not.
    Survey {
        /// The JSBSim root directory (holding `aircraft/`, `engine/` and `systems/`).
        root: std::path::PathBuf,
        /// Print one JSON document: `{"root", "aircraft": [{"name", "loads", "trims",
        /// "linearizes", "note"}, ...]}`.
        #[arg(long)]
        json: bool,
    },
}

pub fn run(command: AircraftCommand) -> Result<()> {
    match command {
        AircraftCommand::List { json } => {
            let list: Vec<(&str, sixdof::Aircraft)> = builtin::names()
                .iter()
                .map(|name| (*name, builtin::get(name).expect("listed")))
                .collect();
            if json {
                return crate::emit_json(&json!({
                    "aircraft": list.iter().map(|(name, a)| json!({
                        "name": name,
                        "description": a.description,
                    })).collect::<Vec<_>>(),
                }));
            }
            let mut text = String::new();
            for (name, aircraft) in &list {
                text.push_str(&format!("{name:<10} {}\n", aircraft.description));
            }
            crate::emit(&text)
        }
        AircraftCommand::Show { name, file, json } => {
            if file {
                let text = builtin::text(&name).ok_or_else(|| {
                    anyhow::anyhow!("'{name}' is not a built-in aircraft with a file")
                })?;
                return crate::emit(text);
            }
            let aircraft = builtin::load(&name)?;
            if json {
                crate::emit_json(&show_json(&aircraft))
            } else {
                crate::emit(&show(&aircraft))
            }
        }
        AircraftCommand::Check { file, json } => check(&file, json),
        AircraftCommand::Survey { root, json } => super::survey::survey(&root, json),
    }
}

/// `aircraft check`: the file's static shots, compared.
fn check(file: &std::path::Path, json: bool) -> Result<()> {
    let model = DaveModel::read(file)?;
    let results = sixdof::daveml::check::check(&model)?;
    let missed = results.iter().filter(|r| !r.pass()).count();
    if json {
        crate::emit_json(&json!({
            "file": model.file,
            "model": model.header.name,
            "version": model.header.version,
            "shots": results,
            "missed": missed,
        }))?;
    } else {
        let mut text = if results.is_empty() {
            format!(
                "{}\nno check data: the model reads and compiles ({} variables), but gives no \
                 static shots to compare\n",
                model.provenance(),
                model.variables.len()
            )
        } else {
            format!(
                "{}\n{} static shots: {} pass, {} miss\n",
                model.provenance(),
                results.len(),
                results.len() - missed,
                missed
            )
        };
        for (i, shot) in results.iter().enumerate() {
            let verdict = if shot.pass() { "pass" } else { "MISS" };
            text += &format!("\nshot {} \"{}\": {verdict}\n", i + 1, shot.name);
            text += &format!(
                "  {:<34} {:>18} {:>18} {:>11} {:>9}\n",
                "output (units)", "expected", "sixdof", "difference", "tolerance"
            );
            for c in &shot.outputs {
                text += &comparison_row(c);
            }
            let off: Vec<_> = shot.internal.iter().filter(|c| !c.pass).collect();
            if !shot.internal.is_empty() {
                text += &format!(
                    "  {} intermediate values listed, {} outside tolerance\n",
                    shot.internal.len(),
                    off.len()
                );
                for c in off {
                    text += &comparison_row(c);
                }
            }
        }
        crate::emit(&text)?;
    }
    if missed > 0 {
        anyhow::bail!(
            "{}: {missed} of {} static shots miss their check data",
            model.file,
            results.len()
        );
    }
    Ok(())
}

fn comparison_row(c: &sixdof::daveml::check::Comparison) -> String {
    let units = if c.units.is_empty() { "nd" } else { &c.units };
    let mark = if c.pass { "" } else { "  <- miss" };
    format!(
        "  {:<34} {:>18} {:>18} {:>11.3e} {:>9.1e}{mark}\n",
        format!("{} ({units})", c.id),
        format!("{}", c.expected),
        format!("{:.12}", c.actual)
            .trim_end_matches('0')
            .trim_end_matches('.'),
        c.difference,
        c.tolerance,
    )
}

/// The parameters as one JSON document, SI units and radians.
fn show_json(a: &sixdof::Aircraft) -> Value {
    let m = &a.mass;
    let range = a.aerodynamics.data_range();
    let aerodynamics = match &a.aerodynamics {
        Aerodynamics::Graph(g) => json!({
            "kind": "function_graph",
            "description": g.describe(),
            "outputs": g.outputs().names(),
            "parameters": g
                .parameters()
                .map(|(name, value)| (name.to_string(), json!(value)))
                .collect::<serde_json::Map<String, Value>>(),
        }),
        Aerodynamics::Derivatives(d) => {
            // The further controls' derivatives join each coefficient under their names.
            let with_controls = |mut v: Value, terms: &[(usize, f64)]| {
                for &(slot, value) in terms {
                    if let Some(def) = a.controls.defs().iter().find(|d| d.slot() == slot) {
                        v[def.name.as_str()] = json!(value);
                    }
                }
                v
            };
            let longitudinal = |c: &LongitudinalCoefficients| {
                with_controls(
                    json!({ "zero": c.zero, "alpha": c.alpha, "alpha_dot": c.alpha_dot, "q": c.q, "elevator": c.elevator, "u": c.u }),
                    &c.controls,
                )
            };
            let lateral = |c: &LateralCoefficients| {
                with_controls(
                    json!({ "beta": c.beta, "p": c.p, "r": c.r, "aileron": c.aileron, "rudder": c.rudder }),
                    &c.controls,
                )
            };
            json!({
                "kind": "derivatives",
                "lateral_axes": d.lateral_axes.to_string(),
                "reference_speed": d.reference_speed,
                "lift": longitudinal(&d.lift),
                "drag": with_controls(json!({ "zero": d.drag.zero, "alpha": d.drag.alpha, "k": d.drag.k, "u": d.drag.u }), &d.drag.controls),
                "side": lateral(&d.side),
                "roll": lateral(&d.roll),
                "pitch": longitudinal(&d.pitch),
                "yaw": lateral(&d.yaw),
            })
        }
        _ => {
            let mut kind = json!({ "kind": a.aerodynamics.kind() });
            for p in a.parameters() {
                kind[p.name.as_str()] = json!(p.value);
            }
            kind
        }
    };
    let propulsion = match &a.propulsion {
        Propulsion::Thrust(t) => json!({
            "kind": "thrust",
            "max_thrust": t.max_thrust,
            "density_exponent": t.density_exponent,
            "speed_exponent": t.speed_exponent,
            "reference_speed": t.reference_speed,
            "position": t.position,
            "direction": t.direction,
        }),
        _ => json!({ "kind": a.propulsion.kind() }),
    };
    let limits: serde_json::Map<String, Value> = a
        .controls
        .defs()
        .iter()
        .map(|d| (d.name.clone(), json!(d.limits)))
        .collect();
    let controls: Vec<Value> = a
        .controls
        .defs()
        .iter()
        .map(|d| {
            json!({
                "name": d.name,
                "unit": d.unit.symbol(),
                "limits": d.limits,
                "role": d.role.map(|r| r.name()),
                "setting": d.role.is_none().then_some(d.setting),
            })
        })
        .collect();
    let parameters: serde_json::Map<String, Value> = a
        .parameters()
        .into_iter()
        .map(|p| (p.name, json!(p.value)))
        .collect();
    let internal_states: Vec<Value> = a
        .internal_state_defs()
        .map(|s| json!({ "name": s.name, "unit": s.unit, "initial": s.initial }))
        .collect();
    json!({
        "units": "SI",
        "name": a.name,
        "description": a.description,
        "source": a.source,
        "mass": {
            "mass": m.mass, "ixx": m.ixx, "iyy": m.iyy, "izz": m.izz, "ixz": m.ixz,
            "rotor_momentum": m.rotor_momentum,
        },
        "geometry": has_geometry(a).then(|| json!({
            "wing_area": a.geometry.wing_area, "span": a.geometry.span, "chord": a.geometry.chord,
        })),
        "reference": { "altitude": a.reference.altitude, "speed": a.reference.speed },
        "class": a.class,
        "atmosphere": atmosphere_names(a.environment.atmosphere).1,
        "data_range": { "alpha": range.alpha, "beta": range.beta, "mach": range.mach },
        "aerodynamics": aerodynamics,
        "propulsion": propulsion,
        "limits": limits,
        "controls": controls,
        "parameters": parameters,
        "internal_states": internal_states,
    })
}

/// Whether the aircraft has a reference geometry: every one with aerodynamics does; a
/// rigid body under gravity only where its file gives one.
fn has_geometry(a: &sixdof::Aircraft) -> bool {
    a.geometry != sixdof::aircraft::Geometry::default()
}

/// `[1.5, 0, -0.2]` for a vector in a table.
fn vector(v: &[f64; 3]) -> String {
    format!("[{}, {}, {}]", v[0], v[1], v[2])
}

fn show(a: &sixdof::Aircraft) -> String {
    let mut out = String::new();
    let mut line = |text: String| {
        out.push_str(&text);
        out.push('\n');
    };
    let m = &a.mass;
    line(format!("{}: {}", a.name, a.description));
    line(format!("source: {}", a.source));
    line(String::new());
    line(format!("mass            {:>12.4} kg", m.mass));
    line(format!("Ixx             {:>12.4e} kg m^2", m.ixx));
    line(format!("Iyy             {:>12.4e} kg m^2", m.iyy));
    line(format!("Izz             {:>12.4e} kg m^2", m.izz));
    line(format!("Ixz             {:>12.4e} kg m^2", m.ixz));
    if m.rotor_momentum != [0.0; 3] {
        line(format!(
            "rotor momentum  {} kg m^2/s (body axes)",
            vector(&m.rotor_momentum)
        ));
    }
    if has_geometry(a) {
        line(format!(
            "wing area S     {:>12.4} m^2",
            a.geometry.wing_area
        ));
        line(format!("span b          {:>12.4} m", a.geometry.span));
        line(format!("chord c         {:>12.4} m", a.geometry.chord));
    } else {
        line("geometry        none".to_string());
    }
    line(format!(
        "reference       {:.1} m, {:.2} m/s",
        a.reference.altitude, a.reference.speed
    ));
    if let Some(class) = &a.class {
        line(format!("class           {class} (MIL-F-8785C)"));
    }
    line(format!(
        "atmosphere      {}",
        atmosphere_names(a.environment.atmosphere).0
    ));
    line(String::new());
    for text in a.aerodynamics.describe(&a.controls) {
        line(text);
    }
    line(format!(
        "  atmosphere: {}",
        atmosphere_names(a.environment.atmosphere).0
    ));
    match (&a.propulsion, &a.aerodynamics) {
        (Propulsion::None, Aerodynamics::Graph(g)) if g.outputs() == GraphOutputs::BodyLoads => {
            line("propulsion: none apart from the forces of the model above".into())
        }
        _ => a.propulsion.describe().into_iter().for_each(&mut line),
    }
    line(if a.controls.defs().is_empty() {
        "controls: none".to_string()
    } else {
        "controls:".to_string()
    });
    for d in a.controls.defs() {
        let [lo, hi] = d.limits;
        let x_of = |x: f64| match d.unit {
            ControlUnit::Angle => format!("{:+.2} deg", x / DEGREE),
            ControlUnit::Fraction => format!("{x:.2}"),
            ControlUnit::Length => format!("{x:.1} m"),
            ControlUnit::Speed => format!("{x:.2} m/s"),
        };
        let range = match d.unit {
            ControlUnit::Angle => format!("{:+.2} to {:+.2} deg", lo / DEGREE, hi / DEGREE),
            ControlUnit::Fraction => format!("{lo:.2} to {hi:.2}"),
            ControlUnit::Length => format!("{lo:.1} to {hi:.1} m"),
            ControlUnit::Speed => format!("{lo:.2} to {hi:.2} m/s"),
        };
        line(match d.role {
            None => format!(
                "  {:<9} {range}, held at {} in trim",
                d.name,
                x_of(d.setting)
            ),
            Some(_) => format!("  {:<9} {range}", d.name),
        });
    }
    for p in a.parameters() {
        line(format!(
            "parameter {} = {}: {}; set with --set {}=VALUE",
            p.name, p.value, p.description, p.name
        ));
    }
    out
}
