//! `simulate` over a round Earth on the real program: its options refused where they
//! cannot hold, naming the option; the start it reports; the NESC columns.

mod common;
use common::{json_of, sixdof, stderr_of_failure, temp};

const SPHERE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../verification/nesc/models/sphere-no-drag.toml"
);

#[test]
fn an_unknown_earth_model_is_refused_naming_the_option() {
    let err = stderr_of_failure(&[
        "simulate",
        "--aircraft",
        SPHERE,
        "--speed",
        "0",
        "--earth",
        "mars",
    ]);
    assert!(err.contains("--earth") && err.contains("mars"), "{err}");
    assert!(err.contains("wgs84"), "lists the models: {err}");
}

#[test]
fn a_latitude_beyond_the_pole_is_refused_naming_the_option() {
    for latitude in ["91deg", "-90.5deg", "1.6rad"] {
        let err = stderr_of_failure(&[
            "simulate",
            "--aircraft",
            SPHERE,
            "--speed",
            "0",
            "--earth",
            "wgs84",
            "--latitude",
            latitude,
        ]);
        assert!(
            err.contains("--latitude") && err.contains("-90 to 90 deg"),
            "{err}"
        );
    }
}

#[test]
fn a_latitude_on_the_flat_earth_and_north_on_a_round_one_are_refused() {
    let err = stderr_of_failure(&[
        "simulate",
        "--aircraft",
        SPHERE,
        "--speed",
        "0",
        "--latitude",
        "10deg",
    ]);
    assert!(
        err.contains("--latitude") && err.contains("--earth"),
        "{err}"
    );
    let err = stderr_of_failure(&[
        "simulate",
        "--aircraft",
        SPHERE,
        "--speed",
        "0",
        "--earth",
        "round",
        "--north",
        "100m",
    ]);
    assert!(
        err.contains("--north") && err.contains("--latitude"),
        "{err}"
    );
    let csv = temp("flat.csv");
    let err = stderr_of_failure(&[
        "simulate",
        "--aircraft",
        SPHERE,
        "--speed",
        "0",
        "--csv",
        csv.to_str().unwrap(),
        "--csv-columns",
        "nesc",
    ]);
    assert!(
        err.contains("--csv-columns nesc") && err.contains("--earth"),
        "{err}"
    );
}

#[test]
fn rates_relative_to_the_local_frame_are_refused_at_the_pole() {
    let err = stderr_of_failure(&[
        "simulate",
        "--aircraft",
        SPHERE,
        "--speed",
        "0",
        "--earth",
        "wgs84",
        "--latitude",
        "90deg",
        "--rates-relative-to",
        "ned",
    ]);
    assert!(
        err.contains("--rates-relative-to ned") && err.contains("pole"),
        "{err}"
    );
}

#[test]
fn the_nesc_columns_give_the_start_in_feet_and_degrees() {
    // The sphere at rest at 36 deg N, 75 deg W, 10 000 ft over WGS-84: the first row says
    // where, in the check cases' units; gravity there is J2's, 32.15 ft/s^2 or so.
    let csv = temp("start.csv");
    sixdof()
        .args([
            "simulate",
            "--aircraft",
            SPHERE,
            "--speed",
            "0",
            "--altitude",
            "10000ft",
            "--earth",
            "wgs84",
            "--latitude",
            "36deg",
            "--longitude",
            "-75deg",
            "--duration",
            "1s",
            "--dt",
            "0.1s",
            "--csv",
        ])
        .arg(&csv)
        .args(["--csv-columns", "nesc"])
        .assert()
        .success();
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let first: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let get = |name: &str| first[header.iter().position(|h| *h == name).unwrap()];
    assert!((get("altitudeMsl_ft") - 10_000.0).abs() < 1e-6);
    assert!((get("latitude_deg") - 36.0).abs() < 1e-12);
    assert!((get("longitude_deg") + 75.0).abs() < 1e-12);
    // Rates zero relative to the Earth (the default) are the Earth's rate inertially:
    // Omega cos(lat) along north (body x, heading 0), 0.004178 deg/s x 0.809.
    let p = get("bodyAngularRateWrtEi_deg_s_Roll");
    assert!(
        (p - 0.004_178_074_132 * 36f64.to_radians().cos()).abs() < 1e-12,
        "{p}"
    );
    let g = get("localGravity_ft_s2");
    assert!((32.1..32.2).contains(&g), "{g}");
}

#[test]
fn a_round_earth_run_reports_where_it_ended_in_its_json() {
    let summary = json_of(&[
        "simulate",
        "--aircraft",
        SPHERE,
        "--speed",
        "0",
        "--altitude",
        "1000m",
        "--earth",
        "round-rotating",
        "--duration",
        "2s",
        "--json",
    ]);
    let earth = &summary["earth"];
    assert!(
        earth["model"].as_str().unwrap().contains("round, rotating"),
        "{earth}"
    );
    let height = earth["final"]["geodetic"]["height"].as_f64().unwrap();
    // Two seconds of free fall from rest: about g t^2 / 2 = 19.6 m lower.
    assert!(
        (height - (1000.0 - 0.5 * 9.79 * 4.0)).abs() < 0.1,
        "{height}"
    );
    let flat = json_of(&[
        "simulate",
        "--aircraft",
        SPHERE,
        "--speed",
        "0",
        "--duration",
        "1s",
        "--json",
    ]);
    assert!(
        flat.get("earth").is_none(),
        "the flat Earth's summary is unchanged"
    );
}

#[test]
fn the_flat_earth_run_is_the_default_one_whatever_the_rates_frame() {
    // --earth flat is the default, and over it the rates are the Earth's and inertial
    // ones alike: the same history to the last digit.
    let (default, flat) = (temp("default.csv"), temp("flat-explicit.csv"));
    let base = [
        "simulate",
        "--aircraft",
        "navion",
        "--duration",
        "2s",
        "--q",
        "2deg/s",
        "--csv",
    ];
    sixdof().args(base).arg(&default).assert().success();
    sixdof()
        .args(base)
        .arg(&flat)
        .args(["--earth", "flat", "--rates-relative-to", "inertial"])
        .assert()
        .success();
    let (a, b) = (
        std::fs::read_to_string(default).unwrap(),
        std::fs::read_to_string(flat).unwrap(),
    );
    assert!(a.lines().count() > 200);
    assert_eq!(a, b);
}

#[test]
fn a_round_earth_trim_refuses_what_it_cannot_hold() {
    let flat = stderr_of_failure(&["simulate", "--longitudinal-trim", "--duration", "1s"]);
    assert!(
        flat.contains("--longitudinal-trim is a trim over a round Earth"),
        "{flat}"
    );
    let throttle = stderr_of_failure(&[
        "simulate",
        "--earth",
        "wgs84",
        "--throttle",
        "0.3",
        "--duration",
        "1s",
    ]);
    assert!(
        throttle.contains("over a round Earth the trim solves the throttle"),
        "{throttle}"
    );
}

#[test]
fn a_round_earth_trim_holds_its_attitude_in_the_local_frame() {
    // The Navion trimmed over the rotating WGS-84 Earth flies 10 s with its pitch
    // attitude and airspeed as trimmed (to the slow drift of a curved, turning Earth),
    // and the summary says the start was trimmed there.
    let out = json_of(&[
        "simulate",
        "--earth",
        "wgs84",
        "--latitude",
        "45deg",
        "--psi",
        "30deg",
        "--altitude",
        "1000m",
        "--duration",
        "10s",
        "--json",
    ]);
    let model = out["earth"]["model"].as_str().unwrap();
    assert!(
        model.contains("trimmed, its attitude held in the local frame"),
        "{model}"
    );
    let f = &out["final"];
    let start = json_of(&[
        "simulate",
        "--earth",
        "wgs84",
        "--latitude",
        "45deg",
        "--psi",
        "30deg",
        "--altitude",
        "1000m",
        "--duration",
        "0.01s",
        "--dt",
        "0.01s",
        "--json",
    ]);
    let s = &start["final"];
    for (key, tolerance) in [("theta", 1e-6), ("airspeed", 1e-4), ("phi", 1e-6)] {
        let (a, b) = (f[key].as_f64().unwrap(), s[key].as_f64().unwrap());
        assert!(
            (a - b).abs() < tolerance,
            "{key}: {a} after 10 s, {b} at the start"
        );
    }
    assert!((f["psi"].as_f64().unwrap() - 30f64.to_radians()).abs() < 1e-4);
}
