//! DAVE-ML on the command line: `aircraft check` on NASA's files and on a file that misses
//! its check data, and every command on the DAVE-ML F-16 (`f16-nesc`).

mod common;
use common::{json_of, sixdof, stderr_of_failure, stdout_of, temp};

const AERO: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../aircraft/f16-nesc/F16_aero.dml"
);
const PROP: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../aircraft/f16-nesc/F16_prop.dml"
);

#[test]
fn aircraft_check_passes_nasas_f16_files() {
    let text = stdout_of(&["aircraft", "check", AERO]);
    assert!(text.contains("16 static shots: 16 pass, 0 miss"), "{text}");
    assert!(text.contains("Mod P, 2013-10-21"), "{text}");
    let text = stdout_of(&["aircraft", "check", PROP]);
    assert!(text.contains("9 static shots: 9 pass, 0 miss"), "{text}");
    let doc = json_of(&["aircraft", "check", PROP, "--json"]);
    assert_eq!(doc["missed"], 0);
    let shot = &doc["shots"][7];
    assert_eq!(shot["name"], "middle of envelope, less than mil power");
    assert_eq!(shot["outputs"][0]["id"], "FEX");
    assert_eq!(shot["outputs"][0]["expected"], 5319.3491);
    assert_eq!(shot["outputs"][0]["tolerance"], 0.001);
}

#[test]
fn aircraft_check_exits_non_zero_on_a_miss() {
    // NASA's engine file with one expected thrust changed: 1060 lbf idle becomes 1070.
    let text = std::fs::read_to_string(PROP).unwrap();
    let first_shot = text.find("<staticShot").unwrap();
    let expected = text[first_shot..]
        .find(">1060")
        .map(|i| first_shot + i)
        .unwrap();
    let changed = format!("{}>1070{}", &text[..expected], &text[expected + 5..]);
    let path = temp("missed.dml");
    std::fs::write(&path, &changed).unwrap();
    let out = sixdof()
        .args(["aircraft", "check", path.to_str().unwrap()])
        .assert()
        .failure();
    let stdout = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        stdout.contains("MISS") && stdout.contains("<- miss"),
        "{stdout}"
    );
    assert!(
        stderr.contains("static shots miss their check data"),
        "{stderr}"
    );
}

#[test]
fn a_malformed_dml_file_is_named_with_its_line() {
    let path = temp("broken.dml");
    std::fs::write(
        &path,
        "<DAVEfunc>\n  <variableDef name=\"a\" varID=\"a\">\n</DAVEfunc>\n",
    )
    .unwrap();
    let e = stderr_of_failure(&["aircraft", "check", path.to_str().unwrap()]);
    assert!(e.contains("broken.dml:3:"), "{e}");
}

#[test]
fn every_command_runs_on_the_daveml_f16() {
    let show = stdout_of(&["aircraft", "show", "f16-nesc"]);
    for text in [
        "F16_aero.dml",
        "Mod P, 2013-10-21",
        "F16_prop.dml",
        "F16_inertia.dml",
        "xcg = 0.25",
    ] {
        assert!(show.contains(text), "{text}: {show}");
    }
    let doc = json_of(&["aircraft", "show", "f16-nesc", "--json"]);
    let lines = doc["aerodynamics"]["description"].to_string();
    assert!(
        lines.contains("F16_prop.dml") && lines.contains("Mod P"),
        "{lines}"
    );
    assert_eq!(doc["parameters"]["xcg"], 0.25);
    for condition in [
        &[][..],
        &["--bank", "30deg"],
        &["--pull-up-rate", "5deg/s"],
        &["--roll-rate", "20deg/s"],
        &["--gamma", "5deg"],
        &["--turn-rate", "3deg/s", "--sideslip", "ball"],
    ] {
        let mut args = vec!["trim", "--aircraft", "f16-nesc", "--json"];
        args.extend_from_slice(condition);
        let doc = json_of(&args);
        assert!(
            doc["residual"].as_f64().unwrap() < 1e-6,
            "{condition:?}: {doc}"
        );
    }
    let doc = json_of(&["linearize", "--aircraft", "f16-nesc", "--json"]);
    let inputs: Vec<&str> = doc["models"]["full"]["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(inputs, ["elevator", "aileron", "rudder", "throttle"]);
    for args in [
        &["modes", "--aircraft", "f16-nesc", "--json"][..],
        &["analyze", "--aircraft", "f16-nesc", "--json"],
        &["tf", "--aircraft", "f16-nesc", "--json"],
        &[
            "response",
            "--aircraft",
            "f16-nesc",
            "--input",
            "elevator:step:1deg:1s",
            "--duration",
            "5s",
            "--json",
        ],
        &[
            "sweep",
            "--aircraft",
            "f16-nesc",
            "--altitude",
            "0..10000:3",
            "--speed",
            "150..250:3",
            "--json",
        ],
    ] {
        json_of(args);
    }
    let csv = temp("f16-nesc.csv");
    sixdof()
        .args([
            "simulate",
            "--aircraft",
            "f16-nesc",
            "--duration",
            "5s",
            "--input",
            "aileron:doublet:2deg:1s:1s",
            "--csv",
            csv.to_str().unwrap(),
        ])
        .assert()
        .success();
    assert!(std::fs::read_to_string(&csv).unwrap().lines().count() > 400);
    // The CG is the inertia model's input: --xcg reaches it.
    let aft = json_of(&["trim", "--aircraft", "f16-nesc", "--xcg", "0.35", "--json"]);
    let fwd = json_of(&["trim", "--aircraft", "f16-nesc", "--json"]);
    let el = |d: &serde_json::Value| d["controls"]["elevator"].as_f64().unwrap();
    // The CG further forward needs more trailing-edge-up (negative) elevator.
    assert!(el(&fwd) < el(&aft), "forward {} aft {}", el(&fwd), el(&aft));
}

const ACTUATED: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../aircraft/examples/f16-nesc-actuator.toml"
);

/// The full model's eigenvalues `(re, im)` of `modes --json`.
fn full_roots(aircraft: &str) -> Vec<(f64, f64)> {
    let doc = json_of(&["modes", "--aircraft", aircraft, "--json"]);
    doc["modes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["model"] == "full")
        .map(|m| {
            let e = m["eigenvalue"].as_array().unwrap();
            (e[0].as_f64().unwrap(), e[1].as_f64().unwrap())
        })
        .collect()
}

#[test]
fn a_component_state_is_an_internal_state_trimmed_steady_and_a_root_of_the_full_model() {
    // An elevator actuator x' = (e - x) / tau between the elevator and NASA's F-16: at
    // the trim x = e, so the trim is the bare f16-nesc's; the airframe does not feed the
    // actuator, so the full model's A is block triangular: its roots are the airframe's
    // and -1/tau = -20.2 1/s.
    let trim = |aircraft: &str| json_of(&["trim", "--aircraft", aircraft, "--json"]);
    let (bare, actuated) = (trim("f16-nesc"), trim(ACTUATED));
    let (a, b) = (
        bare["alpha"].as_f64().unwrap(),
        actuated["alpha"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 1e-10, "alpha {a} {b}");
    let (a, b) = (
        bare["state"]["theta"].as_f64().unwrap(),
        actuated["state"]["theta"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 1e-10, "theta {a} {b}");
    // The position in the actuator's own unit, deg.
    let elevator = actuated["controls"]["elevator"].as_f64().unwrap();
    let position = actuated["state"]["actuator.position"].as_f64().unwrap();
    assert!(
        (elevator.to_degrees() - position).abs() < 1e-9,
        "{elevator} {position}"
    );
    let roots = full_roots(ACTUATED);
    assert!(roots
        .iter()
        .any(|&(re, im)| (re + 20.2).abs() < 1e-9 && im == 0.0));
    for (re, im) in full_roots("f16-nesc") {
        assert!(
            roots
                .iter()
                .any(|&(r, i)| (r - re).abs() < 1e-7 * re.abs().max(1e-3)
                    && (i - im).abs() < 1e-7 * im.abs().max(1e-3)),
            "the airframe's root {re} {im}i is not the actuated aircraft's: {roots:?}"
        );
    }
    let text = stdout_of(&["modes", "--aircraft", ACTUATED]);
    assert!(text.contains("actuator.position"), "{text}");
    // The decoupled models take the lag as following the elevator quasi-steadily (its
    // steady value, -a/b of its affine rate a + b x, is the command): the elevator's
    // derivatives are the airframe's.
    let derivatives = |aircraft: &str| {
        json_of(&["linearize", "--aircraft", aircraft, "--json"])["derivatives"].clone()
    };
    let (bare, actuated) = (derivatives("f16-nesc"), derivatives(ACTUATED));
    for key in ["x_de", "z_de", "m_de", "m_q", "z_w"] {
        let (a, b) = (bare[key].as_f64().unwrap(), actuated[key].as_f64().unwrap());
        assert!((a - b).abs() <= 1e-9 * a.abs().max(1e-6), "{key}: {a} {b}");
    }
}

#[test]
fn a_component_state_needs_a_rate_of_its_own_unit() {
    let dir = std::path::Path::new(ACTUATED).parent().unwrap();
    let text = std::fs::read_to_string(ACTUATED)
        .unwrap()
        .replace("file = \"", &format!("file = \"{}/", dir.display()))
        .replace(
            r#"states = { position = "rate" }"#,
            r#"states = { position = "command" }"#,
        );
    let path = temp("actuator-without-a-rate.toml");
    std::fs::write(&path, text).unwrap();
    let err = stderr_of_failure(&["aircraft", "show", path.to_str().unwrap()]);
    assert!(err.contains("actuator-without-a-rate.toml:"), "{err}");
    assert!(
        err.contains("command is in deg, which is not a rate of position's deg (per second)"),
        "{err}"
    );
}
