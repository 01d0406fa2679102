//! The Earth models beside the flat one: its constants, gravitation, and the geodetic
//! coordinates of a point fixed to it.
//!
//! Frames: Earth-centred Earth-fixed (ECEF, `x` through latitude 0 / longitude 0, `z`
//! along the spin axis to the north pole, `y` completing them, through 90 deg east) and
//! the local geodetic north-east-down frame (NED) at a point. The Earth-centred inertial
//! frame (ECI) coincides with ECEF at `t = 0` and the Earth turns about its `z` at
//! [`OMEGA_EARTH`].
//!
//! Constants: NIMA TR8350.2 (WGS-84, 3rd ed., 2000) as NASA's 6-DOF check cases use
//! them (NASA/TM-2015-218675; their data reproduce `localGravity` to 12 digits with
//! these values).

use crate::frames::{euler_to_dcm, mul, mul_transpose, Mat3, Vec3};
use crate::state::State;

use super::{Planet, World};

/// WGS-84 semi-major axis, m (TR8350.2, table 3.1).
pub const WGS84_A: f64 = 6_378_137.0;
/// WGS-84 flattening (TR8350.2, table 3.1).
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;
/// Earth's gravitational parameter `GM`, m^3/s^2 (TR8350.2, table 3.1, with the
/// atmosphere).
pub const MU_EARTH: f64 = 3.986_004_418e14;
/// Second zonal harmonic `J2` (TR8350.2: `C20 = -4.84166774985e-4`, `J2 = -sqrt(5) C20`),
/// the value of NASA's check cases.
pub const J2: f64 = 1.082_629_821_313e-3;
/// The Earth's rotation rate relative to inertial space, rad/s (TR8350.2, table 3.1).
pub const OMEGA_EARTH: f64 = 7.292_115e-5;
/// Radius of the round Earth, m: the WGS-84 sphere of equal area (the check cases' round
/// Earth, 20 902 254.53 ft).
pub const ROUND_EARTH_RADIUS: f64 = 6_371_007.180_9;

/// Fixed number of Bowring iterations in [`Ellipsoid::geodetic`]: from his starting
/// value one leaves a latitude error of up to 9e-10 rad, two leave 2e-16 rad (rounding)
/// at every latitude and height from -5 km to 1000 km.
const BOWRING_ITERATIONS: usize = 2;

/// A start the planet cannot have.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanetError {
    /// A latitude beyond +-90 deg (or not finite).
    #[error("the latitude {0} deg is outside -90 to 90 deg")]
    Latitude(f64),
    /// A longitude that is not finite.
    #[error("the longitude {0} is not a finite angle")]
    Longitude(f64),
    /// A latitude or longitude on the flat Earth, which has none.
    #[error("the flat Earth has no latitude or longitude: choose a round Earth to give them")]
    Flat,
}

/// Checks a start position on `planet`: latitude (rad) within +-90 deg, both finite, and
/// none but 0 on the flat Earth.
pub(super) fn check_position(
    planet: Planet,
    latitude: f64,
    longitude: f64,
) -> Result<(), PlanetError> {
    if latitude.is_nan() || latitude.abs() > std::f64::consts::FRAC_PI_2 {
        return Err(PlanetError::Latitude(latitude.to_degrees()));
    }
    if !longitude.is_finite() {
        return Err(PlanetError::Longitude(longitude));
    }
    if planet == Planet::Flat && (latitude != 0.0 || longitude != 0.0) {
        return Err(PlanetError::Flat);
    }
    Ok(())
}

impl Planet {
    /// The reference surface of a round Earth; none for the flat one.
    pub fn ellipsoid(&self) -> Option<Ellipsoid> {
        match self {
            Planet::Flat => None,
            Planet::Round { .. } => Some(Ellipsoid::SPHERE),
            Planet::Wgs84 => Some(Ellipsoid::WGS84),
        }
    }

    /// The rate the planet turns at relative to inertial space, about ECEF `z`, rad/s.
    pub fn rotation_rate(&self) -> f64 {
        match self {
            Planet::Round { rotating: false } | Planet::Flat => 0.0,
            Planet::Round { rotating: true } | Planet::Wgs84 => OMEGA_EARTH,
        }
    }

    /// The `J2` of its gravitation (0: inverse square).
    pub fn j2(&self) -> f64 {
        match self {
            Planet::Wgs84 => J2,
            _ => 0.0,
        }
    }

    /// Gravitation at an ECEF position (m) of a round Earth, ECEF components, m/s^2
    /// ([`gravitation`]); zero on the flat Earth, whose gravity is [`World::gravity`].
    pub fn gravitation(&self, r: &Vec3<f64>) -> Vec3<f64> {
        match self.ellipsoid() {
            None => [0.0; 3],
            Some(e) => gravitation(r, self.j2(), e.a),
        }
    }
}

/// The frame a start's body rates `p q r` are given relative to, on a round Earth.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RatesRelativeTo {
    /// Inertial space (ECI): the simulation's own rates.
    Inertial,
    /// The Earth: `omega_bi = omega_be + C_bn C_ne [0, 0, Omega]`.
    #[default]
    Earth,
    /// The local north-east-down frame, which turns relative to the Earth as the
    /// vehicle moves over it (the transport rate):
    /// `omega_bi = omega_bn + C_bn (omega_ie + omega_en)`, with, in NED components,
    /// `omega_ie = Omega [cos(lat), 0, -sin(lat)]` and
    /// `omega_en = [v_E / (N + h), -v_N / (M + h), -v_E tan(lat) / (N + h)]`; not
    /// defined at a pole, where north and east have no direction.
    Ned,
}

impl World {
    /// The body rates relative to inertial space (rad/s, body axes) of a start `x` on
    /// this world's planet at its latitude and longitude, whose `p q r` are relative to
    /// `frame` and whose `u v w` are relative to the Earth. On the flat Earth, `p q r`.
    pub fn inertial_rates(&self, x: &State<f64>, frame: RatesRelativeTo) -> Vec3<f64> {
        let omega = [x.p, x.q, x.r];
        let Some(ellipsoid) = self.planet.ellipsoid() else {
            return omega;
        };
        let c_bn = euler_to_dcm(x.phi, x.theta, x.psi);
        let (sl, cl) = self.latitude.sin_cos();
        let earth = self.planet.rotation_rate();
        let mut frame_rate = match frame {
            RatesRelativeTo::Inertial => return omega,
            _ => [earth * cl, 0.0, -earth * sl],
        };
        if frame == RatesRelativeTo::Ned {
            let [v_n, v_e, _] = mul_transpose(&c_bn, &[x.u, x.v, x.w]);
            let n = ellipsoid.prime_vertical_radius(self.latitude) + x.altitude;
            let m = ellipsoid.meridian_radius(self.latitude) + x.altitude;
            frame_rate[0] += v_e / n;
            frame_rate[1] -= v_n / m;
            frame_rate[2] -= v_e * sl / cl / n;
        }
        let in_body = mul(&c_bn, &frame_rate);
        std::array::from_fn(|i| omega[i] + in_body[i])
    }
}

/// A point's geodetic coordinates: latitude and longitude (rad, +north, +east) and the
/// height above the reference surface along its normal (m).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Geodetic {
    /// Geodetic latitude, rad.
    pub latitude: f64,
    /// Longitude, rad, +east.
    pub longitude: f64,
    /// Height above the ellipsoid (or sphere), m.
    pub height: f64,
}

/// An ellipsoid of revolution about ECEF `z`: semi-major axis `a` (m) and flattening
/// `f`; `f = 0` is a sphere of radius `a`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipsoid {
    /// Semi-major (equatorial) axis, m.
    pub a: f64,
    /// Flattening `(a - b) / a`.
    pub f: f64,
}

impl Ellipsoid {
    /// WGS-84.
    pub const WGS84: Ellipsoid = Ellipsoid {
        a: WGS84_A,
        f: WGS84_F,
    };
    /// The round Earth of [`ROUND_EARTH_RADIUS`].
    pub const SPHERE: Ellipsoid = Ellipsoid {
        a: ROUND_EARTH_RADIUS,
        f: 0.0,
    };

    /// First eccentricity squared, `e^2 = f (2 - f)`.
    pub fn e2(&self) -> f64 {
        self.f * (2.0 - self.f)
    }

    /// Radius of curvature in the prime vertical, `N = a / sqrt(1 - e^2 sin^2 lat)`, m.
    pub fn prime_vertical_radius(&self, latitude: f64) -> f64 {
        self.a / (1.0 - self.e2() * latitude.sin().powi(2)).sqrt()
    }

    /// Meridian radius of curvature, `M = a (1 - e^2) / (1 - e^2 sin^2 lat)^(3/2)`, m.
    pub fn meridian_radius(&self, latitude: f64) -> f64 {
        let e2 = self.e2();
        self.a * (1.0 - e2) / (1.0 - e2 * latitude.sin().powi(2)).powf(1.5)
    }

    /// ECEF position (m) of a geodetic point:
    /// `[(N + h) cos(lat) cos(lon), (N + h) cos(lat) sin(lon), (N (1 - e^2) + h) sin(lat)]`.
    pub fn ecef(&self, point: &Geodetic) -> Vec3<f64> {
        let n = self.prime_vertical_radius(point.latitude);
        let (sl, cl) = point.latitude.sin_cos();
        let (so, co) = point.longitude.sin_cos();
        let h = point.height;
        [
            (n + h) * cl * co,
            (n + h) * cl * so,
            (n * (1.0 - self.e2()) + h) * sl,
        ]
    }

    /// Geodetic coordinates of an ECEF position (m): Bowring's method (Survey Review 23,
    /// 1976) with [`BOWRING_ITERATIONS`] fixed iterations on the parametric latitude
    /// `beta`, `lat = atan2(z + e'^2 b sin^3 beta, p - e^2 a cos^3 beta)`, then
    /// `h = p cos(lat) + z sin(lat) - a sqrt(1 - e^2 sin^2 lat)` (exact at the poles too).
    pub fn geodetic(&self, r: &Vec3<f64>) -> Geodetic {
        self.geodetic_and_trig(r).0
    }

    /// [`Ellipsoid::geodetic`], with `[sin(lat), cos(lat), sin(lon), cos(lon)]`.
    pub(crate) fn geodetic_and_trig(&self, r: &Vec3<f64>) -> (Geodetic, [f64; 4]) {
        let (a, e2) = (self.a, self.e2());
        let b = a * (1.0 - self.f);
        let ep2 = e2 / (1.0 - e2);
        let p = r[0].hypot(r[1]);
        let z = r[2];
        let mut beta = z.atan2((1.0 - self.f) * p);
        let mut latitude = z.atan2(p);
        for _ in 0..BOWRING_ITERATIONS {
            let (sb, cb) = beta.sin_cos();
            latitude = (z + ep2 * b * sb.powi(3)).atan2(p - e2 * a * cb.powi(3));
            let (sl, cl) = latitude.sin_cos();
            beta = ((1.0 - self.f) * sl).atan2(cl);
        }
        let (sl, cl) = latitude.sin_cos();
        let (so, co) = if p > 0.0 {
            (r[1] / p, r[0] / p)
        } else {
            (0.0, 1.0)
        };
        let point = Geodetic {
            latitude,
            longitude: r[1].atan2(r[0]),
            height: p * cl + z * sl - a * (1.0 - e2 * sl * sl).sqrt(),
        };
        (point, [sl, cl, so, co])
    }
}

/// `C_ne`, the rotation from ECEF to the local north-east-down frame at a geodetic
/// latitude and longitude (rad): its rows are north, east and down in ECEF components,
/// `[-sin(lat) cos(lon), -sin(lat) sin(lon), cos(lat)]`, `[-sin(lon), cos(lon), 0]`,
/// `[-cos(lat) cos(lon), -cos(lat) sin(lon), -sin(lat)]`.
pub fn ned_from_ecef(latitude: f64, longitude: f64) -> Mat3<f64> {
    let (sl, cl) = latitude.sin_cos();
    let (so, co) = longitude.sin_cos();
    ned_from_trig([sl, cl, so, co])
}

/// [`ned_from_ecef`] of `[sin(lat), cos(lat), sin(lon), cos(lon)]`.
pub(crate) fn ned_from_trig([sl, cl, so, co]: [f64; 4]) -> Mat3<f64> {
    [
        [-sl * co, -sl * so, cl],
        [-so, co, 0.0],
        [-cl * co, -cl * so, -sl],
    ]
}

/// Gravitation of the Earth's mass (no centrifugal term) at an ECEF position (m),
/// m/s^2, ECEF components. With `k = (3/2) J2 (a / r)^2` (`J2 = 0`: inverse square):
///
/// ```text
/// g_x = -(mu x / r^3) [1 - k (5 z^2 / r^2 - 1)]
/// g_y = -(mu y / r^3) [1 - k (5 z^2 / r^2 - 1)]
/// g_z = -(mu z / r^3) [1 - k (5 z^2 / r^2 - 3)]
/// ```
pub fn gravitation(r: &Vec3<f64>, j2: f64, a: f64) -> Vec3<f64> {
    let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    let rn = r2.sqrt();
    let mu_r3 = MU_EARTH / (r2 * rn);
    if j2 == 0.0 {
        return r.map(|c| -mu_r3 * c);
    }
    let k = 1.5 * j2 * a * a / r2;
    let z2 = 5.0 * r[2] * r[2] / r2;
    let equatorial = 1.0 - k * (z2 - 1.0);
    [
        -mu_r3 * r[0] * equatorial,
        -mu_r3 * r[1] * equatorial,
        -mu_r3 * r[2] * (1.0 - k * (z2 - 3.0)),
    ]
}

/// The potential whose gradient is [`gravitation`], J/kg:
/// `U = -mu / r + mu J2 a^2 (3 z^2 / r^2 - 1) / (2 r^3)`.
pub fn gravitational_potential(r: &Vec3<f64>, j2: f64, a: f64) -> f64 {
    let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    let rn = r2.sqrt();
    -MU_EARTH / rn + MU_EARTH * j2 * a * a * (3.0 * r[2] * r[2] / r2 - 1.0) / (2.0 * r2 * rn)
}

/// The unit quaternion (scalar first) of a rotation matrix `C` (`v_to = C v_from`) in
/// the convention of [`crate::frames::Quaternion::dcm`], by Shepperd's method (the
/// largest of the four squares first, so no component is found from a small one).
pub fn quaternion_of(c: &Mat3<f64>) -> [f64; 4] {
    let trace = c[0][0] + c[1][1] + c[2][2];
    let squares = [
        1.0 + trace,
        1.0 + 2.0 * c[0][0] - trace,
        1.0 + 2.0 * c[1][1] - trace,
        1.0 + 2.0 * c[2][2] - trace,
    ];
    let i = (0..4)
        .max_by(|&x, &y| squares[x].total_cmp(&squares[y]))
        .unwrap_or(0);
    let s = 2.0 * squares[i].sqrt();
    let (d12, d20, d01) = (c[1][2] - c[2][1], c[2][0] - c[0][2], c[0][1] - c[1][0]);
    let (s12, s20, s01) = (c[1][2] + c[2][1], c[2][0] + c[0][2], c[0][1] + c[1][0]);
    let q = match i {
        0 => [s / 4.0, d12 / s, d20 / s, d01 / s],
        1 => [d12 / s, s / 4.0, s01 / s, s20 / s],
        2 => [d20 / s, s01 / s, s / 4.0, s12 / s],
        _ => [d01 / s, s20 / s, s12 / s, s / 4.0],
    };
    if q[0] < 0.0 {
        q.map(|x| -x)
    } else {
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{euler_to_dcm, Quaternion};
    use crate::units::FOOT;

    #[test]
    fn j2_gravitation_matches_the_check_cases_on_the_equator() {
        // NESC data (sims 04/05 localGravity): 32.106535951919 ft/s^2 at 30 000 ft,
        // latitude 0; the round Earth's mu / r^2 there is 32.126312070 ft/s^2.
        let h = 30_000.0 * FOOT;
        let r = Ellipsoid::WGS84.ecef(&Geodetic {
            latitude: 0.0,
            longitude: 0.0,
            height: h,
        });
        let g = gravitation(&r, J2, WGS84_A);
        let norm = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt() / FOOT;
        assert!((norm - 32.106_535_951_919).abs() < 3e-11, "{norm}");
        assert!(
            g[0] < 0.0 && g[1] == 0.0 && g[2] == 0.0,
            "points to the centre: {g:?}"
        );
        let r = [ROUND_EARTH_RADIUS + h, 0.0, 0.0];
        let g = gravitation(&r, 0.0, ROUND_EARTH_RADIUS);
        assert!((-g[0] / FOOT - 32.126_312_070).abs() < 1e-8, "{g:?}");
    }

    #[test]
    fn j2_pulls_towards_the_equatorial_plane_and_is_the_gradient_of_its_potential() {
        // At 45 deg N (x = z) the equatorial bulge pulls towards the equatorial plane:
        // g_z / g_x = (1 + k/2) / (1 - 3k/2) > 1 = z / x; and g = -grad U by central
        // differences.
        let r = [4.5e6, 0.0, 4.5e6];
        let g = gravitation(&r, J2, WGS84_A);
        let k = 1.5 * J2 * WGS84_A * WGS84_A / (2.0 * 4.5e6 * 4.5e6);
        assert!(
            (g[2] / g[0] - (1.0 + 0.5 * k) / (1.0 - 1.5 * k)).abs() < 1e-14,
            "{g:?}"
        );
        assert!(g[2] / g[0] > 1.0);
        let d = 1.0;
        for i in 0..3 {
            let (mut plus, mut minus) = (r, r);
            plus[i] += d;
            minus[i] -= d;
            let numeric = -(gravitational_potential(&plus, J2, WGS84_A)
                - gravitational_potential(&minus, J2, WGS84_A))
                / (2.0 * d);
            assert!(
                (numeric - g[i]).abs() < 1e-8,
                "{i}: {numeric} against {}",
                g[i]
            );
        }
    }

    #[test]
    fn geodetic_to_ecef_and_back_round_trips() {
        for ellipsoid in [Ellipsoid::WGS84, Ellipsoid::SPHERE] {
            for latitude in [-90.0_f64, -45.0, -1e-7, 0.0, 36.019, 45.0, 89.95, 90.0] {
                for height in [-400.0, 0.0, 9144.0, 400_000.0] {
                    for longitude in [-179.0_f64, 0.0, 75.6] {
                        let point = Geodetic {
                            latitude: latitude.to_radians(),
                            longitude: longitude.to_radians(),
                            height,
                        };
                        let back = ellipsoid.geodetic(&ellipsoid.ecef(&point));
                        assert!(
                            (back.latitude - point.latitude).abs() < 1e-14,
                            "{point:?} {back:?}"
                        );
                        assert!((back.height - height).abs() < 1e-7, "{point:?} {back:?}");
                        if latitude.abs() < 90.0 {
                            assert!((back.longitude - point.longitude).abs() < 1e-14);
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn the_wgs84_axes_are_where_the_check_cases_put_them() {
        // On the equator at height 0: r = a (20 925 646.325459 ft); at the pole r = b.
        let e = Ellipsoid::WGS84;
        let at = |lat: f64| {
            e.ecef(&Geodetic {
                latitude: lat,
                longitude: 0.0,
                height: 0.0,
            })
        };
        assert!((at(0.0)[0] / FOOT - 20_925_646.325_459).abs() < 1e-6);
        let b = WGS84_A * (1.0 - WGS84_F);
        assert!((at(90f64.to_radians())[2] - b).abs() < 1e-6);
        assert!((b / FOOT - 20_855_486.595_3).abs() < 1e-3);
    }

    #[test]
    fn the_ned_frame_points_north_east_and_down() {
        // At latitude 0, longitude 90 deg E: north is +z, east is -x, down is -y.
        let c = ned_from_ecef(0.0, 90f64.to_radians());
        let expected = [[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]];
        for i in 0..3 {
            for j in 0..3 {
                assert!((c[i][j] - expected[i][j]).abs() < 1e-15, "{c:?}");
            }
        }
    }

    #[test]
    fn a_quaternion_of_its_own_matrix_is_itself() {
        for (phi, theta, psi) in [
            (0.1, 0.2, 0.3),
            (3.0, -1.5, -2.0),
            (0.0, 1.5, 0.0),
            (-3.1, 0.0, 3.1),
        ] {
            let q = Quaternion::<f64>::from_euler(phi, theta, psi);
            let back = quaternion_of(&euler_to_dcm(phi, theta, psi));
            let sign = if q.q[0] < 0.0 { -1.0 } else { 1.0 };
            for i in 0..4 {
                assert!((back[i] - sign * q.q[i]).abs() < 1e-12, "{q:?} {back:?}");
            }
        }
    }
}
