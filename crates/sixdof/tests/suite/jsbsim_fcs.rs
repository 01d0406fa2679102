//! JSBSim's flight control systems and systems compiled into the vehicle's graph,
//! checked against JSBSim 1.3.3 (`verification/jsbsim/record_fcs.py`, data
//! `verification/jsbsim/data/fcs_*.csv`) and for bad input. The aircraft files come
//! from `JSBSIM_ROOT`; without it the checks say that they skip, except under `CI=true`.

use std::path::{Path, PathBuf};

use sixdof::jsbsim::Airframe;
use sixdof::units::{FOOT, POUND_FORCE, SLUG};

use super::jsbsim::root;

fn airframe(name: &str) -> Option<Airframe> {
    let root = root()?;
    Some(Airframe::read(&root.join("aircraft").join(name).join(format!("{name}.xml"))).unwrap())
}

/// The recorded `fcs_NAME.csv`: columns and rows.
fn record(name: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    read_csv(&verification().join(format!("data/fcs_{name}.csv")))
}

/// The graph inputs from JSBSim's recorded flight quantities (SI) and pilot commands.
fn flight_input(name: &str, v: &dyn Fn(&str) -> f64) -> Option<f64> {
    let ft = FOOT;
    Some(match name {
        "alpha" => v("aero/alpha-rad"),
        "beta" => v("aero/beta-rad"),
        "qbar" => v("aero/qbar-psf") * POUND_FORCE / (ft * ft),
        "airspeed" => v("velocities/vt-fps") * ft,
        "mach" => v("velocities/mach"),
        "p" => v("velocities/p-aero-rad_sec"),
        "q" => v("velocities/q-aero-rad_sec"),
        "r" => v("velocities/r-aero-rad_sec"),
        "altitude" => v("position/h-sl-ft") * ft,
        "density" => v("atmosphere/rho-slugs_ft3") * SLUG / (ft * ft * ft),
        "speed_of_sound" => v("atmosphere/a-fps") * ft,
        "phi" => v("attitude/phi-rad"),
        "theta" => v("attitude/theta-rad"),
        "psi" => v("attitude/psi-rad"),
        _ => {
            let cmd = sixdof::jsbsim::namespace::COMMANDS
                .iter()
                .find(|c| c.control == name)?;
            v(cmd.property)
        }
    })
}

/// Every component output of `name`'s flight control system, with the flight frozen and
/// the dynamic components at rest, equals JSBSim's after 40 s at rest (1e-9 relative).
fn static_check(name: &str) {
    let Some(a) = airframe(name) else { return };
    let v = a.vehicle.as_ref().expect("a flight control system");
    let (columns, rows) = record(name);
    let g = &v.graph;
    let mut w = g.workspace::<f64>();
    let mut compared = 0;
    for row in &rows {
        let at = |c: &str| {
            row[columns
                .iter()
                .position(|x| x == c)
                .unwrap_or_else(|| panic!("no column {c}"))]
        };
        let mut x: Vec<f64> = g
            .inputs()
            .iter()
            .map(|n| {
                // A command the record does not hold (the mixture an engine reads) is at
                // its setting.
                let unrecorded = sixdof::jsbsim::namespace::COMMANDS
                    .iter()
                    .find(|c| c.control == n && !columns.iter().any(|x| x == c.property));
                if let Some(c) = unrecorded {
                    return c.setting;
                }
                flight_input(n, &at)
                    .or_else(|| v.parameters.iter().find(|(p, _)| p == n).map(|(_, x)| *x))
                    // What sixdof does not compute (a refused component) is JSBSim's.
                    .or_else(|| {
                        let k = columns.iter().position(|c| c == n)?;
                        v.unavailable.contains(n).then(|| row[k])
                    })
                    .unwrap_or(0.0)
            })
            .collect();
        // The loads' accelerations the system reads (a state one step late) are JSBSim's:
        // the loads are the aerodynamics' and engines' checks.
        let loads_read =
            |d: &&sixdof::jsbsim::fcs::Dynamic| d.state.name.starts_with("accelerations/");
        for d in v.dynamics.iter().filter(loads_read) {
            x[g.input(&d.state.input).unwrap()] = at(&d.state.name);
        }
        // The states at rest: each at its steady value, repeated down the chains; an
        // integral has no unique rest: it holds JSBSim's history (the f16's PIDs
        // integrate in the first steps after run_ic, before the airspeed their trigger
        // reads is computed), so it is taken from JSBSim's output, affine in it.
        for _ in 0..3 {
            for _ in 0..=v.dynamics.len() {
                g.eval(&x, &mut w);
                for d in v
                    .dynamics
                    .iter()
                    .filter(|d| !d.state.name.ends_with("/integral"))
                    .filter(|d| !d.state.name.starts_with("propulsion/"))
                    // The engines' states are the engine checks'.
                    .filter(|d| !d.state.name.starts_with("propulsion/"))
                    .filter(|d| !loads_read(d))
                {
                    let k = g.input(&d.state.input).unwrap();
                    x[k] = w.value(g.index(&d.steady).unwrap());
                }
            }
            for d in v
                .dynamics
                .iter()
                .filter(|d| d.state.name.ends_with("/integral"))
            {
                let pid = d.state.name.trim_end_matches("/integral");
                let Some(theirs) = columns.iter().position(|c| c == pid).map(|k| row[k]) else {
                    continue;
                };
                g.eval(&x, &mut w);
                let k = g.input(&d.state.input).unwrap();
                x[k] += theirs - w.value(g.index(pid).unwrap());
            }
        }
        g.eval(&x, &mut w);
        for d in v
            .dynamics
            .iter()
            .filter(|d| !d.state.name.ends_with("/integral"))
            // The engines' states are the engine checks'.
            .filter(|d| !d.state.name.starts_with("propulsion/"))
            .filter(|d| !loads_read(d))
        {
            let rate = w.value(g.index(&d.state.derivative).unwrap());
            assert!(
                rate.abs() < 1e-9,
                "{name}: {} at rest moves at {rate}",
                d.state.name
            );
        }
        for (property, _) in &v.components {
            let Some(k) = columns.iter().position(|c| c == property) else {
                continue;
            };
            let theirs = row[k];
            let ours = w.value(g.index(property).unwrap());
            assert!(
                (ours - theirs).abs() <= 1e-9 * theirs.abs() + 1e-12,
                "{name}: {property}: sixdof {ours}, JSBSim {theirs}"
            );
            compared += 1;
        }
    }
    eprintln!("{name}: {compared} component values equal JSBSim's");
    // Every component JSBSim recorded is compared, at every state.
    let recorded = v
        .components
        .iter()
        .filter(|(p, _)| columns.contains(p))
        .count();
    assert!(recorded >= 8, "{recorded}");
    assert_eq!(compared, recorded * rows.len());
}

#[test]
fn boeing_737_flight_control_matches_jsbsim() {
    static_check("737");
}

#[test]
fn t38_flight_control_matches_jsbsim() {
    static_check("T38");
}

/// The f16's flight control system: what it reads that sixdof has not (calibrated
/// airspeed, ground speed, the pilot's load factors, weight on wheels) is refused and
/// taken from JSBSim's record; everything computed from it and from the rest equals
/// JSBSim's.
#[test]
fn f16_flight_control_matches_jsbsim() {
    static_check("f16");
}

#[test]
fn pa28_flight_control_matches_jsbsim() {
    static_check("pa28");
}

/// The recorded CSV at `path`: columns and rows.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.starts_with("# JSBSim 1.3.3,"), "{}", path.display());
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let columns = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (columns, rows)
}

fn verification() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../verification/jsbsim")
}

/// One of each dynamic component (`verification/jsbsim/fcs_test`), driven by steps and
/// doublets of the pilot's commands with the flight frozen: sixdof's states integrated
/// (RK4 at JSBSim's step, the commands held over each step) against JSBSim's discrete
/// components at dt = 1/120 s. The tolerance of each is what the discretization
/// allows (JSBSim's Tustin filters take the mean of this and the last step's input, so
/// on a step `D` of the input a filter of pole `c` is off by `D c dt / 2`, decaying; a
/// rate limit `r` reaches its input in one step where the continuous form makes the
/// last `r dt` as a lag; a rectangular integral is off by `k D dt` per step `D`):
///
/// ```text
/// lag, washout, sensor lag (pole c)   D c dt        lead-lag (pole c4/c3)   D (c4/c3) dt
/// second order (w_n)                  2 D w_n dt    integrator (c1)          sum|D| c1 dt
/// kinematic, rate-limited actuator    r dt          actuator with lag c      D c dt + r dt
/// pid: kp (its input's error) + ki sum|D| dt + kd (the input's rate change)
/// ```
///
/// with `D` the largest step of the input (2 for a doublet from 1 to -1).
#[test]
fn every_dynamic_component_follows_jsbsim_in_time() {
    let path = verification().join("fcs_test/aircraft/fcs-test/fcs-test.xml");
    let a = Airframe::read(&path).unwrap();
    let v = a.vehicle.as_ref().expect("a flight control system");
    assert!(v.unavailable.is_empty(), "{:?}", a.refusals);
    let (columns, rows) = read_csv(&verification().join("data/fcs_dynamic.csv"));
    let col = |c: &str| columns.iter().position(|x| x == c).unwrap();
    let g = &v.graph;
    let dt = 1.0 / 120.0;
    let mut w = g.workspace::<f64>();
    // Inputs: the flight (frozen: 150 ft/s at 5000 ft) and the commands of a row.
    let inputs = |row: &[f64], states: &[f64]| -> Vec<f64> {
        g.inputs()
            .iter()
            .map(|n| {
                if let Some(k) = v.dynamics.iter().position(|d| &d.state.input == n) {
                    return states[k];
                }
                let cmd = sixdof::jsbsim::namespace::COMMANDS
                    .iter()
                    .find(|c| c.control == n);
                match cmd {
                    Some(c) => columns
                        .iter()
                        .position(|x| x == c.property)
                        .map_or(0.0, |k| row[k]),
                    None => 0.0,
                }
            })
            .collect()
    };
    let state = |name: &str| {
        v.dynamics
            .iter()
            .position(|d| d.state.name == name)
            .unwrap()
    };
    let first = &rows[0];
    let y0 = |c: &str| first[col(c)];
    let mut x = vec![0.0; v.dynamics.len()];
    // Each state from JSBSim's first output (the inverse of the component's output).
    x[state("fcs/elevator-actuator")] = y0("fcs/elevator-actuator");
    x[state("fcs/aileron-actuator")] = y0("fcs/aileron-actuator") - 0.01;
    x[state("fcs/flap-control")] = y0("fcs/flap-control");
    x[state("fcs/rudder-lag")] = y0("fcs/rudder-lag");
    x[state("fcs/rudder-washout")] = y0("fcs/rudder-cmd-norm") - y0("fcs/rudder-washout");
    x[state("fcs/rudder-lead-lag")] = y0("fcs/rudder-lead-lag") - 0.5 * y0("fcs/rudder-cmd-norm");
    x[state("fcs/trim-integrator")] = y0("fcs/trim-integrator");
    let u_pid = y0("fcs/aileron-actuator");
    x[state("fcs/roll-pid/integral")] = y0("fcs/roll-pid") - 0.5 * u_pid;
    x[state("fcs/roll-pid/previous")] = u_pid;
    x[state("fcs/rudder-sensor")] = y0("fcs/rudder-sensor") - 0.02;
    let rates = |row: &[f64], s: &[f64], w: &mut sixdof::graph::Workspace<f64>| -> Vec<f64> {
        g.eval(&inputs(row, s), w);
        v.dynamics
            .iter()
            .map(|d| w.value(g.index(&d.state.derivative).unwrap()))
            .collect()
    };
    let dtc = dt;
    let tolerance: Vec<(&str, f64)> = vec![
        ("fcs/elevator-actuator", 1.5 * 20.0 * dtc + 2.0 * dtc),
        ("fcs/aileron-actuator", 3.0 * dtc),
        ("fcs/flap-control", 20.0 * dtc),
        ("fcs/rudder-lag", 2.0 * 5.0 * dtc),
        ("fcs/rudder-washout", 2.0 * 2.0 * dtc),
        ("fcs/rudder-lead-lag", 2.0 * 8.0 * dtc),
        ("fcs/rudder-second-order", 2.0 * 2.0 * 5.0 * dtc),
        ("fcs/trim-integrator", (0.25 + 0.75 + 0.75) * 0.5 * dtc),
        (
            "fcs/roll-pid",
            0.5 * 3.0 * dtc + 0.2 * 3.0 * dtc + 0.01 * (1.5 + 3.0),
        ),
        ("fcs/rudder-sensor", 2.0 * 8.0 * dtc),
    ];
    let mut worst = vec![0.0f64; tolerance.len()];
    for row in &rows[1..] {
        // The commands of a row were applied before JSBSim's step to it: held over it.
        let k1 = rates(row, &x, &mut w);
        let x2: Vec<f64> = x.iter().zip(&k1).map(|(a, b)| a + 0.5 * dt * b).collect();
        let k2 = rates(row, &x2, &mut w);
        let x3: Vec<f64> = x.iter().zip(&k2).map(|(a, b)| a + 0.5 * dt * b).collect();
        let k3 = rates(row, &x3, &mut w);
        let x4: Vec<f64> = x.iter().zip(&k3).map(|(a, b)| a + dt * b).collect();
        let k4 = rates(row, &x4, &mut w);
        for j in 0..x.len() {
            x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        g.eval(&inputs(row, &x), &mut w);
        for (i, (name, tol)) in tolerance.iter().enumerate() {
            let ours = w.value(g.index(name).unwrap());
            let theirs = row[col(name)];
            let e = (ours - theirs).abs();
            assert!(
                e <= *tol,
                "{name} at {:.4} s: sixdof {ours}, JSBSim {theirs} (tolerance {tol})",
                row[0]
            );
            worst[i] = worst[i].max(e / tol);
        }
    }
    for ((name, _), w) in tolerance.iter().zip(&worst) {
        eprintln!("{name}: the largest error is {w:.2} of the tolerance");
    }
}

/// A body with `fcs` before its aerodynamics, whose lift reads `lift` (a property).
fn body(fcs: &str, lift: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<fdm_config name="body" version="2.0">
  <metrics>
    <wingarea unit="FT2"> 100 </wingarea> <wingspan unit="FT"> 30 </wingspan>
    <chord unit="FT"> 4 </chord>
    <location name="AERORP" unit="IN"> <x> 100 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 1000 </ixx> <iyy unit="SLUG*FT2"> 1500 </iyy>
    <izz unit="SLUG*FT2"> 2400 </izz> <emptywt unit="LBS"> 1000 </emptywt>
    <location name="CG" unit="IN"> <x> 100 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
{fcs}
  <aerodynamics>
    <axis name="LIFT"> <function name="aero/force/lift">
      <product> <property>aero/qbar-psf</property> <property>{lift}</property> </product>
    </function> </axis>
  </aerodynamics>
</fdm_config>
"#
    )
}

fn line_of(text: &str, needle: &str) -> u32 {
    1 + text[..text.find(needle).unwrap()].matches('\n').count() as u32
}

/// The first refusal, shown.
fn refusal(text: &str, file: &str) -> String {
    let a = Airframe::parse(text, file).unwrap();
    a.refusals
        .first()
        .map(|e| e.to_string())
        .unwrap_or_default()
}

#[test]
fn a_loop_without_a_state_between_is_refused_with_the_file_and_line() {
    let fcs = r#"<flight_control name="loop"> <channel name="c">
      <summer name="fcs/a"> <input>fcs/elevator-cmd-norm</input> <input>fcs/b</input> </summer>
      <pure_gain name="fcs/b"> <input>fcs/a</input> <gain>0.5</gain> </pure_gain>
    </channel> </flight_control>"#;
    let text = body(fcs, "fcs/b");
    let e = refusal(&text, "loop.xml");
    let lines = [line_of(&text, "<summer"), line_of(&text, "<pure_gain")];
    assert!(
        lines
            .iter()
            .any(|l| e.starts_with(&format!("loop.xml:{l}:"))),
        "{e}"
    );
    assert!(e.contains("loop with no state between"), "{e}");
    // With a lag between, the loop is a state's feedback: read. Steady: a = u + b,
    // b = 0.5 a, so a = 2 u and b = u.
    let lagged = fcs.replace(
        r#"<pure_gain name="fcs/b"> <input>fcs/a</input> <gain>0.5</gain> </pure_gain>"#,
        r#"<lag_filter name="fcs/b-lag"> <input>fcs/a</input> <c1>4</c1> </lag_filter>
           <pure_gain name="fcs/b"> <input>fcs/b-lag</input> <gain>0.5</gain> </pure_gain>"#,
    );
    let a = Airframe::parse(&body(&lagged, "fcs/b"), "loop.xml").unwrap();
    assert!(a.refusals.is_empty(), "{:?}", a.refusals);
    let v = a.vehicle.as_ref().unwrap();
    let g = &v.graph;
    let mut w = g.workspace::<f64>();
    let mut x: Vec<f64> = g
        .inputs()
        .iter()
        .map(|n| if n == "elevator" { 0.3 } else { 0.0 })
        .collect();
    // The state b-lag = a = 2 u = 0.6 is where its rate 4 (a - x) vanishes.
    let k = g.input("fcs/b-lag#state").unwrap();
    x[k] = 0.6;
    g.eval(&x, &mut w);
    let rate = w.value(g.index("fcs/b-lag#rate").unwrap());
    assert!(rate.abs() < 1e-15, "{rate}");
    assert!((w.value(g.index("fcs/b").unwrap()) - 0.3).abs() < 1e-15);
}

#[test]
fn an_unknown_property_a_missing_system_file_and_a_bad_table_are_refused_with_the_file_and_line() {
    let unknown = r#"<flight_control name="f"> <channel name="c">
      <pure_gain name="fcs/g"> <input>fcs/nothing-sets-this</input> <gain>2</gain> </pure_gain>
    </channel> </flight_control>"#;
    let text = body(unknown, "fcs/g");
    let e = refusal(&text, "u.xml");
    let line = line_of(&text, "<input>fcs/nothing-sets-this");
    assert!(e.starts_with(&format!("u.xml:{line}: <input>")), "{e}");
    assert!(e.contains("a property no component defines"), "{e}");

    let missing = r#"<system file="no-such-system"/>"#;
    let text = body(missing, "aero/qbar-psf");
    let e = refusal(&text, "/nowhere/m.xml");
    let line = line_of(&text, "<system file");
    assert!(
        e.starts_with(&format!("/nowhere/m.xml:{line}: <system>")),
        "{e}"
    );
    assert!(e.contains("'no-such-system' is missing"), "{e}");

    let table = r#"<flight_control name="f"> <channel name="c">
      <scheduled_gain name="fcs/s"> <input>fcs/elevator-cmd-norm</input>
        <table> <independentVar>velocities/mach</independentVar>
          <tableData>
            0.0 1.0
            0.5 0.8 0.1
          </tableData> </table>
      </scheduled_gain>
    </channel> </flight_control>"#;
    let text = body(table, "fcs/s");
    let e = refusal(&text, "t.xml");
    let line = line_of(&text, "0.5 0.8 0.1");
    assert!(e.starts_with(&format!("t.xml:{line}:")), "{e}");
    assert!(e.contains("a breakpoint and a value"), "{e}");
}

#[test]
fn a_refused_component_that_changes_no_force_is_a_note_and_one_that_does_is_refused() {
    // A component sixdof does not read, and one reading a property nothing defines, each
    // feeding a gain that nothing the forces need reads (as an autopilot's guidance).
    let fcs = r#"<flight_control name="f"> <channel name="c">
      <waypoint_heading name="guidance/wp-heading-rad" unit="RAD">
        <target_latitude unit="RAD"> 0.1 </target_latitude>
        <target_longitude unit="RAD"> 0.2 </target_longitude>
        <source_latitude unit="RAD"> position/lat-geod-rad </source_latitude>
        <source_longitude unit="RAD"> position/long-gc-rad </source_longitude>
      </waypoint_heading>
      <pure_gain name="fcs/g"> <input>fcs/nothing-sets-this</input> <gain>2</gain> </pure_gain>
      <summer name="fcs/unused"> <input>guidance/wp-heading-rad</input> <input>fcs/g</input> </summer>
      <pure_gain name="fcs/lift"> <input>fcs/elevator-cmd-norm</input> <gain>0.5</gain> </pure_gain>
    </channel> </flight_control>"#;
    let text = body(fcs, "fcs/lift");
    let a = Airframe::parse(&text, "n.xml").unwrap();
    assert!(a.refusals.is_empty(), "{:?}", a.refusals);
    for needle in ["<waypoint_heading", "<input>fcs/nothing-sets-this"] {
        let place = format!("n.xml:{}:", line_of(&text, needle));
        assert!(
            a.notes
                .iter()
                .any(|n| n.starts_with(&place) && n.contains("changes no force or moment")),
            "{place} {:?}",
            a.notes
        );
    }
    assert!(a.aircraft().is_ok());
    // Once the lift reads what they feed, each stands in the way, at its own line.
    let a = Airframe::parse(&body(fcs, "fcs/unused"), "n.xml").unwrap();
    let shown: Vec<String> = a.refusals.iter().map(|e| e.to_string()).collect();
    assert_eq!(shown.len(), 2, "{shown:?}");
    assert!(
        shown[0].contains("<waypoint_heading> is not read"),
        "{}",
        shown[0]
    );
    assert!(shown[1].contains("a property no component defines"));
    assert!(a.aircraft().is_err());
}

#[test]
fn a_system_file_is_found_in_the_systems_folder_and_its_errors_name_it() {
    let dir = std::env::temp_dir().join(format!("sixdof-fcs-{}", std::process::id()));
    // A directory left by an earlier run with the same process id holds its files.
    let _ = std::fs::remove_dir_all(&dir);
    let plane = dir.join("aircraft/plane");
    std::fs::create_dir_all(&plane).unwrap();
    std::fs::create_dir_all(dir.join("systems")).unwrap();
    let good = r#"<system name="gain">
  <property value="0.25"> systems/k </property>
  <channel name="c">
    <fcs_function name="systems/lift-factor">
      <function> <product> <property>systems/k</property> <property>fcs/flap-cmd-norm</property> </product> </function>
    </fcs_function>
  </channel>
</system>"#;
    std::fs::write(dir.join("systems/gain.xml"), good).unwrap();
    let text = body(r#"<system file="gain"/>"#, "systems/lift-factor");
    std::fs::write(plane.join("plane.xml"), &text).unwrap();
    let a = Airframe::read(&plane.join("plane.xml")).unwrap();
    assert!(a.refusals.is_empty(), "{:?}", a.refusals);
    let v = a.vehicle.as_ref().unwrap();
    // The declared property is a parameter at its value; the flap command a control.
    assert_eq!(v.parameters, vec![("systems/k".to_string(), 0.25)]);
    assert!(v.commands.iter().any(|c| c.control == "flap"));
    let aircraft = a.aircraft().unwrap();
    assert!(aircraft.controls.get("flap").is_ok());
    // An error in the system file names that file and its line.
    let bad = good
        .replace("<fcs_function", "<gyro_sensor")
        .replace("</fcs_function>", "</gyro_sensor>");
    std::fs::write(dir.join("systems/gain.xml"), &bad).unwrap();
    let a = Airframe::read(&plane.join("plane.xml")).unwrap();
    let e = a.refusals.first().unwrap().to_string();
    let line = line_of(&bad, "<gyro_sensor");
    assert!(e.contains(&format!("gain.xml:{line}: <gyro_sensor")), "{e}");
    assert!(e.contains("not a flight control component"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_switch_takes_the_first_test_that_holds() {
    // Hand-computed: mach > 0.5 AND alpha > 0.1 rad gives 3; else qbar-psf < 100 OR the
    // nested (flap >= 0.5 AND flap <= 0.5) gives the elevator command; else 1.
    let fcs = r#"<flight_control name="f"> <channel name="c">
      <switch name="fcs/sw">
        <default value="1"/>
        <test logic="AND" value="3">
          velocities/mach gt 0.5
          aero/alpha-rad &gt; 0.1
        </test>
        <test logic="OR" value="fcs/elevator-cmd-norm">
          aero/qbar-psf lt 100
          <test logic="AND"> fcs/flap-cmd-norm ge 0.5
            fcs/flap-cmd-norm LE 0.5 </test>
        </test>
      </switch>
    </channel> </flight_control>"#;
    let a = Airframe::parse(&body(fcs, "fcs/sw"), "s.xml").unwrap();
    assert!(a.refusals.is_empty(), "{:?}", a.refusals);
    let v = a.vehicle.as_ref().unwrap();
    let g = &v.graph;
    let mut w = g.workspace::<f64>();
    let psf = POUND_FORCE / (FOOT * FOOT);
    let at =
        |mach: f64, alpha: f64, qbar_psf: f64, flap: f64, w: &mut sixdof::graph::Workspace<f64>| {
            let x: Vec<f64> = g
                .inputs()
                .iter()
                .map(|n| match n.as_str() {
                    "mach" => mach,
                    "alpha" => alpha,
                    "qbar" => qbar_psf * psf,
                    "flap" => flap,
                    "elevator" => -0.4,
                    _ => 0.0,
                })
                .collect();
            g.eval(&x, w);
            w.value(g.index("fcs/sw").unwrap())
        };
    assert_eq!(at(0.6, 0.2, 500.0, 0.0, &mut w), 3.0);
    assert_eq!(at(0.6, 0.05, 500.0, 0.0, &mut w), 1.0);
    assert_eq!(at(0.4, 0.2, 50.0, 0.0, &mut w), -0.4);
    assert_eq!(at(0.4, 0.2, 500.0, 0.5, &mut w), -0.4);
    assert_eq!(at(0.4, 0.2, 500.0, 0.6, &mut w), 1.0);
}

#[test]
fn the_chosen_aircraft_read_their_systems_or_name_what_is_refused() {
    let Some(_) = root() else { return };
    for name in ["737", "f16", "c172x", "B747", "A320", "T38", "c310", "pa28"] {
        let a = airframe(name).unwrap();
        let v = a
            .vehicle
            .as_ref()
            .unwrap_or_else(|| panic!("{name}: {:?}", a.refusals));
        eprintln!(
            "{name}: {} components, {} states; controls {}",
            v.components.len(),
            v.dynamics.len(),
            v.commands
                .iter()
                .map(|c| c.control)
                .collect::<Vec<_>>()
                .join(" ")
        );
        for r in &a.refusals {
            let shown = r.to_string();
            assert!(shown.contains(".xml:"), "{shown}");
            eprintln!("  refused: {}", shown.rsplit('/').next().unwrap_or(&shown));
        }
    }
    // The 737's systems read only what sixdof has: what stands in its way is its engines.
    let a = airframe("737").unwrap();
    assert!(a.vehicle.as_ref().unwrap().unavailable.is_empty());
    assert!(a
        .refusals
        .iter()
        .all(|r| r.to_string().contains("engines are not read")));
}

#[test]
fn fgfcs_ties_a_surface_s_forms_and_the_throttle_position_to_its_command() {
    // A component sets the elevator in degrees; the aerodynamics read radians and the
    // magnitude; the throttle position no component sets is the command.
    let fcs = r#"<flight_control name="f"> <channel name="c">
      <aerosurface_scale name="fcs/elevator-control">
        <input>fcs/elevator-cmd-norm</input>
        <range> <min>-20</min> <max>10</max> </range>
        <output>fcs/elevator-pos-deg</output>
      </aerosurface_scale>
      <fcs_function name="fcs/check">
        <function> <sum>
          <property>fcs/elevator-pos-rad</property>
          <product> <value>1000</value> <property>fcs/mag-elevator-pos-rad</property> </product>
          <product> <value>1e6</value> <property>fcs/throttle-pos-norm[1]</property> </product>
        </sum> </function>
      </fcs_function>
    </channel> </flight_control>"#;
    let a = Airframe::parse(&body(fcs, "fcs/check"), "t.xml").unwrap();
    assert!(a.refusals.is_empty(), "{:?}", a.refusals);
    let v = a.vehicle.as_ref().unwrap();
    let g = &v.graph;
    let mut w = g.workspace::<f64>();
    let x: Vec<f64> = g
        .inputs()
        .iter()
        .map(|n| match n.as_str() {
            "elevator" => -0.5,
            "throttle" => 0.25,
            _ => 0.0,
        })
        .collect();
    g.eval(&x, &mut w);
    // -0.5 of the -20 deg side: -10 deg = -0.174533 rad, magnitude 0.174533.
    let rad = (-10.0f64).to_radians();
    let expected = rad + 1000.0 * rad.abs() + 1e6 * 0.25;
    let got = w.value(g.index("fcs/check").unwrap());
    assert!((got - expected).abs() < 1e-9, "{got} vs {expected}");
}

/// The c172x's `<angle>` to the selected heading (`systems/GNCUtilities.xml`) against
/// JSBSim's at 40 headings (`verification/jsbsim/record_guidance.py`). The waypoint's
/// heading, refused, is an input here, at JSBSim's value; the c172x's navigation sensor
/// reads the heading with a bias of 0.003 rad, so the heading input is the recorded
/// one less that.
#[test]
fn the_angle_component_gives_jsbsims_angle_to_the_selected_heading() {
    let Some(a) = airframe("c172x") else { return };
    assert!(a.refusals[0]
        .to_string()
        .contains("<waypoint_heading> is not read"));
    let v = a.vehicle.as_ref().unwrap();
    let g = &v.graph;
    let (columns, rows) = read_csv(&verification().join("data/guidance_c172x.csv"));
    let col = |name: &str| columns.iter().position(|c| c == name).unwrap();
    let mut w = g.workspace::<f64>();
    let mut signs = [0, 0];
    for row in &rows {
        let mut x = vec![0.0; g.inputs().len()];
        let mut set = |input: &str, value: f64| x[g.input(input).unwrap()] = value;
        set("psi", row[col("navigation/actual-heading-rad")] - 0.003);
        for p in [
            "guidance/wp-heading-rad",
            "guidance/specified-heading-rad",
            "guidance/heading-selector-switch",
        ] {
            set(p, row[col(p)]);
        }
        g.eval(&x, &mut w);
        let name = "guidance/angle-to-heading-rad";
        let ours = w.value(g.index(name).unwrap());
        let theirs = row[col(name)];
        assert!(
            (ours - theirs).abs() < 1e-12,
            "{ours} against JSBSim's {theirs}"
        );
        signs[usize::from(theirs > 0.0)] += 1;
    }
    // Both turning directions are among the cases.
    assert!(signs[0] > 5 && signs[1] > 5, "{signs:?}");
}

#[test]
fn a_lag_s_coefficient_may_be_a_property_and_an_fcs_function_scales_its_input() {
    // c1 = ap/c1, declared 4: the lag's rate is 4 (u - x). The fcs_function's value,
    // 3, times its input u.
    let fcs = r#"<system name="s">
      <property value="4"> ap/c1 </property>
      <channel name="c">
      <lag_filter name="fcs/l"> <input>fcs/elevator-cmd-norm</input> <c1> ap/c1 </c1> </lag_filter>
      <fcs_function name="fcs/f"> <input>fcs/elevator-cmd-norm</input>
        <function> <value> 3 </value> </function> </fcs_function>
      <summer name="fcs/lift"> <input>fcs/l</input> <input>fcs/f</input> </summer>
    </channel> </system>"#;
    let a = Airframe::parse(&body(fcs, "fcs/lift"), "c1.xml").unwrap();
    assert!(a.refusals.is_empty(), "{:?}", a.refusals);
    let g = &a.vehicle.as_ref().unwrap().graph;
    let mut w = g.workspace::<f64>();
    let mut x: Vec<f64> = g
        .inputs()
        .iter()
        .map(|n| match n.as_str() {
            "elevator" => 0.5,
            "ap/c1" => 4.0,
            _ => 0.0,
        })
        .collect();
    x[g.input("fcs/l#state").unwrap()] = 0.2;
    g.eval(&x, &mut w);
    let rate = w.value(g.index("fcs/l#rate").unwrap());
    assert!((rate - 4.0 * (0.5 - 0.2)).abs() < 1e-15, "{rate}");
    assert!((w.value(g.index("fcs/f").unwrap()) - 1.5).abs() < 1e-15);
    // A lead-lag's coefficient may not be one: refused at its line.
    let lead = fcs.replace("lag_filter", "lead_lag_filter").replace(
        "<c1> ap/c1 </c1>",
        "<c1> ap/c1 </c1> <c2> 1 </c2> <c3> 1 </c3> <c4> 1 </c4>",
    );
    let text = body(&lead, "fcs/lift");
    let e = refusal(&text, "c1.xml");
    assert!(
        e.starts_with(&format!("c1.xml:{}:", line_of(&text, "<c1> ap/c1"))),
        "{e}"
    );
    assert!(e.contains("coefficient c1 given by a property"), "{e}");
}
