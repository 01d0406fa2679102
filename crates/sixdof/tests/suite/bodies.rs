//! Test bodies: aircraft whose loads are known exactly.

use sixdof::aircraft::{
    Aerodynamics, Aircraft, ControlSet, DerivativeAerodynamics, Environment, Geometry,
    MassProperties, Propulsion, ReferenceCondition, Thrust,
};

/// A rigid body with no aerodynamics and no engine.
pub fn inert_body(mass: MassProperties, gravity: f64) -> Aircraft {
    Aircraft {
        name: "body".into(),
        source: "test".into(),
        description: String::new(),
        mass,
        geometry: Geometry {
            wing_area: 1.0,
            span: 1.0,
            chord: 1.0,
        },
        aerodynamics: Aerodynamics::Derivatives(DerivativeAerodynamics {
            reference_speed: 1.0,
            alpha_range: [-1.0, 1.0],
            ..Default::default()
        }),
        propulsion: Propulsion::None,
        controls: ControlSet::standard([-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0], [0.0, 1.0]),
        environment: Environment {
            gravity,
            ..Environment::default()
        },
        reference: ReferenceCondition {
            altitude: 1000.0,
            speed: 50.0,
            alpha: None,
            lift_coefficient: None,
        },
        class: None,
        adjustment: Default::default(),
    }
}

/// The tumbling body of the conservation tests: Ixz and a rotor make the equations couple.
pub fn tumbling_mass() -> MassProperties {
    MassProperties {
        mass: 1000.0,
        ixx: 1200.0,
        iyy: 3000.0,
        izz: 3800.0,
        ixz: 150.0,
        rotor_momentum: [20.0, 0.0, 0.0],
    }
}

/// A body pushed by a constant force off its CG: thrust `5000 N` along
/// `(0.8, 0.36, -0.48)` applied at `(1.5, -0.4, 0.3)` m, with full throttle.
pub fn pushed_body() -> Aircraft {
    let mut body = inert_body(tumbling_mass(), sixdof::units::STANDARD_GRAVITY);
    body.propulsion = Propulsion::Thrust(Thrust {
        max_thrust: 5000.0,
        density_exponent: 0.0,
        speed_exponent: 0.0,
        reference_speed: 1.0,
        sea_level_density: 1.225,
        position: [1.5, -0.4, 0.3],
        direction: [0.8, 0.36, -0.48],
    });
    body
}
