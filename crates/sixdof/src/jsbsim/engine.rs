//! What one engine with its thruster adds to a JSBSim vehicle's function graph: the
//! properties it defines, its internal states, and its thrust and torque along the
//! thruster's axis. `<propulsion>` places each engine on the airframe (location and
//! orientation) and sums their loads about the CG.

use crate::aircraft::graph::GraphState;
use crate::graph::Expr;

/// One engine with its thruster, compiled (module docs).
#[derive(Debug, Clone)]
pub struct EngineModel {
    /// Properties it defines (`propulsion/engine[0]/n2`, `propulsion/engine[0]/thrust-lbs`
    /// ...), each an expression in the property's own unit.
    pub definitions: Vec<(String, Expr)>,
    /// Its internal states (spool speeds, the propeller's speed), whose inputs and
    /// derivatives are among `definitions` or the graph inputs.
    pub states: Vec<GraphState>,
    /// Thrust along the thruster's x axis (forward when the thruster points forward), N.
    pub thrust: Expr,
    /// Torque on the airframe about the thruster's x axis, N m (a propeller's reaction).
    pub torque: Expr,
    /// What was read but cannot change the flight (a starter, the fuel flow), in words
    /// with `file:line`.
    pub notes: Vec<String>,
}
