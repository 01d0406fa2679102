//! Monte Carlo studies: a run's draws depend on the study's seed and its index only
//! (split the runs as you like), normal and uniform dispersions have the moments they
//! are given, a dispersed initial state starts the simulation where it says, and what
//! cannot run is refused.

use sixdof::aircraft::builtin;
use sixdof::analysis::AnalysisOptions;
use sixdof::montecarlo::{
    run, runs, Dispersion, Distribution, Flight, Initial, Quantity, RunError, Spread, Statistics,
    Study,
};
use sixdof::simulate::{Method, Options};
use sixdof::trim::{Condition, TrimSpec};

fn study(dispersions: Vec<Dispersion>, count: usize) -> Study {
    let navion = builtin::get("navion").unwrap();
    Study {
        condition: TrimSpec {
            altitude: 1000.0,
            airspeed: 55.0,
            condition: Condition::WingsLevel { gamma: 0.0 },
        },
        aircraft: navion,
        dispersions,
        runs: count,
        seed: 42,
        analysis: AnalysisOptions::default(),
        flight: None,
    }
}

fn disperse(quantity: Quantity, distribution: Distribution, spread: Spread) -> Dispersion {
    Dispersion {
        quantity,
        distribution,
        spread,
    }
}

#[test]
fn a_run_depends_on_the_seed_and_its_index_only() {
    let s = study(
        vec![
            disperse(Quantity::Mass, Distribution::Normal, Spread::Percent(5.0)),
            disperse(
                Quantity::Coefficient(4),
                Distribution::Uniform,
                Spread::Absolute(0.1),
            ),
        ],
        10,
    );
    let all = runs(&s, 0..10);
    let split: Vec<_> = runs(&s, 0..3).into_iter().chain(runs(&s, 3..10)).collect();
    for (a, b) in all.iter().zip(&split) {
        assert_eq!(a.index, b.index);
        assert_eq!(a.values, b.values);
        let (pa, pb) = (a.outcome.as_ref().unwrap(), b.outcome.as_ref().unwrap());
        assert_eq!(pa.point.trim.state, pb.point.trim.state);
    }
    let alone = run(&s, 7);
    assert_eq!(alone.values, all[7].values);
    // Another seed, other draws; every run its own.
    let other = Study {
        seed: 43,
        ..s.clone()
    };
    assert_ne!(run(&other, 7).values, alone.values);
    assert_ne!(all[6].values, all[7].values);
}

#[test]
fn normal_and_uniform_dispersions_have_their_moments() {
    // 4000 runs: the sample mean of a normal dispersion lies within 4 sigma/sqrt(n) of the
    // nominal, its standard deviation within 4 sigma/sqrt(2n) of sigma (both 4-sigma
    // bounds of the estimators); a uniform one within its bounds, its variance h^2/3
    // within 4 of its estimator's standard deviations (h^2 sqrt(4/45 / n)).
    let n = 4000;
    let navion = builtin::get("navion").unwrap();
    let s = study(
        vec![
            disperse(Quantity::Mass, Distribution::Normal, Spread::Percent(5.0)),
            disperse(
                Quantity::Cg(0),
                Distribution::Uniform,
                Spread::Absolute(0.2),
            ),
        ],
        n,
    );
    let results = runs(&s, 0..n);
    let mass = Statistics::of(results.iter().map(|r| r.values[0])).unwrap();
    let sigma = 0.05 * navion.mass.mass;
    let nf = n as f64;
    assert!(
        (mass.mean - navion.mass.mass).abs() < 4.0 * sigma / nf.sqrt(),
        "{mass:?}"
    );
    assert!(
        (mass.std - sigma).abs() < 4.0 * sigma / (2.0 * nf).sqrt(),
        "{mass:?}"
    );
    let cg = Statistics::of(results.iter().map(|r| r.values[1])).unwrap();
    assert!(cg.min >= -0.2 && cg.max <= 0.2 && cg.max > 0.19 && cg.min < -0.19);
    let h2 = 0.2f64 * 0.2;
    let variance = cg.std * cg.std;
    assert!(
        (variance - h2 / 3.0).abs() < 4.0 * h2 * (4.0 / 45.0 / nf).sqrt(),
        "{variance}"
    );
    // The runs trimmed with their own mass: the trim throttle grows with it.
    let heaviest = results
        .iter()
        .max_by(|a, b| a.values[0].total_cmp(&b.values[0]))
        .unwrap();
    let lightest = results
        .iter()
        .min_by(|a, b| a.values[0].total_cmp(&b.values[0]))
        .unwrap();
    let throttle =
        |r: &sixdof::montecarlo::Run| r.outcome.as_ref().unwrap().point.trim.controls.throttle;
    assert!(throttle(heaviest) > throttle(lightest));
}

#[test]
fn a_dispersed_start_is_the_trim_plus_its_draw() {
    // A pitch-rate kick drawn for each run: the simulation starts at the trim's q plus the
    // draw, and a larger kick gives a larger peak load factor.
    let mut s = study(
        vec![disperse(
            Quantity::Initial(Initial::Q),
            Distribution::Normal,
            Spread::Absolute(0.05),
        )],
        8,
    );
    s.flight = Some(Flight {
        options: Options {
            duration: 2.0,
            dt: 0.01,
            method: Method::Rk4,
            inputs: Vec::new(),
        },
        world: s.aircraft.world(),
    });
    let results = runs(&s, 0..8);
    // Run 3 by hand: trim, add its draw to q, simulate.
    let point = sixdof::trim::trim(&s.aircraft, &s.condition).unwrap();
    let mut start = point.state;
    start.q += results[3].values[0];
    let flight = s.flight.as_ref().unwrap();
    let history = sixdof::simulate::simulate_in(
        &s.aircraft,
        &flight.world,
        &start,
        &point.controls,
        &flight.options,
        sixdof::simulate::default_ground(start.altitude),
    )
    .unwrap();
    let peak = history
        .samples
        .iter()
        .map(|x| x.outputs.load_factor)
        .fold(f64::NEG_INFINITY, f64::max);
    let summary = |i: usize| results[i].outcome.as_ref().unwrap().flight.clone().unwrap();
    assert_eq!(summary(3).load_factor_max, peak);
    // The pitch-up kicks pull more g the larger they are, the pitch-down ones less.
    let mut kicks: Vec<(f64, f64, f64)> = (0..8)
        .map(|i| {
            (
                results[i].values[0],
                summary(i).load_factor_max,
                summary(i).load_factor_min,
            )
        })
        .collect();
    kicks.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert!(kicks[0].0 < 0.0 && kicks[7].0 > 0.0, "{kicks:?}");
    for pair in kicks.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if a.0 > 0.0 {
            assert!(b.1 > a.1, "{kicks:?}");
        }
        if b.0 < 0.0 {
            assert!(b.2 > a.2, "{kicks:?}");
        }
    }
}

#[test]
fn what_cannot_run_is_refused() {
    let bad = |dispersions: Vec<Dispersion>, count: usize| study(dispersions, count).check();
    assert!(bad(vec![], 0).unwrap_err().contains("1 to"));
    let cg = disperse(Quantity::Cg(0), Distribution::Normal, Spread::Percent(5.0));
    assert!(bad(vec![cg], 10).unwrap_err().contains("dispersed about 0"));
    let start = disperse(
        Quantity::Initial(Initial::Alpha),
        Distribution::Normal,
        Spread::Absolute(0.01),
    );
    assert!(bad(vec![start], 10)
        .unwrap_err()
        .contains("simulate the runs"));
    let nan = disperse(
        Quantity::Mass,
        Distribution::Normal,
        Spread::Absolute(f64::NAN),
    );
    assert!(bad(vec![nan], 10).unwrap_err().contains("finite number"));
    let navion = builtin::get("navion").unwrap();
    let unknown = Quantity::parse("wingspan", &navion).unwrap_err();
    assert!(unknown.contains("no quantity 'wingspan'") && unknown.contains("initial_q"));
    // A spread so wide that some masses are negative: those runs say why, the others fly.
    let s = study(
        vec![disperse(
            Quantity::Mass,
            Distribution::Normal,
            Spread::Percent(150.0),
        )],
        20,
    );
    let results = runs(&s, 0..20);
    let refused: Vec<_> = results
        .iter()
        .filter_map(|r| match &r.outcome {
            Err(RunError::Aircraft(why)) => Some((r.values[0], why.clone())),
            _ => None,
        })
        .collect();
    assert!(!refused.is_empty());
    assert!(
        refused
            .iter()
            .all(|(m, why)| *m <= 0.0 && why.contains("mass")),
        "{refused:?}"
    );
    assert!(results.iter().any(|r| r.outcome.is_ok()));
    // A table no machine holds is refused before a run starts; a small one is not.
    let s = study(vec![], 10);
    let huge = sixdof::montecarlo::check_memory(&s, 1 << 56).unwrap_err();
    assert!(
        huge.contains("would hold about") && huge.contains("run fewer"),
        "{huge}"
    );
    assert!(sixdof::montecarlo::check_memory(&s, 10).is_ok());
}

#[test]
fn rows_are_made_a_chunk_at_a_time_in_index_order() {
    // 5000 runs span two chunks: the rows come in index order, each that of its run.
    let s = study(
        vec![disperse(
            Quantity::Mass,
            Distribution::Normal,
            Spread::Percent(1.0),
        )],
        5000,
    );
    let mut seen = Vec::new();
    sixdof::montecarlo::rows(&s, 4090..4100, |r, numbers, status, _| {
        seen.push((r.index, numbers[0], status));
    });
    let indices: Vec<usize> = seen.iter().map(|x| x.0).collect();
    assert_eq!(indices, (4090..4100).collect::<Vec<_>>());
    for (index, mass, status) in seen {
        assert_eq!(mass, Some(run(&s, index).values[0]));
        assert_eq!(status, "ok");
    }
}

#[test]
fn statistics_are_those_of_the_numbers() {
    // 1..=5: mean 3, sample standard deviation sqrt(2.5), median 3, 5 % at 1.2, 95 % at 4.8.
    let s = Statistics::of([5.0, 1.0, f64::NAN, 4.0, 2.0, 3.0]).unwrap();
    assert_eq!(
        (s.count, s.mean, s.min, s.max, s.p50),
        (5, 3.0, 1.0, 5.0, 3.0)
    );
    assert!((s.std - 2.5f64.sqrt()).abs() < 1e-15);
    assert!((s.p05 - 1.2).abs() < 1e-12 && (s.p95 - 4.8).abs() < 1e-12);
    assert!(Statistics::of([f64::NAN]).is_none());
}
