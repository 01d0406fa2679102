//! The limits a trim solution may break: control travel and the aerodynamic model's
//! alpha data, each with what it means physically.

use std::fmt;

use super::problem::{Problem, ALPHA};
use super::solver::{max_abs, solve, Weighting, CONVERGED};
use super::{trim_point, TrimPoint, MIN_TRIM_AIRSPEED};
use crate::aircraft::{Aircraft, ControlRole, ControlUnit};

/// The quantity a limit bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LimitedQuantity {
    /// A control with a role.
    Control(ControlRole),
    /// The angle of attack (the model's data).
    Alpha,
}

impl LimitedQuantity {
    /// Its name: the control's, or `alpha`.
    pub fn name(self) -> &'static str {
        match self {
            LimitedQuantity::Control(role) => role.name(),
            LimitedQuantity::Alpha => "alpha",
        }
    }
}

impl fmt::Display for LimitedQuantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Compares by name, so `violation.quantity == "throttle"` reads as it says.
impl PartialEq<&str> for LimitedQuantity {
    fn eq(&self, other: &&str) -> bool {
        self.name() == *other
    }
}

/// Which side of a range a value fell off.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Below the minimum.
    Below,
    /// Above the maximum.
    Above,
}

/// One limit a trim solution would break.
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    /// The quantity: a control or alpha.
    pub quantity: LimitedQuantity,
    /// Value the trim would need, in `unit`.
    pub needed: f64,
    /// The limit it would pass.
    pub limit: f64,
    /// Which side.
    pub side: Side,
    /// What it means physically.
    pub meaning: String,
    /// The unit of `needed` and `limit`: rad for alpha, the control's own for a control
    /// (a JSBSim stick command is a fraction of travel).
    pub unit: ControlUnit,
}

/// A control's position (or alpha) for people, in its unit: an angle in degrees.
pub(super) fn shown(x: f64, unit: ControlUnit) -> String {
    match unit {
        ControlUnit::Angle => format!("{:.2} deg", x.to_degrees()),
        ControlUnit::Fraction => format!("{x:.3}"),
        ControlUnit::Length => format!("{x:.1} m"),
        ControlUnit::Speed => format!("{x:.2} m/s"),
    }
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let bound = match self.side {
            Side::Below => "minimum",
            Side::Above => "maximum",
        };
        let show = |x: f64| shown(x, self.unit);
        write!(
            f,
            "{} would need {}, its {bound} is {}: {}",
            self.quantity,
            show(self.needed),
            show(self.limit),
            self.meaning
        )
    }
}

/// Every control limit and data range the point breaks, worst (relative) first.
pub(super) fn violations(problem: &Problem, point: &TrimPoint) -> Vec<Violation> {
    let aircraft = problem.aircraft;
    let controls = point.controls.to_array();
    let meanings: [[&'static str; 2]; 3] = [
        [
            "the elevator cannot raise the nose enough (too slow, too much load factor, or the CG too far forward)",
            "the elevator cannot push the nose down enough (the aircraft pitches up: CG too far aft, or alpha too high)",
        ],
        [
            "not enough roll control for this condition",
            "not enough roll control for this condition",
        ],
        [
            "not enough yaw control for this condition",
            "not enough yaw control for this condition",
        ],
    ];
    let mut out: Vec<(f64, Violation)> = Vec::new();
    for (i, role) in ControlRole::ALL.into_iter().enumerate() {
        let Some(def) = aircraft.controls.role(role) else {
            continue;
        };
        let [lo, hi] = def.limits;
        let span = (hi - lo).max(1e-12);
        let value = controls[i];
        let meaning = |side: usize| {
            match i {
            3 if side == 0 => {
                "even idle gives too much thrust: too slow, or too steep a descent, for this altitude"
                    .to_string()
            }
            3 => throttle_meaning(problem, point, hi),
            _ => meanings[i][side].to_string(),
        }
        };
        let side = outside(value, def.limits);
        if side == Some(Side::Below) {
            out.push((
                (lo - value) / span,
                Violation {
                    quantity: LimitedQuantity::Control(role),
                    needed: value,
                    limit: lo,
                    side: Side::Below,
                    meaning: meaning(0),
                    unit: def.unit,
                },
            ));
        } else if side == Some(Side::Above) {
            out.push((
                (value - hi) / span,
                Violation {
                    quantity: LimitedQuantity::Control(role),
                    needed: value,
                    limit: hi,
                    side: Side::Above,
                    meaning: meaning(1),
                    unit: def.unit,
                },
            ));
        }
    }
    if let Some(v) = alpha_violation(problem, point) {
        let range = aircraft.aerodynamics.data_range();
        let span = range.alpha[1] - range.alpha[0] + 2.0 * range.alpha_extrapolation;
        out.push(((v.needed - v.limit).abs() / span, v));
    }
    out.sort_by(|a, b| b.0.total_cmp(&a.0));
    out.into_iter().map(|(_, v)| v).collect()
}

/// The side of `[lo, hi]` that `value` lies past, beyond rounding (1e-12 of the span).
fn outside(value: f64, [lo, hi]: [f64; 2]) -> Option<Side> {
    let tolerance = 1e-12 * (hi - lo).max(1e-12);
    if value < lo - tolerance {
        Some(Side::Below)
    } else if value > hi + tolerance {
        Some(Side::Above)
    } else {
        None
    }
}

/// Whether the unknowns `z` have every control with a role within its limits and
/// alpha within the model's data: a trim [`violations`] finds nothing in.
pub(super) fn within_limits(problem: &Problem, z: &[f64]) -> bool {
    let controls = problem.state(z).1.to_array();
    let [lo, hi] = alpha_data(problem.aircraft);
    ControlRole::ALL.into_iter().enumerate().all(|(i, role)| {
        problem
            .aircraft
            .controls
            .role(role)
            .is_none_or(|def| outside(controls[i], def.limits).is_none())
    }) && (lo..=hi).contains(&z[ALPHA])
}

/// The model's alpha data (with its extrapolation), as `[lo, hi]`, rad.
pub(super) fn alpha_data(aircraft: &Aircraft) -> [f64; 2] {
    let range = aircraft.aerodynamics.data_range();
    let [lo, hi] = range.alpha;
    [
        lo - range.alpha_extrapolation,
        hi + range.alpha_extrapolation,
    ]
}

/// The point's alpha outside the model's data, if it is: past the stall where the lift
/// curve peaks inside the data, else past the data themselves.
pub(super) fn alpha_violation(problem: &Problem, point: &TrimPoint) -> Option<Violation> {
    let [lo, hi] = alpha_data(problem.aircraft);
    let alpha = point.outputs.alpha;
    if alpha > hi {
        let meaning = match problem.lift_peak(lo, hi) {
            Some(peak) => format!(
                "beyond the model's data: below the stall speed for this load factor (the \
                 model's lift peaks at alpha {:.1} deg)",
                peak.to_degrees()
            ),
            None => format!(
                "beyond the model's data: the lift this condition needs is past the data's alpha \
                 range (up to {:.1} deg), which does not say where the wing stalls",
                hi.to_degrees()
            ),
        };
        Some(Violation {
            quantity: LimitedQuantity::Alpha,
            needed: alpha,
            limit: hi,
            side: Side::Above,
            meaning,
            unit: ControlUnit::Angle,
        })
    } else if alpha < lo {
        Some(Violation {
            quantity: LimitedQuantity::Alpha,
            needed: alpha,
            limit: lo,
            side: Side::Below,
            meaning: format!(
                "beyond the model's data: past the data's alpha range (down to {:.1} deg), too \
                 fast for this load factor",
                lo.to_degrees()
            ),
            unit: ControlUnit::Angle,
        })
    } else {
        None
    }
}

/// What a throttle above its maximum means, from the same condition trimmed at other
/// airspeeds (10 percent steps from the point, within the alpha and Mach data, each side
/// until the throttle needed rises): above
/// the ceiling where no airspeed needs less than the maximum, else too fast or too slow
/// (the back side of the power curve) for the altitude.
fn throttle_meaning(problem: &Problem, point: &TrimPoint, max: f64) -> String {
    let spec = problem.spec;
    let climb = if spec.condition.gamma() > 0.0 {
        ", or too steep a climb"
    } else {
        ""
    };
    let [lo, hi] = alpha_data(problem.aircraft);
    let sound = problem
        .aircraft
        .environment
        .atmosphere
        .at(spec.altitude)
        .speed_of_sound;
    let [_, mach_max] = problem.aircraft.aerodynamics.data_range().mach;
    // (airspeed, throttle needed) along each side, from the point outwards.
    let walk = |step: f64| {
        let mut out = vec![(spec.airspeed, point.controls.throttle)];
        let mut previous = point.clone();
        for k in 1..=12 {
            let airspeed = spec.airspeed * (1.0 + step * k as f64);
            if airspeed < MIN_TRIM_AIRSPEED.max(0.3 * spec.airspeed) || airspeed / sound > mach_max
            {
                break;
            }
            let sub = problem.at_airspeed(airspeed);
            let (z, r, _) = solve(&sub, sub.guess_from(&previous), Weighting::Capped);
            if max_abs(&r) > CONVERGED {
                break;
            }
            let p = trim_point(&sub, &z, &r, 0);
            if !(lo..=hi).contains(&p.outputs.alpha) {
                break;
            }
            let rising = out.last().is_some_and(|&(_, t)| p.controls.throttle > t);
            out.push((airspeed, p.controls.throttle));
            // The throttle needed is least at one airspeed (the bottom of the power
            // curve): once it rises walking away, it rises on.
            if rising {
                break;
            }
            previous = p;
        }
        out
    };
    let slower = walk(-0.1);
    let faster = walk(0.1);
    let (v_min, t_min) =
        slower
            .iter()
            .chain(&faster)
            .copied()
            .fold((spec.airspeed, f64::INFINITY), |b, p| {
                if p.1 < b.1 {
                    p
                } else {
                    b
                }
            });
    let at = format!("{:.0} m", spec.altitude);
    if t_min > max {
        return format!(
            "above the ceiling for this weight{climb}: at {at} no airspeed within the model's data \
             trims at full throttle (the least throttle needed is {t_min:.3}, at {v_min:.0} m/s)"
        );
    }
    // The airspeed where the throttle needed crosses the maximum, between two trims.
    let crossing = |side: &[(f64, f64)]| {
        side.windows(2)
            .find(|w| w[1].1 <= max)
            .map(|w| w[0].0 + (max - w[0].1) * (w[1].0 - w[0].0) / (w[1].1 - w[0].1))
    };
    if v_min < spec.airspeed {
        let limit = crossing(&slower).unwrap_or(v_min);
        format!("too fast{climb} at {at}: the throttle's maximum holds this condition up to about {limit:.0} m/s")
    } else {
        let limit = crossing(&faster).unwrap_or(v_min);
        format!(
            "too slow{climb} at {at}, on the back side of the power curve: the throttle's maximum \
             holds this condition from about {limit:.0} m/s"
        )
    }
}
