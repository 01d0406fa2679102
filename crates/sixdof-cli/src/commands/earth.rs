//! `sixdof simulate`'s Earth options: the Earth model, the start's latitude and
//! longitude, the frame of the start's body rates, and the time history in the column
//! names and units of NASA's 6-DOF check cases.

use std::io::Write;
use std::path::Path;

use anyhow::{bail, Result};
use clap::{Args, ValueEnum};
use sixdof::simulate::TimeHistory;
use sixdof::units::{FOOT, KNOT, POUND_FORCE, SLUG};
use sixdof::world::{Planet, RatesRelativeTo, World};
use sixdof::{Aircraft, State};

#[derive(Args, Debug, Clone)]
pub struct EarthArgs {
    /// The Earth model: flat (uniform gravity, not rotating), round (a sphere of radius
    /// 6 371 007.18 m, inverse-square gravitation, not rotating), round-rotating (the same,
    /// turning at 7.292115e-5 rad/s) or wgs84 (the rotating WGS-84 ellipsoid with J2
    /// gravitation).
    #[arg(long, value_enum, default_value_t = EarthArg::Flat)]
    pub earth: EarthArg,
    /// Geodetic latitude of the start on a round Earth, -90 to 90 deg, e.g. 36.019deg
    /// (default 0).
    #[arg(long, value_parser = latitude, allow_hyphen_values = true)]
    pub latitude: Option<f64>,
    /// Longitude of the start on a round Earth, +east, e.g. -75.674deg (default 0).
    #[arg(long, value_parser = crate::args::angle, allow_hyphen_values = true)]
    pub longitude: Option<f64>,
    /// On a round Earth, the frame the start's --p, --q, --r (and a trim's rates) are
    /// relative to: inertial space, the Earth, or the local north-east-down frame (which
    /// turns as the vehicle moves over the Earth).
    #[arg(long, value_enum, default_value_t = RatesArg::Earth)]
    pub rates_relative_to: RatesArg,
    /// Over a round Earth, trim the longitudinal axis only, as NASA's check cases do:
    /// sideslip, aileron and rudder 0, pitch attitude, elevator and throttle solving
    /// u' = w' = q' = 0, the small lateral accelerations of the Earth's turning left as
    /// they come. Without it a round-Earth trim solves all six.
    #[arg(long)]
    pub longitudinal_trim: bool,
    /// The columns of --csv: sixdof's (SI units, radians) or nesc, the names and units of
    /// NASA's 6-DOF check cases (ft, deg, slug; a round Earth only).
    #[arg(long, value_enum, default_value_t = CsvColumns::Sixdof, requires = "csv")]
    pub csv_columns: CsvColumns,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum EarthArg {
    /// Flat, not rotating, uniform gravity.
    Flat,
    /// A sphere, inverse-square gravitation, not rotating.
    Round,
    /// A sphere, inverse-square gravitation, rotating.
    RoundRotating,
    /// The WGS-84 ellipsoid, J2 gravitation, rotating.
    Wgs84,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum RatesArg {
    /// Relative to inertial space.
    Inertial,
    /// Relative to the Earth.
    Earth,
    /// Relative to the local north-east-down frame.
    Ned,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum CsvColumns {
    /// sixdof's columns, SI units.
    Sixdof,
    /// The NASA check cases' columns and units.
    Nesc,
}

/// A geodetic latitude: an angle within +-90 deg.
fn latitude(text: &str) -> Result<f64, String> {
    let value = crate::args::angle(text)?;
    if value.abs() > std::f64::consts::FRAC_PI_2 {
        return Err(format!(
            "a latitude is within -90 to 90 deg, got {:.4} deg",
            value.to_degrees()
        ));
    }
    Ok(value)
}

impl EarthArgs {
    /// The planet of --earth.
    pub fn planet(&self) -> Planet {
        match self.earth {
            EarthArg::Flat => Planet::Flat,
            EarthArg::Round => Planet::Round { rotating: false },
            EarthArg::RoundRotating => Planet::Round { rotating: true },
            EarthArg::Wgs84 => Planet::Wgs84,
        }
    }

    /// `world` over the planet of --earth at --latitude and --longitude; refused where a
    /// flat Earth is given a latitude or longitude, a round one a --north or --east, or
    /// the NESC columns asked of a flat Earth.
    pub fn world(&self, world: World, north: f64, east: f64) -> Result<World> {
        let planet = self.planet();
        if planet == Planet::Flat {
            for (given, option) in [
                (self.latitude.is_some(), "--latitude"),
                (self.longitude.is_some(), "--longitude"),
            ] {
                if given {
                    bail!("{option} places the start on a round Earth: give --earth round, round-rotating or wgs84");
                }
            }
            if self.csv_columns == CsvColumns::Nesc {
                bail!("--csv-columns nesc writes Earth-centred positions, latitude and longitude: give --earth round, round-rotating or wgs84");
            }
            return Ok(world);
        }
        if north != 0.0 || east != 0.0 {
            bail!("--north and --east are positions on the flat Earth: on a round one give --latitude and --longitude");
        }
        Ok(world.on(
            planet,
            self.latitude.unwrap_or(0.0),
            self.longitude.unwrap_or(0.0),
        )?)
    }

    /// The frame of the start's rates.
    pub fn rates_frame(&self) -> RatesRelativeTo {
        match self.rates_relative_to {
            RatesArg::Inertial => RatesRelativeTo::Inertial,
            RatesArg::Earth => RatesRelativeTo::Earth,
            RatesArg::Ned => RatesRelativeTo::Ned,
        }
    }

    /// The Earth and the start on it, in words; none on the flat Earth. A trimmed start's
    /// rates are the trim's (`trimmed`), the others' relative to --rates-relative-to.
    pub fn text(&self, trimmed: bool) -> Option<String> {
        let name = match self.planet() {
            Planet::Flat => return None,
            Planet::Round { rotating: false } => "a round, non-rotating Earth",
            Planet::Round { rotating: true } => "a round, rotating Earth",
            _ => "the rotating WGS-84 Earth with J2 gravitation",
        };
        let rates = match (trimmed, self.rates_relative_to) {
            (true, _) if self.longitudinal_trim => {
                "trimmed longitudinally, its attitude held in the local frame"
            }
            (true, _) => "trimmed, its attitude held in the local frame",
            (false, RatesArg::Inertial) => "start rates relative to inertial space",
            (false, RatesArg::Earth) => "start rates relative to the Earth",
            (false, RatesArg::Ned) => "start rates relative to the local north-east-down frame",
        };
        Some(format!(
            "over {name}, from latitude {:.6} deg, longitude {:.6} deg, {rates}",
            self.latitude.unwrap_or(0.0).to_degrees(),
            self.longitude.unwrap_or(0.0).to_degrees()
        ))
    }
}

/// The aircraft with the gravity a body at rest feels at the start of a round Earth,
/// `|g(r) - Omega x (Omega x r)|`, in place of its own: the flat-Earth checks of a start
/// (RK4's step, an unstable trim's warning) see that gravity. Unchanged on the flat Earth.
pub fn with_local_gravity(aircraft: Aircraft, world: &World, altitude: f64) -> Aircraft {
    let Some(ellipsoid) = world.planet.ellipsoid() else {
        return aircraft;
    };
    let r = ellipsoid.ecef(&sixdof::world::Geodetic {
        latitude: world.latitude,
        longitude: world.longitude,
        height: altitude,
    });
    let g = world.planet.gravitation(&r);
    let w2 = world.planet.rotation_rate().powi(2);
    let apparent = [g[0] + w2 * r[0], g[1] + w2 * r[1], g[2]];
    let mut aircraft = aircraft;
    aircraft.environment.gravity = apparent.iter().map(|c| c * c).sum::<f64>().sqrt();
    aircraft
}

/// The start with its rates made relative to inertial space, as the simulation takes
/// them; refused at a pole for rates relative to the north-east-down frame, whose east
/// and north have no direction there.
pub fn inertial_start(world: &World, x: &State<f64>, frame: RatesRelativeTo) -> Result<State<f64>> {
    let at_pole = world.latitude.cos() < 1e-12 && world.planet != Planet::Flat;
    if frame == RatesRelativeTo::Ned && at_pole {
        bail!("--rates-relative-to ned: the north-east-down frame is not defined at a pole; give the rates relative to the Earth or to inertial space there");
    }
    let [p, q, r] = world.inertial_rates(x, frame);
    Ok(State { p, q, r, ..*x })
}

/// The NASA check cases' columns (NASA/TM-2015-218675, the data's `<quantity>_<unit>`
/// names), those sixdof has: ECEF position, Earth-relative NED velocity, geodetic height,
/// longitude and latitude, gravitation, Euler angles relative to NED, inertial body
/// rates, height rate, atmosphere, Mach, dynamic pressure and true airspeed.
pub const NESC_COLUMNS: [&str; 25] = [
    "time",
    "gePosition_ft_X",
    "gePosition_ft_Y",
    "gePosition_ft_Z",
    "feVelocity_ft_s_X",
    "feVelocity_ft_s_Y",
    "feVelocity_ft_s_Z",
    "altitudeMsl_ft",
    "longitude_deg",
    "latitude_deg",
    "localGravity_ft_s2",
    "eulerAngle_deg_Yaw",
    "eulerAngle_deg_Pitch",
    "eulerAngle_deg_Roll",
    "bodyAngularRateWrtEi_deg_s_Roll",
    "bodyAngularRateWrtEi_deg_s_Pitch",
    "bodyAngularRateWrtEi_deg_s_Yaw",
    "altitudeRateWrtMsl_ft_min",
    "speedOfSound_ft_s",
    "airDensity_slug_ft3",
    "ambientPressure_lbf_ft2",
    "ambientTemperature_dgR",
    "mach",
    "dynamicPressure_lbf_ft2",
    "trueAirspeed_nmi_h",
];

/// Writes the time history of a round-Earth run in [`NESC_COLUMNS`].
pub fn write_nesc_csv(world: &World, history: &TimeHistory, path: &Path) -> Result<()> {
    let mut out = crate::output::create(path)?;
    writeln!(out, "{}", NESC_COLUMNS.join(","))?;
    let psf = POUND_FORCE / (FOOT * FOOT);
    let slug_ft3 = SLUG / FOOT.powi(3);
    for (s, e) in history.samples.iter().zip(&history.earth) {
        let x = &s.state;
        let air = world.atmosphere.at(x.altitude);
        let row = [
            s.time,
            e.position[0] / FOOT,
            e.position[1] / FOOT,
            e.position[2] / FOOT,
            e.velocity_ned[0] / FOOT,
            e.velocity_ned[1] / FOOT,
            e.velocity_ned[2] / FOOT,
            e.geodetic.height / FOOT,
            e.geodetic.longitude.to_degrees(),
            e.geodetic.latitude.to_degrees(),
            e.gravitation / FOOT,
            x.psi.to_degrees(),
            x.theta.to_degrees(),
            x.phi.to_degrees(),
            x.p.to_degrees(),
            x.q.to_degrees(),
            x.r.to_degrees(),
            -e.velocity_ned[2] / FOOT * 60.0,
            air.speed_of_sound / FOOT,
            air.density / slug_ft3,
            air.pressure / psf,
            air.temperature * 1.8,
            s.outputs.mach,
            s.outputs.dynamic_pressure / psf,
            s.outputs.airspeed / KNOT,
        ];
        let text: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        writeln!(out, "{}", text.join(","))?;
    }
    out.flush()?;
    Ok(())
}
