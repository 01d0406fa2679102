//! `sixdof montecarlo` on the real program: the CSV and the Parquet file of a study hold
//! the same runs, the summary counts every run, and malformed dispersions are refused
//! naming the option.

mod common;
use common::{json_of, sixdof, stderr_of_failure, temp};

use std::fs::File;

use arrow_array::{Array, Float64Array, StringArray, UInt64Array};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;

const STUDY: [&str; 12] = [
    "montecarlo",
    "--aircraft",
    "navion",
    "--runs",
    "40",
    "--seed",
    "7",
    "--disperse",
    "mass:normal:5%",
    "--disperse",
    "Cm:uniform:20%",
    "--json",
];

#[test]
fn the_csv_and_the_parquet_file_hold_the_same_runs() {
    let csv = temp("runs.csv");
    let parquet = temp("runs.parquet");
    for out in [&csv, &parquet] {
        sixdof()
            .args(STUDY)
            .args(["--out", out.to_str().unwrap()])
            .assert()
            .success();
    }
    let mut reader = csv::Reader::from_path(&csv).unwrap();
    let header = reader.headers().unwrap().clone();
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 40);
    let batch = ParquetRecordBatchReaderBuilder::try_new(File::open(&parquet).unwrap())
        .unwrap()
        .build()
        .unwrap()
        .next()
        .unwrap()
        .unwrap();
    assert_eq!(batch.num_rows(), 40);
    let column = |name: &str| {
        let i = header.iter().position(|h| h == name).unwrap();
        (i, batch.column_by_name(name).unwrap().clone())
    };
    let (i, run) = column("run");
    let run = run.as_any().downcast_ref::<UInt64Array>().unwrap();
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row[i].parse::<u64>().unwrap(), run.value(k));
    }
    for name in [
        "mass",
        "Cm",
        "alpha",
        "short_period_frequency",
        "dutch_roll_damping",
    ] {
        let (i, values) = column(name);
        let values = values.as_any().downcast_ref::<Float64Array>().unwrap();
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(
                row[i].parse::<f64>().unwrap(),
                values.value(k),
                "{name} of run {k}"
            );
        }
    }
    let (i, status) = column("status");
    let status = status.as_any().downcast_ref::<StringArray>().unwrap();
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(&row[i], status.value(k));
    }
}

#[test]
fn the_summary_counts_every_run_and_gives_the_spread() {
    let doc = json_of(&STUDY);
    let counted: u64 = doc["status"]
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_u64().unwrap())
        .sum();
    assert_eq!(counted, 40);
    let mass = &doc["statistics"]["mass"];
    let nominal = 2750.0 * 0.453_592_37; // the Navion weighs 2750 lb
    assert!((mass["mean"].as_f64().unwrap() - nominal).abs() < 4.0 * 0.05 * nominal / 40f64.sqrt());
    // A factor uniform within +-20 % stays within it.
    let cm = &doc["statistics"]["Cm"];
    assert!(cm["min"].as_f64().unwrap() >= 0.8 && cm["max"].as_f64().unwrap() <= 1.2);
}

#[test]
fn malformed_studies_are_refused_naming_the_option() {
    let base = ["montecarlo", "--aircraft", "navion", "--runs", "3"];
    for (extra, expected) in [
        (
            vec!["--disperse", "mass:gauss:5%"],
            "--disperse mass:gauss:5%: 'gauss' is not normal or uniform",
        ),
        (
            vec!["--disperse", "mass:normal"],
            "--disperse a dispersion is QUANTITY:normal|uniform:SIZE",
        ),
        (
            vec!["--disperse", "span:normal:1"],
            "--disperse span:normal:1: no quantity 'span'",
        ),
        (
            vec!["--disperse", "mass:normal:heavy"],
            "--disperse mass:normal:heavy: ",
        ),
        (
            vec!["--disperse", "cg_x:normal:5%"],
            "cg_x is dispersed about 0",
        ),
        (
            vec!["--disperse", "initial_q:normal:1deg/s"],
            "simulate the runs",
        ),
        (
            vec!["--out", "runs.txt"],
            "--out writes FILE.csv or FILE.parquet",
        ),
    ] {
        let error = stderr_of_failure(&[&base[..], &extra[..]].concat());
        assert!(error.contains(expected), "{extra:?}: {error}");
    }
    let error = stderr_of_failure(&["montecarlo", "--runs", "0"]);
    assert!(error.contains("a study has 1 to"), "{error}");
}
