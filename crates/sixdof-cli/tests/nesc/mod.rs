//! Comparison of a sixdof time history with NASA's simulations of a 6-DOF check case
//! (NASA/TM-2015-218675; the thinned data of `verification/nesc/data/`).
//!
//! The rule (the spread criterion of the shared NESC README, section 8): at every time
//! of NASA's data up to the common final time, for each compared quantity, take the
//! values `v_i` of the consensus simulations that write it and their spread
//! `S = max v_i - min v_i` (angles unwrapped to +-180 deg around the first): how far
//! NASA's own simulations are apart. sixdof's value `x` passes where its distance to the
//! consensus, `d = max(0, min v_i - x, x - max v_i)` (0 inside their range), is within
//! their spread, `d <= S* + 10 R`: at the final time `S* = S`, along the run `S*` the
//! largest spread so far (two simulations whose curves cross have no spread at the
//! crossing, which says nothing of how well they agree); `R = 1e-9 max(|v_i|, unit)` (`unit`
//! 1 ft, ft/s, deg or deg/s) is the rounding of the data's ten-odd digits, so where the
//! simulations agree to rounding the tolerance is ten times it. [`Check::inside`] says
//! whether `x` lies inside the range itself (`d <= 10 R`), the stricter target NASA's
//! README sets.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The compared columns (NESC names) and whether each is an angle.
pub const COMPARED: [(&str, bool); 12] = [
    ("altitudeMsl_ft", false),
    ("latitude_deg", true),
    ("longitude_deg", true),
    ("feVelocity_ft_s_X", false),
    ("feVelocity_ft_s_Y", false),
    ("feVelocity_ft_s_Z", false),
    ("eulerAngle_deg_Yaw", true),
    ("eulerAngle_deg_Pitch", true),
    ("eulerAngle_deg_Roll", true),
    ("bodyAngularRateWrtEi_deg_s_Roll", false),
    ("bodyAngularRateWrtEi_deg_s_Pitch", false),
    ("bodyAngularRateWrtEi_deg_s_Yaw", false),
];

/// The consensus simulations of each case (NESC README, section 6): all but those it
/// leaves out, and why.
pub const CONSENSUS: [(&str, &[&str]); 15] = [
    (
        "01",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    // sim_02's attitude propagation differs from all others from the first step.
    ("03", &["sim_01", "sim_04", "sim_05", "sim_06"]),
    // sim_02 uses 32.174 ft/s^2 (R/r)^2 gravitation and starts with V_N = 0.01 ft/s.
    ("04", &["sim_04", "sim_05", "sim_06"]),
    ("05", &["sim_04", "sim_05", "sim_06"]),
    (
        "06",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    (
        "07",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    (
        "08",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    (
        "09",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    (
        "10",
        &["sim_01", "sim_02", "sim_03", "sim_04", "sim_05", "sim_06"],
    ),
    // sim_02 trimmed with a 0.17 deg bank (and its F-16 rates are not inertial).
    ("11", &["sim_04", "sim_05"]),
    ("12", &["sim_04", "sim_05"]),
    // sim_02 has no inertial rates and trims with a bank; in 13.2 it drops 11 kt, not 5.
    ("13p1", &["sim_04", "sim_05"]),
    ("13p2", &["sim_04", "sim_05"]),
    ("13p4", &["sim_04", "sim_05"]),
    ("15", &["sim_04", "sim_05"]),
];

/// The consensus simulations of `case` ([`CONSENSUS`]).
pub fn consensus(case: &str) -> &'static [&'static str] {
    CONSENSUS
        .iter()
        .find(|(c, _)| *c == case)
        .unwrap_or_else(|| panic!("no consensus for case {case}"))
        .1
}

/// A time history: column names and rows.
#[derive(Debug, Clone)]
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// Reads a CSV of numbers with a header row.
    pub fn read(path: &Path) -> Table {
        let text = std::fs::read_to_string(path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        let mut lines = text.lines();
        let header = lines
            .next()
            .unwrap_or_default()
            .split(',')
            .map(|s| s.trim().to_string())
            .collect();
        let rows = lines
            .filter(|l| !l.trim().is_empty())
            .map(|l| {
                l.split(',')
                    .map(|v| {
                        v.trim()
                            .parse()
                            .unwrap_or_else(|_| panic!("{}: '{v}' is not a number", path.display()))
                    })
                    .collect()
            })
            .collect();
        Table { header, rows }
    }

    fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    /// The value of a column at a time (within 1e-6 s of a row's), if both are there.
    pub fn at(&self, name: &str, time: f64) -> Option<f64> {
        let c = self.column(name)?;
        self.rows
            .iter()
            .find(|r| (r[0] - time).abs() < 1e-6)
            .map(|r| r[c])
    }

    /// The times of its rows.
    pub fn times(&self) -> Vec<f64> {
        self.rows.iter().map(|r| r[0]).collect()
    }
}

/// NASA's simulations of one case: `(name, table)`, e.g. `("sim_04", ...)`.
pub struct Reference {
    pub sims: Vec<(String, Table)>,
}

/// The folder of the project's check-case files.
pub fn verification_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../verification/nesc")
}

impl Reference {
    /// The thinned data of case `case` (`"01"`, ...).
    pub fn of_case(case: &str) -> Reference {
        let dir = verification_dir().join("data").join(format!("case{case}"));
        let mut names: Vec<String> = std::fs::read_dir(&dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".csv"))
            .collect();
        names.sort();
        let sims = names
            .iter()
            .map(|n| {
                (
                    n.trim_end_matches(".csv").to_string(),
                    Table::read(&dir.join(n)),
                )
            })
            .collect();
        Reference { sims }
    }

    /// The common final time, s.
    pub fn final_time(&self) -> f64 {
        self.sims
            .iter()
            .map(|(_, t)| t.rows.last().map_or(0.0, |r| r[0]))
            .fold(f64::INFINITY, f64::min)
    }
}

/// `a - b`, wrapped to +-180 for an angle.
pub fn difference(a: f64, b: f64, angle: bool) -> f64 {
    let d = a - b;
    if angle {
        (d + 180.0).rem_euclid(360.0) - 180.0
    } else {
        d
    }
}

/// One comparison of the rule (module docs).
#[derive(Debug, Clone)]
pub struct Check {
    pub quantity: &'static str,
    pub time: f64,
    pub sixdof: f64,
    /// `(simulation, value)` of the consensus simulations with the quantity.
    pub nasa: Vec<(String, f64)>,
    pub spread: f64,
    /// The largest spread of the quantity up to this time.
    pub spread_so_far: f64,
    pub tolerance: f64,
    /// The rounding `10 R` of the data (module docs).
    pub rounding: f64,
    /// The distance `d` of `x` to the range of the consensus (0 inside it).
    pub outside: f64,
}

impl Check {
    /// `d <= S + 10 R`.
    pub fn pass(&self) -> bool {
        self.outside <= self.tolerance
    }

    /// `d <= 10 R`: inside the consensus' range, to the data's rounding.
    pub fn inside(&self) -> bool {
        self.outside <= self.rounding
    }

    /// `x - v` for each consensus simulation (wrapped for an angle).
    pub fn differences(&self) -> Vec<(String, f64)> {
        let angle = COMPARED.iter().any(|(q, a)| *q == self.quantity && *a);
        self.nasa
            .iter()
            .map(|(n, v)| (n.clone(), difference(self.sixdof, *v, angle)))
            .collect()
    }
}

/// The rule's checks of `ours` against the consensus simulations of `reference` at
/// every time of their data up to the common final time.
pub fn compare(reference: &Reference, consensus: &[&str], ours: &Table) -> Vec<Check> {
    let final_time = reference.final_time();
    let sims: Vec<&(String, Table)> = reference
        .sims
        .iter()
        .filter(|(n, _)| consensus.contains(&n.as_str()))
        .collect();
    assert_eq!(
        sims.len(),
        consensus.len(),
        "a consensus simulation has no data"
    );
    let times = sims[0].1.times();
    let mut checks = Vec::new();
    let mut so_far = [0.0f64; COMPARED.len()];
    for &time in times.iter().filter(|&&t| t <= final_time + 1e-9) {
        for (k, (quantity, angle)) in COMPARED.into_iter().enumerate() {
            let nasa: Vec<(String, f64)> = sims
                .iter()
                .filter_map(|(n, t)| t.at(quantity, time).map(|v| (n.clone(), v)))
                .collect();
            if nasa.len() < 2 {
                continue;
            }
            let x = ours
                .at(quantity, time)
                .unwrap_or_else(|| panic!("sixdof has no {quantity} at {time} s"));
            let first = nasa[0].1;
            let offsets: Vec<f64> = nasa
                .iter()
                .map(|(_, v)| difference(*v, first, angle))
                .collect();
            let hi = offsets.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let lo = offsets.iter().copied().fold(f64::INFINITY, f64::min);
            let spread = hi - lo;
            so_far[k] = so_far[k].max(spread);
            let allowed = if (time - final_time).abs() < 1e-9 {
                spread
            } else {
                so_far[k]
            };
            let scale = nasa.iter().map(|(_, v)| v.abs()).fold(1.0, f64::max);
            let rounding = 10.0 * 1e-9 * scale;
            let offset = difference(x, first, angle);
            let outside = (lo - offset).max(offset - hi).max(0.0);
            checks.push(Check {
                quantity,
                time,
                sixdof: x,
                nasa,
                spread,
                spread_so_far: so_far[k],
                tolerance: allowed + rounding,
                rounding,
                outside,
            });
        }
    }
    checks
}

/// The checks that fail, as lines of text (empty when all pass).
pub fn misses(checks: &[Check]) -> Vec<String> {
    checks
        .iter()
        .filter(|c| !c.pass())
        .map(|c| {
            format!(
                "{} at {} s: sixdof {} is {:.3e} outside NASA's range, beyond {:.3e} (spread {:.3e}; {:?})",
                c.quantity, c.time, c.sixdof, c.outside, c.tolerance, c.spread, c.nasa
            )
        })
        .collect()
}
