//! DAVE-ML models against their own check data (the files' `staticShot`s, which NASA
//! generated from the models' source scripts), and the reader's refusals of bad files.

use std::path::Path;

use sixdof::daveml::{check, DaveModel};

fn nesc(file: &str) -> DaveModel {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../aircraft/f16-nesc")
        .join(file);
    DaveModel::read(&path).unwrap()
}

/// Every output of every shot within the file's tolerance; returns (shots, outputs).
fn all_pass(model: &DaveModel) -> (usize, usize) {
    let results = check::check(model).unwrap();
    let mut outputs = 0;
    for shot in &results {
        for c in shot.outputs.iter().chain(&shot.internal) {
            assert!(
                c.pass,
                "{}: shot '{}': {} expected {} got {} (tol {})",
                model.file, shot.name, c.id, c.expected, c.actual, c.tolerance
            );
        }
        outputs += shot.outputs.len();
    }
    (results.len(), outputs)
}

#[test]
fn f16_aero_passes_all_16_static_shots() {
    let model = nesc("F16_aero.dml");
    assert_eq!(all_pass(&model), (16, 16 * 9));
}

#[test]
fn f16_prop_passes_all_9_static_shots() {
    let model = nesc("F16_prop.dml");
    assert_eq!(all_pass(&model), (9, 9 * 6));
}

/// A DAVE-ML file of the given body (variables, tables, functions, check data).
fn dml(body: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<!DOCTYPE DAVEfunc PUBLIC "-//AIAA//DTD for Flight Dynamic Models - Functions 2.0//EN"
  "http://www.daveml.org/DTDs/2p0/DAVEfunc.dtd">
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
  <fileHeader name="test model"><fileVersion>1</fileVersion></fileHeader>
  <variableDef name="x" varID="x" units="nd"><isInput/></variableDef>
{body}
</DAVEfunc>
"#
    )
}

fn calc(id: &str, math: &str) -> String {
    format!(
        r#"<variableDef name="{id}" varID="{id}" units="nd"><calculation>
  <math xmlns="http://www.w3.org/1998/Math/MathML">{math}</math></calculation></variableDef>"#
    )
}

/// The value of `id` with input `x`.
fn value_of(text: &str, x: f64, id: &str) -> f64 {
    let model = DaveModel::parse(text, "test.dml").unwrap();
    let graph = check::standalone_graph(&model).unwrap();
    let mut work = graph.workspace::<f64>();
    graph.eval(&[x], &mut work);
    work.value(graph.index(id).unwrap())
}

#[test]
fn mathml_operators_by_hand() {
    let cases: [(&str, f64, f64); 22] = [
        ("<apply><plus/><ci>x</ci><cn>2</cn><cn>3</cn></apply>", 1.5, 6.5),
        ("<apply><minus/><ci>x</ci><cn>2</cn></apply>", 1.5, -0.5),
        ("<apply><minus/><ci>x</ci></apply>", 1.5, -1.5),
        ("<apply><times/><ci>x</ci><cn>2</cn><cn>3</cn></apply>", 1.5, 9.0),
        ("<apply><divide/><cn>3</cn><ci>x</ci></apply>", 1.5, 2.0),
        ("<apply><power/><ci>x</ci><cn>3</cn></apply>", -2.0, -8.0),
        ("<apply><abs/><ci>x</ci></apply>", -2.0, 2.0),
        ("<apply><root/><ci>x</ci></apply>", 9.0, 3.0),
        ("<apply><root/><degree><cn>3</cn></degree><ci>x</ci></apply>", 8.0, 2.0),
        ("<apply><log/><ci>x</ci></apply>", 1000.0, 3.0),
        ("<apply><log/><logbase><cn>2</cn></logbase><ci>x</ci></apply>", 8.0, 3.0),
        ("<apply><floor/><ci>x</ci></apply>", -1.5, -2.0),
        ("<apply><ceiling/><ci>x</ci></apply>", -1.5, -1.0),
        ("<apply><max/><ci>x</ci><cn>2</cn><cn>7</cn></apply>", 1.0, 7.0),
        ("<apply><min/><ci>x</ci><cn>2</cn><cn>7</cn></apply>", 1.0, 1.0),
        ("<apply><arctan/><ci>x</ci></apply>", 1.0, std::f64::consts::FRAC_PI_4),
        (
            r#"<apply><csymbol definitionURL="http://daveml.org/function_spaces.html#atan2" encoding="text">atan2</csymbol><ci>x</ci><cn>-1</cn></apply>"#,
            1.0,
            3.0 * std::f64::consts::FRAC_PI_4,
        ),
        ("<apply><and/><apply><gt/><ci>x</ci><cn>0</cn></apply><apply><leq/><ci>x</ci><cn>1</cn></apply></apply>", 1.0, 1.0),
        ("<apply><or/><apply><lt/><ci>x</ci><cn>0</cn></apply><apply><geq/><ci>x</ci><cn>2</cn></apply></apply>", 1.0, 0.0),
        ("<apply><not/><apply><eq/><ci>x</ci><cn>1</cn></apply></apply>", 1.0, 0.0),
        ("<apply><neq/><ci>x</ci><cn>1</cn></apply>", 2.0, 1.0),
        (
            "<piecewise><piece><cn>10</cn><apply><lt/><ci>x</ci><cn>0</cn></apply></piece><piece><cn>20</cn><apply><lt/><ci>x</ci><cn>1</cn></apply></piece><otherwise><apply><times/><pi/><ci>x</ci></apply></otherwise></piecewise>",
            2.0,
            2.0 * std::f64::consts::PI,
        ),
    ];
    for (math, x, expected) in cases {
        let got = value_of(&dml(&calc("y", math)), x, "y");
        assert!(
            (got - expected).abs() < 1e-12,
            "{math}: {got} != {expected}"
        );
    }
    // e-notation numbers, exp, ln, trigonometry.
    let text = dml(&calc(
        "y",
        r#"<apply><plus/><cn type="e-notation">1.5<sep/>2</cn><apply><ln/><apply><exp/><ci>x</ci></apply></apply><apply><sin/><apply><arcsin/><cn>0.5</cn></apply></apply><apply><cos/><apply><arccos/><cn>0.25</cn></apply></apply><apply><tan/><cn>0</cn></apply><apply><sqrt/><cn>16</cn></apply></apply>"#,
    ));
    let got = value_of(&text, 0.75, "y");
    assert!(
        (got - (150.0 + 0.75 + 0.5 + 0.25 + 4.0)).abs() < 1e-12,
        "{got}"
    );
}

#[test]
fn limits_and_tables_with_each_extrapolation() {
    let body = r#"
<variableDef name="c" varID="c" units="nd" minValue="-1" maxValue="2">
  <calculation><math xmlns="http://www.w3.org/1998/Math/MathML"><ci>x</ci></math></calculation></variableDef>
<variableDef name="y" varID="y" units="nd"/>
<variableDef name="z" varID="z" units="nd"/>
<breakpointDef bpID="X"><bpVals>0, 1, 3</bpVals></breakpointDef>
<function name="f">
  <independentVarRef varID="x" extrapolate="both"/>
  <dependentVarRef varID="y"/>
  <functionDefn><griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="X"/></breakpointRefs>
    <dataTable>10, 20, 60</dataTable></griddedTableDef></functionDefn>
</function>
<function name="g">
  <independentVarRef varID="x" extrapolate="neither"/>
  <dependentVarRef varID="z"/>
  <functionDefn><griddedTableRef gtID="T"/></functionDefn>
</function>
<griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="X"/></breakpointRefs>
  <dataTable>10, 20, 60</dataTable></griddedTableDef>"#;
    let text = dml(body);
    assert_eq!(value_of(&text, 5.0, "c"), 2.0);
    assert_eq!(value_of(&text, -3.0, "c"), -1.0);
    // Inside: (20 + 60)/2 at x = 2. Outside: the end cell's slope (20/unit) or clamped.
    assert_eq!(value_of(&text, 2.0, "y"), 40.0);
    assert_eq!(value_of(&text, 4.0, "y"), 80.0);
    assert_eq!(value_of(&text, -1.0, "y"), 0.0);
    assert_eq!(value_of(&text, 4.0, "z"), 60.0);
    assert_eq!(value_of(&text, -1.0, "z"), 10.0);
}

/// The error of a bad file, as displayed.
fn refusal(text: &str) -> String {
    match DaveModel::parse(text, "bad.dml").and_then(|m| check::check(&m).map(|_| ())) {
        Ok(()) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_files_are_refused_with_file_line_and_element() {
    let e = refusal("<DAVEfunc><variableDef name='a'</DAVEfunc>");
    assert!(e.starts_with("bad.dml:1:"), "{e}");
    let e = refusal(&dml(&calc("y", "<apply><sinh/><ci>x</ci></apply>")));
    assert!(e.contains("bad.dml:8:") && e.contains("'sinh'"), "{e}");
    let e = refusal(&dml(&calc(
        "y",
        "<apply><plus/><ci>x</ci><ci>nothing</ci></apply>",
    )));
    assert!(e.contains("bad.dml:7:") && e.contains("'nothing'"), "{e}");
    let cycle = calc("a", "<ci>b</ci>") + &calc("b", "<apply><plus/><ci>a</ci><ci>x</ci></apply>");
    let e = refusal(&dml(&cycle));
    assert!(e.contains("cycle") && e.contains("a -> b -> a"), "{e}");
    let table = |bp: &str, data: &str| {
        dml(&format!(
            r#"<variableDef name="y" varID="y" units="nd"/>
<breakpointDef bpID="X"><bpVals>{bp}</bpVals></breakpointDef>
<function name="f"><independentVarRef varID="x"/><dependentVarRef varID="y"/>
<functionDefn><griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="X"/></breakpointRefs>
<dataTable>{data}</dataTable></griddedTableDef></functionDefn></function>"#
        ))
    };
    let e = refusal(&table("0, 1, 2", "1, 2"));
    assert!(
        e.contains("bad.dml:10:") && e.contains("2 values for 3 grid points"),
        "{e}"
    );
    let e = refusal(&table("0, 2, 1", "1, 2, 3"));
    assert!(e.contains("bad.dml:8:") && e.contains("increase"), "{e}");
    let e = refusal(&table("0, 1", "1, x2"));
    assert!(e.contains("'x2' is not a number"), "{e}");
    let shot = r#"<checkData><staticShot name="s"><checkInputs><signal>
<signalName>nothing</signalName><signalValue>1</signalValue></signal></checkInputs></staticShot></checkData>"#;
    let e = refusal(&dml(shot));
    assert!(
        e.contains("bad.dml:7:") && e.contains("no variable 'nothing'"),
        "{e}"
    );
    let e = refusal(&dml(r#"<ungriddedTableDef utID="u"/>"#));
    assert!(e.contains("ungridded"), "{e}");
    let e = refusal(&dml(
        r#"<variableDef name="y" varID="y" units="nd"/><function name="f">
<independentVarPts varID="x" interpolate="cubic">0, 1</independentVarPts>
<dependentVarPts varID="y">0, 1</dependentVarPts></function>"#,
    ));
    assert!(
        e.contains("bad.dml:8:") && e.contains("interpolate 'cubic'"),
        "{e}"
    );
}

#[test]
fn a_missed_check_value_is_reported() {
    let shot = r#"<variableDef name="y" varID="y" units="nd"><calculation><math xmlns="http://www.w3.org/1998/Math/MathML"><apply><times/><cn>2</cn><ci>x</ci></apply></math></calculation><isOutput/></variableDef>
<checkData><staticShot name="s">
<checkInputs><signal><signalName>x</signalName><signalValue>1.5</signalValue></signal></checkInputs>
<checkOutputs><signal><signalName>y</signalName><signalValue>3.001</signalValue><tol>0.01</tol></signal></checkOutputs>
</staticShot><staticShot name="t">
<checkInputs><signal><signalName>x</signalName><signalValue>1.5</signalValue></signal></checkInputs>
<checkOutputs><signal><signalName>y</signalName><signalValue>3.1</signalValue><tol>0.01</tol></signal></checkOutputs>
</staticShot></checkData>"#;
    let model = DaveModel::parse(&dml(shot), "t.dml").unwrap();
    let results = check::check(&model).unwrap();
    assert!(results[0].pass() && !results[1].pass());
    assert_eq!(results[1].outputs[0].actual, 3.0);
}

mod nasa_f16 {
    //! The DAVE-ML F-16 (`f16-nesc`) against NASA's simulations of check case 11
    //! (NASA TM-2015-218675; the t = 0 rows of `Atmos_11_sim_0{2,4,5}.csv` of the check
    //! cases' data) and against the built-in Stevens & Lewis F-16.

    use super::*;
    use sixdof::aircraft::builtin;
    use sixdof::aircraft::{Aircraft, ForceModel};
    use sixdof::trim::{trim, Condition, TrimPoint, TrimSpec};
    use sixdof::units::{DEGREE, FOOT};

    /// Pounds-force to newtons.
    const LBF: f64 = 4.448_221_615_260_5;

    fn case_11(aircraft: &Aircraft) -> TrimPoint {
        let spec = TrimSpec {
            altitude: 10_013.0 * FOOT,
            airspeed: 400.0 * std::f64::consts::SQRT_2 * FOOT,
            condition: Condition::WingsLevel { gamma: 0.0 },
        };
        trim(aircraft, &spec).unwrap()
    }

    #[test]
    fn trim_gives_nasas_initial_pitch_attitude_of_case_11() {
        let tp = case_11(&builtin::get("f16-nesc").unwrap());
        let theta = tp.state.theta / DEGREE;
        // sims 04 and 05 (J2 gravity, rotating WGS-84 Earth): 2.638726, 2.638926 deg;
        // sim 02 (trimmed with a small bank): 2.643331 deg. On a flat Earth with 9.80665
        // m/s^2 the trim sits between these and the constant-gravity Simulink trim of the
        // F-16 package's README, 2.6538 deg.
        for nasa in [2.638726, 2.638926, 2.643331] {
            assert!(
                (theta - nasa).abs() < 0.05,
                "theta {theta} deg against NASA's {nasa}"
            );
        }
        assert!(
            (theta - 2.6538).abs() < 0.002,
            "theta {theta} deg against the README's trim"
        );
        // The README's trim: elevator -3.2410 deg, power lever 13.9019 %.
        assert!(
            (tp.controls.elevator / DEGREE + 3.2410).abs() < 0.005,
            "{:?}",
            tp.controls
        );
        assert!(
            (tp.controls.throttle - 0.139019).abs() < 5e-4,
            "{:?}",
            tp.controls
        );
    }

    #[test]
    fn aerodynamic_body_forces_at_trim_match_nasas_within_half_a_percent() {
        let aircraft = builtin::get("f16-nesc").unwrap();
        let tp = case_11(&aircraft);
        // The aerodynamic model alone, evaluated through its own standalone graph (the
        // file's units) at the trimmed air data: an independent path from the vehicle's.
        let aero = nesc("F16_aero.dml");
        let graph = check::standalone_graph(&aero).unwrap();
        let mut work = graph.workspace::<f64>();
        let inputs: Vec<f64> = aero
            .variables
            .iter()
            .filter(|v| v.is_input)
            .map(|v| match v.id.as_str() {
                "vt" => tp.outputs.airspeed / FOOT,
                "alpha" => tp.outputs.alpha / DEGREE,
                "el" => tp.controls.elevator / DEGREE,
                _ => 0.0,
            })
            .collect();
        graph.eval(&inputs, &mut work);
        let qs = tp.outputs.dynamic_pressure * aircraft.geometry.wing_area;
        let x = qs * work.value(graph.index("cx").unwrap()) / LBF;
        let z = qs * work.value(graph.index("cz").unwrap()) / LBF;
        // aero_bodyForce_lbf_X and _Z at t = 0, sims 04 and 05.
        for (nasa_x, nasa_z) in [
            (-1420.44198427, -20401.3025899),
            (-1420.32690405, -20401.3005456),
        ] {
            assert!(
                (x / nasa_x - 1.0).abs() < 0.005,
                "X {x} lbf against NASA's {nasa_x}"
            );
            assert!(
                (z / nasa_z - 1.0).abs() < 0.005,
                "Z {z} lbf against NASA's {nasa_z}"
            );
        }
        // The vehicle's own loads (its units converted at the edge) agree with that
        // path: the engine gives no Z force, so Z is the aerodynamic force alone.
        let s = &tp.state;
        let flight = sixdof::eom::flight_state(
            &aircraft,
            &[s.u, s.v, s.w],
            &[s.p, s.q, s.r],
            s.altitude,
            &[s.phi, s.theta, s.psi],
        );
        let loads = aircraft
            .aerodynamics
            .loads(&aircraft.geometry, &flight, &tp.controls, &[]);
        assert!(
            (loads.force[2] / LBF / z - 1.0).abs() < 1e-9,
            "{} against {z}",
            loads.force[2] / LBF
        );
    }
}

mod two_f16s {
    //! The DAVE-ML F-16 and the built-in Stevens & Lewis F-16 share their data source;
    //! here their aerodynamic coefficients, trims and linear models are compared
    //! (`docs/daveml.md` gives the differences and their reasons).

    use super::*;
    use sixdof::aircraft::builtin::{self, F16Options};
    use sixdof::aircraft::{Aircraft, FlightState, ForceModel};
    use sixdof::linearize::{linearize, Axes};
    use sixdof::modes::analyze;
    use sixdof::state::Controls;
    use sixdof::trim::{trim, Condition, TrimPoint, TrimSpec};
    use sixdof::units::{DEGREE, FOOT};

    /// The file's own pi (its `rtd = 180/3.14159265`).
    #[allow(clippy::approx_constant)]
    const FILE_PI: f64 = 3.14159265;

    /// A dozen conditions across the envelope: alpha, beta (deg), p, q, r (rad/s),
    /// elevator, aileron, rudder (deg), at 500 ft/s.
    const CONDITIONS: [[f64; 8]; 12] = [
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [5.0, 0.0, 0.0, 0.0, 0.0, -3.0, 0.0, 0.0],
        [-7.5, 2.0, 0.1, -0.1, 0.05, 10.0, 5.0, -5.0],
        [12.0, -4.0, -0.3, 0.2, -0.1, -12.0, -8.0, 10.0],
        [17.5, 8.0, 0.5, 0.4, 0.3, 6.0, 12.0, 20.0],
        [22.0, -12.0, 1.0, -0.5, -0.4, -20.0, -15.0, -25.0],
        [27.5, 15.0, -0.8, 0.1, 0.6, 18.0, 20.0, 28.0],
        [33.0, -20.0, 0.2, -0.2, -0.2, 0.0, -20.0, -12.0],
        [38.0, 25.0, -1.2, 0.6, 0.8, -24.0, 10.0, 15.0],
        [42.5, -28.0, 0.4, -0.8, -0.9, 24.0, -10.0, -30.0],
        [2.5, 1.0, 2.0, 0.3, -1.5, 2.0, 21.0, 30.0],
        [9.0, -1.5, -2.5, -0.9, 2.0, -9.0, -21.0, -30.0],
    ];

    fn flight(c: &[f64; 8]) -> FlightState<f64> {
        let v = 500.0 * FOOT;
        let density = 1.0;
        FlightState {
            airspeed: v,
            alpha: c[0] * DEGREE,
            beta: c[1] * DEGREE,
            omega: [c[2], c[3], c[4]],
            altitude: 0.0,
            density,
            speed_of_sound: 340.0,
            dynamic_pressure: 0.5 * density * v * v,
            attitude: [0.0; 3],
            place: sixdof::aircraft::Place::zero(),
        }
    }

    #[test]
    fn coefficients_agree_at_a_dozen_conditions() {
        let sl = builtin::f16(&F16Options::default());
        let aero = nesc("F16_aero.dml");
        let graph = check::standalone_graph(&aero).unwrap();
        let mut work = graph.workspace::<f64>();
        let g = &sl.geometry;
        let mut differing = 0;
        for c in &CONDITIONS {
            let f = flight(c);
            let controls = Controls::new(c[5] * DEGREE, c[6] * DEGREE, c[7] * DEGREE, 0.0);
            let loads = sl.aerodynamics.loads(g, &f, &controls, &[0.0]);
            let qs = f.dynamic_pressure * g.wing_area;
            let book = [
                loads.force[0] / qs,
                loads.force[1] / qs,
                loads.force[2] / qs,
                loads.moment[0] / (qs * g.span),
                loads.moment[1] / (qs * g.chord),
                loads.moment[2] / (qs * g.span),
            ];
            let inputs: Vec<f64> = aero
                .variables
                .iter()
                .filter(|v| v.is_input)
                .map(|v| match v.id.as_str() {
                    "vt" => 500.0,
                    "alpha" => c[0],
                    "beta" => c[1],
                    "p" => c[2],
                    "q" => c[3],
                    "r" => c[4],
                    "el" => c[5],
                    "ail" => c[6],
                    "rdr" => c[7],
                    other => panic!("input {other}"),
                })
                .collect();
            graph.eval(&inputs, &mut work);
            let nasa =
                ["cx", "cy", "cz", "cl", "cm", "cn"].map(|id| work.value(graph.index(id).unwrap()));
            let d: Vec<f64> = (0..6).map(|k| (book[k] - nasa[k]).abs()).collect();
            // CX, CY, Cm: the same tables and build-up, to rounding.
            for k in [0, 1, 4] {
                assert!(
                    d[k] < 1e-12,
                    "{c:?}: coefficient {k}: {} against {}",
                    book[k],
                    nasa[k]
                );
            }
            // CZ: the book's (beta/57.3)^2 against the file's (beta/(180/3.14159265))^2.
            let beta2 = (c[1] / 57.3).powi(2) - (c[1] * FILE_PI / 180.0).powi(2);
            assert!(
                d[2] < 2.5 * beta2.abs() + 1e-12,
                "{c:?}: CZ {} against {}",
                book[2],
                nasa[2]
            );
            // Cl: the file's Cl(alpha, |beta|) is more negative at alpha 15 to 25 deg (18
            // of 84 entries, up to 0.021) and its dCl/d(rudder) is 0 where the book's is
            // -0.002 (beta -10, alpha 30 deg); elsewhere the same.
            let inside = c[0] > 10.0 && c[0] < 30.0 && c[1] != 0.0;
            assert!(
                d[3] < if inside { 0.021 } else { 1e-12 },
                "{c:?}: Cl {} against {}",
                book[3],
                nasa[3]
            );
            // Cn: one entry of dCn/d(aileron) differs by 0.001 (beta -20, alpha 35 deg).
            assert!(
                d[5] < 0.001 * c[6].abs() / 20.0 + 1e-12,
                "{c:?}: Cn {} against {}",
                book[5],
                nasa[5]
            );
            if inside {
                differing += 1;
            }
        }
        assert_eq!(
            differing, 4,
            "the conditions in the changed part of the Cl table"
        );
    }

    #[test]
    fn trims_and_modes_agree() {
        // Both with the CG at the moment reference, 0.35 cbar.
        let sl = builtin::f16(&F16Options::default());
        let mut nasa = builtin::get("f16-nesc").unwrap();
        nasa.set("xcg", 0.35).unwrap();
        for (altitude_ft, speed_ft_s) in [(0.0, 502.0), (10_000.0, 600.0), (25_000.0, 800.0)] {
            let spec = TrimSpec {
                altitude: altitude_ft * FOOT,
                airspeed: speed_ft_s * FOOT,
                condition: Condition::WingsLevel { gamma: 0.0 },
            };
            let (a, b) = (trim(&sl, &spec).unwrap(), trim(&nasa, &spec).unwrap());
            // The weights differ by 0.03 % (20 490.4 lbf at 32.17 ft/s^2 against 20 500
            // lbm at 9.80665 m/s^2), the rest is the same data.
            let d_alpha = (a.outputs.alpha - b.outputs.alpha) / DEGREE;
            let d_el = (a.controls.elevator - b.controls.elevator) / DEGREE;
            assert!(
                d_alpha.abs() < 0.01 && d_el.abs() < 0.01,
                "{altitude_ft} ft: {d_alpha} {d_el}"
            );
            // Same thrust, through different throttle gearings (the book's 64.94 % power
            // at 0.77 throttle; the file's power lever 100 % per unit): compare the power.
            let book_power = sixdof::aircraft::f16::commanded_power(a.controls.throttle);
            assert!(
                (book_power - 100.0 * b.controls.throttle).abs() < 0.1,
                "{altitude_ft} ft: power {book_power} against {}",
                100.0 * b.controls.throttle
            );
            let modes = |tp: &TrimPoint, ac: &Aircraft| {
                analyze(&linearize(ac, tp, Axes::Stability)).unwrap()
            };
            let (ma, mb) = (modes(&a, &sl), modes(&b, &nasa));
            for model in ["longitudinal", "lateral"] {
                let roots = |m: &[sixdof::modes::ModalAnalysis]| {
                    let mut r: Vec<_> = m
                        .iter()
                        .find(|x| x.model == model)
                        .unwrap()
                        .modes
                        .iter()
                        .map(|x| x.eigenvalue)
                        .collect();
                    r.sort_by(|a, b| a.re.total_cmp(&b.re));
                    r
                };
                let (ra, rb) = (roots(&ma), roots(&mb));
                assert_eq!(ra.len(), rb.len());
                for (la, lb) in ra.iter().zip(&rb) {
                    // 1 % of the root, or 0.002 1/s for the slow ones.
                    assert!(
                        (la - lb).norm() < (0.01 * la.norm()).max(2e-3),
                        "{altitude_ft} ft {model}: {la} against {lb}"
                    );
                }
            }
        }
    }
}

mod control_laws {
    //! NASA's F-16 control laws (F16_control.dml, F16_gnc.dml): evaluated by hand at
    //! points their own descriptions fix, and the closed loop of the stability
    //! augmentation against the bare airframe.

    use super::*;
    use sixdof::aircraft::{builtin, file, Aircraft};
    use sixdof::linearize::{full_model, Axes};
    use sixdof::trim::{trim, Condition, TrimSpec};
    use sixdof::units::FOOT;

    /// The values of `outputs` with the given inputs (by varID; the others at their
    /// initial value or 0).
    fn evaluate(model: &DaveModel, given: &[(&str, f64)], outputs: &[&str]) -> Vec<f64> {
        let graph = check::standalone_graph(model).unwrap();
        let mut work = graph.workspace::<f64>();
        let inputs: Vec<f64> = model
            .variables
            .iter()
            .filter(|v| v.is_input)
            .map(|v| {
                given
                    .iter()
                    .find(|(id, _)| *id == v.id)
                    .map_or(v.initial.unwrap_or(0.0), |(_, x)| *x)
            })
            .collect();
        graph.eval(&inputs, &mut work);
        outputs
            .iter()
            .map(|id| work.value(graph.index(id).unwrap()))
            .collect()
    }

    #[test]
    fn with_both_loops_off_the_control_law_gives_its_trim_controls() {
        // The check cases' README: el = -25 longStkTrim, ail = rdr = 0, PWR = 100
        // throttleTrim, with the file's trimmed stick 0.1296382327486013 and throttle
        // 0.1390191130965607 (the F-16 package's trim: elevator -3.2410 deg, PLA 13.9019 %).
        let law = nesc("F16_control.dml");
        let out = evaluate(
            &law,
            &[("sasOn", 0.0), ("apOn", 0.0)],
            &["el", "ail", "rdr", "PWR"],
        );
        assert!(
            (out[0] + 25.0 * 0.1296382327486013).abs() < 1e-12,
            "{out:?}"
        );
        assert_eq!((out[1], out[2]), (0.0, 0.0));
        assert!((out[3] - 13.90191130965607).abs() < 1e-12, "{out:?}");
        // A full aft stick saturates: el = -25 deg, whatever the trim offset.
        let out = evaluate(
            &law,
            &[("sasOn", 0.0), ("apOn", 0.0), ("longStk", 1.0)],
            &["el"],
        );
        assert_eq!(out[0], -25.0);
    }

    #[test]
    fn the_guidance_law_places_the_north_pole_circle() {
        // Lateral deviation from the 3 nmi circle about the pole: 60 nmi/deg x 6076.12
        // ft/nmi x (90 - lat) - 3 x 6076.12 ft; zero on the circle (lat 89.95 deg).
        let gnc = nesc("F16_gnc.dml");
        for (lat, expected) in [(89.95, 0.0), (89.9, 18_228.36), (89.0, 346_338.84)] {
            let out = evaluate(
                &gnc,
                &[("circlePoleSW", 1.0), ("ownshipN_deg", lat)],
                &["latOffset"],
            );
            assert!((out[0] - expected).abs() < 1e-6, "lat {lat}: {out:?}");
        }
    }

    fn with_sas() -> Aircraft {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../aircraft/f16-nesc/f16-nesc-sas.toml");
        file::load(&path).unwrap()
    }

    /// The eigenvalues of the full model at case 11's condition with the CG at `xcg`,
    /// without heading, north and east: over the flat Earth no force depends on them,
    /// so their roots are exactly 0, and left in they make a defective zero eigenvalue
    /// whose computed roots scatter about 0 by the cube root of rounding (1e-6).
    fn roots(mut aircraft: Aircraft, xcg: f64) -> Vec<sixdof::lti::Complex> {
        aircraft.set("xcg", xcg).unwrap();
        let spec = TrimSpec {
            altitude: 10_013.0 * FOOT,
            airspeed: 400.0 * std::f64::consts::SQRT_2 * FOOT,
            condition: Condition::WingsLevel { gamma: 0.0 },
        };
        let tp = trim(&aircraft, &spec).unwrap();
        assert!(tp.residual < 1e-9, "{}", tp.residual);
        let a = full_model(&aircraft, &tp, Axes::Body).a;
        let kept: Vec<usize> = (0..a.nrows()).filter(|k| !(8..11).contains(k)).collect();
        let a = nalgebra::DMatrix::from_fn(kept.len(), kept.len(), |i, j| a[(kept[i], kept[j])]);
        sixdof::lti::eigen::eigenvalues(&a)
    }

    #[test]
    fn the_augmented_aircraft_holds_its_trim_in_simulation() {
        // The law feeds back theta and phi: the quaternion simulation must give it the
        // Euler angles (a zero attitude would read as a 2.65 deg pitch error and pitch
        // the aircraft away within a second).
        use sixdof::simulate::{simulate, Method, Options};
        let aircraft = with_sas();
        let spec = TrimSpec {
            altitude: aircraft.reference.altitude,
            airspeed: aircraft.reference.speed,
            condition: Condition::WingsLevel { gamma: 0.0 },
        };
        let tp = trim(&aircraft, &spec).unwrap();
        let options = Options {
            duration: 10.0,
            dt: 0.01,
            method: Method::Rk4,
            inputs: vec![],
        };
        let history = simulate(&aircraft, &tp.state, &tp.controls, &options).unwrap();
        let last = history.samples.last().unwrap();
        assert!(
            (last.state.theta - tp.state.theta).abs() < 1e-6,
            "{:?}",
            last.state
        );
        assert!(
            (last.outputs.airspeed - tp.outputs.airspeed).abs() < 1e-5,
            "{:?}",
            last.outputs
        );
    }

    #[test]
    fn the_stability_augmentation_stabilises_the_relaxed_airframe() {
        // With the CG at the moment reference (0.35 cbar) the bare airframe's short
        // period has a real root in the right half-plane; the LQR augmentation of
        // F16_control.dml moves every root of the closed loop to the left.
        let unstable = |r: &[sixdof::lti::Complex]| r.iter().filter(|l| l.re > 0.0).count();
        let bare = roots(builtin::get("f16-nesc").unwrap(), 0.35);
        assert!(unstable(&bare) >= 1, "{bare:?}");
        let mut off = with_sas();
        off.set("sas", 0.0).unwrap();
        // The law with its loops off is the bare airframe again.
        assert_eq!(unstable(&roots(off, 0.35)), unstable(&bare));
        let closed = roots(with_sas(), 0.35);
        assert_eq!(unstable(&closed), 0, "{closed:?}");
        // And the augmented short period is well damped: its slowest non-navigation
        // root is not creeping along the axis.
        let fastest_real = closed.iter().map(|l| l.re).fold(0.0, f64::min);
        assert!(fastest_real < -1.0, "{closed:?}");
    }
}

mod vehicle_files {
    //! Aircraft files of DAVE-ML components that are wrong: each refused with the
    //! aircraft file's line and what is wrong.

    use sixdof::aircraft::file;

    const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../aircraft/f16-nesc");

    /// The built-in f16-nesc file with `from` replaced by `to`, loaded from a scratch
    /// file whose components are NASA's files (absolute paths).
    fn refusal(from: &str, to: &str) -> String {
        let text = std::fs::read_to_string(format!("{DIR}/f16-nesc.toml")).unwrap();
        assert!(text.contains(from), "{from}");
        let text = text
            .replace(from, to)
            .replace("file = \"F16_", &format!("file = \"{DIR}/F16_"));
        let path = std::env::temp_dir().join(format!("sixdof-daveml-{}.toml", std::process::id()));
        std::fs::write(&path, text).unwrap();
        let e = file::load(&path).map(|_| ()).unwrap_err().to_string();
        std::fs::remove_file(&path).unwrap();
        e
    }

    #[test]
    fn mapping_mistakes_are_refused_with_the_line() {
        let e = refusal("el = \"elevator\"", "el = \"elevatorr\"");
        assert!(
            e.contains(":35:") && e.contains("'elevatorr' is neither"),
            "{e}"
        );
        let e = refusal("vt = \"airspeed\"", "vt = \"alpha\"");
        assert!(
            e.contains("vt is in ft_s, which is not a unit of alpha (rad)"),
            "{e}"
        );
        let e = refusal("cx = \"CX\"", "cx = \"X\"");
        assert!(
            e.contains(":36:") && e.contains("cx is in nd, which is not a unit of X (N)"),
            "{e}"
        );
        let e = refusal("cx = \"CX\"", "cx = \"lift\"");
        assert!(
            e.contains("'lift' is not a quantity a component gives"),
            "{e}"
        );
        let e = refusal("vt = \"airspeed\"", "vtt = \"airspeed\"");
        assert!(e.contains("has no variable with varID 'vtt'"), "{e}");
        let e = refusal("F16_prop.dml", "F16_propeller.dml");
        assert!(e.contains(":39:") && e.contains("cannot read"), "{e}");
        let e = refusal("XMASS = \"mass\", ", "");
        assert!(e.contains("no component gives mass"), "{e}");
        let e = refusal("[daveml.engine]", "[daveml.engine]\nspeed = 3");
        assert!(e.contains("unknown field `speed`"), "{e}");
    }

    #[test]
    fn a_state_of_a_model_left_unmapped_is_refused() {
        let dir = std::env::temp_dir().join(format!("sixdof-daveml-state-{}", std::process::id()));
        // A directory left by an earlier run with the same process id holds its files.
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join("lag.dml"),
            r#"<DAVEfunc><fileHeader name="lag"/>
<variableDef name="x" varID="x" units="nd" initialValue="0"><isInput/><isState/></variableDef>
</DAVEfunc>"#,
        )
        .unwrap();
        let path = dir.join("lag.toml");
        std::fs::write(
            &path,
            "name = \"lag\"\nsource = \"test\"\n[reference]\naltitude = 0.0\nspeed = 50.0\n\
             [daveml.lag]\nfile = \"lag.dml\"\n",
        )
        .unwrap();
        let e = file::load(&path).map(|_| ()).unwrap_err().to_string();
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(e.contains("lag.x is a state of its model"), "{e}");
    }
}
