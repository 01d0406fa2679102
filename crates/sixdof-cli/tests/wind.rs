//! `simulate` in a wind and through gusts, on the real program: a trim flown in a steady
//! wind keeps its airspeed and drifts with the air; a 1-cosine gust on a heavy aircraft
//! moves its angle of attack by the gust's angle; malformed specifications are refused
//! naming their option.

mod common;
use common::{json_of, sixdof, temp};

const FOOT: f64 = 0.3048;

/// The `final` object of a JSON run.
fn final_of(args: &[&str]) -> serde_json::Value {
    json_of(args)["final"].clone()
}

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number in {v}"))
}

#[test]
fn a_trim_in_a_steady_wind_keeps_its_airspeed_and_drifts_with_the_wind() {
    // The navion trimmed level heading north for 10 s: a wind from 270 deg (the west) at
    // 20 ft/s carries it 10 s * 20 ft/s = 60.96 m east; relative to the air nothing moves.
    let base = [
        "simulate",
        "--aircraft",
        "navion",
        "--duration",
        "10s",
        "--json",
    ];
    let still = final_of(&base);
    let windy = final_of(&[&base[..], &["--wind", "270deg@20ft/s"]].concat());
    assert!((num(&windy, "airspeed") - num(&still, "airspeed")).abs() < 1e-9);
    assert!((num(&windy, "alpha") - num(&still, "alpha")).abs() < 1e-12);
    assert!((num(&windy, "altitude") - num(&still, "altitude")).abs() < 1e-6);
    // Ground velocity = air velocity + wind: the north track is the still-air one, the
    // east one the wind's.
    assert!((num(&windy, "north") - num(&still, "north")).abs() < 1e-6);
    assert!(
        (num(&windy, "east") - 10.0 * 20.0 * FOOT).abs() < 1e-6,
        "{windy}"
    );
    // A wind from the east (90, degrees by default) at 15 kt blows west.
    let easterly = final_of(&[&base[..], &["--wind", "90@15kt"]].concat());
    assert!((num(&easterly, "east") + 10.0 * 15.0 * 1852.0 / 3600.0).abs() < 1e-6);
    // A wind from the north is a headwind: the same airspeed, 10 m/s less ground speed.
    let northerly = final_of(&[&base[..], &["--wind", "0deg@10m/s"]].concat());
    assert!((num(&northerly, "north") - (num(&still, "north") - 100.0)).abs() < 1e-6);
    assert!((num(&northerly, "airspeed") - num(&still, "airspeed")).abs() < 1e-9);
}

#[test]
fn a_wind_varying_with_altitude_carries_the_aircraft_at_its_altitudes_wind() {
    // 0 at sea level to 20 m/s from the west at 2000 m: at the 1000 m of a level trim the
    // air moves east at 10 m/s, and the aircraft, holding its altitude, with it.
    let doc = json_of(&[
        "simulate",
        "--aircraft",
        "navion",
        "--altitude",
        "1000m",
        "--duration",
        "10s",
        "--wind-at",
        "0m:270@0m/s",
        "--wind-at",
        "2000m:270deg@20m/s",
        "--json",
    ]);
    let last = &doc["final"];
    assert!((num(last, "east") - 100.0).abs() < 1e-6, "{last}");
    assert!((num(last, "altitude") - 1000.0).abs() < 1e-6);
    let said = doc["wind"][0].as_str().unwrap();
    assert!(said.starts_with("wind varying with altitude"), "{said}");
}

/// The columns of a CSV time history by name.
fn columns(path: &std::path::Path) -> std::collections::HashMap<String, Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let names: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let mut out: std::collections::HashMap<String, Vec<f64>> =
        names.iter().map(|n| (n.clone(), Vec::new())).collect();
    for line in lines {
        for (name, x) in names.iter().zip(line.split(',')) {
            out.get_mut(name).unwrap().push(x.parse().unwrap());
        }
    }
    out
}

#[test]
fn a_short_gust_on_a_heavy_aircraft_moves_alpha_by_the_gusts_angle() {
    // The b747 (290 t, 236 m/s at 40 000 ft) through a 0.2 s, 5 m/s w gust peaking at
    // t = 0.6 s. Relative to the air w_air = w - g, so at the peak, before the aircraft has
    // had time to answer, alpha = atan((w0 - 5) / u0): about 1.2 deg less. Its heave
    // answer in the 0.1 s of rise is Z_w ~ 0.4 1/s times the gust's mean over the rise
    // (A/2) times 0.1 s, 0.1 m/s, 2 % of the gust: the tolerance.
    for (amplitude, sign) in [("5m/s", 1.0), ("-5m/s", -1.0)] {
        let csv = temp(&format!("gust{sign}.csv"));
        let gust = format!("w:start=0.5s:duration=0.2s:amplitude={amplitude}");
        sixdof()
            .args(["simulate", "--aircraft", "b747", "--duration", "1s"])
            .args(["--gust", &gust, "--csv", csv.to_str().unwrap()])
            .assert()
            .success();
        let c = columns(&csv);
        let peak = c["time"]
            .iter()
            .position(|t| (t - 0.6).abs() < 1e-9)
            .unwrap();
        let (u0, w0, alpha0) = (c["u"][0], c["w"][0], c["alpha"][0]);
        let frozen = (w0 - sign * 5.0).atan2(u0) - alpha0;
        let got = c["alpha"][peak] - alpha0;
        assert!(
            (got - frozen).abs() < 0.02 * frozen.abs(),
            "{amplitude}: alpha moved {got} rad, the frozen air gives {frozen}"
        );
        // Before the gust alpha is the trim's, and the air is back to it after.
        assert!((c["alpha"][40] - alpha0).abs() < 1e-9);
    }
}

#[test]
fn malformed_winds_and_gusts_are_refused_naming_the_option() {
    for (option, value) in [
        ("--wind", "270deg"),
        ("--wind", "@20"),
        ("--wind", "abc@1"),
        ("--wind", "270@fast"),
        ("--wind", "270@-5m/s"),
        ("--wind-at", "270@5m/s"),
        ("--wind-at", "high:270@5m/s"),
        ("--gust", "x:start=1s:duration=1s:amplitude=1m/s"),
        ("--gust", "w:start=1s:amplitude=1m/s"),
        ("--gust", "w:start=1s:duration=0s:amplitude=1m/s"),
        ("--gust", "w:start=1s:duration=1s:amplitude=1m/s:start=2s"),
        ("--gust", "w:start=1s:duration=1s:size=1m/s"),
        ("--gust", "w:start=1s:duration=1s:amplitude=nan"),
        ("--turbulence", "extreme"),
        ("--turbulence", "-1m/s"),
        ("--turbulence", "3furlongs"),
    ] {
        let out = sixdof()
            .args(["simulate", "--aircraft", "navion", option, value])
            .assert()
            .failure();
        let stderr = String::from_utf8_lossy(&out.get_output().stderr).into_owned();
        assert!(
            stderr.contains(option) && !stderr.contains("panicked"),
            "{option} {value}: {stderr}"
        );
    }
}

#[test]
fn turbulence_needs_its_option_and_the_same_seed_gives_the_same_flight() {
    // --seed and --turbulence-model alone would be ignored: they are refused.
    for extra in [["--seed", "3"], ["--turbulence-model", "von-karman"]] {
        let out = sixdof()
            .args(["simulate", "--aircraft", "navion"])
            .args(extra)
            .assert()
            .failure();
        let stderr = String::from_utf8_lossy(&out.get_output().stderr).into_owned();
        assert!(stderr.contains("--turbulence"), "{stderr}");
    }
    // Near the ground the von Karman filters' fastest pole, 11.14 V / h, is 196 1/s at
    // 3 m (held at 10 ft) and 53.6 m/s: beyond RK4's 2.5 at 0.02 s, refused.
    let out = sixdof()
        .args([
            "simulate",
            "--aircraft",
            "navion",
            "--altitude",
            "3m",
            "--dt",
            "0.02s",
        ])
        .args(["--turbulence", "severe", "--turbulence-model", "von-karman"])
        .assert()
        .failure();
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).into_owned();
    assert!(
        stderr.contains("--turbulence") && stderr.contains("196.08"),
        "{stderr}"
    );
    let run = |seed: &str, dt: &str| {
        let doc = json_of(&[
            "simulate",
            "--aircraft",
            "navion",
            "--altitude",
            "300m",
            "--duration",
            "10s",
            "--dt",
            dt,
            "--turbulence",
            "moderate",
            "--turbulence-model",
            "von-karman",
            "--seed",
            seed,
            "--json",
        ]);
        assert!(doc["wind"][0]
            .as_str()
            .unwrap()
            .starts_with("von Karman turbulence, moderate"));
        doc["final"].clone()
    };
    let (a, b) = (run("7", "0.01s"), run("7", "0.01s"));
    assert_eq!(a, b);
    // At half and a quarter of the step: the same turbulence, so the same flight to RK4's
    // accuracy, which improves 16 times a halving; with other noise at each step there
    // would be no convergence.
    let (fine, finer) = (run("7", "0.005s"), run("7", "0.0025s"));
    for key in ["alpha", "altitude", "u", "w"] {
        let first = num(&a, key) - num(&fine, key);
        let second = num(&fine, key) - num(&finer, key);
        let order = (first / second).abs().log2();
        assert!((3.0..5.0).contains(&order), "{key}: {first} then {second}");
    }
    let other = run("8", "0.01s");
    assert!((num(&other, "alpha") - num(&a, "alpha")).abs() > 1e-4);
    // The CSV ends with the turbulence velocity, a velocity of the air in body axes:
    // alpha = atan2(w - w_g, u - u_g) at every row.
    let csv = temp("turbulence.csv");
    sixdof()
        .args(["simulate", "--aircraft", "navion", "--duration", "5s"])
        .args(["--turbulence", "2m/s", "--csv", csv.to_str().unwrap()])
        .assert()
        .success();
    let c = columns(&csv);
    let mut largest = 0.0f64;
    for (i, alpha) in c["alpha"].iter().enumerate() {
        let (u, w) = (
            c["u"][i] - c["turbulence_u"][i],
            c["w"][i] - c["turbulence_w"][i],
        );
        assert!((alpha - w.atan2(u)).abs() < 1e-12, "row {i}");
        largest = largest.max(c["turbulence_w"][i].abs());
    }
    assert!(largest > 0.5, "{largest}");
    // Still air is still: the same run without --turbulence holds the trim.
    let calm = final_of(&[
        "simulate",
        "--aircraft",
        "navion",
        "--altitude",
        "300m",
        "--duration",
        "10s",
        "--json",
    ]);
    assert!((num(&calm, "altitude") - 300.0).abs() < 1e-6);
}
