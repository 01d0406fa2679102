//! Helpers shared by the command-line test binaries: the real `sixdof` program, a scratch
//! directory per test binary and run, and its output read as JSON or text. Each binary uses
//! some of them.
#![allow(dead_code)]

use std::path::PathBuf;

use assert_cmd::Command;
use serde_json::Value;

/// The `sixdof` binary of this build.
pub fn sixdof() -> Command {
    Command::cargo_bin("sixdof").unwrap()
}

/// A path in a directory of this test binary's run, created on first use.
pub fn temp(name: &str) -> PathBuf {
    let binary = std::env::current_exe()
        .ok()
        .and_then(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .unwrap_or_default();
    let dir = std::env::temp_dir().join(format!("sixdof-{binary}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The one JSON document a successful run prints.
pub fn json_of(args: &[&str]) -> Value {
    let out = sixdof().args(args).assert().success();
    serde_json::from_slice(&out.get_output().stdout).expect("stdout is one JSON document")
}

/// What a successful run prints.
pub fn stdout_of(args: &[&str]) -> String {
    let out = sixdof().args(args).assert().success();
    String::from_utf8(out.get_output().stdout.clone()).unwrap()
}

/// What a failing run says on stderr.
pub fn stderr_of_failure(args: &[&str]) -> String {
    let out = sixdof().args(args).assert().failure();
    String::from_utf8(out.get_output().stderr.clone()).unwrap()
}

/// The value of `column` in the last row of a CSV the program wrote.
pub fn last_value(csv: &std::path::Path, column: &str) -> f64 {
    let text = std::fs::read_to_string(csv).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let index = header
        .iter()
        .position(|c| *c == column)
        .unwrap_or_else(|| panic!("no column {column} in {}", csv.display()));
    text.lines()
        .last()
        .unwrap()
        .split(',')
        .nth(index)
        .unwrap()
        .parse()
        .unwrap()
}
