//! Replays every input the fuzzers found (`fuzz/regressions/TARGET/`) through the same
//! bodies the fuzz targets run (`fuzz/src/geometry_inputs.rs`, included by path): none may
//! panic. The planner's findings are replayed by the root package's `tests/fuzz_regressions.rs`.

#[path = "../../../fuzz/src/geometry_inputs.rs"]
#[allow(dead_code)]
mod geometry_inputs;

use std::path::PathBuf;

/// The files under `fuzz/regressions/<target>/`, sorted.
fn regressions(target: &str) -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/regressions")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file() && p.file_name().is_some_and(|n| n != ".gitkeep"))
        .collect();
    files.sort();
    files
}

fn replay(target: &str, body: Body) {
    for path in regressions(target) {
        let data = std::fs::read(&path).unwrap();
        let name = path.display().to_string();
        let outcome = std::panic::catch_unwind(|| body(&data));
        assert!(outcome.is_ok(), "{target}: {name} panics");
    }
}

/// The body a fuzz target runs on one input.
type Body = fn(&[u8]);

/// The geometry fuzz targets, with the body each runs.
const TARGETS: [(&str, Body); 4] = [
    ("image_map", geometry_inputs::image_map),
    ("ros_yaml", geometry_inputs::ros_yaml),
    ("polygon_json", geometry_inputs::polygon_json),
    ("movingai", geometry_inputs::movingai),
];

#[test]
fn regressions_replay() {
    for (target, body) in TARGETS {
        replay(target, body);
    }
}

/// The seed corpora replay too: they are the smallest known-good inputs of each target.
#[test]
fn seed_corpora_load() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/corpus");
    for (target, body) in TARGETS {
        for entry in std::fs::read_dir(dir.join(target)).unwrap() {
            let path = entry.unwrap().path();
            if path
                .file_name()
                .unwrap()
                .to_string_lossy()
                .starts_with("seed-")
            {
                body(&std::fs::read(&path).unwrap());
            }
        }
    }
}
