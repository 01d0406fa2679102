//! `simulate` from any initial condition: body rates, sideslip and position set on an
//! untrimmed start or added to a trim; a vehicle of mass alone; zero airspeed. The real
//! `sixdof` binary, its CSV checked against analytic solutions.

use std::collections::HashMap;

mod common;
use common::{json_of, sixdof, stderr_of_failure, stdout_of, temp};

const SPHERE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../aircraft/examples/sphere.toml"
);
/// Standard gravity, m/s^2 (the aircraft files' gravity).
const G: f64 = 9.80665;

/// The columns of a CSV the program wrote, by header name.
fn columns(path: &std::path::Path) -> HashMap<String, Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let mut out: HashMap<String, Vec<f64>> =
        header.iter().map(|h| (h.clone(), Vec::new())).collect();
    for line in lines {
        for (name, cell) in header.iter().zip(line.split(',')) {
            out.get_mut(name).unwrap().push(cell.parse().unwrap());
        }
    }
    out
}

/// Runs `simulate` with `args` and a CSV, and returns its columns.
fn simulate_csv(name: &str, args: &[&str]) -> HashMap<String, Vec<f64>> {
    let path = temp(name);
    let mut all = vec!["simulate"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--csv", path.to_str().unwrap()]);
    sixdof().args(&all).assert().success();
    columns(&path)
}

#[test]
fn the_contract_command_tumbles_the_sphere_from_rest() {
    let c = simulate_csv(
        "contract.csv",
        &[
            "--aircraft",
            SPHERE,
            "--speed",
            "0",
            "--altitude",
            "30000ft",
            "--p",
            "10deg/s",
            "--q",
            "20deg/s",
            "--r",
            "30deg/s",
            "--duration",
            "30s",
            "--dt",
            "0.01s",
        ],
    );
    assert_eq!(c["time"].len(), 3001);
    assert_eq!(c["time"][3000], 30.0);
    // Equal moments of inertia: Euler's equations leave the body rates constant.
    for (name, deg_s) in [("p", 10.0), ("q", 20.0), ("r", 30.0)] {
        let rate = f64::to_radians(deg_s);
        for x in &c[name] {
            assert!((x - rate).abs() < 1e-12, "{name}: {x} vs {rate}");
        }
    }
}

#[test]
fn a_sphere_dropped_from_rest_falls_as_the_parabola() {
    let h0 = 30000.0 * 0.3048;
    let c = simulate_csv(
        "drop.csv",
        &[
            "--aircraft",
            SPHERE,
            "--altitude",
            "30000ft",
            "--duration",
            "20s",
        ],
    );
    assert_eq!(c["time"].len(), 2001);
    for (i, &t) in c["time"].iter().enumerate() {
        // h = h0 - g t^2 / 2, and at level attitude the body w is the down velocity g t.
        let h = c["altitude"][i];
        assert!((h - (h0 - G * t * t / 2.0)).abs() < 1e-8, "t {t}: h {h}");
        assert!((c["w"][i] - G * t).abs() < 1e-9, "t {t}: w {}", c["w"][i]);
        assert!((c["airspeed"][i] - G * t).abs() < 1e-9);
    }
}

#[test]
fn beta_on_an_untrimmed_start_sets_the_sideslip_velocity() {
    let c = simulate_csv(
        "beta.csv",
        &[
            "--untrimmed",
            "--speed",
            "50m/s",
            "--alpha",
            "4deg",
            "--beta",
            "5deg",
            "--altitude",
            "1000m",
            "--duration",
            "1s",
        ],
    );
    let (alpha, beta) = (4f64.to_radians(), 5f64.to_radians());
    let v0 = c["airspeed"][0];
    assert!((v0 - 50.0).abs() < 1e-12);
    // u = V cos(alpha) cos(beta), v = V sin(beta), w = V sin(alpha) cos(beta).
    assert!((c["v"][0] / v0 - beta.sin()).abs() < 1e-12);
    assert!((c["u"][0] / v0 - alpha.cos() * beta.cos()).abs() < 1e-12);
    assert!((c["w"][0] / v0 - alpha.sin() * beta.cos()).abs() < 1e-12);
    assert!((c["beta"][0] - beta).abs() < 1e-12);
    assert!((c["alpha"][0] - alpha).abs() < 1e-12);
}

#[test]
fn a_pitch_rate_on_a_trim_is_added_to_it_and_excites_the_short_period() {
    let trim = json_of(&["trim", "--altitude", "1000m", "--json"]);
    let q_trim = trim["state"]["q"].as_f64().unwrap();
    let alpha_trim = trim["alpha"].as_f64().unwrap();
    let c = simulate_csv(
        "kick.csv",
        &["--altitude", "1000m", "--q", "2deg/s", "--duration", "5s"],
    );
    let q = &c["q"];
    assert!(
        (q[0] - (q_trim + 2f64.to_radians())).abs() < 1e-12,
        "{}",
        q[0]
    );
    // The other states are the trim's.
    assert!((c["alpha"][0] - alpha_trim).abs() < 1e-12);
    // The short period: q falls from its kick and overshoots below the trim within the
    // first 2 s (the Navion's short period is well damped); the phugoid is far slower.
    let min = q[..200].iter().copied().fold(f64::INFINITY, f64::min);
    assert!(
        min < q_trim - 0.1f64.to_radians(),
        "q never overshoots: min {min}"
    );
    let after_1s = q[100];
    assert!((after_1s - q[0]).abs() > 1f64.to_radians(), "{after_1s}");
}

#[test]
fn with_trim_the_attitude_options_and_the_speed_offset_perturb_the_trim() {
    let trim = json_of(&["trim", "--json"]);
    let state = &trim["state"];
    let theta_trim = state["theta"].as_f64().unwrap();
    let alpha_trim = trim["alpha"].as_f64().unwrap();
    let speed_trim = trim["airspeed"].as_f64().unwrap();
    let c = simulate_csv(
        "perturbed.csv",
        &[
            "--trim",
            "--alpha",
            "2deg",
            "--phi",
            "-3deg",
            "--speed-offset",
            "2m/s",
            "--r",
            "1deg/s",
            "--north",
            "100m",
            "--duration",
            "1s",
        ],
    );
    assert!((c["alpha"][0] - (alpha_trim + 2f64.to_radians())).abs() < 1e-12);
    assert!((c["theta"][0] - theta_trim).abs() < 1e-12);
    assert!((c["phi"][0] + 3f64.to_radians()).abs() < 1e-12);
    assert!((c["airspeed"][0] - (speed_trim + 2.0)).abs() < 1e-9);
    assert!((c["r"][0] - 1f64.to_radians()).abs() < 1e-12);
    assert_eq!(c["north"][0], 100.0);
    // Without --trim, --alpha still starts untrimmed, as it always has.
    let doc = json_of(&["simulate", "--alpha", "2deg", "--duration", "1s", "--json"]);
    assert!(doc["start"].as_str().unwrap().starts_with("untrimmed"));
}

#[test]
fn an_aircraft_that_needs_airflow_falls_from_zero_airspeed_with_finite_output() {
    let c = simulate_csv(
        "navion-rest.csv",
        &[
            "--speed",
            "0",
            "--untrimmed",
            "--throttle",
            "0",
            "--altitude",
            "1000m",
            "--duration",
            "1s",
        ],
    );
    for (name, values) in &c {
        assert!(values.iter().all(|x| x.is_finite()), "{name}");
    }
    assert_eq!(c["alpha"][0], 0.0);
    assert_eq!(c["beta"][0], 0.0);
    let fallen = 1000.0 - c["altitude"][100];
    // Less than free fall (drag and lift grow with the speed), but falling.
    assert!(fallen > 0.0 && fallen < G / 2.0, "{fallen}");
}

#[test]
fn a_zero_speed_starts_untrimmed_and_a_trim_at_zero_speed_is_refused() {
    let doc = json_of(&["simulate", "--speed", "0", "--duration", "1s", "--json"]);
    assert!(doc["start"].as_str().unwrap().starts_with("untrimmed"));
    let err = stderr_of_failure(&["simulate", "--trim", "--speed", "0"]);
    assert!(
        err.contains("--speed 0") && err.contains("needs airflow"),
        "{err}"
    );
}

#[test]
fn bad_start_options_are_refused_naming_the_option() {
    let err = stderr_of_failure(&["simulate", "--p", "abc"]);
    assert!(err.contains("--p"), "{err}");
    let err = stderr_of_failure(&["simulate", "--speed", "-5"]);
    assert!(err.contains("--speed") && err.contains("negative"), "{err}");
    let err = stderr_of_failure(&["simulate", "--beta", "1km"]);
    assert!(err.contains("--beta"), "{err}");
    let err = stderr_of_failure(&["simulate", "--untrimmed", "--speed-offset", "2m/s"]);
    assert!(err.contains("--speed-offset"), "{err}");
    let err = stderr_of_failure(&["simulate", "--speed-offset", "-80m/s"]);
    assert!(err.contains("--speed-offset"), "{err}");
    let err = stderr_of_failure(&["simulate", "--trim", "--elevator", "2deg"]);
    assert!(err.contains("--elevator"), "{err}");
    let err = stderr_of_failure(&["simulate", "--speed", "0", "--bank", "30deg"]);
    assert!(
        err.contains("a zero speed gives an untrimmed start"),
        "{err}"
    );
    let refused: [&[&str]; 3] = [
        &["simulate", "--p", "abc"],
        &["simulate", "--speed", "-5"],
        &["simulate", "--trim", "--speed", "0"],
    ];
    for args in refused {
        let err = stderr_of_failure(args);
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn a_body_of_mass_alone_has_no_surfaces_and_no_trim() {
    let out = stdout_of(&["aircraft", "show", SPHERE]);
    assert!(out.contains("aerodynamics: none"), "{out}");
    assert!(out.contains("propulsion: none"), "{out}");
    assert!(out.contains("controls: none"), "{out}");
    assert!(out.contains("geometry        none"), "{out}");
    assert!(!out.contains("elevator"), "{out}");
    let doc = json_of(&["aircraft", "show", SPHERE, "--json"]);
    assert_eq!(doc["aerodynamics"]["kind"], "none");
    assert_eq!(doc["controls"].as_array().unwrap().len(), 0);
    assert!(doc["geometry"].is_null());
    for command in ["trim", "linearize", "analyze", "modes", "tf", "sweep"] {
        let err = stderr_of_failure(&[command, "--aircraft", SPHERE, "--speed", "50m/s"]);
        assert!(
            err.contains("sphere has no aerodynamics"),
            "{command}: {err}"
        );
    }
    let err = stderr_of_failure(&["simulate", "--aircraft", SPHERE, "--trim", "--speed", "50"]);
    assert!(err.contains("no aerodynamics"), "{err}");
    // Nothing to move: a control it lacks is refused, not ignored.
    let err = stderr_of_failure(&[
        "simulate",
        "--aircraft",
        SPHERE,
        "--input",
        "elevator:step:1deg:0s",
    ]);
    assert!(err.contains("sphere has no elevator"), "{err}");
    let err = stderr_of_failure(&[
        "simulate",
        "--aircraft",
        SPHERE,
        "--input",
        "flaps:step:1deg:0s",
    ]);
    assert!(err.contains("the aircraft has no controls"), "{err}");
    let err = stderr_of_failure(&["simulate", "--aircraft", SPHERE, "--throttle", "0.5"]);
    assert!(
        err.contains("--throttle") && err.contains("no throttle"),
        "{err}"
    );
    // With no aerodynamics it starts untrimmed at its speed without being told.
    let doc = json_of(&[
        "simulate",
        "--aircraft",
        SPHERE,
        "--speed",
        "30m/s",
        "--duration",
        "2s",
        "--json",
    ]);
    assert!(doc["start"].as_str().unwrap().starts_with("untrimmed"));
    assert_eq!(doc["final"]["throttle"], 0.0);
}
