//! The JSBSim properties an aircraft's aerodynamics read, as expressions of sixdof's
//! flight state, controls and geometry (the graph inputs of
//! [`crate::aircraft::graph`], SI), each in the property's own unit:
//!
//! ```text
//! aero/qbar-psf              qbar / (1 lbf/ft^2)          aero/qbar-area    qbar-psf Sw-sqft
//! aero/alpha-rad, -deg       alpha                        aero/beta-rad, -deg   beta
//! aero/mag-beta-rad, -deg    |beta|                       aero/alpha-wing-rad   alpha + incidence
//! aero/bi2vel, aero/ci2vel   b / 2V, c / 2V (s; 0 at V = 0)
//! aero/alphadot-rad_sec, -deg_sec   alpha_dot
//! velocities/p-aero-rad_sec, q-, r-  and  velocities/p-rad_sec ...   p, q, r (no wind)
//! velocities/mach            mach                         velocities/vt-fps   V
//! velocities/vg-fps          the speed over the ground, |(v_N, v_E)| (no wind)
//! velocities/u-aero-fps, v-, w-   V (cos a cos b, sin b, sin a cos b)  (and u-fps ...)
//! atmosphere/rho-slugs_ft3   density                      atmosphere/a-fps   speed of sound
//! atmosphere/P-psf           p = density a^2 / 1.4        atmosphere/T-R     T = a^2 / (1.4 R)
//! propulsion/pt-lbs_sqft     pitot total pressure: p (1 + 0.2 M^2)^3.5, from Mach 1
//!                            p 166.92 M^7 / (7 M^2 - 1)^2.5 (Rayleigh, as JSBSim)
//! velocities/vc-fps, -kts    calibrated airspeed, from the impact pressure pt - p
//!                            ([`calibrated_mach`] times the sea-level speed of sound)
//! atmosphere/sigma           density / JSBSim's sea-level density
//! atmosphere/density-altitude   the standard altitude of the density, ft ([`density_altitude_ft`])
//! metrics/Sw-sqft, bw-ft, cbarw-ft, Sh-sqft, lh-ft, Sv-sqft, lv-ft   the geometry
//! position/h-sl-ft, -meters  altitude                     position/h-agl-ft   h
//! position/lat-geod-rad, -deg, position/long-gc-rad, -deg   latitude (geodetic), longitude
//!                            (0 over the flat Earth)
//! velocities/h-dot-fps       V (cos a cos b sin theta - sin b sin phi cos theta
//!                            - sin a cos b cos phi cos theta): the climb rate through the air
//! aero/Re                    V c rho / mu, mu = 2.269690e-8 T^1.5 / (T + 198.72) (Sutherland, R)
//! attitude/phi-rad, theta-, psi- (roll-, pitch-, heading-true-; -deg)   Euler angles
//! aero/h_b-cg-ft             h / b, h = altitude - ground_elevation (the CG's height)
//! aero/h_b-mac-ft            (h - z_rp) / b, z_rp the reference point's depth below
//!                            the CG: -sin(theta) x + sin(phi) cos(theta) y + cos(phi) cos(theta) z
//! inertia/weight-lbs         m / (1 lb), the aircraft's mass in pounds (below)
//! inertia/empty-weight-lbs   the empty mass in pounds     inertia/mass-slugs   m / (1 slug)
//! inertia/cg-x-in, -y-, -z-  the CG in the structural frame (x aft, y right, z up), inches
//! ```
//!
//! `inertia/weight-lbs` is what `FGMassBalance` calls the weight: the sum of the empty,
//! point-mass and fuel weights as the file gives them in pounds, so the mass times
//! standard gravity (its `Mass = Weight / 32.174049`), not the mass times the gravity
//! at the flight's position (`accelerations/gravity-ft_sec2`, 32.168 ft/s^2 at 10,000 ft
//! over the equator, 0.02 % less). The mass is the file's, fixed for the flight (the
//! fuel is not burnt), so these are constants of the aircraft.
//!
//! The surfaces are controls: `fcs/elevator-pos-rad` (`-deg`, `fcs/mag-elevator-pos-rad`)
//! the elevator, `fcs/left-aileron-pos-rad` (...) minus the aileron (JSBSim's left
//! aileron trailing edge down rolls right, sixdof's aileron is the right one's),
//! `fcs/rudder-pos-rad` (...) the rudder; `fcs/flap-pos-deg` / `-rad` the control
//! `flap` (rad), `fcs/speedbrake-pos-rad` / `-deg` `speedbrake`, `fcs/spoiler-pos-rad`
//! / `-deg` `spoiler`; the normalized positions `fcs/flap-pos-norm`,
//! `fcs/speedbrake-pos-norm`, `fcs/spoiler-pos-norm`, `fcs/elevator-pos-norm` ...
//! the controls `flap_norm`, `speedbrake_norm` ... (a fraction), and
//! `gear/gear-pos-norm` the control `gear` (0 up, 1 down). `ground_elevation` (m) is
//! a parameter, 0 by default: the flight's altitude is its height above the ground.

use crate::aircraft::ControlUnit;
use crate::graph::{Expr, Unary};
use crate::units::{DEGREE, FOOT, SLUG};

use super::units::{LBF, POUND_MASS};

/// JSBSim's sea-level density, 0.00237689 slug/ft^3, in kg/m^3.
const RHO_SL: f64 = 0.002_376_89 * SLUG / (FOOT * FOOT * FOOT);

/// A knot, m/s.
const KNOT: f64 = 1852.0 / 3600.0;

/// The inch, m.
const INCH: f64 = 0.0254;

/// 1 lbf/ft^2, Pa.
pub const PSF: f64 = LBF / (FOOT * FOOT);

/// Air's specific gas constant in sixdof's atmospheres (US 1976: R* / M0), J/(kg K).
const R_AIR: f64 = 8_314.32 / 28.9644;

/// The parameter giving the ground's altitude, m.
pub const GROUND_ELEVATION: &str = "ground_elevation";

/// A surface position the aerodynamics read: the control it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// The control's name (`elevator`, `flap`, `gear` ...).
    pub control: &'static str,
    /// Its unit.
    pub unit: ControlUnit,
}

/// What a property is.
#[derive(Debug, Clone, PartialEq)]
pub enum Property {
    /// An expression of the graph inputs it names, in the property's unit.
    Flight(Expr, Vec<&'static str>),
    /// A surface position: `expr` of the control's graph input.
    Surface(Surface, Expr),
    /// Sixdof has no such quantity: the reason.
    Refused(&'static str),
}

/// The geometry the properties read, SI.
#[derive(Debug, Clone, Copy)]
pub struct Reference {
    /// m^2.
    pub wing_area: f64,
    /// m.
    pub span: f64,
    /// m.
    pub chord: f64,
    /// rad.
    pub incidence: f64,
    /// htailarea, htailarm, vtailarea, vtailarm (m^2, m), where given.
    pub tail: [Option<f64>; 4],
    /// The aerodynamic reference point from the CG, body axes, m.
    pub rp_body: [f64; 3],
    /// The aircraft's mass (empty, point masses and fuel), kg.
    pub mass: f64,
    /// `emptywt`, kg.
    pub empty_mass: f64,
    /// The CG in JSBSim's structural frame (x aft, y right, z up), m.
    pub cg: [f64; 3],
    /// The inertia matrix about the CG, body axes, kg m^2 (`J13 = -Ixz`).
    pub inertia: [[f64; 3]; 3],
    /// The pilot's eye (`EYEPOINT`, JSBSim's structural origin where not given) from
    /// the CG, body axes, m.
    pub eyepoint: [f64; 3],
}

fn v(name: &'static str) -> Expr {
    Expr::var(name)
}

fn c(x: f64) -> Expr {
    Expr::Const(x)
}

/// `a / (2 V)`, 0 at rest.
fn over_two_v(a: f64) -> Expr {
    Expr::piecewise(
        vec![(
            v("airspeed").binary(crate::graph::Binary::Gt, c(0.0)),
            c(a) / (c(2.0) * v("airspeed")),
        )],
        c(0.0),
    )
}

fn surface(control: &'static str, unit: ControlUnit, expr: Expr) -> Property {
    Property::Surface(Surface { control, unit }, expr)
}

/// The property `name`, or `None` when it is none of these (module docs).
pub fn standard(name: &str, r: &Reference) -> Option<Property> {
    use ControlUnit::{Angle, Fraction};
    let flight = |e: Expr, inputs: &[&'static str]| Some(Property::Flight(e, inputs.to_vec()));
    let (sa, ca) = (v("alpha").unary(Unary::Sin), v("alpha").unary(Unary::Cos));
    let (sb, cb) = (v("beta").unary(Unary::Sin), v("beta").unary(Unary::Cos));
    let fps = |e: Expr| e * c(1.0 / FOOT);
    let h = || v("altitude") - v(GROUND_ELEVATION);
    // p = rho R T with T = a^2 / (1.4 R), Pa.
    let pressure = || v("density") * v("speed_of_sound") * v("speed_of_sound") * c(1.0 / 1.4);
    let s_ft2 = r.wing_area / (FOOT * FOOT);
    let tail = |k: usize, f: f64| r.tail[k].map(|x| Property::Flight(c(x / f), vec![]));
    let surfaces: [(&str, &'static str, ControlUnit); 8] = [
        ("elevator", "elevator", Angle),
        ("left-aileron", "aileron", Angle),
        ("rudder", "rudder", Angle),
        ("flap", "flap", Angle),
        ("speedbrake", "speedbrake", Angle),
        ("spoiler", "spoiler", Angle),
        ("right-aileron", "", Angle),
        ("aileron", "", Angle),
    ];
    if let Some(rest) = name.strip_prefix("fcs/") {
        for (base, control, _) in surfaces {
            if control.is_empty() {
                continue;
            }
            // JSBSim's left aileron is minus sixdof's aileron (module docs).
            let sign = if control == "aileron" { -1.0 } else { 1.0 };
            let angle = || v(control) * c(sign);
            let norm: &'static str = match control {
                "elevator" => "elevator_norm",
                "aileron" => "aileron_norm",
                "rudder" => "rudder_norm",
                "flap" => "flap_norm",
                "speedbrake" => "speedbrake_norm",
                _ => "spoiler_norm",
            };
            if rest == format!("{base}-pos-rad") {
                return Some(surface(control, Angle, angle()));
            }
            if rest == format!("{base}-pos-deg") {
                return Some(surface(control, Angle, angle() * c(1.0 / DEGREE)));
            }
            if rest == format!("mag-{base}-pos-rad") {
                return Some(surface(control, Angle, angle().abs()));
            }
            if rest == format!("{base}-pos-norm") {
                return Some(surface(norm, Fraction, v(norm) * c(sign)));
            }
        }
        return None;
    }
    match name {
        "gear/gear-pos-norm" => Some(surface("gear", Fraction, v("gear"))),
        "aero/qbar-psf" => flight(v("qbar") * c(1.0 / PSF), &["qbar"]),
        "aero/qbar-area" => flight(v("qbar") * c(s_ft2 / PSF), &["qbar"]),
        "aero/alpha-rad" => flight(v("alpha"), &["alpha"]),
        "aero/alpha-deg" => flight(v("alpha") * c(1.0 / DEGREE), &["alpha"]),
        "aero/alpha-wing-rad" => flight(v("alpha") + c(r.incidence), &["alpha"]),
        "aero/beta-rad" => flight(v("beta"), &["beta"]),
        "aero/beta-deg" => flight(v("beta") * c(1.0 / DEGREE), &["beta"]),
        "aero/mag-beta-rad" => flight(v("beta").abs(), &["beta"]),
        "aero/mag-beta-deg" => flight(v("beta").abs() * c(1.0 / DEGREE), &["beta"]),
        "aero/bi2vel" => flight(over_two_v(r.span), &["airspeed"]),
        "aero/ci2vel" => flight(over_two_v(r.chord), &["airspeed"]),
        "aero/alphadot-rad_sec" => flight(v("alpha_dot"), &["alpha_dot"]),
        "aero/alphadot-deg_sec" => flight(v("alpha_dot") * c(1.0 / DEGREE), &["alpha_dot"]),
        "aero/betadot-rad_sec" | "aero/betadot-deg_sec" => Some(Property::Refused(
            "the rate of change of sideslip is not a quantity of sixdof's force models",
        )),
        "velocities/p-aero-rad_sec" | "velocities/p-rad_sec" => flight(v("p"), &["p"]),
        "velocities/q-aero-rad_sec" | "velocities/q-rad_sec" => flight(v("q"), &["q"]),
        "velocities/r-aero-rad_sec" | "velocities/r-rad_sec" => flight(v("r"), &["r"]),
        "velocities/mach" => flight(v("mach"), &["mach"]),
        "velocities/vt-fps" => flight(fps(v("airspeed")), &["airspeed"]),
        // Equivalent airspeed, V sqrt(rho / rho_SL), JSBSim's sea-level density.
        "velocities/ve-fps" | "velocities/ve-kts" => {
            let unit = if name.ends_with("kts") { KNOT } else { FOOT };
            flight(
                v("airspeed") * (v("density") * c(1.0 / RHO_SL)).unary(Unary::Sqrt) * c(1.0 / unit),
                &["airspeed", "density"],
            )
        }
        // The aircraft flies clear of the ground: no wheel bears weight or turns.
        _ if name == "gear/wow"
            || (name.starts_with("gear/unit[")
                && (name.ends_with("]/WOW") || name.ends_with("]/wheel-speed-fps"))) =>
        {
            flight(c(0.0), &[])
        }
        // The speed over the ground, sqrt(v_N^2 + v_E^2), of the body velocity turned
        // by theta and phi (psi turns it about the vertical only): no wind.
        "velocities/vg-fps" => {
            let (u, vv, w) = (ca * cb.clone(), sb, sa * cb);
            let (sp, cp) = (v("phi").unary(Unary::Sin), v("phi").unary(Unary::Cos));
            let (st, ct) = (v("theta").unary(Unary::Sin), v("theta").unary(Unary::Cos));
            let level = u * ct + (vv.clone() * sp.clone() + w.clone() * cp.clone()) * st;
            let side = vv * cp - w * sp;
            flight(
                fps(v("airspeed")
                    * (level.clone() * level + side.clone() * side).unary(Unary::Sqrt)),
                &["airspeed", "alpha", "beta", "phi", "theta"],
            )
        }
        "velocities/u-aero-fps" | "velocities/u-fps" => {
            flight(fps(v("airspeed") * ca * cb), &["airspeed", "alpha", "beta"])
        }
        "velocities/v-aero-fps" | "velocities/v-fps" => {
            flight(fps(v("airspeed") * sb), &["airspeed", "beta"])
        }
        "velocities/w-aero-fps" | "velocities/w-fps" => {
            flight(fps(v("airspeed") * sa * cb), &["airspeed", "alpha", "beta"])
        }
        "atmosphere/rho-slugs_ft3" => {
            flight(v("density") * c(FOOT * FOOT * FOOT / SLUG), &["density"])
        }
        "atmosphere/a-fps" => flight(fps(v("speed_of_sound")), &["speed_of_sound"]),
        "atmosphere/P-psf" => flight(pressure() * c(1.0 / PSF), &["density", "speed_of_sound"]),
        "atmosphere/T-R" => flight(
            v("speed_of_sound") * v("speed_of_sound") * c(1.8 / (1.4 * R_AIR)),
            &["speed_of_sound"],
        ),
        "propulsion/pt-lbs_sqft" => flight(
            pitot_total(pressure(), v("mach")) * c(1.0 / PSF),
            &["density", "speed_of_sound", "mach"],
        ),
        "velocities/vc-fps" | "velocities/vc-kts" => {
            let unit = if name.ends_with("kts") { KNOT } else { FOOT };
            let qc = pitot_total(pressure(), v("mach")) - pressure();
            flight(
                calibrated_mach(qc) * c(sea_level_sound_speed() * FOOT / unit),
                &["density", "speed_of_sound", "mach"],
            )
        }
        "atmosphere/sigma" => flight(
            v("density") * c(FOOT * FOOT * FOOT / SLUG / sea_level_density()),
            &["density"],
        ),
        "atmosphere/density-altitude" => flight(
            density_altitude_ft(v("density") * c(FOOT * FOOT * FOOT / SLUG)),
            &["density"],
        ),
        "inertia/weight-lbs" => flight(c(r.mass / POUND_MASS), &[]),
        "inertia/empty-weight-lbs" => flight(c(r.empty_mass / POUND_MASS), &[]),
        "inertia/mass-slugs" => flight(c(r.mass / SLUG), &[]),
        "inertia/cg-x-in" => flight(c(r.cg[0] / INCH), &[]),
        "inertia/cg-y-in" => flight(c(r.cg[1] / INCH), &[]),
        "inertia/cg-z-in" => flight(c(r.cg[2] / INCH), &[]),
        "metrics/Sw-sqft" => flight(c(s_ft2), &[]),
        "metrics/bw-ft" => flight(c(r.span / FOOT), &[]),
        "metrics/cbarw-ft" => flight(c(r.chord / FOOT), &[]),
        "metrics/iw-rad" => flight(c(r.incidence), &[]),
        "metrics/Sh-sqft" => tail(0, FOOT * FOOT),
        "metrics/lh-ft" => tail(1, FOOT),
        "metrics/Sv-sqft" => tail(2, FOOT * FOOT),
        "metrics/lv-ft" => tail(3, FOOT),
        "position/h-sl-ft" => flight(v("altitude") * c(1.0 / FOOT), &["altitude"]),
        "position/h-sl-meters" => flight(v("altitude"), &["altitude"]),
        "position/h-agl-ft" => flight(h() * c(1.0 / FOOT), &["altitude", GROUND_ELEVATION]),
        "position/lat-geod-rad" => flight(v("latitude"), &["latitude"]),
        "position/lat-geod-deg" => flight(v("latitude") * c(1.0 / DEGREE), &["latitude"]),
        "position/long-gc-rad" => flight(v("longitude"), &["longitude"]),
        "position/long-gc-deg" => flight(v("longitude") * c(1.0 / DEGREE), &["longitude"]),
        "attitude/phi-rad" | "attitude/roll-rad" => flight(v("phi"), &["phi"]),
        "attitude/theta-rad" | "attitude/pitch-rad" => flight(v("theta"), &["theta"]),
        "attitude/psi-rad" | "attitude/heading-true-rad" => flight(v("psi"), &["psi"]),
        "attitude/phi-deg" => flight(v("phi") * c(1.0 / DEGREE), &["phi"]),
        "attitude/theta-deg" => flight(v("theta") * c(1.0 / DEGREE), &["theta"]),
        "attitude/psi-deg" => flight(v("psi") * c(1.0 / DEGREE), &["psi"]),
        "aero/h_b-cg-ft" => flight(h() * c(1.0 / r.span), &["altitude", GROUND_ELEVATION]),
        "aero/h_b-mac-ft" => {
            let [x, y, z] = r.rp_body;
            let (sp, cp) = (v("phi").unary(Unary::Sin), v("phi").unary(Unary::Cos));
            let (st, ct) = (v("theta").unary(Unary::Sin), v("theta").unary(Unary::Cos));
            let depth = -(st * c(x)) + sp * ct.clone() * c(y) + cp * ct * c(z);
            flight(
                (h() - depth) * c(1.0 / r.span),
                &["altitude", GROUND_ELEVATION, "phi", "theta"],
            )
        }
        // The climb rate through the air: JSBSim's (the Earth-relative NED velocity's
        // upward part) wherever the air does not move vertically.
        "velocities/h-dot-fps" => {
            let (sp, cp) = (v("phi").unary(Unary::Sin), v("phi").unary(Unary::Cos));
            let (st, ct) = (v("theta").unary(Unary::Sin), v("theta").unary(Unary::Cos));
            let up = ca.clone() * cb.clone() * st - sb * sp * ct.clone() - sa * cb * cp * ct;
            flight(
                fps(v("airspeed") * up),
                &["airspeed", "alpha", "beta", "phi", "theta"],
            )
        }
        // The Reynolds number on the chord, V c rho / mu, with Sutherland's viscosity as
        // JSBSim takes it: mu = 2.269690e-8 T^1.5 / (T + 198.72), slug/(ft s), T in R.
        "aero/Re" => {
            let t = v("speed_of_sound") * v("speed_of_sound") * c(1.8 / (1.4 * R_AIR));
            let mu = c(2.269_690e-8) * t.clone().pow(c(1.5)) / (t + c(198.72));
            let rho = v("density") * c(FOOT * FOOT * FOOT / SLUG);
            flight(
                fps(v("airspeed")) * c(r.chord / FOOT) * rho / mu,
                &["airspeed", "density", "speed_of_sound"],
            )
        }
        _ => None,
    }
}

/// JSBSim's `accelerations/...` the flight control system reads: the specific force
/// (the forces but gravity, per unit mass) at the CG and at the pilot's eye, as
/// `FGAuxiliary` takes them, from the graph's loads `X Y Z` (N) and `L M N` (N m)
/// and the body rates `p q r`:
///
/// ```text
/// accelerations/Nz                 -Z / (m g0)
/// accelerations/a-pilot-x-ft_sec2  a = F / m + w' x r + w x (w x r), r the eye from the CG,
///   (-y-, -z-)                     w' = J^-1 (M - w x J w)
/// accelerations/n-pilot-x-norm     a / g0   (-y-, -z-)
/// ```
///
/// `g0` is standard gravity (JSBSim's `StandardGravity`, 32.174 ft/s^2). JSBSim's `w`
/// is the body's rate against the stars; sixdof's `p q r` (the graph's) are taken for
/// it, which leaves out the Earth's 7.3e-5 rad/s. `None` for any other name.
pub fn acceleration(name: &str, r: &Reference) -> Option<Expr> {
    let rest = name.strip_prefix("accelerations/")?;
    let (axis, unit) = if rest == "Nz" {
        return Some(-(v("Z") * c(1.0 / (r.mass * crate::units::STANDARD_GRAVITY))));
    } else if let Some(a) = rest
        .strip_prefix("a-pilot-")
        .and_then(|a| a.strip_suffix("-ft_sec2"))
    {
        (a, FOOT)
    } else {
        let a = rest.strip_prefix("n-pilot-")?.strip_suffix("-norm")?;
        (a, crate::units::STANDARD_GRAVITY)
    };
    let k = ["x", "y", "z"].iter().position(|x| *x == axis)?;
    let w = [v("p"), v("q"), v("r")];
    let cross = |a: &[Expr; 3], b: &[Expr; 3]| -> [Expr; 3] {
        std::array::from_fn(|i| {
            let (j, l) = ((i + 1) % 3, (i + 2) % 3);
            a[j].clone() * b[l].clone() - a[l].clone() * b[j].clone()
        })
    };
    let times = |m: &[[f64; 3]; 3], x: &[Expr; 3]| -> [Expr; 3] {
        std::array::from_fn(|i| Expr::Sum((0..3).map(|j| c(m[i][j]) * x[j].clone()).collect()))
    };
    let jw = times(&r.inertia, &w);
    let gyro = cross(&w, &jw);
    let moment: [Expr; 3] = std::array::from_fn(|i| v(["L", "M", "N"][i]) - gyro[i].clone());
    let w_dot = times(&inverse(&r.inertia)?, &moment);
    let eye = r.eyepoint.map(c);
    let turn = cross(&w_dot, &eye);
    let centripetal = cross(&w, &cross(&w, &eye));
    let force = v(["X", "Y", "Z"][k]) * c(1.0 / r.mass);
    Some((force + turn[k].clone() + centripetal[k].clone()) * c(1.0 / unit))
}

/// The inverse of a 3x3 matrix, `None` where it is singular.
fn inverse(m: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let cof = |i: usize, j: usize| {
        let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
        let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
        m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]
    };
    let det: f64 = (0..3).map(|j| m[0][j] * cof(0, j)).sum();
    (det.abs() > 0.0 && det.is_finite())
        .then(|| std::array::from_fn(|i| std::array::from_fn(|j| cof(j, i) / det)))
}

/// The pitot tube's total pressure at static pressure `p` and Mach `mach` (`p`'s unit):
/// `p (1 + 0.2 M^2)^3.5` below Mach 1, Rayleigh's `p 166.92 M^7 / (7 M^2 - 1)^2.5`
/// behind the normal shock above (JSBSim's `PitotTotalPressure`).
fn pitot_total(p: Expr, mach: Expr) -> Expr {
    let m2 = mach.clone() * mach.clone();
    let sub = (c(1.0) + c(0.2) * m2.clone()).pow(c(3.5));
    // ((gamma + 1) / 2)^(gamma / (gamma - 1)) ((gamma + 1) / (gamma - 1))^(1 / (gamma - 1)).
    let rayleigh = 1.2_f64.powf(3.5) * 6.0_f64.powf(2.5);
    let sup = c(rayleigh) * mach.clone().pow(c(7.0)) / (c(7.0) * m2 - c(1.0)).pow(c(2.5));
    p * Expr::piecewise(vec![(mach.lt(c(1.0)), sub)], sup)
}

/// JSBSim's standard sea-level speed of sound, `sqrt(1.4 R T_SL)`, ft/s.
fn sea_level_sound_speed() -> f64 {
    (1.4 * GAS_CONSTANT * LAYERS[0].1).sqrt()
}

/// The Mach number at sea level of an impact pressure `qc` (Pa), as JSBSim's
/// `MachFromImpactPressure(qc, p_SL)` (AFFTC-TIH-99-01, 4.12 and 4.17): with `A = qc /
/// p_SL + 1`, `M = sqrt(5 (A^(1/3.5) - 1))`; where that exceeds 1, ten steps of
/// `M = 0.88128485 sqrt(A (1 - 1 / (7 M^2))^2.5)` from it. The calibrated airspeed is
/// this times the sea-level speed of sound.
fn calibrated_mach(qc: Expr) -> Expr {
    let a = qc * c(1.0 / (SEA_LEVEL_PRESSURE * PSF)) + c(1.0);
    let sub = (c(5.0) * (a.clone().pow(c(1.0 / 3.5)) - c(1.0))).unary(Unary::Sqrt);
    // ((gamma + 1) / 2)^(-gamma / (2 (gamma - 1))) ((gamma + 1) / (2 gamma))^(-1 / (2 (gamma - 1))).
    let coeff = 1.2_f64.powf(-1.75) * (1.2_f64 / 1.4).powf(-1.25);
    let mut m = sub.clone();
    for _ in 0..10 {
        let inner = c(1.0) - c(1.0) / (c(7.0) * m.clone() * m);
        m = c(coeff) * (a.clone() * inner.pow(c(2.5))).unary(Unary::Sqrt);
    }
    Expr::piecewise(
        vec![(sub.clone().binary(crate::graph::Binary::Gt, c(1.0)), m)],
        sub,
    )
}

/// JSBSim's standard atmosphere (`FGStandardAtmosphere`): geopotential altitude (ft)
/// and temperature (R) at the base of each layer, to 86 km.
const LAYERS: [(f64, f64); 8] = [
    (0.0, 518.67),
    (36_089.238_8, 389.97),
    (65_616.797_9, 389.97),
    (104_986.876_6, 411.57),
    (154_199.475_1, 487.17),
    (167_322.834_6, 487.17),
    (232_939.632_5, 386.37),
    (278_385.826_8, 336.502_8),
];
/// Its sea-level pressure, psf.
const SEA_LEVEL_PRESSURE: f64 = 2116.228;
/// Its gas constant of air, ft lbf / (slug R): `R* / M_air` = 8.31432 J/(mol K) /
/// 28.9645 g/mol.
const GAS_CONSTANT: f64 = 8.31432 / 28.9645e-3 / (FOOT * FOOT) / 1.8;
/// Its standard gravity, ft/s^2.
const G0: f64 = 9.80665 / FOOT;
/// The radius of its geopotential altitude, ft.
const EARTH_RADIUS: f64 = 6_356_766.0 / FOOT;

/// The lapse rate of layer `b`, R/ft.
fn lapse(b: usize) -> f64 {
    (LAYERS[b + 1].1 - LAYERS[b].1) / (LAYERS[b + 1].0 - LAYERS[b].0)
}

/// The density at the base of each layer, slug/ft^3, from the pressures the
/// hydrostatic equation gives from sea level up.
fn base_densities() -> [f64; 8] {
    let mut p = SEA_LEVEL_PRESSURE;
    let mut out = [0.0; 8];
    for b in 0..8 {
        let (h, t) = LAYERS[b];
        if b > 0 {
            let (h0, t0) = LAYERS[b - 1];
            let l = lapse(b - 1);
            p *= if l == 0.0 {
                (-G0 * (h - h0) / (GAS_CONSTANT * t0)).exp()
            } else {
                (t / t0).powf(-G0 / (GAS_CONSTANT * l))
            };
        }
        out[b] = p / (GAS_CONSTANT * t);
    }
    out
}

/// JSBSim's sea-level density, slug/ft^3 (`atmosphere/rho-sl-slugs_ft3`).
fn sea_level_density() -> f64 {
    SEA_LEVEL_PRESSURE / (GAS_CONSTANT * LAYERS[0].1)
}

/// JSBSim's density altitude (`FGStandardAtmosphere::CalculateDensityAltitude`), ft, of
/// a density `rho` (slug/ft^3): in the layer of the standard atmosphere whose base
/// density is the first at or below `rho`, `H = H_b + (T_b / L) ((rho / rho_b)^(-1 /
/// (1 + g0 / (R L))) - 1)` (`H = H_b - R T_b / g0 ln(rho / rho_b)` where `L = 0`), as a
/// geometric altitude `H r / (r - H)`.
pub fn density_altitude_ft(rho: Expr) -> Expr {
    let d = base_densities();
    // The layer's constants are chosen first: an evaluation takes one power and one
    // logarithm, not one per layer.
    let of_layer = |f: &dyn Fn(usize, f64, f64) -> f64| {
        let at = |b: usize| c(f(b, LAYERS[b].1, lapse(b)));
        let pieces = (0..6)
            .map(|b| (rho.clone().ge(c(d[b + 1])), at(b)))
            .collect();
        Expr::piecewise(pieces, at(6))
    };
    let ratio = rho.clone() * of_layer(&|b, _, _| 1.0 / d[b]);
    let base = of_layer(&|b, _, _| LAYERS[b].0);
    let gradient =
        |g: fn(f64, f64) -> f64| of_layer(&|_, t, l| if l == 0.0 { 0.0 } else { g(t, l) });
    let exponent = gradient(|_, l| -1.0 / (1.0 + G0 / (GAS_CONSTANT * l)));
    let lapsing = base.clone() + (ratio.clone().pow(exponent) - c(1.0)) * gradient(|t, l| t / l);
    let isothermal = base - ratio.unary(Unary::Ln) * of_layer(&|_, t, _| GAS_CONSTANT * t / G0);
    let is_isothermal = of_layer(&|_, _, l| f64::from(l == 0.0));
    let h = Expr::piecewise(vec![(c(0.5).lt(is_isothermal), isothermal)], lapsing);
    h.clone() * c(EARTH_RADIUS) / (c(EARTH_RADIUS) - h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::GraphBuilder;

    fn eval(p: Property, inputs: &[(&str, f64)]) -> f64 {
        let expr = match p {
            Property::Flight(e, _) | Property::Surface(_, e) => e,
            Property::Refused(why) => panic!("{why}"),
        };
        let mut b = GraphBuilder::new();
        for (n, _) in inputs {
            b.input(n);
        }
        b.define("out", expr);
        let g = b.compile().unwrap();
        let mut w = g.workspace::<f64>();
        let x: Vec<f64> = inputs.iter().map(|(_, x)| *x).collect();
        g.eval(&x, &mut w);
        w.value(g.index("out").unwrap())
    }

    const R: Reference = Reference {
        wing_area: 10.0,
        span: 10.0,
        chord: 1.0,
        incidence: 0.0,
        tail: [None; 4],
        rp_body: [1.0, 0.0, 0.0],
        mass: 1000.0,
        empty_mass: 800.0,
        cg: [2.54, -0.0254, 0.127],
        inertia: [
            [1000.0, 0.0, -100.0],
            [0.0, 2000.0, 0.0],
            [-100.0, 0.0, 2500.0],
        ],
        eyepoint: [3.0, 0.0, -0.5],
    };

    #[test]
    fn properties_are_in_jsbsim_units() {
        // 1 psf = 47.880 Pa.
        let q = eval(
            standard("aero/qbar-psf", &R).unwrap(),
            &[("qbar", 478.80259)],
        );
        assert!((q - 10.0).abs() < 1e-6, "{q}");
        // b / 2V = 10 m / (2 * 50 m/s) = 0.1 s.
        let b = eval(standard("aero/bi2vel", &R).unwrap(), &[("airspeed", 50.0)]);
        assert!((b - 0.1).abs() < 1e-15);
        assert_eq!(
            eval(standard("aero/bi2vel", &R).unwrap(), &[("airspeed", 0.0)]),
            0.0
        );
        // u = V cos(alpha) cos(beta): 100 m/s at alpha 0.1, beta 0 is 326.5 ft/s.
        let u = eval(
            standard("velocities/u-aero-fps", &R).unwrap(),
            &[("airspeed", 100.0), ("alpha", 0.1), ("beta", 0.0)],
        );
        assert!((u - 100.0 * 0.1f64.cos() / 0.3048).abs() < 1e-9);
        // The left aileron is minus sixdof's (right) aileron.
        let a = eval(
            standard("fcs/left-aileron-pos-deg", &R).unwrap(),
            &[("aileron", 0.1)],
        );
        assert!((a + 0.1f64.to_degrees()).abs() < 1e-12);
    }

    #[test]
    fn the_mass_properties_are_in_pounds_slugs_and_inches() {
        // 1000 kg is 1000 / 0.45359237 = 2204.6226 lb and 1000 / 14.593903 = 68.521766
        // slug; 800 kg is 1763.6981 lb. The CG (2.54, -0.0254, 0.127) m is (100, -1, 5) in.
        let at = |name: &str| eval(standard(name, &R).unwrap(), &[]);
        assert!((at("inertia/weight-lbs") - 2_204.622_62).abs() < 1e-5);
        assert!((at("inertia/empty-weight-lbs") - 1_763.698_10).abs() < 1e-5);
        assert!((at("inertia/mass-slugs") - 68.521_766).abs() < 1e-6);
        // JSBSim's `Mass = Weight / 32.174049`: the two agree to its constant's digits.
        let ratio = at("inertia/weight-lbs") / at("inertia/mass-slugs");
        assert!((ratio - 32.174_049).abs() < 1e-6, "{ratio}");
        for (axis, inches) in [("x", 100.0), ("y", -1.0), ("z", 5.0)] {
            let x = at(&format!("inertia/cg-{axis}-in"));
            assert!((x - inches).abs() < 1e-12, "{axis}: {x}");
        }
    }

    #[test]
    fn the_calibrated_airspeed_is_jsbsims() {
        // JSBSim 1.3.3's velocities/vc-kts with the f16 set (run_ic) at (altitude ft,
        // true airspeed ft/s): its density (slug/ft^3), speed of sound (ft/s) and Mach
        // there, and the calibrated airspeed it gives. The last two take the
        // supersonic branch (the CAS above Mach 1 at sea level, 661 kt).
        let cases = [
            (
                0.002_376_911_752_774_257_6,
                1_116.448_557_589_731_8,
                0.268_709_201_118_644_7,
                177.745_140_388_768_68,
            ),
            (
                0.001_755_562_189_817_525_6,
                1_077.402_993_360_077_5,
                0.556_894_684_438_169_9,
                308.995_360_830_005_3,
            ),
            (
                0.000_890_689_945_985_194_3,
                994.848_205_276_324_8,
                0.904_660_625_838_913_6,
                348.567_927_299_132_5,
            ),
            (
                0.000_587_278_845_801_625_5,
                968.074_435_660_260_7,
                1.652_765_470_362_559_4,
                545.048_643_553_907_8,
            ),
            (
                0.002_376_911_752_774_257_6,
                1_116.448_557_589_731_8,
                1.074_836_804_474_578_9,
                710.980_553_948_079_4,
            ),
        ];
        for (rho, a, mach, kts) in cases {
            let vc = eval(
                standard("velocities/vc-kts", &R).unwrap(),
                &[
                    ("density", rho * SLUG / (FOOT * FOOT * FOOT)),
                    ("speed_of_sound", a * FOOT),
                    ("mach", mach),
                ],
            );
            assert!(
                (vc - kts).abs() < 1e-6 * kts,
                "M {mach}: {vc} kt, JSBSim {kts}"
            );
        }
    }

    #[test]
    fn the_pilot_feels_the_pitch_acceleration_ahead_of_the_cg() {
        // Z = -9806.65 N on 1000 kg: -9.80665 m/s^2 at the CG, -1 g. A pitching moment
        // M = 200 N m with no rates gives q' = 200 / 2000 = 0.1 rad/s^2 (Ixz couples
        // only roll and yaw); the eye 3 m ahead then feels w' x r = (0, 0.1, 0) x (3,
        // 0, -0.5) = (-0.05, 0, -0.3) m/s^2: z -10.10665 m/s^2, and x -0.05.
        let loads = [
            ("X", 0.0),
            ("Y", 0.0),
            ("Z", -9806.65),
            ("L", 0.0),
            ("M", 200.0),
            ("N", 0.0),
            ("p", 0.0),
            ("q", 0.0),
            ("r", 0.0),
        ];
        let at = |name: &str, l: &[(&str, f64)]| {
            eval(Property::Flight(acceleration(name, &R).unwrap(), vec![]), l)
        };
        assert!((at("accelerations/Nz", &loads) - 1.0).abs() < 1e-12);
        let nz = at("accelerations/n-pilot-z-norm", &loads);
        assert!((nz * 9.80665 + 10.10665).abs() < 1e-12, "{nz}");
        let ax = at("accelerations/a-pilot-x-ft_sec2", &loads);
        assert!((ax * FOOT + 0.05).abs() < 1e-12, "{ax}");
        // A steady pitch rate q = 1 rad/s (no moment, J w parallel to w): the
        // centripetal w x (w x r) = -q^2 (r_x, 0, r_z) = (-3, 0, 0.5) m/s^2.
        let mut turning = loads;
        turning[4].1 = 0.0;
        turning[7].1 = 1.0;
        let ax = at("accelerations/a-pilot-x-ft_sec2", &turning);
        let az = at("accelerations/a-pilot-z-ft_sec2", &turning);
        assert!((ax * FOOT + 3.0).abs() < 1e-12, "{ax}");
        assert!((az * FOOT - (-9.80665 + 0.5)).abs() < 1e-12, "{az}");
        assert!(acceleration("accelerations/n-pilot-w-norm", &R).is_none());
    }

    #[test]
    fn the_ground_speed_is_the_horizontal_part_of_the_velocity() {
        // Climbing 0.1 rad (theta 0.15, alpha 0.05), 100 m/s: 100 cos(0.1) m/s over the
        // ground; banked 0.5 rad with beta 0.2 and level (theta = alpha = 0): the body's
        // v turns with the bank, 100 sqrt(cos^2 0.2 + sin^2 0.2 cos^2 0.5) m/s.
        let vg = |alpha: f64, beta: f64, phi: f64, theta: f64| {
            eval(
                standard("velocities/vg-fps", &R).unwrap(),
                &[
                    ("airspeed", 100.0),
                    ("alpha", alpha),
                    ("beta", beta),
                    ("phi", phi),
                    ("theta", theta),
                ],
            ) * FOOT
        };
        assert!((vg(0.05, 0.0, 0.0, 0.15) - 100.0 * 0.1f64.cos()).abs() < 1e-9);
        let banked = 100.0 * (0.2f64.cos().powi(2) + (0.2f64.sin() * 0.5f64.cos()).powi(2)).sqrt();
        assert!((vg(0.0, 0.2, 0.5, 0.0) - banked).abs() < 1e-9);
    }

    #[test]
    fn the_reference_point_ahead_of_the_cg_rises_with_the_nose() {
        // AERORP 1 m ahead of the CG; pitched up 0.1 rad it is sin(0.1) m higher: h_b-mac
        // = (h + sin 0.1) / b.
        let h = eval(
            standard("aero/h_b-mac-ft", &R).unwrap(),
            &[
                ("altitude", 5.0),
                (GROUND_ELEVATION, 0.0),
                ("phi", 0.0),
                ("theta", 0.1),
            ],
        );
        assert!((h - (5.0 + 0.1f64.sin()) / 10.0).abs() < 1e-15, "{h}");
    }

    #[test]
    fn the_density_altitude_of_the_standard_atmosphere_is_its_altitude() {
        // sixdof's US 1976 atmosphere (its own constants) gives the density at each
        // geometric altitude; JSBSim's formula takes it back to within a metre.
        for h in [
            0.0, 5_000.0, 11_000.0, 15_000.0, 25_000.0, 40_000.0, 49_000.0, 60_000.0,
        ] {
            let rho = crate::atmosphere::Atmosphere::Us1976.at(h).density;
            let ft = eval(
                standard("atmosphere/density-altitude", &R).unwrap(),
                &[("density", rho)],
            );
            assert!((ft * FOOT - h).abs() < 1.0, "{h} m: {} m", ft * FOOT);
        }
        // Sea-level density is sigma 1, and JSBSim's 0.0023769 slug/ft^3 (1.22501 kg/m^3).
        let s = eval(
            standard("atmosphere/sigma", &R).unwrap(),
            &[("density", 1.225_01)],
        );
        assert!((s - 1.0).abs() < 1e-5, "{s}");
    }
}
