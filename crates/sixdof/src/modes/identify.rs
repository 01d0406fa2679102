//! Mode identification: which mode is which, from where its eigenvector's energy lies.
//!
//! **Scaling.** The states are compared in scaled units ([`scale`]) in which the terms of
//! the aircraft's energy compare: velocities over `u0` (so `w/u0 = alpha` and `v/u0 =
//! beta`, angles), angles and rates as they are (rad, rad/s: the rates carry the mode's
//! own time scale, which is what separates a fast mode from a slow one), lengths
//! (altitude, north, east) over `u0^2/g` (so that a phugoid's height change and speed
//! change, which trade kinetic for potential energy, weigh the same), internal states
//! as they are.
//!
//! **Navigation states.** States that nothing but themselves depends on — found from the
//! state matrix's structure: those from which no state on a feedback loop can be reached
//! ([`ignorable_states`]); in the full model `psi`, `north` and `east` — are excluded
//! from the energy of the other modes (a slow mode drifts far in position, which says
//! nothing about what it is) and have modes of their own: `heading` (`psi`),
//! `position_north`, `position_east` (and `height` if altitude were one of them).
//!
//! **The expected modes.** The model's other (core) states imply its modes, each with a
//! signature, the states whose energy marks it:
//!
//! | states present | mode (roots) | signature |
//! |---|---|---|
//! | `u`, `w`/`alpha`, `q`, `theta` | `short_period` (2) | `w`/`alpha`, `q`: pitching at nearly constant speed |
//! | | `phugoid` (2) | `u`, `theta`: speed and attitude at nearly constant alpha |
//! | `altitude` (and longitudinal) | `height` (1) | `altitude` |
//! | `v`/`beta`, `p`, `r`, `phi` | `dutch_roll` (2) | `v`/`beta` |
//! | | `roll` (1) | `p` |
//! | | `spiral` (1) | `r` (a slow turn: yaw rate, little roll rate) |
//! | each internal state (beside rigid-body states) | `engine` (1), or `engine_<state>` for several; a component's state (`actuator.position`, a DAVE-ML vehicle's) by its name | that state |
//!
//! `phi` and `theta`'s share in the lateral and longitudinal modes respectively is common
//! to all of them and marks none but the phugoid. A root's *affinity* for a mode is the
//! fraction of its signature energy (over all the model's signatures) in that mode's
//! signature; the roots are assigned to the modes, a conjugate pair as two roots, so that
//! the product of the affinities is largest, over every assignment that fits: a
//! two-root mode takes one conjugate pair or two real roots, a one-root mode one real
//! root, and the `roll` and `spiral` slots together may take one pair, named
//! `roll_spiral` (the coupled roll-spiral oscillation). No frequency is sorted anywhere.
//! (Longitudinally there is no such merged name: an aircraft with relaxed static
//! stability whose short period has split, one real root divergent, and whose phugoid
//! has recombined with the other into a "third oscillatory mode", is reported by energy
//! as the two-root modes allow: typically `short_period_real_1`, `short_period_real_2`
//! and an oscillatory `phugoid`.)
//!
//! **Split modes.** Two real roots in a two-root mode are named `<mode>_real_1` and
//! `<mode>_real_2`, `_real_1` the one with the smaller (more negative) real part, and
//! marked [`super::Mode::split`]: a phugoid split into two real roots is reported as
//! `phugoid_real_1`, `phugoid_real_2`.
//!
//! When the roots cannot fill the expected modes (a model whose states are not an
//! aircraft's), every mode is named `mode_<state>` after its largest scaled state, with
//! `_2`, `_3` for repeats.

use nalgebra::DMatrix;

use super::ModeKind;
use crate::lti::Complex;

/// The states of the rigid-body models and their alternatives (`alpha`, `beta`):
/// anything else is an internal state.
const RIGID_BODY: [&str; 14] = [
    "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "north", "east", "altitude", "alpha",
    "beta",
];

/// The factor a state is multiplied by for identification (module docs): `1/u0` for
/// velocities, `g/u0^2` for lengths, 1 for angles, rates and anything else.
pub fn scale(state: &str, speed: f64, gravity: f64) -> f64 {
    match state {
        "u" | "v" | "w" => 1.0 / speed,
        "altitude" | "north" | "east" => gravity / (speed * speed),
        _ => 1.0,
    }
}

/// Entries below this fraction of the largest count as zero for the structure.
const STRUCTURAL_ZERO: f64 = 1e-12;

/// The states no feedback loop depends on (module docs): `true` for each state from
/// which no state on a cycle of the influence graph (`j -> i` where `A[i, j] != 0`,
/// self-loops included) can be reached.
pub fn ignorable_states(a: &DMatrix<f64>) -> Vec<bool> {
    let n = a.nrows();
    let tol = STRUCTURAL_ZERO * a.abs().max();
    let edge = |from: usize, to: usize| a[(to, from)].abs() > tol;
    // reach[i][j]: a path of one or more edges from i to j.
    let mut reach: Vec<Vec<bool>> = (0..n)
        .map(|i| (0..n).map(|j| edge(i, j)).collect())
        .collect();
    for k in 0..n {
        for i in 0..n {
            if reach[i][k] {
                let through = reach[k].clone();
                for (to, &via) in reach[i].iter_mut().zip(&through) {
                    *to |= via;
                }
            }
        }
    }
    let on_cycle: Vec<bool> = (0..n).map(|i| reach[i][i]).collect();
    (0..n)
        .map(|i| !(on_cycle[i] || (0..n).any(|j| reach[i][j] && on_cycle[j])))
        .collect()
}

/// A root (one per conjugate pair) with its eigenvector in scaled states.
pub(crate) struct Candidate {
    /// Eigenvalue, `im >= 0`.
    pub value: Complex,
    /// Eigenvector in scaled states, every state of the model.
    pub vector: Vec<Complex>,
    /// True for a mode of the core block, false for a navigation mode.
    pub core: bool,
    /// See [`super::Mode::near_defective`].
    pub near_defective: bool,
}

/// A candidate's name.
pub(crate) struct Named {
    /// Index of the candidate.
    pub candidate: usize,
    /// The mode's name.
    pub name: String,
    /// Its kind.
    pub kind: ModeKind,
    /// A real root of a split two-root mode.
    pub split: bool,
    /// The state its shape is normalized to, where the kind does not fix it (an engine
    /// mode's internal state).
    pub reference: Option<String>,
}

/// The names of all candidates.
pub(crate) struct Identification {
    /// One entry per candidate, expected modes first.
    pub names: Vec<Named>,
    /// False when the fallback naming was used.
    pub identified: bool,
    /// Notes on splits and fallbacks.
    pub notes: Vec<String>,
}

/// One expected mode.
struct Slot {
    kind: ModeKind,
    name: String,
    roots: usize,
    signature: Vec<usize>,
}

/// The expected modes of a model's core states (module docs).
fn slots(states: &[String], ignorable: &[bool]) -> Vec<Slot> {
    let find = |names: &[&str]| -> Vec<usize> {
        names
            .iter()
            .filter_map(|n| {
                states
                    .iter()
                    .position(|s| s == n)
                    .filter(|&i| !ignorable[i])
            })
            .collect()
    };
    let has = |name: &str| !find(&[name]).is_empty();
    let mut slots = Vec::new();
    let heave = find(&["w", "alpha"]);
    let longitudinal = has("u") && has("q") && has("theta") && !heave.is_empty();
    if longitudinal {
        let mut sp = heave.clone();
        sp.extend(find(&["q"]));
        slots.push(Slot {
            kind: ModeKind::ShortPeriod,
            name: ModeKind::ShortPeriod.name().into(),
            roots: 2,
            signature: sp,
        });
        slots.push(Slot {
            kind: ModeKind::Phugoid,
            name: ModeKind::Phugoid.name().into(),
            roots: 2,
            signature: find(&["u", "theta"]),
        });
        if has("altitude") {
            slots.push(Slot {
                kind: ModeKind::Height,
                name: ModeKind::Height.name().into(),
                roots: 1,
                signature: find(&["altitude"]),
            });
        }
    }
    let sideslip = find(&["v", "beta"]);
    if has("p") && has("r") && has("phi") && !sideslip.is_empty() {
        for (kind, roots, signature) in [
            (ModeKind::DutchRoll, 2, sideslip),
            (ModeKind::Roll, 1, find(&["p"])),
            (ModeKind::Spiral, 1, find(&["r"])),
        ] {
            slots.push(Slot {
                kind,
                name: kind.name().into(),
                roots,
                signature,
            });
        }
    }
    // Other states are an aircraft's internal states only beside its rigid-body ones.
    let internal: Vec<usize> = (0..states.len())
        .filter(|&i| {
            !slots.is_empty() && !ignorable[i] && !RIGID_BODY.contains(&states[i].as_str())
        })
        .collect();
    // The built-in models' internal states are their engines'; a component's state
    // (`COMPONENT.variable`) is named for itself.
    let engines = internal
        .iter()
        .filter(|&&i| !states[i].contains('.'))
        .count();
    for &i in &internal {
        slots.push(Slot {
            kind: ModeKind::Engine,
            name: if states[i].contains('.') {
                states[i].clone()
            } else if engines == 1 {
                ModeKind::Engine.name().into()
            } else {
                format!("engine_{}", states[i])
            },
            roots: 1,
            signature: vec![i],
        });
    }
    slots
}

/// Smallest affinity counted, so that a root with none for a mode is a large penalty
/// rather than minus infinity.
const AFFINITY_FLOOR: f64 = 1e-12;

/// What fills a slot in an assignment.
#[derive(Clone)]
enum Fill {
    /// One candidate (a real root in a one-root slot, or a pair in a two-root slot).
    One(usize),
    /// Two real roots in a two-root slot.
    Two(usize, usize),
    /// One pair in the roll and spiral slots together.
    RollSpiral(usize),
}

struct Search<'a> {
    slots: &'a [Slot],
    pairs: Vec<bool>,
    affinity: Vec<Vec<f64>>,
    used: Vec<bool>,
    current: Vec<(usize, Fill)>,
    best: Option<(f64, Vec<(usize, Fill)>)>,
    /// The most the slots from each index on can still add to the score: a share is at
    /// most 1 (log 0), except a roll-spiral pair's two shares together (log 2 each root).
    bound: Vec<f64>,
}

impl Search<'_> {
    fn log(&self, candidate: usize, slot: usize) -> f64 {
        self.affinity[candidate][slot].max(AFFINITY_FLOOR).ln()
    }

    fn run(&mut self, slot: usize, score: f64) {
        // Branch and bound: a partial assignment that cannot beat the best is dropped.
        if self
            .best
            .as_ref()
            .is_some_and(|b| score + self.bound[slot] <= b.0)
        {
            return;
        }
        if slot == self.slots.len() {
            if self.used.iter().all(|&u| u) && self.best.as_ref().is_none_or(|b| score > b.0) {
                self.best = Some((score, self.current.clone()));
            }
            return;
        }
        let n = self.used.len();
        let s = &self.slots[slot];
        if s.roots == 2 {
            for c in 0..n {
                if self.used[c] || !self.pairs[c] {
                    continue;
                }
                self.take(slot, Fill::One(c), score + 2.0 * self.log(c, slot), 1);
            }
            for c in 0..n {
                for d in c + 1..n {
                    if self.used[c] || self.used[d] || self.pairs[c] || self.pairs[d] {
                        continue;
                    }
                    let gain = self.log(c, slot) + self.log(d, slot);
                    self.take(slot, Fill::Two(c, d), score + gain, 1);
                }
            }
        } else {
            for c in 0..n {
                if self.used[c] || self.pairs[c] {
                    continue;
                }
                self.take(slot, Fill::One(c), score + self.log(c, slot), 1);
            }
            let spiral_next = self
                .slots
                .get(slot + 1)
                .is_some_and(|t| t.kind == ModeKind::Spiral);
            if s.kind == ModeKind::Roll && spiral_next {
                for c in 0..n {
                    if self.used[c] || !self.pairs[c] {
                        continue;
                    }
                    let a = self.affinity[c][slot] + self.affinity[c][slot + 1];
                    let gain = 2.0 * a.max(AFFINITY_FLOOR).ln();
                    self.take(slot, Fill::RollSpiral(c), score + gain, 2);
                }
            }
        }
    }

    fn take(&mut self, slot: usize, fill: Fill, score: f64, slots_filled: usize) {
        let members: Vec<usize> = match fill {
            Fill::One(c) | Fill::RollSpiral(c) => vec![c],
            Fill::Two(c, d) => vec![c, d],
        };
        for &m in &members {
            self.used[m] = true;
        }
        self.current.push((slot, fill));
        self.run(slot + slots_filled, score);
        self.current.pop();
        for &m in &members {
            self.used[m] = false;
        }
    }
}

/// The largest scaled state of a vector among the weighed ones.
fn dominant(vector: &[Complex], weighed: &[bool]) -> usize {
    (0..vector.len())
        .filter(|&i| weighed[i])
        .max_by(|&i, &j| vector[i].norm().total_cmp(&vector[j].norm()))
        .unwrap_or(0)
}

/// Makes names unique by appending `_2`, `_3`, ... to repeats.
fn deduplicate(names: &mut [Named]) {
    let original: Vec<String> = names.iter().map(|n| n.name.clone()).collect();
    for i in 0..names.len() {
        let repeats = original[..i].iter().filter(|n| **n == original[i]).count();
        if repeats > 0 {
            names[i].name = format!("{}_{}", original[i], repeats + 1);
        }
    }
}

/// Names every candidate (module docs).
pub(crate) fn identify(
    states: &[String],
    ignorable: &[bool],
    candidates: &[Candidate],
) -> Identification {
    let core: Vec<usize> = (0..candidates.len())
        .filter(|&i| candidates[i].core)
        .collect();
    let mut names = Vec::new();
    let mut notes = Vec::new();
    let core_weighed: Vec<bool> = ignorable.iter().map(|i| !i).collect();

    let slots = slots(states, ignorable);
    let roots: usize = core
        .iter()
        .map(|&i| if candidates[i].value.im > 0.0 { 2 } else { 1 })
        .sum();
    let expected: usize = slots.iter().map(|s| s.roots).sum();
    let best = if !slots.is_empty() && roots == expected {
        let affinity: Vec<Vec<f64>> = core
            .iter()
            .map(|&i| {
                let v = &candidates[i].vector;
                let energy: Vec<f64> = slots
                    .iter()
                    .map(|s| s.signature.iter().map(|&k| v[k].norm_sqr()).sum())
                    .collect();
                let total: f64 = energy.iter().sum();
                energy
                    .iter()
                    .map(|e| {
                        if total > 0.0 {
                            e / total
                        } else {
                            1.0 / slots.len() as f64
                        }
                    })
                    .collect()
            })
            .collect();
        let mut bound = vec![0.0; slots.len() + 1];
        for i in (0..slots.len()).rev() {
            let roll_spiral = slots[i].kind == ModeKind::Roll
                && slots.get(i + 1).is_some_and(|t| t.kind == ModeKind::Spiral);
            bound[i] = bound[i + 1] + if roll_spiral { 2.0 * 2f64.ln() } else { 0.0 };
        }
        let mut search = Search {
            slots: &slots,
            pairs: core.iter().map(|&i| candidates[i].value.im > 0.0).collect(),
            affinity,
            used: vec![false; core.len()],
            current: Vec::new(),
            best: None,
            bound,
        };
        search.run(0, 0.0);
        search.best
    } else {
        None
    };
    let identified = best.is_some() || core.is_empty();
    match best {
        Some((_, assignment)) => {
            for (slot, fill) in assignment {
                let s = &slots[slot];
                let reference =
                    (s.kind == ModeKind::Engine).then(|| states[s.signature[0]].clone());
                match fill {
                    Fill::One(c) => names.push(Named {
                        candidate: core[c],
                        name: s.name.clone(),
                        kind: s.kind,
                        split: false,
                        reference,
                    }),
                    Fill::Two(c, d) => {
                        let (mut c, mut d) = (core[c], core[d]);
                        if candidates[d].value.re < candidates[c].value.re {
                            std::mem::swap(&mut c, &mut d);
                        }
                        notes.push(format!(
                            "{} is split into two real roots, {:.6} and {:.6} 1/s",
                            s.name, candidates[c].value.re, candidates[d].value.re
                        ));
                        for (k, candidate) in [c, d].into_iter().enumerate() {
                            names.push(Named {
                                candidate,
                                name: format!("{}_real_{}", s.name, k + 1),
                                kind: s.kind,
                                split: true,
                                reference: reference.clone(),
                            });
                        }
                    }
                    Fill::RollSpiral(c) => {
                        notes.push(
                            "the roll and spiral roots have coupled into one oscillatory pair, \
                             roll_spiral (a lateral phugoid)"
                                .into(),
                        );
                        names.push(Named {
                            candidate: core[c],
                            name: ModeKind::RollSpiral.name().into(),
                            kind: ModeKind::RollSpiral,
                            split: false,
                            reference: None,
                        });
                    }
                }
            }
        }
        None => {
            if !core.is_empty() {
                notes.push(format!(
                    "the model's {} roots do not fill the {} its states imply: modes are named \
                     by their largest state",
                    roots,
                    if slots.is_empty() {
                        "modes of an aircraft (no aircraft states)".to_string()
                    } else {
                        format!("{expected} roots of the modes")
                    }
                ));
            }
            for &i in &core {
                let k = dominant(&candidates[i].vector, &core_weighed);
                names.push(Named {
                    candidate: i,
                    name: format!("mode_{}", states[k]),
                    kind: ModeKind::Unidentified,
                    split: false,
                    reference: None,
                });
            }
        }
    }
    // Navigation modes, by their largest navigation state.
    for i in (0..candidates.len()).filter(|&i| !candidates[i].core) {
        let k = dominant(&candidates[i].vector, ignorable);
        let (kind, name) = match states[k].as_str() {
            "psi" => (ModeKind::Heading, ModeKind::Heading.name().to_string()),
            "north" => (
                ModeKind::PositionNorth,
                ModeKind::PositionNorth.name().to_string(),
            ),
            "east" => (
                ModeKind::PositionEast,
                ModeKind::PositionEast.name().to_string(),
            ),
            "altitude" => (ModeKind::Height, ModeKind::Height.name().to_string()),
            other => (ModeKind::Unidentified, format!("mode_{other}")),
        };
        names.push(Named {
            candidate: i,
            name,
            kind,
            split: false,
            reference: Some(states[k].clone()),
        });
    }
    deduplicate(&mut names);
    Identification {
        names,
        identified,
        notes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn navigation_states_are_found_from_the_structure() {
        // x0' = -x0 + x1, x1' = -x0 (a loop); x2' = x0 (an integrator); x3' = x2.
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[
                -1.0, 1.0, 0.0, 0.0, //
                -1.0, 0.0, 0.0, 0.0, //
                1.0, 0.0, 0.0, 0.0, //
                0.0, 0.0, 1.0, 0.0,
            ],
        );
        assert_eq!(ignorable_states(&a), vec![false, false, true, true]);
        // A state feeding the loop is core even without a self-loop.
        let b = DMatrix::from_row_slice(3, 3, &[-1.0, 0.0, 2.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(ignorable_states(&b), vec![false, false, false]);
    }

    #[test]
    fn scales_make_velocities_angles_and_lengths_energy_like() {
        assert_eq!(scale("w", 50.0, 9.8), 0.02);
        assert_eq!(scale("q", 50.0, 9.8), 1.0);
        assert!((scale("altitude", 50.0, 9.8) - 9.8 / 2500.0).abs() < 1e-15);
        assert_eq!(scale("power", 50.0, 9.8), 1.0);
    }
}
