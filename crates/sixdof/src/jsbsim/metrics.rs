//! `<metrics>`: the reference geometry and the named locations.

use roxmltree::Node;

use super::units::{factor, Quantity};
use super::xml::{elements, is_documentation, JsbsimError, Source};

/// A point of JSBSim's structural frame, m: x aft, y right, z up, from the
/// manufacturer's origin (the file's inches converted).
pub type Structural = [f64; 3];

/// The reference geometry and locations of `<metrics>`, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Metrics {
    /// `wingarea`, m^2.
    pub wing_area: f64,
    /// `wingspan`, m.
    pub span: f64,
    /// `chord`, the mean aerodynamic chord, m.
    pub chord: f64,
    /// `wing_incidence`, rad (0 where not given).
    pub wing_incidence: f64,
    /// `htailarea`, `htailarm`, `vtailarea`, `vtailarm` (m^2, m), where given.
    pub tail: [Option<f64>; 4],
    /// The aerodynamic reference point `AERORP`, about which the moments of
    /// `<aerodynamics>` are given.
    pub aero_rp: Structural,
    /// The pilot's eye `EYEPOINT`, where given.
    pub eyepoint: Option<Structural>,
    /// The visual reference point `VRP`, where given.
    pub vrp: Option<Structural>,
}

/// A value with its `unit=` (default `default`), in SI.
pub(crate) fn value(
    src: &Source,
    node: Node,
    default: &str,
    quantity: Quantity,
) -> Result<f64, JsbsimError> {
    let f = factor(node.attribute("unit"), default, quantity).map_err(|e| src.error(node, &e))?;
    Ok(src.number(node)? * f)
}

/// A `<location>` (or any element with `x`, `y`, `z` children) in SI; a missing
/// coordinate is 0, as JSBSim takes it. Default unit inches.
pub(crate) fn location(src: &Source, node: Node) -> Result<Structural, JsbsimError> {
    let f =
        factor(node.attribute("unit"), "IN", Quantity::Length).map_err(|e| src.error(node, &e))?;
    let mut xyz = [0.0; 3];
    let mut seen = [false; 3];
    for c in elements(node) {
        let k = match c.tag_name().name() {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            _ if is_documentation(c) => continue,
            other => return Err(src.error(c, &format!("'{other}' is not a coordinate (x, y, z)"))),
        };
        if seen[k] {
            return Err(src.error(c, "the coordinate is given twice"));
        }
        seen[k] = true;
        xyz[k] = src.number(c)? * f;
    }
    Ok(xyz)
}

impl Metrics {
    /// Reads `<metrics>`.
    pub(crate) fn read(src: &Source, node: Node) -> Result<Self, JsbsimError> {
        let mut area = None;
        let mut span = None;
        let mut chord = None;
        let mut incidence = 0.0;
        let mut tail = [None; 4];
        let mut aero_rp = None;
        let mut eyepoint = None;
        let mut vrp = None;
        for c in elements(node) {
            let name = c.tag_name().name();
            match name {
                "wingarea" => area = Some(value(src, c, "FT2", Quantity::Area)?),
                "wingspan" => span = Some(value(src, c, "FT", Quantity::Length)?),
                "chord" => chord = Some(value(src, c, "FT", Quantity::Length)?),
                "wing_incidence" => incidence = value(src, c, "RAD", Quantity::Angle)?,
                "htailarea" => tail[0] = Some(value(src, c, "FT2", Quantity::Area)?),
                "htailarm" => tail[1] = Some(value(src, c, "FT", Quantity::Length)?),
                "vtailarea" => tail[2] = Some(value(src, c, "FT2", Quantity::Area)?),
                "vtailarm" => tail[3] = Some(value(src, c, "FT", Quantity::Length)?),
                "location" => {
                    let at = location(src, c)?;
                    match c.attribute("name") {
                        Some("AERORP") => aero_rp = Some(at),
                        Some("EYEPOINT") => eyepoint = Some(at),
                        Some("VRP") => vrp = Some(at),
                        _ => {
                            return Err(
                                src.error(c, "a metrics location is named AERORP, EYEPOINT or VRP")
                            )
                        }
                    }
                }
                _ if is_documentation(c) => {}
                other => {
                    return Err(src.error(c, &format!("'{other}' is not an element of <metrics>")))
                }
            }
        }
        let positive = |v: Option<f64>, what: &str| -> Result<f64, JsbsimError> {
            match v {
                Some(x) if x > 0.0 => Ok(x),
                Some(x) => Err(src.error(node, &format!("{what} must be positive, got {x}"))),
                None => Err(src.error(node, &format!("<{what}> is missing"))),
            }
        };
        Ok(Self {
            wing_area: positive(area, "wingarea")?,
            span: positive(span, "wingspan")?,
            chord: positive(chord, "chord")?,
            wing_incidence: incidence,
            tail,
            aero_rp: aero_rp.ok_or_else(|| {
                src.error(
                    node,
                    "<location name=\"AERORP\"> is missing: the moments are given about it",
                )
            })?,
            eyepoint,
            vrp,
        })
    }
}
