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
