//! Formatting of modes, approximations and handling qualities: JSON (SI, radians) and
//! tables.

use serde_json::{json, Value};
use sixdof::modes::approximations::Approximation;
use sixdof::modes::handling::HandlingQualities;
use sixdof::modes::{ModalAnalysis, Mode};

/// One mode as the `modes --json` contract gives it: eigenvalue `[re, im]` with
/// `im >= 0`, figures in SI (null where a figure does not apply), shape as
/// `{state: [magnitude, phase_rad]}` normalized to `shape_reference`.
pub fn mode_json(m: &Mode) -> Value {
    crate::report::to_json(m)
}

pub fn modes_json(analyses: &[ModalAnalysis]) -> Value {
    json!(analyses
        .iter()
        .flat_map(|a| a.modes.iter().map(mode_json))
        .collect::<Vec<_>>())
}

pub fn approximations_json(approximations: &[Approximation]) -> Value {
    crate::report::to_json(&approximations)
}

pub fn handling_json(hq: &HandlingQualities) -> Value {
    crate::report::to_json(hq)
}

fn opt(x: Option<f64>, width: usize, decimals: usize) -> String {
    match x {
        Some(v) => format!("{v:>width$.decimals$}"),
        None => format!("{:>width$}", "-"),
    }
}

/// The modes of each model as a table; with `shapes`, each mode's shape below it.
pub fn modes_table(analyses: &[ModalAnalysis], shapes: bool) -> String {
    let mut s = String::new();
    for a in analyses {
        s.push_str(&format!("modes of the {} model\n", a.model));
        s.push_str(&format!(
            "  {:<22} {:>24} {:>9} {:>8} {:>9} {:>9} {:>9} {:>9} {:>8}\n",
            "mode",
            "eigenvalue (1/s)",
            "wn rad/s",
            "zeta",
            "wd rad/s",
            "period s",
            "t_half s",
            "t_dbl s",
            "cycles"
        ));
        for m in &a.modes {
            let e = m.eigenvalue;
            let root = if e.im == 0.0 {
                format!("{:.5}", e.re)
            } else {
                format!("{:.5} ± {:.5}i", e.re, e.im)
            };
            let cycles = m.cycles_to_half.or(m.cycles_to_double);
            let flag = if m.near_defective {
                "  (near-defective)"
            } else {
                ""
            };
            s.push_str(&format!(
                "  {:<22} {:>24} {} {} {} {} {} {} {}{flag}\n",
                m.name,
                root,
                opt(m.natural_frequency, 9, 4),
                opt(m.damping_ratio, 8, 4),
                opt(m.damped_frequency, 9, 4),
                opt(m.period, 9, 2),
                opt(m.time_to_half, 9, 2),
                opt(m.time_to_double, 9, 2),
                opt(cycles, 8, 2),
            ));
            if shapes {
                let parts: Vec<String> = m
                    .shape
                    .iter()
                    .map(|c| {
                        format!(
                            "{} {:.3e} {:+.0}°",
                            c.state,
                            c.magnitude,
                            c.phase.to_degrees()
                        )
                    })
                    .collect();
                s.push_str(&format!(
                    "      shape (to {}): {}\n",
                    m.shape_reference,
                    parts.join(", ")
                ));
            }
        }
        for note in &a.notes {
            s.push_str(&format!("  note: {note}\n"));
        }
        s.push('\n');
    }
    s
}

pub fn approximations_table(approximations: &[Approximation]) -> String {
    let mut s = String::from("literal approximations beside the exact roots\n");
    for a in approximations {
        if let Some(why) = &a.unavailable {
            s.push_str(&format!("  {:<26} unavailable: {why}\n", a.name));
        }
        for r in &a.roots {
            let e = r.eigenvalue;
            let exact = r.exact.map_or("-".to_string(), |x| {
                if x.im == 0.0 {
                    format!("{:.5}", x.re)
                } else {
                    format!("{:.5} ± {:.5}i", x.re, x.im.abs())
                }
            });
            let approx = if e.im == 0.0 {
                format!("{:.5}", e.re)
            } else {
                format!("{:.5} ± {:.5}i", e.re, e.im.abs())
            };
            s.push_str(&format!(
                "  {:<26} {:>24} exact {:>24} error {}\n",
                a.name,
                approx,
                exact,
                r.relative_error
                    .map_or("-".into(), |x| format!("{:.1} %", 100.0 * x))
            ));
        }
        s.push_str(&format!("      {} ({})\n", a.formula, a.source));
    }
    s
}

pub fn handling_table(hq: &HandlingQualities) -> String {
    let mut s = format!(
        "handling qualities (MIL-F-8785C, class {}, category {}): level {}\n",
        hq.class.name(),
        hq.category.name(),
        hq.level().name()
    );
    s.push_str(&format!(
        "  n/alpha {}; control anticipation parameter {}\n",
        if hq.n_alpha.is_finite() {
            format!("{:.3} g/rad", hq.n_alpha)
        } else {
            "unavailable".into()
        },
        hq.cap.map_or("-".into(), |c| format!("{c:.4} 1/(s^2 g)"))
    ));
    for c in &hq.criteria {
        s.push_str(&format!(
            "  {:<28} {:>12} {:<10} level {:<12} margin {}  ({})\n",
            c.name,
            c.value.map_or("-".into(), |v| format!("{v:.4}")),
            c.unit,
            c.level.name(),
            c.margin.map_or("-".into(), |m| format!("{m:+.4}")),
            c.paragraph
        ));
        if let Some(note) = &c.note {
            s.push_str(&format!("      {note}\n"));
        }
    }
    for note in &hq.notes {
        s.push_str(&format!("  note: {note}\n"));
    }
    s
}
