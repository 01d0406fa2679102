//! The free response of a linear model started on one mode's eigenvector: the motion a
//! mode is, as a time history.
//!
//! With `x(0) = a0 Re(v)`, `v` the mode shape (SI, per unit of its reference state) and
//! `lambda` the eigenvalue, `x' = A x` has the solution `x(t) = a0 Re(v e^(lambda t))`:
//! the mode alone, decaying or growing at `Re(lambda)` and oscillating at `Im(lambda)`.
//! It is computed by stepping the exact discretization `x_(k+1) = exp(A dt) x_k`
//! ([`sixdof::response::discretize`]), independently of the eigen-decomposition.

use anyhow::Result;
use nalgebra::DVector;
use sixdof::lti::LinearModel;
use sixdof::modes::Mode;
use sixdof::response::discretize;

/// Samples in a response.
const STEPS: usize = 600;

/// The shortest and longest response, s.
const DURATION_LIMITS: (f64, f64) = (0.5, 600.0);

/// A free response from a mode's eigenvector.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeResponse {
    /// The state the start is scaled to (the shape's reference).
    pub reference: String,
    /// Its initial value, in its SI unit: 1 deg (in rad) for an angle, else 1.
    pub amplitude: f64,
    /// The unit of `amplitude`.
    pub amplitude_unit: String,
    /// Sample times, s.
    pub time: Vec<f64>,
    /// One series per state of the model, SI units.
    pub values: Vec<Vec<f64>>,
}

/// The time the response shows, s: three periods of an oscillatory mode, three time
/// constants of a real one, 60 s of a neutral one, within [`DURATION_LIMITS`].
pub fn duration(mode: &Mode) -> f64 {
    let t = mode
        .period
        .map(|p| 3.0 * p)
        .or(mode.time_constant.map(|tau| 3.0 * tau))
        .unwrap_or(60.0);
    t.clamp(DURATION_LIMITS.0, DURATION_LIMITS.1)
}

/// The free response of `model` from `x(0) = a0 Re(v)` (module docs), where `mode` is a
/// mode of `model`; [`STEPS`] steps over [`duration`].
pub fn free_response(model: &LinearModel, mode: &Mode) -> Result<FreeResponse> {
    let n = model.states.len();
    if mode.shape.len() != n
        || mode
            .shape
            .iter()
            .zip(&model.states)
            .any(|(c, s)| c.state != *s)
    {
        anyhow::bail!(
            "the mode {} is not a mode of the {} model",
            mode.name,
            model.name
        );
    }
    let reference = model.state_index(&mode.shape_reference).ok_or_else(|| {
        anyhow::anyhow!(
            "the {} model has no state {}",
            model.name,
            mode.shape_reference
        )
    })?;
    let unit = model.state_units[reference].clone();
    let amplitude = if unit == "rad" {
        1f64.to_radians()
    } else {
        1.0
    };
    let x0 = DVector::from_iterator(
        n,
        mode.shape
            .iter()
            .map(|c| amplitude * c.magnitude * c.phase.cos()),
    );
    let dt = duration(mode) / STEPS as f64;
    let step = discretize(model, dt)?;
    let zero = DVector::zeros(model.inputs.len());
    let mut time = Vec::with_capacity(STEPS + 1);
    let mut values = vec![Vec::with_capacity(STEPS + 1); n];
    let mut x = x0;
    for k in 0..=STEPS {
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            anyhow::bail!(
                "the free response of the {} mode left the range of numbers in {} at {:.3} s",
                mode.name,
                model.states[i],
                k as f64 * dt
            );
        }
        time.push(k as f64 * dt);
        for (series, v) in values.iter_mut().zip(x.iter()) {
            series.push(*v);
        }
        x = step.step(&x, &zero);
    }
    Ok(FreeResponse {
        reference: mode.shape_reference.clone(),
        amplitude,
        amplitude_unit: unit,
        time,
        values,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use sixdof::aircraft::builtin;
    use sixdof::analysis::{analyze_point, AnalysisOptions};
    use sixdof::lti::Complex;
    use sixdof::trim::{trim, Condition, TrimSpec};

    /// `a0 Re(v e^(lambda t))` from the mode's eigenvalue and shape.
    fn analytic(mode: &Mode, amplitude: f64, state: usize, t: f64) -> f64 {
        let c = &mode.shape[state];
        let v = Complex::from_polar(c.magnitude, c.phase);
        amplitude * (v * (mode.eigenvalue * t).exp()).re
    }

    /// Every decoupled mode of the Navion and the B747: the stepped matrix exponential
    /// against the eigen-decomposition's solution, at every sample.
    #[test]
    fn stepping_the_model_from_a_mode_shape_gives_that_mode_alone() {
        for name in ["navion", "b747"] {
            let aircraft = builtin::get(name).unwrap();
            let spec = TrimSpec {
                altitude: aircraft.reference.altitude,
                airspeed: aircraft.reference.speed,
                condition: Condition::WingsLevel { gamma: 0.0 },
            };
            let point = trim(&aircraft, &spec).unwrap();
            let analysis = analyze_point(&aircraft, &point, &AnalysisOptions::default());
            let lin = &analysis.linearization;
            let mut checked = 0;
            for model in [&lin.models.longitudinal, &lin.models.lateral] {
                let modes = analysis.model_modes(&model.name).unwrap();
                for mode in &modes.modes {
                    let r = free_response(model, mode).unwrap();
                    let peak = (0..model.states.len())
                        .flat_map(|i| r.time.iter().map(move |&t| (i, t)))
                        .map(|(i, t)| analytic(mode, r.amplitude, i, t).abs())
                        .fold(0.0, f64::max);
                    for (i, series) in r.values.iter().enumerate() {
                        for (k, &t) in r.time.iter().enumerate() {
                            let want = analytic(mode, r.amplitude, i, t);
                            assert!(
                                (series[k] - want).abs() <= 1e-6 * peak,
                                "{name} {} {}: {} against {want} at {t} s",
                                mode.name,
                                model.states[i],
                                series[k]
                            );
                        }
                    }
                    // The reference state starts at the amplitude: 1 deg of theta or phi.
                    let reference = model.state_index(&r.reference).unwrap();
                    assert!((r.values[reference][0] - 1f64.to_radians()).abs() < 1e-12);
                    checked += 1;
                }
            }
            assert!(checked >= 5, "{name}: {checked} modes");
        }
    }

    /// An oscillatory mode's reference state, one period on, is `e^(sigma T)` of where
    /// it started (hand formula from the eigenvalue alone: the phase has come round).
    #[test]
    fn one_period_on_the_reference_has_decayed_by_the_real_part() {
        let aircraft = builtin::get("navion").unwrap();
        let spec = TrimSpec {
            altitude: aircraft.reference.altitude,
            airspeed: aircraft.reference.speed,
            condition: Condition::WingsLevel { gamma: 0.0 },
        };
        let point = trim(&aircraft, &spec).unwrap();
        let analysis = analyze_point(&aircraft, &point, &AnalysisOptions::default());
        let model = &analysis.linearization.models.longitudinal;
        let mode = analysis
            .model_modes("longitudinal")
            .unwrap()
            .mode("short_period")
            .unwrap();
        let r = free_response(model, mode).unwrap();
        // Three periods in STEPS samples: one period is STEPS / 3 samples on.
        let theta = &r.values[model.state_index("theta").unwrap()];
        let period = mode.period.unwrap();
        let ratio = theta[STEPS / 3] / theta[0];
        let want = (mode.eigenvalue.re * period).exp();
        assert!(want < 0.5, "the short period decays: {want}");
        assert!((ratio - want).abs() < 1e-9, "{ratio} against {want}");
    }

    #[test]
    fn durations_follow_the_mode() {
        let aircraft = builtin::get("navion").unwrap();
        let spec = TrimSpec {
            altitude: aircraft.reference.altitude,
            airspeed: aircraft.reference.speed,
            condition: Condition::WingsLevel { gamma: 0.0 },
        };
        let point = trim(&aircraft, &spec).unwrap();
        let analysis = analyze_point(&aircraft, &point, &AnalysisOptions::default());
        let lateral = analysis.model_modes("lateral").unwrap();
        let roll = lateral.mode("roll").unwrap();
        let dutch = lateral.mode("dutch_roll").unwrap();
        assert_eq!(
            duration(roll),
            (3.0 * roll.time_constant.unwrap()).max(DURATION_LIMITS.0)
        );
        assert!((duration(dutch) - 3.0 * dutch.period.unwrap()).abs() < 1e-12);
    }
}
