//! The JSBSim reader against JSBSim itself: for each aircraft, the body-axis
//! aerodynamic forces and moments about the CG at 200 recorded states, and the mass
//! properties, equal what JSBSim 1.3.3 computed from the same file
//! (`verification/jsbsim/record.py` recorded them in `verification/jsbsim/data/`).
//!
//! The aircraft files are JSBSim's, found through `JSBSIM_ROOT` (the directory holding
//! `aircraft/`, as `jsbsim.get_default_root_dir()` of the PyPI package gives it).
//! Without it the checks say that they skip, except under `CI=true`, where that fails.
//!
//! Tolerance: 1e-6 of each JSBSim value, with an absolute floor of 1e-6 of the force
//! scale `qbar S` (forces) or `qbar S b` (moments) at that state: a component near zero
//! is the difference of terms of that size, and its relative error says nothing.

use std::collections::HashMap;
use std::path::PathBuf;

use sixdof::aircraft::{FlightState, ForceModel};
use sixdof::jsbsim::{Airframe, JsbsimError};
use sixdof::state::Controls;
use sixdof::units::{DEGREE, FOOT, POUND_FORCE, SLUG, SLUG_FT2};

const RELATIVE: f64 = 1e-6;

/// JSBSim's root directory, or `None` (with a message) to skip.
pub(super) fn root() -> Option<PathBuf> {
    match std::env::var_os("JSBSIM_ROOT") {
        Some(dir) => Some(PathBuf::from(dir)),
        None if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!("JSBSIM_ROOT is unset under CI=true: the JSBSim checks need JSBSim's aircraft files")
        }
        None => {
            eprintln!("skipping the JSBSim checks: JSBSIM_ROOT is unset (the directory of JSBSim's aircraft/)");
            None
        }
    }
}

struct Record {
    mass: HashMap<String, f64>,
    columns: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Record {
    fn read(name: &str) -> Self {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../verification/jsbsim/data")
            .join(format!("{name}.csv"));
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.starts_with("# JSBSim 1.3.3,"), "{}", path.display());
        let mut mass = HashMap::new();
        let mut lines = text.lines();
        let mut columns = Vec::new();
        for line in lines.by_ref() {
            if let Some(rest) = line.strip_prefix("# ") {
                if let Some((k, v)) = rest.split_once(" = ") {
                    mass.insert(k.to_string(), v.parse().unwrap());
                }
            } else {
                columns = line.split(',').map(str::to_string).collect();
                break;
            }
        }
        let rows = lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        Self {
            mass,
            columns,
            rows,
        }
    }

    fn get(&self, row: &[f64], column: &str) -> Option<f64> {
        self.columns
            .iter()
            .position(|c| c == column)
            .map(|i| row[i])
    }

    fn at(&self, row: &[f64], column: &str) -> f64 {
        self.get(row, column)
            .unwrap_or_else(|| panic!("no column {column}"))
    }
}

/// JSBSim's position of a control's surface: sixdof's control from the recorded
/// properties (JSBSim's left aileron is minus sixdof's right one).
fn control(record: &Record, row: &[f64], name: &str) -> f64 {
    let candidates: &[(&str, f64)] = match name {
        "elevator" => &[
            ("fcs/elevator-pos-rad", 1.0),
            ("fcs/elevator-pos-deg", DEGREE),
        ],
        "aileron" => &[
            ("fcs/left-aileron-pos-rad", -1.0),
            ("fcs/left-aileron-pos-deg", -DEGREE),
        ],
        "rudder" => &[("fcs/rudder-pos-rad", 1.0), ("fcs/rudder-pos-deg", DEGREE)],
        "flap" => &[("fcs/flap-pos-deg", DEGREE), ("fcs/flap-pos-rad", 1.0)],
        "speedbrake" => &[
            ("fcs/speedbrake-pos-rad", 1.0),
            ("fcs/speedbrake-pos-deg", DEGREE),
        ],
        "spoiler" => &[
            ("fcs/spoiler-pos-rad", 1.0),
            ("fcs/spoiler-pos-deg", DEGREE),
        ],
        "gear" => &[("gear/gear-pos-norm", 1.0)],
        "elevator_norm" => &[("fcs/elevator-pos-norm", 1.0)],
        "flap_norm" => &[("fcs/flap-pos-norm", 1.0)],
        "speedbrake_norm" => &[("fcs/speedbrake-pos-norm", 1.0)],
        "spoiler_norm" => &[("fcs/spoiler-pos-norm", 1.0)],
        other => panic!("no recorded property for control {other}"),
    };
    candidates
        .iter()
        .find_map(|(p, f)| record.get(row, p).map(|x| x * f))
        .unwrap_or_else(|| panic!("no recorded position of {name}"))
}

/// Checks `ours` against `theirs`; returns the error as a fraction of the tolerance.
fn close(what: &str, ours: f64, theirs: f64, floor: f64) -> f64 {
    let tolerance = RELATIVE * theirs.abs() + floor;
    let used = (ours - theirs).abs() / tolerance;
    assert!(
        (ours - theirs).abs() <= tolerance,
        "{what}: sixdof {ours}, JSBSim {theirs} (tolerance {tolerance:e})"
    );
    used
}

/// The mass properties and the 200 states of `name`.
fn check(name: &str) {
    let Some(root) = root() else { return };
    let path = root.join("aircraft").join(name).join(format!("{name}.xml"));
    let airframe = Airframe::read(&path).unwrap();
    let record = Record::read(name);
    // Mass properties; the inertia matrix J = integral of (|r|^2 1 - r r^T) dm.
    let m = |k: &str| record.mass[k];
    let t = &airframe.total;
    close("mass", t.mass / SLUG, m("inertia/mass-slugs"), 0.0);
    let inch = FOOT / 12.0;
    let span = airframe.metrics.span / inch;
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        close(
            &format!("cg {axis}"),
            t.cg[k] / inch,
            m(&format!("inertia/cg-{axis}-in")),
            1e-9 * span,
        );
    }
    let scale = t.inertia[0][0].max(t.inertia[1][1]).max(t.inertia[2][2]) / SLUG_FT2;
    // JSBSim reports the products in its file convention: ixy = -J12, ixz = J13, iyz = -J23.
    for (i, j, sign, k) in [
        (0, 0, 1.0, "ixx"),
        (1, 1, 1.0, "iyy"),
        (2, 2, 1.0, "izz"),
        (0, 1, -1.0, "ixy"),
        (0, 2, 1.0, "ixz"),
        (1, 2, -1.0, "iyz"),
    ] {
        let theirs = m(&format!("inertia/{k}-slugs_ft2"));
        close(k, sign * t.inertia[i][j] / SLUG_FT2, theirs, 1e-9 * scale);
    }
    let mut aero = airframe.aerodynamics().unwrap();
    let geometry = sixdof::aircraft::Geometry {
        wing_area: airframe.metrics.wing_area,
        span: airframe.metrics.span,
        chord: airframe.metrics.chord,
    };
    let set = airframe.control_set();
    assert_eq!(record.rows.len(), 200);
    let mut worst: f64 = 0.0;
    for (n, row) in record.rows.iter().enumerate() {
        let v = |c: &str| record.at(row, c);
        let airspeed = v("velocities/vt-fps") * FOOT;
        let flight = FlightState {
            airspeed,
            alpha: v("aero/alpha-rad"),
            beta: v("aero/beta-rad"),
            omega: [
                v("velocities/p-aero-rad_sec"),
                v("velocities/q-aero-rad_sec"),
                v("velocities/r-aero-rad_sec"),
            ],
            altitude: v("position/h-agl-ft") * FOOT,
            density: v("atmosphere/rho-slugs_ft3") * SLUG / (FOOT * FOOT * FOOT),
            speed_of_sound: airspeed / v("velocities/mach"),
            dynamic_pressure: v("aero/qbar-psf") * POUND_FORCE / (FOOT * FOOT),
            attitude: [v("attitude/phi-rad"), v("attitude/theta-rad"), 0.0],
            place: sixdof::aircraft::Place::zero(),
        };
        let mut controls = Controls::<f64>::zero();
        for s in &airframe.surfaces {
            let slot = set.get(s.control).unwrap().slot();
            controls.set_slot(slot, control(&record, row, s.control));
        }
        for x in &airframe.external {
            aero.set_parameter(&x.property, v(&x.property)).unwrap();
        }
        let loads = aero.loads(&geometry, &flight, &controls, &[]);
        let alpha_dot = v("aero/alphadot-rad_sec");
        let qs = flight.dynamic_pressure * geometry.wing_area;
        let names = ["fbx", "fby", "fbz", "l", "m", "n"];
        for k in 0..3 {
            let ours = loads.force[k] + loads.force_per_alpha_dot[k] * alpha_dot;
            let theirs = v(&format!("forces/{}-aero-lbs", names[k])) * POUND_FORCE;
            let used = close(
                &format!("{name} state {n}: {}", names[k]),
                ours,
                theirs,
                RELATIVE * qs,
            );
            worst = worst.max(used);
            let ours = loads.moment[k] + loads.moment_per_alpha_dot[k] * alpha_dot;
            let theirs = v(&format!("moments/{}-aero-lbsft", names[k + 3])) * POUND_FORCE * FOOT;
            let floor = RELATIVE * qs * geometry.span;
            let used = close(
                &format!("{name} state {n}: {}", names[k + 3]),
                ours,
                theirs,
                floor,
            );
            worst = worst.max(used);
        }
    }
    eprintln!("{name}: the largest error is {worst:.1e} of the tolerance");
}

#[test]
fn boeing_737_matches_jsbsim() {
    check("737");
}

#[test]
fn boeing_747_matches_jsbsim() {
    check("B747");
}

#[test]
fn airbus_a320_matches_jsbsim() {
    check("A320");
}

#[test]
fn cessna_172p_matches_jsbsim() {
    check("c172p");
}

#[test]
fn cessna_310_matches_jsbsim() {
    check("c310");
}

#[test]
fn f16_matches_jsbsim() {
    check("f16");
}

#[test]
fn schweizer_sgs_matches_jsbsim() {
    check("SGS");
}

#[test]
fn sgs233_glider_matches_jsbsim() {
    check("sgs233");
}

#[test]
fn a_file_that_is_not_there_is_refused_by_name() {
    let e = Airframe::read(std::path::Path::new("/nonexistent/737.xml")).unwrap_err();
    assert!(matches!(e, JsbsimError::Read { .. }), "{e}");
    assert!(e.to_string().contains("/nonexistent/737.xml"), "{e}");
}

/// A small glider: 100 ft^2, span 30 ft, chord 4 ft; 1000 lbs at x = 100 in; AERORP
/// 12 in ahead of the CG; lift CL(alpha) from a table, drag 0.02, plus `extra`
/// inside `<aerodynamics>` and `before` ahead of it.
fn glider(extra: &str, before: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<fdm_config name="test glider" version="2.0" release="ALPHA">
  <metrics>
    <wingarea unit="FT2"> 100 </wingarea>
    <wingspan unit="FT"> 30 </wingspan>
    <chord unit="FT"> 4 </chord>
    <location name="AERORP" unit="IN"> <x> 88 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 1000 </ixx>
    <iyy unit="SLUG*FT2"> 1500 </iyy>
    <izz unit="SLUG*FT2"> 2400 </izz>
    <ixz unit="SLUG*FT2"> 50 </ixz>
    <emptywt unit="LBS"> 1000 </emptywt>
    <location name="CG" unit="IN"> <x> 100 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  {before}
  <aerodynamics>
    <axis name="LIFT">
      <function name="aero/force/lift">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar>aero/alpha-rad</independentVar>
            <tableData>
              -0.2 -1.0
               0.0  0.2
               0.2  1.2
            </tableData>
          </table>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/force/drag">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <value>0.02</value>
        </product>
      </function>
    </axis>
    {extra}
  </aerodynamics>
</fdm_config>
"#
    )
}

fn flight_at(alpha: f64, qbar_psf: f64) -> FlightState<f64> {
    let q = qbar_psf * POUND_FORCE / (FOOT * FOOT);
    FlightState {
        airspeed: 50.0,
        alpha,
        beta: 0.0,
        omega: [0.0; 3],
        altitude: 1000.0,
        density: 2.0 * q / 2500.0,
        speed_of_sound: 340.0,
        dynamic_pressure: q,
        attitude: [0.0; 3],
        place: sixdof::aircraft::Place::zero(),
    }
}

fn glider_loads(a: &Airframe, alpha: f64) -> sixdof::aircraft::Loads<f64> {
    let model = a.aerodynamics().unwrap();
    let geometry = sixdof::aircraft::Geometry {
        wing_area: a.metrics.wing_area,
        span: a.metrics.span,
        chord: a.metrics.chord,
    };
    model.loads(&geometry, &flight_at(alpha, 10.0), &Controls::zero(), &[])
}

#[test]
fn lift_and_drag_turn_into_body_axes_and_the_moment_moves_to_the_cg() {
    let a = Airframe::parse(&glider("", ""), "glider.xml").unwrap();
    assert!(a.refusals.is_empty(), "{:?}", a.refusals);
    // alpha 0.1: CL = 0.7 (half-way between 0.2 and 1.2), qbar S = 1000 lbs, so
    // L = 700 lbs, D = 20 lbs; X = L sin a - D cos a, Z = -L cos a - D sin a.
    let alpha: f64 = 0.1;
    let loads = glider_loads(&a, alpha);
    let (l, d) = (700.0 * POUND_FORCE, 20.0 * POUND_FORCE);
    let x = l * alpha.sin() - d * alpha.cos();
    let z = -l * alpha.cos() - d * alpha.sin();
    assert!(
        (loads.force[0] - x).abs() < 1e-9 * l,
        "{} {x}",
        loads.force[0]
    );
    assert!(
        (loads.force[2] - z).abs() < 1e-9 * l,
        "{} {z}",
        loads.force[2]
    );
    // AERORP 12 in = 1 ft ahead of the CG: M = d x F, the y component -dx Z = +1 ft * |Z|
    // (lift ahead of the CG pitches the nose up).
    let m = -FOOT * z;
    assert!(m > 0.0);
    assert!(
        (loads.moment[1] - m).abs() < 1e-9 * l,
        "{} {m}",
        loads.moment[1]
    );
    assert_eq!(loads.moment[0], 0.0);
}

#[test]
fn tables_hold_their_end_values_outside_the_breakpoints() {
    // JSBSim clamps: at alpha 0.5 the lift coefficient stays 1.2, at -0.5 it stays -1.0.
    let a = Airframe::parse(&glider("", ""), "glider.xml").unwrap();
    for (alpha, cl) in [(0.5f64, 1.2), (-0.5, -1.0)] {
        let loads = glider_loads(&a, alpha);
        let lift = alpha.sin() * loads.force[0] - alpha.cos() * loads.force[2];
        let expected = cl * 1000.0 * POUND_FORCE;
        assert!(
            (lift - expected).abs() < 1e-9 * expected.abs(),
            "alpha {alpha}: {lift}"
        );
    }
}

#[test]
fn the_sign_of_ixz_follows_negated_crossproduct_inertia() {
    // By default the file's ixz is minus the product integral of x z dm, so the inertia
    // matrix element J13 = +ixz; with negated_crossproduct_inertia="false" it is -ixz.
    let text = glider("", "");
    let a = Airframe::parse(&text, "glider.xml").unwrap();
    assert!((a.total.inertia[0][2] - 50.0 * SLUG_FT2).abs() < 1e-9);
    let aircraft = a.aircraft().unwrap();
    assert!((aircraft.mass.ixz + 50.0 * SLUG_FT2).abs() < 1e-9);
    let b = Airframe::parse(
        &text.replace(
            "<mass_balance>",
            r#"<mass_balance negated_crossproduct_inertia="false">"#,
        ),
        "glider.xml",
    )
    .unwrap();
    assert!((b.total.inertia[0][2] + 50.0 * SLUG_FT2).abs() < 1e-9);
}

#[test]
fn fuel_and_point_masses_move_the_cg_and_add_their_inertia() {
    // 200 lbs of fuel 60 in behind the empty CG and a 100 lbs pilot 30 in ahead: the CG
    // moves (200 * 60 - 100 * 30) / 1300 in aft; each adds m d^2 to iyy about it.
    let before = r#"<propulsion>
      <tank type="FUEL"> <location unit="IN"> <x> 160 </x> <y> 0 </y> <z> 0 </z> </location>
        <capacity unit="LBS"> 300 </capacity> <contents unit="LBS"> 200 </contents> </tank>
    </propulsion>"#;
    let text = glider("", before).replace(
        "<emptywt",
        r#"<pointmass name="pilot"> <weight unit="LBS"> 100 </weight>
           <location unit="IN"> <x> 70 </x> <y> 0 </y> <z> 0 </z> </location> </pointmass>
        <emptywt"#,
    );
    let a = Airframe::parse(&text, "glider.xml").unwrap();
    let inch = FOOT / 12.0;
    let shift = (200.0 * 60.0 - 100.0 * 30.0) / 1300.0;
    assert!((a.total.cg[0] / inch - (100.0 + shift)).abs() < 1e-9);
    let lb = 0.453_592_37;
    let arm = |x: f64| (x - 100.0 - shift) * inch;
    let iyy = 1500.0 * SLUG_FT2
        + 1000.0 * lb * arm(100.0).powi(2)
        + 200.0 * lb * arm(160.0).powi(2)
        + 100.0 * lb * arm(70.0).powi(2);
    assert!((a.total.inertia[1][1] - iyy).abs() < 1e-9 * iyy);
    assert!((a.total.mass - 1300.0 * lb).abs() < 1e-12);
}

fn refused(text: &str, line: u32, words: &str) {
    let e = Airframe::parse(text, "bad.xml").unwrap_err();
    let shown = e.to_string();
    assert!(shown.starts_with(&format!("bad.xml:{line}:")), "{shown}");
    assert!(shown.contains(words), "{shown}");
}

fn line_of(text: &str, needle: &str) -> u32 {
    text[..text.find(needle).unwrap()].matches('\n').count() as u32 + 1
}

#[test]
fn bad_files_are_refused_with_the_file_and_line() {
    // A table row that does not match the column breakpoints: the row's own line.
    let table = r#"<function name="aero/extra"><table>
        <independentVar lookup="row">aero/alpha-rad</independentVar>
        <independentVar lookup="column">aero/beta-rad</independentVar>
        <tableData>
             -0.1  0.1
          0.0 1.0  2.0
          0.1 3.0
        </tableData></table></function>"#;
    let text = glider(table, "");
    refused(
        &text,
        line_of(&text, "0.1 3.0"),
        "the row has 1 values for 2 column breakpoints",
    );
    // An element the reader does not know.
    let text = glider("<surprise/>", "");
    refused(
        &text,
        line_of(&text, "<surprise"),
        "'surprise' is not an element of <aerodynamics>",
    );
    // A property nothing defines.
    let text = glider(
        "<function name=\"aero/x\"><property>aero/no-such-thing</property></function>",
        "",
    );
    refused(
        &text,
        line_of(&text, "aero/no-such-thing"),
        "unknown property 'aero/no-such-thing'",
    );
    // A function with the wrong number of arguments.
    let text = glider(
        "<function name=\"aero/x\"><pow><value>2</value></pow></function>",
        "",
    );
    refused(
        &text,
        line_of(&text, "<pow>"),
        "'pow' takes 2 arguments, got 1",
    );
    // Functions that use one another in a circle.
    let text = glider(
        "<function name=\"aero/a\"><property>aero/b</property></function>\
         <function name=\"aero/b\"><property>aero/a</property></function>",
        "",
    );
    refused(&text, line_of(&text, "aero/a\"><property>"), "in a circle");
    // Breakpoints that do not increase.
    let text = glider("", "").replace("0.2  1.2", "-0.1  1.2");
    refused(
        &text,
        line_of(&text, "<tableData>"),
        "must increase strictly",
    );
    // Not a JSBSim aircraft.
    refused("<DAVEfunc/>", 1, "root element is fdm_config");
    refused("<fdm_config>", 1, "");
}

#[test]
fn a_missing_engine_file_is_refused_at_its_engine_and_a_flight_control_output_is_computed() {
    let before = r#"<propulsion> <engine file="CFM56"> <thruster file="direct"> <location unit="IN"> <x>0</x> <y>0</y> <z>0</z> </location> </thruster> </engine> </propulsion>"#;
    let text = glider("", before);
    let a = Airframe::parse(&text, "jet.xml").unwrap();
    let e = a.aircraft().unwrap_err().to_string();
    assert!(
        e.starts_with(&format!("jet.xml:{}:", line_of(&text, "<engine"))),
        "{e}"
    );
    assert!(e.contains("'CFM56.xml' not found"), "{e}");
    // A property the flight control system sets is an input of the airframe's graph
    // (the aerodynamics alone); the aircraft's graph computes it from the pilot's
    // command.
    let fcs = r#"<flight_control name="fcs"> <channel name="pitch">
        <pure_gain name="fcs/flaperon-mix-rad"> <input>fcs/aileron-cmd-norm</input> <gain>0.3</gain> </pure_gain>
      </channel> </flight_control>"#;
    let extra = r#"<axis name="ROLL"><function name="aero/moment/roll">
        <product><property>aero/qbar-psf</property><property>fcs/flaperon-mix-rad</property></product>
      </function></axis>"#;
    let text = glider(extra, fcs);
    let a = Airframe::parse(&text, "fbw.xml").unwrap();
    assert_eq!(a.external.len(), 1);
    assert!(a.graph.input("fcs/flaperon-mix-rad").is_ok());
    let v = a.vehicle.as_ref().unwrap();
    assert!(v.graph.index("fcs/flaperon-mix-rad").is_ok());
    assert!(a.aircraft().is_ok());
}

#[test]
fn jsbsim_aircraft_load_from_the_command_line_path() {
    let Some(root) = root() else { return };
    let path = root.join("aircraft/sgs233/sgs233.xml");
    let aircraft = sixdof::aircraft::builtin::load(path.to_str().unwrap()).unwrap();
    assert_eq!(aircraft.name, "sgs233");
    // Its flight control system is read: the pilot's speed-brake command is a control.
    assert!(aircraft.controls.get("speedbrake").is_ok());
    // The 737 with its engines, found in ../../engine: a spool speed each is a state.
    let jet = sixdof::aircraft::builtin::load(root.join("aircraft/737/737.xml").to_str().unwrap())
        .unwrap();
    let states: Vec<String> = jet
        .internal_states()
        .iter()
        .map(|(n, _)| n.to_string())
        .collect();
    assert!(
        states.contains(&"propulsion/engine[0]/n2".to_string())
            && states.contains(&"propulsion/engine[1]/n2".to_string()),
        "{states:?}"
    );
    assert!(jet.controls.get("throttle").is_ok());
}

#[test]
fn every_shipped_aircraft_reads_or_is_refused_with_the_file_and_line() {
    let Some(root) = root() else { return };
    let mut dirs: Vec<_> = std::fs::read_dir(root.join("aircraft"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    let mut read = 0;
    for dir in &dirs {
        let name = dir.file_name().unwrap().to_string_lossy().into_owned();
        let path = dir.join(format!("{name}.xml"));
        if !path.exists() {
            continue;
        }
        let outcome = match Airframe::read(&path) {
            Ok(a) => {
                read += 1;
                match a.aircraft() {
                    Ok(_) => "loads as an aircraft".to_string(),
                    Err(e) => format!("airframe read; not an aircraft: {e}"),
                }
            }
            Err(e) => {
                let shown = e.to_string();
                assert!(shown.contains(&format!("{name}.xml:")), "{shown}");
                format!("refused: {shown}")
            }
        };
        let outcome = outcome.replace(&format!("{}/", dir.display()), "");
        eprintln!("{name}: {outcome}");
    }
    // The seven aircraft checked against JSBSim above are among them.
    assert!(read >= 7, "{read}");
}

#[test]
fn a_property_declared_in_the_aerodynamics_is_a_constant() {
    // <property value="3"> scales a side force of 3 * qbar S (no other part sets it).
    let extra = r#"<property value="3"> aero/side-factor </property>
      <axis name="SIDE"><function name="aero/force/side">
        <product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property>
          <property>aero/side-factor</property></product>
      </function></axis>"#;
    let a = Airframe::parse(&glider(extra, ""), "glider.xml").unwrap();
    let loads = glider_loads(&a, 0.0);
    // beta 0: the wind-axis side force is the body y force.
    let expected = 3.0 * 1000.0 * POUND_FORCE;
    assert!(
        (loads.force[1] - expected).abs() < 1e-9 * expected,
        "{}",
        loads.force[1]
    );
}

#[test]
fn a_flight_control_system_that_feeds_back_the_flight_is_read() {
    // A pitch damper: the elevator moves with q, read from the flight, not refused.
    let damper = r#"<flight_control name="damper"> <channel name="pitch">
        <pure_gain name="fcs/elevator-pos-rad">
          <input>velocities/q-aero-rad_sec</input> <gain>0.5</gain>
        </pure_gain> </channel> </flight_control>"#;
    let a = Airframe::parse(&glider("", damper), "sas.xml").unwrap();
    assert!(a.refusals.is_empty(), "{:?}", a.refusals);
    let v = a.vehicle.as_ref().unwrap();
    assert!(v.graph.input("q").is_ok());
    assert!(a.aircraft().is_ok());
}

#[test]
fn a_trim_that_fails_shows_a_stick_command_as_a_fraction_of_travel() {
    // The 737's elevator is the pilot's fcs/elevator-cmd-norm (-1 to 1). At 60 m/s, far
    // below its stall speed, the search ends at the lift's peak; the elevator it reached
    // is shown as the fraction it is, not as an angle in degrees.
    let Some(root) = root() else { return };
    let aircraft = sixdof::jsbsim::load(&root.join("aircraft/737/737.xml")).unwrap();
    let spec = sixdof::trim::TrimSpec {
        altitude: 0.0,
        airspeed: 60.0,
        condition: sixdof::trim::Condition::WingsLevel { gamma: 0.0 },
    };
    let e = sixdof::trim::trim(&aircraft, &spec).unwrap_err();
    let sixdof::trim::TrimError::NoConvergence { best, .. } = &e else {
        panic!("{e}")
    };
    let shown = e.to_string();
    let elevator = format!("elevator {:.3},", best.controls.elevator);
    assert!(shown.contains(&elevator), "{shown}");
    assert!(shown.contains("below the stall speed"), "{shown}");
}

/// The glider with a flight control system of one gain (so its aerodynamics are read
/// with the systems' namespace) and a side force, in lbs, of `side` (a function's body).
fn glider_with_side_force(side: &str, aero: &str) -> Airframe {
    let fcs = r#"<flight_control name="f"> <channel name="c">
      <pure_gain name="fcs/elevator-pos-rad"> <input>fcs/elevator-cmd-norm</input> <gain>0.3</gain> </pure_gain>
    </channel> </flight_control>"#;
    let extra = format!(
        r#"{aero}
    <axis name="SIDE"> <function name="aero/force/side"> {side} </function> </axis>"#
    );
    let a = Airframe::parse(&glider(&extra, fcs), "side.xml").unwrap();
    assert!(a.refusals.is_empty(), "{:?}", a.refusals);
    a
}

/// The side force (lbs) of the whole aircraft at alpha (rad), at the flight of
/// [`flight_at`] with qbar 10 psf.
fn side_force_lbs(a: &Airframe, alpha: f64) -> f64 {
    side_force_in(a, &flight_at(alpha, 10.0))
}

/// The wind axes' side force (lbs) of the whole aircraft in `flight`.
fn side_force_in(a: &Airframe, flight: &FlightState<f64>) -> f64 {
    use sixdof::aircraft::Aerodynamics;
    let aircraft = a.aircraft().unwrap();
    let Aerodynamics::Graph(model) = &aircraft.aerodynamics else {
        panic!("a JSBSim aircraft is a function graph")
    };
    let internal = vec![0.0; aircraft.internal_count()];
    let loads = model.loads(&aircraft.geometry, flight, &Controls::zero(), &internal);
    // The wind axes' y axis in body axes is (-cos a sin b, cos b, -sin a sin b).
    let (a, b) = (flight.alpha, flight.beta);
    let y = [-a.cos() * b.sin(), b.cos(), -a.sin() * b.sin()];
    (0..3).map(|k| loads.force[k] * y[k]).sum::<f64>() / POUND_FORCE
}

#[test]
fn the_climb_rate_and_the_reynolds_number_are_jsbsims() {
    // JSBSim 1.3.3's J3Cub (chord 5.25 ft) at three initial conditions in still air:
    // V ft/s, alpha, beta, theta, phi rad, T R, rho slug/ft^3, and its aero/Re and
    // velocities/h-dot-fps there.
    let cases: [[f64; 9]; 3] = [
        [
            100.0,
            0.05,
            0.03,
            0.15497716408937334,
            0.2,
            518.67,
            0.0023769117527742576,
            3339061.6858226424,
            9.98334166468282,
        ],
        [
            150.0,
            0.1,
            0.03,
            -0.003975485438050495,
            -0.4,
            483.02549110883245,
            0.0017555621898175256,
            3911717.0694319224,
            -12.627553900064273,
        ],
        [
            400.0,
            0.02,
            0.03,
            0.12,
            0.0,
            411.8388729486413,
            0.0008906899459851943,
            6020268.244823047,
            39.915397991445644,
        ],
    ];
    // Sixdof's air: the gas constant of its US 1976 atmosphere, R* / M0.
    let r_air = 8_314.32 / 28.9644;
    // The glider's chord is 4 ft.
    let a_re = glider_with_side_force(
        "<product> <value>1e-6</value> <property>aero/Re</property> </product>",
        "",
    );
    let a_hdot = glider_with_side_force("<property>velocities/h-dot-fps</property>", "");
    for [v, alpha, beta, theta, phi, t_rankine, rho_slug, re, hdot] in cases {
        let density = rho_slug * SLUG / (FOOT * FOOT * FOOT);
        let speed_of_sound = (1.4 * r_air * t_rankine / 1.8).sqrt();
        let airspeed = v * FOOT;
        let flight = FlightState {
            airspeed,
            alpha,
            beta,
            attitude: [phi, theta, 0.0],
            density,
            speed_of_sound,
            dynamic_pressure: 0.5 * density * airspeed * airspeed,
            ..flight_at(alpha, 10.0)
        };
        let ours_re = side_force_in(&a_re, &flight) * 1e6 * 5.25 / 4.0;
        assert!(
            (ours_re - re).abs() < 1e-9 * re,
            "Re {ours_re} against JSBSim's {re}"
        );
        let ours_hdot = side_force_in(&a_hdot, &flight);
        assert!(
            (ours_hdot - hdot).abs() < 1e-9 * v,
            "h-dot {ours_hdot} against JSBSim's {hdot}"
        );
    }
}

#[test]
fn equivalent_airspeed_and_the_wheels_in_flight_are_read_as_jsbsim_defines_them() {
    // flight_at: V = 50 m/s, qbar 10 psf, so rho = 2 qbar / V^2. JSBSim's equivalent
    // airspeed is V sqrt(rho / rho_SL), rho_SL = 0.00237689 slug/ft^3 (its sea level).
    let q = 10.0 * POUND_FORCE / (FOOT * FOOT);
    let rho = 2.0 * q / 2500.0;
    let rho_sl = 0.002_376_89 * SLUG / (FOOT * FOOT * FOOT);
    let ve = 50.0 * (rho / rho_sl).sqrt();
    let knot = 1852.0 / 3600.0;
    for (property, expected) in [
        ("velocities/ve-kts", ve / knot),
        ("velocities/ve-fps", ve / FOOT),
    ] {
        let a = glider_with_side_force(&format!("<property>{property}</property>"), "");
        let side = side_force_lbs(&a, 0.05);
        assert!(
            (side - expected).abs() < 1e-9 * expected,
            "{property}: {side} {expected}"
        );
    }
    // In flight no wheel bears weight or turns: JSBSim's WOW and wheel speed are 0 (a
    // 1 would give a side force of 1000 lbs).
    let wheels = r#"<sum> <value>7</value>
        <product> <value>1000</value> <property>gear/unit[0]/WOW</property> </product>
        <product> <value>1000</value> <property>gear/unit[1]/wheel-speed-fps</property> </product>
      </sum>"#;
    let a = glider_with_side_force(wheels, "");
    assert!((side_force_lbs(&a, 0.05) - 7.0).abs() < 1e-9);
}

#[test]
fn the_stall_hysteresis_is_on_above_its_upper_angle_of_attack_with_a_note() {
    // <hysteresis_limits> 10 to 15 deg: aero/stall-hyst-norm is taken as 1 above 15 deg,
    // 0 below it (JSBSim's latch would hold 1 down to 10 deg after a stall).
    let limits =
        r#"<hysteresis_limits unit="DEG"> <min> 10 </min> <max> 15 </max> </hysteresis_limits>"#;
    let body = "<product> <value>100</value> <property>aero/stall-hyst-norm</property> </product>";
    let a = glider_with_side_force(body, limits);
    for (alpha_deg, expected) in [
        (5.0f64, 0.0),
        (12.0, 0.0),
        (14.9, 0.0),
        (15.1, 100.0),
        (20.0, 100.0),
    ] {
        let side = side_force_lbs(&a, alpha_deg.to_radians());
        assert!((side - expected).abs() < 1e-9, "alpha {alpha_deg}: {side}");
    }
    assert!(
        a.notes.iter().any(|n| n.contains("stall hysteresis")
            && n.contains("15.00 deg")
            && n.contains("10.00 deg")),
        "{:?}",
        a.notes
    );
}

#[test]
fn a_small_product_of_inertia_out_of_the_plane_of_symmetry_is_noted_a_large_one_refused() {
    // Smallest moment of inertia 1000 slug ft^2: ixy = 5 (0.5 %) is left out with a
    // note, ixy = 50 (5 %) refuses the aircraft, naming ixy.
    let small = glider("", "").replace(
        r#"<ixz unit="SLUG*FT2"> 50 </ixz>"#,
        r#"<ixz unit="SLUG*FT2"> 50 </ixz> <ixy unit="SLUG*FT2"> 5 </ixy>"#,
    );
    let a = Airframe::parse(&small, "ixy.xml").unwrap();
    let aircraft = a.aircraft().unwrap();
    let sixdof::aircraft::Aerodynamics::Graph(model) = &aircraft.aerodynamics else {
        panic!("a JSBSim aircraft is a function graph")
    };
    let notes = model.describe();
    let expected = 5.0 * SLUG_FT2;
    let note = notes
        .iter()
        .find(|n| n.contains("ixy ="))
        .unwrap_or_else(|| panic!("{notes:?}"));
    assert!(
        note.contains(&format!("{expected:.3} kg m^2"))
            || note.contains(&format!("{:.3} kg m^2", -expected)),
        "{note}"
    );
    assert!(
        note.contains("5.0e-3 of the smallest moment of inertia"),
        "{note}"
    );
    assert_eq!(aircraft.mass.ixz, -50.0 * SLUG_FT2);
    let large = small.replace(
        r#"<ixy unit="SLUG*FT2"> 5 </ixy>"#,
        r#"<ixy unit="SLUG*FT2"> 50 </ixy>"#,
    );
    let e = Airframe::parse(&large, "ixy.xml")
        .unwrap()
        .aircraft()
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("ixy.xml:") && e.contains("ixy = ") && e.contains("plane of symmetry"),
        "{e}"
    );
}
