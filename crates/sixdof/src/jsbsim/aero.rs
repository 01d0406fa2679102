//! `<aerodynamics>` compiled into one function graph whose outputs are the body-axis
//! forces `X Y Z` (N) and the moments about the CG `L M N` (N m), as JSBSim's
//! `FGAerodynamics` sums and turns them:
//!
//! ```text
//! wind axes (LIFT DRAG SIDE, or X Y Z frame="WIND"):  F = Tw2b [-D, S, -L]
//! body axes (X Y Z):                                   F = [X, Y, Z]
//! AXIAL SIDE NORMAL:                                   F = [-A, S, -N]
//! stability axes (X Y Z frame="STABILITY"):            F = Ts2b [-D, S, -L]
//! moments (ROLL PITCH YAW; frame BODY, STABILITY, WIND): M = [L, M, N], Ts2b M, Tw2b M
//! M_cg = M + d x F,  d = AERORP from the CG (body axes, less aero_ref_pt_shift_x * c in x)
//! ```
//!
//! with `Tw2b = [[ca cb, -ca sb, -sa], [sb, cb, 0], [sa cb, -sa sb, ca]]`, `Ts2b =
//! [[ca, 0, -sa], [0, 1, 0], [sa, 0, ca]]`; each axis the sum of its functions, those
//! with `apply_at_cg="true"` added to the force after the moment is taken. The
//! functions give pounds and pound-feet; the outputs are converted to SI once.
//! `aero/cl-squared` is `(lift / (qbar S))^2` of this evaluation where `qbar > 1 psf`
//! (JSBSim takes the previous frame's lift, equal in a steady state), else 0.

use roxmltree::Node;

use super::function::{Compiler, Span};
use super::units::LBF;
use super::xml::{elements, is_documentation, JsbsimError, Source};
use crate::graph::{Expr, GraphBuilder, Unary};
use crate::units::FOOT;

/// The axis systems of the forces and moments.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Frame {
    /// Body axes.
    Body,
    /// Wind axes (lift, drag, side force).
    Wind,
    /// Stability axes.
    Stability,
    /// Axial and normal force, body axes.
    AxialNormal,
}

/// The name a sum of an axis gets in the graph.
pub(crate) const AXES: [&str; 6] = ["DRAG", "SIDE", "LIFT", "ROLL", "PITCH", "YAW"];

/// What the aerodynamics are, for people and tests.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// The frame of the forces.
    pub forces: Frame,
    /// The frame of the moments.
    pub moments: Frame,
    /// The number of functions read.
    pub functions: usize,
    /// The breakpoint ranges of the tables, by independent variable.
    pub spans: Vec<Span>,
}

/// The frames of the axes, as `FGAerodynamics::DetermineAxisSystem` (a mixture is refused).
fn frames(src: &Source, aero: Node) -> Result<(Frame, Frame), JsbsimError> {
    let mut forces = None;
    let mut moments = None;
    for axis in elements(aero).filter(|n| n.tag_name().name() == "axis") {
        let name = axis.attribute("name").unwrap_or("");
        let frame = axis.attribute("frame").unwrap_or("");
        let framed = |body: Frame| -> Result<Frame, JsbsimError> {
            match frame {
                "" | "BODY" => Ok(body),
                "WIND" => Ok(Frame::Wind),
                "STABILITY" => Ok(Frame::Stability),
                other => Err(src.error(
                    axis,
                    &format!("frame \"{other}\" is not BODY, STABILITY or WIND"),
                )),
            }
        };
        let (slot, f) = match name {
            "X" | "Y" | "Z" => (&mut forces, Some(framed(Frame::Body)?)),
            "ROLL" | "PITCH" | "YAW" => (&mut moments, Some(framed(Frame::Body)?)),
            "LIFT" | "DRAG" => (&mut forces, Some(Frame::Wind)),
            "AXIAL" | "NORMAL" => (&mut forces, Some(Frame::AxialNormal)),
            "SIDE" => (&mut forces, None),
            other => {
                return Err(src.error(
                    axis,
                    &format!("'{other}' is not an axis (LIFT DRAG SIDE, X Y Z, AXIAL NORMAL, ROLL PITCH YAW)"),
                ))
            }
        };
        if let Some(f) = f {
            match *slot {
                Some(g) if g != f => {
                    return Err(src.error(axis, "the axes mix two axis systems"));
                }
                _ => *slot = Some(f),
            }
        }
    }
    Ok((
        forces.unwrap_or(Frame::Wind),
        moments.unwrap_or(Frame::Body),
    ))
}

/// The slot (0..6) of an axis name in [`AXES`] order.
fn slot(name: &str) -> usize {
    match name {
        "DRAG" | "X" | "AXIAL" => 0,
        "SIDE" | "Y" => 1,
        "LIFT" | "Z" | "NORMAL" => 2,
        "ROLL" => 3,
        "PITCH" => 4,
        _ => 5,
    }
}

/// The named functions of `<aerodynamics>` (outside and inside the axes), with their
/// nodes: the properties they define.
pub(crate) fn named_functions<'a, 'i>(aero: Node<'a, 'i>) -> Vec<(String, Node<'a, 'i>)> {
    let mut out = Vec::new();
    for c in elements(aero) {
        match c.tag_name().name() {
            "function" => out.extend(c.attribute("name").map(|n| (n.to_string(), c))),
            "axis" => {
                for f in elements(c).filter(|f| f.tag_name().name() == "function") {
                    out.extend(f.attribute("name").map(|n| (n.to_string(), f)));
                }
            }
            _ => {}
        }
    }
    out
}

/// Defines the aerodynamics in `builder`: every named function as a variable named
/// after its property, and the outputs `X Y Z L M N`. `rp_body` is AERORP from the CG
/// (body axes, m), `chord` and `wing_area` SI. Notes on what is read but changes no
/// force go to `notes`.
pub(crate) fn define(
    compiler: &mut Compiler,
    aero: Node,
    builder: &mut GraphBuilder,
    rp_body: [f64; 3],
    chord: f64,
    wing_area: f64,
    notes: &mut Vec<String>,
) -> Result<Summary, JsbsimError> {
    let src = compiler.src;
    let (forces, moments) = frames(src, aero)?;
    let mut sums: [Vec<Expr>; 6] = Default::default();
    let mut at_cg: [Vec<Expr>; 3] = Default::default();
    let mut shift = None;
    let mut count = 0;
    let mut unnamed = 0;
    let mut define_function = |f: Node,
                               compiler: &mut Compiler,
                               builder: &mut GraphBuilder|
     -> Result<Expr, JsbsimError> {
        let expr = compiler.function(f)?;
        count += 1;
        let name = match f.attribute("name") {
            Some(n) => n.to_string(),
            None => {
                unnamed += 1;
                format!("jsbsim:function {unnamed}")
            }
        };
        builder.define(&name, expr);
        Ok(Expr::var(&name))
    };
    for c in elements(aero) {
        match c.tag_name().name() {
            "function" => {
                if c.attribute("name").is_none() {
                    return Err(src.error(
                        c,
                        "a function outside an axis needs a name (the property it defines)",
                    ));
                }
                define_function(c, compiler, builder)?;
            }
            "axis" => {
                let k = slot(c.attribute("name").unwrap_or(""));
                for f in elements(c) {
                    match f.tag_name().name() {
                        "function" => {
                            let e = define_function(f, compiler, builder)?;
                            match f.attribute("apply_at_cg") {
                                Some("true") if k < 3 => at_cg[k].push(e),
                                Some("true") => {
                                    return Err(
                                        src.error(f, "apply_at_cg is for a force, not a moment")
                                    )
                                }
                                None | Some("false") => sums[k].push(e),
                                Some(other) => {
                                    return Err(src.error(
                                        f,
                                        &format!(
                                            "apply_at_cg is \"true\" or \"false\", got \"{other}\""
                                        ),
                                    ))
                                }
                            }
                        }
                        _ if is_documentation(f) => {}
                        other => {
                            return Err(
                                src.error(f, &format!("'{other}' is not an element of <axis>"))
                            )
                        }
                    }
                }
            }
            "aero_ref_pt_shift_x" => {
                let f = elements(c)
                    .find(|f| f.tag_name().name() == "function")
                    .ok_or_else(|| src.error(c, "aero_ref_pt_shift_x holds a function"))?;
                shift = Some(compiler.function(f)?);
            }
            "alphalimits" => notes.push(format!(
                "{}: <alphalimits> sets the stall warning, which changes no force",
                src.place(c)
            )),
            // Declared properties (`<property value="...">`) are the reader's.
            "hysteresis_limits" | "property" => {}
            _ if is_documentation(c) => {}
            other => {
                return Err(src.error(
                    c,
                    &format!("'{other}' is not an element of <aerodynamics> this reader knows"),
                ))
            }
        }
    }
    let axis = |k: usize| format!("jsbsim:{}", AXES[k]);
    for (k, terms) in sums.iter().enumerate() {
        builder.define(&axis(k), Expr::Sum(terms.clone()));
    }
    for (k, terms) in at_cg.iter().enumerate() {
        builder.define(
            &format!("jsbsim:at cg {}", AXES[k]),
            Expr::Sum(terms.clone()),
        );
    }
    let v = |n: &str| Expr::var(n);
    let (sa, ca) = (v("alpha").unary(Unary::Sin), v("alpha").unary(Unary::Cos));
    let (sb, cb) = (v("beta").unary(Unary::Sin), v("beta").unary(Unary::Cos));
    let tw2b = |x: Expr, y: Expr, z: Expr| -> [Expr; 3] {
        [
            ca.clone() * cb.clone() * x.clone()
                - ca.clone() * sb.clone() * y.clone()
                - sa.clone() * z.clone(),
            sb.clone() * x.clone() + cb.clone() * y.clone(),
            sa.clone() * cb.clone() * x - sa.clone() * sb.clone() * y + ca.clone() * z,
        ]
    };
    let ts2b = |x: Expr, y: Expr, z: Expr| -> [Expr; 3] {
        [
            ca.clone() * x.clone() - sa.clone() * z.clone(),
            y,
            sa.clone() * x + ca.clone() * z,
        ]
    };
    let body_force = |prefix: &str| -> [Expr; 3] {
        let [a, b, c] = [0, 1, 2].map(|k| v(&format!("{prefix}{}", AXES[k])));
        match forces {
            Frame::Body => [a, b, c],
            Frame::AxialNormal => [-a, b, -c],
            Frame::Wind => tw2b(-a, b, -c),
            Frame::Stability => ts2b(-a, b, -c),
        }
    };
    let [fx, fy, fz] = body_force("jsbsim:");
    // The at-CG sums, in the same frame.
    let [gx, gy, gz] = body_force("jsbsim:at cg ");
    for (n, e) in [("jsbsim:Fx", fx), ("jsbsim:Fy", fy), ("jsbsim:Fz", fz)] {
        builder.define(n, e);
    }
    let [mx, my, mz] = {
        let [l, m, n] = [3, 4, 5].map(|k| v(&axis(k)));
        match moments {
            Frame::Stability => ts2b(l, m, n),
            Frame::Wind => tw2b(l, m, n),
            _ => [l, m, n],
        }
    };
    // The arm, ft: AERORP from the CG, less the reference point's shift along x.
    let [dx, dy, dz] = rp_body.map(|x| Expr::Const(x / FOOT));
    let dx = match shift {
        Some(s) => dx - s * Expr::Const(chord / FOOT),
        None => dx,
    };
    let (f1, f2, f3) = (v("jsbsim:Fx"), v("jsbsim:Fy"), v("jsbsim:Fz"));
    let moment = [
        mx + (dy.clone() * f3.clone() - dz.clone() * f2.clone()),
        my + (dz * f1.clone() - dx.clone() * f3.clone()),
        mz + (dx * f2.clone() - dy * f1.clone()),
    ];
    let total = [f1 + gx, f2 + gy, f3 + gz];
    for (n, e) in ["X", "Y", "Z"].iter().zip(total.clone()) {
        builder.define(n, e * Expr::Const(LBF));
    }
    for (n, e) in ["L", "M", "N"].iter().zip(moment) {
        builder.define(n, e * Expr::Const(LBF * FOOT));
    }
    // Lift, lbs: -(Tb2w F)_z = sin(a) X - cos(a) Z of the total force; in wind axes
    // the LIFT sums themselves (the same number, and free of the drag that may read
    // aero/cl-squared).
    let [tx, _, tz] = total;
    let lift = match forces {
        Frame::Wind => v("jsbsim:LIFT") + v("jsbsim:at cg LIFT"),
        _ => sa.clone() * tx - ca.clone() * tz,
    };
    builder.define("jsbsim:lift", lift);
    let qbar_psf = v("qbar") * Expr::Const(1.0 / super::properties::PSF);
    let s_ft2 = wing_area / (FOOT * FOOT);
    let cl = v("jsbsim:lift") / (qbar_psf.clone() * Expr::Const(s_ft2));
    builder.define(
        "aero/cl-squared",
        Expr::piecewise(
            vec![(
                qbar_psf.binary(crate::graph::Binary::Gt, Expr::Const(1.0)),
                cl.clone() * cl,
            )],
            Expr::Const(0.0),
        ),
    );
    Ok(Summary {
        forces,
        moments,
        functions: count,
        spans: std::mem::take(&mut compiler.spans),
    })
}
