//! `simulate --scenario FILE` on the real program: a scenario flies exactly the command
//! line it spells (paths taken from the file's folder), options beside it replace the
//! file's, and a file with a mistake is refused with its line.

mod common;
use common::{sixdof, stderr_of_failure, temp};

use std::path::{Path, PathBuf};

/// The project's folder of example aircraft.
fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../aircraft/examples")
}

/// Writes a file in this run's scratch folder `dir` and returns its path.
fn write(dir: &str, name: &str, text: &str) -> PathBuf {
    let path = temp(dir).join(name);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(&path, text).unwrap();
    path
}

fn run(args: &[&str]) {
    sixdof().args(args).assert().success();
}

#[test]
fn a_scenario_flies_the_command_line_it_spells() {
    // A trimmed navion, kicked in pitch and given an elevator doublet from a table file
    // beside the scenario; the CSVs of the two runs are the same bytes.
    let table = "time,elevator (deg)\n0,0\n1,2\n2,-2\n3,0\n";
    write("same", "stick.csv", table);
    let scenario = write(
        "same",
        "doublet.toml",
        r#"# The navion's short period, excited twice
[vehicle]
aircraft = "navion"

[world]
wind = "270deg@5m/s"

[initial]
altitude = "1500m"
speed = 60
q = "2deg/s"

[inputs]
input = ["elevator:table:stick.csv", "rudder:pulse:1deg:0.5s:0.5s"]

[run]
duration = "4s"
dt = 0.02

[output]
csv = "scenario.csv"
"#,
    );
    let by_hand = temp("same").join("command-line.csv");
    run(&["simulate", "--scenario", scenario.to_str().unwrap()]);
    run(&[
        "simulate",
        "--aircraft",
        "navion",
        "--wind",
        "270deg@5m/s",
        "--altitude",
        "1500m",
        "--speed",
        "60",
        "--q",
        "2deg/s",
        "--input",
        &format!(
            "elevator:table:{}",
            temp("same").join("stick.csv").display()
        ),
        "--input",
        "rudder:pulse:1deg:0.5s:0.5s",
        "--duration",
        "4s",
        "--dt",
        "0.02",
        "--csv",
        by_hand.to_str().unwrap(),
    ]);
    let from_file = std::fs::read(temp("same").join("scenario.csv")).unwrap();
    assert!(from_file.len() > 1000, "the scenario wrote its history");
    assert_eq!(from_file, std::fs::read(&by_hand).unwrap());
}

#[test]
fn an_aircraft_file_is_found_beside_the_scenario_and_options_beside_it_win() {
    // A sphere dropped from rest: the file asks for 10 s, the command line for 1 s; the
    // command line's --csv replaces the file's.
    let sphere = std::fs::read_to_string(examples().join("sphere.toml")).unwrap();
    write("beside", "ball.toml", &sphere);
    let scenario = write(
        "beside",
        "drop.toml",
        "[vehicle]\naircraft = \"ball.toml\"\n[initial]\naltitude = \"1000m\"\nspeed = 0\n\
         [run]\nduration = \"10s\"\ndt = \"0.01s\"\n[output]\ncsv = \"file.csv\"\n",
    );
    let csv = temp("beside").join("given.csv");
    run(&[
        "simulate",
        &format!("--scenario={}", scenario.display()),
        "--duration",
        "1s",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let last = text.lines().last().unwrap();
    assert!(last.starts_with("1,"), "the run ends at 1 s: {last}");
    assert!(!temp("beside").join("file.csv").exists());
    // Dropped from rest without drag: h = 1000 m - g t^2 / 2 at t = 1 s.
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let column = header.iter().position(|c| *c == "altitude").unwrap();
    let altitude: f64 = last.split(',').nth(column).unwrap().parse().unwrap();
    assert!(
        (altitude - (1000.0 - 9.80665 / 2.0)).abs() < 1e-6,
        "{altitude}"
    );
}

#[test]
fn mistakes_in_a_scenario_are_refused_with_their_line() {
    let cases = [
        (
            "[world]\np = \"3deg/s\"\n",
            "2: [world] has no key `p` (it belongs in [initial])",
        ),
        (
            "[initial]\n\nq = \"abc\"\n",
            "3: q: 'abc' is not a valid angular rate",
        ),
        (
            "[run]\nmethod = \"euler\"\n",
            "2: method: invalid value 'euler'",
        ),
        ("duration = \"1s\"\n", "1: `duration` is outside a section"),
        (
            "[weather]\nwind = \"1\"\n",
            "1: no section [weather]; the sections are [vehicle]",
        ),
        (
            "[run]\nduration = [\"1s\"]\n",
            "2: duration: takes one value, not a list",
        ),
        (
            "[initial]\ntrim = \"yes\"\n",
            "2: trim: a flag takes true or false",
        ),
        (
            "[initial]\nnorth = { m = 1 }\n",
            "2: north: takes a text such as",
        ),
        ("[run]\nduration = \"1s\"\nfoo=\n", "3: "),
        ("[initial]\naltitude = \"high\"\n", "2: altitude: "),
    ];
    for (i, (text, expected)) in cases.iter().enumerate() {
        let file = write("mistakes", &format!("case{i}.toml"), text);
        let name = file.display().to_string();
        let error = stderr_of_failure(&["simulate", "--scenario", &name]);
        assert!(
            error.contains(&format!("{name}:{expected}")),
            "{text:?}: {error}"
        );
    }
    let error = stderr_of_failure(&["simulate", "--scenario", "/nonexistent/case.toml"]);
    assert!(
        error.contains("cannot read the scenario /nonexistent/case.toml"),
        "{error}"
    );
    let error = stderr_of_failure(&["simulate", "--scenario"]);
    assert!(
        error.contains("--scenario takes the path of a scenario file"),
        "{error}"
    );
}
