//! Seeded mutations of the built-in aircraft files and of a derivatives file: numbers
//! scaled to huge, tiny, negative or zero, replaced by NaN-like strings, keys deleted or
//! duplicated, arrays given extra items, texts truncated. Each mutant that loads goes
//! through trim, linearization and the analysis in-process. Nothing may panic, nothing
//! that is reported as a success may hold a number that is not finite, and every
//! iterative algorithm stays within its cap (counted in iterations, never timed).

use std::panic::{catch_unwind, AssertUnwindSafe};

use sixdof::aircraft::{builtin, file};
use sixdof::analysis::{analyze_point, AnalysisOptions, PointAnalysis};
use sixdof::linearize::{file as derivatives_file, SmallDisturbanceModels};
use sixdof::modes::approximations::{approximations, Approximation};
use sixdof::modes::{analyze_derivatives, ModalAnalysis};
use sixdof::trim::{trim, Condition, TrimError, TrimPoint, TrimSpec};

use super::linearize::ETKIN_747;

/// Cases per source text: 4 sources, 6000 mutants, a few seconds in the test profile.
const CASES: usize = 1500;

/// The trim's cap: seven starts (a warm one and six cold) of at most 100
/// Levenberg-Marquardt iterations each (`trim.rs`).
const TRIM_ITERATION_CAP: usize = 7 * 100;

/// SplitMix64 (Steele, Lea and Flood 2014): a small deterministic generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// Byte ranges of the numeric literals of a TOML text (outside comments and strings).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let (mut comment, mut string) = (false, false);
    while i < bytes.len() {
        let c = bytes[i];
        match c {
            b'\n' => (comment, string) = (false, false),
            b'#' if !string => comment = true,
            b'"' if !comment => string = !string,
            _ => {}
        }
        let starts = !comment
            && !string
            && (c.is_ascii_digit() || c == b'-' || c == b'+')
            && (i == 0 || b" =[,{".contains(&bytes[i - 1]));
        if starts {
            let end = (i + 1..bytes.len())
                .find(|&j| !(bytes[j].is_ascii_alphanumeric() || b".+-_".contains(&bytes[j])))
                .unwrap_or(bytes.len());
            out.push((i, end));
            i = end;
            continue;
        }
        i += 1;
    }
    out
}

/// One random change to a file's text.
fn mutate(text: &str, rng: &mut Rng) -> String {
    let numbers = numbers(text);
    let lines: Vec<&str> = text.lines().collect();
    match rng.below(9) {
        // A number scaled, or replaced by an extreme or a NaN-like value.
        0..=3 if !numbers.is_empty() => {
            let (a, b) = *rng.pick(&numbers);
            let old: f64 = text[a..b].parse().unwrap_or(1.0);
            let new = match rng.below(3) {
                0 => format!(
                    "{:e}",
                    old * rng.pick(&[1e300, 1e-300, -1.0, 0.0, 1e12, 1e-12, -1e8, 2.0, 0.5])
                ),
                1 => rng
                    .pick(&[
                        "nan", "inf", "-inf", "\"junk\"", "1e999", "5e-324", "0", "-0.0", "1e308",
                        "true", "[1.0]", "{}",
                    ])
                    .to_string(),
                _ => format!("{:e}", old + rng.pick(&[1.0, -1.0, 1e-9, 100.0])),
            };
            format!("{}{new}{}", &text[..a], &text[b..])
        }
        // A key deleted.
        4 => {
            let k = rng.below(lines.len());
            lines
                .iter()
                .enumerate()
                .filter(|&(i, _)| i != k)
                .map(|(_, l)| *l)
                .collect::<Vec<_>>()
                .join("\n")
        }
        // A key (or a section) duplicated.
        5 => {
            let k = rng.below(lines.len());
            let mut out: Vec<&str> = lines.clone();
            out.insert(k, lines[k]);
            out.join("\n")
        }
        // An array given an extra item, or one taken away.
        6 => match text.match_indices(']').map(|(i, _)| i).collect::<Vec<_>>() {
            ends if !ends.is_empty() => {
                let at = *rng.pick(&ends);
                let extra = rng.pick(&[", \"junk\"", ", 0.1", ", 1e300", ""]);
                let cut = if extra.is_empty() {
                    text[..at].rfind(',').unwrap_or(at)
                } else {
                    at
                };
                format!("{}{extra}{}", &text[..cut], &text[at..])
            }
            _ => text.to_string(),
        },
        // A control character in a string.
        7 => text.replacen("\"", "\"\u{1b}[2J", 1),
        // Truncated.
        _ => {
            let mut at = rng.below(text.len() + 1);
            while !text.is_char_boundary(at) {
                at -= 1;
            }
            text[..at].to_string()
        }
    }
}

/// One to three mutations.
fn mutant(text: &str, rng: &mut Rng) -> String {
    let mut out = text.to_string();
    for _ in 0..1 + rng.below(3) {
        out = mutate(&out, rng);
    }
    out
}

/// What went wrong with a case (its text is printed with it).
type Failure = String;

fn finite(x: f64, what: &str) -> Result<(), Failure> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(format!("{what} = {x} reported as a success"))
    }
}

fn check_modes(analyses: &[ModalAnalysis]) -> Result<(), Failure> {
    for a in analyses {
        for m in &a.modes {
            let what = format!("{} {}", a.model, m.name);
            finite(m.eigenvalue.re, &what)?;
            finite(m.eigenvalue.im, &what)?;
            for x in [
                m.natural_frequency,
                m.damping_ratio,
                m.damped_frequency,
                m.period,
                m.time_constant,
                m.time_to_half,
                m.time_to_double,
                m.cycles_to_half,
                m.cycles_to_double,
            ]
            .into_iter()
            .flatten()
            {
                finite(x, &what)?;
            }
            for c in &m.shape {
                finite(c.magnitude, &format!("{what} shape {}", c.state))?;
                finite(c.phase, &format!("{what} shape {}", c.state))?;
            }
        }
    }
    Ok(())
}

fn check_approximations(list: &[Approximation]) -> Result<(), Failure> {
    for a in list {
        if a.unavailable.is_some() {
            if !a.roots.is_empty() {
                return Err(format!("{}: unavailable, yet it has roots", a.name));
            }
            continue;
        }
        if a.roots.is_empty() {
            return Err(format!("{}: no roots and no reason", a.name));
        }
        for r in &a.roots {
            finite(r.eigenvalue.re, a.name)?;
            finite(r.eigenvalue.im, a.name)?;
            for x in [
                r.relative_error,
                r.exact.map(|e| e.re),
                r.exact.map(|e| e.im),
            ]
            .into_iter()
            .flatten()
            {
                finite(x, a.name)?;
            }
        }
        for x in [a.natural_frequency, a.damping_ratio].into_iter().flatten() {
            finite(x, a.name)?;
        }
    }
    Ok(())
}

fn check_trim(point: &TrimPoint) -> Result<(), Failure> {
    let s = &point.state;
    let c = &point.controls;
    for (name, x) in [
        ("u", s.u),
        ("v", s.v),
        ("w", s.w),
        ("p", s.p),
        ("q", s.q),
        ("r", s.r),
        ("phi", s.phi),
        ("theta", s.theta),
        ("elevator", c.elevator),
        ("aileron", c.aileron),
        ("rudder", c.rudder),
        ("throttle", c.throttle),
        ("alpha", point.outputs.alpha),
        ("residual", point.residual),
    ] {
        finite(x, &format!("trim {name}"))?;
    }
    if point.iterations > TRIM_ITERATION_CAP {
        return Err(format!("trim took {} iterations", point.iterations));
    }
    Ok(())
}

fn check_analysis(a: &PointAnalysis) -> Result<(), Failure> {
    check_modes(&a.modes)?;
    if a.modes.is_empty() && a.notes.is_empty() {
        return Err("no modes and no note saying why".into());
    }
    check_approximations(&a.approximations)?;
    if let Some(hq) = &a.handling {
        if !hq.rated() {
            return Err("handling qualities with no criterion rated".into());
        }
        for c in &hq.criteria {
            for x in [c.value, c.boundary, c.margin].into_iter().flatten() {
                finite(x, c.name)?;
            }
        }
        if let Some(x) = hq.cap {
            finite(x, "control anticipation parameter")?;
        }
    }
    Ok(())
}

/// An aircraft-file mutant: `Ok(true)` if it loaded and trimmed.
fn aircraft_case(text: &str) -> Result<bool, Failure> {
    let Ok(aircraft) = file::parse(text, "mutant.toml") else {
        return Ok(false);
    };
    let spec = TrimSpec {
        altitude: aircraft.reference.altitude,
        airspeed: aircraft.reference.speed,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    let point = match trim(&aircraft, &spec) {
        Ok(point) => point,
        Err(TrimError::NoConvergence { iterations, .. }) if iterations > TRIM_ITERATION_CAP => {
            return Err(format!("trim gave up after {iterations} iterations"))
        }
        Err(_) => return Ok(false),
    };
    check_trim(&point)?;
    let options = AnalysisOptions {
        class: Some(sixdof::modes::handling::AircraftClass::I),
        ..AnalysisOptions::default()
    };
    check_analysis(&analyze_point(&aircraft, &point, &options))?;
    Ok(true)
}

/// A derivatives-file mutant: `Ok(true)` if it loaded.
fn derivatives_case(text: &str) -> Result<bool, Failure> {
    let Ok(d) = derivatives_file::parse(text, "mutant.toml") else {
        return Ok(false);
    };
    let models = SmallDisturbanceModels::assemble(&d);
    for m in models.all() {
        for x in m.a.iter().chain(m.b.iter()) {
            finite(*x, &format!("{} matrix entry", m.name))?;
        }
    }
    match analyze_derivatives(&d) {
        Ok(analyses) => {
            check_modes(&analyses)?;
            let decoupled: Vec<_> = analyses
                .iter()
                .filter(|a| a.model == "longitudinal" || a.model == "lateral")
                .flat_map(|a| a.modes.iter().cloned())
                .collect();
            check_approximations(&approximations(&d, &decoupled))?;
        }
        Err(e) => {
            if e.to_string().is_empty() {
                return Err("a modes error without a message".into());
            }
        }
    }
    Ok(true)
}

/// Runs every mutant of `text` through `case`; returns how many loaded and went through.
fn run(name: &str, text: &str, seed: u64, case: fn(&str) -> Result<bool, Failure>) -> usize {
    let mut rng = Rng(seed);
    let mut through = 0;
    for k in 0..CASES {
        let m = mutant(text, &mut rng);
        match catch_unwind(AssertUnwindSafe(|| case(&m))) {
            Ok(Ok(true)) => through += 1,
            Ok(Ok(false)) => {}
            Ok(Err(failure)) => panic!("{name} mutant {k}: {failure}\n--- text ---\n{m}"),
            Err(_) => panic!("{name} mutant {k} panicked\n--- text ---\n{m}"),
        }
    }
    through
}

#[test]
fn mutated_aircraft_files_never_panic_hang_or_report_a_nan() {
    for (seed, name) in ["navion", "b747", "aerosonde"].into_iter().enumerate() {
        let text = builtin::text(name).unwrap();
        let through = run(name, text, 1 + seed as u64, aircraft_case);
        // The mutations must leave enough files that load and trim for the analysis
        // to be exercised, not only the parser.
        assert!(
            through > CASES / 10,
            "{name}: only {through} mutants trimmed"
        );
    }
}

#[test]
fn mutated_derivatives_files_never_panic_hang_or_report_a_nan() {
    let through = run("etkin747", ETKIN_747, 99, derivatives_case);
    assert!(through > CASES / 10, "only {through} mutants loaded");
}

#[test]
fn the_number_scanner_skips_comments_and_strings() {
    let text = "a = 1.5 # 2\nb = [-0.2, 3e4]\nc = \"4\"\n";
    let got: Vec<&str> = numbers(text).iter().map(|&(a, b)| &text[a..b]).collect();
    assert_eq!(got, ["1.5", "-0.2", "3e4"]);
}
