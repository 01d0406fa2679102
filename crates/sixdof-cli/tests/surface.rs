//! What a person meets at the program's surface: option values (negative, any case, not
//! finite), sweep output in the units given, output files and directories, errors in
//! words, and no option silently ignored.

use std::path::PathBuf;

use serde_json::Value;

mod common;
use common::{json_of, sixdof, stderr_of_failure, stdout_of, temp};

/// Width and height of a PNG file, px (the IHDR chunk).
fn png_size(path: &std::path::Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[1..4], b"PNG", "{}", path.display());
    let word = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
    (word(16), word(20))
}

/// A derivatives file: the Boeing 747's main derivatives.
fn derivatives_file() -> PathBuf {
    let file = temp("d.toml");
    std::fs::write(
        &file,
        "[reference]\nu0 = 235.9\n[longitudinal]\nx_u = -0.0069\nz_w = -0.313\nm_q = -0.428\n\
         m_w = -0.0035\n[lateral]\ny_v = -0.056\nl_p = -0.43\nn_r = -0.13\nn_v = 0.0031\n",
    )
    .unwrap();
    file
}

#[test]
fn negative_values_parse_for_every_quantity_option() {
    let doc = json_of(&["trim", "--altitude", "-100m", "--json"]);
    assert_eq!(doc["state"]["altitude"], -100.0);
    let doc = json_of(&["trim", "--gamma", "-3deg", "--json"]);
    let gamma = doc["flight_path_angle"].as_f64().unwrap();
    assert!((gamma + 3f64.to_radians()).abs() < 1e-9, "{gamma}");
    let doc = json_of(&["trim", "--bank", "-30deg", "--json"]);
    let phi = doc["state"]["phi"].as_f64().unwrap();
    assert!((phi + 30f64.to_radians()).abs() < 1e-6, "{phi}");
    // A negative value where none makes sense is refused for what it is, not as a flag.
    let err = stderr_of_failure(&["trim", "--speed", "-50m/s"]);
    assert!(!err.contains("unexpected argument"), "{err}");
    let out = stdout_of(&["sweep", "--aircraft", "b747", "--gamma", "-1deg..1deg:3"]);
    assert!(out.contains("gamma -1..1 deg (3)"), "{out}");
}

#[test]
fn unit_suffixes_are_read_in_any_case() {
    let doc = json_of(&["trim", "--speed", "120KT", "--altitude", "1000FT", "--json"]);
    let airspeed = doc["airspeed"].as_f64().unwrap();
    assert!(
        (airspeed - 120.0 * 1852.0 / 3600.0).abs() < 1e-9,
        "{airspeed}"
    );
    assert!((doc["state"]["altitude"].as_f64().unwrap() - 304.8).abs() < 1e-9);
    let doc = json_of(&["trim", "--gamma", "2DEG", "--json"]);
    let gamma = doc["flight_path_angle"].as_f64().unwrap();
    assert!((gamma - 2f64.to_radians()).abs() < 1e-9);
}

#[test]
fn numbers_that_are_not_finite_are_refused_as_such() {
    for args in [
        &["simulate", "--throttle", "nan"][..],
        &["simulate", "--throttle", "inf"],
        &["trim", "--mach", "nan"],
        &["trim", "--altitude", "inf"],
        &["trim", "--load-factor", "nan"],
        &["sweep", "--speed", "nan..60:3"],
    ] {
        let err = stderr_of_failure(args);
        assert!(err.contains("not a finite"), "{args:?}: {err}");
    }
}

#[test]
fn a_range_with_three_dots_is_refused_with_the_reason() {
    let err = stderr_of_failure(&["sweep", "--speed", "40m/s...60m/s:3"]);
    assert!(err.contains("two dots, not three"), "{err}");
}

#[test]
fn sweep_grids_read_in_the_units_given_and_round() {
    let csv = temp("mach.csv");
    let out = sixdof()
        .args([
            "sweep",
            "--aircraft",
            "b747",
            "--mach",
            "0.2..0.8:13",
            "--altitude",
            "40000ft",
            "--out",
        ])
        .arg(&csv)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let out = String::from_utf8(out).unwrap();
    assert!(
        out.contains("mach 0.2..0.8 (13); altitude 40000 ft"),
        "{out}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let grid: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(grid[0], "0.2");
    assert_eq!(grid[2], "0.3");
    assert_eq!(grid[12], "0.8");
    // Angles: the summary in degrees as given, the columns in radians.
    let doc = json_of(&[
        "sweep",
        "--aircraft",
        "b747",
        "--gamma",
        "-3deg..3deg:7",
        "--json",
    ]);
    let axis = &doc["axes"][0];
    assert_eq!(axis["given_unit"], "deg");
    assert_eq!(axis["given_values"][1], -2.0);
    assert_eq!(axis["unit"], "rad");
    let g = axis["values"][1].as_f64().unwrap();
    assert!((g + 2f64.to_radians()).abs() < 1e-15, "{g}");
    let out = stdout_of(&["sweep", "--aircraft", "b747", "--gamma", "-3deg..3deg:7"]);
    assert!(out.contains("gamma -3..3 deg (7)"), "{out}");
}

#[test]
fn sweep_records_the_cg_and_the_atmosphere() {
    let args = [
        "sweep",
        "--aircraft",
        "f16",
        "--xcg",
        "0.3",
        "--atmosphere",
        "stevens-lewis",
        "--speed",
        "150m/s..200m/s:3",
    ];
    let out = stdout_of(&args);
    assert!(
        out.contains("xcg 0.3") && out.contains("atmosphere Stevens & Lewis"),
        "{out}"
    );
    let mut json = args.to_vec();
    json.push("--json");
    let doc = json_of(&json);
    assert_eq!(doc["xcg"], 0.3);
    assert_eq!(doc["atmosphere"], "stevens-lewis");
    assert_eq!(doc["points"].as_array().unwrap().len(), 3);
    let doc = json_of(&[
        "sweep",
        "--aircraft",
        "navion",
        "--speed",
        "40..60:3",
        "--json",
    ]);
    assert_eq!(doc["xcg"], Value::Null);
    assert_eq!(doc["atmosphere"], "us1976");
}

#[test]
fn a_sweeps_json_file_and_stdout_are_the_same_document() {
    let file = temp("sweep.json");
    let args = ["sweep", "--aircraft", "navion", "--speed", "30..90:7"];
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let doc = json_of(&with_json);
    sixdof()
        .args(args)
        .arg("--out")
        .arg(&file)
        .assert()
        .success();
    let written: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    assert_eq!(doc, written);
    let points = doc["points"].as_array().unwrap();
    assert_eq!(points.len(), 7);
    assert_eq!(points[0]["status"], "limit");
    assert_eq!(points[0]["limiting"], "alpha");
    assert!(points[3]["result"]["alpha"].is_number());
}

#[test]
fn a_sweep_that_would_not_fit_in_memory_is_refused_with_the_estimate() {
    // Lines along speed, the first axis: the grid is held whole.
    let err = stderr_of_failure(&[
        "sweep",
        "--speed",
        "40..70:100000",
        "--gamma",
        "-1..1:100000",
    ]);
    assert!(
        err.contains("would hold about")
            && err.contains("TB in memory")
            && err.contains("available"),
        "{err}"
    );
    // --plot keeps the whole grid.
    let dir = temp("huge-maps");
    let err = stderr_of_failure(&[
        "sweep",
        "--altitude",
        "0..1000:100000",
        "--speed",
        "40..70:100000",
        "--plot",
        dir.to_str().unwrap(),
    ]);
    assert!(err.contains("leave out --plot"), "{err}");
    assert!(!dir.exists());
}

#[test]
fn a_one_quantity_sweep_is_drawn_as_lines() {
    let dir = temp("lines");
    sixdof()
        .args([
            "sweep",
            "--aircraft",
            "navion",
            "--speed",
            "30..90:13",
            "--plot",
        ])
        .arg(&dir)
        .assert()
        .success();
    // A line plot of one panel, 1000 x 600 px; the maps of a two-axis sweep are 1200 x 800.
    assert_eq!(png_size(&dir.join("alpha.png")), (1000, 600));
    assert_eq!(png_size(&dir.join("phugoid_damping.png")), (1000, 600));
    assert!(dir.join("trim.png").exists());
}

#[test]
fn output_directories_are_created_for_every_command() {
    let root = temp("made");
    let _ = std::fs::remove_dir_all(&root);
    let path = |p: &str| root.join(p).to_str().unwrap().to_string();
    let runs: Vec<Vec<String>> = vec![
        vec![
            "simulate".into(),
            "--duration".into(),
            "1s".into(),
            "--csv".into(),
            path("a/s.csv"),
            "--plot".into(),
            path("b/s.png"),
        ],
        vec![
            "response".into(),
            "--altitude".into(),
            "1500m".into(),
            "--input".into(),
            "elevator:step:0.5deg:0.5s".into(),
            "--duration".into(),
            "2s".into(),
            "--csv".into(),
            path("c/r.csv"),
            "--plot".into(),
            path("d/r.png"),
        ],
        vec![
            "sweep".into(),
            "--speed".into(),
            "40..60:3".into(),
            "--out".into(),
            path("e/w.csv"),
            "--plot".into(),
            path("f/maps"),
        ],
        vec!["linearize".into(), "--out".into(), path("g/m.m")],
        vec![
            "linearize".into(),
            "--format".into(),
            "csv".into(),
            "--out".into(),
            path("h/dir"),
        ],
        vec!["modes".into(), "--plot".into(), path("i/roots.png")],
        vec!["analyze".into(), "--plot".into(), path("j/roots.png")],
    ];
    for args in &runs {
        sixdof().args(args).assert().success();
    }
    for made in [
        "a/s.csv",
        "b/s.png",
        "c/r.csv",
        "d/r.png",
        "e/w.csv",
        "f/maps/alpha.png",
        "g/m.m",
        "h/dir/longitudinal_A.csv",
        "i/roots.png",
        "j/roots.png",
    ] {
        assert!(root.join(made).exists(), "{made}");
    }
}

#[test]
fn file_errors_say_where_and_why_once() {
    let blocker = temp("blocker");
    std::fs::write(&blocker, "a file, not a directory").unwrap();
    let inside = |p: &str| blocker.join(p).to_str().unwrap().to_string();
    for args in [
        vec![
            "simulate".to_string(),
            "--duration".into(),
            "1s".into(),
            "--plot".into(),
            inside("s.png"),
        ],
        vec![
            "simulate".to_string(),
            "--duration".into(),
            "1s".into(),
            "--csv".into(),
            inside("s.csv"),
        ],
        vec![
            "sweep".to_string(),
            "--speed".into(),
            "40..60:3".into(),
            "--out".into(),
            inside("w.csv"),
        ],
        vec!["linearize".to_string(), "--out".into(), inside("m.m")],
    ] {
        let out = sixdof().args(&args).assert().failure();
        let err = String::from_utf8(out.get_output().stderr.clone()).unwrap();
        assert!(
            err.contains(&blocker.display().to_string()),
            "{args:?}: {err}"
        );
        // The system's reason, once ("Not a directory (os error 20)" on Linux).
        assert_eq!(err.matches("os error").count(), 1, "{args:?}: {err}");
        assert!(
            !err.contains("Drawing backend") && !err.contains("Io("),
            "{err}"
        );
    }
}

#[test]
fn aircraft_list_and_show_take_json() {
    let doc = json_of(&["aircraft", "list", "--json"]);
    let list = doc["aircraft"].as_array().unwrap();
    let names: Vec<&str> = list.iter().map(|a| a["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["navion", "b747", "aerosonde", "f16-nesc", "f16"]);
    assert!(list[0]["description"].as_str().unwrap().contains("Navion"));
    let navion = json_of(&["aircraft", "show", "navion", "--json"]);
    assert_eq!(navion["units"], "SI");
    // W 2750 lb.
    let mass = navion["mass"]["mass"].as_f64().unwrap();
    assert!(
        (mass * 9.80665 / 4.448_221_615_260_5 - 2750.0).abs() < 1.0,
        "{mass}"
    );
    assert_eq!(navion["aerodynamics"]["kind"], "derivatives");
    assert!(navion["aerodynamics"]["pitch"]["q"].as_f64().unwrap() < 0.0);
    let f16 = json_of(&["aircraft", "show", "f16", "--json"]);
    assert_eq!(f16["aerodynamics"]["xcg"], 0.35);
    assert_eq!(f16["atmosphere"], "us1976");
    let text = stdout_of(&["aircraft", "show", "f16"]);
    assert!(
        text.contains("atmosphere: US 1976") && !text.contains("Us1976"),
        "{text}"
    );
}

#[test]
fn input_help_lists_every_shape_with_its_arguments() {
    for command in ["simulate", "response"] {
        let help = stdout_of(&[command, "--help"]);
        for shape in [
            "step:AMPLITUDE:START",
            "pulse:AMPLITUDE:START:WIDTH",
            "doublet:AMPLITUDE:START:WIDTH",
            "ramp:AMPLITUDE:START:DURATION",
            "sine:AMPLITUDE:PERIOD[:START]",
            "table:FILE",
        ] {
            assert!(help.contains(shape), "{command}: {shape}\n{help}");
        }
    }
}

#[test]
fn linearize_out_takes_its_format_from_the_extension() {
    let m = temp("lin.m");
    sixdof()
        .arg("linearize")
        .arg("--out")
        .arg(&m)
        .assert()
        .success();
    let script = std::fs::read_to_string(&m).unwrap();
    assert!(script.contains("sys_longitudinal = ss("), "{script}");
    let j = temp("lin.JSON");
    sixdof()
        .arg("linearize")
        .arg("--out")
        .arg(&j)
        .assert()
        .success();
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&j).unwrap()).unwrap();
    assert_eq!(doc["units"], "SI");
    let c = temp("lin.csv");
    sixdof()
        .args(["linearize", "--derivatives"])
        .arg(derivatives_file())
        .arg("--out")
        .arg(&c)
        .assert()
        .success();
    let text = std::fs::read_to_string(&c).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("model,matrix,row,column,value"));
    // A[w, u] of the longitudinal model is z_u (0 here); A[u, u] is x_u.
    assert!(text.contains("\nlongitudinal,A,u,u,-0.0069\n"), "{text}");
    assert!(text.contains("\nlongitudinal,A,q,w,-0.0035\n"), "{text}");
    let err = stderr_of_failure(&["linearize", "--out", "models.txt"]);
    assert!(err.contains("cannot tell the format"), "{err}");
    let err = stderr_of_failure(&["linearize", "--json", "--out", "models.m"]);
    assert!(err.contains(".json"), "{err}");
}

#[test]
fn condition_options_with_derivatives_are_refused_by_name() {
    let file = derivatives_file();
    let file = file.to_str().unwrap();
    for command in ["linearize", "tf", "modes"] {
        for (option, value) in [
            ("--altitude", "3000m"),
            ("--speed", "100m/s"),
            ("--gamma", "0"),
            ("--bank", "30deg"),
            ("--aircraft", "b747"),
            ("--xcg", "0.3"),
        ] {
            let err = stderr_of_failure(&[command, "--derivatives", file, option, value]);
            assert!(err.contains(option), "{command} {option}: {err}");
        }
        sixdof()
            .args([command, "--derivatives", file])
            .assert()
            .success();
    }
    let err = stderr_of_failure(&["linearize", "--derivatives", file, "--axes", "body"]);
    assert!(err.contains("--axes"), "{err}");
}

#[test]
fn output_reads_as_english() {
    let out = stdout_of(&["simulate", "--untrimmed", "--duration", "1s"]);
    assert!(out.contains("(101 samples, RK4"), "{out}");
    assert!(out.contains("from an untrimmed start"), "{out}");
    let out = stdout_of(&["simulate", "--trim", "--duration", "1s"]);
    assert!(out.contains("from a trimmed"), "{out}");
}
