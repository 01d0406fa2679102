//! Defaults that fly, trims people expect, and simulate saying what it does: the real
//! `sixdof` binary on the built-in aircraft.

use predicates::prelude::*;

mod common;
use common::{json_of, sixdof, temp};

const BUILTINS: [&str; 4] = ["navion", "b747", "aerosonde", "f16"];

#[test]
fn simulate_with_no_options_flies_the_whole_duration_for_every_builtin() {
    for name in BUILTINS {
        let doc = json_of(&[
            "simulate",
            "--aircraft",
            name,
            "--duration",
            "20s",
            "--json",
        ]);
        assert_eq!(doc["duration"], 20.0, "{name}: {doc}");
        assert_eq!(doc["ended_early"], false, "{name}");
        assert!(
            doc["start"].as_str().unwrap().starts_with("trimmed"),
            "{name}"
        );
    }
}

#[test]
fn response_with_only_an_input_works_for_every_builtin() {
    for name in BUILTINS {
        sixdof()
            .args([
                "response",
                "--aircraft",
                name,
                "--input",
                "elevator:doublet:2deg:1s:1s",
            ])
            .assert()
            .success()
            .stdout(predicate::str::contains("largest diff"));
    }
}

#[test]
fn an_untrimmed_start_is_still_there_and_the_ground_can_be_set() {
    sixdof()
        .args([
            "simulate",
            "--untrimmed",
            "--altitude",
            "1500m",
            "--duration",
            "1s",
        ])
        .assert()
        .success()
        .stdout(predicate::str::contains("untrimmed start at 1500 m"));
    // A start below a given ground is refused; the run ended early is said on stdout.
    sixdof()
        .args(["simulate", "--ground-elevation", "100m", "--duration", "1s"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("below the ground at 100 m"));
    sixdof()
        .args([
            "simulate",
            "--altitude",
            "50m",
            "--alpha",
            "-10deg",
            "--duration",
            "60s",
        ])
        .assert()
        .stdout(predicate::str::contains("the run ended early"))
        .stderr(predicate::str::contains("reached the ground"));
}

/// The Navion's file without its engine: a glider.
fn glider_file() -> std::path::PathBuf {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/navion.toml"
    ))
    .unwrap();
    let mut out = String::new();
    let mut skip = false;
    for line in text.lines() {
        if line.starts_with('[') {
            skip = line.trim() == "[propulsion]";
        }
        if !skip {
            out.push_str(line);
            out.push('\n');
        }
    }
    let path = temp("glider.toml");
    std::fs::write(&path, out).unwrap();
    path
}

#[test]
fn a_glider_and_a_held_throttle_trim_in_a_steady_glide() {
    let glider = glider_file();
    let doc = json_of(&["trim", "--aircraft", glider.to_str().unwrap(), "--json"]);
    assert_eq!(doc["gamma_solved"], true);
    let gamma = doc["flight_path_angle"].as_f64().unwrap();
    assert!(gamma < -0.01, "gamma {gamma}");
    assert_eq!(doc["condition"]["gamma"].as_f64().unwrap(), gamma);
    let doc = json_of(&["trim", "--throttle", "0.3", "--json"]);
    assert_eq!(doc["fixed_throttle"], 0.3);
    assert_eq!(doc["controls"]["throttle"], 0.3);
    assert!(doc["flight_path_angle"].as_f64().unwrap() < 0.0);
    // simulate --trim --throttle uses the throttle: the trim is a descent.
    sixdof()
        .args([
            "simulate",
            "--trim",
            "--throttle",
            "0.3",
            "--duration",
            "1s",
        ])
        .assert()
        .success()
        .stdout(predicate::str::contains("trimmed wings level, gamma -"));
    // A throttle for a glider is refused, not ignored.
    sixdof()
        .args(["trim", "--throttle", "0.3", "--aircraft"])
        .arg(&glider)
        .assert()
        .failure()
        .stderr(predicate::str::contains("no propulsion"));
}

#[test]
fn load_factor_one_is_level_flight() {
    let level = json_of(&["trim", "--json"]);
    let one = json_of(&["trim", "--load-factor", "1", "--json"]);
    let (a, b) = (
        level["alpha"].as_f64().unwrap(),
        one["alpha"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 1e-9, "{a} {b}");
    assert!(one["turn_rate"].as_f64().unwrap().abs() < 1e-9);
}

#[test]
fn trim_failures_name_the_right_limit() {
    sixdof()
        .args(["trim", "--altitude", "7000m"])
        .assert()
        .failure()
        .stderr(
            predicate::str::contains("above the ceiling")
                .and(predicate::str::contains("too fast").not()),
        );
    sixdof()
        .args(["trim", "--speed", "85m/s"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("too fast"));
    sixdof()
        .args(["trim", "--speed", "25m/s"])
        .assert()
        .failure()
        .stderr(
            predicate::str::contains("past the data's alpha range")
                .and(predicate::str::contains("stall speed").not()),
        );
    sixdof()
        .args(["trim", "--speed", "0.5m/s"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("below the 1 m/s"));
}

#[test]
fn simulate_refuses_an_unstable_step_and_a_step_longer_than_the_run() {
    sixdof()
        .args(["simulate", "--dt", "0.5s", "--duration", "20s"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("too stiff for RK4"));
    sixdof()
        .args([
            "simulate",
            "--dt",
            "10s",
            "--duration",
            "5s",
            "--method",
            "dp45",
        ])
        .assert()
        .failure()
        .stderr(predicate::str::contains("longer than the duration"));
}

#[test]
fn simulate_reports_clipped_controls_and_table_units() {
    sixdof()
        .args([
            "simulate",
            "--duration",
            "3s",
            "--input",
            "elevator:step:40deg:1s",
        ])
        .assert()
        .success()
        .stderr(predicate::str::contains(
            "the elevator input was clipped at its maximum",
        ));
    let table = temp("elevator.csv");
    std::fs::write(&table, "time,elevator (deg)\n0,0\n1,1\n2,0\n").unwrap();
    let plain = temp("plain.csv");
    std::fs::write(&plain, "0,0\n1,0.01\n2,0\n").unwrap();
    sixdof()
        .args(["simulate", "--duration", "3s", "--input"])
        .arg(format!("elevator:table:{}", table.display()))
        .assert()
        .success()
        .stdout(predicate::str::contains(
            "values in deg, as the file's header names",
        ));
    sixdof()
        .args(["simulate", "--duration", "3s", "--input"])
        .arg(format!("elevator:table:{}", plain.display()))
        .assert()
        .success()
        .stdout(predicate::str::contains("values in rad, by default"));
}

#[test]
fn the_summary_shows_lateral_states_when_they_move() {
    sixdof()
        .args([
            "simulate",
            "--duration",
            "5s",
            "--input",
            "aileron:doublet:2deg:1s:1s",
        ])
        .assert()
        .success()
        .stdout(
            predicate::str::contains("roll rate p").and(predicate::str::contains("heading psi")),
        );
    sixdof()
        .args([
            "simulate",
            "--duration",
            "5s",
            "--input",
            "elevator:doublet:2deg:1s:1s",
        ])
        .assert()
        .success()
        .stdout(predicate::str::contains("roll rate p").not());
}

#[test]
fn mixed_inputs_use_the_full_model_or_say_to() {
    sixdof()
        .args([
            "response",
            "--duration",
            "5s",
            "--input",
            "elevator:doublet:1deg:1s:1s",
            "--input",
            "aileron:doublet:1deg:1s:1s",
        ])
        .assert()
        .success()
        .stdout(predicate::str::contains("linear full model"))
        .stderr(predicate::str::contains("the full model is used"));
    sixdof()
        .args([
            "response",
            "--model",
            "longitudinal",
            "--input",
            "elevator:doublet:1deg:1s:1s",
            "--input",
            "aileron:doublet:1deg:1s:1s",
        ])
        .assert()
        .failure()
        .stderr(predicate::str::contains("--model full"));
}

#[test]
fn a_trim_with_an_unstable_root_is_announced_before_the_run() {
    for command in ["simulate", "response"] {
        let mut cmd = sixdof();
        cmd.args([
            command,
            "--aircraft",
            "f16",
            "--turn-rate",
            "0.3rad/s",
            "--duration",
            "5s",
        ]);
        if command == "response" {
            cmd.args(["--input", "rudder:doublet:0.1deg:1s:1s"]);
        }
        cmd.assert().success().stderr(
            predicate::str::contains("the trim is unstable")
                .and(predicate::str::contains("root +0.57"))
                .and(predicate::str::contains("in about 52 s")),
        );
    }
}

#[test]
fn response_warns_when_the_flight_leaves_the_data() {
    sixdof()
        .args([
            "response",
            "--aircraft",
            "navion",
            "--input",
            "elevator:pulse:-15deg:1s:2s",
            "--duration",
            "5s",
        ])
        .assert()
        .stderr(
            predicate::str::contains("warning: at t = ").and(predicate::str::contains("alpha")),
        );
}
