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
        let place = placement(src, thruster)?;
        let r = mass::to_body(place.at, cg);
        let axes = thruster_axes(place.turn);
        let model = engine(
            src,
            e,
            &engine_file,
            &thruster_file,
            index,
            &place,
            r,
            resolve,
        )?;
        let [x, y, z] = r;
        // The roll turns the thruster about its own x axis: the thrust's line stays.
        let d = [axes[0][0], axes[1][0], axes[2][0]];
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
        if place.sense.is_some() {
            propeller_moments(&mut loads, index, &d, &model.thrust);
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

/// Where a thruster is and how it turns: `<location>` (required, as JSBSim requires
/// it), `<orient>`, and a propeller's `<sense>` (1 clockwise seen from behind, -1
/// counter; the sign is what counts) and `<p_factor>` (structural inches per radian,
/// at least 0 as JSBSim requires).
struct Placement {
    at: Structural,
    turn: [f64; 3],
    sense: Option<f64>,
    p_factor: Option<f64>,
}

/// A thruster's placement ([`Placement`]).
fn placement(src: &Source, thruster: Node) -> Result<Placement, JsbsimError> {
    let mut at = None;
    let mut turn = [0.0; 3];
    let (mut sense, mut p_factor) = (None, None);
    for c in elements(thruster) {
        match c.tag_name().name() {
            "location" => at = Some(location(src, c)?),
            "orient" => turn = orientation(src, c)?,
            "sense" => {
                let x = src.number(c)?;
                if x == 0.0 {
                    return Err(src.error(c, "a propeller's sense is 1 or -1, not 0"));
                }
                sense = Some(x.signum());
            }
            "p_factor" => {
                let x = src.number(c)?;
                if x < 0.0 {
                    return Err(src.error(c, "the P-factor must not be negative"));
                }
                p_factor = Some(x);
            }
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
    Ok(Placement {
        at,
        turn,
        sense,
        p_factor,
    })
}

/// The thruster's axes in body axes, as `FGForce` turns them by roll, pitch and yaw:
/// `m[i][k]` is body component `i` of the thruster's axis `k`.
fn thruster_axes([roll, pitch, yaw]: [f64; 3]) -> [[f64; 3]; 3] {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    [
        [cp * cy, sr * sp * cy - cr * sy, cr * sp * cy + sr * sy],
        [cp * sy, sr * sp * sy + cr * cy, cr * sp * sy - sr * cy],
        [-sp, sr * cp, cr * cp],
    ]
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

/// A propeller's moments beyond its thrust's and torque's ([`super::propeller`]): the
/// P-factor, which moves the thrust's point of action by the shift JSBSim adds to the
/// structural y and z of the thruster (inches; body `dr = (0, y, -z)`), `dr x F`; and
/// the gyroscopic moment of its angular momentum `h` along the thruster's axis `d`,
/// `pqr x (h d)`, as `FGPropeller` takes it (slug ft^2/s times rad/s: ft lbf).
fn propeller_moments(loads: &mut [Vec<Expr>; 6], index: usize, d: &[f64; 3], thrust: &Expr) {
    let c = Expr::Const;
    let property = |name: &str| Expr::var(&super::propeller::engine_property(index, name));
    let inch = 0.0254;
    let dy = property("p-factor-shift-y-in") * c(inch);
    let dz = -(property("p-factor-shift-z-in") * c(inch));
    let force = d.map(|dk| thrust.clone() * c(dk));
    // dr = (0, dy, dz): dr x F.
    loads[3].push(dy.clone() * force[2].clone() - dz.clone() * force[1].clone());
    loads[4].push(dz * force[0].clone());
    loads[5].push(-(dy * force[0].clone()));
    let h = property("angular-momentum-slugft2_sec") * c(super::propeller::FOOT_POUND);
    let [p, q, r] = ["p", "q", "r"].map(Expr::var);
    let hv = d.map(|dk| h.clone() * c(dk));
    loads[3].push(q.clone() * hv[2].clone() - r.clone() * hv[1].clone());
    loads[4].push(r * hv[0].clone() - p.clone() * hv[2].clone());
    loads[5].push(p * hv[1].clone() - q * hv[0].clone());
}

/// One engine with its thruster: the engine file's kind decides how it is read.
#[allow(clippy::too_many_arguments)]
fn engine(
    src: &Source,
    node: Node,
    engine_file: &Path,
    thruster_file: &Path,
    index: usize,
    place: &Placement,
    r_body: [f64; 3],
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
            if let Some(what) = [("sense", place.sense), ("p_factor", place.p_factor)]
                .iter()
                .find_map(|(what, x)| x.map(|_| what))
            {
                return Err(src.error(
                    node,
                    &format!("<{what}> is a propeller's; a turbine drives a direct thruster"),
                ));
            }
            direct(&tsrc, troot, kind)?;
            super::turbine::read(&esrc, eroot, index, resolve)
        }
        "piston_engine" => {
            let file_ref = |path: &Path, element: &str, at: Node| super::piston::FileRef {
                path: path.to_path_buf(),
                file: src.file.to_string(),
                line: src.line(at),
                element: element.to_string(),
            };
            let thruster_node = child(node, "thruster").expect("placed above");
            let installation = super::piston::Installation {
                index,
                engine: file_ref(engine_file, "engine", node),
                thruster: file_ref(thruster_file, "thruster", thruster_node),
                sense: place.sense.unwrap_or(1.0),
                p_factor: place.p_factor.unwrap_or(0.0),
                velocity: super::propeller::inflow(r_body, thruster_axes(place.turn)),
            };
            super::piston::read(&installation, resolve)
        }
        "turboprop_engine" | "rocket_engine" | "electric_engine" => Err(src.error(
            node,
            &format!("<{kind}> (in {engine_name}) is not read: turbine and piston engines are"),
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
