//! `sixdof analyze --html` (the shareable report) and `analyze --derivatives`.

use predicates::prelude::*;
use serde_json::Value;

mod common;
use common::{sixdof, temp};

fn derivatives_file() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/b747-derivatives.toml")
}

/// The page's sections, by id, in order.
const SECTIONS: [&str; 9] = [
    "trim",
    "derivatives",
    "models",
    "modes",
    "approximations",
    "handling",
    "roots",
    "responses",
    "notes",
];

/// A self-contained page: every section, inline SVG, nothing fetched, nothing run.
fn assert_self_contained(page: &str) {
    assert!(page.starts_with("<!DOCTYPE html>"));
    assert!(page.trim_end().ends_with("</html>"));
    let mut last = 0;
    for id in SECTIONS {
        let at = page
            .find(&format!("<section id=\"{id}\">"))
            .unwrap_or_else(|| panic!("no section {id}"));
        assert!(at > last, "section {id} out of order");
        last = at;
    }
    assert!(!page.contains("http://"), "an http:// reference");
    assert!(!page.contains("https://"), "an https:// reference");
    assert!(!page.contains("<script"), "a script");
    assert!(!page.contains(" src="), "an external source");
    assert!(!page.contains("<link"), "a linked resource");
    assert_eq!(page.matches("<svg").count(), page.matches("</svg>").count());
}

#[test]
fn analyze_html_writes_one_self_contained_page() {
    let path = temp("navion.html");
    // The tables still go to stdout.
    sixdof()
        .args(["analyze", "--html"])
        .arg(&path)
        .assert()
        .success()
        .stdout(predicate::str::contains("modes of the longitudinal model"));
    let page = std::fs::read_to_string(&path).unwrap();
    assert_self_contained(&page);
    assert!(page.contains("<h1>navion: level flight at 0 m, 53.64 m/s (Mach 0.158)</h1>"));
    // The roots, the short-period chart and one response for each of the Navion's five
    // decoupled modes.
    assert_eq!(page.matches("<svg").count(), 7);
    assert!(page.contains("<h3 id=\"handling-chart\">"));
    for mode in ["short_period", "phugoid", "roll", "spiral", "dutch_roll"] {
        assert!(
            page.contains(&format!("<h3 id=\"response-{mode}\">")),
            "no response of {mode}"
        );
    }
    assert!(page.contains("free response of the longitudinal model"));
    assert!(page.contains("theta(0) = 1 deg"));
    assert!(page.contains("phi(0) = 1 deg"));
    // The same values as the JSON: the short period's eigenvalue to the table's digits.
    let out = sixdof()
        .args(["analyze", "--json"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let doc: Value = serde_json::from_slice(&out).unwrap();
    let sp = doc["modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["model"] == "longitudinal" && m["name"] == "short_period")
        .unwrap();
    let (re, im) = (
        sp["eigenvalue"][0].as_f64().unwrap(),
        sp["eigenvalue"][1].as_f64().unwrap(),
    );
    assert!(page.contains(&format!("<td>{re:.5} ± {im:.5}i</td>")));
    // Level 1 as the text report rates it.
    assert!(page.contains("Class I, category B: level 1."));
}

#[test]
fn analyze_html_escapes_the_aircraft_name() {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../aircraft/navion.toml"),
    )
    .unwrap();
    let file = temp("escaped.toml");
    let renamed = text.replacen("name = \"navion\"", "name = \"nav<i>on & \\\"co\\\"\"", 1);
    assert_ne!(renamed, text, "the Navion file names itself");
    std::fs::write(&file, renamed).unwrap();
    let path = temp("escaped.html");
    sixdof()
        .args(["analyze", "--aircraft"])
        .arg(&file)
        .arg("--html")
        .arg(&path)
        .assert()
        .success();
    let page = std::fs::read_to_string(&path).unwrap();
    assert!(page.contains("<h1>nav&lt;i&gt;on &amp; &quot;co&quot;: level flight"));
    assert!(!page.contains("nav<i>on"));
    assert_self_contained(&page);
}

#[test]
fn analyze_html_refuses_a_path_it_cannot_write() {
    sixdof()
        .args(["analyze", "--html", "/nonexistent-directory/report.html"])
        .assert()
        .failure()
        .stderr(predicate::str::contains(
            "cannot write /nonexistent-directory/report.html",
        ));
}

#[test]
fn analyze_takes_a_derivatives_file() {
    let file = derivatives_file();
    sixdof()
        .args(["analyze", "--derivatives"])
        .arg(&file)
        .assert()
        .success()
        .stdout(
            predicate::str::contains("models from the derivatives file")
                .and(predicate::str::contains("reference: u0 = 235.9000 m/s"))
                .and(predicate::str::contains("dimensional derivatives"))
                .and(predicate::str::contains("modes of the lateral model"))
                .and(predicate::str::contains("literal approximations"))
                .and(predicate::str::contains(
                    "no handling-quality levels: a derivatives file has no MIL-F-8785C class",
                )),
        );
    // Etkin & Reid's 747 (Dynamics of Flight, 3rd ed., Example 6.2): short period
    // -0.3719 +- 0.8875i, phugoid -0.003289 +- 0.06723i.
    let out = sixdof()
        .args(["analyze", "--json", "--class", "III", "--derivatives"])
        .arg(&file)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let doc: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(doc["trim"], Value::Null);
    assert_eq!(doc["aircraft"], Value::Null);
    assert!(doc["derivatives_file"]
        .as_str()
        .unwrap()
        .ends_with("b747-derivatives.toml"));
    assert_eq!(doc["reference"]["u0"], 235.9);
    assert!(doc["models"].get("full").is_none());
    let mode = |model: &str, name: &str| -> (f64, f64) {
        let m = doc["modes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["model"] == model && m["name"] == name)
            .unwrap_or_else(|| panic!("no {name} in {model}"));
        (
            m["eigenvalue"][0].as_f64().unwrap(),
            m["eigenvalue"][1].as_f64().unwrap(),
        )
    };
    // To the figures printed (0.5 percent).
    let near = |(re, im): (f64, f64), want: (f64, f64)| {
        (re - want.0).abs() <= 5e-3 * want.0.abs() && (im - want.1).abs() <= 5e-3 * want.1
    };
    let sp = mode("longitudinal", "short_period");
    assert!(near(sp, (-0.3719, 0.8875)), "{sp:?}");
    let ph = mode("longitudinal", "phugoid");
    assert!(near(ph, (-0.003289, 0.06723)), "{ph:?}");
    assert_eq!(doc["handling"]["class"], "III");
    assert!(doc["handling"]["criteria"].as_array().unwrap().len() >= 5);
    // The page of a derivatives file: no trim, but every section.
    let path = temp("b747.html");
    sixdof()
        .args(["analyze", "--class", "III", "--derivatives"])
        .arg(&file)
        .arg("--html")
        .arg(&path)
        .assert()
        .success();
    let page = std::fs::read_to_string(&path).unwrap();
    assert_self_contained(&page);
    assert!(page.contains("Derivatives file and reference"));
}

#[test]
fn derivatives_refuse_the_options_of_an_aircraft() {
    let file = derivatives_file();
    for command in ["analyze", "modes", "linearize", "tf"] {
        for extra in [
            ["--aircraft", "b747"],
            ["--altitude", "3000m"],
            ["--xcg", "0.3"],
        ] {
            sixdof()
                .arg(command)
                .arg("--derivatives")
                .arg(&file)
                .args(extra)
                .assert()
                .failure()
                .stderr(predicate::str::contains("cannot be used with"));
        }
    }
}
