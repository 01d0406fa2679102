//! The `unit=` attributes of JSBSim files, converted once to SI where a value is read.
//!
//! A value without a `unit` attribute is in the unit JSBSim converts that element to
//! (inches for a location, `FT2` for the wing area, `LBS` for a weight ...): the
//! default each reader names. The factors are exact (the international foot and pound):
//! JSBSim's own table rounds some of them (`KG` to `LBS` as 2.20462, `M` to `FT` as
//! 3.2808399), within 1.2e-6 of these.

use crate::units::{DEGREE, FOOT, POUND_FORCE, SLUG, SLUG_FT2};

/// What a value measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Metres.
    Length,
    /// Square metres.
    Area,
    /// Kilograms.
    Mass,
    /// Kilogram square metres.
    Inertia,
    /// Radians.
    Angle,
}

/// The pound (mass), kg.
pub const POUND_MASS: f64 = 0.453_592_37;

/// The units JSBSim accepts for a quantity, with their SI factors.
fn table(quantity: Quantity) -> &'static [(&'static str, f64)] {
    // The inch, exactly.
    const INCH: f64 = 0.0254;
    match quantity {
        Quantity::Length => &[
            ("M", 1.0),
            ("FT", FOOT),
            ("IN", INCH),
            ("CM", 0.01),
            ("MM", 0.001),
            ("KM", 1000.0),
        ],
        Quantity::Area => &[
            ("M2", 1.0),
            ("FT2", FOOT * FOOT),
            ("IN2", INCH * INCH),
            ("CM2", 1e-4),
        ],
        Quantity::Mass => &[("KG", 1.0), ("LBS", POUND_MASS), ("SLUG", SLUG)],
        Quantity::Inertia => &[("KG*M2", 1.0), ("SLUG*FT2", SLUG_FT2)],
        Quantity::Angle => &[("RAD", 1.0), ("DEG", DEGREE)],
    }
}

/// The SI factor of `unit` (or of `default` when the file gives none) for `quantity`;
/// the reason in words when it is not a unit of it.
pub fn factor(unit: Option<&str>, default: &str, quantity: Quantity) -> Result<f64, String> {
    let unit = unit.unwrap_or(default).trim();
    let units = table(quantity);
    units
        .iter()
        .find(|(name, _)| *name == unit)
        .map(|(_, f)| *f)
        .ok_or_else(|| {
            let known: Vec<&str> = units.iter().map(|(n, _)| *n).collect();
            format!(
                "unit '{unit}' is not a unit of {} ({})",
                match quantity {
                    Quantity::Length => "length",
                    Quantity::Area => "area",
                    Quantity::Mass => "mass",
                    Quantity::Inertia => "moment of inertia",
                    Quantity::Angle => "angle",
                },
                known.join(", ")
            )
        })
}

/// The pound-force, N (JSBSim's forces are in `LBS`).
pub const LBF: f64 = POUND_FORCE;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_convert_to_si() {
        assert_eq!(factor(Some("IN"), "FT", Quantity::Length).unwrap(), 0.0254);
        assert_eq!(factor(None, "FT", Quantity::Length).unwrap(), 0.3048);
        assert!((factor(Some("FT2"), "M2", Quantity::Area).unwrap() - 0.092_903_04).abs() < 1e-15);
        // 1 slug ft^2 = 14.5939 kg * 0.3048^2 m^2 = 1.35582 kg m^2.
        let i = factor(Some("SLUG*FT2"), "KG*M2", Quantity::Inertia).unwrap();
        assert!((i - 1.355_817_948).abs() < 1e-8, "{i}");
        assert_eq!(
            factor(Some("LBS"), "KG", Quantity::Mass).unwrap(),
            0.453_592_37
        );
        assert!(
            (factor(Some("DEG"), "RAD", Quantity::Angle).unwrap() * 180.0 - std::f64::consts::PI)
                .abs()
                < 1e-15
        );
        let e = factor(Some("FT"), "LBS", Quantity::Mass).unwrap_err();
        assert!(e.contains("'FT' is not a unit of mass"), "{e}");
    }
}
