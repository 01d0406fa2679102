//! Modes: known systems built by similarity, Etkin & Reid's 747 against its published
//! roots, identification across speed sweeps of every built-in aircraft, the literal
//! approximations against hand evaluation, and the MIL-F-8785C boundaries on either side.

use std::f64::consts::{LN_2, PI};

use nalgebra::DMatrix;
use sixdof::aircraft::builtin;
use sixdof::linearize::{file, linearize, Axes};
use sixdof::lti::{Complex, LinearModel};
use sixdof::modes::approximations::approximations;
use sixdof::modes::handling::{evaluate, n_per_alpha, AircraftClass, Category, Level};
use sixdof::modes::{analyze, analyze_derivatives, analyze_model, Mode, ModeKind};
use sixdof::trim::{trim, Condition, TrimSpec};
use sixdof::units::DEGREE;

use super::linearize::ETKIN_747;

fn model(name: &str, states: &[&str], a: DMatrix<f64>) -> LinearModel {
    LinearModel {
        name: name.into(),
        states: states.iter().map(|s| s.to_string()).collect(),
        state_units: states.iter().map(|_| "1".to_string()).collect(),
        inputs: vec![],
        input_units: vec![],
        b: DMatrix::zeros(states.len(), 0),
        a,
    }
}

fn shape(m: &Mode, state: &str) -> Complex {
    let c = m.shape.iter().find(|c| c.state == state).unwrap();
    Complex::from_polar(c.magnitude, c.phase)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1e-300)
}

#[test]
fn a_2x2_system_has_its_eigenvalues_eigenvectors_and_times() {
    // A = V diag(-1, -3) V^-1 with V = [[1, 1], [2, -0.5]] (by hand: V^-1 = [[0.2, 0.4],
    // [0.8, -0.4]], A = [[-2.6, 0.8], [0.8, -1.4]]).
    let a = DMatrix::from_row_slice(2, 2, &[-2.6, 0.8, 0.8, -1.4]);
    let analysis = analyze_model(&model("test", &["x1", "x2"], a), 1.0, 9.81).unwrap();
    assert!(
        !analysis.identified,
        "no aircraft states: named by their largest state"
    );
    let slow = analysis
        .modes
        .iter()
        .find(|m| (m.eigenvalue.re + 1.0).abs() < 1e-12)
        .unwrap();
    let fast = analysis
        .modes
        .iter()
        .find(|m| (m.eigenvalue.re + 3.0).abs() < 1e-12)
        .unwrap();
    // (1, 2): normalized to its largest component, x2.
    assert_eq!(slow.shape_reference, "x2");
    assert_eq!(slow.name, "mode_x2");
    assert!((shape(slow, "x1") - Complex::new(0.5, 0.0)).norm() < 1e-12);
    // (1, -0.5): to x1, the other component at phase pi.
    assert_eq!(fast.shape_reference, "x1");
    let x2 = fast.shape.iter().find(|c| c.state == "x2").unwrap();
    assert!((x2.magnitude - 0.5).abs() < 1e-12 && (x2.phase.abs() - PI).abs() < 1e-12);
    for (m, sigma) in [(slow, 1.0), (fast, 3.0)] {
        assert!(!m.oscillatory && !m.near_defective);
        assert!(close(m.time_constant.unwrap(), 1.0 / sigma, 1e-12));
        assert!(close(m.time_to_half.unwrap(), LN_2 / sigma, 1e-12));
        assert!(m.time_to_double.is_none() && m.period.is_none() && m.damping_ratio.is_none());
    }

    // x'' + 2 zeta w x' + w^2 x = 0, w = 2, zeta = 0.3: lambda = -0.6 +- 2 sqrt(0.91) i,
    // eigenvector (1, lambda).
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, -1.2]);
    let m = analyze_model(&model("osc", &["x", "xdot"], a), 1.0, 9.81)
        .unwrap()
        .modes;
    assert_eq!(m.len(), 1, "one mode per conjugate pair");
    let m = &m[0];
    let wd = 2.0 * 0.91f64.sqrt();
    assert!((m.eigenvalue - Complex::new(-0.6, wd)).norm() < 1e-12);
    assert!(close(m.natural_frequency.unwrap(), 2.0, 1e-12));
    assert!(close(m.damping_ratio.unwrap(), 0.3, 1e-12));
    assert!(close(m.damped_frequency.unwrap(), wd, 1e-12));
    assert!(close(m.period.unwrap(), 2.0 * PI / wd, 1e-12));
    assert!(close(m.time_to_half.unwrap(), LN_2 / 0.6, 1e-12));
    assert!(close(
        m.cycles_to_half.unwrap(),
        LN_2 / 0.6 * wd / (2.0 * PI),
        1e-12
    ));
    // |lambda| = 2 > 1: normalized to xdot, x = 1/lambda.
    assert_eq!(m.shape_reference, "xdot");
    let lambda = Complex::new(-0.6, wd);
    assert!((shape(m, "x") - 1.0 / lambda).norm() < 1e-12);

    // An unstable root doubles; a Jordan block is flagged and its second direction kept.
    let a = DMatrix::from_row_slice(2, 2, &[0.5, 0.0, 0.0, -1.0]);
    let m = analyze_model(&model("u", &["x1", "x2"], a), 1.0, 9.81)
        .unwrap()
        .modes;
    let unstable = m.iter().find(|m| m.eigenvalue.re > 0.0).unwrap();
    assert!(close(unstable.time_to_double.unwrap(), LN_2 / 0.5, 1e-12));
    assert!(unstable.time_to_half.is_none());
    let a = DMatrix::from_row_slice(2, 2, &[-1.0, 1.0, 0.0, -1.0]);
    let analysis = analyze_model(&model("j", &["x1", "x2"], a), 1.0, 9.81).unwrap();
    assert_eq!(analysis.modes.len(), 2);
    assert!(analysis
        .modes
        .iter()
        .all(|m| m.near_defective && !m.oscillatory));
    assert!(analysis
        .modes
        .iter()
        .all(|m| (m.eigenvalue.re + 1.0).abs() < 1e-12));
    let references: Vec<&str> = analysis
        .modes
        .iter()
        .map(|m| m.shape_reference.as_str())
        .collect();
    assert!(
        references.contains(&"x1") && references.contains(&"x2"),
        "{references:?}"
    );
    assert!(!analysis.notes.is_empty());
    // Zero eigenvalues: neutral, no times.
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, -1.0]);
    let m = analyze_model(&model("z", &["x1", "x2"], a), 1.0, 9.81)
        .unwrap()
        .modes;
    let neutral = m.iter().find(|m| m.eigenvalue.re == 0.0).unwrap();
    assert!(neutral.time_to_half.is_none() && neutral.time_to_double.is_none());
    assert!(neutral.time_constant.is_none());
}

#[test]
fn a_4x4_longitudinal_system_built_by_similarity_is_identified() {
    // A = T J T^-1, J = blockdiag([[s1, w1], [-w1, s1]], [[s2, w2], [-w2, s2]]): the
    // eigenvector of s + i w is T[:, k] + i T[:, k+1]. Mode 1 pitches at constant speed
    // (w and q large, u small), mode 2 trades speed at constant w: a short period and a
    // phugoid by construction, whatever their frequencies (here the phugoid's is set above
    // the short period's, to show no frequency is sorted).
    let (sp, ph) = (Complex::new(-2.0, 0.5), Complex::new(-0.02, 0.8));
    let v_sp = [
        Complex::new(0.5, 0.0),
        Complex::new(40.0, 10.0),
        Complex::new(0.3, 1.2),
        Complex::new(1.0, 0.0),
    ];
    let v_ph = [
        Complex::new(30.0, 20.0),
        Complex::new(0.5, 0.0),
        Complex::new(0.01, 0.05),
        Complex::new(1.0, 0.0),
    ];
    let t = DMatrix::from_fn(4, 4, |r, c| match c {
        0 => v_sp[r].re,
        1 => v_sp[r].im,
        2 => v_ph[r].re,
        _ => v_ph[r].im,
    });
    let j = DMatrix::from_row_slice(
        4,
        4,
        &[
            sp.re, sp.im, 0.0, 0.0, //
            -sp.im, sp.re, 0.0, 0.0, //
            0.0, 0.0, ph.re, ph.im, //
            0.0, 0.0, -ph.im, ph.re,
        ],
    );
    let a = &t * j * t.clone().try_inverse().unwrap();
    let analysis = analyze_model(
        &model("longitudinal", &["u", "w", "q", "theta"], a),
        100.0,
        9.81,
    )
    .unwrap();
    assert!(analysis.identified);
    for (name, lambda, v) in [("short_period", sp, v_sp), ("phugoid", ph, v_ph)] {
        let m = analysis
            .mode(name)
            .unwrap_or_else(|| panic!("{analysis:?}"));
        assert!(
            (m.eigenvalue - lambda).norm() < 1e-10,
            "{name}: {}",
            m.eigenvalue
        );
        assert_eq!(m.shape_reference, "theta");
        for (k, state) in ["u", "w", "q", "theta"].iter().enumerate() {
            assert!(
                (shape(m, state) - v[k]).norm() < 1e-8 * v[k].norm().max(1.0),
                "{name} {state}: {} vs {}",
                shape(m, state),
                v[k]
            );
        }
    }
}

/// Etkin & Reid's published roots (docs/aircraft-data.md, 747 at 40 000 ft, M 0.8).
const ETKIN_ROOTS: [(&str, &str, f64, f64); 5] = [
    ("longitudinal", "short_period", -0.3719, 0.8875),
    ("longitudinal", "phugoid", -0.003289, 0.06723),
    ("lateral", "roll", -0.5633, 0.0),
    ("lateral", "dutch_roll", -0.03313, 0.9470),
    ("lateral", "spiral", -0.007289, 0.0),
];

#[test]
fn the_747_derivatives_file_has_etkin_and_reids_modes() {
    let d = file::parse(ETKIN_747, "etkin747.toml").unwrap();
    let analyses = analyze_derivatives(&d).unwrap();
    assert_eq!(analyses.len(), 4);
    for a in &analyses {
        assert!(a.identified, "{}: {:?}", a.model, a.notes);
        assert!(
            a.modes.iter().all(|m| !m.near_defective && !m.split),
            "{a:?}"
        );
    }
    // Both forms of each model have the same modes under the same names.
    for (model, alt) in [
        ("longitudinal", "longitudinal_alpha"),
        ("lateral", "lateral_beta"),
    ] {
        let (a, b) = (
            analyses.iter().find(|x| x.model == model).unwrap(),
            analyses.iter().find(|x| x.model == alt).unwrap(),
        );
        for m in &a.modes {
            let n = b.mode(&m.name).unwrap();
            assert!((m.eigenvalue - n.eigenvalue).norm() < 1e-9 * m.eigenvalue.norm());
        }
    }
    for (model, name, re, im) in ETKIN_ROOTS {
        let analysis = analyses.iter().find(|a| a.model == model).unwrap();
        let m = analysis.mode(name).unwrap();
        let got = m.eigenvalue;
        // 0.5 % on the real part and on the imaginary part.
        assert!(
            close(got.re, re, 5e-3) && (im == 0.0 && got.im == 0.0 || close(got.im, im, 5e-3)),
            "{name}: {got} vs published {re} + {im}i"
        );
        eprintln!(
            "747 {name}: {:.6} {:+.6}i, published {re} {im:+}i: errors {:.3} % re, {:.3} % im",
            got.re,
            got.im,
            100.0 * (got.re - re).abs() / re.abs(),
            if im == 0.0 {
                0.0
            } else {
                100.0 * (got.im - im).abs() / im
            }
        );
        let reference = if model == "longitudinal" {
            "theta"
        } else {
            "phi"
        };
        assert_eq!(m.shape_reference, reference);
        let r = shape(m, reference);
        assert!((r - Complex::new(1.0, 0.0)).norm() < 1e-12);
    }
    // Published periods and times to half (to the figures printed).
    let lon = analyses.iter().find(|a| a.model == "longitudinal").unwrap();
    let lat = analyses.iter().find(|a| a.model == "lateral").unwrap();
    for (m, period, half) in [
        (lon.mode("short_period").unwrap(), Some(7.08), 1.86),
        (lon.mode("phugoid").unwrap(), Some(93.4), 211.0),
        (lat.mode("dutch_roll").unwrap(), Some(6.63), 20.9),
        (lat.mode("roll").unwrap(), None, 1.23),
        (lat.mode("spiral").unwrap(), None, 95.0),
    ] {
        if let Some(p) = period {
            assert!(
                close(m.period.unwrap(), p, 5e-3),
                "{}: {:?}",
                m.name,
                m.period
            );
        }
        assert!(
            close(m.time_to_half.unwrap(), half, 5e-3),
            "{}: {:?}",
            m.name,
            m.time_to_half
        );
    }
}

/// Each mode's base name with its number of oscillatory modes, sorted.
fn structure(a: &sixdof::modes::ModalAnalysis) -> Vec<(String, usize)> {
    let mut s: Vec<(String, usize)> = Vec::new();
    for m in &a.modes {
        let b = base(&m.name).to_string();
        match s.iter_mut().find(|(n, _)| *n == b) {
            Some(e) => e.1 += m.oscillatory as usize,
            None => s.push((b, m.oscillatory as usize)),
        }
    }
    s.sort();
    s
}

/// The names of an analysis with the `_real_N` suffix of split modes removed.
fn base(name: &str) -> &str {
    name.split("_real_").next().unwrap()
}

#[test]
fn every_built_in_aircraft_keeps_its_mode_names_across_a_speed_sweep() {
    let factors: Vec<f64> = (0..=20).map(|k| 0.6 + 0.05 * k as f64).collect();
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let mut previous: Option<(f64, f64, Vec<sixdof::modes::ModalAnalysis>)> = None;
        let mut analysed = 0;
        for &f in &factors {
            let speed = aircraft.reference.speed * f;
            let spec = TrimSpec {
                altitude: aircraft.reference.altitude,
                airspeed: speed,
                condition: Condition::WingsLevel { gamma: 0.0 },
            };
            let point = match trim(&aircraft, &spec) {
                Ok(p) => p,
                Err(e) => {
                    eprintln!("{name} at {speed:.1} m/s: skipped, the trim fails: {e}");
                    previous = None;
                    continue;
                }
            };
            let lin = linearize(&aircraft, &point, Axes::Stability);
            let analyses = analyze(&lin).unwrap();
            analysed += 1;
            for a in &analyses {
                assert!(a.identified, "{name} {speed:.1} {}: {:?}", a.model, a.notes);
                let names: Vec<&str> = a.modes.iter().map(|m| base(&m.name)).collect();
                let mut expected: Vec<&str> = match a.model.as_str() {
                    "longitudinal" | "longitudinal_alpha" => vec!["short_period", "phugoid"],
                    "lateral" | "lateral_beta" => vec!["dutch_roll", "roll", "spiral"],
                    _ => vec![
                        "short_period",
                        "phugoid",
                        "height",
                        "dutch_roll",
                        "roll",
                        "spiral",
                        "heading",
                        "position_north",
                        "position_east",
                    ],
                };
                if a.model == "full" && !aircraft.internal_states().is_empty() {
                    expected.push("engine");
                }
                // A coupled roll-spiral pair stands for both.
                if names.contains(&"roll_spiral") {
                    expected.retain(|n| *n != "roll" && *n != "spiral");
                    expected.push("roll_spiral");
                }
                for e in &expected {
                    assert!(
                        names.contains(e),
                        "{name} {speed:.1} {}: no {e} in {names:?}",
                        a.model
                    );
                }
                assert_eq!(
                    names.iter().filter(|n| !expected.contains(n)).count(),
                    0,
                    "{name} {speed:.1} {}: {names:?}",
                    a.model
                );
            }
            let alpha = point.outputs.alpha;
            // The F-16s' tables are piecewise linear in alpha with breakpoints every 5 deg
            // (docs/f16.md, docs/daveml.md): across one the derivatives, and so the roots,
            // jump.
            let crossed = |alpha0: f64| {
                (name == "f16" || name == "f16-nesc")
                    && (alpha0 / (5.0 * DEGREE)).floor() != (alpha / (5.0 * DEGREE)).floor()
            };
            if let Some((v0, alpha0, _)) = &previous {
                if crossed(*alpha0) {
                    eprintln!(
                        "{name}: not compared between {v0:.1} and {speed:.1} m/s: the trim alpha \
                         crosses a table breakpoint ({:.2} to {:.2} deg)",
                        alpha0.to_degrees(),
                        alpha.to_degrees()
                    );
                    previous = None;
                }
            }
            if let Some((v0, _, before)) = &previous {
                for (a0, a1) in before.iter().zip(&analyses) {
                    // Where a mode's roots split or join, the roots reorganise and names
                    // may move between them; elsewhere every root keeps its name.
                    if structure(a0) != structure(a1) {
                        eprintln!(
                            "{name} {}: roots split or join between {v0:.1} and {speed:.1} m/s: \
                             {:?} -> {:?}",
                            a0.model,
                            structure(a0),
                            structure(a1)
                        );
                        continue;
                    }
                    // The neutral navigation modes (all at zero) are checked by name above.
                    // Successors: the roots at the next speed, paired nearest first (a slow
                    // root that moves fast may pass near another's old place).
                    let moving = |a: &sixdof::modes::ModalAnalysis| -> Vec<(String, Complex)> {
                        a.modes
                            .iter()
                            .filter(|m| m.eigenvalue.norm() > 0.0)
                            .map(|m| (m.name.clone(), m.eigenvalue))
                            .collect()
                    };
                    let (r0, r1) = (moving(a0), moving(a1));
                    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
                    for (i, (_, l0)) in r0.iter().enumerate() {
                        for (j, (_, l1)) in r1.iter().enumerate() {
                            pairs.push(((l0 - l1).norm(), i, j));
                        }
                    }
                    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
                    let (mut used0, mut used1) = (vec![false; r0.len()], vec![false; r1.len()]);
                    for (_, i, j) in pairs {
                        if used0[i] || used1[j] {
                            continue;
                        }
                        (used0[i], used1[j]) = (true, true);
                        let ((n0, l0), (n1, l1)) = (&r0[i], &r1[j]);
                        assert!(
                            base(n1) == base(n0),
                            "{name} {}: {n0} at {v0:.1} m/s ({l0}) became {n1} at {speed:.1} m/s ({l1})",
                            a0.model
                        );
                    }
                }
            }
            previous = Some((speed, alpha, analyses));
        }
        assert!(analysed >= 5, "{name}: only {analysed} speeds trimmed");
    }
}

#[test]
fn the_full_models_navigation_modes_are_neutral_and_the_heading_is_defective() {
    // psi drives east (east' = u0 psi): a Jordan block, so heading and cross-track
    // position share one eigenvector and the heading gets the chain's direction.
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let spec = TrimSpec {
            altitude: aircraft.reference.altitude,
            airspeed: aircraft.reference.speed,
            condition: Condition::WingsLevel { gamma: 0.0 },
        };
        let point = trim(&aircraft, &spec).unwrap();
        let lin = linearize(&aircraft, &point, Axes::Stability);
        let full = analyze(&lin).unwrap().pop().unwrap();
        for (mode, state, defective) in [
            ("heading", "psi", true),
            ("position_east", "east", true),
            ("position_north", "north", false),
        ] {
            let m = full.mode(mode).unwrap();
            assert_eq!(m.eigenvalue, Complex::new(0.0, 0.0), "{name} {mode}");
            assert!(m.time_to_half.is_none() && m.time_to_double.is_none());
            assert_eq!(m.shape_reference, state, "{name} {mode}");
            assert_eq!(m.near_defective, defective, "{name} {mode}");
        }
        // The rigid-body modes are resolved.
        for m in full.modes.iter().filter(|m| m.eigenvalue.norm() > 0.0) {
            assert!(!m.near_defective, "{name} {}", m.name);
            assert!(m
                .shape
                .iter()
                .all(|c| c.magnitude.is_finite() && c.phase.is_finite()));
        }
    }
}

#[test]
fn the_literal_approximations_are_the_textbook_formulas_beside_the_exact_roots() {
    let d = file::parse(ETKIN_747, "etkin747.toml").unwrap();
    let analyses = analyze_derivatives(&d).unwrap();
    let exact: Vec<Mode> = analyses
        .iter()
        .filter(|a| a.model == "longitudinal" || a.model == "lateral")
        .flat_map(|a| a.modes.clone())
        .collect();
    let approx = approximations(&d, &exact);
    // By hand from the file's numbers (Nelson 1998, 4.4 and 5.3; McRuer et al. 1973).
    let (u0, g) = (235.9, 9.81);
    let (x_u, x_w, z_u, z_w) = (-6.8665e-3, 1.3944e-2, -8.9898e-2, -3.1283e-1);
    let (m_u, m_w, m_q, m_wdot) = (3.5479e-4, -3.4811e-3, -3.3875e-1, -3.7906e-4);
    let (z_a, m_a, m_ad, x_a) = (u0 * z_w, u0 * m_w, u0 * m_wdot, u0 * x_w);
    let roots = |b: f64, c: f64| {
        let disc = b * b - 4.0 * c;
        assert!(disc < 0.0);
        Complex::new(-b / 2.0, (-disc).sqrt() / 2.0)
    };
    let sp = roots(-(z_a / u0 + m_q + m_ad), z_a * m_q / u0 - m_a);
    let lanchester = roots(-x_u, -g * z_u / u0);
    let den = z_a * m_q - u0 * m_a;
    let c_alpha = (u0 * m_u - z_u * m_q) / den;
    let c_theta = (m_a * z_u - z_a * m_u) / den;
    let phugoid_m_u = roots(-(x_u + x_a * c_alpha), g * c_theta);
    let (ixx, izz, ixz) = (2.47e7, 6.73e7, -2.12e6);
    let k = 1.0 - ixz * ixz / (ixx * izz);
    let lp = |l: f64, n: f64| (l + ixz / ixx * n) / k;
    let np = |l: f64, n: f64| (n + ixz / izz * l) / k;
    let (y_v, l_v, l_p, l_r, n_v, n_p, n_r) = (
        -5.5775e-2, -1.2397e-2, -4.3563e-1, 4.0182e-1, 3.1664e-3, -1.9762e-2, -1.3275e-1,
    );
    let (lb, lpp, lrp) = (u0 * lp(l_v, n_v), lp(l_p, n_p), lp(l_r, n_r));
    let (nb, npp, nrp) = (u0 * np(l_v, n_v), np(l_p, n_p), np(l_r, n_r));
    let yb = u0 * y_v;
    let roll = Complex::new(lpp, 0.0);
    // McRuer, Ashkenas & Graham (1973): the spiral root of the roll-spiral quartic's
    // low-frequency factor.
    let spiral = Complex::new(
        -(g / u0) * (lb * nrp - lrp * nb) / (lb * npp - lpp * nb),
        0.0,
    );
    let dutch = roots(-(yb / u0 + nrp), (yb * nrp + u0 * nb) / u0);
    for (name, want, published) in [
        ("short_period", sp, Complex::new(-0.3719, 0.8875)),
        (
            "phugoid_lanchester",
            lanchester,
            Complex::new(-0.003289, 0.06723),
        ),
        ("phugoid_m_u", phugoid_m_u, Complex::new(-0.003289, 0.06723)),
        ("roll", roll, Complex::new(-0.5633, 0.0)),
        ("spiral", spiral, Complex::new(-0.007289, 0.0)),
        ("dutch_roll_2dof", dutch, Complex::new(-0.03313, 0.9470)),
    ] {
        let a = approx.iter().find(|a| a.name == name).unwrap();
        assert_eq!(a.roots.len(), 1, "{name}");
        let r = &a.roots[0];
        assert!(
            (r.eigenvalue - want).norm() < 1e-12 * want.norm(),
            "{name}: {} vs {want}",
            r.eigenvalue
        );
        let e = r.exact.unwrap();
        assert!(
            (e - published).norm() < 5e-3 * published.norm(),
            "{name}: exact {e}"
        );
        let error = (want - e).norm() / e.norm();
        assert!((r.relative_error.unwrap() - error).abs() < 1e-12, "{name}");
        eprintln!(
            "747 {name}: {:.5} {:+.5}i vs exact {:.5} {:+.5}i: {:.2} % ({:.2} % from the published root)",
            want.re,
            want.im,
            e.re,
            e.im,
            100.0 * error,
            100.0 * (want - published).norm() / published.norm()
        );
    }
    // The 3-DOF Dutch roll is the [beta, p, r] block's pair, closer than the 2-DOF form.
    let three = approx.iter().find(|a| a.name == "dutch_roll_3dof").unwrap();
    let two = approx.iter().find(|a| a.name == "dutch_roll_2dof").unwrap();
    assert!(three.roots[0].relative_error.unwrap() < two.roots[0].relative_error.unwrap());
    // The M_u form improves on Lanchester's for this aircraft (M_u > 0 at M 0.8).
    let err = |n: &str| {
        approx.iter().find(|a| a.name == n).unwrap().roots[0]
            .relative_error
            .unwrap()
    };
    assert!(err("phugoid_m_u") < err("phugoid_lanchester"));
    // Without exact modes there is nothing to compare with.
    assert!(approximations(&d, &[])
        .iter()
        .all(|a| a.roots.iter().all(|r| r.exact.is_none())));
    // n/alpha = -u0 Z_w / g.
    assert!(close(n_per_alpha(&d), 235.9 * 3.1283e-1 / 9.81, 1e-12));
}

/// A mode for the handling-qualities tests: a pair of damping `zeta` and frequency `wn`
/// (two real roots where `zeta >= 1`), or a real root.
fn pair(kind: ModeKind, zeta: f64, wn: f64) -> Vec<Mode> {
    let name = kind_name(kind);
    if zeta < 1.0 {
        vec![mode(
            kind,
            name,
            Complex::new(-zeta * wn, wn * (1.0 - zeta * zeta).sqrt()),
        )]
    } else {
        let r = wn * (zeta * zeta - 1.0).sqrt();
        vec![
            mode(
                kind,
                &format!("{name}_real_1"),
                Complex::new(-zeta * wn - r, 0.0),
            ),
            mode(
                kind,
                &format!("{name}_real_2"),
                Complex::new(-zeta * wn + r, 0.0),
            ),
        ]
    }
}

fn kind_name(kind: ModeKind) -> &'static str {
    kind.name()
}

fn mode(kind: ModeKind, name: &str, eigenvalue: Complex) -> Mode {
    let oscillatory = eigenvalue.im > 0.0;
    let sigma = eigenvalue.re;
    Mode {
        name: name.into(),
        kind,
        model: "test".into(),
        eigenvalue,
        oscillatory,
        split: !oscillatory && name.contains("_real_"),
        natural_frequency: oscillatory.then(|| eigenvalue.norm()),
        damping_ratio: oscillatory.then(|| -sigma / eigenvalue.norm()),
        damped_frequency: oscillatory.then_some(eigenvalue.im),
        period: oscillatory.then(|| 2.0 * PI / eigenvalue.im),
        time_constant: (!oscillatory && sigma != 0.0).then(|| 1.0 / sigma.abs()),
        time_to_half: (sigma < 0.0).then(|| LN_2 / -sigma),
        time_to_double: (sigma > 0.0).then(|| LN_2 / sigma),
        cycles_to_half: None,
        cycles_to_double: None,
        shape: vec![],
        shape_reference: "theta".into(),
        near_defective: false,
    }
}

fn level_of(
    modes: &[Mode],
    n_alpha: f64,
    class: AircraftClass,
    category: Category,
    criterion: &str,
) -> Level {
    let hq = evaluate(modes, n_alpha, class, category);
    hq.criteria
        .iter()
        .find(|c| c.name == criterion)
        .unwrap_or_else(|| panic!("no {criterion} in {hq:?}"))
        .level
}

/// Values on either side of a boundary and the Levels there.
fn either_side(boundary: f64, below: Level, above: Level, check: impl Fn(f64) -> Level) {
    let e = 1e-3 * boundary.abs().max(1e-3);
    assert_eq!(check(boundary - e), below, "just below {boundary}");
    assert_eq!(check(boundary + e), above, "just above {boundary}");
}

use Level::{One, Three, Two, WorseThanThree as Worse};

#[test]
fn short_period_boundaries_of_mil_f_8785c() {
    use AircraftClass::*;
    use Category::*;
    // Table IV damping (CAP kept at 1, in every Level 1 band).
    for (category, bounds) in [
        (
            A,
            [
                (0.15, Worse, Three),
                (0.25, Three, Two),
                (0.35, Two, One),
                (1.30, One, Two),
                (2.00, Two, Three),
            ],
        ),
        (
            C,
            [
                (0.15, Worse, Three),
                (0.25, Three, Two),
                (0.35, Two, One),
                (1.30, One, Two),
                (2.00, Two, Three),
            ],
        ),
        (
            B,
            [
                (0.15, Worse, Three),
                (0.20, Three, Two),
                (0.30, Two, One),
                (2.00, One, Three),
                (2.00, One, Three),
            ],
        ),
    ] {
        for (b, below, above) in bounds {
            either_side(b, below, above, |z| {
                level_of(
                    &pair(ModeKind::ShortPeriod, z, 3.0),
                    9.0,
                    IV,
                    category,
                    "short_period_damping",
                )
            });
        }
    }
    // CAP bounds (zeta 0.5, n/alpha 10 g/rad, so CAP = omega^2 / 10).
    for (category, bounds) in [
        (
            A,
            [
                (0.16, Worse, Two),
                (0.28, Two, One),
                (3.6, One, Two),
                (10.0, Two, Three),
            ],
        ),
        (
            B,
            [
                (0.038, Worse, Two),
                (0.085, Two, One),
                (3.6, One, Two),
                (10.0, Two, Three),
            ],
        ),
        (
            C,
            [
                (0.096, Worse, Two),
                (0.16, Two, One),
                (3.6, One, Two),
                (10.0, Two, Three),
            ],
        ),
    ] {
        for (b, below, above) in bounds {
            either_side(b, below, above, |cap| {
                level_of(
                    &pair(ModeKind::ShortPeriod, 0.5, (10.0 * cap).sqrt()),
                    10.0,
                    IV,
                    category,
                    "short_period_cap",
                )
            });
        }
    }
    // Frequency floors: Category A 1.0 / 0.6; Category C 0.87 / 0.6 (IV), 0.7 / 0.4 (III).
    for (class, category, l1, l2) in [
        (IV, A, 1.0, 0.6),
        (IV, C, 0.87, 0.6),
        (III, C, 0.7, 0.4),
        (IIL, C, 0.7, 0.4),
        (IIC, C, 0.87, 0.6),
    ] {
        let check = |w: f64| {
            level_of(
                &pair(ModeKind::ShortPeriod, 0.5, w),
                w * w,
                class,
                category,
                "short_period_frequency",
            )
        };
        either_side(l1, Two, One, check);
        either_side(l2, Three, Two, check);
    }
    // Category B has no floor; CAP comes from omega^2 / (n/alpha).
    let hq = evaluate(&pair(ModeKind::ShortPeriod, 0.5, 2.0), 8.0, IV, B);
    assert!(hq
        .criteria
        .iter()
        .all(|c| c.name != "short_period_frequency"));
    assert!(close(hq.cap.unwrap(), 0.5, 1e-12));
    // Margins: to the Level 1 edge inside, to the next better Level outside.
    let c = |z: f64| {
        evaluate(&pair(ModeKind::ShortPeriod, z, 3.0), 9.0, IV, A)
            .criteria
            .into_iter()
            .find(|c| c.name == "short_period_damping")
            .unwrap()
    };
    let inside = c(0.36);
    assert_eq!(
        (inside.level, inside.boundary, inside.boundary_level),
        (One, Some(0.35), Some(One))
    );
    assert!((inside.margin.unwrap() - 0.01).abs() < 1e-12);
    let outside = c(0.30);
    assert_eq!(
        (outside.level, outside.boundary, outside.boundary_level),
        (Two, Some(0.35), Some(One))
    );
    assert!((outside.margin.unwrap() + 0.05).abs() < 1e-12);
    // A divergent short period (static instability) has no damping: worse than Level 3.
    let divergent = vec![
        mode(
            ModeKind::ShortPeriod,
            "short_period_real_1",
            Complex::new(-2.0, 0.0),
        ),
        mode(
            ModeKind::ShortPeriod,
            "short_period_real_2",
            Complex::new(0.3, 0.0),
        ),
    ];
    let hq = evaluate(&divergent, 10.0, IV, A);
    let d = hq
        .criteria
        .iter()
        .find(|c| c.name == "short_period_damping")
        .unwrap();
    assert_eq!((d.level, d.value), (Worse, None));
    assert_eq!(hq.level(), Worse);
}

#[test]
fn phugoid_dutch_roll_roll_and_spiral_boundaries_of_mil_f_8785c() {
    use AircraftClass::*;
    use Category::*;
    // Phugoid (3.2.1.2): zeta 0.04, 0, and time to double 55 s (omega 0.1 rad/s).
    let ph = |z: f64| {
        level_of(
            &pair(ModeKind::Phugoid, z, 0.1),
            5.0,
            III,
            B,
            "phugoid_damping",
        )
    };
    either_side(0.04, Two, One, ph);
    either_side(0.0, Three, Two, ph);
    // T2 = ln 2 / (-zeta omega): 54 s is worse than Level 3, 56 s Level 3.
    assert_eq!(ph(-LN_2 / (56.0 * 0.1)), Three);
    assert_eq!(ph(-LN_2 / (54.0 * 0.1)), Worse);
    // A phugoid split with a divergent root: on its time to double.
    let split = vec![
        mode(ModeKind::Phugoid, "phugoid_real_1", Complex::new(-0.2, 0.0)),
        mode(
            ModeKind::Phugoid,
            "phugoid_real_2",
            Complex::new(LN_2 / 56.0, 0.0),
        ),
    ];
    assert_eq!(
        level_of(&split, 5.0, III, B, "phugoid_time_to_double"),
        Three
    );
    let faster = vec![
        split[0].clone(),
        mode(
            ModeKind::Phugoid,
            "phugoid_real_2",
            Complex::new(LN_2 / 54.0, 0.0),
        ),
    ];
    assert_eq!(
        level_of(&faster, 5.0, III, B, "phugoid_time_to_double"),
        Worse
    );

    // Dutch roll (Table VI): zeta, zeta omega, omega.
    for (class, category, z1, zw1, w1) in [
        (IV, A, 0.19, 0.35, 1.0),
        (III, A, 0.19, 0.35, 0.4),
        (I, B, 0.08, 0.15, 0.4),
        (IV, C, 0.08, 0.15, 1.0),
        (III, C, 0.08, 0.10, 0.4),
    ] {
        // zeta alone (omega 3: zeta omega well clear).
        let z = |z: f64| {
            level_of(
                &pair(ModeKind::DutchRoll, z, 3.0),
                5.0,
                class,
                category,
                "dutch_roll_damping",
            )
        };
        either_side(z1, Two, One, z);
        either_side(0.02, Three, Two, z);
        either_side(0.0, Worse, Three, z);
        // zeta omega alone (zeta 0.5).
        let zw = |x: f64| {
            level_of(
                &pair(ModeKind::DutchRoll, 0.5, 2.0 * x),
                5.0,
                class,
                category,
                "dutch_roll_zeta_omega",
            )
        };
        either_side(zw1, Two, One, zw);
        either_side(0.05, Three, Two, zw);
        // omega alone (zeta 0.6).
        let w = |w: f64| {
            level_of(
                &pair(ModeKind::DutchRoll, 0.6, w),
                5.0,
                class,
                category,
                "dutch_roll_frequency",
            )
        };
        if w1 > 0.4 {
            either_side(w1, Two, One, w);
        }
        either_side(0.4, Worse, if w1 > 0.4 { Two } else { One }, w);
    }

    // Roll mode (Table VII): maximum time constant.
    for (class, category, t1, t2) in [
        (IV, A, 1.0, 1.4),
        (I, A, 1.0, 1.4),
        (III, A, 1.4, 3.0),
        (IIL, B, 1.4, 3.0),
        (IV, B, 1.4, 3.0),
        (IIC, C, 1.0, 1.4),
        (IIL, C, 1.4, 3.0),
        (III, C, 1.4, 3.0),
    ] {
        let roll = |tau: f64| {
            let m = vec![mode(ModeKind::Roll, "roll", Complex::new(-1.0 / tau, 0.0))];
            level_of(&m, 5.0, class, category, "roll_time_constant")
        };
        either_side(t1, One, Two, roll);
        either_side(t2, Two, Three, roll);
        either_side(10.0, Three, Worse, roll);
    }
    let diverging = vec![mode(ModeKind::Roll, "roll", Complex::new(0.1, 0.0))];
    assert_eq!(
        level_of(&diverging, 5.0, IV, A, "roll_time_constant"),
        Worse
    );

    // Spiral (Table VIII): minimum time to double, Categories A and C 12 / 8 / 4, B 20.
    for (category, t1) in [(A, 12.0), (B, 20.0), (C, 12.0)] {
        let spiral = |t2: f64| {
            let m = vec![mode(
                ModeKind::Spiral,
                "spiral",
                Complex::new(LN_2 / t2, 0.0),
            )];
            level_of(&m, 5.0, III, category, "spiral_time_to_double")
        };
        either_side(t1, Two, One, spiral);
        either_side(8.0, Three, Two, spiral);
        either_side(4.0, Worse, Three, spiral);
    }
    let stable = vec![mode(ModeKind::Spiral, "spiral", Complex::new(-0.01, 0.0))];
    let hq = evaluate(&stable, 5.0, III, B);
    let c = hq
        .criteria
        .iter()
        .find(|c| c.name == "spiral_time_to_double")
        .unwrap();
    assert_eq!((c.level, c.value, c.margin), (One, None, None));

    // Coupled roll-spiral (3.3.1.4), Categories B and C: zeta omega 0.5 / 0.3 / 0.15.
    for category in [B, C] {
        let rs = |x: f64| {
            level_of(
                &pair(ModeKind::RollSpiral, 0.5, 2.0 * x),
                5.0,
                I,
                category,
                "roll_spiral_zeta_omega",
            )
        };
        either_side(0.5, Two, One, rs);
        either_side(0.3, Three, Two, rs);
        either_side(0.15, Worse, Three, rs);
    }
    let hq = evaluate(&pair(ModeKind::RollSpiral, 0.5, 1.0), 5.0, I, A);
    assert!(hq.criteria.is_empty() && !hq.notes.is_empty());
}

#[test]
fn the_747_in_cruise_is_rated_against_class_iii_category_b() {
    // Hand rating of the published roots: short period zeta = 0.3719 / |lambda| = 0.387,
    // Level 1 in Category B (0.30 - 2.00); Dutch roll zeta = 0.0350, Level 2 (below 0.08),
    // and zeta omega = 0.0331 rad/s, Level 3 (below 0.05), omega 0.948, Level 1 (>= 0.4);
    // roll tau = 1 / 0.5633 = 1.78 s, Level 2 (1.4 - 3.0); spiral convergent, Level 1;
    // phugoid zeta = 0.0489, Level 1.
    let d = file::parse(ETKIN_747, "etkin747.toml").unwrap();
    let analyses = analyze_derivatives(&d).unwrap();
    let modes: Vec<Mode> = analyses
        .iter()
        .filter(|a| a.model == "longitudinal" || a.model == "lateral")
        .flat_map(|a| a.modes.clone())
        .collect();
    let hq = evaluate(&modes, n_per_alpha(&d), AircraftClass::III, Category::B);
    let level = |n: &str| hq.criteria.iter().find(|c| c.name == n).unwrap().level;
    assert_eq!(level("short_period_damping"), One);
    assert_eq!(level("phugoid_damping"), One);
    assert_eq!(level("dutch_roll_damping"), Two);
    assert_eq!(level("roll_time_constant"), Two);
    assert_eq!(level("spiral_time_to_double"), One);
    assert_eq!(level("dutch_roll_zeta_omega"), Three);
    assert_eq!(level("dutch_roll_frequency"), One);
    assert_eq!(hq.level(), Three);
    // CAP = |lambda_sp|^2 / (n/alpha) = 0.9286 / 7.52 = 0.123: Level 1 in Category B.
    assert!(close(
        hq.cap.unwrap(),
        0.3719f64.hypot(0.8875).powi(2) / 7.5226,
        5e-3
    ));
    assert_eq!(level("short_period_cap"), One);
    // The built-in 747's file names its class.
    let b747 = builtin::get("b747").unwrap();
    assert_eq!(AircraftClass::of(&b747), Some(AircraftClass::III));
}
