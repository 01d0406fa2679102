//! Inputs that must not fool the program: each is refused with the file, line, field and
//! reason, or its result says why a figure is unavailable; nothing hangs, reads without
//! bound or prints a number that is not finite with exit 0.

use predicates::prelude::*;
use serde_json::Value;

mod common;
use common::{sixdof, temp};

/// The Navion's aircraft file, as `sixdof aircraft show navion --file` prints it.
fn navion() -> String {
    let out = sixdof()
        .args(["aircraft", "show", "navion", "--file"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    String::from_utf8(out).unwrap()
}

/// The Navion file with `find` replaced, written to `name`.
fn navion_with(name: &str, find: &str, replace: &str) -> std::path::PathBuf {
    let text = navion();
    assert!(text.contains(find), "test setup: '{find}' not in the file");
    let path = temp(name);
    std::fs::write(&path, text.replacen(find, replace, 1)).unwrap();
    path
}

/// The 1-based line of the first line of `path` containing `needle`.
fn line_of(path: &std::path::Path, needle: &str) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

/// `sixdof trim --aircraft FILE` must fail with stderr containing every part.
fn refused(path: &std::path::Path, parts: &[&str]) {
    let out = sixdof()
        .args(["trim", "--aircraft"])
        .arg(path)
        .assert()
        .failure()
        .get_output()
        .stderr
        .clone();
    let err = String::from_utf8(out).unwrap();
    for part in parts {
        assert!(err.contains(part), "'{part}' not in: {err}");
    }
}

/// `sixdof modes --derivatives FILE` must fail with stderr containing every part.
fn derivatives_refused(text: &str, parts: &[&str]) {
    // Tests run in parallel: a file of its own for each call.
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path = temp(&format!("derivatives-{k}.toml"));
    std::fs::write(&path, text).unwrap();
    let out = sixdof()
        .args(["modes", "--derivatives"])
        .arg(&path)
        .assert()
        .failure()
        .get_output()
        .stderr
        .clone();
    let err = String::from_utf8(out).unwrap();
    for part in parts {
        assert!(err.contains(part), "'{part}' not in: {err}");
    }
}

/// A derivatives file: a level jet transport (Etkin & Reid's 747 rounded).
const DERIVATIVES: &str = "[reference]\nu0 = 235.9\n\n[inertia]\nixx = 2.47e7\niyy = 4.49e7\n\
izz = 6.73e7\nixz = -2.12e6\n\n[longitudinal]\nx_u = -0.0069\nx_w = 0.0139\nz_u = -0.0899\n\
z_w = -0.313\nz_q = -1.57\nm_u = 0.00035\nm_w = -0.0035\nm_q = -0.339\n\n[lateral]\n\
y_v = -0.0558\nl_v = -0.0124\nl_p = -0.436\nl_r = 0.402\nn_v = 0.00317\nn_p = -0.0198\n\
n_r = -0.133\n";

fn json_of(args: &[&str], file: &std::path::Path) -> Value {
    let out = sixdof()
        .args(args)
        .arg(file)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(out).unwrap();
    assert!(
        !text.contains("NaN") && !text.contains("inf"),
        "a number that is not finite in: {text}"
    );
    serde_json::from_str(&text).expect("stdout is one JSON document")
}

#[test]
fn a_device_or_a_named_pipe_is_refused_without_reading_it() {
    refused(
        std::path::Path::new("/dev/zero"),
        &["/dev/zero", "not a regular file"],
    );
    let fifo = temp("pipe.toml");
    let _ = std::fs::remove_file(&fifo);
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    if made {
        // Opening a pipe with no writer waits forever: it must not be opened.
        refused(&fifo, &["pipe.toml", "not a regular file"]);
    }
}

#[test]
fn a_file_over_the_size_cap_is_refused_naming_the_cap() {
    let big = temp("big.toml");
    let mut text = navion();
    text.push_str(&format!("# {}\n", "x".repeat(17 << 20)));
    std::fs::write(&big, text).unwrap();
    refused(&big, &["big.toml", "larger than 16 MiB"]);
    let derivatives = temp("big-derivatives.toml");
    std::fs::copy(&big, &derivatives).unwrap();
    sixdof()
        .args(["modes", "--derivatives"])
        .arg(&derivatives)
        .assert()
        .failure()
        .stderr(predicate::str::contains("larger than 16 MiB"));
    let table = temp("big.csv");
    std::fs::write(&table, format!("0,0\n1,0\n#{}\n", "x".repeat(17 << 20))).unwrap();
    sixdof()
        .args(["simulate", "--duration", "1s", "--input"])
        .arg(format!("elevator:table:{}", table.display()))
        .assert()
        .failure()
        .stderr(predicate::str::contains("larger than 16 MiB"));
}

#[test]
fn an_array_with_extra_or_missing_items_is_refused() {
    let path = navion_with(
        "extra.toml",
        "alpha_range = [-0.20, 0.14]",
        "alpha_range = [-0.2, 0.14, \"junk\"]",
    );
    let line = line_of(&path, "alpha_range =");
    refused(
        &path,
        &[
            &format!("extra.toml:{line}: aero.alpha_range:"),
            "invalid type: string \"junk\", expected f64",
        ],
    );
    let path = navion_with(
        "extra.toml",
        "alpha_range = [-0.20, 0.14]",
        "alpha_range = [-0.2, 0.14, 0.3]",
    );
    refused(
        &path,
        &[
            &format!("extra.toml:{line}: aero.alpha_range:"),
            "expected an array of 2 numbers, got 3 items",
        ],
    );
    let path = navion_with(
        "short.toml",
        "position = [0.0, 0.0, 0.0]",
        "position = [0.0, 0.0]",
    );
    let line = line_of(&path, "position =");
    refused(
        &path,
        &[
            &format!("short.toml:{line}: propulsion.position:"),
            "expected an array of 3 numbers, got 2 items",
        ],
    );
}

#[test]
fn control_limits_beyond_their_physical_range_are_refused() {
    let path = navion_with(
        "throttle.toml",
        "throttle = [0.0, 1.0]",
        "throttle = [0.0, 1.5]",
    );
    let line = line_of(&path, "throttle =");
    refused(
        &path,
        &[
            &format!("throttle.toml:{line}: controls.throttle:"),
            "within 0..1",
        ],
    );
    // Degrees given by mistake for radians.
    let path = navion_with(
        "elevator.toml",
        "elevator = [-0.4363, 0.4363]",
        "elevator = [-25.0, 25.0]",
    );
    let line = line_of(&path, "elevator = [");
    refused(
        &path,
        &[
            &format!("elevator.toml:{line}: controls.elevator:"),
            "within +-pi/2 (90 deg)",
        ],
    );
}

#[test]
fn a_product_of_inertia_within_rounding_of_the_bound_is_refused() {
    // Ixx Izz = 1420.897 * 4786.037: sqrt = 2607.78...; one part in 1e12 short of it.
    let bound = (1420.897f64 * 4786.037).sqrt() * (1.0 - 1e-12);
    let path = navion_with("ixz.toml", "ixz = 0.0", &format!("ixz = {bound}"));
    let line = line_of(&path, "ixz =");
    refused(
        &path,
        &[
            &format!("ixz.toml:{line}: mass.ixz:"),
            "not positive definite",
        ],
    );
}

#[test]
fn a_missing_field_is_named_under_its_own_section() {
    let text = navion();
    let without: String = text
        .lines()
        .filter(|l| !l.starts_with("chord"))
        .map(|l| format!("{l}\n"))
        .collect();
    let path = temp("nochord.toml");
    std::fs::write(&path, without).unwrap();
    let line = line_of(&path, "[geometry]");
    refused(
        &path,
        &[
            &format!("nochord.toml:{line}: geometry.chord:"),
            "missing field `chord`",
        ],
    );
}

#[test]
fn control_characters_in_names_are_refused() {
    let path = navion_with(
        "escape.toml",
        "name = \"navion\"",
        "name = \"nav\\u001b[2Jion\"",
    );
    let line = line_of(&path, "name =");
    refused(
        &path,
        &[
            &format!("escape.toml:{line}: name:"),
            "control character U+001B",
        ],
    );
}

#[test]
fn a_derivatives_file_gets_the_rigid_body_checks() {
    // Izz larger than Ixx + Iyy: no rigid body.
    derivatives_refused(
        &DERIVATIVES.replace("izz = 6.73e7", "izz = 9.0e7"),
        &[".toml:7: inertia.izz:", "sum of the other two"],
    );
    // Inertias near the floating-point range make the primed derivatives NaN.
    derivatives_refused(
        &DERIVATIVES
            .replace("ixx = 2.47e7", "ixx = 1e300")
            .replace("izz = 6.73e7", "izz = 1e300"),
        &[".toml:5: inertia.ixx:", "must lie within"],
    );
    derivatives_refused(
        &DERIVATIVES.replace("ixz = -2.12e6", "ixz = -4.08e7"),
        &[".toml:8: inertia.ixz:", "not positive definite"],
    );
}

#[test]
fn a_derivatives_file_reference_is_bounded_by_physics() {
    // A subnormal reference speed used to spin the eigensolver forever.
    derivatives_refused(
        &DERIVATIVES.replace("u0 = 235.9", "u0 = 5e-324"),
        &[".toml:2: reference.u0:", "within 1 to 10000 m/s"],
    );
    derivatives_refused(
        &DERIVATIVES.replace("u0 = 235.9", "u0 = 235.9\ntheta0 = 2.0"),
        &[".toml:3: reference.theta0:", "+-pi/2"],
    );
    derivatives_refused(
        &DERIVATIVES.replace("u0 = 235.9", "u0 = 235.9\ng = 1e300"),
        &[".toml:3: reference.g:", "must lie within"],
    );
}

#[test]
fn an_approximation_without_its_data_says_why_instead_of_printing_nan() {
    // The Navion without its yaw table: no spiral or Dutch roll approximation can be made.
    let text: String = navion()
        .lines()
        .filter(|l| !l.starts_with("yaw "))
        .map(|l| format!("{l}\n"))
        .collect();
    let path = temp("noyaw.toml");
    std::fs::write(&path, text).unwrap();
    let doc = json_of(&["analyze", "--json", "--aircraft"], &path);
    let approximation = |name: &str| {
        doc["approximations"]
            .as_array()
            .unwrap()
            .iter()
            .find(|a| a["name"] == name)
            .unwrap_or_else(|| panic!("no {name}"))
            .clone()
    };
    for name in ["spiral", "dutch_roll_2dof", "dutch_roll_3dof"] {
        let a = approximation(name);
        assert!(
            a["unavailable"]
                .as_str()
                .unwrap()
                .contains("(the yaw table)"),
            "{a}"
        );
        assert!(a["roots"].as_array().unwrap().is_empty(), "{a}");
    }
    // The roll and pitch data are there: those approximations are made.
    assert!(approximation("roll")["unavailable"].is_null());
    assert!(approximation("short_period")["unavailable"].is_null());
    // The table says so in words.
    sixdof()
        .args(["analyze", "--aircraft"])
        .arg(&path)
        .assert()
        .success()
        .stdout(predicate::str::contains(
            "spiral                     unavailable: needs the yawing-moment derivatives",
        ));
}
