//! `<propulsion>`'s engines placed on the airframe: each `<engine file="NAME">` read from
//! its engine file, with its `<thruster file="NAME">`, and their loads summed into body
//! axes about the CG.
//!
//! Files are found as JSBSim's `FGPropulsion` (1.3.3) finds them: `NAME.xml` in the
//! aircraft folder's `Engines/`, `engines/`, `Engine/` or `engine/`, in that order, then
//! in the engine folder (JSBSim's engine path: `../../engine` from the aircraft file
//! unless given); not in the aircraft folder itself.
//!
//! A thruster acts at its `<location>` (structural frame, inches by default) along its
//! x axis, turned by `<orient>` (roll, pitch, yaw, radians by default) as `FGForce`
//! turns it: the body-axis direction of a thrust `T` is `T (cos(pitch) cos(yaw),
//! cos(pitch) sin(yaw), -sin(pitch))` (a yaw, then a pitch, then a roll, which leaves
//! the x axis where it is), and its moment about the CG `r x F`, `r` the location in
//! body axes from the CG ([`mass::to_body`]). The engine's own `<location>` and
//! `<orient>` place nothing JSBSim computes (noted). The `direct` thruster passes the
//! engine's thrust unchanged (JSBSim's reverser angle 0).

use std::path::{Path, PathBuf};

use roxmltree::Node;

use super::engine::EngineModel;
use super::function::Resolver;
use super::mass;
use super::metrics::{location, Structural};
use super::units::{factor, Quantity};
use super::xml::{self, child, elements, is_documentation, JsbsimError, Source};
use crate::graph::Expr;

/// The engines of `<propulsion>` and their loads (module docs).
#[derive(Debug, Clone)]
pub struct Propulsion {
    /// Each engine with its thruster, in file order (JSBSim's engine numbers).
    pub engines: Vec<EngineModel>,
    /// The engines' loads: forces `X Y Z` (N, body axes) and moments about the CG
    /// `L M N` (N m), expressions of the engines' definitions.
    pub loads: [Expr; 6],
    /// What was read but cannot change the flight, with `file:line`.
    pub notes: Vec<String>,
}

/// JSBSim's engine folder for an aircraft file: `../../engine` from it.
pub fn default_engine_dir(aircraft_file: &Path) -> PathBuf {
    aircraft_file
        .parent()
        .unwrap_or(Path::new("."))
        .join("../../engine")
}

/// Reads the `<propulsion>` of the aircraft file at `path`: its engines, with their
/// files found from `engine_dir` (module docs) and the loads taken about `cg`.
pub fn read_file(
    path: &Path,
    engine_dir: &Path,
    cg: Structural,
    resolve: &mut dyn FnMut(&str) -> Result<Expr, String>,
) -> Result<Propulsion, JsbsimError> {
    let file = path.display().to_string();
    let text = crate::io::read_capped(path).map_err(|e| JsbsimError::Read {
        path: file.clone(),
        reason: e.to_string(),
    })?;
    let doc = xml::parse(&text, &file)?;
    let src = Source {
        file: &file,
        doc: &doc,
    };
    let root = doc.root_element();
    let node =
        child(root, "propulsion").ok_or_else(|| src.error(root, "<propulsion> is missing"))?;
    read(&src, node, engine_dir, cg, resolve)
}

/// Reads `<propulsion>`'s engines (its tanks are the mass balance's); `src` is the
/// aircraft file (module docs).
pub(crate) fn read(
    src: &Source,
    node: Node,
    engine_dir: &Path,
    cg: Structural,
    resolve: &mut Resolver<'_>,
) -> Result<Propulsion, JsbsimError> {
    let aircraft_dir = Path::new(src.file).parent().unwrap_or(Path::new("."));
    let dirs = [
        aircraft_dir.join("Engines"),
        aircraft_dir.join("engines"),
        aircraft_dir.join("Engine"),
        aircraft_dir.join("engine"),
        engine_dir.to_path_buf(),
    ];
    let mut engines = Vec::new();
    let mut notes = Vec::new();
    let zero = || Expr::Const(0.0);
    let mut loads: [Vec<Expr>; 6] = Default::default();
    for e in elements(node) {
        match e.tag_name().name() {
            "engine" => {}
            "tank" => continue,
            _ if is_documentation(e) => continue,
            other => return Err(src.error(e, &format!("<{other}> of <propulsion> is not read"))),
        }
        let index = engines.len();
        let mut thruster = None;
        for c in elements(e) {
            match c.tag_name().name() {
                "thruster" => {
                    if thruster.replace(c).is_some() {
                        return Err(src.error(c, "an engine has one thruster"));
                    }
                }
                "feed" => notes.push(format!(
                    "{}: <feed> (the tank engine {index} draws from) not read: the fuel is held fixed",
                    src.place(c)
                )),
                "location" | "orient" => {
                    if c.tag_name().name() == "location" {
                        location(src, c)?;
                    } else {
                        orientation(src, c)?;
                    }
                    notes.push(format!(
                        "{}: the engine's <{}> places nothing JSBSim computes: its thruster's does",
                        src.place(c),
                        c.tag_name().name()
                    ));
                }
                _ if is_documentation(c) => {}
                other => {
                    return Err(src.error(c, &format!("'{other}' is not an element of <engine>")))
                }
            }
        }
        let thruster = thruster.ok_or_else(|| src.error(e, "<thruster> is missing"))?;
        let engine_file = find(src, e, &dirs)?;
        let thruster_file = find(src, thruster, &dirs)?;
        let (at, turn) = placement(src, thruster)?;
        let model = engine(src, e, &engine_file, &thruster_file, index, resolve)?;
        let [x, y, z] = mass::to_body(at, cg);
        // The roll turns the thruster about its own x axis: the thrust's line stays.
        let [_, pitch, yaw] = turn;
        let d = [
            pitch.cos() * yaw.cos(),
            pitch.cos() * yaw.sin(),
            -pitch.sin(),
        ];
        let f = |k: usize| model.thrust.clone() * Expr::Const(d[k]);
        // r x F, and the thruster's torque about its own axis.
        let moment = [
            y * d[2] - z * d[1],
            z * d[0] - x * d[2],
            x * d[1] - y * d[0],
        ];
        for k in 0..3 {
            loads[k].push(f(k));
            loads[3 + k].push(
                model.thrust.clone() * Expr::Const(moment[k])
                    + model.torque.clone() * Expr::Const(d[k]),
            );
        }
        notes.extend(model.notes.iter().cloned());
        engines.push(model);
    }
    let loads = loads.map(|terms| {
        if terms.is_empty() {
            zero()
        } else {
            Expr::Sum(terms)
        }
    });
    Ok(Propulsion {
        engines,
        loads,
        notes,
    })
}

/// `<orient>`'s roll, pitch and yaw, rad (radians by default; a missing angle is 0).
fn orientation(src: &Source, node: Node) -> Result<[f64; 3], JsbsimError> {
    let f =
        factor(node.attribute("unit"), "RAD", Quantity::Angle).map_err(|m| src.error(node, &m))?;
    let mut out = [0.0; 3];
    for c in elements(node) {
        let k = match c.tag_name().name() {
            "roll" => 0,
            "pitch" => 1,
            "yaw" => 2,
            _ if is_documentation(c) => continue,
            other => {
                return Err(src.error(c, &format!("'{other}' is not an angle (roll, pitch, yaw)")))
            }
        };
        out[k] = src.number(c)? * f;
    }
    Ok(out)
}

/// A thruster's `<location>` (required, as JSBSim requires it) and `<orient>`.
fn placement(src: &Source, thruster: Node) -> Result<(Structural, [f64; 3]), JsbsimError> {
    let mut at = None;
    let mut turn = [0.0; 3];
    for c in elements(thruster) {
        match c.tag_name().name() {
            "location" => at = Some(location(src, c)?),
            "orient" => turn = orientation(src, c)?,
            _ if is_documentation(c) => {}
            other => {
                return Err(src.error(
                    c,
                    &format!("'{other}' is not an element of <thruster> that is read"),
                ))
            }
        }
    }
    let at = at.ok_or_else(|| src.error(thruster, "<location> of the thruster is missing"))?;
    Ok((at, turn))
}

/// The file the element's `file=` names, in the folders JSBSim looks in.
fn find(src: &Source, node: Node, dirs: &[PathBuf]) -> Result<PathBuf, JsbsimError> {
    let name = node
        .attribute("file")
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .ok_or_else(|| src.error(node, "the file= attribute is missing"))?;
    let file = if name.ends_with(".xml") {
        name.to_string()
    } else {
        format!("{name}.xml")
    };
    dirs.iter()
        .map(|d| d.join(&file))
        .find(|p| p.is_file())
        .ok_or_else(|| {
            let looked: Vec<String> = dirs.iter().map(|d| d.display().to_string()).collect();
            src.error(
                node,
                &format!("file '{file}' not found (looked in {})", looked.join(", ")),
            )
        })
}

/// One engine with its thruster: the engine file's kind decides how it is read.
fn engine(
    src: &Source,
    node: Node,
    engine_file: &Path,
    thruster_file: &Path,
    index: usize,
    resolve: &mut Resolver<'_>,
) -> Result<EngineModel, JsbsimError> {
    let read = |path: &Path| {
        crate::io::read_capped(path).map_err(|e| JsbsimError::Read {
            path: path.display().to_string(),
            reason: e.to_string(),
        })
    };
    let engine_name = engine_file.display().to_string();
    let thruster_name = thruster_file.display().to_string();
    let (engine_text, thruster_text) = (read(engine_file)?, read(thruster_file)?);
    let engine_doc = xml::parse(&engine_text, &engine_name)?;
    let thruster_doc = xml::parse(&thruster_text, &thruster_name)?;
    let esrc = Source {
        file: &engine_name,
        doc: &engine_doc,
    };
    let tsrc = Source {
        file: &thruster_name,
        doc: &thruster_doc,
    };
    let (eroot, troot) = (engine_doc.root_element(), thruster_doc.root_element());
    let kind = eroot.tag_name().name();
    match kind {
        "turbine_engine" => {
            direct(&tsrc, troot, kind)?;
            super::turbine::read(&esrc, eroot, index, resolve)
        }
        "piston_engine" | "turboprop_engine" | "rocket_engine" | "electric_engine" => Err(src
            .error(
                node,
                &format!("<{kind}> (in {engine_name}) is not read: only turbine engines are"),
            )),
        other => Err(esrc.error(eroot, &format!("<{other}> is not a JSBSim engine"))),
    }
}

/// A `direct` thruster, the one a turbine drives; it holds nothing but documentation.
fn direct(src: &Source, root: Node, engine: &str) -> Result<(), JsbsimError> {
    let kind = root.tag_name().name();
    if kind != "direct" {
        return Err(src.error(
            root,
            &format!("a <{engine}> drives a direct thruster, not a <{kind}>"),
        ));
    }
    match elements(root).find(|c| !is_documentation(*c)) {
        Some(c) => Err(src.error(
            c,
            &format!(
                "'{}' is not an element of a direct thruster",
                c.tag_name().name()
            ),
        )),
        None => Ok(()),
    }
}
