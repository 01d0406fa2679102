//! `aircraft survey`: every JSBSim aircraft under a root directory, read, trimmed and
//! linearized, with the reason where one of them fails.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde_json::json;
use sixdof::linearize::{full_model, Axes};
use sixdof::lti::eigen::eigenvalues;
use sixdof::trim::{trim, Condition, TrimSpec};

/// What became of one aircraft.
struct Row {
    name: String,
    loads: Result<(), String>,
    trims: Option<Result<String, String>>,
    linearizes: Option<Result<String, String>>,
}

/// The aircraft files of a JSBSim root: `aircraft/NAME/NAME.xml`, in name order.
fn aircraft_files(root: &Path) -> Result<Vec<(String, PathBuf)>> {
    let dir = root.join("aircraft");
    let mut out = Vec::new();
    for entry in std::fs::read_dir(&dir).with_context(|| {
        format!(
            "{}: not a JSBSim root (no aircraft/ folder)",
            root.display()
        )
    })? {
        let entry = entry?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let file = entry.path().join(format!("{name}.xml"));
        if file.is_file() {
            out.push((name, file));
        }
    }
    out.sort_by_key(|(name, _)| name.to_lowercase());
    Ok(out)
}

fn one_line(e: impl std::fmt::Display) -> String {
    e.to_string()
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

fn survey_one(name: String, file: &Path) -> Row {
    let aircraft = match sixdof::jsbsim::load(file) {
        Ok(a) => a,
        Err(e) => {
            return Row {
                name,
                loads: Err(one_line(e)),
                trims: None,
                linearizes: None,
            }
        }
    };
    let spec = TrimSpec {
        altitude: aircraft.reference.altitude,
        airspeed: aircraft.reference.speed,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    let point = match trim(&aircraft, &spec) {
        Ok(p) => p,
        Err(e) => {
            return Row {
                name,
                loads: Ok(()),
                trims: Some(Err(one_line(e))),
                linearizes: None,
            }
        }
    };
    let trimmed = format!(
        "{:.0} m, {:.1} m/s: alpha {:.2} deg, throttle {:.3}",
        spec.altitude,
        spec.airspeed,
        point.outputs.alpha.to_degrees(),
        point.controls.throttle
    );
    let model = full_model(&aircraft, &point, Axes::Stability);
    let roots = eigenvalues(&model.a);
    let linearized = if model.a.iter().all(|x| x.is_finite()) && !roots.is_empty() {
        // Divergent modes: a real part above 1e-4 1/s (doubling in under two hours; the
        // heading's and the position's roots are 0, the altitude's near it).
        let unstable = roots.iter().filter(|r| r.re > 1e-4).count();
        Ok(format!(
            "{} states, {} divergent roots (real part above 1e-4 1/s)",
            model.states.len(),
            unstable
        ))
    } else {
        Err("the Jacobian is not finite".to_string())
    };
    Row {
        name,
        loads: Ok(()),
        trims: Some(Ok(trimmed)),
        linearizes: Some(linearized),
    }
}

/// `aircraft survey ROOT`.
pub fn survey(root: &Path, json: bool) -> Result<()> {
    let rows: Vec<Row> = aircraft_files(root)?
        .into_iter()
        .map(|(name, file)| survey_one(name, &file))
        .collect();
    let mark = |r: &Option<Result<String, String>>| match r {
        Some(Ok(_)) => "yes",
        Some(Err(_)) => "no",
        None => "-",
    };
    // The files are named from the root, as JSBSim names them.
    let prefix = format!("{}/", root.display());
    let why = |row: &Row| -> String {
        let note = match (&row.loads, &row.trims, &row.linearizes) {
            (Err(e), _, _) => e.clone(),
            (_, Some(Err(e)), _) => e.clone(),
            (_, _, Some(Err(e))) => e.clone(),
            (_, Some(Ok(t)), Some(Ok(l))) => format!("trimmed at {t}; {l}"),
            _ => String::new(),
        };
        note.replace(&prefix, "")
    };
    if json {
        return crate::emit_json(&json!({
            "root": root.display().to_string(),
            "aircraft": rows.iter().map(|r| json!({
                "name": r.name,
                "loads": r.loads.is_ok(),
                "trims": matches!(r.trims, Some(Ok(_))),
                "linearizes": matches!(r.linearizes, Some(Ok(_))),
                "note": why(r),
            })).collect::<Vec<_>>(),
        }));
    }
    let count = |f: &dyn Fn(&Row) -> bool| rows.iter().filter(|r| f(r)).count();
    let mut text = format!(
        "{} JSBSim aircraft under {}: {} load, {} trim, {} linearize\n\n",
        rows.len(),
        root.display(),
        count(&|r| r.loads.is_ok()),
        count(&|r| matches!(r.trims, Some(Ok(_)))),
        count(&|r| matches!(r.linearizes, Some(Ok(_)))),
    );
    text += "| aircraft | loads | trims | linearizes | note |\n|---|---|---|---|---|\n";
    for r in &rows {
        text += &format!(
            "| {} | {} | {} | {} | {} |\n",
            r.name,
            if r.loads.is_ok() { "yes" } else { "no" },
            mark(&r.trims),
            mark(&r.linearizes),
            why(r).replace('|', "\\|")
        );
    }
    crate::emit(&text)
}
