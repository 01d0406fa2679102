//! Units at the edges: conversion constants and parsing of quantities such as
//! `"10000ft"`, `"250kt"` or `"3deg/s"`.
//!
//! Everything inside sixdof is SI (m, kg, s, N) with angles in radians. Other units
//! appear only here, where a number is read from a person, and are converted once.

use std::fmt;

/// Standard acceleration of gravity, m/s^2 (CGPM 1901, used by US 1976).
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// One international foot, m.
pub const FOOT: f64 = 0.3048;
/// One knot, m/s.
pub const KNOT: f64 = 1852.0 / 3600.0;
/// One pound-force, N.
pub const POUND_FORCE: f64 = 4.448_221_615_260_5;
/// One slug, kg (lbf s^2 / ft).
pub const SLUG: f64 = POUND_FORCE / FOOT;
/// One slug ft^2, kg m^2.
pub const SLUG_FT2: f64 = SLUG * FOOT * FOOT;
/// One degree, rad.
pub const DEGREE: f64 = std::f64::consts::PI / 180.0;

/// What a quantity measures; decides which unit suffixes it accepts and what a bare
/// number means.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// m; also `ft`, `km`.
    Length,
    /// m/s; also `ft/s`, `kt`, `km/h`.
    Speed,
    /// A bare number is degrees; also `deg`, `rad`.
    Angle,
    /// A bare number is deg/s; also `deg/s`, `rad/s`.
    AngularRate,
    /// s; also `ms`, `min`.
    Time,
    /// kg; also `lb` (pound mass), `slug`.
    Mass,
}

impl Kind {
    /// The accepted suffixes and the factor that converts each to SI.
    fn units(self) -> &'static [(&'static str, f64)] {
        match self {
            Kind::Length => &[("m", 1.0), ("km", 1000.0), ("ft", FOOT)],
            Kind::Speed => &[
                ("m/s", 1.0),
                ("ft/s", FOOT),
                ("fps", FOOT),
                ("kt", KNOT),
                ("kts", KNOT),
                ("km/h", 1.0 / 3.6),
            ],
            Kind::Angle => &[("deg", DEGREE), ("rad", 1.0)],
            Kind::AngularRate => &[("deg/s", DEGREE), ("rad/s", 1.0)],
            Kind::Time => &[("s", 1.0), ("ms", 1e-3), ("min", 60.0)],
            Kind::Mass => &[("kg", 1.0), ("lb", 0.453_592_37), ("slug", SLUG)],
        }
    }

    /// The factor applied to a number given without a unit.
    fn bare_factor(self) -> f64 {
        match self {
            Kind::Angle | Kind::AngularRate => DEGREE,
            _ => 1.0,
        }
    }

    /// The unit a number given without one is in.
    fn bare_unit(self) -> &'static str {
        match self {
            Kind::Angle => "deg",
            Kind::AngularRate => "deg/s",
            _ => self.units()[0].0,
        }
    }

    /// The units it may be given in (`deg`, `rad`).
    pub fn unit_names(self) -> Vec<&'static str> {
        self.units().iter().map(|(u, _)| *u).collect()
    }

    /// The unit whose factor to SI is `factor` (`deg` of `pi / 180`), else the SI unit's.
    pub fn unit_of(self, factor: f64) -> &'static str {
        let units = self.units();
        units
            .iter()
            .find(|(_, f)| (f - factor).abs() <= 1e-15 * f.abs())
            .unwrap_or(&units[0])
            .0
    }

    /// Its name with an article: `an angle`, `a length`.
    pub fn article_name(self) -> String {
        match self {
            Kind::Angle | Kind::AngularRate => format!("an {}", self.name()),
            _ => format!("a {}", self.name()),
        }
    }

    fn name(self) -> &'static str {
        match self {
            Kind::Length => "length",
            Kind::Speed => "speed",
            Kind::Angle => "angle",
            Kind::AngularRate => "angular rate",
            Kind::Time => "time",
            Kind::Mass => "mass",
        }
    }
}

/// A quantity that could not be read.
#[derive(Debug, Clone, PartialEq)]
pub struct ParseQuantityError {
    /// The text as given.
    pub text: String,
    /// What was expected.
    pub kind: Kind,
    /// True when the text is a number but not a finite one (`nan`, `inf`, `1e999`).
    pub not_finite: bool,
}

impl fmt::Display for ParseQuantityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.not_finite {
            return write!(
                f,
                "'{}' is not a finite {}: give a number such as 1.5",
                self.text,
                self.kind.name()
            );
        }
        let units: Vec<&str> = self.kind.units().iter().map(|(u, _)| *u).collect();
        let bare = match self.kind {
            Kind::Angle => "degrees",
            kind => kind.bare_unit(),
        };
        write!(
            f,
            "'{}' is not a valid {}: give a number with one of the units {} (a bare number is {})",
            self.text,
            self.kind.name(),
            units.join(", "),
            bare
        )
    }
}

impl std::error::Error for ParseQuantityError {}

/// Reads a quantity of the given kind and returns it in SI units (radians for angles).
/// The unit suffix is case-insensitive (`120KT`, `10000FT`, `5DEG`); a value that is not
/// finite (`nan`, `inf`) is refused.
///
/// ```
/// use sixdof::units::{parse, Kind, FOOT};
/// assert_eq!(parse("10000ft", Kind::Length).unwrap(), 10000.0 * FOOT);
/// assert!((parse("5", Kind::Angle).unwrap() - 5f64.to_radians()).abs() < 1e-15);
/// ```
pub fn parse(text: &str, kind: Kind) -> Result<f64, ParseQuantityError> {
    split(text, kind).map(|q| q.value * q.factor)
}

/// A quantity as given: the number in its own unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    /// The number as written, in `unit`.
    pub value: f64,
    /// The unit, as [`Kind`] lists it (`ft`, `deg`); for a bare number the unit it
    /// means (`m`, `deg`).
    pub unit: &'static str,
    /// The factor from `unit` to SI.
    pub factor: f64,
}

/// Reads a quantity of the given kind as given, number and unit apart (the rules of
/// [`parse`]), so it can be shown in the unit the person chose.
///
/// ```
/// use sixdof::units::{split, Kind, FOOT};
/// let q = split("10000FT", Kind::Length).unwrap();
/// assert_eq!((q.value, q.unit, q.factor), (10000.0, "ft", FOOT));
/// ```
pub fn split(text: &str, kind: Kind) -> Result<Quantity, ParseQuantityError> {
    let error = || ParseQuantityError {
        text: text.to_string(),
        kind,
        not_finite: false,
    };
    let not_finite = || ParseQuantityError {
        not_finite: true,
        ..error()
    };
    let trimmed = text.trim();
    if trimmed.parse::<f64>().is_ok_and(|v| !v.is_finite()) {
        return Err(not_finite());
    }
    let split = trimmed
        .char_indices()
        .find(|&(i, c)| c.is_ascii_alphabetic() && !is_exponent(trimmed, i) || c == '/' || c == '%')
        .map_or(trimmed.len(), |(i, _)| i);
    let (number, unit) = trimmed.split_at(split);
    let value: f64 = number.trim().parse().map_err(|_| error())?;
    if !value.is_finite() {
        return Err(not_finite());
    }
    let unit = unit.trim().to_ascii_lowercase();
    let (unit, factor) = if unit.is_empty() {
        (kind.bare_unit(), kind.bare_factor())
    } else {
        kind.units()
            .iter()
            .find(|(u, _)| *u == unit)
            .copied()
            .ok_or_else(error)?
    };
    Ok(Quantity {
        value,
        unit,
        factor,
    })
}

/// True where the `e`/`E` at byte `i` is a float exponent (`1e3`, `2.5E-2`).
fn is_exponent(text: &str, i: usize) -> bool {
    let bytes = text.as_bytes();
    matches!(bytes[i], b'e' | b'E')
        && i > 0
        && (bytes[i - 1].is_ascii_digit() || bytes[i - 1] == b'.')
        && bytes
            .get(i + 1)
            .is_some_and(|c| c.is_ascii_digit() || *c == b'-' || *c == b'+')
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn lengths_speeds_and_angles_convert_to_si() {
        assert_relative_eq!(parse("3000m", Kind::Length).unwrap(), 3000.0);
        assert_relative_eq!(parse("10000ft", Kind::Length).unwrap(), 3048.0);
        assert_relative_eq!(parse("1.5km", Kind::Length).unwrap(), 1500.0);
        assert_relative_eq!(parse("120m/s", Kind::Speed).unwrap(), 120.0);
        assert_relative_eq!(parse("502ft/s", Kind::Speed).unwrap(), 153.0096);
        assert_relative_eq!(
            parse("250kt", Kind::Speed).unwrap(),
            128.611_111,
            epsilon = 1e-6
        );
        assert_relative_eq!(parse("180deg", Kind::Angle).unwrap(), std::f64::consts::PI);
        assert_relative_eq!(parse("0.1rad", Kind::Angle).unwrap(), 0.1);
        assert_relative_eq!(parse("-3", Kind::Angle).unwrap(), -3.0 * DEGREE);
        assert_relative_eq!(parse("3deg/s", Kind::AngularRate).unwrap(), 3.0 * DEGREE);
        assert_relative_eq!(parse("0.3rad/s", Kind::AngularRate).unwrap(), 0.3);
        assert_relative_eq!(parse("10ms", Kind::Time).unwrap(), 0.01);
        assert_relative_eq!(parse("1e3m", Kind::Length).unwrap(), 1000.0);
        assert_relative_eq!(parse("2.5E-2 s", Kind::Time).unwrap(), 0.025);
    }

    #[test]
    fn unknown_units_and_garbage_are_refused_with_the_text() {
        for (text, kind) in [
            ("12 parsecs", Kind::Length),
            ("fast", Kind::Speed),
            ("10m", Kind::Speed),
            ("", Kind::Angle),
            ("nan", Kind::Length),
            ("inf", Kind::Length),
        ] {
            let err = parse(text, kind).unwrap_err();
            assert!(err.to_string().contains(&format!("'{text}'")), "{err}");
        }
    }

    #[test]
    fn unit_suffixes_are_case_insensitive() {
        assert_relative_eq!(parse("120KT", Kind::Speed).unwrap(), 120.0 * KNOT);
        assert_relative_eq!(parse("10000FT", Kind::Length).unwrap(), 3048.0);
        assert_relative_eq!(parse("5DEG", Kind::Angle).unwrap(), 5.0 * DEGREE);
        assert_relative_eq!(parse("3Deg/S", Kind::AngularRate).unwrap(), 3.0 * DEGREE);
        assert_relative_eq!(parse("2KM", Kind::Length).unwrap(), 2000.0);
        assert_relative_eq!(parse("250MS", Kind::Time).unwrap(), 0.25);
        assert_relative_eq!(parse("1E3M", Kind::Length).unwrap(), 1000.0);
        assert_relative_eq!(parse("-100m", Kind::Length).unwrap(), -100.0);
    }

    #[test]
    fn values_that_are_not_finite_are_refused_as_such() {
        for text in ["nan", "inf", "-inf", "NaN", "1e999m", "infinity"] {
            let err = parse(text, Kind::Length).unwrap_err();
            assert!(err.not_finite, "{text}");
            assert!(err.to_string().contains("not a finite length"), "{err}");
        }
        let err = parse("12 parsecs", Kind::Length).unwrap_err();
        assert!(!err.not_finite);
    }

    #[test]
    fn imperial_constants_are_exact_definitions() {
        // 1 slug = 14.593902937 kg; 1 slug ft^2 = 1.3558179483 kg m^2.
        assert_relative_eq!(SLUG, 14.593_902_937_206, epsilon = 1e-9);
        assert_relative_eq!(SLUG_FT2, 1.355_817_948_331, epsilon = 1e-9);
    }
}
