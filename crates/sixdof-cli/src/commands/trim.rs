//! `sixdof trim`: the steady flight condition and its controls.

use anyhow::Result;
use clap::Args;
use serde_json::json;

use crate::args::{AircraftArgs, ConditionArgs};
use crate::report;

#[derive(Args, Debug)]
pub struct TrimArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    #[command(flatten)]
    pub condition: ConditionArgs,
    /// Hold the throttle here (0..1) and solve the flight-path angle instead: the steady
    /// glide or climb at that throttle. An aircraft without propulsion always trims in
    /// its glide.
    #[arg(long)]
    pub throttle: Option<f64>,
    /// Print one JSON document (SI units, radians) instead of the table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: TrimArgs) -> Result<()> {
    let aircraft = args.aircraft.load()?;
    let spec = args.condition.spec(&aircraft)?;
    let point = match args.throttle {
        Some(throttle) => sixdof::trim::trim_at_throttle(&aircraft, &spec, throttle, None)?,
        None => sixdof::trim::trim(&aircraft, &spec)?,
    };
    if args.json {
        let mut doc = report::trim_json(&aircraft, &point);
        doc["gamma_solved"] = json!(point.fixed_throttle.is_some());
        doc["fixed_throttle"] = json!(point.fixed_throttle);
        crate::emit_json(&doc)
    } else {
        crate::emit(&report::trim_table(&aircraft, &point))
    }
}
