//! The `serde` feature: each result serialises to the shape the JSON output documents,
//! its numbers the same as the fields they come from.

use serde_json::{json, Value};
use sixdof::aircraft::builtin;
use sixdof::linearize::{linearize, Axes};
use sixdof::modes::analyze;
use sixdof::trim::{trim, Condition, PullUpBy, TrimNote, TrimSpec};

fn to_json<T: serde::Serialize>(x: &T) -> Value {
    serde_json::to_value(x).unwrap()
}

#[test]
fn a_trim_point_serialises_its_condition_and_notes_as_documented() {
    let navion = builtin::get("navion").unwrap();
    let rate = 2f64.to_radians();
    let spec = TrimSpec {
        altitude: 1000.0,
        airspeed: 60.0,
        condition: Condition::PullUp {
            by: PullUpBy::Rate(rate),
            gamma: 0.0,
        },
    };
    let point = trim(&navion, &spec).unwrap();
    let doc = to_json(&point);
    // The condition: kind first, then the spec, then the condition's own parameters.
    assert_eq!(
        doc["spec"],
        json!({"kind": "pull_up", "altitude": 1000.0, "airspeed": 60.0, "gamma": 0.0, "pitch_rate": rate})
    );
    let keys: Vec<&String> = doc["spec"].as_object().unwrap().keys().collect();
    assert_eq!(
        keys,
        ["kind", "altitude", "airspeed", "gamma", "pitch_rate"]
    );
    // Notes are their printed sentences.
    let instantaneous = point
        .notes
        .iter()
        .position(|n| matches!(n, TrimNote::Instantaneous { .. }))
        .unwrap();
    assert_eq!(
        doc["notes"][instantaneous],
        point.notes[instantaneous].to_string()
    );
    assert!(doc["notes"][instantaneous]
        .as_str()
        .unwrap()
        .starts_with("a pull-up is an instantaneous condition"));
    assert_eq!(doc["state"]["q"], point.state.q);
    assert_eq!(doc["outputs"]["alpha"], point.outputs.alpha);
    assert_eq!(doc["controls"]["elevator"], point.controls.elevator);
}

#[test]
fn a_linear_model_serialises_its_matrices_by_rows_and_a_mode_its_eigenvalue_as_a_pair() {
    let b747 = builtin::get("b747").unwrap();
    let spec = TrimSpec {
        altitude: 6096.0,
        airspeed: 235.9,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    let point = trim(&b747, &spec).unwrap();
    let lin = linearize(&b747, &point, Axes::Stability);
    let m = &lin.models.longitudinal;
    let doc = to_json(m);
    let a = doc["a"].as_array().unwrap();
    assert_eq!(a.len(), m.a.nrows());
    // Row r, column c is A[(r, c)]: a transposed (column-major) layout would fail here,
    // as A is not symmetric (row u, column theta holds -g cos(theta0), row theta
    // column u zero).
    let theta = m.state_index("theta").unwrap();
    let u = m.state_index("u").unwrap();
    assert_eq!(a[u][theta], m.a[(u, theta)]);
    assert_eq!(a[theta][u], m.a[(theta, u)]);
    assert_ne!(m.a[(u, theta)], m.a[(theta, u)]);
    assert_eq!(doc["b"][0].as_array().unwrap().len(), m.b.ncols());
    assert_eq!(doc["states"], json!(m.states));
    assert_eq!(to_json(&lin.axes), json!("stability"));

    let modes = analyze(&lin).unwrap();
    let mode = &modes[0].modes[0];
    let doc = to_json(mode);
    assert_eq!(
        doc["eigenvalue"],
        json!([mode.eigenvalue.re, mode.eigenvalue.im])
    );
    let reference = &mode.shape_reference;
    assert_eq!(doc["shape"][reference][0], 1.0);
    let keys: Vec<&String> = doc.as_object().unwrap().keys().collect();
    assert_eq!(keys[..3], ["name", "model", "kind"]);
    assert_eq!(keys.last().unwrap().as_str(), "shape");
}
