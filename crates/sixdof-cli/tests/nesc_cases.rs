//! NASA's 6-DOF check cases 1, 3 to 10, 11, 12, 13.1, 13.2, 13.4 and 15
//! (NASA/TM-2015-218675), run from their scenario files in `verification/nesc/` on the
//! real program and compared with NASA's simulations by the spread rule of `nesc/mod.rs`,
//! at the final time and at every time of the thinned data along the run (0.5 s; 0.1 s
//! for the autopilot cases 13.x and 15).

mod common;
mod nesc;

use common::{sixdof, temp};
use nesc::{compare, consensus, misses, verification_dir, Check, Reference, Table};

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
    compare(&Reference::of_case(case), consensus(case), &run(case))
}

fn assert_case(case: &str) {
    assert_case_with_known_misses(case, &[]);
}

/// [`assert_case`] for a case with misses that are known and reported in
/// docs/verification.md, `(quantity, time)`: exactly those miss, so a new miss fails and
/// so does a known one that no longer does (the list is then to be shortened).
fn assert_case_with_known_misses(case: &str, known: &[(&str, f64)]) {
    let checks = checks(case);
    let is_known = |c: &Check| {
        known
            .iter()
            .any(|(q, t)| *q == c.quantity && (c.time - t).abs() < 1e-9)
    };
    for (q, t) in known {
        assert!(
            checks
                .iter()
                .any(|c| c.quantity == *q && (c.time - t).abs() < 1e-9 && !c.pass()),
            "case {case}: the known miss of {q} at {t} s no longer misses"
        );
    }
    let checks: Vec<Check> = checks.into_iter().filter(|c| !is_known(c)).collect();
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

#[test]
fn case_13p1_subsonic_f16_altitude_change_under_its_autopilot() {
    assert_case("13p1");
}

#[test]
fn case_13p2_subsonic_f16_airspeed_change_under_its_autopilot() {
    assert_case("13p2");
}

/// The roll rate 0.3 s into the roll-in to 30 deg of bank, 98.8 deg/s, lies 3.9 deg/s
/// below NASA's two simulations, which are 0.7 deg/s apart there and up to 18 deg/s apart
/// within the roll-in (their transients are slightly out of step in time).
#[test]
fn case_13p4_subsonic_f16_lateral_side_step_under_its_autopilot() {
    assert_case_with_known_misses("13p4", &[("bodyAngularRateWrtEi_deg_s_Roll", 20.3)]);
}

/// The vertical velocity at 180 s, 1.37e-7 ft/s, lies 3e-8 ft/s below NASA's two
/// simulations, which happen to be 1.7e-9 ft/s apart at that instant (and up to 0.06
/// ft/s apart along the run).
#[test]
fn case_15_f16_circling_the_north_pole_under_its_guidance_law() {
    assert_case_with_known_misses("15", &[("feVelocity_ft_s_Z", 180.0)]);
}
