//! Aircraft embedded in the library and the program, each file citing its data source
//! (the files are in `aircraft/` at the top of the repository). The F-16 is built by
//! code ([`f16()`]) from the tables in `aircraft/f16/`.

use super::daveml;
use super::f16::{self as f16_model, F16Aerodynamics, F16Engine};
use super::file::{self, FileError};
use super::{
    Aerodynamics, Aircraft, ControlSet, Environment, Geometry, MassProperties, Propulsion,
    ReferenceCondition,
};
use crate::atmosphere::Atmosphere;
use crate::units::{DEGREE, FOOT, SLUG, SLUG_FT2};

/// `(name, file text)` of each built-in aircraft.
const FILES: &[(&str, &str)] = &[
    ("navion", include_str!("../../../../aircraft/navion.toml")),
    ("b747", include_str!("../../../../aircraft/b747.toml")),
    (
        "aerosonde",
        include_str!("../../../../aircraft/aerosonde.toml"),
    ),
    (
        "f16-nesc",
        include_str!("../../../../aircraft/f16-nesc/f16-nesc.toml"),
    ),
];

/// The DAVE-ML files the built-in aircraft files name, by directory and file name.
const DAVEML_FILES: &[(&str, &str)] = &[
    (
        "f16-nesc/F16_aero.dml",
        include_str!("../../../../aircraft/f16-nesc/F16_aero.dml"),
    ),
    (
        "f16-nesc/F16_prop.dml",
        include_str!("../../../../aircraft/f16-nesc/F16_prop.dml"),
    ),
    (
        "f16-nesc/F16_inertia.dml",
        include_str!("../../../../aircraft/f16-nesc/F16_inertia.dml"),
    ),
];

/// The built-in aircraft built by code, not read from a file.
const CODED: &[&str] = &["f16"];

/// The name of the aircraft commands use when none is given.
pub const DEFAULT: &str = "navion";

/// Names of the built-in aircraft.
pub fn names() -> Vec<&'static str> {
    FILES
        .iter()
        .map(|(name, _)| *name)
        .chain(CODED.iter().copied())
        .collect()
}

/// A built-in aircraft by name, or `None` if there is none of that name. The F-16
/// comes with [`F16Options::default`].
pub fn get(name: &str) -> Option<Aircraft> {
    if name == "f16" {
        return Some(f16(&F16Options::default()));
    }
    FILES.iter().find(|(n, _)| *n == name).map(|(n, text)| {
        let parsed = if file::is_daveml_vehicle(text) {
            let resolve = |file: &str| {
                let key = format!("{n}/{file}");
                DAVEML_FILES
                    .iter()
                    .find(|(k, _)| *k == key)
                    .map(|(_, t)| (t.to_string(), format!("aircraft/{key}")))
                    .ok_or_else(|| format!("{key} is not built in"))
            };
            daveml::parse(text, &format!("aircraft/{n}/{n}.toml"), &resolve)
        } else {
            file::parse(text, &format!("aircraft/{n}.toml"))
        };
        parsed.unwrap_or_else(|e| panic!("built-in aircraft file is invalid (a build defect): {e}"))
    })
}

/// The text of a built-in aircraft's file (`None` for the F-16, which has no aircraft
/// file: its tables are in `aircraft/f16/`).
pub fn text(name: &str) -> Option<&'static str> {
    FILES.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// Why `--aircraft NAME|FILE` could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// Neither a built-in name nor an existing file.
    #[error("no built-in aircraft named '{name}' and no such file (built-in: {})", names().join(", "))]
    Unknown {
        /// The name as given.
        name: String,
    },
    /// A file that was refused.
    #[error(transparent)]
    File(#[from] FileError),
}

/// A built-in aircraft by name, or else the aircraft file at that path.
pub fn load(name_or_path: &str) -> Result<Aircraft, LoadError> {
    if let Some(aircraft) = get(name_or_path) {
        return Ok(aircraft);
    }
    let path = std::path::Path::new(name_or_path);
    if path.exists() {
        Ok(file::load(path)?)
    } else {
        Err(LoadError::Unknown {
            name: name_or_path.to_string(),
        })
    }
}

/// The choices the F-16 model leaves open.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct F16Options {
    /// CG position, fraction of the mean chord (the book's `xcg`; its data are for 0.35).
    pub xcg: f64,
    /// The atmosphere: US 1976 by default; [`Atmosphere::StevensLewis`] is the book's
    /// own, which its published results use.
    pub atmosphere: Atmosphere,
}

impl Default for F16Options {
    fn default() -> Self {
        Self {
            xcg: f16_model::XCG_REF,
            atmosphere: Atmosphere::Us1976,
        }
    }
}

/// The F-16 of Stevens & Lewis (App. A): table-driven aerodynamics, the engine with its
/// power lag (internal state `power`, percent) and the published mass, inertia,
/// geometry, control limits and gravity (32.17 ft/s^2), converted to SI. Reference
/// condition: 502 ft/s at sea level, the book's trim speed; no published trim alpha is
/// recorded for it.
pub fn f16(options: &F16Options) -> Aircraft {
    let [ixx, iyy, izz, ixz] = f16_model::INERTIA_SLUG_FT2.map(|i| i * SLUG_FT2);
    let [elevator, aileron, rudder] =
        f16_model::SURFACE_LIMITS_DEG.map(|l| [-l * DEGREE, l * DEGREE]);
    Aircraft {
        name: "f16".to_string(),
        source: "B. L. Stevens and F. L. Lewis, Aircraft Control and Simulation, 2nd ed. \
                 (Wiley, 2003), Appendix A (F-16 tables, build-up, engine, constants); \
                 check case Table 3.5-2; data in aircraft/f16/"
            .to_string(),
        description: format!(
            "F-16 fighter (Stevens & Lewis subsonic model), CG at {} cbar; reference 502 ft/s \
             at sea level",
            options.xcg
        ),
        mass: MassProperties {
            mass: f16_model::MASS_SLUG * SLUG,
            ixx,
            iyy,
            izz,
            ixz,
            rotor_momentum: [f16_model::ENGINE_MOMENTUM_SLUG_FT2_S * SLUG_FT2, 0.0, 0.0],
        },
        geometry: Geometry {
            wing_area: f16_model::WING_AREA_FT2 * FOOT * FOOT,
            span: f16_model::SPAN_FT * FOOT,
            chord: f16_model::CHORD_FT * FOOT,
        },
        aerodynamics: Aerodynamics::F16(F16Aerodynamics::new(options.xcg)),
        propulsion: Propulsion::F16Engine(F16Engine::new()),
        controls: ControlSet::standard(elevator, aileron, rudder, [0.0, 1.0]),
        environment: Environment {
            gravity: f16_model::GRAVITY_FT_S2 * FOOT,
            atmosphere: options.atmosphere,
        },
        reference: ReferenceCondition {
            altitude: 0.0,
            speed: 502.0 * FOOT,
            alpha: None,
            lift_coefficient: None,
        },
        class: Some("IV".to_string()),
        adjustment: Default::default(),
    }
}
