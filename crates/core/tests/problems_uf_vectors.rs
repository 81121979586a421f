//! Known answers: pygmo 2.20's CEC 2009 UF1–UF10 values at random points of each box
//! (`tests/data/uf_cec2009_vectors.json`, a copy of `shared/testdata/`).

use imoabc_core::problems::{by_name, TestProblem, Uf};
use imoabc_core::Problem;
use serde_json::Value;
use std::path::PathBuf;

fn data_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/uf_cec2009_vectors.json")
}

fn load() -> Value {
    let text = std::fs::read_to_string(data_path()).expect("the test vectors are in the repo");
    serde_json::from_str(&text).expect("valid JSON")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

#[test]
fn uf_values_match_pygmo() {
    let data = load();
    let dim = data["dim"].as_u64().unwrap() as usize;
    let problems = data["problems"].as_object().unwrap();
    assert_eq!(problems.len(), 10);
    let mut checked = 0;
    for k in 1..=10 {
        let name = format!("uf{k}");
        let entry = &problems[&name];
        let uf = Uf::new(k, dim).unwrap();
        assert_eq!(uf.name(), name);
        let bounds = uf.bounds();
        let (lower, upper) = (floats(&entry["lower"]), floats(&entry["upper"]));
        assert_eq!(bounds.len(), lower.len());
        for (j, &(lo, hi)) in bounds.iter().enumerate() {
            assert_eq!((lo, hi), (lower[j], upper[j]), "{name} bound {j}");
        }
        let points = entry["points"].as_array().unwrap();
        assert!(!points.is_empty());
        let mut f = vec![0.0; uf.n_objectives()];
        for (p, point) in points.iter().enumerate() {
            let x = floats(&point["x"]);
            let expected = floats(&point["f"]);
            assert_eq!(expected.len(), uf.n_objectives());
            let violation = uf.evaluate(&x, &mut f);
            assert_eq!(violation, 0.0);
            for (m, (&got, &want)) in f.iter().zip(&expected).enumerate() {
                let tol = 1e-12 * want.abs().max(1.0);
                assert!(
                    (got - want).abs() <= tol,
                    "{name} point {p} objective {m}: got {got:e}, pygmo {want:e}"
                );
            }
            checked += 1;
        }
        // The boxed problem from `by_name` gives the same numbers.
        let boxed = by_name(&name).unwrap();
        let x = floats(&points[0]["x"]);
        let mut g = vec![0.0; boxed.n_objectives()];
        boxed.evaluate(&x, &mut g);
        uf.evaluate(&x, &mut f);
        assert_eq!(f, g);
    }
    assert!(checked >= 100, "only {checked} points checked");
}

/// The repo's copy must stay identical to `shared/testdata/` when that is present
/// (CI clones the repo next to `shared/`); skipped otherwise.
/// FNV-1a (64 bit) of a file's bytes.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The repo copy is pinned to the bytes copied from `../shared/testdata/` (its FNV-1a
/// hash, taken when it was copied), so it cannot drift on a clone without the shared data;
/// where the shared data is present, the copy must also equal it byte for byte.
#[test]
fn repo_copy_matches_shared_testdata() {
    let copy = std::fs::read(data_path()).unwrap();
    assert_eq!(
        fnv1a(&copy),
        0xaebc_e7a7_fb59_9b0e,
        "tests/data/uf_cec2009_vectors.json is not the copied pygmo data"
    );
    let shared = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/testdata/uf_cec2009_vectors.json");
    if let Ok(original) = std::fs::read(&shared) {
        assert!(
            original == copy,
            "tests/data copy differs from {}",
            shared.display()
        );
    }
}
