//! JSBSim's turbine engines against JSBSim itself (`verification/jsbsim/record_engines.py`
//! recorded JSBSim 1.3.3 in `verification/jsbsim/data/engines_*.csv`): the 737, B747,
//! A320, T38 and f16, their engines' graphs built from `<propulsion>` alone, with a
//! resolver of this test's own (the throttle positions and the flight are inputs).
//!
//! The aircraft files are JSBSim's, found through `JSBSIM_ROOT`; without it the checks
//! say that they skip, except under `CI=true`, where that fails.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use sixdof::graph::{Expr, Graph, GraphBuilder};
use sixdof::jsbsim::engine::EngineModel;
use sixdof::jsbsim::properties::{standard, Property, Reference};
use sixdof::jsbsim::propulsion::{self, Propulsion};
use sixdof::jsbsim::{turbine, Airframe, JsbsimError};
use sixdof::units::{FOOT, POUND_FORCE, SLUG};

use super::jsbsim::root;

/// A recorded CSV: its columns, and its rows by aircraft.
struct Record {
    columns: Vec<String>,
    rows: Vec<(String, Vec<f64>)>,
}

impl Record {
    fn read(name: &str) -> Self {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../verification/jsbsim/data")
            .join(name);
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.starts_with("# JSBSim 1.3.3,"), "{}", path.display());
        let mut lines = text.lines().filter(|l| !l.starts_with('#'));
        let columns: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
        let rows = lines
            .map(|l| {
                let mut it = l.split(',');
                let aircraft = it.next().unwrap().to_string();
                (aircraft, it.map(|x| x.parse().unwrap()).collect())
            })
            .collect();
        Self { columns, rows }
    }

    /// The value of `column` in a row (the aircraft column aside).
    fn at(&self, row: &[f64], column: &str) -> f64 {
        let k = self.columns.iter().position(|c| c == column).unwrap();
        row[k - 1]
    }
}

/// The properties the engines read: the throttle positions are inputs `throttle[i]`,
/// the engines' own properties their definitions, the flight sixdof's quantities.
fn resolve(name: &str) -> Result<Expr, String> {
    if let Some(i) = name.strip_prefix("fcs/throttle-pos-norm") {
        return Ok(Expr::var(&format!("throttle{i}")));
    }
    if name.starts_with("propulsion/") {
        return Ok(Expr::var(name));
    }
    let reference = Reference {
        wing_area: 1.0,
        span: 1.0,
        chord: 1.0,
        incidence: 0.0,
        tail: [None; 4],
        rp_body: [0.0; 3],
        mass: 1.0,
        empty_mass: 1.0,
        cg: [0.0; 3],
        inertia: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        eyepoint: [0.0; 3],
    };
    match standard(name, &reference) {
        Some(Property::Flight(e, _)) => Ok(e),
        _ => Err(format!("this test does not give '{name}'")),
    }
}

/// The graph of `engines` with `extra` definitions: inputs `mach`, `density`, the
/// throttles and the spools.
fn graph(engines: &[EngineModel], extra: Vec<(String, Expr)>) -> Graph {
    let mut b = GraphBuilder::new();
    b.input("mach").input("density");
    for (i, e) in engines.iter().enumerate() {
        b.input(&format!("throttle[{i}]"));
        for s in &e.states {
            b.input(&s.input);
        }
        for (name, expr) in &e.definitions {
            b.define(name, expr.clone());
        }
    }
    b.define(
        "density-altitude",
        resolve("atmosphere/density-altitude").unwrap(),
    );
    for (name, expr) in extra {
        b.define(&name, expr);
    }
    b.compile().unwrap()
}

/// Evaluates `g` at the named inputs; returns a reader of its values by name.
fn eval(g: &Graph, inputs: &HashMap<String, f64>) -> impl Fn(&str) -> f64 {
    let x: Vec<f64> = g
        .inputs()
        .iter()
        .map(|n| *inputs.get(n).unwrap_or_else(|| panic!("no input {n}")))
        .collect();
    let mut w = g.workspace::<f64>();
    g.eval(&x, &mut w);
    let values: HashMap<String, f64> = ["X", "Y", "Z", "L", "M", "N", "density-altitude"]
        .iter()
        .map(|s| s.to_string())
        .chain((0..4).flat_map(|i| {
            [
                "n1",
                "n2",
                "n1-target",
                "n2-target",
                "n1-rate",
                "n2-rate",
                "thrust-lbs",
            ]
            .map(|p| format!("propulsion/engine[{i}]/{p}"))
        }))
        .filter_map(|n| g.index(&n).ok().map(|k| (n, w.value(k))))
        .collect();
    move |n: &str| *values.get(n).unwrap_or_else(|| panic!("no value {n}"))
}

/// `|ours - theirs| <= 1e-6 |theirs| + floor`; the difference as a fraction of that.
fn close(what: &str, ours: f64, theirs: f64, floor: f64) -> f64 {
    let tolerance = 1e-6 * theirs.abs() + floor;
    assert!(
        (ours - theirs).abs() <= tolerance,
        "{what}: sixdof {ours}, JSBSim {theirs} (tolerance {tolerance:e})"
    );
    (ours - theirs).abs() / tolerance
}

const LBF: f64 = POUND_FORCE;
const SLUG_FT3: f64 = SLUG / (FOOT * FOOT * FOOT);
const INCH: f64 = 0.0254;
/// JSBSim's sea-level density (2116.228 psf at 518.67 R), kg/m^3: density altitude 0.
const SEA_LEVEL: f64 = 2116.228 / (1_716.557_158_204_35 * 518.67) * SLUG_FT3;

fn steady(name: &str) {
    let Some(root) = root() else { return };
    let path = root.join("aircraft").join(name).join(format!("{name}.xml"));
    let cg = Airframe::read(&path).unwrap().total.cg;
    let dir = root.join("engine");
    let p = propulsion::read_file(&path, &dir, cg, &mut resolve).unwrap();
    let loads = ["X", "Y", "Z", "L", "M", "N"];
    let extra = loads
        .iter()
        .zip(p.loads.clone())
        .map(|(n, e)| (n.to_string(), e))
        .collect();
    let g = graph(&p.engines, extra);
    let record = Record::read("engines_steady.csv");
    let rows: Vec<&Vec<f64>> = record
        .rows
        .iter()
        .filter(|(a, _)| a == name)
        .map(|(_, r)| r)
        .collect();
    assert_eq!(rows.len(), 100 * p.engines.len(), "{name}");
    let mut afterburning = 0;
    let mut worst = [0.0f64; 2];
    for point in rows.chunks(p.engines.len()) {
        let at = |k: usize, c: &str| record.at(point[k], c);
        // sixdof's CG is JSBSim's, so the moments are about the same point.
        for (k, axis) in ["cg_x_in", "cg_y_in", "cg_z_in"].iter().enumerate() {
            assert!(
                (cg[k] - at(0, axis) * INCH).abs() < 1e-9,
                "{name} CG {axis}"
            );
        }
        let mut inputs = HashMap::new();
        inputs.insert("mach".to_string(), at(0, "mach"));
        inputs.insert("density".to_string(), at(0, "rho_slug_ft3") * SLUG_FT3);
        for (i, e) in p.engines.iter().enumerate() {
            inputs.insert(format!("throttle[{i}]"), at(i, "throttle_pos"));
            inputs.insert(e.states[0].input.clone(), at(i, "n1"));
            inputs.insert(e.states[1].input.clone(), at(i, "n2"));
            if at(i, "throttle_pos") > 1.0 {
                afterburning += 1;
            }
        }
        let v = eval(&g, &inputs);
        let what = format!("{name} point {}", at(0, "point"));
        let da = at(0, "density_altitude_ft");
        close(
            &format!("{what} density altitude"),
            v("density-altitude"),
            da,
            1e-6,
        );
        let mut scale = [0.0; 2];
        for i in 0..p.engines.len() {
            let e = |s: &str| v(&format!("propulsion/engine[{i}]/{s}"));
            // The spools JSBSim settled are the targets: their rates are zero there.
            close(
                &format!("{what} engine {i} N1"),
                e("n1-target"),
                at(i, "n1"),
                1e-9,
            );
            close(
                &format!("{what} engine {i} N2"),
                e("n2-target"),
                at(i, "n2"),
                1e-9,
            );
            assert!(
                e("n1-rate").abs() < 1e-6 && e("n2-rate").abs() < 1e-6,
                "{what}"
            );
            let thrust = at(i, "thrust_lbs");
            let used = close(
                &format!("{what} engine {i} thrust"),
                e("thrust-lbs"),
                thrust,
                1e-6,
            );
            worst[0] = worst[0].max(used);
            // 25 m: beyond the farthest thruster from its CG (the B747's outer
            // engines, 21 m out).
            scale[0] += thrust.abs() * LBF;
            scale[1] += thrust.abs() * LBF * 25.0;
        }
        let theirs = [
            at(0, "fbx_lbs") * LBF,
            at(0, "fby_lbs") * LBF,
            at(0, "fbz_lbs") * LBF,
            at(0, "l_lbsft") * LBF * FOOT,
            at(0, "m_lbsft") * LBF * FOOT,
            at(0, "n_lbsft") * LBF * FOOT,
        ];
        for (k, load) in loads.iter().enumerate() {
            // A component near zero is a difference of terms of the thrusts' size.
            let floor = 1e-6 * scale[k / 3] + 1e-9;
            let used = close(&format!("{what} {load}"), v(load), theirs[k], floor);
            worst[1] = worst[1].max(used);
        }
    }
    let augmented = p
        .engines
        .iter()
        .any(|e| e.definitions.iter().any(|(d, _)| d.ends_with("/AugThrust")));
    assert_eq!(
        augmented,
        afterburning > 0,
        "{name}: the afterburner points"
    );
    eprintln!(
        "{name}: largest difference as a fraction of the tolerance: thrust {:.1e}, loads \
         {:.1e}; {afterburning} engine points afterburning",
        worst[0], worst[1]
    );
}

#[test]
fn the_737_engines_give_jsbsims_thrust() {
    steady("737");
}

#[test]
fn the_b747_engines_give_jsbsims_thrust() {
    steady("B747");
}

#[test]
fn the_a320_engines_give_jsbsims_thrust() {
    steady("A320");
}

#[test]
fn the_t38_engines_give_jsbsims_thrust_with_afterburner() {
    steady("T38");
}

#[test]
fn the_f16_engine_gives_jsbsims_thrust_with_afterburner() {
    steady("f16");
}

/// JSBSim's step.
const DT: f64 = 1.0 / 120.0;

/// A throttle step in time: sixdof's spool ODE, integrated (RK4 at DT/8, close to its
/// exact solution), against JSBSim's `Seek` at DT. JSBSim's step is exactly the
/// explicit Euler step of the ODE at DT (turbine.rs), so the difference is Euler's
/// error. While a spool slews at `r(N2)` (%/s), Euler's global error is at most
/// `(DT/2) max|x''| (e^(L T) - 1) / L` with `x'' = r' r`, `L = max|dr/dN2|` over the
/// spool's range, `T` the time since the step; on the final approach JSBSim lands on
/// the target in one step where the ODE decays with the time constant DT from at most
/// `r DT`. So `E2 = r2 DT (1 + (e^(L T) - 1) / 2)` for N2; N1's rate reads N2, whose
/// error adds `L T E2`: `E1 = r1 DT (1 + L T / 2) + L T E2`. The thrust's tolerance is
/// its change over `N2 +- E2`.
/// Engine 0 of a graph at a flight, its values at a throttle and spools.
struct Spools<'g> {
    graph: &'g Graph,
    inputs: HashMap<String, f64>,
}

impl Spools<'_> {
    fn at(&mut self, throttle: f64, x: [f64; 2]) -> impl Fn(&str) -> f64 {
        self.inputs.insert("throttle[0]".into(), throttle);
        self.inputs.insert("propulsion/engine[0]/n1".into(), x[0]);
        self.inputs.insert("propulsion/engine[0]/n2".into(), x[1]);
        let v = eval(self.graph, &self.inputs);
        move |s: &str| v(&format!("propulsion/engine[0]/{s}"))
    }

    fn rates(&mut self, throttle: f64, x: [f64; 2]) -> [f64; 2] {
        let v = self.at(throttle, x);
        [v("n1-rate"), v("n2-rate")]
    }
}

fn spool(name: &str, engine_file: &str) {
    let Some(root) = root() else { return };
    let path = root.join("engine").join(engine_file);
    let engine = turbine::read_file(&path, 0, &mut resolve).unwrap();
    let g = graph(std::slice::from_ref(&engine), vec![]);
    let record = Record::read("engines_spool.csv");
    let rows: Vec<&Vec<f64>> = record
        .rows
        .iter()
        .filter(|(a, _)| a == name)
        .map(|(_, r)| r)
        .collect();
    let at = |r: &Vec<f64>, c: &str| record.at(r, c);
    let first = rows[0];
    let mut spools = Spools {
        graph: &g,
        inputs: [
            ("mach".to_string(), at(first, "mach")),
            ("density".to_string(), at(first, "rho_slug_ft3") * SLUG_FT3),
        ]
        .into_iter()
        .collect(),
    };
    // JSBSim's up rate r(N2) (%/s), from N1's rate far below its target, over the
    // range N2 passes through; N2 slews at r up and 3 r down, N1 at r and 2.4 r.
    let n2s: Vec<f64> = rows.iter().map(|r| at(r, "n2")).collect();
    let lo = n2s.iter().cloned().fold(f64::INFINITY, f64::min) - 1.0;
    let hi = n2s.iter().cloned().fold(f64::NEG_INFINITY, f64::max) + 1.0;
    let (mut r_hi, mut slope, mut last) = (0.0f64, 0.0f64, None::<f64>);
    let cells = 400;
    let cell = (hi - lo) / cells as f64;
    for k in 0..=cells {
        let r = spools.rates(1.0, [-1000.0, lo + cell * k as f64])[0];
        r_hi = r_hi.max(r);
        if let Some(l) = last {
            slope = slope.max((r - l).abs() / cell);
        }
        last = Some(r);
    }
    let (r1, r2, l) = (2.4 * r_hi, 3.0 * r_hi, 3.0 * slope);
    let mut x = [at(first, "n1"), at(first, "n2")];
    let mut t_prev = at(first, "t");
    let mut t_step = 0.0;
    let mut worst = [0.0f64; 3];
    for r in &rows[1..] {
        let t = at(r, "t");
        let throttle = at(r, "throttle_pos");
        if t > 8.0 && t_prev <= 8.0 {
            t_step = 8.0;
        }
        let h = DT / 8.0;
        let steps = ((t - t_prev) / h).round() as usize;
        for _ in 0..steps {
            let step = |x: [f64; 2], k: [f64; 2], f: f64| [x[0] + f * k[0], x[1] + f * k[1]];
            let k1 = spools.rates(throttle, x);
            let k2 = spools.rates(throttle, step(x, k1, h / 2.0));
            let k3 = spools.rates(throttle, step(x, k2, h / 2.0));
            let k4 = spools.rates(throttle, step(x, k3, h));
            for j in 0..2 {
                x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
        t_prev = t;
        let lt = l * (t - t_step);
        let e2 = r2 * DT * (1.0 + (lt.exp() - 1.0) / 2.0);
        let e1 = r1 * DT * (1.0 + lt / 2.0) + lt * e2;
        let (j1, j2) = (at(r, "n1"), at(r, "n2"));
        assert!(
            (x[0] - j1).abs() <= e1,
            "{name} t {t}: N1 sixdof {} JSBSim {j1} (bound {e1})",
            x[0]
        );
        assert!(
            (x[1] - j2).abs() <= e2,
            "{name} t {t}: N2 sixdof {} JSBSim {j2} (bound {e2})",
            x[1]
        );
        let thrust = spools.at(throttle, x)("thrust-lbs");
        let band = [-1.0, 1.0]
            .iter()
            .map(|s| (spools.at(throttle, [x[0], x[1] + s * e2])("thrust-lbs") - thrust).abs())
            .fold(0.0, f64::max);
        let jt = at(r, "thrust_lbs");
        assert!(
            (thrust - jt).abs() <= band + 1e-6 * jt.abs(),
            "{name} t {t}: thrust sixdof {thrust} JSBSim {jt} (band {band})"
        );
        worst[0] = worst[0].max((x[0] - j1).abs() / e1);
        worst[1] = worst[1].max((x[1] - j2).abs() / e2);
        worst[2] = worst[2].max((thrust - jt).abs());
    }
    eprintln!(
        "{name}: largest N1, N2 difference as a fraction of its bound {:.3}, {:.3}; thrust {:.3} lbf",
        worst[0], worst[1], worst[2]
    );
}

#[test]
fn the_737_spools_follow_a_throttle_step_as_jsbsim() {
    spool("737", "CFM56.xml");
}

#[test]
fn the_f16_spools_follow_a_throttle_step_into_the_afterburner_as_jsbsim() {
    spool("f16", "F100-PW-229.xml");
}

/// A fresh folder for a test's files.
fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sixdof-engines-{test}-{}", std::process::id()));
    // A directory left by an earlier run that had the same process id holds its files.
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn invalid(e: JsbsimError) -> (String, u32, String) {
    match e {
        JsbsimError::Invalid {
            file,
            line,
            message,
            ..
        } => (file, line, message),
        other => panic!("{other}"),
    }
}

const AIRCRAFT: &str = r#"<?xml version="1.0"?>
<fdm_config name="test">
  <propulsion>
    <engine file="ENGINE">
      <feed>0</feed>
      <thruster file="direct">
        <location unit="IN"> <x> 100 </x> <y> 0 </y> <z> 0 </z> </location>
      </thruster>
    </engine>
  </propulsion>
</fdm_config>
"#;

const ENGINE: &str = r#"<?xml version="1.0"?>
<turbine_engine name="test">
  <milthrust> 1000 </milthrust>
  <bypassratio> 1 </bypassratio>
  <function name="IdleThrust">
    <table>
      <independentVar lookup="row">velocities/mach</independentVar>
      <independentVar lookup="column">atmosphere/density-altitude</independentVar>
      <tableData>
            0     10000
        0.0  0.1   0.05
        1.0  0.2   0.1
      </tableData>
    </table>
  </function>
  <function name="MilThrust">
    <table>
      <independentVar lookup="row">velocities/mach</independentVar>
      <independentVar lookup="column">atmosphere/density-altitude</independentVar>
      <tableData>
            0     10000
        0.0  1.0   0.8
        1.0  1.2   1.0
      </tableData>
    </table>
  </function>
</turbine_engine>
"#;

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn direct(dir: &Path) {
    write(
        dir,
        "direct.xml",
        "<?xml version=\"1.0\"?>\n<direct name=\"Direct\">\n</direct>\n",
    );
}

#[test]
fn a_missing_engine_file_is_refused_at_its_engine_element() {
    let dir = scratch("missing");
    direct(&dir);
    let path = write(&dir, "a.xml", &AIRCRAFT.replace("ENGINE", "NoSuchEngine"));
    let e = propulsion::read_file(&path, &dir, [0.0; 3], &mut resolve).unwrap_err();
    let (file, line, message) = invalid(e);
    assert_eq!((file.as_str(), line), (path.to_str().unwrap(), 4));
    assert!(
        message.contains("'NoSuchEngine.xml' not found"),
        "{message}"
    );
}

#[test]
fn an_engine_table_whose_row_does_not_match_its_breakpoints_is_refused_at_the_row() {
    let dir = scratch("table");
    direct(&dir);
    let path = write(&dir, "a.xml", &AIRCRAFT.replace("ENGINE", "eng"));
    let engine = write(
        &dir,
        "eng.xml",
        &ENGINE.replace("1.0  1.2   1.0", "1.0  1.2"),
    );
    let e = propulsion::read_file(&path, &dir, [0.0; 3], &mut resolve).unwrap_err();
    let (file, line, message) = invalid(e);
    assert_eq!((file.as_str(), line), (engine.to_str().unwrap(), 23));
    assert!(
        message.contains("1 values for 2 column breakpoints"),
        "{message}"
    );
}

#[test]
fn an_unknown_engine_element_and_an_engine_kind_not_read_are_refused() {
    let dir = scratch("unknown");
    direct(&dir);
    let path = write(&dir, "a.xml", &AIRCRAFT.replace("ENGINE", "eng"));
    let engine = write(
        &dir,
        "eng.xml",
        &ENGINE.replace(
            "<bypassratio> 1 </bypassratio>",
            "<bypassratio> 1 </bypassratio>\n  <thrust-vectoring/>",
        ),
    );
    let (file, line, message) =
        invalid(propulsion::read_file(&path, &dir, [0.0; 3], &mut resolve).unwrap_err());
    assert_eq!((file.as_str(), line), (engine.to_str().unwrap(), 5));
    assert!(message.contains("'thrust-vectoring'"), "{message}");
    write(
        &dir,
        "eng.xml",
        "<?xml version=\"1.0\"?>\n<rocket_engine name=\"p\"/>\n",
    );
    let (file, line, message) =
        invalid(propulsion::read_file(&path, &dir, [0.0; 3], &mut resolve).unwrap_err());
    assert_eq!((file.as_str(), line), (path.to_str().unwrap(), 4));
    assert!(message.contains("<rocket_engine>"), "{message}");
}

/// The small engine by hand: thrust, spools, and the load of a thruster pitched up and
/// yawed, 100 in aft of the CG.
#[test]
fn a_turbine_by_hand_on_a_turned_thruster() {
    let dir = scratch("hand");
    direct(&dir);
    let aircraft = AIRCRAFT.replace("ENGINE", "eng").replace(
        "</location>",
        "</location>\n        <orient unit=\"DEG\"> <roll> 30 </roll> <pitch> 10 </pitch> <yaw> 5 </yaw> </orient>",
    );
    let path = write(&dir, "a.xml", &aircraft);
    write(&dir, "eng.xml", ENGINE);
    // The CG 100 in ahead of the thruster (structural x aft) and 10 in below it.
    let cg = [0.0, 0.0, -10.0 * INCH];
    let p = propulsion::read_file(&path, &dir, cg, &mut resolve).unwrap();
    let extra = ["X", "Y", "Z", "L", "M", "N"]
        .iter()
        .zip(p.loads.clone())
        .map(|(n, e)| (n.to_string(), e))
        .collect();
    let g = graph(&p.engines, extra);
    // Sea level (density altitude 0), Mach 0.5, throttle 0.5, N2 at 80 % (n2 = 0.5).
    let rho = SEA_LEVEL;
    let inputs: HashMap<String, f64> = [
        ("mach", 0.5),
        ("density", rho),
        ("throttle[0]", 0.5),
        ("propulsion/engine[0]/n1", 65.0),
        ("propulsion/engine[0]/n2", 80.0),
    ]
    .iter()
    .map(|(n, x)| (n.to_string(), *x))
    .collect();
    let v = eval(&g, &inputs);
    assert!(v("density-altitude").abs() < 1e-6);
    // idle = 1000 * 0.15 = 150; dry = 150 + 850 * 1.1 * 0.25 = 383.75 lbf.
    let thrust = v("propulsion/engine[0]/thrust-lbs");
    assert!((thrust - 383.75).abs() < 1e-9, "{thrust}");
    // At their targets (N1 30 + 0.5 * 70, N2 60 + 0.5 * 40) the spools rest; the
    // spools start there, at half throttle, where trim starts the throttle.
    let initial: Vec<f64> = p.engines[0].states.iter().map(|s| s.initial).collect();
    assert_eq!(initial, [65.0, 80.0]);
    assert_eq!(v("propulsion/engine[0]/n1-rate"), 0.0);
    assert_eq!(v("propulsion/engine[0]/n2-rate"), 0.0);
    // Along (cos 10 cos 5, cos 10 sin 5, -sin 10) in body axes, roll aside.
    let (p10, y5) = (10f64.to_radians(), 5f64.to_radians());
    let f = thrust * LBF;
    let d = [p10.cos() * y5.cos(), p10.cos() * y5.sin(), -p10.sin()];
    for (k, axis) in ["X", "Y", "Z"].iter().enumerate() {
        assert!((v(axis) - f * d[k]).abs() < 1e-9 * f, "{axis}");
    }
    // The thruster at r = (-100 in, 0, -10 in) from the CG in body axes (aft, and
    // above: z down). Its push to the right (yaw 5 deg) above the CG rolls right wing
    // down, L = 10 in F cos 10 sin 5; the thrust line above the CG and the upward tilt
    // aft of it both pitch the nose down, M = -F (10 in cos 10 cos 5 + 100 in sin 10);
    // the push to the right aft of the CG yaws the nose left, N = -100 in F cos 10 sin 5.
    let m = [
        10.0 * INCH * f * p10.cos() * y5.sin(),
        -f * INCH * (10.0 * p10.cos() * y5.cos() + 100.0 * p10.sin()),
        -100.0 * INCH * f * p10.cos() * y5.sin(),
    ];
    for (k, axis) in ["L", "M", "N"].iter().enumerate() {
        assert!(
            (v(axis) - m[k]).abs() < 1e-9 * f,
            "{axis}: {} {}",
            v(axis),
            m[k]
        );
    }
    // Above its target N2 falls at 3 r: r = 90 / 4 / (1 + 3 (1 - 0.6)^3) at sigma 1,
    // n = 0.5 + 0.1 (N2 80 %, throttle 0 for a target of 60 %).
    let mut idle = inputs.clone();
    idle.insert("throttle[0]".into(), 0.0);
    let r = 90.0 / 4.0 / (1.0 + 3.0 * 0.4f64.powi(3));
    let n2_rate = eval(&g, &idle)("propulsion/engine[0]/n2-rate");
    assert!((n2_rate + 3.0 * r).abs() < 1e-9, "{n2_rate} {r}");
    let n1_rate = eval(&g, &idle)("propulsion/engine[0]/n1-rate");
    assert!((n1_rate + 2.4 * r).abs() < 1e-9, "{n1_rate} {r}");
}

/// JSBSim 1.3.3 takes an engine file from the aircraft folder's `Engines/` before the
/// engine folder, and never from the aircraft folder itself.
#[test]
fn engine_files_are_found_where_jsbsim_finds_them() {
    let dir = scratch("lookup");
    let (aircraft, engines) = (dir.join("aircraft"), dir.join("engine"));
    std::fs::create_dir_all(aircraft.join("Engines")).unwrap();
    std::fs::create_dir_all(&engines).unwrap();
    direct(&engines);
    let path = write(&aircraft, "a.xml", &AIRCRAFT.replace("ENGINE", "eng"));
    let milthrust = |p: &Propulsion| {
        let g = graph(&p.engines, vec![]);
        let inputs: HashMap<String, f64> = [
            ("mach", 0.0),
            ("density", SEA_LEVEL),
            ("throttle[0]", 0.0),
            ("propulsion/engine[0]/n1", 30.0),
            ("propulsion/engine[0]/n2", 60.0),
        ]
        .iter()
        .map(|(n, x)| (n.to_string(), *x))
        .collect();
        // At idle the thrust is milthrust IdleThrust, IdleThrust(0, sea level) = 0.1.
        eval(&g, &inputs)("propulsion/engine[0]/thrust-lbs") / 0.1
    };
    let read = || propulsion::read_file(&path, &engines, [0.0; 3], &mut resolve).unwrap();
    write(&engines, "eng.xml", ENGINE);
    write(
        &aircraft,
        "eng.xml",
        &ENGINE.replace("<milthrust> 1000", "<milthrust> 3000"),
    );
    assert!((milthrust(&read()) - 1000.0).abs() < 1e-6);
    write(
        &aircraft.join("Engines"),
        "eng.xml",
        &ENGINE.replace("<milthrust> 1000", "<milthrust> 2000"),
    );
    assert!((milthrust(&read()) - 2000.0).abs() < 1e-6);
}
