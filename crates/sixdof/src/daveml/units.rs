//! DAVE-ML unit strings (the AIAA S-119 convention, after AIAA R-004): unit symbols
//! written one after another multiply (`slugft2` is slug ft^2, `ftlbf` ft lbf), a digit
//! after a symbol is its power (`ft_s2`), and each `_` divides by what follows it
//! (`ft_s` is ft/s, `_deg` is 1/deg, `s_rad` s/rad). `nd` (or an empty string) is a
//! plain number, `frac` a fraction, `pct` a percentage.
//!
//! A unit is its factor to SI and its dimension, so a value crosses into sixdof once, as
//! `value_si = factor * value` (no unit here has an offset; degrees Fahrenheit and Celsius
//! are refused by name, as is the ambiguous `lb`).

/// A dimension as powers of length, mass, time and angle (force is `mass length time^-2`).
pub type Dimension = [i8; 4];

/// A dimensionless number.
pub const NUMBER: Dimension = [0, 0, 0, 0];
/// Length, m.
pub const LENGTH: Dimension = [1, 0, 0, 0];
/// Area, m^2.
pub const AREA: Dimension = [2, 0, 0, 0];
/// Mass, kg.
pub const MASS: Dimension = [0, 1, 0, 0];
/// Moment or product of inertia, kg m^2.
pub const INERTIA: Dimension = [2, 1, 0, 0];
/// Speed, m/s.
pub const SPEED: Dimension = [1, 0, -1, 0];
/// Angle, rad.
pub const ANGLE: Dimension = [0, 0, 0, 1];
/// Angular rate, rad/s.
pub const ANGULAR_RATE: Dimension = [0, 0, -1, 1];
/// Force, N.
pub const FORCE: Dimension = [1, 1, -2, 0];
/// Moment, N m.
pub const MOMENT: Dimension = [2, 1, -2, 0];
/// Pressure, Pa.
pub const PRESSURE: Dimension = [-1, 1, -2, 0];
/// Density, kg/m^3.
pub const DENSITY: Dimension = [-3, 1, 0, 0];

/// A parsed unit: `value_si = factor * value`, of dimension `dimension`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Factor to SI.
    pub factor: f64,
    /// Powers of length, mass, time, angle.
    pub dimension: Dimension,
}

const FT: f64 = 0.3048;
const SLUG: f64 = 14.593_902_937_206_364;
const LBF: f64 = 4.448_221_615_260_5;
const NMI: f64 = 1852.0;
const DEG: f64 = std::f64::consts::PI / 180.0;

/// The unit symbols, longest first where one begins another (`nmi` before `m`).
const SYMBOLS: [(&str, f64, Dimension); 26] = [
    ("slug", SLUG, MASS),
    ("frac", 1.0, NUMBER),
    ("nmi", NMI, LENGTH),
    ("lbf", LBF, FORCE),
    ("lbm", SLUG / 32.174_048_556_430_45, MASS),
    ("psf", LBF / (FT * FT), PRESSURE),
    ("psi", LBF / (0.0254 * 0.0254), PRESSURE),
    ("rad", 1.0, ANGLE),
    ("deg", DEG, ANGLE),
    ("sec", 1.0, [0, 0, 1, 0]),
    ("min", 60.0, [0, 0, 1, 0]),
    ("hr", 3600.0, [0, 0, 1, 0]),
    ("pct", 0.01, NUMBER),
    ("kts", NMI / 3600.0, SPEED),
    ("kt", NMI / 3600.0, SPEED),
    ("km", 1000.0, LENGTH),
    ("kg", 1.0, MASS),
    ("ft", FT, LENGTH),
    ("in", 0.0254, LENGTH),
    ("nd", 1.0, NUMBER),
    ("Pa", 1.0, PRESSURE),
    ("m", 1.0, LENGTH),
    ("g", 1e-3, MASS),
    ("s", 1.0, [0, 0, 1, 0]),
    ("h", 3600.0, [0, 0, 1, 0]),
    ("N", 1.0, FORCE),
];

/// Why a unit string was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// A symbol that is not a unit this reader knows, or is ambiguous.
    #[error("unit '{unit}': {reason}")]
    Unknown {
        /// The whole unit string.
        unit: String,
        /// What is wrong with it.
        reason: String,
    },
}

/// Parses a DAVE-ML unit string (module docs).
pub fn parse(text: &str) -> Result<Unit, UnitError> {
    let unknown = |reason: String| UnitError::Unknown {
        unit: text.to_string(),
        reason,
    };
    let mut unit = Unit {
        factor: 1.0,
        dimension: NUMBER,
    };
    for (group, part) in text.trim().split('_').enumerate() {
        let sign: i8 = if group == 0 { 1 } else { -1 };
        let mut rest = part;
        while !rest.is_empty() {
            if rest.starts_with("lb") && !rest.starts_with("lbf") && !rest.starts_with("lbm") {
                return Err(unknown(
                    "'lb' could be pound-force (lbf) or pound-mass (lbm)".into(),
                ));
            }
            if rest.starts_with("deg") && matches!(rest[3..].chars().next(), Some('F' | 'C')) {
                return Err(unknown(
                    "temperatures with an offset are not converted".into(),
                ));
            }
            let Some(&(symbol, factor, dimension)) =
                SYMBOLS.iter().find(|(s, _, _)| rest.starts_with(s))
            else {
                return Err(unknown(format!("'{rest}' is not a unit symbol")));
            };
            rest = &rest[symbol.len()..];
            let digits = rest.len() - rest.trim_start_matches(|c: char| c.is_ascii_digit()).len();
            let power: i8 = if digits == 0 {
                1
            } else {
                rest[..digits]
                    .parse()
                    .ok()
                    .filter(|p: &i8| (1..=4).contains(p))
                    .ok_or_else(|| unknown(format!("power {} out of range", &rest[..digits])))?
            };
            rest = &rest[digits..];
            let power = power * sign;
            unit.factor *= factor.powi(power.into());
            for (d, s) in unit.dimension.iter_mut().zip(dimension) {
                *d += s * power;
            }
        }
    }
    Ok(unit)
}

/// The SI unit of a dimension, in words for messages (`m/s`, `rad`, `1`).
pub fn si_name(dimension: Dimension) -> String {
    let named = [
        (NUMBER, "1"),
        (LENGTH, "m"),
        (AREA, "m^2"),
        (MASS, "kg"),
        (INERTIA, "kg m^2"),
        (SPEED, "m/s"),
        (ANGLE, "rad"),
        (ANGULAR_RATE, "rad/s"),
        (FORCE, "N"),
        (MOMENT, "N m"),
        (PRESSURE, "Pa"),
        (DENSITY, "kg/m^3"),
    ];
    match named.iter().find(|(d, _)| *d == dimension) {
        Some((_, name)) => name.to_string(),
        None => {
            let base = ["m", "kg", "s", "rad"];
            let parts: Vec<String> = dimension
                .iter()
                .zip(base)
                .filter(|(p, _)| **p != 0)
                .map(|(p, b)| format!("{b}^{p}"))
                .collect();
            parts.join(" ")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1.0)
    }

    #[test]
    fn compound_units_by_hand() {
        let u = parse("ft_s").unwrap();
        assert!(close(u.factor, 0.3048) && u.dimension == SPEED);
        let u = parse("slugft2").unwrap();
        assert!(close(u.factor, 14.593_902_937_206_364 * 0.3048 * 0.3048));
        assert_eq!(u.dimension, INERTIA);
        let u = parse("ftlbf").unwrap();
        assert!(close(u.factor, 0.3048 * 4.448_221_615_260_5) && u.dimension == MOMENT);
        let u = parse("_deg").unwrap();
        assert!(close(u.factor, 180.0 / std::f64::consts::PI));
        assert_eq!(u.dimension, [0, 0, 0, -1]);
        let u = parse("deg_s").unwrap();
        assert!(close(u.factor, std::f64::consts::PI / 180.0) && u.dimension == ANGULAR_RATE);
        assert!(close(parse("pct").unwrap().factor, 0.01));
        let u = parse("nmi_h").unwrap();
        assert!(close(u.factor, 1852.0 / 3600.0) && u.dimension == SPEED);
        // One slug weighs 32.174 lbm.
        assert!(close(
            parse("lbm").unwrap().factor * 32.174_048_556_430_45,
            SLUG
        ));
        assert_eq!(parse("nd").unwrap().factor, 1.0);
        assert_eq!(parse("").unwrap().dimension, NUMBER);
    }

    #[test]
    fn unknown_and_ambiguous_units_are_refused_by_name() {
        let e = parse("lb").unwrap_err().to_string();
        assert!(e.contains("'lb'") && e.contains("lbf"), "{e}");
        let e = parse("furlong").unwrap_err().to_string();
        assert!(e.contains("furlong"), "{e}");
        assert!(parse("degF").is_err());
        assert!(parse("ft9").is_err());
    }
}
