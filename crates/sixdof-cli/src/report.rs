//! Formatting of library results: JSON documents (SI, radians) and tables for people.

use serde_json::{json, Map, Value};
use sixdof::aircraft::ControlUnit;
use sixdof::state::{CONTROL_NAMES, STATE_NAMES};
use sixdof::trim::{Condition, PullUpBy, TrimPoint, TurnBy};
use sixdof::Aircraft;

/// A library result as JSON: the shape its `Serialize` gives (SI, radians).
pub fn to_json<T: serde::Serialize>(x: &T) -> Value {
    // As `json!` does: the results have string keys and no failing `Serialize`.
    serde_json::to_value(x).expect("a library result serialises to JSON")
}

/// The trim document of `sixdof trim --json` (also nested in later commands' output).
pub fn trim_json(aircraft: &Aircraft, point: &TrimPoint) -> Value {
    let x = point.state.to_array();
    let mut state = Map::new();
    for (name, value) in STATE_NAMES.iter().zip(x) {
        state.insert(name.to_string(), json!(value));
    }
    for (i, (name, _unit)) in aircraft.internal_states().iter().enumerate() {
        state.insert(name.to_string(), json!(point.state.internal[i]));
    }
    let mut controls = Map::new();
    for (name, value) in CONTROL_NAMES.iter().zip(point.controls.to_array()) {
        controls.insert(name.to_string(), json!(value));
    }
    for d in aircraft.controls.defs().iter().filter(|d| d.role.is_none()) {
        controls.insert(d.name.clone(), json!(point.controls.slot(d.slot())));
    }
    let o = &point.outputs;
    json!({
        "units": "SI",
        "aircraft": aircraft.name,
        "condition": to_json(&point.spec),
        "state": state,
        "alpha": o.alpha,
        "beta": o.beta,
        "airspeed": o.airspeed,
        "mach": o.mach,
        "dynamic_pressure": o.dynamic_pressure,
        "flight_path_angle": point.flight_path_angle,
        "bank_angle": point.flight_path_bank,
        "turn_rate": point.turn_rate,
        "load_factor": o.load_factor,
        "lateral_load_factor": o.lateral_load_factor,
        "controls": controls,
        "residual": point.residual,
        "iterations": point.iterations,
        "instantaneous": point.spec.condition.is_instantaneous(),
        "notes": point.notes,
    })
}

/// A one-line description of a trim condition, for headings.
pub fn condition_text(point: &TrimPoint) -> String {
    let spec = &point.spec;
    let deg = f64::to_degrees;
    let what = match spec.condition {
        Condition::WingsLevel { gamma: 0.0 } => "level flight".to_string(),
        Condition::WingsLevel { gamma } => format!("wings level, gamma {:+.2} deg", deg(gamma)),
        Condition::Turn { by, gamma, .. } => {
            let by = match by {
                TurnBy::Rate(w) => format!("at {:.2} deg/s", deg(w)),
                TurnBy::Bank(phi) => format!("at {:.1} deg bank", deg(phi)),
                TurnBy::LoadFactor(n) => format!("at load factor {n}"),
            };
            format!("steady turn {by}, gamma {:+.2} deg", deg(gamma))
        }
        Condition::PullUp { by, gamma } => match by {
            PullUpBy::Rate(q) => format!(
                "pull-up at {:.2} deg/s, gamma {:+.2} deg",
                deg(q),
                deg(gamma)
            ),
            PullUpBy::LoadFactor(n) => {
                format!("pull-up at load factor {n}, gamma {:+.2} deg", deg(gamma))
            }
        },
        Condition::Roll { rate, .. } => format!("steady roll at {:.1} deg/s", deg(rate)),
    };
    format!(
        "{what} at {:.0} m, {:.2} m/s (Mach {:.3})",
        spec.altitude, point.outputs.airspeed, point.outputs.mach
    )
}

/// `1 point`, `2 points`: a count and its noun, plural unless it is one.
pub fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// The text with its indefinite article: `an untrimmed start`, `a trimmed level flight`.
pub fn with_article(text: &str) -> String {
    let vowel = text
        .chars()
        .next()
        .is_some_and(|c| "aeiouAEIOU".contains(c));
    format!("{} {text}", if vowel { "an" } else { "a" })
}

/// A value for a table: rounding noise of the trim (below 1e-9 in SI) shown as 0, so
/// that a table reads the same on every machine and never shows `-0.0000`.
pub fn tidy(x: f64) -> f64 {
    if x.abs() < 1e-9 {
        0.0
    } else {
        x
    }
}

/// The human-readable trim table.
pub fn trim_table(aircraft: &Aircraft, point: &TrimPoint) -> String {
    let deg = |x: f64| tidy(x).to_degrees();
    let tidy_state = point.state.to_array().map(tidy);
    let x = &sixdof::State::from_array(&tidy_state);
    let o = &point.outputs;
    let c = &sixdof::Controls::from_array(&point.controls.to_array().map(tidy));
    let mut s = String::new();
    let mut line = |text: String| {
        s.push_str(&text);
        s.push('\n');
    };
    line(format!(
        "trim of {}: {}",
        aircraft.name,
        condition_text(point)
    ));
    line(String::new());
    line(format!(
        "  airspeed        {:>11.4} m/s     Mach      {:>9.4}",
        o.airspeed, o.mach
    ));
    line(format!(
        "  alpha           {:>11.4} deg     beta      {:>9.4} deg",
        deg(o.alpha),
        deg(o.beta)
    ));
    line(format!(
        "  flight path     {:>11.4} deg     bank (mu) {:>9.4} deg",
        deg(point.flight_path_angle),
        deg(point.flight_path_bank)
    ));
    line(format!(
        "  load factor     {:>11.4}         turn rate {:>9.4} deg/s",
        o.load_factor,
        deg(point.turn_rate)
    ));
    line(format!("  dynamic pressure{:>11.2} Pa", o.dynamic_pressure));
    line(String::new());
    line("  state".into());
    line(format!(
        "    u {:>11.4} m/s    v {:>11.4} m/s    w {:>11.4} m/s",
        x.u, x.v, x.w
    ));
    line(format!(
        "    p {:>11.4} deg/s  q {:>11.4} deg/s  r {:>11.4} deg/s",
        deg(x.p),
        deg(x.q),
        deg(x.r)
    ));
    line(format!(
        "  phi {:>11.4} deg  theta {:>9.4} deg  psi {:>9.4} deg",
        deg(x.phi),
        deg(x.theta),
        deg(x.psi)
    ));
    line(format!("    altitude {:.1} m", x.altitude));
    for (i, (name, unit)) in aircraft.internal_states().iter().enumerate() {
        line(format!("    {name} {:.4} {unit}", x.internal[i]));
    }
    line(String::new());
    line("  controls".into());
    // A surface in degrees; a pilot's command (a fraction of travel) as it is.
    let surface = |name: &str, x: f64| match aircraft.controls.get(name).map(|d| d.unit) {
        Ok(ControlUnit::Fraction) => format!("{x:>9.4}    "),
        _ => format!("{:>9.4} deg", deg(x)),
    };
    line(format!(
        "    elevator {}  aileron {}  rudder {}  throttle {:.4}",
        surface("elevator", c.elevator),
        surface("aileron", c.aileron),
        surface("rudder", c.rudder),
        c.throttle
    ));
    for d in aircraft.controls.defs().iter().filter(|d| d.role.is_none()) {
        let value = tidy(point.controls.slot(d.slot()));
        line(match d.unit {
            ControlUnit::Angle => format!("    {} {:.4} deg (held)", d.name, value.to_degrees()),
            ControlUnit::Fraction => format!("    {} {value:.4} (held)", d.name),
            ControlUnit::Length => format!("    {} {value:.2} m (held)", d.name),
            ControlUnit::Speed => format!("    {} {value:.4} m/s (held)", d.name),
        });
    }
    line(String::new());
    line(format!(
        "  largest acceleration left {:.1e} (m/s^2, rad/s^2) after {}",
        point.residual,
        count(point.iterations, "iteration")
    ));
    for note in &point.notes {
        line(format!("  note: {note}"));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_articles_read_as_english() {
        assert_eq!(count(1, "sample"), "1 sample");
        assert_eq!(count(0, "point"), "0 points");
        assert_eq!(count(6001, "sample"), "6001 samples");
        assert_eq!(with_article("untrimmed start"), "an untrimmed start");
        assert_eq!(
            with_article("trimmed level flight"),
            "a trimmed level flight"
        );
    }
}
