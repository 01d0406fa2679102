//! DAVE-ML models against their own check data (the files' `staticShot`s, which NASA
//! generated from the models' source scripts), and the reader's refusals of bad files.

use std::path::Path;

use sixdof::daveml::{check, DaveModel};

fn nesc(file: &str) -> DaveModel {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../aircraft/f16-nesc")
        .join(file);
    DaveModel::read(&path).unwrap()
}

/// Every output of every shot within the file's tolerance; returns (shots, outputs).
fn all_pass(model: &DaveModel) -> (usize, usize) {
    let results = check::check(model).unwrap();
    let mut outputs = 0;
    for shot in &results {
        for c in shot.outputs.iter().chain(&shot.internal) {
            assert!(
                c.pass,
                "{}: shot '{}': {} expected {} got {} (tol {})",
                model.file, shot.name, c.id, c.expected, c.actual, c.tolerance
            );
        }
        outputs += shot.outputs.len();
    }
    (results.len(), outputs)
}

#[test]
fn f16_aero_passes_all_16_static_shots() {
    let model = nesc("F16_aero.dml");
    assert_eq!(all_pass(&model), (16, 16 * 9));
}

#[test]
fn f16_prop_passes_all_9_static_shots() {
    let model = nesc("F16_prop.dml");
    assert_eq!(all_pass(&model), (9, 9 * 6));
}
