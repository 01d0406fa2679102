//! Continuous turbulence flown by the simulator: the filters' output has the model's
//! variance and spectrum, enters the air-relative velocity with the sign of a wind, and is
//! the same for the same seed at any step.

use std::f64::consts::PI;

use sixdof::aircraft::builtin;
use sixdof::simulate::{default_ground, simulate_in, Method, Options, TimeHistory};
use sixdof::trim::{trim, Condition, TrimSpec};
use sixdof::world::turbulence::NOISE_INTERVAL;
use sixdof::world::{Intensity, Turbulence, TurbulenceModel};

/// The b747 trimmed level at 40 000 ft (above 2000 ft: L = 1750 ft Dryden, 2500 ft von
/// Karman; T = L / V about 2.3 s and 3.2 s at 236 m/s) in turbulence for `seconds`.
fn fly(turbulence: Turbulence, seconds: f64, dt: f64) -> TimeHistory {
    let aircraft = builtin::get("b747").unwrap();
    let spec = TrimSpec {
        altitude: aircraft.reference.altitude,
        airspeed: aircraft.reference.speed,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    let point = trim(&aircraft, &spec).unwrap();
    let world = aircraft.world().with_turbulence(turbulence);
    let options = Options {
        duration: seconds,
        dt,
        method: Method::Rk4,
        inputs: vec![],
    };
    let history = simulate_in(
        &aircraft,
        &world,
        &point.state,
        &point.controls,
        &options,
        default_ground(point.state.altitude),
    )
    .unwrap();
    assert!(history.stop.is_none(), "{:?}", history.stop);
    assert_eq!(history.turbulence.len(), history.samples.len());
    history
}

const SIGMA: f64 = 2.0;

fn turbulence(model: TurbulenceModel, seed: u64) -> Turbulence {
    Turbulence::new(model, Intensity::Sigma(SIGMA), seed).unwrap()
}

/// `int_0^inf Phi(omega)^2 d omega` of one axis by the trapezoidal rule on a log grid.
fn spectrum_squared_integral(t: &Turbulence, axis: usize, airspeed: f64, altitude: f64) -> f64 {
    let grid: Vec<f64> = (0..=4000)
        .map(|i| 10f64.powf(-5.0 + 8.0 * i as f64 / 4000.0))
        .collect();
    grid.windows(2)
        .map(|w| {
            let f = |omega: f64| t.spectrum(axis, omega, airspeed, altitude).powi(2);
            0.5 * (f(w[0]) + f(w[1])) * (w[1] - w[0])
        })
        .sum()
}

/// One axis of the turbulence after the first `skip` samples.
fn series(history: &TimeHistory, axis: usize, skip: usize) -> Vec<f64> {
    history.turbulence[skip..].iter().map(|g| g[axis]).collect()
}

/// Runs of 300 s (the b747 left alone drifts off in its spiral and phugoid modes over
/// longer ones) of `RUNS` seeds, the first 30 s of each (the filters start at rest and
/// settle within a few T) left out; with the mean airspeed and the altitude.
const RUNS: u64 = 10;
fn records(model: TurbulenceModel) -> (Turbulence, Vec<TimeHistory>, f64, f64) {
    let histories: Vec<TimeHistory> = (0..RUNS)
        .map(|seed| fly(turbulence(model, 100 + seed), 300.0, 0.01))
        .collect();
    let speeds: Vec<f64> = histories
        .iter()
        .flat_map(|h| h.samples.iter().map(|s| s.outputs.airspeed))
        .collect();
    let airspeed = speeds.iter().sum::<f64>() / speeds.len() as f64;
    let altitude = histories[0].samples[0].state.altitude;
    (turbulence(model, 0), histories, airspeed, altitude)
}
const SKIP: usize = 3000;

#[test]
fn each_models_variance_is_its_intensity_squared() {
    // Over a record of length T the variance estimate of a Gaussian process has the
    // standard deviation sqrt(2 pi int Phi^2 d omega / T) (Bendat & Piersol, 8.2); for
    // Dryden u, Phi = 2 sigma^2 T_u / (pi (1 + (T_u omega)^2)), it is sigma^2 sqrt(2 T_u / T).
    // 10 records of 270 s at 236 m/s: about 4 % of sigma^2. The tolerance is 4 of those.
    for model in [TurbulenceModel::Dryden, TurbulenceModel::VonKarman] {
        let (t, histories, v, h) = records(model);
        let record = RUNS as f64 * (300.0 - SKIP as f64 * 0.01);
        for axis in 0..3 {
            let x: Vec<f64> = histories
                .iter()
                .flat_map(|r| series(r, axis, SKIP))
                .collect();
            let mean = x.iter().sum::<f64>() / x.len() as f64;
            let variance = x.iter().map(|g| (g - mean).powi(2)).sum::<f64>() / x.len() as f64;
            let spread = (2.0 * PI * spectrum_squared_integral(&t, axis, v, h) / record).sqrt();
            let expected = SIGMA * SIGMA;
            assert!(
                (variance - expected).abs() < 4.0 * spread,
                "{model:?} axis {axis}: variance {variance:.4} against {expected} (+- {:.4})",
                4.0 * spread
            );
        }
    }
}

/// Welch's estimate of the one-sided spectrum (per rad/s) of `x` sampled every `dt`, at
/// the bins `k` (omega = 2 pi k / (n dt)) of Hann-windowed segments of `n` samples,
/// without overlap: `Phi(omega) = dt |X|^2 / (pi sum w^2)`, averaged over the segments.
fn welch(x: &[f64], dt: f64, n: usize, bins: &[usize]) -> Vec<f64> {
    let window: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos())
        .collect();
    let norm: f64 = window.iter().map(|w| w * w).sum();
    let segments = x.len() / n;
    bins.iter()
        .map(|&k| {
            let (c, s): (Vec<f64>, Vec<f64>) = (0..n)
                .map(|i| (2.0 * PI * (k * i) as f64 / n as f64).sin_cos())
                .map(|(s, c)| (c, s))
                .unzip();
            let total: f64 = (0..segments)
                .map(|m| {
                    let seg = &x[m * n..(m + 1) * n];
                    let mean = seg.iter().sum::<f64>() / n as f64;
                    let (mut re, mut im) = (0.0, 0.0);
                    for i in 0..n {
                        let v = (seg[i] - mean) * window[i];
                        re += v * c[i];
                        im -= v * s[i];
                    }
                    re * re + im * im
                })
                .sum();
            dt * total / segments as f64 / (PI * norm)
        })
        .collect()
}

#[test]
fn each_models_spectrum_is_its_formula() {
    // Segments of 4096 samples (40.96 s, bins 0.153 rad/s apart), 6 in each of the 10
    // records;
    // the band omega T from 0.7 to 10 in four bands of equal width in log omega. A
    // band's average of n bins has a relative standard deviation of about
    // 1 / sqrt(segments n / 2) (Hann's neighbouring bins are correlated, hence the 2); the
    // tolerance is 4 of those, plus for von Karman the 5 % of its rational fit.
    let (dt, n) = (0.01, 4096);
    for model in [TurbulenceModel::Dryden, TurbulenceModel::VonKarman] {
        let (t, histories, v, h) = records(model);
        let fit = match model {
            TurbulenceModel::Dryden => 0.0,
            TurbulenceModel::VonKarman => 0.05,
        };
        for axis in 0..3 {
            let x: Vec<Vec<f64>> = histories.iter().map(|r| series(r, axis, SKIP)).collect();
            let segments: usize = x.iter().map(|x| x.len() / n).sum();
            let time_constant = t.scales(h).length[axis] / v;
            let bin = |omega: f64| (omega * n as f64 * dt / (2.0 * PI)).round() as usize;
            let edges: Vec<f64> = (0..=4)
                .map(|i| 0.7 * (10.0f64 / 0.7).powf(i as f64 / 4.0) / time_constant)
                .collect();
            for band in edges.windows(2) {
                let bins: Vec<usize> = (bin(band[0])..bin(band[1])).collect();
                // The records' estimates, weighted by their segments.
                let estimate: Vec<f64> = (0..bins.len())
                    .map(|b| {
                        x.iter()
                            .map(|x| welch(x, dt, n, &bins)[b] * (x.len() / n) as f64)
                            .sum::<f64>()
                            / segments as f64
                    })
                    .collect();
                let model_mean = bins
                    .iter()
                    .map(|&k| {
                        let omega = 2.0 * PI * k as f64 / (n as f64 * dt);
                        t.spectrum(axis, omega, v, h)
                    })
                    .sum::<f64>()
                    / bins.len() as f64;
                let estimate_mean = estimate.iter().sum::<f64>() / bins.len() as f64;
                let ratio = estimate_mean / model_mean;
                let spread = 1.0 / ((segments * bins.len()) as f64 / 2.0).sqrt();
                assert!(
                    (ratio - 1.0).abs() < 4.0 * spread + fit,
                    "{model:?} axis {axis} {:.2}..{:.2} rad/s: {ratio:.3} (+- {:.3})",
                    band[0],
                    band[1],
                    4.0 * spread + fit
                );
            }
        }
    }
}

#[test]
fn the_same_seed_gives_the_same_turbulence_at_any_step() {
    // The noise lies on its own grid, so runs at 0.01 s and 0.005 s see the same noise;
    // they differ by the integration error of RK4 alone.
    let t = turbulence(TurbulenceModel::VonKarman, 42);
    let coarse = fly(t.clone(), 20.0, NOISE_INTERVAL);
    let fine = fly(t, 20.0, NOISE_INTERVAL / 2.0);
    let mut largest = 0.0f64;
    for (i, g) in coarse.turbulence.iter().enumerate() {
        let h = fine.turbulence[2 * i];
        assert!((coarse.samples[i].time - fine.samples[2 * i].time).abs() < 1e-9);
        for axis in 0..3 {
            largest = largest.max((g[axis] - h[axis]).abs());
        }
    }
    assert!(largest < 1e-4 * SIGMA, "{largest}");
    // Another seed, other turbulence: of the size of sigma.
    let other = fly(
        turbulence(TurbulenceModel::VonKarman, 43),
        20.0,
        NOISE_INTERVAL,
    );
    let differ = coarse
        .turbulence
        .iter()
        .zip(&other.turbulence)
        .map(|(a, b)| (a[2] - b[2]).abs())
        .fold(0.0, f64::max);
    assert!(differ > 0.5 * SIGMA, "{differ}");
}

#[test]
fn turbulence_is_a_velocity_of_the_air_along_the_body_axes() {
    // alpha = atan2(w - w_g, u - u_g) and the airspeed |v - g| at every sample: a positive
    // w_g (air moving down through the belly) lowers alpha.
    let history = fly(turbulence(TurbulenceModel::Dryden, 3), 20.0, 0.01);
    let mut moved = 0.0f64;
    for (s, g) in history.samples.iter().zip(&history.turbulence) {
        let (u, v, w) = (s.state.u - g[0], s.state.v - g[1], s.state.w - g[2]);
        let airspeed = (u * u + v * v + w * w).sqrt();
        assert!((s.outputs.alpha - w.atan2(u)).abs() < 1e-12, "t {}", s.time);
        assert!((s.outputs.airspeed - airspeed).abs() < 1e-9, "t {}", s.time);
        moved = moved.max(g[2].abs());
    }
    assert!(moved > 0.5 * SIGMA, "{moved}");
}
