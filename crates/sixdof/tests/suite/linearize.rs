//! Linearization: the exact Jacobian against central differences, the seed's models
//! against the full model, the ledger against textbook formulas, and a published data set.

use approx::assert_relative_eq;
use sixdof::aircraft::{builtin, Aerodynamics};
use sixdof::eom::state_derivative;
use sixdof::linearize::{
    file, full_model, linearize, stability_state_derivative, to_stability_axes, Axes,
    CouplingWarning,
};
use sixdof::lti::eigenvalues;
use sixdof::trim::{trim, Condition, PullUpBy, Sideslip, TrimPoint, TrimSpec, TurnBy};
use sixdof::units::DEGREE;
use sixdof::{Aircraft, Controls, State};

fn trimmed(aircraft: &Aircraft, condition: Condition) -> TrimPoint {
    let spec = TrimSpec {
        altitude: aircraft.reference.altitude,
        airspeed: aircraft.reference.speed,
        condition,
    };
    trim(aircraft, &spec).unwrap_or_else(|e| panic!("{}: {e}", aircraft.name))
}

fn conditions() -> Vec<Condition> {
    vec![
        Condition::WingsLevel { gamma: 0.0 },
        Condition::WingsLevel {
            gamma: 1.0 * DEGREE,
        },
        Condition::Turn {
            by: TurnBy::Bank(20.0 * DEGREE),
            gamma: 0.0,
            sideslip: Sideslip::Zero,
        },
        Condition::PullUp {
            by: PullUpBy::Rate(0.3 * DEGREE),
            gamma: 0.0,
        },
        Condition::Roll {
            rate: 3.0 * DEGREE,
            gamma: 0.0,
        },
    ]
}

/// A right-hand side `x' = f(x, u)`.
type Rhs<'a> = Box<dyn Fn(&State<f64>, &Controls<f64>) -> State<f64> + 'a>;

/// Central-difference Jacobian of `f` at `(x, u)`, columns states then controls.
fn central_difference(f: &Rhs, x: &State<f64>, u: &Controls<f64>, n: usize) -> Vec<Vec<f64>> {
    let xa = x.to_array();
    let ua = u.to_array();
    let mut columns = Vec::new();
    for j in 0..n + 4 {
        let (value, h) = if j < n {
            (xa[j], 1e-5 * xa[j].abs().max(1.0))
        } else {
            (ua[j - n], 1e-6)
        };
        let eval = |delta: f64| {
            let mut xp = xa;
            let mut up = ua;
            if j < n {
                xp[j] = value + delta;
            } else {
                up[j - n] = value + delta;
            }
            f(&State::from_array(&xp), &Controls::from_array(&up)).to_array()
        };
        let (plus, minus) = (eval(h), eval(-h));
        columns.push((0..n).map(|i| (plus[i] - minus[i]) / (2.0 * h)).collect());
    }
    columns
}

#[test]
fn the_dual_number_jacobian_agrees_with_central_differences() {
    // The F-16s' tables have a breakpoint at beta = 0 (they are in |beta|), where every
    // trim here sits and the exact derivative is one-sided: their check is in
    // `suite::f16`, at states inside the tables' cells.
    for name in builtin::names()
        .into_iter()
        .filter(|n| *n != "f16" && *n != "f16-nesc")
    {
        let owned = builtin::get(name).unwrap();
        let aircraft = &owned;
        for condition in conditions() {
            let point = trimmed(aircraft, condition);
            for axes in [Axes::Body, Axes::Stability] {
                let model = full_model(aircraft, &point, axes);
                let n = model.states.len();
                let alpha0 = point.outputs.alpha;
                let (x, f): (State<f64>, Rhs) = match axes {
                    Axes::Body => (
                        point.state,
                        Box::new(|x, u| state_derivative(aircraft, x, u)),
                    ),
                    Axes::Stability => (
                        to_stability_axes(&point),
                        Box::new(move |x, u| stability_state_derivative(aircraft, alpha0, x, u)),
                    ),
                };
                let fd = central_difference(&f, &x, &point.controls, n);
                for (i, state) in model.states.iter().enumerate() {
                    let exact: Vec<f64> = (0..n)
                        .map(|j| model.a[(i, j)])
                        .chain((0..4).map(|j| model.b[(i, j)]))
                        .collect();
                    let scale = exact.iter().fold(1e-12f64, |m, v| m.max(v.abs()));
                    for (j, e) in exact.iter().enumerate() {
                        let error = (e - fd[j][i]).abs() / scale;
                        assert!(
                            error < 1e-6,
                            "{name} {:?} {axes:?}: d{state}'/d[{j}] exact {e} central {} ({error:.1e})",
                            condition,
                            fd[j][i]
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn the_seed_models_match_the_full_jacobian_in_wings_level_flight() {
    // Symmetric aircraft, wings level: the seed's formulas and the full Jacobian agree to
    // 1e-9 of each row, except in entries of derivatives the seed neglects, which are
    // listed with their reason.
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        for gamma in [0.0, 1.0 * DEGREE, -2.0 * DEGREE] {
            let point = trimmed(&aircraft, Condition::WingsLevel { gamma });
            let lin = linearize(&aircraft, &point, Axes::Stability);
            assert_eq!(lin.comparisons.len(), 4);
            for c in &lin.comparisons {
                for d in &c.differences {
                    let named = ["neglects", "does not keep", "power state"];
                    assert!(
                        named.iter().any(|n| d.reason.contains(n)),
                        "{name} {}: {d:?}",
                        c.model
                    );
                }
                if c.differences.is_empty() {
                    assert!(c.largest_relative_difference < 1e-9, "{name} {}", c.model);
                }
            }
            // The only coupling in straight flight is a rotor's gyroscopic moment.
            let h = aircraft.mass.rotor_momentum;
            let gyro = h != [0.0; 3];
            if gyro {
                assert!(
                    lin.coupling
                        .warnings
                        .iter()
                        .any(|w| matches!(w, CouplingWarning::Gyroscopic { .. })
                            && w.to_string().contains("gyroscopic")),
                    "{name}: {:?}",
                    lin.coupling.warnings
                );
            } else {
                assert!(
                    lin.coupling.warnings.is_empty(),
                    "{name}: {:?}",
                    lin.coupling.warnings
                );
            }
            // The full model decouples but for that: the lateral rows see [v, p, r, phi]
            // (and q through the rotor); the longitudinal rows see [u, w, q, theta],
            // altitude (density and thrust change with height, a state the seed leaves
            // out, so the phugoid shifts) and the engine's power (and p, r through the rotor).
            let full = &lin.full;
            let internal: Vec<&str> = aircraft.internal_states().iter().map(|(n, _)| *n).collect();
            let mut lateral_columns = vec!["v", "p", "r", "phi"];
            let mut longitudinal_columns = vec!["u", "w", "q", "theta", "altitude"];
            longitudinal_columns.extend(&internal);
            if gyro {
                lateral_columns.push("q");
                longitudinal_columns.extend(["p", "r"]);
            }
            for (rows, allowed) in [
                (&["v", "p", "r", "phi"][..], &lateral_columns),
                (&["u", "w", "q", "theta"][..], &longitudinal_columns),
            ] {
                for row in rows {
                    let i = full.state_index(row).unwrap();
                    for (j, column) in full.states.iter().enumerate() {
                        // Zero, but for the trim's own rounding (it converges to 1e-12).
                        if !allowed.contains(&column.as_str()) {
                            let size = full.a.abs().max();
                            assert!(
                                full.a[(i, j)].abs() < 1e-12 * size,
                                "{name}: A[{row}, {column}]"
                            );
                        }
                    }
                }
            }
            if gyro {
                // -omega x h in stability axes, h_s = (cos(a0) h_x, 0, -sin(a0) h_x):
                // dq'/dr = -h_x/Iyy, dq'/dp = h_z/Iyy, and through the coupled L, N
                // equations dp'/dq = (Ixz h_x - Izz h_z)/det, dr'/dq = (Ixx h_x - Ixz h_z)/det.
                let r = &lin.derivatives.reference;
                let (sa, ca) = point.outputs.alpha.sin_cos();
                let (hx, hz) = (ca * h[0], -sa * h[0]);
                let det = r.ixx * r.izz - r.ixz * r.ixz;
                let a = |row: &str, column: &str| {
                    full.a[(
                        full.state_index(row).unwrap(),
                        full.state_index(column).unwrap(),
                    )]
                };
                for (got, want) in [
                    (a("q", "r"), -hx / r.iyy),
                    (a("q", "p"), hz / r.iyy),
                    (a("p", "q"), (r.ixz * hx - r.izz * hz) / det),
                    (a("r", "q"), (r.ixx * hx - r.ixz * hz) / det),
                ] {
                    assert_relative_eq!(got, want, max_relative = 1e-9);
                }
            }
        }
    }
}

#[test]
fn a_turn_is_reported_as_coupled_and_its_differences_are_named() {
    let aircraft = builtin::get("navion").unwrap();
    let point = trimmed(
        &aircraft,
        Condition::Turn {
            by: TurnBy::Bank(30.0 * DEGREE),
            gamma: 0.0,
            sideslip: Sideslip::Zero,
        },
    );
    let lin = linearize(&aircraft, &point, Axes::Stability);
    assert!(
        lin.coupling.warnings.iter().any(|w| matches!(
            w,
            CouplingWarning::NotWingsLevel {
                condition: Condition::Turn { .. }
            }
        ) && w
            .to_string()
            .starts_with("the trim is a steady turn")),
        "{:?}",
        lin.coupling.warnings
    );
    assert!(lin.coupling.a_longitudinal_from_lateral > 1e-3);
    let lateral = &lin.comparisons[2];
    assert!(!lateral.differences.is_empty());
    assert!(lateral
        .differences
        .iter()
        .all(|d| d.reason.contains("turn")));
    assert!(lin.coupling.largest_shift() > 1e-4);
}

#[test]
fn w_and_alpha_forms_and_v_and_beta_forms_have_the_same_eigenvalues() {
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let point = trimmed(&aircraft, Condition::WingsLevel { gamma: 0.0 });
        let m = linearize(&aircraft, &point, Axes::Stability).models;
        for (a, b) in [
            (&m.longitudinal, &m.longitudinal_alpha),
            (&m.lateral, &m.lateral_beta),
        ] {
            let (ea, eb) = (eigenvalues(&a.a), eigenvalues(&b.a));
            for (x, y) in ea.iter().zip(&eb) {
                assert!(
                    (x - y).norm() <= 1e-9 * x.norm().max(1e-3),
                    "{name} {}: {x} vs {y}",
                    a.name
                );
            }
        }
    }
}

/// Stability-axis inertias from the body-axis ones, rotating by alpha (Etkin & Reid,
/// eq. 4.?): `Ixx_s = c^2 Ixx - 2cs Ixz + s^2 Izz`, `Izz_s = s^2 Ixx + 2cs Ixz + c^2 Izz`,
/// `Ixz_s = cs (Ixx - Izz) + (c^2 - s^2) Ixz`.
fn stability_inertia(aircraft: &Aircraft, alpha: f64) -> (f64, f64, f64) {
    let m = &aircraft.mass;
    let (s, c) = alpha.sin_cos();
    (
        c * c * m.ixx - 2.0 * c * s * m.ixz + s * s * m.izz,
        s * s * m.ixx + 2.0 * c * s * m.ixz + c * c * m.izz,
        c * s * (m.ixx - m.izz) + (c * c - s * s) * m.ixz,
    )
}

#[test]
fn the_ledger_matches_the_textbook_formulas() {
    // Nelson (1998) Tables 3.4 and 3.5, Etkin & Reid (1996) Table 4.4, written for the
    // stability axes of the trim and this program's thrust model.
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let Aerodynamics::Derivatives(aero) = &aircraft.aerodynamics else {
            continue;
        };
        let sixdof::aircraft::Propulsion::Thrust(thrust) = &aircraft.propulsion else {
            panic!()
        };
        let point = trimmed(&aircraft, Condition::WingsLevel { gamma: 0.0 });
        let d = linearize(&aircraft, &point, Axes::Stability).derivatives;
        let (m, g) = (aircraft.mass.mass, &aircraft.geometry);
        let (u0, alpha0) = (point.outputs.airspeed, point.outputs.alpha);
        let q_s = point.outputs.dynamic_pressure * g.wing_area;
        let de = point.controls.elevator;
        let speed = u0 / aero.reference_speed - 1.0;
        let cl = aero.lift.zero
            + aero.lift.alpha * alpha0
            + aero.lift.elevator * de
            + aero.lift.u * speed;
        let cd =
            aero.drag.zero + aero.drag.alpha * alpha0 + aero.drag.k * cl * cl + aero.drag.u * speed;
        let cm = aero.pitch.zero
            + aero.pitch.alpha * alpha0
            + aero.pitch.elevator * de
            + aero.pitch.u * speed;
        // Thrust along body x: T cos(alpha0) on stability x, -T sin(alpha0) on z.
        let rho = point.outputs.dynamic_pressure * 2.0 / (u0 * u0);
        let t0 = point.controls.throttle
            * thrust.max_thrust
            * (rho / thrust.sea_level_density).powf(thrust.density_exponent)
            * (u0 / thrust.reference_speed).powf(thrust.speed_exponent);
        let dt_du = t0 * thrust.speed_exponent / u0;
        let (sa, ca) = alpha0.sin_cos();
        let ru = u0 / aero.reference_speed;
        let dcd_dhat = aero.drag.u + 2.0 * aero.drag.k * cl * aero.lift.u;
        let dcd_da = aero.drag.alpha + 2.0 * aero.drag.k * cl * aero.lift.alpha;
        let iyy = aircraft.mass.iyy;
        let hc = g.chord / (2.0 * u0);
        let expected = [
            (
                "x_u",
                (-(2.0 * cd + dcd_dhat * ru) * q_s / u0 + dt_du * ca) / m,
                d.x_u,
                q_s / (m * u0),
            ),
            ("x_w", (cl - dcd_da) * q_s / (m * u0), d.x_w, q_s / (m * u0)),
            (
                "z_u",
                (-(2.0 * cl + aero.lift.u * ru) * q_s / u0 - dt_du * sa) / m,
                d.z_u,
                q_s / (m * u0),
            ),
            (
                "z_w",
                -(aero.lift.alpha + cd) * q_s / (m * u0),
                d.z_w,
                q_s / (m * u0),
            ),
            (
                "z_wdot",
                -aero.lift.alpha_dot * hc * q_s / (m * u0),
                d.z_wdot,
                hc * q_s / (m * u0),
            ),
            ("z_q", -aero.lift.q * hc * q_s / m, d.z_q, hc * q_s / m),
            ("z_de", -aero.lift.elevator * q_s / m, d.z_de, q_s / m),
            (
                "x_dt",
                t0 / point.controls.throttle * ca / m,
                d.x_dt,
                t0 / m,
            ),
            (
                "z_dt",
                -t0 / point.controls.throttle * sa / m,
                d.z_dt,
                t0 / m,
            ),
            (
                "m_u",
                (aero.pitch.u * ru + 2.0 * cm) * q_s * g.chord / (u0 * iyy),
                d.m_u,
                q_s * g.chord / (u0 * iyy),
            ),
            (
                "m_w",
                aero.pitch.alpha * q_s * g.chord / (u0 * iyy),
                d.m_w,
                q_s * g.chord / (u0 * iyy),
            ),
            (
                "m_wdot",
                aero.pitch.alpha_dot * hc * q_s * g.chord / (u0 * iyy),
                d.m_wdot,
                hc * q_s * g.chord / (u0 * iyy),
            ),
            (
                "m_q",
                aero.pitch.q * hc * q_s * g.chord / iyy,
                d.m_q,
                hc * q_s * g.chord / iyy,
            ),
            (
                "m_de",
                aero.pitch.elevator * q_s * g.chord / iyy,
                d.m_de,
                q_s * g.chord / iyy,
            ),
        ];
        // Agreement to 1e-9, and to 1e-12 of a unit coefficient's effect for entries near zero.
        for (label, want, got, unit) in expected {
            assert!(
                (want - got).abs() <= 1e-9 * want.abs() + 1e-12 * unit,
                "{name} {label}: textbook {want}, ledger {got}"
            );
        }
        // Lateral: the stability-axis derivatives of body- or stability-axis data.
        let (ixx, izz, ixz) = stability_inertia(&aircraft, alpha0);
        assert_relative_eq!(d.reference.ixx, ixx, max_relative = 1e-12);
        assert_relative_eq!(d.reference.izz, izz, max_relative = 1e-12);
        assert!((d.reference.ixz - ixz).abs() <= 1e-9 * ixx);
        let rot = match aero.lateral_axes {
            sixdof::aircraft::derivatives::LateralAxes::Stability => 0.0,
            sixdof::aircraft::derivatives::LateralAxes::Body => alpha0,
        };
        let (s, c) = rot.sin_cos();
        // Body-axis data: L_s = c L_b + s N_b, N_s = -s L_b + c N_b, p_b = c p_s - s r_s,
        // r_b = s p_s + c r_s.
        let (l, n) = (&aero.roll, &aero.yaw);
        let lp = c * (c * l.p + s * l.r) + s * (c * n.p + s * n.r);
        let lr = c * (-s * l.p + c * l.r) + s * (-s * n.p + c * n.r);
        let np = -s * (c * l.p + s * l.r) + c * (c * n.p + s * n.r);
        let nr = -s * (-s * l.p + c * l.r) + c * (-s * n.p + c * n.r);
        let b = g.span;
        let hb = b / (2.0 * u0);
        let yp = c * aero.side.p + s * aero.side.r;
        let yr = -s * aero.side.p + c * aero.side.r;
        let expected = [
            (
                "y_v",
                aero.side.beta * q_s / (m * u0),
                d.y_v,
                q_s / (m * u0),
            ),
            ("y_p", yp * hb * q_s / m, d.y_p, hb * q_s / m),
            ("y_r", yr * hb * q_s / m, d.y_r, hb * q_s / m),
            ("y_dr", aero.side.rudder * q_s / m, d.y_dr, q_s / m),
            (
                "l_v",
                (c * l.beta + s * n.beta) * q_s * b / (u0 * ixx),
                d.l_v,
                q_s * b / (u0 * ixx),
            ),
            ("l_p", lp * hb * q_s * b / ixx, d.l_p, hb * q_s * b / ixx),
            ("l_r", lr * hb * q_s * b / ixx, d.l_r, hb * q_s * b / ixx),
            (
                "l_da",
                (c * l.aileron + s * n.aileron) * q_s * b / ixx,
                d.l_da,
                q_s * b / ixx,
            ),
            (
                "n_v",
                (-s * l.beta + c * n.beta) * q_s * b / (u0 * izz),
                d.n_v,
                q_s * b / (u0 * izz),
            ),
            ("n_p", np * hb * q_s * b / izz, d.n_p, hb * q_s * b / izz),
            ("n_r", nr * hb * q_s * b / izz, d.n_r, hb * q_s * b / izz),
            (
                "n_dr",
                (-s * l.rudder + c * n.rudder) * q_s * b / izz,
                d.n_dr,
                q_s * b / izz,
            ),
        ];
        // Agreement to 1e-9, and to 1e-12 of a unit coefficient's effect for entries near zero.
        for (label, want, got, unit) in expected {
            assert!(
                (want - got).abs() <= 1e-9 * want.abs() + 1e-12 * unit,
                "{name} {label}: textbook {want}, ledger {got}"
            );
        }
    }
}

/// Etkin & Reid, *Dynamics of Flight* (3rd ed., 1996), Boeing 747 at 40 000 ft, M 0.8:
/// the dimensional derivatives of their Tables 6.2 and 6.6 (N s/m, N s, N m s ...),
/// divided by m = 2.83176e6 N / 9.81 and the stability-axis inertias, give the A matrices
/// of their Examples (printed in ft units; see docs/aircraft-data.md). The longitudinal
/// matrix was checked against a public copy; the lateral one could not be, so the
/// lateral test is on its published roots.
pub(super) const ETKIN_747: &str = r#"
[reference]
u0 = 235.9
theta0 = 0.0
g = 9.81

[inertia]
ixx = 2.47e7
iyy = 4.49e7
izz = 6.73e7
ixz = -2.12e6

[longitudinal]
x_u = -6.8665e-3     # -1.982e3 / 288660
x_w = 1.3944e-2      # 4.025e3
z_u = -8.9898e-2     # -2.595e4
z_w = -3.1283e-1     # -9.030e4
z_q = -1.5672        # -4.524e5
z_wdot = 6.6133e-3   # 1.909e3
m_u = 3.5479e-4      # 1.593e4 / 4.49e7
m_w = -3.4811e-3     # -1.563e5
m_q = -3.3875e-1     # -1.521e7
m_wdot = -3.7906e-4  # -1.702e4

[lateral]
y_v = -5.5775e-2     # -1.610e4 / 288660
l_v = -1.2397e-2     # -3.062e5 / 2.47e7
l_p = -4.3563e-1     # -1.076e7
l_r = 4.0182e-1      # 9.925e6
n_v = 3.1664e-3      # 2.131e5 / 6.73e7
n_p = -1.9762e-2     # -1.330e6
n_r = -1.3275e-1     # -8.934e6
"#;

#[test]
fn a_derivatives_file_of_the_747_gives_etkin_and_reids_a_matrices() {
    let d = file::parse(ETKIN_747, "etkin747.toml").unwrap();
    let m = sixdof::linearize::SmallDisturbanceModels::assemble(&d);
    let ft = 0.3048;
    // Published, ft units converted: rows of [u, w, q, theta] and [v, p, r, phi].
    let longitudinal = [
        [-0.006868, 0.01395, 0.0, -9.81],
        [-0.09055, -0.3151, 235.9, 0.0],
        [0.0001187 / ft, -0.001026 / ft, -0.4285, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ];
    let model = &m.longitudinal;
    for (r, row) in longitudinal.iter().enumerate() {
        for (c, &want) in row.iter().enumerate() {
            let got = model.a[(r, c)];
            // The book prints three to four figures.
            assert!(
                (got - want).abs() <= 5e-3 * want.abs() + 1e-9,
                "A[{r}][{c}] = {got}, published {want}"
            );
        }
    }
    // The published roots: short period -0.3719 +- 0.8875i, phugoid -0.003289 +- 0.06723i;
    // roll -0.5633, Dutch roll -0.03313 +- 0.9470i (to the figures printed).
    let near = |roots: &[sixdof::lti::Complex], re: f64, im: f64| {
        roots.iter().any(|e| {
            (e.re - re).abs() <= 5e-3 * re.abs() && (e.im.abs() - im).abs() <= 5e-3 * im.max(1e-3)
        })
    };
    let lon = eigenvalues(&m.longitudinal.a);
    assert!(
        near(&lon, -0.3719, 0.8875) && near(&lon, -0.003289, 0.06723),
        "{lon:?}"
    );
    let lat = eigenvalues(&m.lateral.a);
    assert!(
        near(&lat, -0.5633, 0.0) && near(&lat, -0.03313, 0.9470),
        "{lat:?}"
    );
}

#[test]
fn malformed_derivatives_files_are_refused_by_name() {
    for (change, needle) in [
        ("x_u = -6.8665e-3", "x_uu = 1.0\nx_u = -6.8665e-3"),
        ("u0 = 235.9", "u0 = -1.0"),
        ("ixz = -2.12e6", "ixz = 5e7"),
        ("z_wdot = 6.6133e-3", "z_wdot = 1.5"),
        ("l_p = -4.3563e-1", "l_p = \"big\""),
    ] {
        let text = ETKIN_747.replacen(change, needle, 1);
        let err = file::parse(&text, "d.toml").unwrap_err().to_string();
        let key = needle.lines().next().unwrap().split(" =").next().unwrap();
        assert!(err.starts_with("d.toml:") && err.contains(key), "{err}");
    }
    let err = file::parse("[reference]\nu0 = 100.0\n[lateral]\nl_q = 1.0\n", "d.toml")
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("lateral.l_q") && err.contains("unknown field"),
        "{err}"
    );
}

#[test]
fn picking_states_a_model_does_not_have_is_refused_not_a_panic() {
    let aircraft = builtin::get("navion").unwrap();
    let point = trimmed(&aircraft, Condition::WingsLevel { gamma: 0.0 });
    let full = full_model(&aircraft, &point, Axes::Stability);
    assert!(full.select("x", &["u", "flaps"], &["elevator"]).is_none());
    assert!(full.select("x", &["u"], &["spoiler"]).is_none());
    let block = full.select("x", &["q", "theta"], &["elevator"]).unwrap();
    assert_eq!(block.a[(1, 0)], full.a[(7, 4)]);
}

#[test]
fn an_aircraft_without_a_throttle_control_compares_its_seed_models_with_a_zero_column() {
    // The Navion gliding with its throttle not declared as a control: the full model has
    // no throttle column, the comparison pads one of zeros, as the seed's models have.
    use sixdof::aircraft::{ControlRole, ControlSet, ControlUnit};
    let navion = builtin::get("navion").unwrap();
    let mut controls = ControlSet::default();
    for role in [
        ControlRole::Elevator,
        ControlRole::Aileron,
        ControlRole::Rudder,
    ] {
        let limits = navion.controls.limits(role);
        controls
            .declare(role.name(), ControlUnit::Angle, limits, Some(role))
            .unwrap();
    }
    let glider = Aircraft {
        controls,
        propulsion: sixdof::aircraft::Propulsion::None,
        ..navion
    };
    let spec = TrimSpec {
        altitude: 1000.0,
        airspeed: 50.0,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    // Without propulsion trim solves the glide angle.
    let point = trim(&glider, &spec).unwrap();
    let lin = linearize(&glider, &point, Axes::Stability);
    assert!(!lin.full.inputs.iter().any(|i| i == "throttle"));
    let longitudinal = lin
        .comparisons
        .iter()
        .find(|c| c.model == "longitudinal")
        .unwrap();
    let b = &longitudinal.full_block.b;
    assert_eq!(b.ncols(), 2);
    assert!(b.column(1).iter().all(|x| *x == 0.0));
    assert!(b.column(0).iter().any(|x| *x != 0.0));
    assert!(longitudinal.largest_relative_difference < 1e-6);
}
