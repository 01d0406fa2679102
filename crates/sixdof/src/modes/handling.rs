//! Handling qualities: the Levels of MIL-F-8785C, *Military Specification: Flying
//! Qualities of Piloted Airplanes* (5 November 1980), for the modes of a model.
//!
//! Each criterion gives a [`Level`] and the margin to a boundary in the criterion's own
//! unit: for Level 1 the (positive) distance to the edge of the Level 1 region; for a
//! worse Level the (negative) distance to the region of the next better Level (to Level
//! 3's for "worse than Level 3").
//!
//! The numbers, by paragraph (provenance as in `docs/aircraft-data.md`: **[V]** seen in a
//! public transcription in this work, **[R]** recalled from the standard and not seen):
//!
//! - 3.2.1.2 phugoid: Level 1 `zeta >= 0.04`, Level 2 `zeta >= 0`, Level 3 time to double
//!   `>= 55 s` [R]. An oscillatory phugoid is rated on `zeta`, the Level 3 boundary being
//!   `zeta = -ln 2 / (55 omega_n)` (the same boundary in `zeta`); a phugoid with a
//!   divergent real root on its time to double.
//! - 3.2.2.1.1 short-period frequency, Figures 1-3, as bounds on the control
//!   anticipation parameter `CAP = omega_sp^2 / (n/alpha)` (1/(g s^2)) and a floor on
//!   `omega_sp` (rad/s):
//!
//!   | Category | Level 1 CAP | Level 2 CAP | Level 3 CAP | Level 1 / 2 `omega_sp` min |
//!   |---|---|---|---|---|
//!   | A | 0.28 - 3.6 | 0.16 - 10 | >= 0.16 | 1.0 / 0.6 |
//!   | B | 0.085 - 3.6 | 0.038 - 10 | >= 0.038 | none |
//!   | C | 0.16 - 3.6 | 0.096 - 10 | >= 0.096 | 0.87 / 0.6 (I, II-C, IV); 0.7 / 0.4 (II-L, III) |
//!
//!   Categories A and B [V] (MIL-STD-1797A's reproduction of the same figures, in a
//!   public transcription of its boundaries); Category C [R] (that transcription gives
//!   0.05 for the Level 2 CAP of Category C, which is MIL-STD-1797A's value, not
//!   8785C's 0.096 as recalled).
//! - 3.2.2.1.2 short-period damping, Table IV: Categories A and C, Level 1 0.35 - 1.30,
//!   Level 2 0.25 - 2.00; Category B, Level 1 0.30 - 2.00, Level 2 0.20 - 2.00 [V];
//!   Level 3 `>= 0.15` [R] (the 1797A transcription has 0.10 for Category B).
//! - 3.3.1.1 Dutch roll, Table VI, minimum `zeta`, `zeta omega_n` (rad/s), `omega_n`
//!   (rad/s) [V]: Level 1 Category A, Classes I and IV 0.19, 0.35, 1.0; Classes II and
//!   III 0.19, 0.35, 0.4; Category B 0.08, 0.15, 0.4; Category C, Classes I, II-C, IV
//!   0.08, 0.15, 1.0; Classes II-L, III 0.08, 0.10, 0.4. Level 2 0.02, 0.05, 0.4. Level 3
//!   0, none, 0.4. The increase of the `zeta omega_n` minimum where
//!   `omega_n^2 |phi/beta| > 20` is not applied.
//! - 3.3.1.2 roll mode, Table VII, maximum time constant (s) [V]: Category A, Classes I,
//!   IV 1.0, 1.4, 10; Classes II, III 1.4, 3.0, 10; Category B 1.4, 3.0, 10; Category C,
//!   Classes I, II-C, IV 1.0, 1.4, 10; Classes II-L, III 1.4, 3.0, 10.
//! - 3.3.1.3 spiral, Table VIII, minimum time to double (s) [V]: Categories A and C 12,
//!   8, 4; Category B 20, 8, 4. A convergent spiral is Level 1. (MIL-F-8785B's table,
//!   12 / 12 / 4 and 20 / 12 / 4 by class, which some textbooks reprint, is not used.)
//! - 3.3.1.4 coupled roll-spiral oscillation, minimum `zeta omega_n` (rad/s) for
//!   Categories B and C [V]: 0.5, 0.3, 0.15. Category A is not rated here.
//!
//! `n/alpha` is the normal load factor per unit angle of attack at constant speed,
//! `-Z_alpha / g = -u0 Z_w / g` (g/rad) from the ledger ([`n_per_alpha`]): the lift
//! slope form `qbar S C_L_alpha / W` plus the drag term `qbar S C_D / W` that `Z_w`
//! carries.

use super::{Mode, ModeKind};
use crate::aircraft::Aircraft;
use crate::linearize::DimensionalDerivatives;

/// MIL-F-8785C airplane class (1.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AircraftClass {
    /// Small, light airplanes.
    I,
    /// Medium weight, low-to-medium maneuverability, land-based.
    IIL,
    /// Medium weight, low-to-medium maneuverability, carrier-based.
    IIC,
    /// Large, heavy, low-to-medium maneuverability.
    III,
    /// High maneuverability.
    IV,
}

impl AircraftClass {
    /// `I`, `II` (taken as land-based, II-L), `II-L`, `II-C`, `III` or `IV`, any case.
    pub fn parse(text: &str) -> Option<Self> {
        match text.trim().to_uppercase().replace(['-', ' '], "").as_str() {
            "I" | "1" => Some(Self::I),
            "II" | "IIL" | "2" => Some(Self::IIL),
            "IIC" => Some(Self::IIC),
            "III" | "3" => Some(Self::III),
            "IV" | "4" => Some(Self::IV),
            _ => None,
        }
    }

    /// The class an aircraft file gives, if it gives one.
    pub fn of(aircraft: &Aircraft) -> Option<Self> {
        aircraft.class.as_deref().and_then(Self::parse)
    }

    /// `I`, `II-L`, `II-C`, `III` or `IV`.
    pub fn name(self) -> &'static str {
        match self {
            Self::I => "I",
            Self::IIL => "II-L",
            Self::IIC => "II-C",
            Self::III => "III",
            Self::IV => "IV",
        }
    }

    /// Classes I, II-C and IV, which share the stricter Category C (and I and IV the
    /// stricter Category A) limits.
    fn nimble(self) -> bool {
        matches!(self, Self::I | Self::IIC | Self::IV)
    }
}

/// MIL-F-8785C flight phase category (1.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Nonterminal, rapid maneuvering, precision tracking or precise flight-path control.
    A,
    /// Nonterminal, gradual maneuvers: climb, cruise, loiter, descent.
    B,
    /// Terminal: takeoff, approach, landing.
    C,
}

impl Category {
    /// `A`, `B` or `C`, any case.
    pub fn parse(text: &str) -> Option<Self> {
        match text.trim().to_uppercase().as_str() {
            "A" => Some(Self::A),
            "B" => Some(Self::B),
            "C" => Some(Self::C),
            _ => None,
        }
    }

    /// `A`, `B` or `C`.
    pub fn name(self) -> &'static str {
        match self {
            Self::A => "A",
            Self::B => "B",
            Self::C => "C",
        }
    }
}

/// A flying-qualities Level.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Level {
    /// Satisfactory.
    One,
    /// Acceptable.
    Two,
    /// Controllable.
    Three,
    /// Worse than Level 3.
    WorseThanThree,
}

impl Level {
    /// 1, 2, 3, or `None` for worse than Level 3.
    pub fn number(self) -> Option<u8> {
        match self {
            Level::One => Some(1),
            Level::Two => Some(2),
            Level::Three => Some(3),
            Level::WorseThanThree => None,
        }
    }

    /// `"1"`, `"2"`, `"3"` or `"worse than 3"`.
    pub fn name(self) -> &'static str {
        match self {
            Level::One => "1",
            Level::Two => "2",
            Level::Three => "3",
            Level::WorseThanThree => "worse than 3",
        }
    }

    fn from_index(i: usize) -> Self {
        [Level::One, Level::Two, Level::Three, Level::WorseThanThree][i.min(3)]
    }
}

/// One criterion's result.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Criterion {
    /// `short_period_damping`, `short_period_cap`, `short_period_frequency`,
    /// `phugoid_damping`, `phugoid_time_to_double`, `dutch_roll_damping`,
    /// `dutch_roll_zeta_omega`, `dutch_roll_frequency`, `roll_time_constant`,
    /// `spiral_time_to_double`, `roll_spiral_zeta_omega`.
    pub name: &'static str,
    /// The mode rated (its name).
    pub mode: String,
    /// The standard's paragraph and table or figure.
    pub paragraph: &'static str,
    /// The criterion's unit (`1` for a damping ratio).
    pub unit: &'static str,
    /// The rated value, where the mode has one (a divergent short period has no damping
    /// ratio, a convergent spiral no time to double).
    pub value: Option<f64>,
    /// The Level.
    pub level: Level,
    /// The boundary the margin is measured to, in the criterion's unit.
    pub boundary: Option<f64>,
    /// Whose region that boundary bounds: Level 1's for a Level 1 result, else the next
    /// better Level's (Level 3's for worse than Level 3).
    pub boundary_level: Option<Level>,
    /// Signed distance to the boundary: positive inside the Level 1 region, negative
    /// short of the next better Level.
    pub margin: Option<f64>,
    /// Why a value or margin is missing, or what was assumed.
    pub note: Option<String>,
}

/// The handling qualities of a set of modes.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct HandlingQualities {
    /// The airplane class used.
    pub class: AircraftClass,
    /// The flight phase category used.
    pub category: Category,
    /// `n/alpha`, g/rad.
    pub n_alpha: f64,
    /// The control anticipation parameter `omega_sp^2 / (n/alpha)`, 1/(g s^2).
    pub cap: Option<f64>,
    /// Every criterion that could be rated.
    pub criteria: Vec<Criterion>,
    /// Criteria left out and why.
    pub notes: Vec<String>,
}

impl HandlingQualities {
    /// The worst Level of all criteria (Level 1 if there are none: see [`Self::rated`]).
    pub fn level(&self) -> Level {
        self.criteria
            .iter()
            .map(|c| c.level)
            .max()
            .unwrap_or(Level::One)
    }

    /// True if at least one criterion was rated, so that [`Self::level`] means something.
    pub fn rated(&self) -> bool {
        !self.criteria.is_empty()
    }
}

/// `n/alpha = -u0 Z_w / g`, g/rad (module docs).
pub fn n_per_alpha(d: &DimensionalDerivatives) -> f64 {
    -d.reference.u0 * d.z_w / d.reference.g
}

/// A Level's band in one quantity, `(lowest, highest)`, `None` for no upper limit.
pub type LevelBand = (f64, Option<f64>);

/// MIL-F-8785C's short-period regions for a category: the `(damping ratio, CAP)` bands
/// of Levels 1, 2 and 3 (Table IV; Figures 1-3 as control-anticipation-parameter
/// bounds, 1/(g s^2)). [`evaluate`] rates with these; a chart draws them.
pub fn short_period_bands(category: Category) -> ([LevelBand; 3], [LevelBand; 3]) {
    let zeta = match category {
        Category::A | Category::C => [(0.35, Some(1.30)), (0.25, Some(2.00)), (0.15, None)],
        Category::B => [(0.30, Some(2.00)), (0.20, Some(2.00)), (0.15, None)],
    };
    let cap = match category {
        Category::A => [(0.28, Some(3.6)), (0.16, Some(10.0)), (0.16, None)],
        Category::B => [(0.085, Some(3.6)), (0.038, Some(10.0)), (0.038, None)],
        Category::C => [(0.16, Some(3.6)), (0.096, Some(10.0)), (0.096, None)],
    };
    (zeta, cap)
}

/// A Level's region in one quantity: `[lo, hi]`, either side open.
#[derive(Clone, Copy)]
struct Band {
    lo: Option<f64>,
    hi: Option<f64>,
}

const fn band(lo: Option<f64>, hi: Option<f64>) -> Band {
    Band { lo, hi }
}

const fn at_least(lo: f64) -> Band {
    band(Some(lo), None)
}

const fn at_most(hi: f64) -> Band {
    band(None, Some(hi))
}

impl Band {
    fn contains(&self, x: f64) -> bool {
        self.lo.is_none_or(|lo| x >= lo) && self.hi.is_none_or(|hi| x <= hi)
    }

    /// Inside: the nearest edge and the (positive) distance to it; outside: the edge
    /// crossed and the (negative) distance.
    fn margin(&self, x: f64) -> Option<(f64, f64)> {
        let edges = [
            self.lo.map(|lo| (lo, x - lo)),
            self.hi.map(|hi| (hi, hi - x)),
        ];
        if self.contains(x) {
            edges
                .into_iter()
                .flatten()
                .min_by(|a, b| a.1.total_cmp(&b.1))
        } else {
            edges
                .into_iter()
                .flatten()
                .filter(|e| e.1 < 0.0)
                .min_by(|a, b| a.1.total_cmp(&b.1))
        }
    }
}

/// The Level of `x` in nested Level 1, 2, 3 regions, with the margin (module docs).
fn rate(
    name: &'static str,
    mode: &str,
    paragraph: &'static str,
    unit: &'static str,
    x: f64,
    bands: [Band; 3],
) -> Criterion {
    let index = bands.iter().position(|b| b.contains(x)).unwrap_or(3);
    let target = index.saturating_sub(1);
    let m = bands[target].margin(x);
    Criterion {
        name,
        mode: mode.to_string(),
        paragraph,
        unit,
        value: Some(x),
        level: Level::from_index(index),
        boundary: m.map(|m| m.0),
        boundary_level: m.map(|_| Level::from_index(target)),
        margin: m.map(|m| m.1),
        note: None,
    }
}

/// A criterion that cannot be given a value.
fn unrated(
    name: &'static str,
    mode: &str,
    paragraph: &'static str,
    unit: &'static str,
    level: Level,
    note: String,
) -> Criterion {
    Criterion {
        name,
        mode: mode.to_string(),
        paragraph,
        unit,
        value: None,
        level,
        boundary: None,
        boundary_level: None,
        margin: None,
        note: Some(note),
    }
}

/// The roots of a mode kind (both real roots of a split mode), from the first model in
/// `modes` that has it.
fn roots(modes: &[Mode], kind: ModeKind) -> Vec<&Mode> {
    let Some(first) = modes.iter().find(|m| m.kind == kind) else {
        return Vec::new();
    };
    modes
        .iter()
        .filter(|m| m.kind == kind && m.model == first.model)
        .collect()
}

/// `(omega_n^2, 2 zeta omega_n)` of a two-root mode: `|lambda|^2` and `-2 re` for a
/// pair, `lambda_1 lambda_2` and `-(lambda_1 + lambda_2)` for two real roots.
fn second_order(of: &[&Mode]) -> Option<(f64, f64)> {
    match of {
        [pair] if pair.oscillatory => Some((pair.eigenvalue.norm_sqr(), -2.0 * pair.eigenvalue.re)),
        [a, b] => Some((
            a.eigenvalue.re * b.eigenvalue.re,
            -(a.eigenvalue.re + b.eigenvalue.re),
        )),
        _ => None,
    }
}

/// Rates the modes (pass the modes of one longitudinal and one lateral model, or of the
/// full model; for each mode the first model that has it is used). `n_alpha` is in
/// g/rad ([`n_per_alpha`]).
pub fn evaluate(
    modes: &[Mode],
    n_alpha: f64,
    class: AircraftClass,
    category: Category,
) -> HandlingQualities {
    let mut criteria = Vec::new();
    let mut notes = Vec::new();
    let mut cap = None;
    use Category::{A, B, C};
    // A mode whose eigenvalue is not finite (or whose |lambda|^2 overflows) is not
    // rated: every comparison with NaN is false, which would give it a Level by accident.
    let (modes, broken): (Vec<Mode>, Vec<Mode>) = modes
        .iter()
        .cloned()
        .partition(|m| m.eigenvalue.norm_sqr().is_finite());
    for m in &broken {
        notes.push(format!(
            "{} ({}): unavailable: its eigenvalue {} is not finite or too large to rate",
            m.name, m.model, m.eigenvalue
        ));
    }
    let modes = modes.as_slice();

    // Short period (3.2.2.1).
    let sp = roots(modes, ModeKind::ShortPeriod);
    match (sp.first(), second_order(&sp)) {
        (Some(first), Some((wn2, two_zeta_wn))) => {
            let name = if sp.len() == 2 {
                "short_period (real roots)".to_string()
            } else {
                first.name.clone()
            };
            let paragraph = "3.2.2.1.2, Table IV";
            if wn2 > 0.0 {
                let wn = wn2.sqrt();
                let zeta = two_zeta_wn / (2.0 * wn);
                let bands = short_period_bands(category)
                    .0
                    .map(|(lo, hi)| band(Some(lo), hi));
                criteria.push(rate(
                    "short_period_damping",
                    &name,
                    paragraph,
                    "1",
                    zeta,
                    bands,
                ));
                let floors = match (category, class.nimble()) {
                    (A, _) => Some((1.0, 0.6)),
                    (B, _) => None,
                    (C, true) => Some((0.87, 0.6)),
                    (C, false) => Some((0.7, 0.4)),
                };
                if let Some((l1, l2)) = floors {
                    criteria.push(rate(
                        "short_period_frequency",
                        &name,
                        "3.2.2.1.1, Figures 1-3",
                        "rad/s",
                        wn,
                        [at_least(l1), at_least(l2), band(None, None)],
                    ));
                }
            } else {
                criteria.push(unrated(
                    "short_period_damping",
                    &name,
                    paragraph,
                    "1",
                    Level::WorseThanThree,
                    "the short period has a divergent real root (static instability): no \
                     damping ratio"
                        .into(),
                ));
            }
            if n_alpha > 0.0 && n_alpha.is_finite() {
                let c = wn2 / n_alpha;
                cap = Some(c);
                let bands = short_period_bands(category)
                    .1
                    .map(|(lo, hi)| band(Some(lo), hi));
                criteria.push(rate(
                    "short_period_cap",
                    &name,
                    "3.2.2.1.1, Figures 1-3",
                    "1/(g s^2)",
                    c,
                    bands,
                ));
            } else {
                notes.push(format!(
                    "n/alpha = {n_alpha} g/rad is not a positive finite number: the \
                     short-period frequency (CAP) is not rated"
                ));
            }
        }
        _ => notes.push("no short-period mode: its criteria are not rated".into()),
    }

    // Phugoid (3.2.1.2).
    let ph = roots(modes, ModeKind::Phugoid);
    let paragraph = "3.2.1.2";
    match ph.as_slice() {
        [pair] if pair.oscillatory => {
            let wn = pair.eigenvalue.norm();
            let zeta = -pair.eigenvalue.re / wn;
            let l3 = -std::f64::consts::LN_2 / (55.0 * wn);
            criteria.push(rate(
                "phugoid_damping",
                &pair.name,
                paragraph,
                "1",
                zeta,
                [at_least(0.04), at_least(0.0), at_least(l3)],
            ));
        }
        [a, b] => {
            let fastest = a.eigenvalue.re.max(b.eigenvalue.re);
            if fastest < 0.0 {
                let (wn2, two_zeta_wn) = second_order(&ph).unwrap_or((0.0, 0.0));
                let zeta = two_zeta_wn / (2.0 * wn2.sqrt());
                criteria.push(rate(
                    "phugoid_damping",
                    "phugoid (real roots)",
                    paragraph,
                    "1",
                    zeta,
                    [at_least(0.04), at_least(0.0), band(None, None)],
                ));
            } else if fastest > 0.0 {
                let t2 = std::f64::consts::LN_2 / fastest;
                let mut c = rate(
                    "phugoid_time_to_double",
                    "phugoid (real roots)",
                    paragraph,
                    "s",
                    t2,
                    [
                        at_least(f64::INFINITY),
                        at_least(f64::INFINITY),
                        at_least(55.0),
                    ],
                );
                if c.level == Level::Three {
                    // Level 2 needs a non-divergent phugoid: no finite boundary in seconds.
                    (c.boundary, c.boundary_level, c.margin) = (None, None, None);
                    c.note = Some("Level 2 needs a non-divergent phugoid".into());
                }
                criteria.push(c);
            } else {
                criteria.push(rate(
                    "phugoid_damping",
                    "phugoid (real roots)",
                    paragraph,
                    "1",
                    0.0,
                    [at_least(0.04), at_least(0.0), band(None, None)],
                ));
            }
        }
        _ => notes.push("no phugoid mode: its criterion is not rated".into()),
    }

    // Dutch roll (3.3.1.1, Table VI).
    let dr = roots(modes, ModeKind::DutchRoll);
    let paragraph = "3.3.1.1, Table VI";
    match (dr.first(), second_order(&dr)) {
        (Some(first), Some((wn2, two_zeta_wn))) => {
            let name = if dr.len() == 2 {
                "dutch_roll (real roots)".to_string()
            } else {
                first.name.clone()
            };
            let (zeta1, zw1, w1) = match (category, class) {
                (A, AircraftClass::I | AircraftClass::IV) => (0.19, 0.35, 1.0),
                (A, _) => (0.19, 0.35, 0.4),
                (B, _) => (0.08, 0.15, 0.4),
                (C, c) if c.nimble() => (0.08, 0.15, 1.0),
                (C, _) => (0.08, 0.10, 0.4),
            };
            criteria.push(rate(
                "dutch_roll_zeta_omega",
                &name,
                paragraph,
                "rad/s",
                two_zeta_wn / 2.0,
                [at_least(zw1), at_least(0.05), band(None, None)],
            ));
            if wn2 > 0.0 {
                let wn = wn2.sqrt();
                criteria.push(rate(
                    "dutch_roll_damping",
                    &name,
                    paragraph,
                    "1",
                    two_zeta_wn / (2.0 * wn),
                    [at_least(zeta1), at_least(0.02), at_least(0.0)],
                ));
                criteria.push(rate(
                    "dutch_roll_frequency",
                    &name,
                    paragraph,
                    "rad/s",
                    wn,
                    [at_least(w1), at_least(0.4), at_least(0.4)],
                ));
            } else {
                criteria.push(unrated(
                    "dutch_roll_damping",
                    &name,
                    paragraph,
                    "1",
                    Level::WorseThanThree,
                    "the Dutch roll has split into real roots of opposite sign: divergent".into(),
                ));
            }
        }
        _ => notes.push("no Dutch roll mode: its criteria are not rated".into()),
    }

    // Roll (3.3.1.2, Table VII).
    let roll = roots(modes, ModeKind::Roll);
    let paragraph = "3.3.1.2, Table VII";
    if let Some(r) = roll.first() {
        let (l1, l2) = match (category, class) {
            (A, AircraftClass::I | AircraftClass::IV) => (1.0, 1.4),
            (A, _) | (B, _) => (1.4, 3.0),
            (C, c) if c.nimble() => (1.0, 1.4),
            (C, _) => (1.4, 3.0),
        };
        if r.eigenvalue.re < 0.0 {
            criteria.push(rate(
                "roll_time_constant",
                &r.name,
                paragraph,
                "s",
                -1.0 / r.eigenvalue.re,
                [at_most(l1), at_most(l2), at_most(10.0)],
            ));
        } else {
            criteria.push(unrated(
                "roll_time_constant",
                &r.name,
                paragraph,
                "s",
                Level::WorseThanThree,
                "the roll mode does not converge: no time constant".into(),
            ));
        }
    }

    // Spiral (3.3.1.3, Table VIII).
    let spiral = roots(modes, ModeKind::Spiral);
    let paragraph = "3.3.1.3, Table VIII";
    if let Some(s) = spiral.first() {
        match s.time_to_double {
            Some(t2) => {
                let l1 = if category == B { 20.0 } else { 12.0 };
                criteria.push(rate(
                    "spiral_time_to_double",
                    &s.name,
                    paragraph,
                    "s",
                    t2,
                    [at_least(l1), at_least(8.0), at_least(4.0)],
                ));
            }
            None => criteria.push(unrated(
                "spiral_time_to_double",
                &s.name,
                paragraph,
                "s",
                Level::One,
                "the spiral does not diverge".into(),
            )),
        }
    }

    // Coupled roll-spiral (3.3.1.4).
    let rs = roots(modes, ModeKind::RollSpiral);
    if let Some(m) = rs.first() {
        if category == A {
            notes.push(
                "roll_spiral: the coupled roll-spiral limits used here (3.3.1.4) are for \
                 Categories B and C; Category A is not rated"
                    .into(),
            );
        } else {
            criteria.push(rate(
                "roll_spiral_zeta_omega",
                &m.name,
                "3.3.1.4",
                "rad/s",
                -m.eigenvalue.re,
                [at_least(0.5), at_least(0.3), at_least(0.15)],
            ));
        }
    }
    if roll.is_empty() && rs.is_empty() {
        notes.push("no roll mode: its criterion is not rated".into());
    }
    if spiral.is_empty() && rs.is_empty() {
        notes.push("no spiral mode: its criterion is not rated".into());
    }

    // A value that is not a finite number (a mode near the floating-point range) is
    // unavailable, never rated: NaN fails every comparison and would land in a Level.
    let (criteria, unavailable): (Vec<Criterion>, Vec<Criterion>) = criteria
        .into_iter()
        .partition(|c| c.value.is_none_or(f64::is_finite));
    for c in unavailable {
        notes.push(format!(
            "{} ({}): unavailable: its value {} is not a finite number",
            c.name,
            c.mode,
            c.value.unwrap_or(f64::NAN)
        ));
    }
    HandlingQualities {
        class,
        category,
        n_alpha,
        cap: cap.filter(|c| c.is_finite()),
        criteria,
        notes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_and_categories_parse() {
        assert_eq!(AircraftClass::parse("ii"), Some(AircraftClass::IIL));
        assert_eq!(AircraftClass::parse("II-C"), Some(AircraftClass::IIC));
        assert_eq!(AircraftClass::parse(" IV "), Some(AircraftClass::IV));
        assert_eq!(AircraftClass::parse("V"), None);
        assert_eq!(Category::parse("b"), Some(Category::B));
        assert_eq!(Category::parse("D"), None);
    }

    fn oscillatory(kind: ModeKind, name: &str, re: f64, im: f64) -> Mode {
        let lambda = super::super::Complex::new(re, im);
        Mode {
            name: name.into(),
            kind,
            model: "test".into(),
            eigenvalue: lambda,
            oscillatory: true,
            split: false,
            natural_frequency: Some(lambda.norm()),
            damping_ratio: Some(-re / lambda.norm()),
            damped_frequency: Some(im),
            period: Some(std::f64::consts::TAU / im),
            time_constant: None,
            time_to_half: None,
            time_to_double: None,
            cycles_to_half: None,
            cycles_to_double: None,
            shape: vec![],
            shape_reference: "theta".into(),
            near_defective: false,
        }
    }

    #[test]
    fn a_mode_or_a_value_that_is_not_finite_is_unavailable_never_rated() {
        // A NaN short period: before, `wn^2 > 0` failed and it was rated as divergent.
        let nan = oscillatory(ModeKind::ShortPeriod, "short_period", f64::NAN, 2.0);
        let hq = evaluate(&[nan], 5.0, AircraftClass::I, Category::B);
        assert!(!hq.rated(), "{hq:?}");
        assert!(hq
            .notes
            .iter()
            .any(|n| n.contains("short_period (test): unavailable")));
        // A finite eigenvalue whose |lambda|^2 overflows.
        let huge = oscillatory(ModeKind::ShortPeriod, "short_period", -1e200, 1e200);
        let hq = evaluate(&[huge], 5.0, AircraftClass::I, Category::B);
        assert!(!hq.rated(), "{hq:?}");
        // A CAP = omega^2 / (n/alpha) that overflows (n/alpha near zero) is unavailable;
        // the damping (zeta = 0.6: 0.30 <= zeta <= 2.00, Level 1) is still rated.
        let sp = oscillatory(ModeKind::ShortPeriod, "short_period", -1.2, 1.6);
        let hq = evaluate(&[sp], 1e-320, AircraftClass::I, Category::B);
        assert_eq!(hq.cap, None);
        let damping = hq
            .criteria
            .iter()
            .find(|c| c.name == "short_period_damping");
        assert_eq!(damping.map(|c| c.level), Some(Level::One));
        assert!(hq.criteria.iter().all(|c| c.name != "short_period_cap"));
        assert!(hq.notes.iter().any(|n| n.starts_with("short_period_cap")));
        // A sound phugoid beside it is still rated: zeta = 0.1 >= 0.04 is Level 1.
        let phugoid = oscillatory(ModeKind::Phugoid, "phugoid", -0.02, 0.2);
        let hq = evaluate(&[phugoid], 5.0, AircraftClass::I, Category::B);
        assert!(hq.rated());
        assert_eq!(hq.level(), Level::One);
    }

    #[test]
    fn a_band_margin_is_positive_inside_and_negative_outside() {
        let b = band(Some(0.35), Some(1.30));
        assert_eq!(b.margin(0.5).map(|m| m.0), Some(0.35));
        assert!((b.margin(0.5).unwrap().1 - 0.15).abs() < 1e-15);
        assert!((b.margin(1.5).unwrap().1 + 0.2).abs() < 1e-12);
        assert_eq!(b.margin(1.5).map(|m| m.0), Some(1.30));
    }
}

#[cfg(feature = "serde")]
mod serialize {
    //! The handling-quality document of the JSON output: class and category by their
    //! names, levels by their numbers (null for worse than Level 3).
    use serde::ser::{Serialize, SerializeMap, Serializer};

    use super::{AircraftClass, Category, HandlingQualities, Level};

    impl Serialize for AircraftClass {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            s.serialize_str(self.name())
        }
    }

    impl Serialize for Category {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            s.serialize_str(self.name())
        }
    }

    impl Serialize for Level {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            self.number().serialize(s)
        }
    }

    impl Serialize for HandlingQualities {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            let mut m = s.serialize_map(None)?;
            m.serialize_entry("standard", "MIL-F-8785C")?;
            m.serialize_entry("class", &self.class)?;
            m.serialize_entry("category", &self.category)?;
            m.serialize_entry("level", &self.level())?;
            m.serialize_entry("n_alpha", &self.n_alpha)?;
            m.serialize_entry("control_anticipation_parameter", &self.cap)?;
            m.serialize_entry("criteria", &self.criteria)?;
            m.serialize_entry("notes", &self.notes)?;
            m.end()
        }
    }
}
