//! The F-16 under its autopilot and guidance laws on the command line: commands that are
//! lengths and speeds, read in the units given; the cross-track component's own check
//! data; the flat Earth refused for a vehicle that navigates by latitude and longitude.

mod common;
use common::{last_value, sixdof, stderr_of_failure, stdout_of, temp};

const AUTOPILOT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../aircraft/f16-nesc/f16-nesc-autopilot.toml"
);
const GNC: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../aircraft/f16-nesc/f16-nesc-gnc.toml"
);
const CROSS_TRACK: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../aircraft/f16-nesc/cross_track.dml"
);

#[test]
fn the_cross_track_component_passes_its_check_data() {
    let text = stdout_of(&["aircraft", "check", CROSS_TRACK]);
    assert!(text.contains("5 static shots: 5 pass, 0 miss"), "{text}");
}

/// Case 11's trim over the WGS-84 Earth with the autopilot holding 287.98158 KEAS,
/// 10 013 ft and a 45 deg course, with `extra` options.
fn autopilot_args(extra: &[&str]) -> Vec<String> {
    let mut args: Vec<String> = [
        "simulate",
        "--aircraft",
        AUTOPILOT,
        "--earth",
        "wgs84",
        "--latitude",
        "36.01916667deg",
        "--longitude",
        "-75.67444444deg",
        "--psi",
        "45deg",
        "--altitude",
        "10013ft",
        "--speed",
        "565.685424949238ft/s",
        "--trim",
        "--longitudinal-trim",
        "--set",
        "autopilot=1",
        "--set",
        "airspeed_command=287.98158kt",
        "--set",
        "altitude_command=10013ft",
        "--set",
        "course_command=45deg",
    ]
    .map(String::from)
    .to_vec();
    args.extend(extra.iter().map(|s| s.to_string()));
    args
}

#[test]
fn the_autopilot_climbs_to_the_commanded_altitude_in_the_units_given() {
    // A 100 ft step (30.48 m; a slip of units would command 100 m or 100 km): NASA's case
    // 13.1 reaches 10 113.0 ft at 60 s (sim_05); the autopilot is type 0, so it settles
    // near, not at, the command.
    let csv = temp("autopilot-climb.csv");
    let args = autopilot_args(&[
        "--input",
        "altitude_command:step:100ft:5s",
        "--duration",
        "60s",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    sixdof().args(&args).assert().success();
    let feet = last_value(&csv, "altitude") / 0.3048;
    assert!((feet - 10113.0).abs() < 1.0, "{feet} ft");
}

#[test]
fn a_command_in_the_wrong_kind_of_unit_is_refused() {
    let args = autopilot_args(&["--input", "altitude_command:step:100deg:5s"]);
    let err = stderr_of_failure(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(err.contains("'100deg' is not a valid length"), "{err}");
    let args = autopilot_args(&["--set", "airspeed_command=300ft"]);
    let err = stderr_of_failure(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(err.contains("'300ft' is not a valid speed"), "{err}");
}

#[test]
fn a_vehicle_that_navigates_by_latitude_is_refused_over_the_flat_earth() {
    for vehicle in [AUTOPILOT, GNC] {
        let err = stderr_of_failure(&["trim", "--aircraft", vehicle]);
        assert!(
            err.contains("reads the latitude and longitude, which the flat Earth has not"),
            "{err}"
        );
        let err = stderr_of_failure(&["simulate", "--aircraft", vehicle, "--untrimmed"]);
        assert!(err.contains("fly it over a round Earth"), "{err}");
    }
}

#[test]
fn command_controls_are_declared_with_their_unit_and_checked() {
    // The vehicle's component files named by their full paths, so a copy elsewhere finds
    // them.
    let dir = std::path::Path::new(AUTOPILOT).parent().unwrap();
    let base = std::fs::read_to_string(AUTOPILOT)
        .unwrap()
        .replace("file = \"", &format!("file = \"{}/", dir.display()));
    let write = |name: &str, text: &str| {
        let path = temp(name);
        std::fs::write(&path, text).unwrap();
        path
    };
    let feet = write(
        "test-feet.toml",
        &base.replace(
            r#"altitude_command = { limits = [-500, 15000], unit = "m" }"#,
            r#"altitude_command = { limits = [-500, 15000], unit = "ft" }"#,
        ),
    );
    let wide = write(
        "test-wide.toml",
        &base.replace(
            r#"course_command = { limits = [-6.283185307, 6.283185307], unit = "rad" }"#,
            r#"course_command = { limits = [-7, 7], unit = "rad" }"#,
        ),
    );
    let show = |path: &std::path::Path| {
        let out = sixdof()
            .args(["aircraft", "show"])
            .arg(path)
            .output()
            .unwrap();
        String::from_utf8(out.stderr).unwrap()
    };
    let feet_err = show(&feet);
    let wide_err = show(&wide);
    assert!(feet_err.contains("test-feet.toml:"), "{feet_err}");
    assert!(feet_err.contains("unknown variant `ft`"), "{feet_err}");
    assert!(
        wide_err.contains("course_command limits [-7, 7] rad must lie within +-2 pi (360 deg)"),
        "{wide_err}"
    );
    let text = stdout_of(&["aircraft", "show", AUTOPILOT]);
    assert!(
        text.contains("altitude_command -500.0 to 15000.0 m, held at 0.0 m in trim"),
        "{text}"
    );
    assert!(
        text.contains("airspeed_command 0.00 to 300.00 m/s"),
        "{text}"
    );
}
