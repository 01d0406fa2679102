//! The steady flight conditions trim solves for, and the checks a condition must pass
//! before it is solved.

use crate::aircraft::{Aerodynamics, Aircraft, ControlRole};
use crate::atmosphere::{MAX_ALTITUDE, MIN_ALTITUDE};

use super::TrimError;

/// The lowest airspeed trim accepts, m/s: a trim balances the weight with aerodynamic
/// forces, which vanish with the airspeed (slower, the rate terms `q c / 2V` and the
/// state scaling by `1/V` grow without bound).
pub const MIN_TRIM_AIRSPEED: f64 = 1.0;

/// How a turn is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TurnBy {
    /// Turn rate `psi'`, rad/s (positive to the right).
    Rate(f64),
    /// Roll angle `phi` (Euler), rad.
    Bank(f64),
    /// Normal load factor (> 1); turns to the right.
    LoadFactor(f64),
}

/// The sideslip rule of a turn.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Sideslip {
    /// Coordinated: zero sideslip.
    #[default]
    Zero,
    /// Zero lateral specific force (the ball centred).
    ZeroLateralAcceleration,
    /// A given sideslip angle, rad.
    Given(f64),
}

/// How a pull-up is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PullUpBy {
    /// Pitch rate `theta' = q`, rad/s.
    Rate(f64),
    /// Normal load factor.
    LoadFactor(f64),
}

/// A steady flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Condition {
    /// Wings level, straight, at flight-path angle `gamma` (rad; 0 is level).
    WingsLevel {
        /// Flight-path angle, rad, positive climbing.
        gamma: f64,
    },
    /// Steady turn: `phi' = theta' = 0`, `psi'` constant.
    Turn {
        /// Turn rate, bank or load factor.
        by: TurnBy,
        /// Flight-path angle, rad.
        gamma: f64,
        /// Sideslip rule.
        sideslip: Sideslip,
    },
    /// Steady pull-up at the instant the wings are level and the flight path has angle
    /// `gamma`: `phi = psi' = 0`, `theta' = q`.
    PullUp {
        /// Pitch rate or load factor.
        by: PullUpBy,
        /// Flight-path angle at the instant, rad.
        gamma: f64,
    },
    /// Steady roll at the instant the wings are level: `theta' = psi' = 0`, `phi' = p`.
    Roll {
        /// Roll rate, rad/s.
        rate: f64,
        /// Flight-path angle at the instant, rad.
        gamma: f64,
    },
}

impl Condition {
    /// The condition's kind as the JSON output names it.
    pub fn kind(&self) -> &'static str {
        match self {
            Condition::WingsLevel { .. } => "wings_level",
            Condition::Turn { .. } => "turn",
            Condition::PullUp { .. } => "pull_up",
            Condition::Roll { .. } => "roll",
        }
    }

    /// True for the conditions whose accelerations are zero at one instant only.
    pub fn is_instantaneous(&self) -> bool {
        matches!(self, Condition::PullUp { .. } | Condition::Roll { .. })
    }

    /// The same condition at flight-path angle `gamma`, rad.
    pub fn with_gamma(self, gamma: f64) -> Self {
        match self {
            Condition::WingsLevel { .. } => Condition::WingsLevel { gamma },
            Condition::Turn { by, sideslip, .. } => Condition::Turn {
                by,
                gamma,
                sideslip,
            },
            Condition::PullUp { by, .. } => Condition::PullUp { by, gamma },
            Condition::Roll { rate, .. } => Condition::Roll { rate, gamma },
        }
    }

    /// The flight-path angle of the condition, rad.
    pub fn gamma(&self) -> f64 {
        match *self {
            Condition::WingsLevel { gamma }
            | Condition::Turn { gamma, .. }
            | Condition::PullUp { gamma, .. }
            | Condition::Roll { gamma, .. } => gamma,
        }
    }
}

/// What to trim: where, how fast, and the condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimSpec {
    /// Altitude, m.
    pub altitude: f64,
    /// True airspeed, m/s.
    pub airspeed: f64,
    /// The steady condition.
    pub condition: Condition,
}

/// A flight condition as a caller gives it (the program's options, the Python keywords):
/// each quantity optional, SI and radians. [`Request::spec`] makes it a [`TrimSpec`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Request {
    /// Altitude, m (default: the aircraft's reference condition).
    pub altitude: Option<f64>,
    /// True airspeed, m/s (default: the reference condition).
    pub speed: Option<f64>,
    /// Mach number, instead of the speed.
    pub mach: Option<f64>,
    /// Flight-path angle, rad, positive climbing.
    pub gamma: f64,
    /// A steady turn at this roll angle (Euler phi), rad.
    pub bank: Option<f64>,
    /// A steady turn at this turn rate, rad/s.
    pub turn_rate: Option<f64>,
    /// A steady turn (or, with `pull_up`, a pull-up) at this normal load factor.
    pub load_factor: Option<f64>,
    /// The sideslip rule of a turn.
    pub sideslip: Sideslip,
    /// A steady pull-up at this pitch rate, rad/s.
    pub pull_up_rate: Option<f64>,
    /// With `load_factor`: a pull-up, not a turn.
    pub pull_up: bool,
    /// A steady roll at this roll rate, rad/s.
    pub roll_rate: Option<f64>,
}

/// Why a [`Request`] is not one flight condition: the message, and the quantity it is
/// about where it is about one (`speed`, `mach`, `sideslip`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct RequestError {
    /// The quantity at fault, as the request names it.
    pub quantity: Option<&'static str>,
    /// What is wrong.
    pub message: String,
}

impl From<String> for RequestError {
    fn from(message: String) -> Self {
        Self {
            quantity: None,
            message,
        }
    }
}

impl From<&str> for RequestError {
    fn from(message: &str) -> Self {
        message.to_string().into()
    }
}

fn about(quantity: &'static str, message: String) -> RequestError {
    RequestError {
        quantity: Some(quantity),
        message,
    }
}

impl Request {
    /// The trim specification for this aircraft, or why the request is not one
    /// condition.
    pub fn spec(&self, aircraft: &Aircraft) -> Result<TrimSpec, RequestError> {
        let given = |x: &Option<f64>| usize::from(x.is_some());
        let turns = given(&self.bank)
            + given(&self.turn_rate)
            + usize::from(self.load_factor.is_some() && !self.pull_up);
        if self.speed.is_some() && self.mach.is_some() {
            return Err("give the speed or the Mach number, not both".into());
        }
        if turns > 1 {
            return Err("a turn is given by one of bank, turn rate or load factor".into());
        }
        if self.pull_up && self.load_factor.is_none() {
            return Err("a pull-up by load factor needs the load factor".into());
        }
        let pull_ups = given(&self.pull_up_rate) + usize::from(self.pull_up);
        if turns + pull_ups + given(&self.roll_rate) > 1 {
            return Err("give one steady condition: a turn, a pull-up or a roll".into());
        }
        let altitude = self.altitude.unwrap_or(aircraft.reference.altitude);
        let airspeed = match (self.speed, self.mach) {
            (Some(v), _) if v < 0.0 => {
                return Err(about(
                    "speed",
                    format!("speed must not be negative (an airspeed is a magnitude), got {v} m/s"),
                ))
            }
            (Some(v), _) => v,
            (None, Some(mach)) => {
                if !(mach > 0.0 && mach.is_finite()) {
                    return Err(about(
                        "mach",
                        format!("mach must be a positive number, got {mach}"),
                    ));
                }
                mach * aircraft.environment.atmosphere.at(altitude).speed_of_sound
            }
            (None, None) => aircraft.reference.speed,
        };
        let gamma = self.gamma;
        let turn_by = match (self.bank, self.turn_rate, self.load_factor) {
            (Some(phi), _, _) => Some(TurnBy::Bank(phi)),
            (_, Some(rate), _) => Some(TurnBy::Rate(rate)),
            (_, _, Some(n)) if !self.pull_up => Some(TurnBy::LoadFactor(n)),
            _ => None,
        };
        let condition = if let Some(by) = turn_by {
            Condition::Turn {
                by,
                gamma,
                sideslip: self.sideslip,
            }
        } else if let Some(q) = self.pull_up_rate {
            Condition::PullUp {
                by: PullUpBy::Rate(q),
                gamma,
            }
        } else if let Some(n) = self.load_factor.filter(|_| self.pull_up) {
            Condition::PullUp {
                by: PullUpBy::LoadFactor(n),
                gamma,
            }
        } else if let Some(rate) = self.roll_rate {
            Condition::Roll { rate, gamma }
        } else {
            Condition::WingsLevel { gamma }
        };
        if !matches!(condition, Condition::Turn { .. }) && self.sideslip != Sideslip::Zero {
            return Err(about(
                "sideslip",
                "sideslip applies to turns only (give a bank, turn rate or load factor)".into(),
            ));
        }
        Ok(TrimSpec {
            altitude,
            airspeed,
            condition,
        })
    }
}

pub(super) fn check_spec(
    aircraft: &Aircraft,
    spec: &TrimSpec,
    fixed_throttle: Option<f64>,
) -> Result<(), TrimError> {
    let fail = |m: String| Err(TrimError::Condition(m));
    if aircraft.aerodynamics == Aerodynamics::None {
        return fail(format!(
            "{} has no aerodynamics: a trim balances the weight with aerodynamic forces, and a \
             rigid body under gravity has none (simulate it from an untrimmed start)",
            aircraft.name
        ));
    }
    let missing: Vec<&str> = ControlRole::ALL[..3]
        .iter()
        .filter(|role| aircraft.controls.role(**role).is_none())
        .map(|role| role.name())
        .collect();
    if !missing.is_empty() {
        return fail(format!(
            "{} has no {}: trim solves for the elevator, aileron and rudder",
            aircraft.name,
            missing.join(" or ")
        ));
    }
    if !(MIN_ALTITUDE..=MAX_ALTITUDE).contains(&spec.altitude) {
        return fail(format!(
            "altitude {} m is outside the atmosphere model ({MIN_ALTITUDE} to {MAX_ALTITUDE} m)",
            spec.altitude
        ));
    }
    if !(spec.airspeed > 0.0 && spec.airspeed.is_finite()) {
        return fail(format!(
            "airspeed must be positive, got {} m/s",
            spec.airspeed
        ));
    }
    if spec.airspeed < MIN_TRIM_AIRSPEED {
        return fail(format!(
            "airspeed {} m/s is below the {MIN_TRIM_AIRSPEED} m/s trim needs: a trim balances \
             the weight with aerodynamic forces, which vanish with the airspeed",
            spec.airspeed
        ));
    }
    let mach = spec.airspeed
        / aircraft
            .environment
            .atmosphere
            .at(spec.altitude)
            .speed_of_sound;
    let [_, mach_max] = aircraft.aerodynamics.data_range().mach;
    if mach > mach_max {
        return fail(format!(
            "Mach {mach:.3} is beyond the model's data (Mach {mach_max} at most)"
        ));
    }
    let gamma = spec.condition.gamma();
    if gamma.is_nan() || gamma.abs() >= 1.4 {
        return fail(format!(
            "flight-path angle {:.1} deg is not a steady condition sixdof trims (|gamma| < 80 deg)",
            gamma.to_degrees()
        ));
    }
    if fixed_throttle.is_some() && gamma != 0.0 {
        let why = if aircraft.has_thrust() {
            "the throttle is held".to_string()
        } else {
            format!("{} has no propulsion", aircraft.name)
        };
        return fail(format!(
            "{why}: the flight-path angle is solved, not given (leave gamma at 0, got {:.2} deg)",
            gamma.to_degrees()
        ));
    }
    match spec.condition {
        Condition::Turn { by, .. } => match by {
            TurnBy::Bank(phi) if phi.is_nan() || phi.abs() >= 1.4 => fail(format!(
                "bank angle {:.1} deg is too steep for a steady turn (|phi| < 80 deg)",
                phi.to_degrees()
            )),
            TurnBy::LoadFactor(n) if !(n >= gamma.cos() - 1e-9 && n < 15.0) => fail(format!(
                "a steady turn needs a load factor above 1 (exactly 1 is level flight; in a climb \
                 or descent at least cos(gamma) = {:.3}), got {n}",
                gamma.cos()
            )),
            TurnBy::Rate(w) if !w.is_finite() => fail("the turn rate must be finite".into()),
            _ => Ok(()),
        },
        Condition::PullUp {
            by: PullUpBy::LoadFactor(n),
            ..
        } if !(n.is_finite() && n.abs() < 15.0) => fail(format!("load factor {n} is out of range")),
        _ => Ok(()),
    }
}

/// The condition document of the JSON output: `{kind, altitude, airspeed, gamma, ...}`
/// with the condition's own parameters (SI, radians) after them.
#[cfg(feature = "serde")]
impl serde::Serialize for TrimSpec {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("kind", self.condition.kind())?;
        m.serialize_entry("altitude", &self.altitude)?;
        m.serialize_entry("airspeed", &self.airspeed)?;
        match self.condition {
            Condition::WingsLevel { gamma } => m.serialize_entry("gamma", &gamma)?,
            Condition::Turn {
                by,
                gamma,
                sideslip,
            } => {
                m.serialize_entry("gamma", &gamma)?;
                match by {
                    TurnBy::Rate(w) => m.serialize_entry("turn_rate", &w)?,
                    TurnBy::Bank(phi) => m.serialize_entry("bank", &phi)?,
                    TurnBy::LoadFactor(n) => m.serialize_entry("load_factor", &n)?,
                }
                match sideslip {
                    Sideslip::Zero => m.serialize_entry("sideslip", "zero")?,
                    Sideslip::ZeroLateralAcceleration => {
                        m.serialize_entry("sideslip", "zero_lateral_acceleration")?
                    }
                    Sideslip::Given(beta) => m.serialize_entry("sideslip", &beta)?,
                }
            }
            Condition::PullUp { by, gamma } => {
                m.serialize_entry("gamma", &gamma)?;
                match by {
                    PullUpBy::Rate(q) => m.serialize_entry("pitch_rate", &q)?,
                    PullUpBy::LoadFactor(n) => m.serialize_entry("load_factor", &n)?,
                }
            }
            Condition::Roll { rate, gamma } => {
                m.serialize_entry("gamma", &gamma)?;
                m.serialize_entry("roll_rate", &rate)?;
            }
        }
        m.end()
    }
}
