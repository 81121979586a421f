//! Indicators against brute-force computations and hand-made sets.

use imoabc_core::indicators::{
    gd, gd_root_sum_squares, hypervolume, igd, igd_root_sum_squares, spacing, IndicatorError,
};
use proptest::prelude::*;

/// Exact hypervolume by coordinate compression: the grid of all distinct coordinates
/// (and the reference point) splits the box into cells, each wholly inside or outside
/// the dominated region; a cell is inside when a point weakly dominates its lower corner.
fn brute_force_hypervolume(set: &[Vec<f64>], r: &[f64]) -> f64 {
    let d = r.len();
    let kept: Vec<&Vec<f64>> = set
        .iter()
        .filter(|p| p.iter().zip(r).all(|(a, b)| a < b))
        .collect();
    if kept.is_empty() {
        return 0.0;
    }
    let axes: Vec<Vec<f64>> = (0..d)
        .map(|k| {
            let mut v: Vec<f64> = kept.iter().map(|p| p[k]).chain([r[k]]).collect();
            v.sort_by(f64::total_cmp);
            v.dedup();
            v
        })
        .collect();
    let mut index = vec![0usize; d];
    let mut total = 0.0;
    loop {
        if index.iter().zip(&axes).all(|(&i, a)| i + 1 < a.len()) {
            let corner: Vec<f64> = index.iter().zip(&axes).map(|(&i, a)| a[i]).collect();
            if kept
                .iter()
                .any(|p| p.iter().zip(&corner).all(|(a, c)| a <= c))
            {
                total += index
                    .iter()
                    .zip(&axes)
                    .map(|(&i, a)| a[i + 1] - a[i])
                    .product::<f64>();
            }
        }
        // Next multi-index.
        let mut k = 0;
        loop {
            if k == d {
                return total;
            }
            index[k] += 1;
            if index[k] < axes[k].len() {
                break;
            }
            index[k] = 0;
            k += 1;
        }
    }
}

/// A union of axis-aligned rectangles `[a1, r1] × [a2, r2]` measured on a compressed grid
/// (independent of the sweep and of the function above).
fn union_of_rectangles(set: &[Vec<f64>], r: &[f64]) -> f64 {
    let rects: Vec<[f64; 4]> = set
        .iter()
        .filter(|p| p[0] < r[0] && p[1] < r[1])
        .map(|p| [p[0], r[0], p[1], r[1]])
        .collect();
    let mut xs: Vec<f64> = rects.iter().flat_map(|q| [q[0], q[1]]).collect();
    let mut ys: Vec<f64> = rects.iter().flat_map(|q| [q[2], q[3]]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    ys.sort_by(f64::total_cmp);
    ys.dedup();
    let mut area = 0.0;
    for wx in xs.windows(2) {
        for wy in ys.windows(2) {
            let (cx, cy) = ((wx[0] + wx[1]) / 2.0, (wy[0] + wy[1]) / 2.0);
            if rects
                .iter()
                .any(|q| q[0] <= cx && cx <= q[1] && q[2] <= cy && cy <= q[3])
            {
                area += (wx[1] - wx[0]) * (wy[1] - wy[0]);
            }
        }
    }
    area
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

/// Points with coordinates on a coarse grid (many ties) or continuous.
fn point(d: usize) -> impl Strategy<Value = Vec<f64>> {
    prop_oneof![
        prop::collection::vec((0u8..6).prop_map(|v| f64::from(v) / 4.0), d),
        prop::collection::vec(-0.2f64..1.3, d),
    ]
}

fn set(d: usize, max: usize) -> impl Strategy<Value = Vec<Vec<f64>>> {
    prop::collection::vec(point(d), 0..max)
}

/// 200 cases unless `PROPTEST_CASES` asks for more (the long campaign, `scripts/proptest-long.sh`).
fn config() -> ProptestConfig {
    let mut c = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = 200;
    }
    c
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn hypervolume_2d_equals_union_of_rectangles(s in set(2, 25)) {
        let r = [1.0, 1.1];
        let hv = hypervolume(&s, &r).unwrap();
        let brute = union_of_rectangles(&s, &r);
        prop_assert!(close(hv, brute), "{} vs {}", hv, brute);
        prop_assert!(close(hv, brute_force_hypervolume(&s, &r)));
    }

    #[test]
    fn hypervolume_3d_equals_brute_force(s in set(3, 12)) {
        let r = [1.0, 1.1, 1.2];
        let hv = hypervolume(&s, &r).unwrap();
        let brute = brute_force_hypervolume(&s, &r);
        prop_assert!(close(hv, brute), "{} vs {}", hv, brute);
    }

    #[test]
    fn hypervolume_4d_and_5d_equal_brute_force(s4 in set(4, 8), s5 in set(5, 6)) {
        let r4 = [1.0, 1.1, 1.2, 1.0];
        let hv = hypervolume(&s4, &r4).unwrap();
        let brute = brute_force_hypervolume(&s4, &r4);
        prop_assert!(close(hv, brute), "4-D {} vs {}", hv, brute);
        let r5 = [1.0; 5];
        let hv = hypervolume(&s5, &r5).unwrap();
        let brute = brute_force_hypervolume(&s5, &r5);
        prop_assert!(close(hv, brute), "5-D {} vs {}", hv, brute);
    }

    #[test]
    fn hypervolume_is_order_independent_and_monotone(
        s in set(3, 15),
        extra in point(3),
        seed in any::<u64>(),
    ) {
        let r = [1.0, 1.0, 1.0];
        let hv = hypervolume(&s, &r).unwrap();
        let mut shuffled = s.clone();
        // A deterministic permutation from the seed.
        let n = shuffled.len();
        for i in (1..n).rev() {
            let j = (seed.wrapping_mul(6364136223846793005).wrapping_add(i as u64) >> 33) as usize % (i + 1);
            shuffled.swap(i, j);
        }
        prop_assert!(close(hypervolume(&shuffled, &r).unwrap(), hv));
        let mut more = s.clone();
        more.push(extra);
        prop_assert!(hypervolume(&more, &r).unwrap() >= hv - 1e-12);
        prop_assert!(hv >= 0.0 && hv <= 1.2f64.powi(3) + 1e-12);
    }

    #[test]
    fn igd_and_gd_properties(
        front in prop::collection::vec(point(2), 1..20),
        a in set(2, 10),
        b in set(2, 10),
    ) {
        if !a.is_empty() {
            let i = igd(&front, &a);
            prop_assert!(i >= 0.0);
            prop_assert!(igd_root_sum_squares(&front, &a) <= i + 1e-12,
                "sqrt(Σd²)/n <= Σd/n");
            prop_assert!(gd(&front, &a) >= 0.0 && gd_root_sum_squares(&front, &a) >= 0.0);
            // A superset is never farther from the front.
            let union: Vec<Vec<f64>> = a.iter().chain(&b).cloned().collect();
            prop_assert!(igd(&front, &union) <= i + 1e-12);
            // IGD(P, A) = GD with the roles swapped.
            prop_assert!(close(i, gd(&a, &front)));
        }
        prop_assert_eq!(igd(&front, &front), 0.0);
        prop_assert_eq!(gd(&front, &front), 0.0);
    }

    #[test]
    fn spacing_is_translation_invariant_and_non_negative(s in set(3, 15), t in -5.0f64..5.0) {
        let moved: Vec<Vec<f64>> = s.iter().map(|p| p.iter().map(|v| v + t).collect()).collect();
        let a = spacing(&s);
        prop_assert!(a >= 0.0);
        prop_assert!((a - spacing(&moved)).abs() < 1e-9);
    }
}

#[test]
fn hand_made_sets() {
    let set = vec![vec![0.0, 1.0], vec![0.5, 0.5], vec![1.0, 0.0]];
    assert!((hypervolume(&set, &[1.1, 1.1]).unwrap() - 0.46).abs() < 1e-12);
    // As a slice of slices.
    let slices: Vec<&[f64]> = set.iter().map(Vec::as_slice).collect();
    assert!((hypervolume(&slices, &[1.1, 1.1]).unwrap() - 0.46).abs() < 1e-12);
    // 3-D: (1,0,0), (0,1,0), (0,0,1) in [0,2]³ cover everything but [0,1)³: 7.
    let set3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert!((hypervolume(&set3, &[2.0; 3]).unwrap() - 7.0).abs() < 1e-12);
    // 3-D: (0.2,0.6,0.4) and (0.6,0.2,0.4) with r = 1: 2·(0.8·0.4·0.6) − 0.4·0.4·0.6.
    let set3 = [[0.2, 0.6, 0.4], [0.6, 0.2, 0.4]];
    let want = 2.0 * 0.8 * 0.4 * 0.6 - 0.4 * 0.4 * 0.6;
    assert!((hypervolume(&set3, &[1.0; 3]).unwrap() - want).abs() < 1e-12);

    // IGD, eq. 14, against the front {(0,1), (0.5,0.5), (1,0)}: the set {(0,1)} is at
    // distances 0, √0.5, √2 from the three front points.
    let one = [[0.0, 1.0]];
    let want = (0.5f64.sqrt() + 2f64.sqrt()) / 3.0;
    assert!((igd(&set, &one) - want).abs() < 1e-15);
    let want_rss = (0.5f64 + 2.0).sqrt() / 3.0;
    assert!((igd_root_sum_squares(&set, &one) - want_rss).abs() < 1e-15);
    assert_eq!(gd(&set, &one), 0.0);
    let empty: Vec<Vec<f64>> = Vec::new();
    assert_eq!(igd(&set, &empty), f64::INFINITY);
}

#[test]
fn hypervolume_rejects_malformed_input() {
    let set = [vec![0.0, 0.0, 0.0]];
    assert!(matches!(
        hypervolume(&set, &[1.0, 1.0]),
        Err(IndicatorError::DimensionMismatch {
            index: 0,
            found: 3,
            expected: 2
        })
    ));
    assert!(matches!(
        hypervolume(&set, &[1.0, f64::INFINITY, 1.0]),
        Err(IndicatorError::NonFiniteReference { index: 1, .. })
    ));
    let err = hypervolume(&set, &[]).unwrap_err();
    assert!(err.to_string().contains("empty"));
}

#[test]
fn hypervolume_of_a_few_hundred_3d_points_is_quick_and_exact_on_a_grid() {
    // 21×21 lattice points of the plane f1 + f2 + f3 = 1 (f ≥ 0): compare with brute force
    // on a smaller one and check bounds on the large one.
    let lattice = |h: usize| -> Vec<Vec<f64>> {
        let mut v = Vec::new();
        for i in 0..=h {
            for j in 0..=h - i {
                let k = h - i - j;
                v.push(vec![
                    i as f64 / h as f64,
                    j as f64 / h as f64,
                    k as f64 / h as f64,
                ]);
            }
        }
        v
    };
    let small = lattice(6);
    let r = [1.1; 3];
    assert!(close(
        hypervolume(&small, &r).unwrap(),
        brute_force_hypervolume(&small, &r)
    ));
    let large = lattice(30); // 496 points
    let hv = hypervolume(&large, &r).unwrap();
    // Below the continuous value 1.1³ − 1/6 and above the coarse lattice's.
    assert!(hv < 1.1f64.powi(3) - 1.0 / 6.0 && hv > hypervolume(&small, &r).unwrap());
}
