//! A file's own check data: every `staticShot` evaluated and compared with what the file
//! says the model must give, output by output (and the intermediate values the file
//! lists, as a diagnosis), in the file's units.
//!
//! A signal passes when `|sixdof - expected| <= tol`. Where the file gives no `tol` for a
//! signal, the tolerance is `1e-6 max(1, |expected|)`.

use super::{DaveError, DaveModel};
use crate::graph::{Expr, Graph, GraphBuilder};

/// One compared signal.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Comparison {
    /// The variable's `name`.
    pub name: String,
    /// Its `varID`.
    pub id: String,
    /// Its `units`, as the file writes them.
    pub units: String,
    /// The file's value.
    pub expected: f64,
    /// sixdof's value.
    pub actual: f64,
    /// `actual - expected`.
    pub difference: f64,
    /// The tolerance applied.
    pub tolerance: f64,
    /// Whether `|difference| <= tolerance`.
    pub pass: bool,
}

/// One static shot, compared.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ShotResult {
    /// The shot's `name`.
    pub name: String,
    /// The outputs the shot checks.
    pub outputs: Vec<Comparison>,
    /// The intermediate values the shot lists.
    pub internal: Vec<Comparison>,
}

impl ShotResult {
    /// Whether every output and intermediate value is within its tolerance.
    pub fn pass(&self) -> bool {
        self.outputs.iter().chain(&self.internal).all(|c| c.pass)
    }
}

/// The model alone as a graph: one input `input.ID` per input variable, every variable
/// under its `varID`.
pub fn standalone_graph(model: &DaveModel) -> Result<Graph, DaveError> {
    let mut builder = GraphBuilder::new();
    for v in model.variables.iter().filter(|v| v.is_input) {
        builder.input(&format!("input.{}", v.id));
    }
    model.define(&mut builder, "", &mut |v| {
        Some(Expr::var(&format!("input.{}", v.id)))
    })?;
    builder.compile().map_err(|e| {
        model
            .graph_error("", &e)
            .unwrap_or_else(|| DaveError::Invalid {
                file: model.file.clone(),
                line: 1,
                element: "DAVEfunc".into(),
                message: e.to_string(),
            })
    })
}

/// Evaluates every static shot of the model; inputs a shot does not list take their
/// initial value (or 0).
pub fn check(model: &DaveModel) -> Result<Vec<ShotResult>, DaveError> {
    let graph = standalone_graph(model)?;
    let inputs: Vec<usize> = (0..model.variables.len())
        .filter(|&i| model.variables[i].is_input)
        .collect();
    let slots: Vec<usize> = model
        .variables
        .iter()
        .map(|v| graph.index(&v.id).expect("every variable is defined"))
        .collect();
    let mut work = graph.workspace::<f64>();
    let results = model
        .shots
        .iter()
        .map(|shot| {
            let values: Vec<f64> = inputs
                .iter()
                .map(|&i| {
                    shot.inputs
                        .iter()
                        .find(|(v, _)| *v == i)
                        .map_or(model.variables[i].initial.unwrap_or(0.0), |(_, x)| *x)
                })
                .collect();
            graph.eval(&values, &mut work);
            let compare = |e: &super::Expected| {
                let v = &model.variables[e.variable];
                let actual = work.value(slots[e.variable]);
                let tolerance = e.tolerance.unwrap_or(1e-6 * e.value.abs().max(1.0));
                let difference = actual - e.value;
                Comparison {
                    name: v.name.clone(),
                    id: v.id.clone(),
                    units: v.units.clone(),
                    expected: e.value,
                    actual,
                    difference,
                    tolerance,
                    pass: difference.abs() <= tolerance,
                }
            };
            ShotResult {
                name: shot.name.clone(),
                outputs: shot.outputs.iter().map(compare).collect(),
                internal: shot.internal.iter().map(compare).collect(),
            }
        })
        .collect();
    Ok(results)
}
