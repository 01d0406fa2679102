//! Control inputs for simulation: shapes in time added to the initial (trim) controls.
//!
//! The text form used on the command line is `control:shape:arguments`, with units
//! (angles in degrees when bare; throttle dimensionless):
//!
//! | shape | arguments | meaning |
//! |---|---|---|
//! | `step` | `amplitude:start` | `amplitude` from `start` on |
//! | `pulse` | `amplitude:start:width` | `amplitude` for `width` seconds |
//! | `doublet` | `amplitude:start:width` | `+amplitude` for `width`, then `-amplitude` for `width` |
//! | `ramp` | `amplitude:start:duration` | rises linearly to `amplitude` over `duration`, then holds |
//! | `sine` | `amplitude:period[:start]` | `amplitude sin(2 pi (t - start) / period)` from `start` |
//! | `table` | `FILE[:UNIT]` | CSV of `time,value`, interpolated linearly, held at the ends |
//!
//! Example: `elevator:doublet:2deg:1s:1s`. The control is one of the four with a role
//! (`elevator`/`de`, `aileron`/`da`, `rudder`/`dr`, `throttle`/`dt`) or, with
//! [`Input::parse_for`], any control the aircraft declares (`flaps:step:10deg:1s`),
//! an angle or a fraction as it declares it.
//!
//! A table's times are in seconds, its throttle values in throttle units (0..1). Its
//! surface values are in the unit `table:FILE:deg` (or `:rad`) gives, else in the unit
//! its header names for the value column (`time,elevator (deg)`, `[deg]` or `_deg`),
//! else in radians; a unit given both ways must agree. [`table_unit`] says which.

use std::fmt;
use std::path::Path;

use crate::aircraft::{ControlRole, ControlSet, ControlUnit};
use crate::units::{parse, Kind};

/// A control the input acts on.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Control {
    /// Elevator, rad.
    Elevator,
    /// Aileron, rad.
    Aileron,
    /// Rudder, rad.
    Rudder,
    /// Throttle, 0..1.
    Throttle,
    /// A control without a role, by its slot in [`crate::state::Controls`].
    Other {
        /// Its name.
        name: std::sync::Arc<str>,
        /// Slot in [`crate::state::Controls::to_slots`].
        slot: usize,
        /// Unit of its position.
        unit: ControlUnit,
    },
}

impl Control {
    /// Slot in [`crate::state::Controls::to_slots`] (`elevator aileron rudder throttle`
    /// first).
    pub fn index(&self) -> usize {
        match self {
            Control::Elevator => 0,
            Control::Aileron => 1,
            Control::Rudder => 2,
            Control::Throttle => 3,
            Control::Other { slot, .. } => *slot,
        }
    }

    /// The control's name (`elevator`, `flaps`).
    pub fn name(&self) -> &str {
        match self {
            Control::Elevator => "elevator",
            Control::Aileron => "aileron",
            Control::Rudder => "rudder",
            Control::Throttle => "throttle",
            Control::Other { name, .. } => name,
        }
    }

    /// The control of this name: a role's name or short name, else one of `controls`.
    fn parse(name: &str, controls: Option<&ControlSet>) -> Option<Self> {
        match name {
            "elevator" | "de" => Some(Control::Elevator),
            "aileron" | "da" => Some(Control::Aileron),
            "rudder" | "dr" => Some(Control::Rudder),
            "throttle" | "dt" => Some(Control::Throttle),
            _ => {
                let def = controls?.get(name).ok()?;
                Some(match def.role {
                    Some(ControlRole::Elevator) => Control::Elevator,
                    Some(ControlRole::Aileron) => Control::Aileron,
                    Some(ControlRole::Rudder) => Control::Rudder,
                    Some(ControlRole::Throttle) => Control::Throttle,
                    None => Control::Other {
                        name: def.name.as_str().into(),
                        slot: def.slot(),
                        unit: def.unit,
                    },
                })
            }
        }
    }

    /// The unit of its position.
    pub fn unit(&self) -> ControlUnit {
        match self {
            Control::Throttle => ControlUnit::Fraction,
            Control::Other { unit, .. } => *unit,
            _ => ControlUnit::Angle,
        }
    }

    /// The unit of its position on an aircraft with these controls: a role's control
    /// may declare its own (an FCS's normalized stick command is a fraction).
    pub fn unit_on(&self, controls: Option<&ControlSet>) -> ControlUnit {
        match self {
            Control::Other { unit, .. } => *unit,
            role => controls
                .and_then(|c| c.get(role.name()).ok())
                .map_or(role.unit(), |d| d.unit),
        }
    }
}

/// The shape of an input in time; amplitudes in rad (surfaces) or throttle units.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// `amplitude` for `t >= start`.
    Step {
        /// Size of the step.
        amplitude: f64,
        /// Time it starts, s.
        start: f64,
    },
    /// `amplitude` for `start <= t < start + width`.
    Pulse {
        /// Height of the pulse.
        amplitude: f64,
        /// Time it starts, s.
        start: f64,
        /// Duration, s.
        width: f64,
    },
    /// `+amplitude` for one `width`, then `-amplitude` for one `width`.
    Doublet {
        /// Height of each half.
        amplitude: f64,
        /// Time it starts, s.
        start: f64,
        /// Duration of each half, s.
        width: f64,
    },
    /// A linear rise to `amplitude` over `duration`, then held.
    Ramp {
        /// Final value.
        amplitude: f64,
        /// Time it starts, s.
        start: f64,
        /// Rise time, s.
        duration: f64,
    },
    /// `amplitude sin(2 pi (t - start) / period)` for `t >= start`.
    Sine {
        /// Amplitude.
        amplitude: f64,
        /// Period, s.
        period: f64,
        /// Time it starts, s.
        start: f64,
    },
    /// Piecewise-linear in `(time, value)` points, held beyond the ends.
    Table(Vec<(f64, f64)>),
}

impl Shape {
    /// The value at time `t` (s).
    pub fn value(&self, t: f64) -> f64 {
        match *self {
            Shape::Step { amplitude, start } => {
                if t >= start {
                    amplitude
                } else {
                    0.0
                }
            }
            Shape::Pulse {
                amplitude,
                start,
                width,
            } => {
                if t >= start && t < start + width {
                    amplitude
                } else {
                    0.0
                }
            }
            Shape::Doublet {
                amplitude,
                start,
                width,
            } => {
                if t >= start && t < start + width {
                    amplitude
                } else if t >= start + width && t < start + 2.0 * width {
                    -amplitude
                } else {
                    0.0
                }
            }
            Shape::Ramp {
                amplitude,
                start,
                duration,
            } => amplitude * ((t - start) / duration).clamp(0.0, 1.0),
            Shape::Sine {
                amplitude,
                period,
                start,
            } => {
                if t >= start {
                    amplitude * (std::f64::consts::TAU * (t - start) / period).sin()
                } else {
                    0.0
                }
            }
            Shape::Table(ref points) => interpolate(points, t),
        }
    }
}

fn interpolate(points: &[(f64, f64)], t: f64) -> f64 {
    let i = points.partition_point(|&(ti, _)| ti <= t);
    if i == 0 {
        return points[0].1;
    }
    if i == points.len() {
        return points[i - 1].1;
    }
    let (t0, v0) = points[i - 1];
    let (t1, v1) = points[i];
    v0 + (v1 - v0) * (t - t0) / (t1 - t0)
}

/// One input: a shape on a control.
#[derive(Debug, Clone, PartialEq)]
pub struct Input {
    /// The control it moves.
    pub control: Control,
    /// Its shape in time.
    pub shape: Shape,
}

/// Why an input text was refused.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    /// The input text.
    pub text: String,
    /// What is wrong.
    pub reason: String,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "input '{}': {}", self.text, self.reason)
    }
}

impl std::error::Error for InputError {}

/// The four controls with a role (module docs).
impl std::str::FromStr for Input {
    type Err = InputError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        Input::parse(text, None)
    }
}

impl Input {
    /// An input on any control of `controls` (module docs).
    pub fn parse_for(text: &str, controls: &ControlSet) -> Result<Self, InputError> {
        Input::parse(text, Some(controls))
    }

    fn parse(text: &str, controls: Option<&ControlSet>) -> Result<Self, InputError> {
        let fail = |reason: String| InputError {
            text: text.to_string(),
            reason,
        };
        let parts: Vec<&str> = text.split(':').map(str::trim).collect();
        let control = Control::parse(parts[0], controls).ok_or_else(|| {
            let names = match controls {
                Some(c) if c.defs().is_empty() => "the aircraft has no controls".to_string(),
                Some(c) => format!("one of {}", c.names().join(", ")),
                None => "one of elevator, aileron, rudder, throttle".to_string(),
            };
            fail(format!("unknown control '{}' ({names})", parts[0]))
        })?;
        let shape_name = parts.get(1).copied().unwrap_or("");
        let args = parts.get(2..).unwrap_or(&[]);
        let kind = control.unit_on(controls).kind();
        let amplitude = |s: &str| match kind {
            Some(kind) => parse(s, kind).map_err(|e| fail(e.to_string())),
            None => s
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    fail(format!(
                        "'{s}' is not a {} amount (a number)",
                        match control {
                            Control::Throttle => "throttle",
                            _ => "control",
                        }
                    ))
                }),
        };
        let time = |s: &str| parse(s, Kind::Time).map_err(|e| fail(e.to_string()));
        let positive_time = |s: &str| {
            let t = time(s)?;
            if t > 0.0 {
                Ok(t)
            } else {
                Err(fail(format!("'{s}' must be a positive time")))
            }
        };
        let want = |n: usize, usage: &str| {
            if args.len() == n {
                Ok(())
            } else {
                Err(fail(format!("{shape_name} takes {usage}")))
            }
        };
        let shape = match shape_name {
            "step" => {
                want(2, "amplitude:start")?;
                Shape::Step {
                    amplitude: amplitude(args[0])?,
                    start: time(args[1])?,
                }
            }
            "pulse" | "doublet" => {
                want(3, "amplitude:start:width")?;
                let (amplitude, start, width) =
                    (amplitude(args[0])?, time(args[1])?, positive_time(args[2])?);
                if shape_name == "pulse" {
                    Shape::Pulse {
                        amplitude,
                        start,
                        width,
                    }
                } else {
                    Shape::Doublet {
                        amplitude,
                        start,
                        width,
                    }
                }
            }
            "ramp" => {
                want(3, "amplitude:start:duration")?;
                Shape::Ramp {
                    amplitude: amplitude(args[0])?,
                    start: time(args[1])?,
                    duration: positive_time(args[2])?,
                }
            }
            "sine" => {
                if !(2..=3).contains(&args.len()) {
                    return Err(fail("sine takes amplitude:period[:start]".into()));
                }
                Shape::Sine {
                    amplitude: amplitude(args[0])?,
                    period: positive_time(args[1])?,
                    start: args.get(2).map_or(Ok(0.0), |s| time(s))?,
                }
            }
            "table" => {
                if !(1..=2).contains(&args.len()) {
                    return Err(fail("table takes FILE or FILE:UNIT (deg or rad)".into()));
                }
                let path = Path::new(args[0]);
                let (scale, _) = table_unit(kind, path, args.get(1).copied()).map_err(fail)?;
                let points = read_table(path).map_err(fail)?;
                Shape::Table(points.into_iter().map(|(t, v)| (t, v * scale)).collect())
            }
            _ => {
                return Err(fail(format!(
                    "unknown shape '{shape_name}' (one of step, pulse, doublet, ramp, sine, table)"
                )))
            }
        };
        Ok(Input { control, shape })
    }
}

/// Where the unit of a table's values comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnitSource {
    /// `table:FILE:UNIT`.
    Given,
    /// The file's header.
    Header,
    /// Neither: radians for a surface, throttle units for the throttle.
    Default,
}

/// The factor to SI (rad, or throttle units) and the unit's name of the values of the
/// table `path` on a control whose position is of `kind` (`None`: a fraction, a plain
/// number), with the unit `given` in the input text (module docs).
pub fn table_unit(
    kind: Option<Kind>,
    path: &Path,
    given: Option<&str>,
) -> Result<(f64, UnitSource), String> {
    let name = path.display();
    let Some(kind) = kind else {
        return match given {
            None | Some("1") => Ok((1.0, UnitSource::Default)),
            Some(unit) => Err(format!(
                "a throttle table is in throttle units (0..1), not '{unit}'"
            )),
        };
    };
    let factor = |unit: &str| parse(&format!("1{unit}"), kind).ok();
    let units = kind.unit_names().join(", ");
    let what = format!("{} unit ({units})", kind.article_name());
    let given = given
        .map(|unit| factor(unit).ok_or_else(|| format!("'{unit}' is not {what}")))
        .transpose()?;
    let header = header_unit(path)?
        .map(|unit| {
            factor(&unit).ok_or_else(|| format!("{name}: the header's unit '{unit}' is not {what}"))
        })
        .transpose()?;
    match (given, header) {
        (Some(g), Some(h)) if (g - h).abs() > 1e-15 => Err(format!(
            "{name}: the header names another unit than the input gives"
        )),
        (Some(g), _) => Ok((g, UnitSource::Given)),
        (None, Some(h)) => Ok((h, UnitSource::Header)),
        (None, None) => Ok((1.0, UnitSource::Default)),
    }
}

/// The unit the header line of a table names for its value column: `(UNIT)`, `[UNIT]`
/// or a `_UNIT` suffix; `None` without a header or a unit.
fn header_unit(path: &Path) -> Result<Option<String>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let Some(first) = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
    else {
        return Ok(None);
    };
    let Some(value) = first.split(',').nth(1).map(str::trim) else {
        return Ok(None);
    };
    if value.parse::<f64>().is_ok() {
        return Ok(None);
    }
    let bracketed = |open: char, close: char| {
        let start = value.find(open)? + 1;
        let end = value[start..].find(close)? + start;
        Some(value[start..end].trim().to_string())
    };
    Ok(bracketed('(', ')')
        .or_else(|| bracketed('[', ']'))
        .or_else(|| {
            value
                .rsplit_once('_')
                .map(|(_, u)| u.to_string())
                .filter(|u| u == "deg" || u == "rad")
        }))
}

/// Reads a `time,value` CSV (a header line is allowed); times must increase.
fn read_table(path: &Path) -> Result<Vec<(f64, f64)>, String> {
    let name = path.display();
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(std::io::Cursor::new(
            crate::io::read_capped(path).map_err(|e| format!("cannot read {name}: {e}"))?,
        ));
    let mut points: Vec<(f64, f64)> = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let record = record.map_err(|e| format!("{name}: {e}"))?;
        let line = record.position().map_or(i + 1, |p| p.line() as usize);
        let cell = |k: usize| record.get(k).and_then(|s| s.parse::<f64>().ok());
        match (cell(0), cell(1), record.len()) {
            (Some(t), Some(v), 2) if t.is_finite() && v.is_finite() => {
                if points.last().is_some_and(|&(t0, _)| t <= t0) {
                    return Err(format!("{name}:{line}: times must increase"));
                }
                points.push((t, v));
            }
            // A header line of names.
            _ if i == 0 && cell(0).is_none() => {}
            _ => {
                return Err(format!(
                    "{name}:{line}: expected two numbers, time (s) and value"
                ))
            }
        }
    }
    if points.is_empty() {
        return Err(format!("{name}: the table has no rows"));
    }
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::DEGREE;
    use approx::assert_relative_eq;

    #[test]
    fn a_doublet_is_up_then_down_then_zero() {
        let input: Input = "elevator:doublet:2deg:1s:1s".parse().unwrap();
        assert_eq!(input.control, Control::Elevator);
        assert_eq!(input.shape.value(0.5), 0.0);
        assert_relative_eq!(input.shape.value(1.5), 2.0 * DEGREE);
        assert_relative_eq!(input.shape.value(2.5), -2.0 * DEGREE);
        assert_eq!(input.shape.value(3.5), 0.0);
    }

    #[test]
    fn a_stick_command_declared_as_a_fraction_is_read_as_one() {
        // A flight control system's elevator is the pilot's normalized command: 0.1 is a
        // tenth of the stick's travel, not 0.1 deg.
        let mut controls = ControlSet::default();
        for role in ControlRole::ALL {
            controls
                .declare(role.name(), ControlUnit::Fraction, [-1.0, 1.0], Some(role))
                .unwrap();
        }
        let input = Input::parse_for("elevator:doublet:0.1:1s:1s", &controls).unwrap();
        assert_eq!(input.control, Control::Elevator);
        assert_eq!(input.shape.value(1.5), 0.1);
        assert!(Input::parse_for("elevator:step:2deg:1s", &controls).is_err());
        // Without the aircraft's controls, the elevator is an angle.
        let input: Input = "elevator:step:0.1:1s".parse().unwrap();
        assert_relative_eq!(input.shape.value(1.5), 0.1 * DEGREE);
    }

    #[test]
    fn ramps_sines_and_steps_have_their_values() {
        let ramp: Input = "throttle:ramp:0.2:1s:4s".parse().unwrap();
        assert_relative_eq!(ramp.shape.value(3.0), 0.1);
        assert_relative_eq!(ramp.shape.value(10.0), 0.2);
        let sine: Input = "aileron:sine:1deg:4s".parse().unwrap();
        assert_relative_eq!(sine.shape.value(1.0), DEGREE);
        let step: Input = "rudder:step:-1:2s".parse().unwrap();
        assert_relative_eq!(step.shape.value(2.0), -DEGREE);
    }

    #[test]
    fn malformed_inputs_say_what_is_wrong() {
        for (text, needle) in [
            ("flaps:step:1:1", "unknown control"),
            ("elevator:wobble:1:1", "unknown shape"),
            ("elevator:doublet:1deg:1s", "amplitude:start:width"),
            ("elevator:pulse:1deg:1s:0s", "positive time"),
            ("elevator:step:1furlong:1s", "not a valid angle"),
            ("throttle:step:half:1s", "throttle amount"),
            ("elevator:table:/nonexistent.csv", "cannot read"),
        ] {
            let err = text.parse::<Input>().unwrap_err().to_string();
            assert!(err.contains(needle), "{text}: {err}");
        }
    }
}
