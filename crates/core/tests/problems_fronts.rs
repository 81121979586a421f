//! Hand-checked points of the Pareto sets and the analytic fronts of the test problems.

use imoabc_core::indicators::{hypervolume, igd};
use imoabc_core::problems::zdt::{ZDT3_FRONT_INTERVALS, ZDT6_MIN_F1};
use imoabc_core::problems::{Rastrigin, Rosenbrock, Sphere, TestProblem, Uf, Zdt};
use imoabc_core::Problem;
use std::f64::consts::PI;

const TOL: f64 = 1e-12;

fn eval<P: Problem>(p: &P, x: &[f64]) -> Vec<f64> {
    let mut f = vec![f64::NAN; p.n_objectives()];
    assert_eq!(p.evaluate(x, &mut f), 0.0);
    f
}

/// A point of UF`k`'s Pareto set (report, Section "Pareto set") for the given leading
/// variables.
fn uf_pareto_set_point(k: usize, n: usize, lead: &[f64]) -> Vec<f64> {
    let nf = n as f64;
    let mut x = vec![0.0; n];
    x[..lead.len()].copy_from_slice(lead);
    let x1 = lead[0];
    for (idx, xj) in x.iter_mut().enumerate().skip(lead.len()) {
        let j = (idx + 1) as f64;
        *xj = match k {
            2 => {
                let a = 0.3 * x1 * (x1 * (24.0 * PI * x1 + 4.0 * j * PI / nf).cos() + 2.0);
                let phase = 6.0 * PI * x1 + j * PI / nf;
                if (idx + 1) % 2 == 0 {
                    a * phase.sin()
                } else {
                    a * phase.cos()
                }
            }
            3 => x1.powf(0.5 * (1.0 + 3.0 * (j - 2.0) / (nf - 2.0))),
            8..=10 => 2.0 * lead[1] * (2.0 * PI * x1 + j * PI / nf).sin(),
            _ => (6.0 * PI * x1 + j * PI / nf).sin(),
        };
    }
    x
}

fn lies_in_box<P: Problem>(p: &P, x: &[f64]) -> bool {
    p.bounds()
        .iter()
        .zip(x)
        .all(|(&(lo, hi), &v)| lo <= v && v <= hi)
}

/// `a` weakly dominates `b` with at least one strict improvement.
fn dominates(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}

fn assert_mutually_non_dominated(front: &[Vec<f64>], what: &str) {
    for (i, a) in front.iter().enumerate() {
        for (j, b) in front.iter().enumerate() {
            assert!(i == j || !dominates(a, b), "{what}: {a:?} dominates {b:?}");
        }
    }
}

/// The analytic relation of UF`k`'s front; `Ok` when `f` lies on it.
fn on_uf_front(k: usize, f: &[f64], tol: f64) -> bool {
    let in_unit = f.iter().all(|&v| (-tol..=1.0 + tol).contains(&v));
    in_unit
        && match k {
            1..=3 => (f[1] - (1.0 - f[0].max(0.0).sqrt())).abs() <= tol,
            4 => (f[1] - (1.0 - f[0] * f[0])).abs() <= tol,
            5 => {
                let i = (f[0] * 20.0).round();
                (f[0] - i / 20.0).abs() <= tol && (f[1] - (1.0 - f[0])).abs() <= tol
            }
            6 => {
                let in_piece = f[0].abs() <= tol
                    || (0.25 - tol..=0.5 + tol).contains(&f[0])
                    || (0.75 - tol..=1.0 + tol).contains(&f[0]);
                in_piece && (f[1] - (1.0 - f[0])).abs() <= tol
            }
            7 => (f[1] - (1.0 - f[0])).abs() <= tol,
            9 => {
                let on_plane = (f[0] + f[1] + f[2] - 1.0).abs() <= tol;
                let s = 1.0 - f[2];
                on_plane && (f[0] <= s / 4.0 + tol || f[0] >= 0.75 * s - tol)
            }
            _ => ((f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt() - 1.0).abs() <= tol,
        }
}

#[test]
fn uf_pareto_set_points_map_onto_the_front() {
    for k in 1..=10 {
        for n in [if k <= 7 { 3 } else { 5 }, 10, 30] {
            let uf = Uf::new(k, n).unwrap();
            for s in 0..=40 {
                let t = s as f64 / 40.0;
                let lead: Vec<f64> = match k {
                    // UF5: only x1 = i/20 is Pareto optimal; UF6: x1 in {0} ∪ [1/4,1/2] ∪ [3/4,1].
                    5 => vec![(s / 2) as f64 / 20.0],
                    6 => vec![[0.0, 0.25 + 0.25 * t, 0.75 + 0.25 * t][s % 3]],
                    // UF9: x1 in [0, 1/4] ∪ [3/4, 1].
                    9 => vec![
                        if s % 2 == 0 {
                            0.25 * t
                        } else {
                            0.75 + 0.25 * t
                        },
                        t,
                    ],
                    8 | 10 => vec![t, 1.0 - t * t],
                    _ => vec![t],
                };
                let x = uf_pareto_set_point(k, n, &lead);
                assert!(lies_in_box(&uf, &x), "uf{k}: {x:?} outside the box");
                let f = eval(&uf, &x);
                assert!(
                    on_uf_front(k, &f, 1e-9),
                    "uf{k} n={n} x1={}: f={f:?}",
                    lead[0]
                );
            }
        }
    }
}

#[test]
fn uf1_hand_checked_point() {
    // x1 = 0.25, x_j = sin(6π·0.25 + jπ/n): f = (0.25, 1 − 0.5).
    let uf = Uf::standard(1).unwrap();
    let x = uf_pareto_set_point(1, 30, &[0.25]);
    let f = eval(&uf, &x);
    assert!(
        (f[0] - 0.25).abs() < TOL && (f[1] - 0.5).abs() < TOL,
        "{f:?}"
    );
    // Moving one odd variable by 0.1 adds 2·0.01/14 to f1 (|J1| = 14 for n = 30).
    let mut y = x.clone();
    y[2] += 0.1;
    let g = eval(&uf, &y);
    assert!((g[0] - (0.25 + 2.0 * 0.01 / 14.0)).abs() < TOL, "{g:?}");
    assert!((g[1] - 0.5).abs() < TOL);
}

#[test]
fn uf_front_samples_lie_on_the_analytic_front() {
    for k in 1..=10 {
        let uf = Uf::standard(k).unwrap();
        let front = uf.pareto_front(1000);
        match k {
            5 => assert_eq!(front.len(), 21),
            1..=7 => assert_eq!(front.len(), 1000, "uf{k}"),
            _ => assert!(
                (900..=1100).contains(&front.len()),
                "uf{k}: {} points",
                front.len()
            ),
        }
        for f in &front {
            assert_eq!(f.len(), uf.n_objectives());
            assert!(on_uf_front(k, f, TOL), "uf{k}: {f:?} is not on the front");
        }
        assert_mutually_non_dominated(&front, &format!("uf{k}"));
        assert_eq!(igd(&front, &front), 0.0, "uf{k}");
        assert_eq!(uf.reference_front(), front);
        assert!(uf.pareto_front(0).is_empty());
    }
}

#[test]
fn front_extremes_are_included() {
    let has = |front: &[Vec<f64>], p: &[f64]| {
        front
            .iter()
            .any(|f| f.iter().zip(p).all(|(a, b)| (a - b).abs() < TOL))
    };
    for k in [1, 2, 3, 4, 7] {
        let front = Uf::standard(k).unwrap().pareto_front(1000);
        assert!(
            has(&front, &[0.0, 1.0]) && has(&front, &[1.0, 0.0]),
            "uf{k}"
        );
    }
    let uf6 = Uf::standard(6).unwrap().pareto_front(1000);
    for p in [
        [0.0, 1.0],
        [0.25, 0.75],
        [0.5, 0.5],
        [0.75, 0.25],
        [1.0, 0.0],
    ] {
        assert!(has(&uf6, &p), "uf6 misses {p:?}");
    }
    for k in [8, 9, 10] {
        let front = Uf::standard(k).unwrap().pareto_front(1000);
        for p in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
            assert!(has(&front, &p), "uf{k} misses {p:?}");
        }
    }
    let uf9 = Uf::standard(9).unwrap().pareto_front(1000);
    assert!(has(&uf9, &[0.25, 0.75, 0.0]) && has(&uf9, &[0.75, 0.25, 0.0]));
    // Nothing of UF9's gap 1/4 < f1/(1 − f3) < 3/4.
    assert!(uf9.iter().all(|f| {
        let s = 1.0 - f[2];
        s == 0.0 || f[0] / s <= 0.25 + TOL || f[0] / s >= 0.75 - TOL
    }));
}

/// Consecutive distances of a sampled curve piece are equal to within `ratio`.
fn assert_even(front: &[Vec<f64>], ratio: f64, what: &str) {
    let gaps: Vec<f64> = front
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .collect();
    let max = gaps.iter().copied().fold(0.0, f64::max);
    let min = gaps.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(max / min < ratio, "{what}: gaps from {min} to {max}");
}

#[test]
fn continuous_fronts_are_evenly_spaced_by_arc_length() {
    for k in [1, 4, 7] {
        assert_even(
            &Uf::standard(k).unwrap().pareto_front(1000),
            1.01,
            &format!("uf{k}"),
        );
    }
    for k in [1, 2, 6] {
        assert_even(
            &Zdt::standard(k).unwrap().pareto_front(500),
            1.01,
            &format!("zdt{k}"),
        );
    }
    // UF6: the two segments have equal length and get equal spacing.
    let uf6 = Uf::standard(6).unwrap().pareto_front(201);
    assert_eq!(uf6.len(), 201);
    assert_eq!(uf6[0], vec![0.0, 1.0]);
    assert_even(&uf6[1..101], 1.0001, "uf6 first segment");
    assert_even(&uf6[101..], 1.0001, "uf6 second segment");
}

#[test]
fn sphere_front_is_spread_evenly() {
    // Nearest-neighbour distances on the UF8 front vary little.
    let front = Uf::standard(8).unwrap().pareto_front(1000);
    let nearest: Vec<f64> = front
        .iter()
        .enumerate()
        .map(|(i, a)| {
            front
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, b)| {
                    a.iter()
                        .zip(b)
                        .map(|(x, y)| (x - y) * (x - y))
                        .sum::<f64>()
                        .sqrt()
                })
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    let max = nearest.iter().copied().fold(0.0, f64::max);
    let min = nearest.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(
        max / min < 2.5,
        "nearest-neighbour distances from {min} to {max}"
    );
}

#[test]
fn zdt_pareto_set_points_map_onto_the_front() {
    for k in [1, 2, 3, 4, 6] {
        let zdt = Zdt::standard(k).unwrap();
        let n = zdt.dimension();
        for s in 0..=50 {
            let mut x = vec![0.0; n];
            x[0] = s as f64 / 50.0;
            let f = eval(&zdt, &x);
            let expected = match k {
                2 | 6 => 1.0 - f[0] * f[0],
                3 => 1.0 - f[0].sqrt() - f[0] * (10.0 * PI * f[0]).sin(),
                _ => 1.0 - f[0].sqrt(),
            };
            assert!((f[1] - expected).abs() < TOL, "zdt{k}: {f:?}");
            if k == 6 {
                assert!(f[0] >= ZDT6_MIN_F1 - TOL);
            } else {
                assert_eq!(f[0], x[0]);
            }
        }
    }
}

#[test]
fn zdt_hand_checked_values() {
    // ZDT1 with n = 2 at (0.25, 0.5): g = 1 + 9·0.5 = 5.5, f2 = 5.5 (1 − sqrt(0.25/5.5)).
    let f = eval(&Zdt::new(1, 2).unwrap(), &[0.25, 0.5]);
    assert!((f[1] - 5.5 * (1.0 - (0.25f64 / 5.5).sqrt())).abs() < TOL);
    // ZDT4 with n = 3 at (0.5, 1, 0): g = 1 + 20 + (1 − 10) + (0 − 10) = 2,
    // f2 = 2 (1 − sqrt(0.25)) = 1.
    let f = eval(&Zdt::new(4, 3).unwrap(), &[0.5, 1.0, 0.0]);
    assert!((f[1] - 1.0).abs() < TOL, "{f:?}");
    // ZDT6's smallest f1.
    let f = eval(
        &Zdt::new(6, 10).unwrap(),
        &[0.081_457_796_879_983_56; 1]
            .iter()
            .chain(&[0.0; 9])
            .copied()
            .collect::<Vec<_>>(),
    );
    assert!((f[0] - ZDT6_MIN_F1).abs() < TOL, "{f:?}");
}

#[test]
fn zdt_fronts_lie_on_their_curves() {
    for k in [1, 2, 3, 4, 6] {
        let zdt = Zdt::standard(k).unwrap();
        let front = zdt.pareto_front(1000);
        assert_eq!(front.len(), 1000, "zdt{k}");
        for f in &front {
            let expected = match k {
                2 | 6 => 1.0 - f[0] * f[0],
                3 => 1.0 - f[0].sqrt() - f[0] * (10.0 * PI * f[0]).sin(),
                _ => 1.0 - f[0].sqrt(),
            };
            assert!((f[1] - expected).abs() < TOL, "zdt{k}: {f:?}");
            let lo = if k == 6 { ZDT6_MIN_F1 } else { 0.0 };
            assert!(f[0] >= lo - TOL && f[0] <= 1.0 + TOL);
            if k == 3 {
                assert!(
                    ZDT3_FRONT_INTERVALS
                        .iter()
                        .any(|&(a, b)| f[0] >= a - TOL && f[0] <= b + TOL),
                    "zdt3 {f:?} outside the pieces"
                );
            }
        }
        if k == 3 {
            // The left end of each later piece ties in f2 with the right end of the
            // previous one (weakly dominated, kept as usual): check strict dominance.
            for a in &front {
                for b in &front {
                    assert!(
                        !(a[0] < b[0] - 1e-9 && a[1] < b[1] - 1e-9),
                        "zdt3: {a:?} dominates {b:?}"
                    );
                }
            }
            // The tie: equal f2 at the ends of consecutive pieces.
            let (a, b) = (ZDT3_FRONT_INTERVALS[0].1, ZDT3_FRONT_INTERVALS[1].0);
            let h = |f1: f64| 1.0 - f1.sqrt() - f1 * (10.0 * PI * f1).sin();
            assert!((h(a) - h(b)).abs() < 1e-14);
        } else {
            assert_mutually_non_dominated(&front, &format!("zdt{k}"));
        }
        assert_eq!(igd(&front, &front), 0.0);
    }
}

#[test]
fn zdt3_gaps_are_dominated_by_the_pieces() {
    // Curve points between the pieces are dominated by a front point: the pieces
    // are the whole front.
    let front = Zdt::standard(3).unwrap().pareto_front(2000);
    let curve = |f1: f64| vec![f1, 1.0 - f1.sqrt() - f1 * (10.0 * PI * f1).sin()];
    for w in ZDT3_FRONT_INTERVALS.windows(2) {
        let (end, start) = (w[0].1, w[1].0);
        for s in 1..10 {
            let p = curve(end + (start - end) * s as f64 / 10.0);
            assert!(
                front.iter().any(|q| dominates(q, &p)),
                "{p:?} not dominated"
            );
        }
    }
    let p = curve(0.9);
    assert!(front.iter().any(|q| dominates(q, &p)));
    // The intervals are the standard ones to 10 digits.
    let standard = [
        (0.0, 0.0830015349),
        (0.1822287280, 0.2577623634),
        (0.4093136748, 0.4538821041),
        (0.6183967944, 0.6525117038),
        (0.8233317983, 0.8518328654),
    ];
    for (&(a, b), &(c, d)) in ZDT3_FRONT_INTERVALS.iter().zip(&standard) {
        assert!((a - c).abs() < 5e-11 && (b - d).abs() < 5e-11);
    }
}

#[test]
fn hypervolume_of_analytic_fronts_approaches_the_integral() {
    // ZDT1 front f2 = 1 − √f1 with r = (1.1, 1.1):
    // ∫₀¹ (1.1 − (1 − √f1)) df1 + 0.1·1.1 = 0.1 + 2/3 + 0.11.
    let exact = 0.1 + 2.0 / 3.0 + 0.11;
    let zdt1 = Zdt::standard(1).unwrap();
    let coarse = hypervolume(&zdt1.pareto_front(100), &[1.1, 1.1]).unwrap();
    let fine = hypervolume(&zdt1.pareto_front(1000), &[1.1, 1.1]).unwrap();
    assert!(coarse < fine && fine < exact, "{coarse} {fine} {exact}");
    assert!(exact - fine < 1e-3, "{fine} vs {exact}");
    // ZDT2 front f2 = 1 − f1²: 0.1 + 1/3 + 0.11.
    let exact = 0.1 + 1.0 / 3.0 + 0.11;
    let hv = hypervolume(&Zdt::standard(2).unwrap().pareto_front(1000), &[1.1, 1.1]).unwrap();
    assert!(hv < exact && exact - hv < 1e-3, "{hv} vs {exact}");
    // UF8 sphere octant with r = (1.1, 1.1, 1.1): 1.1³ − π/6 (the dominated region is
    // the part of the box outside the unit ball).
    let exact = 1.1f64.powi(3) - PI / 6.0;
    let hv = hypervolume(&Uf::standard(8).unwrap().pareto_front(1000), &[1.1; 3]).unwrap();
    assert!(hv < exact && exact - hv < 0.03, "{hv} vs {exact}");
}

#[test]
fn single_objective_optima() {
    let sphere = Sphere::new(5).unwrap();
    let rastrigin = Rastrigin::new(5).unwrap();
    let rosenbrock = Rosenbrock::new(5).unwrap();
    assert_eq!(eval(&sphere, &[0.0; 5]), vec![0.0]);
    assert_eq!(eval(&rastrigin, &[0.0; 5]), vec![0.0]);
    assert_eq!(eval(&rosenbrock, &[1.0; 5]), vec![0.0]);
    assert!((eval(&sphere, &[1.0, 2.0, 0.0, 0.0, -1.0])[0] - 6.0).abs() < TOL);
    // Rastrigin at integers: 10n + Σ (x² − 10) = Σ x².
    assert!((eval(&rastrigin, &[1.0, -2.0, 0.0, 0.0, 0.0])[0] - 5.0).abs() < 1e-9);
    // Rosenbrock at 0: Σ_{i<n} 1 = n − 1.
    assert!((eval(&rosenbrock, &[0.0; 5])[0] - 4.0).abs() < TOL);
    for p in [
        &sphere as &dyn TestProblem,
        &rastrigin as &dyn TestProblem,
        &rosenbrock as &dyn TestProblem,
    ] {
        assert_eq!(p.pareto_front(1000), vec![vec![0.0]]);
        assert_eq!(p.n_objectives(), 1);
        assert_eq!(p.bounds().len(), 5);
    }
    assert_eq!(sphere.bounds()[0], (-5.12, 5.12));
    assert_eq!(rosenbrock.bounds()[0], (-5.0, 10.0));
}
