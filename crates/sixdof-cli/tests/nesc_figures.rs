//! The figures and tables of docs/verification.md: for each of NASA's check cases 1,
//! 3 to 10, 11, 12, 13.1, 13.2, 13.4 and 15, sixdof's time history (line) over NASA's simulations (markers every 1 s),
//! and at the final time sixdof's difference to each simulation beside their spread.
//! Ignored in the suite; remake them with
//!
//! ```text
//! cargo test -p sixdof-cli --test nesc_figures -- --ignored
//! ```
//!
//! which writes docs/figures/nesc/caseNN.svg and docs/figures/nesc/final-differences.md.

mod common;
mod nesc;

use std::fmt::Write as _;
use std::path::Path;

use common::{sixdof, temp};
use nesc::{compare, consensus, verification_dir, Reference, Table, COMPARED};
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// Each case: its number, title and the fourth panel's quantity.
const CASES: [(&str, &str, &str); 15] = [
    (
        "01",
        "dropped sphere, no drag, WGS-84",
        "eulerAngle_deg_Roll",
    ),
    ("03", "tumbling brick, rate damping", "eulerAngle_deg_Yaw"),
    (
        "04",
        "dropped sphere, round non-rotating Earth",
        "eulerAngle_deg_Pitch",
    ),
    (
        "05",
        "dropped sphere, round rotating Earth",
        "eulerAngle_deg_Pitch",
    ),
    ("06", "dropped sphere, WGS-84", "eulerAngle_deg_Roll"),
    ("07", "dropped sphere, steady wind", "eulerAngle_deg_Roll"),
    ("08", "dropped sphere, wind shear", "eulerAngle_deg_Roll"),
    (
        "09",
        "cannonball eastward along the equator",
        "eulerAngle_deg_Pitch",
    ),
    (
        "10",
        "cannonball northward along the prime meridian",
        "eulerAngle_deg_Pitch",
    ),
    (
        "11",
        "subsonic F-16 trimmed across the Earth",
        "eulerAngle_deg_Yaw",
    ),
    (
        "12",
        "supersonic F-16 trimmed across the Earth",
        "eulerAngle_deg_Yaw",
    ),
    (
        "13p1",
        "subsonic F-16 altitude change under its autopilot",
        "eulerAngle_deg_Pitch",
    ),
    (
        "13p2",
        "subsonic F-16 airspeed change under its autopilot",
        "eulerAngle_deg_Pitch",
    ),
    (
        "13p4",
        "subsonic F-16 lateral side step under its autopilot",
        "eulerAngle_deg_Roll",
    ),
    (
        "15",
        "F-16 circling the North Pole under its guidance law",
        "eulerAngle_deg_Roll",
    ),
];

const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

fn run(case: &str) -> Table {
    let csv = temp(&format!("case{case}.csv"));
    sixdof()
        .args(["simulate", "--scenario"])
        .arg(verification_dir().join(format!("case{case}.toml")))
        .arg("--csv")
        .arg(&csv)
        .assert()
        .success();
    Table::read(&csv)
}

fn series(t: &Table, name: &str) -> Vec<(f64, f64)> {
    let Some(c) = t.header.iter().position(|h| h == name) else {
        return vec![];
    };
    t.rows.iter().map(|r| (r[0], r[c])).collect()
}

fn figure(path: &Path, title: &str, ours: &Table, reference: &Reference, fourth: &str) {
    let panels = [
        "altitudeMsl_ft",
        "feVelocity_ft_s_Y",
        "feVelocity_ft_s_Z",
        fourth,
    ];
    let root = SVGBackend::new(path, (1200, 800)).into_drawing_area();
    root.fill(&WHITE).unwrap();
    let root = root.titled(title, ("sans-serif", 22)).unwrap();
    for (area, quantity) in root.split_evenly((2, 2)).iter().zip(panels) {
        // sixdof's every 0.05 s: the line does not need the integration step's points.
        let mine: Vec<(f64, f64)> = series(ours, quantity)
            .into_iter()
            .filter(|p| ((p.0 / 0.05).round() * 0.05 - p.0).abs() < 1e-6)
            .collect();
        let t_end = mine.last().map_or(30.0, |p| p.0);
        let theirs: Vec<(String, Vec<(f64, f64)>)> = reference
            .sims
            .iter()
            .map(|(n, t)| {
                let every_second = series(t, quantity)
                    .into_iter()
                    .filter(|p| (p.0.round() - p.0).abs() < 1e-6 && p.0 <= t_end + 1e-6)
                    .collect::<Vec<_>>();
                (n.clone(), every_second)
            })
            .filter(|(_, s)| !s.is_empty())
            .collect();
        let all = mine.iter().chain(theirs.iter().flat_map(|(_, s)| s.iter()));
        let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        });
        let pad = ((hi - lo) * 0.05).max(1e-9 * hi.abs().max(1.0));
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(80)
            .caption(quantity, ("sans-serif", 16))
            .build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad))
            .unwrap();
        chart
            .configure_mesh()
            .x_desc("time, s")
            .light_line_style(TRANSPARENT)
            .label_style(("sans-serif", 12))
            .draw()
            .unwrap();
        chart
            .draw_series(LineSeries::new(mine.iter().copied(), BLACK.stroke_width(2)))
            .unwrap()
            .label("sixdof")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK.stroke_width(2)));
        for (i, (name, points)) in theirs.iter().enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            chart
                .draw_series(
                    points
                        .iter()
                        .map(|&p| Circle::new(p, 3, colour.stroke_width(1))),
                )
                .unwrap()
                .label(format!("NASA {name}"))
                .legend(move |(x, y)| Circle::new((x + 8, y), 3, colour.stroke_width(1)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 11))
            .draw()
            .unwrap();
    }
    root.present().unwrap();
}

#[test]
#[ignore = "writes docs/figures/nesc/: run it to remake them"]
fn nesc_figures_and_tables() {
    register_font("sans-serif", FontStyle::Normal, FONT).ok();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/figures/nesc");
    std::fs::create_dir_all(&dir).unwrap();
    let mut md = String::from(
        "<!-- Written by `cargo test -p sixdof-cli --test nesc_figures -- --ignored`. -->\n",
    );
    for (case, title, fourth) in CASES {
        let consensus = consensus(case);
        let ours = run(case);
        let reference = Reference::of_case(case);
        figure(
            &dir.join(format!("case{case}.svg")),
            &format!("NASA check case {}: {title}", case_name(case)),
            &ours,
            &reference,
            fourth,
        );
        let t_f = reference.final_time();
        let times = reference.sims[0].1.times();
        let step = times[1] - times[0];
        let checks = compare(&reference, consensus, &ours);
        let along = checks.iter().filter(|c| c.pass()).count();
        let inside = checks.iter().filter(|c| c.inside()).count();
        let sims: Vec<&str> = reference.sims.iter().map(|(n, _)| n.as_str()).collect();
        let _ = writeln!(
            md,
            "\n### Case {}: {title}\n\nConsensus: {}. Along the run (every {step} s, {} checks): {} within the spread, {} inside NASA's range.\nAt t = {t_f} s, sixdof's value and its difference to each NASA simulation (sixdof - NASA), beside NASA's consensus spread:\n",
            case_name(case),
            consensus.join(", "),
            checks.len(),
            along,
            inside,
        );
        let _ = writeln!(
            md,
            "| quantity | sixdof | {} | spread | within |\n|---|---|{}---|---|",
            sims.iter()
                .map(|s| format!("- {s}"))
                .collect::<Vec<_>>()
                .join(" | "),
            "---|".repeat(sims.len())
        );
        for (quantity, _) in COMPARED {
            let Some(check) = checks
                .iter()
                .find(|c| c.quantity == quantity && (c.time - t_f).abs() < 1e-6)
            else {
                continue;
            };
            let diffs = check.differences();
            let cells: Vec<String> = sims
                .iter()
                .map(|s| {
                    let in_consensus = consensus.contains(s);
                    let value = diffs
                        .iter()
                        .find(|(n, _)| n == s)
                        .map(|(_, d)| *d)
                        .or_else(|| {
                            let other = reference.sims.iter().find(|(n, _)| n == s)?;
                            other.1.at(quantity, t_f).map(|v| check.sixdof - v)
                        });
                    match (value, in_consensus) {
                        (Some(d), true) => format!("{d:.3e}"),
                        (Some(d), false) => format!("({d:.3e})"),
                        (None, _) => "-".to_string(),
                    }
                })
                .collect();
            let _ = writeln!(
                md,
                "| {quantity} | {:.10} | {} | {:.3e} | {} |",
                check.sixdof,
                cells.join(" | "),
                check.spread,
                if check.inside() {
                    "inside"
                } else if check.pass() {
                    "yes"
                } else {
                    "no"
                }
            );
        }
    }
    std::fs::write(dir.join("final-differences.md"), md).unwrap();
}

/// The case's number as NASA writes it: `1`, `13.1`.
fn case_name(case: &str) -> String {
    case.trim_start_matches('0').replace('p', ".")
}
