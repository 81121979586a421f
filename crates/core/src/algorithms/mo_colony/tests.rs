use super::*;
use crate::pareto::archive::ArchiveConfig;

/// Eq. 13 in both readings, by hand.
#[test]
fn eq13_by_hand() {
    let r = [0.2, 0.3, 0.5];
    // As printed: 0.2·2 + 0.3·4 + 0.5·(7 − 3) = 3.6.
    assert!((eq13(GlobalForm::AsPrinted, r, 2.0, 4.0, 7.0, 3.0) - 3.6).abs() < 1e-12);
    // Shift-invariant: 2 + 0.3·(4 − 2) + 0.5·(7 − 3) = 4.6.
    assert!((eq13(GlobalForm::ShiftInvariant, r, 2.0, 4.0, 7.0, 3.0) - 4.6).abs() < 1e-12);
}

/// The nearest other member, and the member nearest to a point, in a general
/// (three-objective) archive, against scans written here; on the sorted two-objective
/// archive, the nearest other member is a neighbour along the front.
/// The Euclidean distance, written independently of the code under test.
fn euclid(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt()
}

#[test]
fn nearest_member_is_the_nearest_other() {
    let mut rng = Rng::seed_from_u64(3);
    for _ in 0..50 {
        let mut archive = Archive::new(ArchiveConfig::with_capacity(100));
        for _ in 0..12 {
            let a: f64 = rng.random();
            let b: f64 = rng.random::<f64>() * (1.0 - a);
            let f = vec![a, b, 1.0 - a - b];
            archive.offer(&Solution {
                x: vec![],
                objectives: f,
                violation: 0.0,
            });
        }
        let m = archive.members();
        // nearest_to: the nearest member to a point, a member's own point excluded.
        for f in m
            .iter()
            .map(|s| s.objectives.clone())
            .chain([vec![0.3, 0.3, 0.3]])
        {
            let h = nearest_to(&archive, &f).unwrap();
            let d = |k: usize| euclid(&m[k].objectives, &f);
            assert!(d(h) > 0.0);
            assert!((0..m.len()).filter(|&k| d(k) > 0.0).all(|k| d(h) <= d(k)));
        }
        for g in 0..m.len() {
            let h = nearest_member(&archive, g, &mut rng);
            assert_ne!(h, g);
            let d = |k: usize| euclid(&m[k].objectives, &m[g].objectives);
            assert!((0..m.len()).filter(|&k| k != g).all(|k| d(h) <= d(k)));
        }
    }
    let mut sorted = Archive::new(ArchiveConfig::with_capacity(100));
    for i in 0..5 {
        sorted.offer(&Solution {
            x: vec![],
            objectives: vec![i as f64, 4.0 - i as f64],
            violation: 0.0,
        });
    }
    assert_eq!(nearest_member(&sorted, 0, &mut rng), 1);
    assert_eq!(nearest_member(&sorted, 4, &mut rng), 3);
    let both: std::collections::BTreeSet<usize> = (0..40)
        .map(|_| nearest_member(&sorted, 2, &mut rng))
        .collect();
    assert_eq!(both, [1, 3].into());
}

/// Eq. 3's weights are the domination counts plus one.
#[test]
fn onlooker_weights_are_domination_counts_plus_one() {
    let sol = |f: [f64; 2]| Solution {
        x: vec![],
        objectives: f.to_vec(),
        violation: 0.0,
    };
    // (0,0) dominates the three others, (1,1) dominates (2,2) and (1,3), and these
    // two dominate nothing.
    let set = [
        sol([0.0, 0.0]),
        sol([1.0, 1.0]),
        sol([2.0, 2.0]),
        sol([1.0, 3.0]),
    ];
    let mut w = Vec::new();
    onlooker_weights(&set, &mut w);
    assert_eq!(w, vec![4.0, 3.0, 1.0, 1.0]);
}

/// `rate(u) = end + (start − end)(1 − u)^power`, u the larger of the budget's and the
/// evaluations' clocks, computed by hand.
#[test]
fn rate_schedule_by_hand() {
    let s = RateSchedule {
        start: 0.8,
        end: 0.2,
        power: 2.0,
        horizon: 0.5,
        per_dimension: Some(10.0),
    };
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(close(s.rate(0.0, 0, 5), 0.8));
    // u = 0.1 / 0.5 = 0.2: 0.2 + 0.6 · 0.8² = 0.584.
    assert!(close(s.rate(0.1, 0, 5), 0.584), "{}", s.rate(0.1, 0, 5));
    // u = 25 / (10 · 5) = 0.5 beats 0.1 / 0.5: 0.2 + 0.6 · 0.25 = 0.35.
    assert!(close(s.rate(0.1, 25, 5), 0.35), "{}", s.rate(0.1, 25, 5));
    assert!(close(s.rate(0.5, 0, 5), 0.2));
    assert!(close(s.rate(0.0, 50, 5), 0.2));
    assert!(close(s.rate(0.3, 0, 5), 0.2 + 0.6 * 0.4f64.powi(2)));
    let budget_only = RateSchedule {
        per_dimension: None,
        ..s
    };
    assert!(close(budget_only.rate(0.1, 1_000_000, 5), 0.584));
}

#[test]
fn rate_schedule_validation() {
    let ok = RateSchedule {
        start: 0.8,
        end: 0.0,
        power: 1.0,
        horizon: 1.0,
        per_dimension: Some(1000.0),
    };
    assert!(ok.validate().is_ok());
    for bad in [
        RateSchedule { start: 1.5, ..ok },
        RateSchedule { end: -0.1, ..ok },
        RateSchedule { power: 0.0, ..ok },
        RateSchedule {
            power: f64::INFINITY,
            ..ok
        },
        RateSchedule {
            power: f64::NAN,
            ..ok
        },
        RateSchedule { horizon: 0.0, ..ok },
        RateSchedule { horizon: 1.5, ..ok },
        RateSchedule {
            per_dimension: Some(0.0),
            ..ok
        },
        RateSchedule {
            per_dimension: Some(f64::INFINITY),
            ..ok
        },
    ] {
        assert!(bad.validate().is_err(), "{bad:?}");
    }
}

/// The sorted fast path of `nearest_to` gives the linear scan's answer, ties and
/// exact matches (ignored) included.
#[test]
fn nearest_in_sorted_equals_the_scan() {
    let scan = |keys: &[[f64; 2]], f: [f64; 2]| {
        let mut best: Option<(f64, usize)> = None;
        for (h, k) in keys.iter().enumerate() {
            let d: f64 = k.iter().zip(&f).map(|(a, b)| (a - b) * (a - b)).sum();
            if d > 0.0 && best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, h));
            }
        }
        best.map(|(_, h)| h)
    };
    let mut rng = Rng::seed_from_u64(7);
    for n in [1usize, 2, 3, 10, 100] {
        for _ in 0..200 {
            // A front on a coarse grid, so that ties and exact matches happen.
            let mut xs: Vec<f64> = (0..n).map(|_| rng.random_range(0..20) as f64).collect();
            xs.sort_by(f64::total_cmp);
            xs.dedup();
            let keys: Vec<[f64; 2]> = xs.iter().map(|&x| [x, 20.0 - x]).collect();
            let f = [
                rng.random_range(-2..22) as f64 * 0.5,
                rng.random_range(-2..42) as f64 * 0.5,
            ];
            assert_eq!(
                nearest_in_sorted(&keys, f),
                scan(&keys, f),
                "{keys:?} {f:?}"
            );
        }
    }
    // Continuous convex fronts, with points near the front and far from it (where
    // the outward scan's stopping rule decides).
    for n in [2usize, 5, 30, 100] {
        for _ in 0..300 {
            let mut xs: Vec<f64> = (0..n).map(|_| rng.random::<f64>()).collect();
            xs.sort_by(f64::total_cmp);
            let keys: Vec<[f64; 2]> = xs.iter().map(|&x| [x, (1.0 - x.sqrt()).powi(2)]).collect();
            let f = [rng.random_range(-0.3..1.3), rng.random_range(-0.3..1.3)];
            assert_eq!(
                nearest_in_sorted(&keys, f),
                scan(&keys, f),
                "{keys:?} {f:?}"
            );
        }
    }
}
use crate::algorithms::operators::abc_move_rate;
use crate::driver::Rng;
use rand::SeedableRng;

/// What each eq.-13 form does. Both move towards the guide by r2 and along
/// the difference of two sources by r3; only the shift-invariant form commutes with a
/// translation of the search space (as printed, r1 + r2 < 1 pulls every coordinate
/// towards 0, which is why it failed on UF1).
#[test]
fn eq13_forms_have_their_known_consequences() {
    let r = [0.2, 0.5, 0.3];
    let (x, g, xa, xb) = (1.0, 3.0, 2.0, 1.5);
    // x + 0.5 (3 - 1) + 0.3 (2 - 1.5) = 2.15; 0.2 + 1.5 + 0.15 = 1.85.
    assert!((eq13(GlobalForm::ShiftInvariant, r, x, g, xa, xb) - 2.15).abs() < 1e-12);
    assert!((eq13(GlobalForm::AsPrinted, r, x, g, xa, xb) - 1.85).abs() < 1e-12);
    let t = 100.0;
    let shifted = |form| eq13(form, r, x + t, g + t, xa + t, xb + t) - t;
    assert!((shifted(GlobalForm::ShiftInvariant) - 2.15).abs() < 1e-9);
    assert!((shifted(GlobalForm::AsPrinted) - 1.85).abs() > 10.0);
    // At the guide with equal sources, the shift-invariant move stays put.
    assert_eq!(eq13(GlobalForm::ShiftInvariant, r, g, g, xa, xa), g);
}

/// The x_gbest tournament must prefer the less crowded member (larger
/// crowding distance). With distinct distances, a binary tournament picks the member of
/// rank r (0 = most crowded) with probability (2r + 1) / n², so the least crowded of 4
/// wins 7/16 of the draws and the most crowded 1/16; uniform picking gives 1/4 each.
#[test]
fn the_guide_tournament_prefers_the_least_crowded() {
    let crowding = [0.5, f64::INFINITY, 0.1, 2.0];
    let draws = 16_000;
    let count = |rule: GuideSelection| {
        let mut rng = Rng::seed_from_u64(5);
        let mut hits = [0usize; 4];
        for _ in 0..draws {
            hits[pick_guide(rule, &crowding, &mut rng)] += 1;
        }
        hits.map(|h| h as f64 / draws as f64)
    };
    let t = count(GuideSelection::CrowdingTournament);
    // Ranks by crowding: index 2 (0.1) < 0 (0.5) < 3 (2.0) < 1 (inf, an extreme).
    for (i, want) in [
        (2, 1.0 / 16.0),
        (0, 3.0 / 16.0),
        (3, 5.0 / 16.0),
        (1, 7.0 / 16.0),
    ] {
        assert!(
            (t[i] - want).abs() < 0.015,
            "member {i}: {} against {want}",
            t[i]
        );
    }
    let u = count(GuideSelection::Uniform);
    assert!(u.iter().all(|&p| (p - 0.25).abs() < 0.015), "{u:?}");
}

fn anytime() -> RateSchedule {
    crate::algorithms::ImoabcConfig::anytime()
        .onlooker_schedule
        .expect("the anytime reading has an onlooker schedule")
}

/// Mean number of coordinates an onlooker move changes at rate `rate` in 30 dimensions.
fn mean_changed(rate: f64) -> f64 {
    let mut rng = Rng::seed_from_u64(9);
    let bounds = vec![(-10.0, 10.0); 30];
    let x: Vec<f64> = (0..30).map(|j| j as f64 * 0.1).collect();
    let k: Vec<f64> = (0..30).map(|j| -(j as f64) * 0.1 - 1.0).collect();
    let mut total = 0;
    for _ in 0..2000 {
        let mut v = x.clone();
        let n = abc_move_rate(&mut v, &x, &k, rate, &bounds, &mut rng);
        assert_eq!(n, v.iter().zip(&x).filter(|(a, b)| a != b).count());
        total += n;
    }
    total as f64 / 2000.0
}

#[test]
fn the_default_schedule_moves_many_coordinates_early_and_one_late() {
    let s = anytime();
    // 30 variables, 30,000 evaluations.
    let early = s.rate(0.0, 0, 30);
    let middle = s.rate(0.5, 15_000, 30);
    let late = s.rate(0.99, 29_700, 30);
    assert!(early > middle && middle > late, "{early} {middle} {late}");
    assert!(
        mean_changed(early) > 8.0,
        "early moves change ~1 + 0.3 * 29 coordinates"
    );
    assert!((mean_changed(s.rate(1.0, 30_000, 30)) - 1.0).abs() < 1e-12);
    // A long run leaves the multi-coordinate phase after 1,000 evaluations per variable.
    assert_eq!(s.rate(0.06, 30_000, 30), 0.0);
    assert!(s.rate(0.03, 15_000, 30) > 0.1);
}

#[test]
fn schedules_are_validated() {
    let mut s = anytime();
    assert!(s.validate().is_ok());
    s.start = 1.5;
    assert!(s.validate().is_err());
    s = anytime();
    s.horizon = 0.0;
    assert!(s.validate().is_err());
    s = anytime();
    s.per_dimension = Some(-1.0);
    assert!(s.validate().is_err());
}
