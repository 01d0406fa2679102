//! NASA's 6-DOF check cases 1, 3 to 10, 11 and 12 (NASA/TM-2015-218675), run from their
//! scenario files in `verification/nesc/` on the real program and compared with NASA's
//! simulations by the spread rule of `nesc/mod.rs`, at the final time and every 0.5 s
//! along the run.

mod common;
mod nesc;

use common::{sixdof, temp};
use nesc::{compare, misses, verification_dir, Check, Reference, Table};

/// The consensus simulations of each case (NESC README, section 6): all but those it
/// leaves out, and why.
pub const CASES: [(&str, &[&str]); 11] = [
    (
        "01",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    // sim_02's attitude propagation differs from all others from the first step.
    ("03", &["sim_01", "sim_04", "sim_05", "sim_06"]),
    // sim_02 uses 32.174 ft/s^2 (R/r)^2 gravitation and starts with V_N = 0.01 ft/s.
    ("04", &["sim_04", "sim_05", "sim_06"]),
    ("05", &["sim_04", "sim_05", "sim_06"]),
    (
        "06",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    (
        "07",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    (
        "08",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    (
        "09",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    (
        "10",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    // sim_02 trimmed with a 0.17 deg bank (and its F-16 rates are not inertial).
    ("11", &["sim_04", "sim_05"]),
    ("12", &["sim_04", "sim_05"]),
];

/// sixdof's time history of a case, from its scenario file.
fn run(case: &str) -> Table {
    let scenario = verification_dir().join(format!("case{case}.toml"));
    let csv = temp(&format!("case{case}.csv"));
    sixdof()
        .args(["simulate", "--scenario"])
        .arg(&scenario)
        .arg("--csv")
        .arg(&csv)
        .assert()
        .success();
    Table::read(&csv)
}

fn checks(case: &str) -> Vec<Check> {
    let consensus = CASES.iter().find(|(c, _)| *c == case).unwrap().1;
    compare(&Reference::of_case(case), consensus, &run(case))
}

fn assert_case(case: &str) {
    let checks = checks(case);
    assert!(
        checks.len() > 300,
        "case {case}: only {} checks",
        checks.len()
    );
    let missed = misses(&checks);
    assert!(
        missed.is_empty(),
        "case {case}: {} of {} checks miss:\n{}",
        missed.len(),
        checks.len(),
        missed.join("\n")
    );
}

#[test]
fn case_01_dropped_sphere_without_drag() {
    assert_case("01");
}

#[test]
fn case_03_tumbling_brick_with_rate_damping() {
    assert_case("03");
}

#[test]
fn case_04_dropped_sphere_over_a_round_non_rotating_earth() {
    assert_case("04");
}

#[test]
fn case_05_dropped_sphere_over_a_round_rotating_earth() {
    assert_case("05");
}

#[test]
fn case_06_dropped_sphere_over_the_wgs84_earth() {
    assert_case("06");
}

#[test]
fn case_07_dropped_sphere_in_a_steady_wind() {
    assert_case("07");
}

#[test]
fn case_08_dropped_sphere_in_a_wind_shear() {
    assert_case("08");
}

#[test]
fn case_09_cannonball_eastward_along_the_equator() {
    assert_case("09");
}

#[test]
fn case_10_cannonball_northward_along_the_prime_meridian() {
    assert_case("10");
}

#[test]
fn case_11_subsonic_f16_trimmed_across_the_earth() {
    assert_case("11");
}

#[test]
fn case_12_supersonic_f16_trimmed_across_the_earth() {
    assert_case("12");
}
