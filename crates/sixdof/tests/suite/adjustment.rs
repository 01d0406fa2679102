//! A displaced CG and factors on the aerodynamic coefficients ([`LoadAdjustment`]): the
//! CG at the neutral point leaves no static stability, a factor on Cm scales every
//! pitching-moment derivative, factors on the forces of a glider move its trim speed by
//! their square root and leave its attitude.

use sixdof::aircraft::{builtin, Aerodynamics, Aircraft, Propulsion};
use sixdof::linearize::DimensionalDerivatives;
use sixdof::trim::{trim, Condition, TrimPoint, TrimSpec};

fn level(aircraft: &Aircraft, airspeed: f64) -> TrimPoint {
    let spec = TrimSpec {
        altitude: 1000.0,
        airspeed,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    trim(aircraft, &spec).unwrap()
}

fn m_w(aircraft: &Aircraft) -> f64 {
    let point = level(aircraft, 55.0);
    DimensionalDerivatives::of_aircraft(aircraft, &point).m_w
}

#[test]
fn a_cg_at_the_neutral_point_leaves_no_static_stability() {
    // Etkin & Reid 2.4: the stick-fixed neutral point lies -Cm_alpha / CL_alpha chords aft of
    // the CG. With the CG there, M_w is left with only the drag's small part of the
    // body-axis normal-force slope: -dCZ/dalpha = CL_alpha + CD (small alpha), so
    // Cm_alpha' = Cm_alpha (1 - (CL_alpha + CD)/CL_alpha) = -Cm_alpha CD / CL_alpha.
    let navion = builtin::get("navion").unwrap();
    let Aerodynamics::Derivatives(d) = &navion.aerodynamics else {
        unreachable!("the Navion is a derivative aircraft")
    };
    let margin = -d.pitch.alpha / d.lift.alpha;
    let chord = navion.geometry.chord;
    let stable = m_w(&navion);
    assert!(
        stable < 0.0,
        "the Navion is statically stable: M_w = {stable}"
    );
    let mut neutral = navion.clone();
    neutral.adjustment.cg_offset[0] = -margin * chord;
    let left = m_w(&neutral) / stable;
    let drag_part = d.drag.zero / d.lift.alpha;
    assert!(
        (left + drag_part).abs() < 0.01,
        "M_w at the neutral point is {left} of the Navion's, expected about -{drag_part}"
    );
    // A tenth of the chord further aft it is unstable.
    let mut aft = navion.clone();
    aft.adjustment.cg_offset[0] = -(margin + 0.1) * chord;
    assert!(m_w(&aft) > 0.0);
    // A CG moved forward by the same chord fraction doubles the margin: M_w roughly
    // doubles (the lift slope carries it).
    let mut forward = navion.clone();
    forward.adjustment.cg_offset[0] = margin * chord;
    let ratio = m_w(&forward) / stable;
    assert!((ratio - (2.0 + drag_part)).abs() < 0.02, "{ratio}");
}

#[test]
fn a_factor_on_cm_scales_every_pitching_moment_derivative() {
    // The Navion's Cm is 0 at its trim (no Cm0, elevator almost 0), so a factor on Cm
    // leaves the trim and multiplies M_u, M_w, M_wdot and M_q by itself.
    let navion = builtin::get("navion").unwrap();
    let mut scaled = navion.clone();
    scaled.adjustment.coefficient_factors[4] = 1.3;
    let (a, b) = (level(&navion, 55.0), level(&scaled, 55.0));
    assert!((a.outputs.alpha - b.outputs.alpha).abs() < 1e-12);
    assert!((a.controls.elevator - b.controls.elevator).abs() < 1e-12);
    let da = DimensionalDerivatives::of_aircraft(&navion, &a);
    let db = DimensionalDerivatives::of_aircraft(&scaled, &b);
    for (name, x, y) in [
        ("m_w", da.m_w, db.m_w),
        ("m_wdot", da.m_wdot, db.m_wdot),
        ("m_q", da.m_q, db.m_q),
    ] {
        assert!(x != 0.0, "{name} of the Navion is not 0");
        assert!((y / x - 1.3).abs() < 1e-9, "{name}: {y} / {x}");
    }
    // The force derivatives stay.
    assert!((db.z_w / da.z_w - 1.0).abs() < 1e-9);
}

#[test]
fn factors_on_the_forces_move_a_gliders_speed_and_leave_its_attitude() {
    // A glider without speed derivatives: with every force coefficient times k, the same
    // alpha, elevator and glide angle hold at the airspeed V / sqrt(k), where q S k CF is
    // the weight's share again and Cm(alpha, elevator) = 0 is unchanged.
    let mut glider = builtin::get("navion").unwrap();
    glider.propulsion = Propulsion::None;
    let k = 1.21;
    let mut heavy = glider.clone();
    heavy.adjustment.coefficient_factors[..3].copy_from_slice(&[k; 3]);
    let a = level(&glider, 50.0);
    let b = level(&heavy, 50.0 / k.sqrt());
    assert!((a.outputs.alpha - b.outputs.alpha).abs() < 1e-9);
    assert!((a.controls.elevator - b.controls.elevator).abs() < 1e-9);
    assert!((a.flight_path_angle - b.flight_path_angle).abs() < 1e-9);
    assert!(a.flight_path_angle < -0.01, "it glides");
    // At the glider's own speed it needs less lift coefficient: a smaller alpha.
    assert!(level(&heavy, 50.0).outputs.alpha < a.outputs.alpha);
}
