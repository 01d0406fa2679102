//! `<external_reactions>`: forces the aircraft's systems apply (a tow, a tail hook, a
//! parachute), as JSBSim's `FGExternalForce` applies them.
//!
//! Each `<force name="NAME" frame="BODY">` pushes with a magnitude (lbs) along its
//! `<direction>`, normalized to a unit vector, at its `<location>` (structural frame,
//! inches by default): the body force `F = magnitude d` and its moment about the CG
//! `r x F`, `r` the location in body axes from the CG ([`mass::to_body`]). The magnitude
//! is the force's `<function>` where it has one, else the property
//! `external_reactions/NAME/magnitude`: what a component sets it to, or the value a
//! `<property>` declares, or 0 (JSBSim's new property) where nothing sets it. A missing
//! `<direction>` is JSBSim's (0, 0, 0): no force. The `LOCAL` and `WIND` frames, whose
//! directions turn with the attitude or the airflow, are refused.

use roxmltree::Node;

use super::function::Compiler;
use super::mass;
use super::metrics::{location, Structural};
use super::units::LBF;
use super::xml::{declaration, elements, is_documentation, JsbsimError, Source};
use crate::graph::Expr;

/// The forces of `<external_reactions>` (module docs).
#[derive(Debug, Clone)]
pub struct External {
    /// Their loads: forces `X Y Z` (N, body axes) and moments about the CG `L M N`
    /// (N m).
    pub loads: [Expr; 6],
    /// What was read but changes no force, with `file:line`.
    pub notes: Vec<String>,
}

/// Reads `<external_reactions>` at `node`, the loads taken about `cg`; `resolve`
/// gives the properties the magnitudes read (the aircraft's one resolver).
pub(crate) fn read(
    src: &Source,
    node: Node,
    cg: Structural,
    resolve: &mut dyn FnMut(&str) -> Result<Expr, String>,
) -> Result<External, JsbsimError> {
    let mut notes = Vec::new();
    let mut declared: Vec<(String, f64)> = Vec::new();
    let mut loads: [Vec<Expr>; 6] = Default::default();
    for p in elements(node).filter(|c| c.tag_name().name() == "property") {
        declared.push(declaration(src, p)?);
    }
    for f in elements(node) {
        match f.tag_name().name() {
            "force" => {}
            "property" => continue,
            _ if is_documentation(f) => continue,
            other => {
                return Err(src.error(f, &format!("<{other}> of <external_reactions> is not read")))
            }
        }
        let name = f
            .attribute("name")
            .ok_or_else(|| src.error(f, "a <force> has a name"))?;
        match f.attribute("frame").map(str::trim) {
            None | Some("BODY") => {}
            Some(other) => {
                return Err(src.error(
                    f,
                    &format!(
                        "the force '{name}' in frame \"{other}\" is not read: only BODY, \
                         whose direction is fixed to the airframe"
                    ),
                ))
            }
        }
        let mut at = None;
        let mut direction = [0.0; 3];
        let mut function = None;
        for c in elements(f) {
            match c.tag_name().name() {
                "location" => at = Some(location(src, c)?),
                "direction" => direction = location(src, c)?,
                "function" => function = Some(c),
                _ if is_documentation(c) => {}
                other => {
                    return Err(src.error(c, &format!("'{other}' is not an element of <force>")))
                }
            }
        }
        let at = at.ok_or_else(|| src.error(f, "<location> is missing"))?;
        let norm = direction.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm == 0.0 {
            notes.push(format!(
                "{}: the force '{name}' has no direction: it pushes nowhere, as in JSBSim",
                src.place(f)
            ));
            continue;
        }
        let d = direction.map(|x| x / norm);
        let property = format!("external_reactions/{name}/magnitude");
        let magnitude = match function {
            Some(n) => Compiler::new(src, &mut *resolve).function(n)?,
            None => match resolve(&property) {
                Ok(e) => e,
                Err(_) => {
                    let value = declared
                        .iter()
                        .find(|(n, _)| *n == property)
                        .map_or(0.0, |(_, v)| *v);
                    notes.push(format!(
                        "{}: nothing sets {property}: the force '{name}' is held at {value} lbs",
                        src.place(f)
                    ));
                    Expr::Const(value)
                }
            },
        };
        // lbs to N.
        let force = magnitude * Expr::Const(LBF);
        let [x, y, z] = mass::to_body(at, cg);
        let moment = [
            y * d[2] - z * d[1],
            z * d[0] - x * d[2],
            x * d[1] - y * d[0],
        ];
        for k in 0..3 {
            loads[k].push(force.clone() * Expr::Const(d[k]));
            loads[3 + k].push(force.clone() * Expr::Const(moment[k]));
        }
    }
    let loads = loads.map(|terms| {
        if terms.is_empty() {
            Expr::Const(0.0)
        } else {
            Expr::Sum(terms)
        }
    });
    Ok(External { loads, notes })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::GraphBuilder;

    const FILE: &str = r#"<external_reactions>
  <property value="100">external_reactions/tow/magnitude</property>
  <force name="tow" frame="BODY">
    <location unit="M"> <x> 1 </x> <y> 0 </y> <z> 2 </z> </location>
    <direction> <x> 3 </x> <y> 0 </y> <z> 4 </z> </direction>
  </force>
  <force name="hook" frame="BODY">
    <location unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <direction> <x> -1 </x> <y> 0 </y> <z> 0 </z> </direction>
  </force>
</external_reactions>"#;

    fn loads(text: &str, resolve: &mut dyn FnMut(&str) -> Result<Expr, String>) -> [f64; 6] {
        let doc = super::super::xml::parse(text, "test.xml").unwrap();
        let src = Source {
            file: "test.xml",
            doc: &doc,
        };
        let x = read(&src, doc.root_element(), [0.0; 3], resolve).unwrap();
        let mut b = GraphBuilder::new();
        b.input("hook");
        for (k, e) in x.loads.into_iter().enumerate() {
            b.define(&format!("l{k}"), e);
        }
        let g = b.compile().unwrap();
        let mut w = g.workspace::<f64>();
        g.eval(&[250.0], &mut w);
        std::array::from_fn(|k| w.value(g.index(&format!("l{k}")).unwrap()))
    }

    #[test]
    fn a_force_pushes_along_its_unit_direction_at_its_location() {
        // The tow: 100 lbs (declared) along (3, 0, 4) / 5, so (60, 0, 80) lbs, at the
        // structural (1, 0, 2) m from a CG at the origin: body r = (-1, 0, -2) m, and
        // r x F = (y Fz - z Fy, z Fx - x Fz, x Fy - y Fx) = (0, -120 + 80, 0) lbs m.
        // The hook: 250 lbs (its property, set by a component) straight aft at the CG.
        let mut resolve = |name: &str| match name {
            "external_reactions/hook/magnitude" => Ok(Expr::var("hook")),
            _ => Err(format!("no {name}")),
        };
        let l = loads(FILE, &mut resolve);
        let lbf = LBF;
        let expected = [(60.0 - 250.0) * lbf, 0.0, 80.0 * lbf, 0.0, -40.0 * lbf, 0.0];
        for k in 0..6 {
            assert!(
                (l[k] - expected[k]).abs() < 1e-9,
                "{k}: {} vs {}",
                l[k],
                expected[k]
            );
        }
    }

    #[test]
    fn a_force_nothing_sets_is_zero_and_other_frames_are_refused() {
        let mut resolve = |name: &str| Err(format!("no {name}"));
        let l = loads(FILE, &mut resolve);
        assert!((l[0] - 60.0 * LBF).abs() < 1e-9, "{}", l[0]);
        let wind = FILE.replace(r#"name="hook" frame="BODY""#, r#"name="hook" frame="WIND""#);
        let doc = super::super::xml::parse(&wind, "test.xml").unwrap();
        let src = Source {
            file: "test.xml",
            doc: &doc,
        };
        let e = read(&src, doc.root_element(), [0.0; 3], &mut resolve).unwrap_err();
        assert!(e.to_string().contains("test.xml:7"), "{e}");
    }
}
