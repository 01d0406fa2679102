//! The real `sixdof` binary on the real built-in aircraft.

use predicates::prelude::*;
use serde_json::Value;

mod common;
use common::{json_of, last_value, sixdof, temp};

#[test]
fn aircraft_list_names_every_builtin() {
    sixdof()
        .args(["aircraft", "list"])
        .assert()
        .success()
        .stdout(
            predicate::str::contains("navion")
                .and(predicate::str::contains("b747"))
                .and(predicate::str::contains("aerosonde")),
        );
    sixdof()
        .args(["aircraft", "show", "b747"])
        .assert()
        .success()
        .stdout(predicate::str::contains("kg m^2").and(predicate::str::contains("Etkin")));
}

#[test]
fn trim_json_has_the_documented_shape() {
    let doc = json_of(&["trim", "--aircraft", "b747", "--json"]);
    assert_eq!(doc["units"], "SI");
    assert_eq!(doc["aircraft"], "b747");
    assert_eq!(doc["condition"]["kind"], "wings_level");
    for key in [
        "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "north", "east", "altitude",
    ] {
        assert!(doc["state"][key].is_number(), "state.{key}");
    }
    for key in [
        "alpha",
        "beta",
        "airspeed",
        "mach",
        "flight_path_angle",
        "load_factor",
        "residual",
        "iterations",
    ] {
        assert!(doc[key].is_number(), "{key}");
    }
    for key in ["elevator", "aileron", "rudder", "throttle"] {
        assert!(doc["controls"][key].is_number(), "controls.{key}");
    }
    assert!(doc["residual"].as_f64().unwrap() < 1e-9);
    // Units on the command line: 40 000 ft and 458.6 kt are the 747's reference condition.
    let turn = json_of(&[
        "trim",
        "-a",
        "b747",
        "--altitude",
        "40000ft",
        "--speed",
        "458.6kt",
        "--bank",
        "15deg",
        "--json",
    ]);
    assert_eq!(turn["condition"]["kind"], "turn");
    assert!((turn["state"]["phi"].as_f64().unwrap() - 15f64.to_radians()).abs() < 1e-9);
    assert!((turn["airspeed"].as_f64().unwrap() - 458.6 * 1852.0 / 3600.0).abs() < 1e-9);
}

#[test]
fn every_condition_trims_from_the_command_line() {
    for args in [
        vec!["--gamma", "2deg"],
        vec!["--turn-rate", "3deg/s"],
        vec!["--load-factor", "1.2"],
        vec!["--bank", "20", "--sideslip", "ball"],
        vec!["--pull-up-rate", "2deg/s"],
        vec!["--pull-up", "--load-factor", "1.2"],
        vec!["--roll-rate", "10deg/s"],
        vec!["--mach", "0.15"],
    ] {
        let mut all = vec![
            "trim",
            "--aircraft",
            "navion",
            "--altitude",
            "1000m",
            "--json",
        ];
        all.extend(&args);
        let doc = json_of(&all);
        assert!(doc["residual"].as_f64().unwrap() < 1e-9, "{args:?}");
    }
    let pull_up = json_of(&["trim", "--pull-up-rate", "2deg/s", "--json"]);
    assert_eq!(pull_up["instantaneous"], true);
}

#[test]
fn an_impossible_trim_says_which_limit_and_exits_non_zero() {
    sixdof()
        .args(["trim", "--aircraft", "navion", "--speed", "100m/s"])
        .assert()
        .failure()
        .stdout("")
        .stderr(
            predicate::str::contains("throttle would need")
                .and(predicate::str::contains("panicked").not()),
        );
}

#[test]
fn simulate_writes_every_column_and_a_plot() {
    let csv = temp("doublet.csv");
    let png = temp("doublet.png");
    sixdof()
        .args([
            "simulate",
            "--trim",
            "--altitude",
            "1500m",
            "--duration",
            "5s",
            "--input",
            "elevator:doublet:2deg:1s:1s",
        ])
        .arg("--csv")
        .arg(&csv)
        .arg("--plot")
        .arg(&png)
        .assert()
        .success()
        .stdout(predicate::str::contains("simulated navion for 5.00 s"));
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    for column in [
        "time",
        "u",
        "theta",
        "altitude",
        "elevator",
        "alpha",
        "beta",
        "airspeed",
        "mach",
        "dynamic_pressure",
        "load_factor",
    ] {
        assert!(
            header.split(',').any(|c| c == column),
            "{column} missing from {header}"
        );
    }
    assert_eq!(text.lines().count(), 502);
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);
}

#[test]
fn simulate_reports_the_ground() {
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
        .success()
        .stderr(predicate::str::contains("reached the ground"));
}

#[test]
fn bad_input_gets_a_clear_error() {
    let bad = temp("bad.toml");
    std::fs::write(&bad, "name = \"x\"\nsource = \"y\"\n[mass]\nmass = -1.0\n").unwrap();
    sixdof()
        .args(["trim", "--aircraft"])
        .arg(&bad)
        .assert()
        .failure()
        .stderr(
            predicate::str::contains("bad.toml:").and(predicate::str::contains("backtrace").not()),
        );
    sixdof()
        .args(["trim", "--aircraft", "concorde"])
        .assert()
        .failure()
        .stderr(predicate::str::contains(
            "no built-in aircraft named 'concorde'",
        ));
    sixdof()
        .args(["trim", "--altitude", "12parsecs"])
        .assert()
        .failure()
        .stderr(predicate::str::contains(
            "'12parsecs' is not a valid length",
        ));
    sixdof()
        .args(["simulate", "--input", "elevator:wobble:1:1"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("unknown shape"));
}

#[test]
fn linearize_json_has_the_documented_shape() {
    let doc = json_of(&["linearize", "--aircraft", "b747", "--json"]);
    assert_eq!(doc["units"], "SI");
    assert_eq!(doc["axes"], "stability");
    assert_eq!(doc["trim"]["condition"]["kind"], "wings_level");
    for key in [
        "x_u",
        "z_wdot",
        "m_q",
        "y_v",
        "l_p",
        "n_r",
        "l'_p",
        "n'_r",
        "z_alpha",
        "m_alpha_dot",
        "y_beta",
        "l_beta",
        "n_beta",
    ] {
        assert!(doc["derivatives"][key].is_number(), "derivatives.{key}");
    }
    let models = &doc["models"];
    for (name, states, inputs) in [
        (
            "longitudinal",
            vec!["u", "w", "q", "theta"],
            vec!["elevator", "throttle"],
        ),
        (
            "longitudinal_alpha",
            vec!["u", "alpha", "q", "theta"],
            vec!["elevator", "throttle"],
        ),
        (
            "lateral",
            vec!["v", "p", "r", "phi"],
            vec!["aileron", "rudder"],
        ),
        (
            "lateral_beta",
            vec!["beta", "p", "r", "phi"],
            vec!["aileron", "rudder"],
        ),
    ] {
        assert_eq!(models[name]["states"], serde_json::json!(states), "{name}");
        assert_eq!(models[name]["inputs"], serde_json::json!(inputs), "{name}");
        assert_eq!(models[name]["a"].as_array().unwrap().len(), 4);
        assert_eq!(models[name]["b"][0].as_array().unwrap().len(), 2);
    }
    assert_eq!(models["full"]["states"].as_array().unwrap().len(), 12);
    assert_eq!(
        models["full"]["inputs"],
        serde_json::json!(["elevator", "aileron", "rudder", "throttle"])
    );
    assert!(doc["coupling"]["warnings"].as_array().unwrap().is_empty());
    // The F-16 adds its engine's power state to the full model.
    let f16 = json_of(&["linearize", "--aircraft", "f16", "--xcg", "0.3", "--json"]);
    assert_eq!(
        f16["models"]["full"]["states"].as_array().unwrap().len(),
        13
    );
}

#[test]
fn linearize_takes_a_derivatives_file_and_writes_matlab_and_csv() {
    let file = temp("d.toml");
    std::fs::write(&file, "[reference]\nu0 = 235.9\n[longitudinal]\nx_u = -0.0069\nz_w = -0.313\nm_q = -0.428\nm_w = -0.0035\n[lateral]\ny_v = -0.056\nl_p = -0.43\nn_r = -0.13\nn_v = 0.0031\n").unwrap();
    let doc = json_of(&[
        "linearize",
        "--json",
        "--derivatives",
        file.to_str().unwrap(),
    ]);
    assert_eq!(doc["models"]["longitudinal"]["a"][1][2], 235.9);
    assert!(doc["models"].get("full").is_none());
    let out = sixdof()
        .args(["linearize", "--format", "matlab"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let script = String::from_utf8(out).unwrap();
    assert!(
        script.contains("sys_longitudinal = ss(A_longitudinal, B_longitudinal"),
        "{script}"
    );
    assert!(script.contains("'StateName', {'u', 'w', 'q', 'theta'}"));
    let dir = temp("csv");
    sixdof()
        .args(["linearize", "--format", "csv", "--out"])
        .arg(&dir)
        .assert()
        .success();
    let text = std::fs::read_to_string(dir.join("lateral_beta_A.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), "state,beta,p,r,phi");
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), 5);
        for cell in &cells[1..] {
            cell.parse::<f64>().expect("a number");
        }
    }
    std::fs::write(&file, "[reference]\nu0 = 235.9\n[lateral]\nl_q = 1.0\n").unwrap();
    sixdof()
        .args(["linearize", "--derivatives"])
        .arg(&file)
        .assert()
        .failure()
        .stderr(
            predicate::str::contains("d.toml:4: lateral.l_q")
                .and(predicate::str::contains("unknown field")),
        );
    sixdof()
        .args(["linearize", "--format", "csv"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("--out DIR"));
}

#[test]
fn sweep_writes_every_point_with_its_reason() {
    let csv = temp("sweep.csv");
    sixdof()
        .args([
            "sweep",
            "--aircraft",
            "navion",
            "--altitude",
            "0m..2000m:3",
            "--speed",
            "25m/s..90m/s:14",
            "--out",
        ])
        .arg(&csv)
        .assert()
        .success()
        .stdout(predicate::str::contains("swept navion over 42 points"));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let headers = reader.headers().unwrap().clone();
    assert_eq!(&headers[0], "altitude");
    assert_eq!(&headers[1], "speed");
    let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), 42);
    let status = headers.iter().position(|h| h == "status").unwrap();
    let limiting = headers.iter().position(|h| h == "limiting").unwrap();
    // The slowest speed stalls, the fastest runs out of thrust, the middle trims.
    assert_eq!(&rows[0][limiting], "alpha");
    assert_eq!(&rows[13][limiting], "throttle");
    assert_eq!(&rows[6][status], "ok");
    // --json prints one document and no progress on stderr.
    let out = sixdof()
        .args([
            "sweep",
            "--aircraft",
            "navion",
            "--speed",
            "40..70:4",
            "--json",
        ])
        .assert()
        .success()
        .stderr("")
        .get_output()
        .stdout
        .clone();
    let doc: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(doc["points"].as_array().unwrap().len(), 4);
    assert_eq!(doc["axes"][0]["name"], "speed");
    sixdof()
        .args(["sweep", "--speed", "40..70"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("START..END:COUNT"));
    sixdof()
        .args(["sweep"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("one to three ranges"));
}

#[test]
fn modes_json_has_the_documented_shape() {
    let doc = json_of(&["modes", "--aircraft", "b747", "--json"]);
    assert_eq!(doc["units"], "SI");
    let modes = doc["modes"].as_array().unwrap();
    let sp = modes
        .iter()
        .find(|m| m["name"] == "short_period" && m["model"] == "longitudinal")
        .expect("a short period in the longitudinal model");
    let e = sp["eigenvalue"].as_array().unwrap();
    assert!(e[0].as_f64().unwrap() < 0.0 && e[1].as_f64().unwrap() > 0.0);
    for key in [
        "natural_frequency",
        "damping_ratio",
        "period",
        "time_to_half",
    ] {
        assert!(sp[key].is_number(), "{key}");
    }
    assert_eq!(sp["shape"]["theta"][0], 1.0);
    for state in ["u", "w", "q", "theta"] {
        assert_eq!(
            sp["shape"][state].as_array().unwrap().len(),
            2,
            "shape.{state}"
        );
    }
    for model in [
        "longitudinal",
        "longitudinal_alpha",
        "lateral",
        "lateral_beta",
        "full",
    ] {
        assert!(modes.iter().any(|m| m["model"] == model), "{model}");
    }
    // A derivatives file has the four small-disturbance models.
    let file = temp("modes.toml");
    std::fs::write(&file, "[reference]\nu0 = 235.9\n[longitudinal]\nx_u = -0.0069\nz_w = -0.313\nm_q = -0.428\nm_w = -0.0035\nz_u = -0.09\n[lateral]\ny_v = -0.056\nl_p = -0.43\nn_r = -0.13\nn_v = 0.0031\nl_v = -0.0124\n").unwrap();
    let doc = json_of(&["modes", "--json", "--derivatives", file.to_str().unwrap()]);
    assert!(doc["modes"]
        .as_array()
        .unwrap()
        .iter()
        .all(|m| m["model"] != "full"));
}

#[test]
fn analyze_reports_everything_and_rates_the_handling() {
    sixdof().arg("analyze").assert().success().stdout(
        predicate::str::contains("trim of navion")
            .and(predicate::str::contains("dimensional derivatives"))
            .and(predicate::str::contains("modes of the longitudinal model"))
            .and(predicate::str::contains("literal approximations"))
            .and(predicate::str::contains(
                "handling qualities (MIL-F-8785C, class I, category B)",
            )),
    );
    let doc = json_of(&[
        "analyze",
        "--aircraft",
        "b747",
        "--class",
        "III",
        "--category",
        "B",
        "--json",
    ]);
    assert_eq!(doc["handling"]["class"], "III");
    assert!(doc["handling"]["criteria"].as_array().unwrap().len() >= 6);
    assert!(doc["approximations"]
        .as_array()
        .unwrap()
        .iter()
        .any(|a| a["name"] == "short_period"));
    assert!(doc["models"]["full"]["a"].is_array());
    sixdof()
        .args(["analyze", "--class", "VII"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("MIL-F-8785C class"));
}

#[test]
fn response_and_tf_compare_and_factor_the_models() {
    let csv = temp("response.csv");
    let png = temp("response.png");
    let doc = json_of(&[
        "response",
        "--altitude",
        "1500m",
        "--input",
        "elevator:doublet:0.1deg:1s:1s",
        "--duration",
        "20s",
        "--json",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert_eq!(doc["model"], "longitudinal_alpha");
    let q = doc["differences"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["state"] == "q")
        .unwrap();
    assert!(q["relative"].as_f64().unwrap() < 0.01, "{q}");
    let header = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .next()
        .unwrap()
        .to_string();
    assert!(header.starts_with("time,linear_u,nonlinear_u"), "{header}");
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);
    let tf = json_of(&["tf", "--model", "lateral", "--json"]);
    let tfs = tf["transfer_functions"].as_array().unwrap();
    assert_eq!(tfs.len(), 8);
    assert!(tfs.iter().any(|t| t["name"] == "r/rudder"));
    assert_eq!(tfs[0]["poles"].as_array().unwrap().len(), 4);
}

/// The aircraft files' example with flaps, from the test's own checkout.
const FLAPS: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../aircraft/examples/navion-flaps.toml"
);

#[test]
fn a_declared_control_is_linearized_moved_and_held() {
    // linearize --json: flaps among the full model's inputs, with its B column
    // (w row -qbar S C_L_df / m in the stability axes of the trim).
    let lin = json_of(&["linearize", "--aircraft", FLAPS, "--json"]);
    let full = &lin["models"]["full"];
    let inputs: Vec<&str> = full["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(
        inputs,
        ["elevator", "aileron", "rudder", "throttle", "flaps"]
    );
    let w = full["states"]
        .as_array()
        .unwrap()
        .iter()
        .position(|s| s == "w")
        .unwrap();
    let b_w_flaps = full["b"][w][4].as_f64().unwrap();
    let qbar = lin["trim"]["dynamic_pressure"].as_f64().unwrap();
    let expected = -qbar * 17.0942 * 0.9 / 1247.379;
    assert!(
        (b_w_flaps - expected).abs() < 1e-9 * expected.abs(),
        "{b_w_flaps}"
    );
    // simulate --input flaps:step:10deg:1s moves them.
    let csv = temp("flaps.csv");
    sixdof()
        .args([
            "simulate",
            "--aircraft",
            FLAPS,
            "--input",
            "flaps:step:10deg:1s",
        ])
        .args(["--duration", "2s", "--csv", csv.to_str().unwrap()])
        .assert()
        .success();
    assert!((last_value(&csv, "flaps") - 10f64.to_radians()).abs() < 1e-12);
    // trim --set flaps=20deg trims with them held.
    let t = json_of(&[
        "trim",
        "--aircraft",
        FLAPS,
        "--set",
        "flaps=20deg",
        "--json",
    ]);
    assert!((t["controls"]["flaps"].as_f64().unwrap() - 20f64.to_radians()).abs() < 1e-15);
    let clean = json_of(&["trim", "--aircraft", FLAPS, "--json"]);
    assert!(t["alpha"].as_f64().unwrap() < clean["alpha"].as_f64().unwrap() - 0.06);
    // What cannot be set is refused by name.
    sixdof()
        .args(["trim", "--aircraft", "navion", "--set", "flaps=20deg"])
        .assert()
        .failure()
        .stderr(predicate::str::contains(
            "navion has no control or parameter 'flaps'",
        ));
    sixdof()
        .args(["trim", "--aircraft", FLAPS, "--set", "flaps=50deg"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("outside its limits"));
    // --xcg is --set xcg.
    assert_eq!(
        json_of(&["trim", "--aircraft", "f16", "--set", "xcg=0.3", "--json"]),
        json_of(&["trim", "--aircraft", "f16", "--xcg", "0.3", "--json"])
    );
}

#[test]
fn the_survey_of_jsbsims_aircraft_is_the_one_the_docs_show() {
    // docs/jsbsim.md prints `sixdof aircraft survey $JSBSIM_ROOT` for JSBSim 1.3.3's
    // aircraft: every line of it is the command's (the root's path written as the
    // variable), so a change in what loads, trims or linearizes shows in the docs.
    let root = match std::env::var("JSBSIM_ROOT") {
        Ok(root) => root,
        Err(_) if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!("JSBSIM_ROOT is unset under CI=true: the survey needs JSBSim's aircraft files")
        }
        Err(_) => {
            eprintln!(
                "skipping the survey: JSBSIM_ROOT is unset (the directory of JSBSim's aircraft/)"
            );
            return;
        }
    };
    let out = common::stdout_of(&["aircraft", "survey", &root]).replace(&root, "$JSBSIM_ROOT");
    let docs =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/jsbsim.md"))
            .unwrap();
    let shown: Vec<&str> = docs
        .lines()
        .skip_while(|l| !l.contains("$ sixdof aircraft survey $JSBSIM_ROOT"))
        .skip(1)
        .take_while(|l| l.starts_with("    ") || l.is_empty())
        .map(|l| l.strip_prefix("    ").unwrap_or(l))
        .collect();
    let ours: Vec<&str> = out.lines().collect();
    assert_eq!(shown.join("\n").trim_end(), ours.join("\n").trim_end());
    assert!(ours[0].starts_with("60 JSBSim aircraft"), "{}", ours[0]);
}

#[test]
fn a_stick_command_input_on_a_jsbsim_aircraft_is_a_fraction_of_travel() {
    // The 737's elevator is the pilot's fcs/elevator-cmd-norm: a doublet of 0.1 is a
    // tenth of the stick, and swings alpha about 1 deg as JSBSim's does (1.19 to 3.30
    // deg in verification/jsbsim/data/flight_737.json); read as 0.1 deg it would move
    // it by a hundredth of that.
    let Ok(root) = std::env::var("JSBSIM_ROOT") else {
        assert!(
            !std::env::var("CI").is_ok_and(|v| v == "true"),
            "JSBSIM_ROOT is unset under CI=true"
        );
        eprintln!("skipping: JSBSIM_ROOT is unset");
        return;
    };
    let path = format!("{root}/aircraft/737/737.xml");
    let out = common::stdout_of(&[
        "simulate",
        "--aircraft",
        &path,
        "--earth",
        "wgs84",
        "--latitude",
        "0",
        "--longitude",
        "0",
        "--altitude",
        "30000ft",
        "--speed",
        "750ft/s",
        "--duration",
        "5s",
        "--dt",
        "0.005s",
        "--input",
        "elevator:doublet:0.1:1s:1s",
    ]);
    let alpha: Vec<f64> = out
        .lines()
        .find(|l| l.trim_start().starts_with("alpha"))
        .unwrap()
        .split_whitespace()
        .skip(2)
        .map(|x| x.parse().unwrap())
        .collect();
    let (min, max) = (alpha[2], alpha[3]);
    assert!(min < 1.3 && max > 3.2, "alpha {min} to {max} deg");
}

#[test]
fn a_jsbsim_root_gives_the_engine_files_of_an_aircraft_file_kept_elsewhere() {
    // The 737's file copied out of JSBSim's tree: its CFM56 engines are not found next
    // to it (refused at the <engine> with the folders looked in), and are with
    // --jsbsim-root; the option is refused for an aircraft that is not a JSBSim file.
    let Ok(root) = std::env::var("JSBSIM_ROOT") else {
        assert!(
            !std::env::var("CI").is_ok_and(|v| v == "true"),
            "JSBSIM_ROOT is unset under CI=true"
        );
        eprintln!("skipping: JSBSIM_ROOT is unset");
        return;
    };
    let copy = temp("elsewhere/737.xml");
    std::fs::create_dir_all(copy.parent().unwrap()).unwrap();
    std::fs::copy(format!("{root}/aircraft/737/737.xml"), &copy).unwrap();
    let copy = copy.to_str().unwrap();
    let condition = ["--altitude", "30000ft", "--speed", "750ft/s"];
    sixdof()
        .args(["trim", "--aircraft", copy])
        .args(condition)
        .assert()
        .failure()
        .stderr(predicate::str::contains(
            "737.xml:124: <engine>: file 'CFM56.xml' not found",
        ));
    sixdof()
        .args(["trim", "--aircraft", copy, "--jsbsim-root", &root])
        .args(condition)
        .assert()
        .success()
        .stdout(predicate::str::contains("throttle 0.9306"));
    sixdof()
        .args(["trim", "--aircraft", "navion", "--jsbsim-root", &root])
        .assert()
        .failure()
        .stderr(predicate::str::contains(
            "--jsbsim-root is for a JSBSim aircraft file",
        ));
}
