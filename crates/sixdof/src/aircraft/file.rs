//! Aircraft files: TOML in SI units and radians (the schema is documented in
//! `docs/aircraft-files.md`). A file that does not parse, has an unknown key or a wrong
//! type, or describes impossible physics is refused with the file, line and field.

use std::fmt;
use std::ops::Range;
use std::path::Path;

use serde::de::{Deserializer, Error as _};
use serde::Deserialize;
use toml::Spanned;

use super::derivatives::{
    DerivativeAerodynamics, DragCoefficients, LateralAxes, LateralCoefficients,
    LongitudinalCoefficients,
};
use super::{
    Aerodynamics, Aircraft, ControlSet, ControlUnit, Environment, Geometry, MassProperties,
    Propulsion, ReferenceCondition, Thrust,
};
use crate::atmosphere::{MAX_ALTITUDE, MIN_ALTITUDE};

/// Why a file (an aircraft file, a derivatives file) was refused.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FileError {
    /// The file could not be read.
    #[error("cannot read {path}: {reason}")]
    Read {
        /// The path as given.
        path: String,
        /// The operating system's reason, or [`crate::io::read_capped`]'s.
        reason: std::io::Error,
    },
    /// A DAVE-ML file the aircraft file names was refused.
    #[error(transparent)]
    Component(#[from] crate::daveml::DaveError),
    /// A JSBSim aircraft file (`.xml`) was refused.
    #[error(transparent)]
    Jsbsim(#[from] crate::jsbsim::JsbsimError),
    /// The file was read but is wrong at a place.
    #[error("{file}:{line}: {field}: {message}")]
    Invalid {
        /// File name.
        file: String,
        /// Line number, from 1.
        line: usize,
        /// Dotted key path, such as `mass.ixz`.
        field: String,
        /// What is wrong.
        message: String,
    },
}

/// Reads and validates an aircraft file.
pub fn load(path: &Path) -> Result<Aircraft, FileError> {
    if crate::jsbsim::is_jsbsim_file(path) {
        return Ok(crate::jsbsim::load(path)?);
    }
    let text = crate::io::read_capped(path).map_err(|reason| FileError::Read {
        path: path.display().to_string(),
        reason,
    })?;
    parse(&text, &path.display().to_string())
}

/// Parses and validates the text of an aircraft file; `file` names it in errors.
pub fn parse(text: &str, file: &str) -> Result<Aircraft, FileError> {
    let dir = Path::new(file)
        .parent()
        .unwrap_or(Path::new("."))
        .to_path_buf();
    let resolve = |name: &str| {
        let path = dir.join(name);
        crate::io::read_capped(&path)
            .map(|text| (text, path.display().to_string()))
            .map_err(|e| format!("cannot read {}: {e}", path.display()))
    };
    parse_with(text, file, &resolve)
}

/// [`parse`], the DAVE-ML files a vehicle names read by `resolve` (text and the name to
/// show) instead of from the file's directory: a vehicle whose files travel with it.
pub fn parse_with(
    text: &str,
    file: &str,
    resolve: &super::daveml::Resolver,
) -> Result<Aircraft, FileError> {
    if is_daveml_vehicle(text) {
        return super::daveml::parse(text, file, resolve);
    }
    let raw: RawAircraft = toml::from_str(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        invalid(text, file, span, e.message().trim())
    })?;
    raw.into_aircraft()
        .map_err(|(span, message)| invalid(text, file, span, &message))
}

/// Whether an aircraft file is made of DAVE-ML components (has a `[daveml]` table).
pub(super) fn is_daveml_vehicle(text: &str) -> bool {
    text.parse::<toml::Table>()
        .is_ok_and(|t| t.contains_key("daveml"))
}

/// The error for a place in a file: its line and dotted field path from the offset.
pub(crate) fn invalid(text: &str, file: &str, span: Range<usize>, message: &str) -> FileError {
    let offset = span.start.min(text.len());
    let line = text[..offset].matches('\n').count() + 1;
    // A missing field is placed at its table's header (or the document's start): the
    // field is the table's name and the missing key.
    let missing = message
        .strip_prefix("missing field `")
        .and_then(|rest| rest.split('`').next());
    let field = match missing {
        Some(key) => {
            let header = field_at(text, offset);
            let at_header = text[offset..].trim_start().starts_with('[');
            if at_header && !header.is_empty() {
                format!("{header}.{key}")
            } else {
                key.to_string()
            }
        }
        None => field_at(text, offset),
    };
    FileError::Invalid {
        file: file.to_string(),
        line,
        field,
        message: message.to_string(),
    }
}

/// The dotted key path of the value at a byte offset: the table header above it, the
/// key of its line and, inside an inline table, the inner key.
fn field_at(text: &str, offset: usize) -> String {
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = &text[line_start..line_end];
    let section = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim().to_string());
    let key_of = |s: &str| -> Option<String> {
        let key = s.rsplit(['{', ',']).next()?.trim();
        (!key.is_empty() && !key.starts_with('#')).then(|| key.to_string())
    };
    let mut path: Vec<String> = Vec::new();
    if line.trim_start().starts_with('[') {
        // The place is a table header (a field missing from that table): its own name.
        path.push(line.trim().trim_matches(['[', ']']).trim().to_string());
        return path.join(".");
    }
    path.extend(section);
    let before = &text[line_start..offset.max(line_start)];
    if let Some(eq) = line.find('=') {
        path.extend(key_of(&line[..eq]));
    }
    // Inside an inline table: the key at the offset, or else the last `key =` before it.
    let rest = &text[offset..line_end];
    let word_len = rest
        .find(|c: char| !(c.is_alphanumeric() || c == '_'))
        .unwrap_or(rest.len());
    let at_key = word_len > 0 && rest[word_len..].trim_start().starts_with('=');
    if let Some(open) = before.find('{') {
        if at_key {
            path.push(rest[..word_len].to_string());
            return path.join(".");
        }
        let inner = &before[open..];
        if let Some(eq) = inner.rfind('=') {
            path.extend(key_of(&inner[..eq]));
        } else if let Some(key) = inner.rsplit([',', '{']).next() {
            path.extend(key_of(key));
        }
    }
    path.join(".")
}

/// A number as error messages show it: plain, or in exponent form when very large or
/// very small (`5e-324`, not 324 digits).
pub(crate) fn number(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-3..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A number that must be finite.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Real(pub(crate) f64);

impl<'de> Deserialize<'de> for Real {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let x = f64::deserialize(d)?;
        if x.is_finite() {
            Ok(Real(x))
        } else {
            Err(D::Error::custom(format!("{x} is not a finite number")))
        }
    }
}

/// A number that must be finite and positive.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Positive(pub(crate) f64);

impl<'de> Deserialize<'de> for Positive {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let Real(x) = Real::deserialize(d)?;
        if x > 0.0 {
            Ok(Positive(x))
        } else {
            Err(D::Error::custom(format!("must be positive, got {x}")))
        }
    }
}

/// An array of exactly `N` finite numbers (serde's fixed-size arrays ignore extra items).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Numbers<const N: usize>(pub(crate) [f64; N]);

impl<const N: usize> Default for Numbers<N> {
    fn default() -> Self {
        Numbers([0.0; N])
    }
}

impl<'de, const N: usize> Deserialize<'de> for Numbers<N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let items = Vec::<Real>::deserialize(d)?;
        let values: Vec<f64> = items.iter().map(|x| x.0).collect();
        values.try_into().map(Numbers).map_err(|v: Vec<f64>| {
            D::Error::custom(format!(
                "expected an array of {N} numbers, got {} items",
                v.len()
            ))
        })
    }
}

/// An interval `[min, max]` with `min < max`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Interval(pub(super) [f64; 2]);

impl<'de> Deserialize<'de> for Interval {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let Numbers([lo, hi]) = Numbers::<2>::deserialize(d)?;
        if lo < hi {
            Ok(Interval([lo, hi]))
        } else {
            Err(D::Error::custom(format!(
                "a range [min, max] needs min < max, got [{lo}, {hi}]"
            )))
        }
    }
}

/// Reference speeds a file may give, m/s: from 1 m/s (slower, the rate terms `q c/2V`
/// and the state scaling by `1/u0` grow without bound, and no aircraft is supported by
/// its wing) to 1e4 m/s (beyond orbital speed: no atmospheric flight).
pub(crate) const REFERENCE_SPEED_RANGE: [f64; 2] = [1.0, 1.0e4];

/// A reference speed, m/s, within [`REFERENCE_SPEED_RANGE`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct ReferenceSpeed(pub(crate) f64);

impl<'de> Deserialize<'de> for ReferenceSpeed {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let Real(v) = Real::deserialize(d)?;
        let [lo, hi] = REFERENCE_SPEED_RANGE;
        if (lo..=hi).contains(&v) {
            Ok(ReferenceSpeed(v))
        } else {
            Err(D::Error::custom(format!(
                "a reference speed must lie within {lo} to {hi} m/s, got {} m/s",
                number(v)
            )))
        }
    }
}

/// Text printed to the terminal: one line without control characters.
#[derive(Debug, Clone, Default)]
pub(super) struct Line(pub(super) String);

impl<'de> Deserialize<'de> for Line {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        match text.chars().find(|c| c.is_control()) {
            Some(c) => Err(D::Error::custom(format!(
                "contains the control character U+{:04X}: give one line of printable text",
                c as u32
            ))),
            None => Ok(Line(text)),
        }
    }
}

pub(super) type SpanError = (Range<usize>, String);

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAircraft {
    name: Line,
    source: Line,
    #[serde(default)]
    description: Line,
    reference: Option<RawReference>,
    mass: RawMass,
    geometry: Option<RawGeometry>,
    aero: Option<RawAero>,
    propulsion: Option<RawPropulsion>,
    controls: Option<RawControls>,
    handling: Option<RawHandling>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawReference {
    altitude: Spanned<Real>,
    pub(super) speed: ReferenceSpeed,
    alpha: Option<Real>,
    lift_coefficient: Option<Real>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMass {
    mass: Spanned<Real>,
    ixx: Spanned<Real>,
    iyy: Spanned<Real>,
    izz: Spanned<Real>,
    ixz: Option<Spanned<Real>>,
    #[serde(default)]
    rotor_momentum: Numbers<3>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawGeometry {
    pub(super) wing_area: Positive,
    pub(super) span: Positive,
    pub(super) chord: Positive,
}

/// A TOML table read in the file's order, its keys with their places.
pub(super) struct Ordered<V>(pub(super) Vec<(Spanned<String>, V)>);

impl<V> Default for Ordered<V> {
    fn default() -> Self {
        Ordered(Vec::new())
    }
}

impl<'de, V: Deserialize<'de>> Deserialize<'de> for Ordered<V> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visit<V>(std::marker::PhantomData<V>);
        impl<'de, V: Deserialize<'de>> serde::de::Visitor<'de> for Visit<V> {
            type Value = Ordered<V>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a table")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<Self::Value, A::Error> {
                let mut entries = Vec::new();
                while let Some(key) = map.next_key::<Spanned<String>>()? {
                    entries.push((key, map.next_value()?));
                }
                Ok(Ordered(entries))
            }
        }
        d.deserialize_map(Visit(std::marker::PhantomData))
    }
}

/// A coefficient's derivatives by the further controls: `(slot, value)`.
type FurtherTerms = Vec<(usize, f64)>;

/// One coefficient's derivatives: the model's own keys, and the further controls' names.
type RawCoefficients = Ordered<Real>;

/// The keys each kind of coefficient takes, besides the further controls.
const LONGITUDINAL_KEYS: [&str; 6] = ["zero", "alpha", "alpha_dot", "q", "elevator", "u"];
const DRAG_KEYS: [&str; 4] = ["zero", "alpha", "k", "u"];
const LATERAL_KEYS: [&str; 5] = ["beta", "p", "r", "aileron", "rudder"];

/// The values of a coefficient's own keys (in the order of `keys`, zero where not
/// given) and its derivatives by the further controls `(slot, value)`.
fn coefficients<const K: usize>(
    raw: &RawCoefficients,
    keys: [&str; K],
    controls: &ControlSet,
    table: &str,
) -> Result<([f64; K], FurtherTerms), SpanError> {
    let mut own = [0.0; K];
    let mut others = Vec::new();
    for (key, value) in &raw.0 {
        let name = key.get_ref().as_str();
        if let Some(i) = keys.iter().position(|k| *k == name) {
            own[i] = value.0;
            continue;
        }
        match controls.get(name) {
            Ok(def) if def.role.is_none() => others.push((def.slot(), value.0)),
            _ => {
                let further: Vec<&str> = controls
                    .defs()
                    .iter()
                    .filter(|d| d.role.is_none())
                    .map(|d| d.name.as_str())
                    .collect();
                let declared = if further.is_empty() {
                    "no further control is declared in [controls]".to_string()
                } else {
                    format!(
                        "or a control declared in [controls]: {}",
                        further.join(", ")
                    )
                };
                return Err((
                    key.span(),
                    format!(
                        "unknown key '{name}' in [aero.{table}]: expected one of {}, {declared}",
                        keys.join(", ")
                    ),
                ));
            }
        }
    }
    Ok((own, others))
}

#[derive(Deserialize, Clone, Copy, Default)]
#[serde(rename_all = "lowercase")]
enum RawLateralAxes {
    #[default]
    Stability,
    Body,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAero {
    reference_speed: ReferenceSpeed,
    #[serde(default)]
    lateral_axes: RawLateralAxes,
    alpha_range: Option<Spanned<Interval>>,
    #[serde(default)]
    lift: RawCoefficients,
    #[serde(default)]
    drag: RawCoefficients,
    #[serde(default)]
    side: RawCoefficients,
    #[serde(default)]
    roll: RawCoefficients,
    #[serde(default)]
    pitch: RawCoefficients,
    #[serde(default)]
    yaw: RawCoefficients,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPropulsion {
    max_thrust: Spanned<Real>,
    #[serde(default)]
    density_exponent: Real,
    #[serde(default)]
    speed_exponent: Real,
    #[serde(default)]
    position: Numbers<3>,
    direction: Option<Spanned<Numbers<3>>>,
}

/// A further control: its limits (rad), or its limits and unit.
pub(super) enum RawControl {
    Limits(Interval),
    Declared(RawControlTable),
}

impl<'de> Deserialize<'de> for RawControl {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let value = toml::Value::deserialize(d)?;
        let read = |e: toml::de::Error| D::Error::custom(e.message().trim().to_string());
        match value {
            toml::Value::Table(_) => value.try_into().map(RawControl::Declared).map_err(read),
            _ => value.try_into().map(RawControl::Limits).map_err(read),
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawControlTable {
    limits: Interval,
    #[serde(default)]
    unit: RawControlUnit,
}

#[derive(Deserialize, Clone, Copy, Default)]
enum RawControlUnit {
    #[default]
    #[serde(rename = "rad")]
    Rad,
    #[serde(rename = "1")]
    Fraction,
    #[serde(rename = "m")]
    Length,
    #[serde(rename = "m/s")]
    Speed,
}

pub(super) type RawControls = Ordered<Spanned<RawControl>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawHandling {
    class: Spanned<Line>,
}

/// Control limits of a file that gives none: +-20 deg on each surface, throttle 0..1.
const DEFAULT_SURFACE_LIMIT: f64 = 20.0 * crate::units::DEGREE;
/// Largest control-surface deflection a file may give, rad (90 deg): beyond it a
/// surface points forward, and a limit in degrees given by mistake is caught.
const MAX_SURFACE_LIMIT: f64 = std::f64::consts::FRAC_PI_2;
/// Largest limit of an angle declared with its unit (`{ limits, unit = "rad" }`, a
/// control law's course command), rad (360 deg).
const MAX_ANGLE_LIMIT: f64 = std::f64::consts::TAU;
/// Alpha range of a derivative model whose file gives none: -10 to +20 deg.
const DEFAULT_ALPHA_RANGE: [f64; 2] = [-10.0 * crate::units::DEGREE, 20.0 * crate::units::DEGREE];

fn longitudinal(
    [zero, alpha, alpha_dot, q, elevator, u]: [f64; 6],
    controls: Vec<(usize, f64)>,
) -> LongitudinalCoefficients {
    LongitudinalCoefficients {
        zero,
        alpha,
        alpha_dot,
        q,
        elevator,
        u,
        controls,
    }
}

fn lateral(
    [beta, p, r, aileron, rudder]: [f64; 5],
    controls: Vec<(usize, f64)>,
) -> LateralCoefficients {
    LateralCoefficients {
        beta,
        p,
        r,
        aileron,
        rudder,
        controls,
    }
}

/// The controls of a file: elevator, aileron and rudder (default +-20 deg), throttle
/// (default 0..1), and the further controls it declares, in its order.
pub(super) fn control_set(raw: Option<&RawControls>) -> Result<ControlSet, SpanError> {
    let surface = [-DEFAULT_SURFACE_LIMIT, DEFAULT_SURFACE_LIMIT];
    let mut roles = [surface, surface, surface, [0.0, 1.0]];
    let mut further = Vec::new();
    for (key, value) in raw.map_or(&[][..], |r| &r.0[..]) {
        let name = key.get_ref().as_str();
        let (limits, unit, max_angle) = match value.get_ref() {
            RawControl::Limits(l) => (l.0, RawControlUnit::Rad, MAX_SURFACE_LIMIT),
            RawControl::Declared(t) => (t.limits.0, t.unit, MAX_ANGLE_LIMIT),
        };
        let [lo, hi] = limits;
        let role = ["elevator", "aileron", "rudder", "throttle"]
            .iter()
            .position(|r| *r == name);
        match (role, unit) {
            (Some(3), RawControlUnit::Rad) | (_, RawControlUnit::Fraction)
                if lo < 0.0 || hi > 1.0 =>
            {
                let what = if role == Some(3) {
                    "throttle limits must lie within 0..1 (0 idle, 1 full: no reverse thrust in \
                     this model)"
                        .to_string()
                } else {
                    format!("{name} is a fraction of its travel: its limits must lie within 0..1")
                };
                return Err((value.span(), format!("{what}, got [{lo}, {hi}]")));
            }
            (Some(3), _) | (_, RawControlUnit::Fraction) => {}
            (_, RawControlUnit::Rad) if lo < -max_angle || hi > max_angle => {
                let within = if max_angle == MAX_SURFACE_LIMIT {
                    "+-pi/2 (90 deg)"
                } else {
                    "+-2 pi (360 deg)"
                };
                return Err((
                    value.span(),
                    format!(
                        "{name} limits [{lo}, {hi}] rad must lie within {within}: give radians"
                    ),
                ));
            }
            _ => {}
        }
        match role {
            Some(i) => {
                if !matches!(value.get_ref(), RawControl::Limits(_)) {
                    return Err((
                        value.span(),
                        format!("{name} takes its limits [min, max] only: its unit is fixed"),
                    ));
                }
                roles[i] = limits;
            }
            None => {
                let taken = LONGITUDINAL_KEYS
                    .iter()
                    .chain(&DRAG_KEYS)
                    .chain(&LATERAL_KEYS)
                    .any(|k| *k == name);
                if taken {
                    return Err((
                        key.span(),
                        format!(
                            "a control cannot be named '{name}': the coefficient tables use \
                             that key for their own derivative"
                        ),
                    ));
                }
                further.push((key, limits, unit))
            }
        }
    }
    let [elevator, aileron, rudder, throttle] = roles;
    let mut set = ControlSet::standard(elevator, aileron, rudder, throttle);
    for (key, limits, unit) in further {
        let unit = match unit {
            RawControlUnit::Rad => ControlUnit::Angle,
            RawControlUnit::Fraction => ControlUnit::Fraction,
            RawControlUnit::Length => ControlUnit::Length,
            RawControlUnit::Speed => ControlUnit::Speed,
        };
        set.declare(key.get_ref(), unit, limits, None)
            .map_err(|e| (key.span(), e.to_string()))?;
    }
    Ok(set)
}

impl RawAircraft {
    fn into_aircraft(self) -> Result<Aircraft, SpanError> {
        let m = &self.mass;
        let mass = MassProperties {
            mass: m.mass.get_ref().0,
            ixx: m.ixx.get_ref().0,
            iyy: m.iyy.get_ref().0,
            izz: m.izz.get_ref().0,
            ixz: m.ixz.as_ref().map_or(0.0, |x| x.get_ref().0),
            rotor_momentum: m.rotor_momentum.0,
        };
        if let Err((field, message)) = mass.check() {
            let span = match field {
                "mass" => m.mass.span(),
                "ixx" => m.ixx.span(),
                "iyy" => m.iyy.span(),
                "izz" => m.izz.span(),
                _ => m.ixz.as_ref().map_or(m.izz.span(), |x| x.span()),
            };
            return Err((span, message));
        }
        // Without [aero] the file is a rigid body under gravity: no forces, so nothing
        // for controls or an engine's speed lapse to act through.
        let Some(a) = &self.aero else {
            return self.into_rigid_body(mass);
        };
        let Some(g) = &self.geometry else {
            return Err((0..0, "missing field `geometry`".to_string()));
        };
        let geometry = Geometry {
            wing_area: g.wing_area.0,
            span: g.span.0,
            chord: g.chord.0,
        };
        let alpha_range = match &a.alpha_range {
            Some(range) => {
                let [lo, hi] = range.get_ref().0;
                let limit = std::f64::consts::FRAC_PI_2;
                if lo <= -limit || hi >= limit {
                    return Err((
                        range.span(),
                        format!(
                        "alpha_range [{lo}, {hi}] must lie inside (-pi/2, pi/2) rad: give radians"
                    ),
                    ));
                }
                [lo, hi]
            }
            None => DEFAULT_ALPHA_RANGE,
        };
        let reference_speed = a.reference_speed.0;
        let controls = control_set(self.controls.as_ref())?;
        let long = |raw: &RawCoefficients, table: &str| {
            coefficients(raw, LONGITUDINAL_KEYS, &controls, table).map(|(k, c)| longitudinal(k, c))
        };
        let lat = |raw: &RawCoefficients, table: &str| {
            coefficients(raw, LATERAL_KEYS, &controls, table).map(|(k, c)| lateral(k, c))
        };
        let ([zero, alpha, k, u], drag_controls) =
            coefficients(&a.drag, DRAG_KEYS, &controls, "drag")?;
        let aerodynamics = Aerodynamics::Derivatives(DerivativeAerodynamics {
            reference_speed,
            lateral_axes: match a.lateral_axes {
                RawLateralAxes::Stability => LateralAxes::Stability,
                RawLateralAxes::Body => LateralAxes::Body,
            },
            alpha_range,
            lift: long(&a.lift, "lift")?,
            drag: DragCoefficients {
                zero,
                alpha,
                k,
                u,
                controls: drag_controls,
            },
            side: lat(&a.side, "side")?,
            roll: lat(&a.roll, "roll")?,
            pitch: long(&a.pitch, "pitch")?,
            yaw: lat(&a.yaw, "yaw")?,
        });
        let environment = Environment::default();
        let propulsion = match &self.propulsion {
            None => Propulsion::None,
            Some(p) => {
                let max_thrust = p.max_thrust.get_ref().0;
                if max_thrust < 0.0 {
                    return Err((
                        p.max_thrust.span(),
                        format!("max_thrust must not be negative, got {max_thrust} N"),
                    ));
                }
                let direction = match &p.direction {
                    None => [1.0, 0.0, 0.0],
                    Some(d) => {
                        let v = d.get_ref().0;
                        let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                        if norm == 0.0 {
                            return Err((d.span(), "the thrust direction must not be zero".into()));
                        }
                        v.map(|x| x / norm)
                    }
                };
                Propulsion::Thrust(Thrust {
                    max_thrust,
                    density_exponent: p.density_exponent.0,
                    speed_exponent: p.speed_exponent.0,
                    reference_speed,
                    sea_level_density: environment.atmosphere.sea_level_density(),
                    position: p.position.0,
                    direction,
                })
            }
        };
        let reference = reference_condition(self.reference.as_ref(), reference_speed)?;
        let class = aircraft_class(self.handling.as_ref())?;
        Ok(Aircraft {
            name: self.name.0,
            source: self.source.0,
            description: self.description.0,
            mass,
            geometry,
            aerodynamics,
            propulsion,
            controls,
            environment,
            reference,
            class,
            adjustment: Default::default(),
        })
    }

    /// The aircraft of a file without `[aero]`: mass properties alone, and the geometry
    /// where the file gives it (else none: all zero, which no force model reads).
    fn into_rigid_body(self, mass: MassProperties) -> Result<Aircraft, SpanError> {
        let no_forces = "a file without [aero] is a rigid body under gravity, with no forces";
        if let Some(p) = &self.propulsion {
            return Err((
                p.max_thrust.span(),
                format!("{no_forces}: [propulsion] needs [aero] (its speed lapse is relative to aero.reference_speed)"),
            ));
        }
        if let Some((key, _)) = self.controls.as_ref().and_then(|c| c.0.first()) {
            return Err((
                key.span(),
                format!("{no_forces}: [controls] needs [aero], which the controls act through"),
            ));
        }
        let geometry = self
            .geometry
            .as_ref()
            .map_or_else(Geometry::default, |g| Geometry {
                wing_area: g.wing_area.0,
                span: g.span.0,
                chord: g.chord.0,
            });
        let reference = reference_condition(self.reference.as_ref(), 0.0)?;
        let class = aircraft_class(self.handling.as_ref())?;
        Ok(Aircraft {
            name: self.name.0,
            source: self.source.0,
            description: self.description.0,
            mass,
            geometry,
            aerodynamics: Aerodynamics::None,
            propulsion: Propulsion::None,
            controls: ControlSet::default(),
            environment: Environment::default(),
            reference,
            class,
            adjustment: Default::default(),
        })
    }
}

/// The reference condition of a file (sea level at `default_speed` where it gives none).
pub(super) fn reference_condition(
    raw: Option<&RawReference>,
    default_speed: f64,
) -> Result<ReferenceCondition, SpanError> {
    Ok(match raw {
        None => ReferenceCondition {
            altitude: 0.0,
            speed: default_speed,
            alpha: None,
            lift_coefficient: None,
        },
        Some(r) => {
            let altitude = r.altitude.get_ref().0;
            if !(MIN_ALTITUDE..=MAX_ALTITUDE).contains(&altitude) {
                return Err((r.altitude.span(), format!(
                    "altitude {altitude} m is outside the atmosphere model ({MIN_ALTITUDE} to {MAX_ALTITUDE} m)"
                )));
            }
            ReferenceCondition {
                altitude,
                speed: r.speed.0,
                alpha: r.alpha.map(|x| x.0),
                lift_coefficient: r.lift_coefficient.map(|x| x.0),
            }
        }
    })
}

/// The MIL-F-8785C class of a file's `[handling]`, checked.
pub(super) fn aircraft_class(raw: Option<&RawHandling>) -> Result<Option<String>, SpanError> {
    Ok(match raw {
        None => None,
        Some(h) => {
            let class = h.class.get_ref().0.trim().to_uppercase();
            if !["I", "II", "III", "IV"].contains(&class.as_str()) {
                return Err((
                    h.class.span(),
                    format!(
                        "aircraft class must be one of I, II, III, IV (MIL-F-8785C), got '{}'",
                        h.class.get_ref().0
                    ),
                ));
            }
            Some(class)
        }
    })
}

impl fmt::Display for LateralAxes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            LateralAxes::Stability => "stability",
            LateralAxes::Body => "body",
        })
    }
}
