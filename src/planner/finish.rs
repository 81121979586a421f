//! From the optimizer's feasible set to ranked routes: tightening, measuring, filling
//! the front's clearance gaps, tightening the front in rounds, merging and ranking by
//! fuzzy membership.

use super::problem::PathProblem;
use super::result::Route;
use super::smooth::{turning, FilletedPath};
use super::{guides, polish, rounds, weighted_polish};
use imoabc_core::pareto::fuzzy_membership;
use imoabc_core::Solution;
use imoabc_geometry::{ObstacleMap, Point};

/// A guided front is filled up to this many routes (where the corridors allow) by
/// `fill_front`.
pub const FILL_ROUTES: usize = 20;

/// A route measured for the result: its polyline, length, safety and smoothness (of the
/// filleted path when there is one) and its objective values (each in its own direction).
pub(super) struct Measured {
    pub(super) points: Vec<Point>,
    pub(super) length: f64,
    pub(super) safety: f64,
    pub(super) smoothness: f64,
    pub(super) values: Vec<f64>,
    pub(super) fillet: Option<FilletedPath>,
}

impl Measured {
    /// The objective values as the optimizers see them (all minimised).
    fn minimised(&self, problem: &PathProblem<'_>) -> Vec<f64> {
        problem
            .objectives()
            .iter()
            .zip(&self.values)
            .map(|(o, &v)| o.direction().minimised(v))
            .collect()
    }
}

/// Measures a collision-free polyline of clearance `safety`: as it is, or through its
/// filleted path when the problem has a minimum turn radius (`None` when that path cannot
/// be made or collides, see [`PathProblem`], or when an objective is not finite on it).
pub(super) fn measure(
    problem: &PathProblem<'_>,
    points: Vec<Point>,
    safety: f64,
) -> Option<Measured> {
    let smoothness = turning(&points);
    let fillet = match problem.fillet(&points) {
        None => None,
        Some(Err(_)) => return None,
        Some(Ok(path)) => Some(path),
    };
    let (length, safety, values) = {
        let view = problem.view(&points);
        let view = match &fillet {
            None => view.with_clearance(safety),
            Some(path) => view.with_fillet(path),
        };
        if fillet
            .as_ref()
            .is_some_and(|path| view.clearance() <= path.tolerance)
        {
            return None;
        }
        let values = problem.values(&view)?;
        (view.length(), view.clearance(), values)
    };
    Some(Measured {
        points,
        length,
        safety,
        smoothness,
        values,
        fillet,
    })
}

/// Fills the largest safety gaps of a guided front: while it has fewer than
/// [`FILL_ROUTES`] non-dominated routes, the route below the widest remaining gap is
/// [`polish::inflate`]d to the gap's middle clearance (same corridor, tightened) and
/// string-pulled at it; a result shorter than the route above the gap is a new Pareto
/// route, else the gap is left. Each gap is tried once, so this ends after at most
/// `2 · FILL_ROUTES` inflations. Gaps are those of the (length, safety) projection,
/// whatever the objectives. Returns the number of gaps tried.
pub(super) fn fill_front(problem: &PathProblem<'_>, routes: &mut Vec<Measured>) -> usize {
    let map = problem.map();
    let mut tried: Vec<(f64, f64)> = Vec::new();
    for _ in 0..2 * FILL_ROUTES {
        // The non-dominated routes by rising safety (and length).
        let objective = |i: usize| [routes[i].length, -routes[i].safety];
        let mut front: Vec<usize> = (0..routes.len())
            .filter(|&i| {
                !(0..routes.len())
                    .any(|j| imoabc_core::pareto::pareto_dominates(&objective(j), &objective(i)))
            })
            .collect();
        front.sort_by(|&a, &b| routes[a].safety.total_cmp(&routes[b].safety));
        front.dedup_by(|a, b| {
            routes[*a].length == routes[*b].length && routes[*a].safety == routes[*b].safety
        });
        if front.len() >= FILL_ROUTES {
            return tried.len();
        }
        let gap = front
            .windows(2)
            .map(|w| (w[0], w[1]))
            .filter(|&(lo, hi)| !tried.contains(&(routes[lo].safety, routes[hi].safety)))
            .max_by(|a, b| {
                (routes[a.1].safety - routes[a.0].safety)
                    .total_cmp(&(routes[b.1].safety - routes[b.0].safety))
            });
        let Some((lo, hi)) = gap else {
            return tried.len();
        };
        tried.push((routes[lo].safety, routes[hi].safety));
        let target = 0.5 * (routes[lo].safety + routes[hi].safety);
        // String-pulled at the target: inflation subdivides the route twice, and a route
        // filled from a filled one would grow fourfold again (on the narrow maze, routes
        // of 47,745 points).
        let Some(points) =
            polish::inflate(map, &routes[lo].points, target).map(|p| guides::pull(map, &p, target))
        else {
            continue;
        };

        if map.polyline_collides(&points) {
            continue;
        }
        let safety = problem.safety_of(&points);
        let Some(m) = measure(problem, points, safety) else {
            continue;
        };
        if m.safety > routes[lo].safety && m.length < routes[hi].length {
            routes.push(m);
        }
    }
    tried.len()
}

/// How much worse (relative) [`tighten_front`] lets an objective come out of a tightening
/// that keeps it by construction: the measured clearance of a tightened route is its
/// target within a few units in the last place.
const ROUNDING: f64 = 1e-12;

/// The routes of `measured` that no other dominates, [`rounds::tighten_in_rounds`] at
/// their own safety: each is replaced when the result measures and no objective comes out
/// worse beyond [`ROUNDING`] (the caller's objectives are all kept by tightening).
pub(super) fn tighten_front(problem: &PathProblem<'_>, measured: &mut [Measured]) {
    use rayon::prelude::*;
    let map = problem.map();
    let values: Vec<Vec<f64>> = measured.iter().map(|m| m.minimised(problem)).collect();
    let dominated = |i: usize| {
        values
            .iter()
            .any(|v| imoabc_core::pareto::pareto_dominates(v, &values[i]))
    };
    let front: Vec<usize> = (0..measured.len()).filter(|&i| !dominated(i)).collect();
    let better: Vec<(usize, Measured)> = front
        .par_iter()
        .filter_map(|&i| {
            let m = &measured[i];
            let points = rounds::tighten_in_rounds(map, &m.points, m.safety);
            let points = touching_free(map, points)?;
            let safety = problem.safety_of(&points);
            let t = measure(problem, points, safety)?;
            let (old, new) = (&values[i], t.minimised(problem));
            let no_worse = new
                .iter()
                .zip(old)
                .all(|(n, o)| *n <= o + ROUNDING * o.abs().max(1.0));
            no_worse.then_some((i, t))
        })
        .collect();
    for (i, t) in better {
        measured[i] = t;
    }
}

/// The route itself when it is collision-free; else, when it only touches obstacles by
/// rounding (its inside length within [`inside_tolerance`](crate::roadmap::inside_tolerance)
/// of zero on every segment: waypoints on a guide's segment between obstacle corners lie
/// a few ulps off it), the route without its waypoints that lie within rounding of the
/// segment between their neighbours, if that is collision-free; else `None`.
///
/// Waypoints are dropped one at a time while the segment that replaces them is
/// collision-free; when that leaves a collision (a run of waypoints along a segment that
/// grazes obstacle corners, where every shorter replacement grazes them too), the whole
/// run is dropped at once, which gives back the segment between the guide's own corners.
pub(super) fn touching_free(map: &ObstacleMap, route: Vec<Point>) -> Option<Vec<Point>> {
    if !map.polyline_collides(&route) {
        return Some(route);
    }
    let grazes = route.windows(2).all(|w| {
        map.segment_inside_length(w[0], w[1]) <= crate::roadmap::inside_tolerance(w[0], w[1])
    });
    if !grazes {
        return None;
    }
    [true, false]
        .into_iter()
        .map(|checked| without_rounding_bends(map, &route, checked))
        .find(|kept| !map.polyline_collides(kept))
}

/// `route` without the waypoints that lie within rounding of the segment between their
/// kept neighbours; with `checked`, only where that segment is collision-free.
fn without_rounding_bends(map: &ObstacleMap, route: &[Point], checked: bool) -> Vec<Point> {
    let mut kept: Vec<Point> = Vec::with_capacity(route.len());
    for &q in route {
        while let [.., a, m] = kept[..] {
            let off = crate::roadmap::segment_box_dist2(a, q, m, m).sqrt();
            if off <= crate::roadmap::inside_tolerance(a, q)
                && !(checked && map.segment_collides(a, q))
            {
                kept.pop();
            } else {
                break;
            }
        }
        kept.push(q);
    }
    kept
}

/// `points` subdivided (midpoints inserted) until it has at least `least` points; as it is
/// when the subdivided route collides (a midpoint is a rounding off its segment: on a
/// route that touches an obstacle's corner it may cut into it).
pub(super) fn with_least_points(map: &ObstacleMap, points: Vec<Point>, least: usize) -> Vec<Point> {
    if points.len() >= least {
        return points;
    }
    let mut more = polish::subdivide(&points);
    while more.len() < least {
        more = polish::subdivide(&more);
    }
    if map.polyline_collides(&more) {
        points
    } else {
        more
    }
}

/// Turns the optimizer's feasible set into routes: re-evaluates the objectives on the
/// decoded waypoints (after [`polish::tighten`]ing each at its own safety when `tighten`
/// is set; tightening keeps length and clearance from getting worse, so with any other
/// objective, or a minimum turn radius, the untightened route is offered too), drops any
/// route that an exact segment test finds colliding (none should) or whose fillets fail,
/// fills the largest safety gaps of a guided front that has safety as an objective
/// ([`fill_front`]); where every objective is kept by tightening and there is no minimum
/// turn radius, tightens the front's routes further in rounds ([`tighten_front`]) and
/// fills again; merges routes with the same rounded objectives, keeps the non-dominated
/// ones and ranks them by fuzzy membership over the plan's objectives.
pub(super) fn routes_of(
    problem: &PathProblem<'_>,
    solutions: &[Solution],
    tighten: bool,
) -> Vec<Route> {
    use rayon::prelude::*;
    let map = problem.map();
    let tightening_keeps_all = problem.objectives().iter().all(|o| o.kept_by_tightening());
    let keep_raw = !tighten || !tightening_keeps_all || problem.min_turn_radius() > 0.0;
    let measured: Vec<Vec<Measured>> = solutions
        .par_iter()
        .map(|s| {
            let mut out = Vec::new();
            let Some(raw) = touching_free(map, problem.route(&s.x)) else {
                return out;
            };
            let raw_safety = problem.safety_of(&raw);
            if tighten {
                let mut points = polish::subdivide(&raw);
                polish::tighten(map, &mut points, raw_safety);
                if let Some(points) = touching_free(map, points) {
                    let safety = problem.safety_of(&points);
                    out.extend(measure(problem, points, safety));
                }
            }
            if keep_raw {
                out.extend(measure(problem, raw, raw_safety));
            }
            out
        })
        .collect();
    let mut measured: Vec<Measured> = measured.into_iter().flatten().collect();
    let fills = tighten && problem.objectives().iter().any(|o| o.is_clearance());
    if fills {
        fill_front(problem, &mut measured);
    }
    if weighted_polish::applies(problem) {
        let routes: Vec<(&[Point], &[f64])> = measured
            .iter()
            .map(|m| (m.points.as_slice(), m.values.as_slice()))
            .collect();
        let polished: Vec<Measured> = weighted_polish::polish_front(problem, &routes)
            .into_par_iter()
            .filter_map(|points| {
                let safety = problem.safety_of(&points);
                measure(problem, points, safety)
            })
            .collect();
        measured.extend(polished);
    }
    if tighten && tightening_keeps_all && problem.min_turn_radius() == 0.0 {
        tighten_front(problem, &mut measured);
        if fills {
            fill_front(problem, &mut measured);
        }
    }
    let mut routes: Vec<(Route, Vec<f64>)> = Vec::new();
    // Every route has at least the encoding's waypoints, as decoded routes do; a filled
    // route (string-pulled) may have fewer, and gets midpoints (the route does not change)
    // unless they would collide.
    let least = problem.decoder().waypoints() + 2;
    for mut m in measured {
        m.points = with_least_points(map, m.points, least);
        let v = m.minimised(problem);
        let key = |v: &[f64]| v.iter().map(|x| (x * 1e9).round()).collect::<Vec<f64>>();
        if routes.iter().any(|(_, w)| key(w) == key(&v)) {
            continue;
        }
        routes.push((
            Route {
                rank: 0,
                waypoints: m.points.iter().map(|p| [p.x, p.y]).collect(),
                length: m.length,
                safety: m.safety,
                smoothness: m.smoothness,
                objectives: problem
                    .objectives()
                    .names()
                    .into_iter()
                    .zip(m.values)
                    .collect(),
                membership: 0.0,
                fillet: m.fillet,
            },
            v,
        ));
    }
    // Keep only the non-dominated routes.
    let keep: Vec<bool> = routes
        .iter()
        .map(|(_, a)| {
            !routes
                .iter()
                .any(|(_, b)| imoabc_core::pareto::pareto_dominates(b, a))
        })
        .collect();
    let kept: Vec<(Route, Vec<f64>)> = routes
        .into_iter()
        .zip(keep)
        .filter(|(_, k)| *k)
        .map(|(r, _)| r)
        .collect();
    let refs: Vec<&[f64]> = kept.iter().map(|(_, v)| v.as_slice()).collect();
    let memberships = fuzzy_membership(&refs);
    let mut kept: Vec<Route> = kept
        .into_iter()
        .zip(memberships)
        .map(|((mut r, _), m)| {
            r.membership = m;
            r
        })
        .collect();
    kept.sort_by(|a, b| {
        b.membership
            .total_cmp(&a.membership)
            .then(a.length.total_cmp(&b.length))
    });
    for (i, r) in kept.iter_mut().enumerate() {
        r.rank = i + 1;
    }
    kept
}
