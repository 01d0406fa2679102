//! `<mass_balance>` and the fuel of `<propulsion>`'s `<tank>`s: the mass, the CG and
//! the inertia tensor about it, as JSBSim's `FGMassBalance` combines them.
//!
//! Body axes (x forward, y right, z down) from JSBSim's structural frame (x aft, y
//! right, z up): `r_body = (x_cg - x, y - y_cg, z_cg - z)`, a half turn about y.
//!
//! Inertia: the file's `ixx iyy izz` are the moments about the empty CG; its products
//! follow JSBSim's convention, set by `<mass_balance negated_crossproduct_inertia=...>`.
//! By default (`"true"`) `FGMassBalance` builds the body-axis inertia matrix
//! `J = [[ixx, -ixy, ixz], [-ixy, iyy, -iyz], [ixz, -iyz, izz]]`: the file's `ixz` is
//! *minus* the product `Ixz = integral of x z dm`, its `ixy` and `iyz` the products
//! themselves. With `"false"` the products are `J = [[ixx, ixy, -ixz], [ixy, iyy, iyz],
//! [-ixz, iyz, izz]]`: `ixz` is `Ixz`, `ixy` and `iyz` their negatives. (JSBSim's
//! property `inertia/ixz-slugs_ft2` is the matrix element `J13 = -Ixz`.) Every point
//! mass, the empty aircraft and every tank's fuel add `m (|r|^2 1 - r r^T)` about the
//! total CG, and their own inertia (a point mass's `<form>`, a tank's sphere of fuel).

use roxmltree::Node;

use super::metrics::{location, value, Structural};
use super::units::Quantity;
use super::xml::{child, elements, is_documentation, JsbsimError, Source};

/// A 3x3 matrix, rows first.
pub type Matrix = [[f64; 3]; 3];

/// A mass at a point, with its own inertia about that point (body axes, kg m^2).
#[derive(Debug, Clone, PartialEq)]
pub struct PointMass {
    /// The `name` attribute.
    pub name: String,
    /// kg.
    pub mass: f64,
    /// Where it is.
    pub location: Structural,
    /// Its inertia matrix about its own centre, body axes, kg m^2 (zero for a point).
    pub inertia: Matrix,
}

/// The fuel of a `<tank>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Tank {
    /// `contents`, kg (at most the capacity).
    pub contents: f64,
    /// `capacity`, kg.
    pub capacity: f64,
    /// The tank's `location`.
    pub location: Structural,
    /// `drain_location`: the fuel's centre moves from here (empty) to `location` (full).
    pub drain: Structural,
    /// `radius`, m: the fuel's own inertia is that of a sphere of this radius (0: none).
    pub radius: f64,
    /// `inertia_factor` on the sphere's inertia (1 where not given).
    pub inertia_factor: f64,
}

impl Tank {
    /// Where the fuel's centre is: `drain + (contents / capacity) (location - drain)`.
    pub fn centre(&self) -> Structural {
        let k = self.contents / self.capacity;
        std::array::from_fn(|i| self.drain[i] + k * (self.location[i] - self.drain[i]))
    }

    /// The fuel's own inertia, kg m^2: `0.4 f m r^2` on the diagonal (JSBSim's
    /// "shrinking snowball").
    pub fn own_inertia(&self) -> f64 {
        0.4 * self.inertia_factor * self.contents * self.radius * self.radius
    }
}

/// What `<mass_balance>` and the tanks hold, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct MassBalance {
    /// `emptywt`, kg.
    pub empty_mass: f64,
    /// The empty aircraft's CG, `<location name="CG">`.
    pub empty_cg: Structural,
    /// The empty aircraft's inertia matrix about its CG, body axes, kg m^2 (module docs).
    pub empty_inertia: Matrix,
    /// The `<pointmass>`es.
    pub point_masses: Vec<PointMass>,
    /// The fuel tanks.
    pub tanks: Vec<Tank>,
}

/// Mass, CG and inertia of the whole aircraft.
#[derive(Debug, Clone, PartialEq)]
pub struct Total {
    /// kg.
    pub mass: f64,
    /// The CG.
    pub cg: Structural,
    /// The inertia matrix about the CG, body axes, kg m^2: `J = integral of
    /// (|r|^2 1 - r r^T) dm`, so `J13 = -Ixz`.
    pub inertia: Matrix,
}

/// Body axes (x forward, y right, z down) of a structural point, relative to `cg`, m.
pub fn to_body(r: Structural, cg: Structural) -> [f64; 3] {
    [cg[0] - r[0], r[1] - cg[1], cg[2] - r[2]]
}

/// `m (|r|^2 1 - r r^T)`: the inertia of mass `m` at body-axis offset `r`.
fn parallel(m: f64, r: [f64; 3]) -> Matrix {
    let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    std::array::from_fn(|i| {
        std::array::from_fn(|j| m * (if i == j { r2 } else { 0.0 } - r[i] * r[j]))
    })
}

fn add(a: &mut Matrix, b: &Matrix) {
    for i in 0..3 {
        for j in 0..3 {
            a[i][j] += b[i][j];
        }
    }
}

/// Reads `ixx ... iyz` of `node` (default unit `SLUG*FT2`) into the body-axis matrix,
/// products by the convention `negated` (module docs).
fn inertia_matrix(src: &Source, node: Node, negated: bool) -> Result<(Matrix, bool), JsbsimError> {
    let mut i = [0.0; 6];
    let mut any = false;
    for (k, name) in ["ixx", "iyy", "izz", "ixy", "ixz", "iyz"]
        .iter()
        .enumerate()
    {
        if let Some(c) = child(node, name) {
            i[k] = value(src, c, "SLUG*FT2", Quantity::Inertia)?;
            any = true;
        }
    }
    let [ixx, iyy, izz, ixy, ixz, iyz] = i;
    let m = if negated {
        [[ixx, -ixy, ixz], [-ixy, iyy, -iyz], [ixz, -iyz, izz]]
    } else {
        [[ixx, ixy, -ixz], [ixy, iyy, iyz], [-ixz, iyz, izz]]
    };
    Ok((m, any))
}

impl MassBalance {
    /// Reads `<mass_balance>`; the tanks are added by [`MassBalance::read_tank`].
    pub(crate) fn read(src: &Source, node: Node) -> Result<Self, JsbsimError> {
        let negated = match node.attribute("negated_crossproduct_inertia") {
            None | Some("true") => true,
            Some("false") => false,
            Some(other) => {
                return Err(src.error(
                    node,
                    &format!(
                        "negated_crossproduct_inertia is \"true\" or \"false\", got \"{other}\""
                    ),
                ))
            }
        };
        let (empty_inertia, _) = inertia_matrix(src, node, negated)?;
        let mut empty_mass = None;
        let mut empty_cg = None;
        let mut point_masses = Vec::new();
        for c in elements(node) {
            match c.tag_name().name() {
                "ixx" | "iyy" | "izz" | "ixy" | "ixz" | "iyz" => {}
                "emptywt" => empty_mass = Some(value(src, c, "LBS", Quantity::Mass)?),
                "location" if c.attribute("name") == Some("CG") => {
                    empty_cg = Some(location(src, c)?)
                }
                "location" => return Err(src.error(c, "the mass_balance location is named CG")),
                "pointmass" => point_masses.push(point_mass(src, c, negated)?),
                _ if is_documentation(c) => {}
                other => {
                    return Err(src.error(
                        c,
                        &format!("'{other}' is not an element of <mass_balance> this reader knows"),
                    ))
                }
            }
        }
        let empty_mass = match empty_mass {
            Some(m) if m > 0.0 => m,
            Some(m) => {
                return Err(src.error(node, &format!("emptywt must be positive, got {m} kg")))
            }
            None => return Err(src.error(node, "<emptywt> is missing")),
        };
        Ok(Self {
            empty_mass,
            empty_cg: empty_cg
                .ok_or_else(|| src.error(node, "<location name=\"CG\"> is missing"))?,
            empty_inertia,
            point_masses,
            tanks: Vec::new(),
        })
    }

    /// Reads a `<tank>` of `<propulsion>`: what its fuel adds to the mass. The elements
    /// that do not change the mass (`type`, `temperature`, `priority`, `standpipe`,
    /// `density` of a tank given in mass units ...) are not needed and left alone;
    /// a solid-propellant `grain_config` is refused.
    pub(crate) fn read_tank(&mut self, src: &Source, node: Node) -> Result<(), JsbsimError> {
        if let Some(g) = child(node, "grain_config") {
            return Err(src.error(g, "solid propellant (grain_config) is not read"));
        }
        let mass_of = |name: &str| -> Result<Option<f64>, JsbsimError> {
            child(node, name)
                .map(|c| value(src, c, "LBS", Quantity::Mass))
                .transpose()
        };
        let location_of = |name: &str| child(node, name).map(|c| location(src, c)).transpose();
        let loc =
            location_of("location")?.ok_or_else(|| src.error(node, "<location> is missing"))?;
        let drain = location_of("drain_location")?.unwrap_or(loc);
        // As FGTank: a capacity of zero is 1e-5 lbs, and the contents are at most it.
        let capacity = mass_of("capacity")?
            .filter(|c| *c > 0.0)
            .unwrap_or(1e-5 * super::units::POUND_MASS);
        let contents = mass_of("contents")?.unwrap_or(0.0);
        if contents < 0.0 {
            return Err(src.error(
                node,
                &format!("contents must not be negative, got {contents} kg"),
            ));
        }
        let radius = child(node, "radius")
            .map(|c| value(src, c, "IN", Quantity::Length))
            .transpose()?
            .unwrap_or(0.0);
        let inertia_factor = child(node, "inertia_factor")
            .map(|c| src.number(c))
            .transpose()?
            .unwrap_or(1.0);
        self.tanks.push(Tank {
            contents: contents.min(capacity),
            capacity,
            location: loc,
            drain,
            radius,
            inertia_factor,
        });
        Ok(())
    }

    /// The whole aircraft: empty, point masses and fuel.
    pub fn total(&self) -> Total {
        let mut parts: Vec<(f64, Structural)> = vec![(self.empty_mass, self.empty_cg)];
        parts.extend(self.point_masses.iter().map(|p| (p.mass, p.location)));
        parts.extend(self.tanks.iter().map(|t| (t.contents, t.centre())));
        let mass: f64 = parts.iter().map(|(m, _)| m).sum();
        let cg = std::array::from_fn(|i| parts.iter().map(|(m, r)| m * r[i]).sum::<f64>() / mass);
        let mut inertia = self.empty_inertia;
        for (m, r) in &parts {
            add(&mut inertia, &parallel(*m, to_body(*r, cg)));
        }
        for p in &self.point_masses {
            add(&mut inertia, &p.inertia);
        }
        for t in &self.tanks {
            let own = t.own_inertia();
            for (k, row) in inertia.iter_mut().enumerate() {
                row[k] += own;
            }
        }
        Total { mass, cg, inertia }
    }
}

/// A `<pointmass>`: `weight`, `location`, and its own inertia from a `<form>` (tube,
/// cylinder, sphere, ball with `radius` and `length`, as `FGMassBalance`) or from
/// `ixx ... iyz` children.
fn point_mass(src: &Source, node: Node, negated: bool) -> Result<PointMass, JsbsimError> {
    let name = node.attribute("name").unwrap_or("").to_string();
    let mass = value(
        src,
        child(node, "weight").ok_or_else(|| src.error(node, "<weight> is missing"))?,
        "LBS",
        Quantity::Mass,
    )?;
    let loc = location(
        src,
        child(node, "location").ok_or_else(|| src.error(node, "<location> is missing"))?,
    )?;
    let (mut inertia, _) = inertia_matrix(src, node, negated)?;
    for c in elements(node) {
        match c.tag_name().name() {
            "weight" | "location" | "ixx" | "iyy" | "izz" | "ixy" | "ixz" | "iyz" => {}
            "form" => {
                let length_of = |n: &str| -> Result<f64, JsbsimError> {
                    child(c, n)
                        .map(|e| value(src, e, "FT", Quantity::Length))
                        .transpose()
                        .map(|v| v.unwrap_or(0.0))
                };
                let (r, l) = (length_of("radius")?, length_of("length")?);
                let (r2, l2) = (r * r, l * l);
                let [a, b] = match c.attribute("shape") {
                    Some("tube") => [mass * r2, mass * (6.0 * r2 + l2) / 12.0],
                    Some("cylinder") => [mass * r2 / 2.0, mass * (3.0 * r2 + l2) / 12.0],
                    Some("sphere") => [2.0 * mass * r2 / 3.0; 2],
                    Some("ball") => [2.0 * mass * r2 / 5.0; 2],
                    other => {
                        return Err(src.error(
                            c,
                            &format!(
                                "shape {other:?} is not a form JSBSim knows (tube, cylinder, sphere, ball)"
                            ),
                        ))
                    }
                };
                inertia = [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, b]];
            }
            _ if is_documentation(c) => {}
            other => {
                return Err(src.error(c, &format!("'{other}' is not an element of <pointmass>")))
            }
        }
    }
    Ok(PointMass {
        name,
        mass,
        location: loc,
        inertia,
    })
}
