//! Derivatives files: the dimensional derivatives of a report, without an aircraft.
//!
//! TOML in SI units, per unit mass or inertia, unprimed, stability axes; missing
//! entries are zero:
//!
//! ```toml
//! [reference]
//! u0 = 235.9        # m/s
//! theta0 = 0.0      # rad (default 0)
//! g = 9.81          # m/s^2 (default 9.80665)
//!
//! [inertia]         # kg m^2, for the primed lateral derivatives (default: Ixz = 0)
//! ixx = 2.47e7
//! izz = 6.73e7
//! ixz = -2.12e6
//!
//! [longitudinal]    # any of x_u x_w x_de x_dt z_u z_w z_wdot z_q z_de z_dt m_u m_w m_wdot m_q m_de m_dt
//! x_u = -0.0069
//!
//! [lateral]         # any of y_v y_p y_r y_da y_dr l_v l_p l_r l_da l_dr n_v n_p n_r n_da n_dr
//! y_v = -0.056
//! ```
//!
//! Refused with the file, line and key: `u0` outside 1 to 1e4 m/s (as an aircraft file's
//! reference speed), `|theta0| >=` [`MAX_THETA0`], `g` outside [`GRAVITY_RANGE`],
//! inertias that fail [`MassProperties::check_inertia`], `z_wdot >= 1`, and derivatives
//! that make an entry of a model overflow.

use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::ledger::{DimensionalDerivatives, Reference};
use super::SmallDisturbanceModels;
use crate::aircraft::file::{invalid, number, FileError, Real, ReferenceSpeed};
use crate::aircraft::MassProperties;
use crate::units::STANDARD_GRAVITY;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    reference: RawReference,
    inertia: Option<RawInertia>,
    #[serde(default)]
    longitudinal: RawLongitudinal,
    #[serde(default)]
    lateral: RawLateral,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawReference {
    u0: ReferenceSpeed,
    theta0: Option<Spanned<Real>>,
    g: Option<Spanned<Real>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInertia {
    ixx: Spanned<Real>,
    izz: Spanned<Real>,
    iyy: Option<Spanned<Real>>,
    ixz: Spanned<Real>,
}

/// Gravity a file may give, m/s^2: from 0.1 (below the Moon's 1.62 and Ceres' 0.28,
/// with margin) to 100 (four times Jupiter's 24.8). The phugoid and spiral scale with it.
pub const GRAVITY_RANGE: [f64; 2] = [0.1, 100.0];

/// The largest `|theta0|`, rad: below 90 deg, where the Euler angles are singular.
pub const MAX_THETA0: f64 = std::f64::consts::FRAC_PI_2;

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
struct RawLongitudinal {
    x_u: Real,
    x_w: Real,
    x_de: Real,
    x_dt: Real,
    z_u: Real,
    z_w: Real,
    z_wdot: Option<Spanned<Real>>,
    z_q: Real,
    z_de: Real,
    z_dt: Real,
    m_u: Real,
    m_w: Real,
    m_wdot: Real,
    m_q: Real,
    m_de: Real,
    m_dt: Real,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
struct RawLateral {
    y_v: Real,
    y_p: Real,
    y_r: Real,
    y_da: Real,
    y_dr: Real,
    l_v: Real,
    l_p: Real,
    l_r: Real,
    l_da: Real,
    l_dr: Real,
    n_v: Real,
    n_p: Real,
    n_r: Real,
    n_da: Real,
    n_dr: Real,
}

/// Reads a derivatives file.
pub fn load(path: &Path) -> Result<DimensionalDerivatives, FileError> {
    let text = crate::io::read_capped(path).map_err(|reason| FileError::Read {
        path: path.display().to_string(),
        reason,
    })?;
    parse(&text, &path.display().to_string())
}

/// Parses the text of a derivatives file; `file` names it in errors.
pub fn parse(text: &str, file: &str) -> Result<DimensionalDerivatives, FileError> {
    let raw: RawFile = toml::from_str(text)
        .map_err(|e| invalid(text, file, e.span().unwrap_or(0..0), e.message().trim()))?;
    let (ixx, iyy, izz, ixz) = match &raw.inertia {
        Some(i) => {
            let value = |x: &Spanned<Real>| x.get_ref().0;
            let (ixx, iyy, izz, ixz) = (
                value(&i.ixx),
                i.iyy.as_ref().map(value),
                value(&i.izz),
                value(&i.ixz),
            );
            if let Err((field, message)) = MassProperties::check_inertia(ixx, iyy, izz, ixz) {
                let span = match field {
                    "ixx" => i.ixx.span(),
                    "izz" => i.izz.span(),
                    "iyy" => i.iyy.as_ref().map_or(i.ixx.span(), Spanned::span),
                    _ => i.ixz.span(),
                };
                return Err(invalid(text, file, span, &message));
            }
            // Only the ratios of Ixz to Ixx and Izz enter the models: Iyy is kept for
            // the record, 1 where the file gives none.
            (ixx, iyy.unwrap_or(1.0), izz, ixz)
        }
        None => (1.0, 1.0, 1.0, 0.0),
    };
    let theta0 = match &raw.reference.theta0 {
        Some(t) if t.get_ref().0.abs() >= MAX_THETA0 => {
            return Err(invalid(text, file, t.span(), &format!(
                "theta0 = {} rad must lie within +-pi/2 (90 deg), where the Euler angles are singular: give radians",
                number(t.get_ref().0)
            )))
        }
        Some(t) => t.get_ref().0,
        None => 0.0,
    };
    let g = match &raw.reference.g {
        Some(g) if !(GRAVITY_RANGE[0]..=GRAVITY_RANGE[1]).contains(&g.get_ref().0) => {
            return Err(invalid(
                text,
                file,
                g.span(),
                &format!(
                    "g = {} m/s^2 must lie within {} to {} m/s^2",
                    g.get_ref().0,
                    GRAVITY_RANGE[0],
                    GRAVITY_RANGE[1]
                ),
            ))
        }
        Some(g) => g.get_ref().0,
        None => STANDARD_GRAVITY,
    };
    let lo = &raw.longitudinal;
    let z_wdot = match &lo.z_wdot {
        Some(z) if z.get_ref().0 >= 1.0 => {
            return Err(invalid(
                text,
                file,
                z.span(),
                &format!(
                "z_wdot = {} makes 1 - Z_w' vanish or change sign: the w equation has no solution",
                z.get_ref().0
            ),
            ))
        }
        Some(z) => z.get_ref().0,
        None => 0.0,
    };
    let la = &raw.lateral;
    let derivatives = DimensionalDerivatives {
        x_u: lo.x_u.0,
        x_w: lo.x_w.0,
        x_de: lo.x_de.0,
        x_dt: lo.x_dt.0,
        z_u: lo.z_u.0,
        z_w: lo.z_w.0,
        z_wdot,
        z_q: lo.z_q.0,
        z_de: lo.z_de.0,
        z_dt: lo.z_dt.0,
        m_u: lo.m_u.0,
        m_w: lo.m_w.0,
        m_wdot: lo.m_wdot.0,
        m_q: lo.m_q.0,
        m_de: lo.m_de.0,
        m_dt: lo.m_dt.0,
        y_v: la.y_v.0,
        y_p: la.y_p.0,
        y_r: la.y_r.0,
        y_da: la.y_da.0,
        y_dr: la.y_dr.0,
        l_v: la.l_v.0,
        l_p: la.l_p.0,
        l_r: la.l_r.0,
        l_da: la.l_da.0,
        l_dr: la.l_dr.0,
        n_v: la.n_v.0,
        n_p: la.n_p.0,
        n_r: la.n_r.0,
        n_da: la.n_da.0,
        n_dr: la.n_dr.0,
        x_q: 0.0,
        x_wdot: 0.0,
        reference: Reference {
            u0: raw.reference.u0.0,
            theta0,
            g,
            ixx,
            iyy,
            izz,
            ixz,
        },
    };
    // Finite derivatives can still overflow the models' products and quotients.
    for m in SmallDisturbanceModels::assemble(&derivatives).all() {
        if let Some(x) = m.a.iter().chain(m.b.iter()).find(|x| !x.is_finite()) {
            let section = if m.name.starts_with("longitudinal") {
                "[longitudinal]"
            } else {
                "[lateral]"
            };
            let at = text.find(section).unwrap_or(0);
            return Err(invalid(text, file, at..at, &format!(
                "the derivatives make an entry of the {} model {x}: they are far beyond any aircraft's",
                m.name
            )));
        }
    }
    Ok(derivatives)
}
