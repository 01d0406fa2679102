//! The controls an aircraft declares: name, unit, limits, and a role.
//!
//! Four roles are those of the seed's decoupled models: elevator, aileron, rudder and
//! throttle, which trim solves for and the longitudinal and lateral models take as their
//! inputs. Every other control (flaps, speed brake, gear ...) has no role: trim holds it
//! at its setting, the full linear model has a column for it, and a simulation can move
//! it. Each control has a slot in [`Controls`]: the four roles first, the others after
//! them in the order declared.

use std::fmt;

use crate::state::{Controls, CONTROLS, MAX_OTHER_CONTROLS};
use crate::units::Kind;

/// The part a control plays in the seed's models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ControlRole {
    /// Pitch control, rad, trailing edge down positive.
    Elevator,
    /// Roll control, rad, right aileron trailing edge down positive.
    Aileron,
    /// Yaw control, rad, trailing edge left positive.
    Rudder,
    /// Thrust control, 0 (idle) to 1 (full).
    Throttle,
}

impl ControlRole {
    /// The four roles in slot order.
    pub const ALL: [ControlRole; CONTROLS] = [
        ControlRole::Elevator,
        ControlRole::Aileron,
        ControlRole::Rudder,
        ControlRole::Throttle,
    ];

    /// The role's slot in [`Controls`].
    pub fn slot(self) -> usize {
        self as usize
    }

    /// The role's name, which is also the control's name in the seed's models.
    pub fn name(self) -> &'static str {
        match self {
            ControlRole::Elevator => "elevator",
            ControlRole::Aileron => "aileron",
            ControlRole::Rudder => "rudder",
            ControlRole::Throttle => "throttle",
        }
    }
}

impl fmt::Display for ControlRole {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The unit of a control's position.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ControlUnit {
    /// A deflection, rad.
    Angle,
    /// A fraction of travel, 0..1 (throttle, speed brake, gear), or a switch (0 off, 1 on).
    Fraction,
    /// A length, m (a control law's altitude or cross-track command).
    Length,
    /// A speed, m/s (a control law's airspeed command).
    Speed,
}

impl ControlUnit {
    /// The SI unit's symbol: `rad`, `1`, `m` or `m/s`.
    pub fn symbol(self) -> &'static str {
        match self {
            ControlUnit::Angle => "rad",
            ControlUnit::Fraction => "1",
            ControlUnit::Length => "m",
            ControlUnit::Speed => "m/s",
        }
    }

    /// The kind of quantity a position is read as on the command line (an angle's bare
    /// number is degrees); `None` for a fraction, a plain number.
    pub fn kind(self) -> Option<Kind> {
        match self {
            ControlUnit::Angle => Some(Kind::Angle),
            ControlUnit::Fraction => None,
            ControlUnit::Length => Some(Kind::Length),
            ControlUnit::Speed => Some(Kind::Speed),
        }
    }

    /// A position for people: degrees for an angle, else in the SI unit.
    pub fn show(self, x: f64) -> String {
        match self {
            ControlUnit::Angle => format!("{:.2} deg", x.to_degrees()),
            ControlUnit::Fraction => format!("{x:.3}"),
            ControlUnit::Length => format!("{x:.2} m"),
            ControlUnit::Speed => format!("{x:.3} m/s"),
        }
    }
}

/// One control of an aircraft.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlDef {
    /// Name on the command line and in the models (`elevator`, `flaps`).
    pub name: String,
    /// Unit of its position.
    pub unit: ControlUnit,
    /// `[min, max]`, in `unit`.
    pub limits: [f64; 2],
    /// Its role, or `None` for a control trim holds at `setting`.
    pub role: Option<ControlRole>,
    /// Where trim holds it and a simulation starts it, in `unit` (controls without a role;
    /// a role's position is a trim unknown).
    pub setting: f64,
    slot: usize,
}

impl ControlDef {
    /// Its slot in [`Controls`].
    pub fn slot(&self) -> usize {
        self.slot
    }
}

/// A control that cannot be declared or set as asked.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ControlError {
    /// Two controls with one name.
    #[error("the control '{0}' is declared twice")]
    Duplicate(String),
    /// A control with a role is named by it, as the seed's models name their inputs.
    #[error("the control with the role {role} is named '{role}', not '{name}'")]
    RoleName {
        /// The role.
        role: ControlRole,
        /// The name given.
        name: String,
    },
    /// No room for another control without a role.
    #[error("at most {MAX_OTHER_CONTROLS} controls besides elevator, aileron, rudder and throttle; '{0}' is one more")]
    TooMany(String),
    /// Limits that are not an interval of finite numbers.
    #[error(
        "the limits of '{name}' must be two finite numbers, the smaller first; got [{lo}, {hi}]"
    )]
    Limits {
        /// The control.
        name: String,
        /// Lower limit.
        lo: f64,
        /// Upper limit.
        hi: f64,
    },
    /// No control of that name.
    #[error("there is no control '{name}'; the controls are {known}")]
    Unknown {
        /// The name asked for.
        name: String,
        /// The names there are, comma-separated.
        known: String,
    },
    /// A setting asked for a control that trim solves for.
    #[error("the {0} is solved for by trim; only controls without a role are held at a setting")]
    Solved(ControlRole),
    /// A setting outside the control's limits.
    #[error("{name} = {} is outside its limits {} to {}", .unit.show(*.value), .unit.show(*.lo), .unit.show(*.hi))]
    OutsideLimits {
        /// The control.
        name: String,
        /// The setting asked for, in `unit`.
        value: f64,
        /// Unit.
        unit: ControlUnit,
        /// Lower limit.
        lo: f64,
        /// Upper limit.
        hi: f64,
    },
}

/// The controls of an aircraft, in declared order. The default is the empty set, of a
/// body with no controls (a rigid body under gravity).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ControlSet {
    defs: Vec<ControlDef>,
}

impl ControlSet {
    /// Elevator, aileron and rudder (rad) and throttle (0..1) with these limits.
    pub fn standard(
        elevator: [f64; 2],
        aileron: [f64; 2],
        rudder: [f64; 2],
        throttle: [f64; 2],
    ) -> Self {
        let mut set = Self { defs: Vec::new() };
        for (role, limits) in ControlRole::ALL
            .into_iter()
            .zip([elevator, aileron, rudder, throttle])
        {
            let unit = match role {
                ControlRole::Throttle => ControlUnit::Fraction,
                _ => ControlUnit::Angle,
            };
            set.declare(role.name(), unit, limits, Some(role))
                .expect("the four roles are distinct and their limits ordered");
        }
        set
    }

    /// Declares one more control; one without a role is held at 0 clamped into its limits.
    pub fn declare(
        &mut self,
        name: &str,
        unit: ControlUnit,
        limits: [f64; 2],
        role: Option<ControlRole>,
    ) -> Result<&ControlDef, ControlError> {
        let [lo, hi] = limits;
        if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
            return Err(ControlError::Limits {
                name: name.into(),
                lo,
                hi,
            });
        }
        if self.defs.iter().any(|d| d.name == name) {
            return Err(ControlError::Duplicate(name.into()));
        }
        let slot = match role {
            Some(role) => {
                if name != role.name() {
                    return Err(ControlError::RoleName {
                        role,
                        name: name.into(),
                    });
                }
                role.slot()
            }
            None => {
                let others = self.defs.iter().filter(|d| d.role.is_none()).count();
                if others == MAX_OTHER_CONTROLS {
                    return Err(ControlError::TooMany(name.into()));
                }
                CONTROLS + others
            }
        };
        self.defs.push(ControlDef {
            name: name.into(),
            unit,
            limits,
            role,
            setting: 0f64.clamp(lo, hi),
            slot,
        });
        Ok(self.defs.last().expect("just pushed"))
    }

    /// The controls in declared order.
    pub fn defs(&self) -> &[ControlDef] {
        &self.defs
    }

    /// The control with this role, if the aircraft has one.
    pub fn role(&self, role: ControlRole) -> Option<&ControlDef> {
        self.defs.iter().find(|d| d.role == Some(role))
    }

    /// The control of this name.
    pub fn get(&self, name: &str) -> Result<&ControlDef, ControlError> {
        self.defs
            .iter()
            .find(|d| d.name == name)
            .ok_or_else(|| ControlError::Unknown {
                name: name.into(),
                known: self.names().join(", "),
            })
    }

    /// Names in declared order.
    pub fn names(&self) -> Vec<&str> {
        self.defs.iter().map(|d| d.name.as_str()).collect()
    }

    /// Limits of a role's control; `[0, 0]` where the aircraft has none.
    pub fn limits(&self, role: ControlRole) -> [f64; 2] {
        self.role(role).map_or([0.0; 2], |d| d.limits)
    }

    /// Sets where trim holds a control without a role, in its unit.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ControlError> {
        let def = self.get(name)?;
        if let Some(role) = def.role {
            return Err(ControlError::Solved(role));
        }
        let [lo, hi] = def.limits;
        if !(lo..=hi).contains(&value) {
            return Err(ControlError::OutsideLimits {
                name: name.into(),
                value,
                unit: def.unit,
                lo,
                hi,
            });
        }
        let slot = def.slot;
        if let Some(d) = self.defs.iter_mut().find(|d| d.slot == slot) {
            d.setting = value;
        }
        Ok(())
    }

    /// The held settings of the controls without a role, the roles' controls zero.
    pub fn settings(&self) -> Controls<f64> {
        let mut c = Controls::zero();
        for d in self.defs.iter().filter(|d| d.role.is_none()) {
            c.set_slot(d.slot, d.setting);
        }
        c
    }

    /// The controls moved inside their limits.
    pub fn clamp(&self, c: &Controls<f64>) -> Controls<f64> {
        let mut out = *c;
        for d in &self.defs {
            let [lo, hi] = d.limits;
            out.set_slot(d.slot, c.slot(d.slot).clamp(lo, hi));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slots_follow_roles_then_declaration() {
        let mut set = ControlSet::standard([-0.3, 0.3], [-0.2, 0.2], [-0.4, 0.4], [0.0, 1.0]);
        set.declare("flaps", ControlUnit::Angle, [0.0, 0.7], None)
            .unwrap();
        set.declare("gear", ControlUnit::Fraction, [0.0, 1.0], None)
            .unwrap();
        assert_eq!(set.get("flaps").unwrap().slot(), CONTROLS);
        assert_eq!(set.get("gear").unwrap().slot(), CONTROLS + 1);
        assert_eq!(set.role(ControlRole::Rudder).unwrap().slot(), 2);
        set.set("flaps", 0.35).unwrap();
        assert_eq!(set.settings().other[0], 0.35);
        assert!(matches!(
            set.set("flaps", 0.8),
            Err(ControlError::OutsideLimits { .. })
        ));
        assert!(matches!(
            set.set("elevator", 0.1),
            Err(ControlError::Solved(_))
        ));
        assert!(matches!(
            set.set("slats", 0.1),
            Err(ControlError::Unknown { .. })
        ));
        let clamped = set.clamp(&Controls {
            other: [2.0; MAX_OTHER_CONTROLS],
            ..Controls::new(1.0, 0.0, 0.0, 2.0)
        });
        assert_eq!(
            (clamped.elevator, clamped.throttle, clamped.other[0]),
            (0.3, 1.0, 0.7)
        );
    }

    #[test]
    fn refuses_what_cannot_be_a_control() {
        let mut set = ControlSet::standard([-0.3, 0.3], [-0.2, 0.2], [-0.4, 0.4], [0.0, 1.0]);
        assert!(matches!(
            set.declare("elevator", ControlUnit::Angle, [0.0, 0.1], None),
            Err(ControlError::Duplicate(_))
        ));
        assert!(matches!(
            set.declare(
                "stab",
                ControlUnit::Angle,
                [0.0, 0.1],
                Some(ControlRole::Elevator)
            ),
            Err(ControlError::RoleName { .. })
        ));
        assert!(matches!(
            set.declare(
                "elevator",
                ControlUnit::Angle,
                [0.0, 0.1],
                Some(ControlRole::Elevator)
            ),
            Err(ControlError::Duplicate(_))
        ));
        assert!(matches!(
            set.declare("flaps", ControlUnit::Angle, [0.5, 0.1], None),
            Err(ControlError::Limits { .. })
        ));
        for i in 0..MAX_OTHER_CONTROLS {
            set.declare(&format!("c{i}"), ControlUnit::Fraction, [0.0, 1.0], None)
                .unwrap();
        }
        assert!(matches!(
            set.declare("one_more", ControlUnit::Fraction, [0.0, 1.0], None),
            Err(ControlError::TooMany(_))
        ));
    }
}
