//! `analyze --html`: the report as one self-contained HTML page — inline CSS and inline
//! SVG, no script and no external reference — to open in any browser or attach to a
//! message. Every text is escaped ([`escape`]).
//!
//! The page holds the aircraft and condition, the trim, the derivative ledger, the
//! state-space models, the modes, the literal approximations, the handling qualities, the
//! roots on the s-plane, the MIL-F-8785C short-period chart and each decoupled mode's
//! free response ([`free_response`]).

mod free_response;

use std::fmt::Write as _;

use anyhow::Result;
use nalgebra::DMatrix;
use sixdof::modes::Mode;

use crate::commands::analyze::{Report, Source};
use crate::commands::linearize::reference_text;
use crate::plot::{self, Line, Panel};
use crate::report;

/// The page's style sheet.
const STYLE: &str =
    "body{font-family:sans-serif;max-width:1200px;margin:0 auto;padding:1em;color:#222}\
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;margin-top:2em}\
table{border-collapse:collapse;margin:0.5em 0 1em}\
th,td{border:1px solid #ccc;padding:2px 8px;text-align:right;font-variant-numeric:tabular-nums}\
th{background:#f0f0f0}td.name,th.name{text-align:left}\
pre{background:#f7f7f7;padding:0.5em;overflow-x:auto}\
figure{margin:1em 0}figcaption{color:#444;margin-top:0.3em}\
svg{max-width:100%;height:auto}.note{color:#555}.warning{color:#a00}";

/// Replaces the characters HTML gives a meaning (`& < > " '`) by their entities.
pub fn escape(text: &str) -> String {
    let mut s = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            '\'' => s.push_str("&#39;"),
            c => s.push(c),
        }
    }
    s
}

/// An SVG document from plotters, ready to sit inside HTML: the XML namespace
/// declaration (an `http://` name HTML does not need) is dropped.
fn inline_svg(svg: &str) -> String {
    svg.replace(" xmlns=\"http://www.w3.org/2000/svg\"", "")
}

/// A number as the tables show it: five significant digits, rounding noise of a zero
/// (below 1e-12) as 0.
fn number(x: f64) -> String {
    if x.abs() < 1e-12 {
        "0".into()
    } else if (1e-3..1e5).contains(&x.abs()) {
        format!("{x:.5}")
    } else {
        format!("{x:.4e}")
    }
}

fn optional(x: Option<f64>) -> String {
    x.map_or("-".into(), number)
}

fn root(z: sixdof::lti::Complex) -> String {
    if z.im == 0.0 {
        format!("{:.5}", z.re)
    } else {
        format!("{:.5} ± {:.5}i", z.re, z.im.abs())
    }
}

/// Whether a cell is prose (a formula, a note), set left like a name.
fn prose(cell: &str) -> bool {
    cell.starts_with(|c: char| c.is_alphabetic()) && cell.contains(' ')
}

/// A table: a header row, then rows whose first cell is a name.
fn table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = String::from("<table><tr>");
    for (i, h) in header.iter().enumerate() {
        let class = if i == 0 { " class=\"name\"" } else { "" };
        let _ = write!(s, "<th{class}>{}</th>", escape(h));
    }
    s.push_str("</tr>\n");
    for row in rows {
        s.push_str("<tr>");
        for (i, cell) in row.iter().enumerate() {
            let class = if i == 0 || prose(cell) {
                " class=\"name\""
            } else {
                ""
            };
            let _ = write!(s, "<td{class}>{}</td>", escape(cell));
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</table>\n");
    s
}

fn matrix_table(rows: &[String], columns: &[String], m: &DMatrix<f64>) -> String {
    let mut header = vec![""];
    header.extend(columns.iter().map(String::as_str));
    let body: Vec<Vec<String>> = rows
        .iter()
        .enumerate()
        .map(|(r, name)| {
            std::iter::once(name.clone())
                .chain((0..m.ncols()).map(|c| number(m[(r, c)])))
                .collect()
        })
        .collect();
    table(&header, &body)
}

fn section(s: &mut String, id: &str, heading: &str) {
    let _ = writeln!(s, "<section id=\"{id}\">\n<h2>{}</h2>", escape(heading));
}

fn paragraph(s: &mut String, class: &str, text: &str) {
    let _ = writeln!(s, "<p class=\"{class}\">{}</p>", escape(text));
}

fn figure(s: &mut String, svg: &str, caption: &str) {
    let _ = writeln!(
        s,
        "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>",
        inline_svg(svg),
        escape(caption)
    );
}

/// The whole page.
pub fn page(r: &Report) -> Result<String> {
    let mut s = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{0}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{0}</h1>\n",
        escape(&r.title)
    );
    condition(&mut s, r);
    ledger(&mut s, r);
    models(&mut s, r);
    modes(&mut s, r);
    approximations(&mut s, r);
    handling(&mut s, r)?;
    roots(&mut s, r)?;
    responses(&mut s, r)?;
    section(&mut s, "notes", "Warnings and notes");
    if r.warnings.is_empty() && r.notes.is_empty() {
        paragraph(&mut s, "note", "none");
    }
    for w in &r.warnings {
        paragraph(&mut s, "warning", &format!("warning: {w}"));
    }
    for n in &r.notes {
        paragraph(&mut s, "note", n);
    }
    s.push_str("</section>\n</body>\n</html>\n");
    Ok(s)
}

fn condition(s: &mut String, r: &Report) {
    match &r.source {
        Source::Aircraft(aircraft, point) => {
            section(s, "trim", "Aircraft, condition and trim");
            paragraph(
                s,
                "lead",
                &format!(
                    "The aircraft {} trimmed for {}.",
                    aircraft.name,
                    report::condition_text(point)
                ),
            );
            let _ = writeln!(
                s,
                "<pre>{}</pre>",
                escape(&report::trim_table(aircraft, point))
            );
        }
        Source::File(path) => {
            section(s, "trim", "Derivatives file and reference");
            paragraph(
                s,
                "lead",
                &format!(
                    "The models of the derivatives file {} (no aircraft, no trim).",
                    path.display()
                ),
            );
            let _ = writeln!(s, "<pre>{}</pre>", escape(&reference_text(&r.derivatives)));
        }
    }
    s.push_str("</section>\n");
}

fn ledger(s: &mut String, r: &Report) {
    section(s, "derivatives", "Derivative ledger");
    paragraph(
        s,
        "lead",
        "Dimensional derivatives, per unit mass or inertia, stability axes, SI units.",
    );
    let entries = r.derivatives.entries();
    // Three derivatives a row, as the text report gives them.
    let rows: Vec<Vec<String>> = entries
        .chunks(3)
        .map(|chunk| {
            let mut row = Vec::new();
            for (i, (name, value, unit)) in chunk.iter().enumerate() {
                if i > 0 {
                    row.push(String::new());
                }
                row.extend([name.to_string(), number(*value), unit.to_string()]);
            }
            row
        })
        .collect();
    let header = [
        "derivative",
        "value",
        "unit",
        "",
        "derivative",
        "value",
        "unit",
        "",
        "derivative",
        "value",
        "unit",
    ];
    s.push_str(&table(&header, &rows));
    s.push_str("</section>\n");
}

fn models(s: &mut String, r: &Report) {
    section(s, "models", "State-space models");
    paragraph(
        s,
        "lead",
        "x' = A x + B u in perturbations from the trim, stability axes, SI units and radians.",
    );
    for m in &r.models {
        let states: Vec<String> = m
            .states
            .iter()
            .zip(&m.state_units)
            .map(|(s, u)| format!("{s} ({u})"))
            .collect();
        let inputs: Vec<String> = m
            .inputs
            .iter()
            .zip(&m.input_units)
            .map(|(s, u)| format!("{s} ({u})"))
            .collect();
        let _ = writeln!(
            s,
            "<h3>{} model</h3>\n<p>states {}; inputs {}</p>",
            escape(&m.name),
            escape(&states.join(", ")),
            escape(&inputs.join(", "))
        );
        s.push_str("<p>A</p>\n");
        s.push_str(&matrix_table(&m.states, &m.states, &m.a));
        s.push_str("<p>B</p>\n");
        s.push_str(&matrix_table(&m.states, &m.inputs, &m.b));
    }
    s.push_str("</section>\n");
}

fn modes(s: &mut String, r: &Report) {
    section(s, "modes", "Modes");
    let header = [
        "mode",
        "eigenvalue (1/s)",
        "wn (rad/s)",
        "zeta",
        "wd (rad/s)",
        "period (s)",
        "time to half (s)",
        "time to double (s)",
        "cycles",
    ];
    for a in r.shown_modes() {
        let _ = writeln!(s, "<h3>modes of the {} model</h3>", escape(&a.model));
        let rows: Vec<Vec<String>> = a
            .modes
            .iter()
            .map(|m| {
                let flag = if m.near_defective {
                    " (near-defective)"
                } else {
                    ""
                };
                vec![
                    format!("{}{flag}", m.name),
                    root(m.eigenvalue),
                    optional(m.natural_frequency),
                    optional(m.damping_ratio),
                    optional(m.damped_frequency),
                    optional(m.period),
                    optional(m.time_to_half),
                    optional(m.time_to_double),
                    optional(m.cycles_to_half.or(m.cycles_to_double)),
                ]
            })
            .collect();
        s.push_str(&table(&header, &rows));
        for note in &a.notes {
            paragraph(s, "note", &format!("note: {note}"));
        }
    }
    s.push_str("</section>\n");
}

fn approximations(s: &mut String, r: &Report) {
    section(s, "approximations", "Literal approximations");
    let mut rows = Vec::new();
    for a in &r.approximations {
        for x in &a.roots {
            rows.push(vec![
                a.name.to_string(),
                root(x.eigenvalue),
                x.exact.map_or("-".into(), root),
                x.relative_error
                    .map_or("-".into(), |e| format!("{:.1} %", 100.0 * e)),
                format!("{} ({})", a.formula, a.source),
            ]);
        }
    }
    s.push_str(&table(
        &[
            "approximation",
            "root (1/s)",
            "exact (1/s)",
            "error",
            "formula",
        ],
        &rows,
    ));
    s.push_str("</section>\n");
}

fn handling(s: &mut String, r: &Report) -> Result<()> {
    section(s, "handling", "Handling qualities (MIL-F-8785C)");
    match &r.handling {
        None => paragraph(
            s,
            "note",
            "No handling-quality levels: the class of the aircraft is not known (give --class).",
        ),
        Some(hq) => {
            paragraph(
                s,
                "lead",
                &format!(
                    "Class {}, category {}: level {}. n/alpha {:.3} g/rad; control anticipation parameter {}.",
                    hq.class.name(),
                    hq.category.name(),
                    hq.level().name(),
                    hq.n_alpha,
                    hq.cap.map_or("-".into(), |c| format!("{c:.4} 1/(s^2 g)"))
                ),
            );
            let rows: Vec<Vec<String>> = hq
                .criteria
                .iter()
                .map(|c| {
                    vec![
                        c.name.to_string(),
                        c.value.map_or("-".into(), |v| format!("{v:.4}")),
                        c.unit.to_string(),
                        c.level.name().to_string(),
                        c.margin.map_or("-".into(), |m| format!("{m:+.4}")),
                        c.paragraph.to_string(),
                        c.note.clone().unwrap_or_default(),
                    ]
                })
                .collect();
            s.push_str(&table(
                &[
                    "criterion",
                    "value",
                    "unit",
                    "level",
                    "margin",
                    "paragraph",
                    "note",
                ],
                &rows,
            ));
            for note in &hq.notes {
                paragraph(s, "note", &format!("note: {note}"));
            }
            let _ = writeln!(s, "<h3 id=\"handling-chart\">Short-period chart</h3>");
            figure(
                s,
                &plot::handling_svg(&r.title, hq)?,
                "MIL-F-8785C short-period regions: control anticipation parameter against \
                 short-period damping ratio, Levels 1 to 3 shaded, the aircraft's point \
                 marked; right, every criterion rated.",
            );
        }
    }
    s.push_str("</section>\n");
    Ok(())
}

fn roots(s: &mut String, r: &Report) -> Result<()> {
    section(s, "roots", "Roots on the s-plane");
    let modes: Vec<Mode> = r.decoupled_modes().into_iter().cloned().collect();
    figure(
        s,
        &plot::eigenvalues_svg(&r.title, &modes)?,
        "The eigenvalues of the longitudinal and lateral models on the complex plane, \
         with rays of constant damping ratio and arcs of constant natural frequency.",
    );
    s.push_str("</section>\n");
    Ok(())
}

/// A state's display unit and the factor from its SI unit: angles in degrees.
fn display_unit(unit: &str) -> (String, f64) {
    match unit {
        "rad" => ("deg".into(), 1f64.to_degrees()),
        "rad/s" => ("deg/s".into(), 1f64.to_degrees()),
        other => (other.into(), 1.0),
    }
}

fn responses(s: &mut String, r: &Report) -> Result<()> {
    section(s, "responses", "Time responses of the modes");
    paragraph(
        s,
        "lead",
        "Each mode of the longitudinal and lateral models alone: the free response of the \
         model x' = A x started on the mode's eigenvector, x(0) = Re(v), scaled so that \
         the reference state (theta or phi) starts at 1 deg. It is x(t) = Re(v e^(lambda t)), \
         computed by exact discretization.",
    );
    for mode in r.decoupled_modes() {
        let Some(model) = r.model(&mode.model) else {
            continue;
        };
        let response = free_response::free_response(model, mode)?;
        let panels: Vec<Panel> = model
            .states
            .iter()
            .zip(&model.state_units)
            .zip(&response.values)
            .map(|((state, unit), values)| {
                let (unit, factor) = display_unit(unit);
                let points = response
                    .time
                    .iter()
                    .zip(values)
                    .map(|(t, v)| (*t, v * factor))
                    .collect();
                Panel {
                    y_label: format!("{state} ({unit})"),
                    lines: vec![Line::new(state, points)],
                }
            })
            .collect();
        let name = mode.name.replace('_', " ");
        let title = format!("{name}: free response of the {} model", model.name);
        let (unit, factor) = display_unit(&response.amplitude_unit);
        let _ = writeln!(
            s,
            "<h3 id=\"response-{}\">{}</h3>",
            escape(&mode.name),
            escape(&name)
        );
        figure(
            s,
            &plot::series_svg(&title, "time (s)", &panels)?,
            &format!(
                "The {} mode ({}, eigenvalue {} 1/s) of the {} model: every state from \
                 {}(0) = {} {unit} over {:.1} s.",
                name,
                if mode.oscillatory {
                    "oscillatory"
                } else {
                    "real"
                },
                root(mode.eigenvalue),
                model.name,
                response.reference,
                response.amplitude * factor,
                response.time.last().copied().unwrap_or(0.0)
            ),
        );
    }
    s.push_str("</section>\n");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escape_replaces_every_html_character() {
        assert_eq!(
            escape(r#"<b>"x" & 'y'</b>"#),
            "&lt;b&gt;&quot;x&quot; &amp; &#39;y&#39;&lt;/b&gt;"
        );
        assert_eq!(escape("a ± b"), "a ± b");
    }

    #[test]
    fn inline_svg_has_no_namespace_url() {
        let svg = r#"<svg width="10" height="10" viewBox="0 0 10 10" xmlns="http://www.w3.org/2000/svg"></svg>"#;
        assert_eq!(
            inline_svg(svg),
            r#"<svg width="10" height="10" viewBox="0 0 10 10"></svg>"#
        );
    }

    #[test]
    fn display_units_are_degrees_for_angles() {
        assert_eq!(display_unit("rad").0, "deg");
        assert!((display_unit("rad/s").1 - 57.29577951308232).abs() < 1e-12);
        assert_eq!(display_unit("m/s"), ("m/s".to_string(), 1.0));
    }
}
