//! The path-planning problem (paper §2.2): length × safety, with the length of the
//! route inside obstacles or outside the map as its constraint violation.

use super::encoding::Decoder;
use super::segment_cache::{Known, SegmentCache};
use super::smooth::{fillet, fillet_tolerance, FilletFailure, FilletedPath};
use crate::objectives::{ObjectiveSet, RouteView};
use imoabc_core::Problem;
use imoabc_geometry::{ObstacleMap, Point};

/// Violation charged to a route whose only contact with the obstacles is passing through
/// a pinch point (two diagonal obstacle pixels): its inside length is zero, yet it
/// collides (ARCHITECTURE.md, "Maps and geometry").
pub const PINCH_VIOLATION: f64 = 1e-6;

/// The path problem on one map between one start and goal, for one encoding.
///
/// * Objectives: those of its [`ObjectiveSet`] (length and safety, eq. 4, by default),
///   each seen by the optimizers as minimised ([`Direction::minimised`]).
/// * Violation: the length of the route inside obstacles plus the length outside the
///   map box, plus [`PINCH_VIOLATION`] when it passes through a pinch point only.
/// * With a minimum turn radius R > 0 ([`PathProblem::with_min_turn_radius`]): the
///   objectives see the filleted path ([`fillet`], [`RouteView::with_fillet`]), and a
///   route whose corners cannot all be filleted collision-free with radius ≥ R is
///   infeasible, its violation being [`FilletFailure::violation`].
///
/// [`Direction::minimised`]: crate::objectives::Direction::minimised
pub struct PathProblem<'m> {
    map: &'m ObstacleMap,
    decoder: Decoder,
    safety_cap: f64,
    objectives: ObjectiveSet,
    min_turn_radius: f64,
    tolerance: f64,
    /// The first objective value found not finite: (objective name, value).
    failure: std::sync::OnceLock<(String, f64)>,
    /// What the evaluations learnt of single segments' clearance.
    segments: SegmentCache,
}

impl<'m> PathProblem<'m> {
    /// The problem for `decoder`'s start, goal and encoding on `map`; clearance (the
    /// safety objective, eq. 6) is capped at `safe_distance` when given (eq. 6's const) and
    /// at the map box diagonal otherwise.
    pub fn new(
        map: &'m ObstacleMap,
        decoder: Decoder,
        safe_distance: Option<f64>,
        objectives: ObjectiveSet,
    ) -> Self {
        let b = map.bounds();
        let diagonal = (b.max - b.min).norm();
        let safety_cap = safe_distance.map_or(diagonal, |d| d.min(diagonal));
        let decoder_segments = decoder.waypoints() + 1;
        Self {
            map,
            decoder,
            safety_cap,
            objectives,
            min_turn_radius: 0.0,
            tolerance: fillet_tolerance(map),
            failure: std::sync::OnceLock::new(),
            segments: SegmentCache::for_routes_of(decoder_segments),
        }
    }

    /// The same problem for a robot of minimum turn radius `radius` (0: no fillets, the
    /// routes as polylines). `radius` must be finite and non-negative.
    pub fn with_min_turn_radius(mut self, radius: f64) -> Self {
        self.min_turn_radius = radius;
        self
    }

    /// The minimum turn radius (0: none).
    pub fn min_turn_radius(&self) -> f64 {
        self.min_turn_radius
    }

    /// The objectives.
    pub fn objectives(&self) -> &ObjectiveSet {
        &self.objectives
    }

    /// The cap on clearance.
    pub fn safety_cap(&self) -> f64 {
        self.safety_cap
    }

    /// The view the objectives get of the route through `points`.
    pub fn view<'a>(&'a self, points: &'a [Point]) -> RouteView<'a> {
        RouteView::new(self.map, points, self.safety_cap).with_cache(&self.segments)
    }

    /// The filleted path of the route through `points` for this problem's minimum turn
    /// radius (`None` when there is none).
    pub fn fillet(&self, points: &[Point]) -> Option<Result<FilletedPath, FilletFailure>> {
        (self.min_turn_radius > 0.0)
            .then(|| fillet(self.map, points, self.min_turn_radius, self.tolerance))
    }

    /// The objective values of `route`, each in its own direction; `None`, with the first
    /// such value remembered ([`failure`](Self::failure)), when one is not a finite number.
    pub fn values(&self, route: &RouteView<'_>) -> Option<Vec<f64>> {
        self.values_given(route, &[])
    }

    /// [`values`](Self::values), taking `given[k]` for objective `k` where it is `Some`.
    fn values_given(&self, route: &RouteView<'_>, given: &[Option<f64>]) -> Option<Vec<f64>> {
        let values = self.objectives.evaluate_given(route, given);
        match values.iter().position(|v| !v.is_finite()) {
            None => Some(values),
            Some(k) => {
                let name = self.objectives.get(k).map_or("?", |o| o.name()).to_string();
                let _ = self.failure.set((name, values[k]));
                None
            }
        }
    }

    /// The objectives of `route` as the optimizers see them (all minimised) into `out`;
    /// `false` when one is not a finite number (see [`values`](Self::values)).
    pub fn score(&self, route: &RouteView<'_>, out: &mut [f64]) -> bool {
        self.score_given(route, &[], out)
    }

    /// [`score`](Self::score), taking `given[k]` for objective `k` where it is `Some`.
    fn score_given(&self, route: &RouteView<'_>, given: &[Option<f64>], out: &mut [f64]) -> bool {
        let Some(values) = self.values_given(route, given) else {
            return false;
        };
        for ((o, v), slot) in self.objectives.iter().zip(values).zip(out.iter_mut()) {
            *slot = o.direction().minimised(v);
        }
        true
    }

    /// The first objective that gave a value that is not a finite number, with the value.
    pub fn failure(&self) -> Option<&(String, f64)> {
        self.failure.get()
    }

    /// The decoder.
    pub fn decoder(&self) -> &Decoder {
        &self.decoder
    }

    /// The map.
    pub fn map(&self) -> &'m ObstacleMap {
        self.map
    }

    /// Violation of the route through `points`: its length inside obstacles (beyond
    /// rounding), outside the map box, or [`PINCH_VIOLATION`] for a pinch point alone.
    fn violation(&self, points: &[Point]) -> f64 {
        let mut violation = 0.0;
        for w in points.windows(2) {
            // An inside length within rounding of zero is a route that touches obstacles
            // (waypoints on a guide's segment between two obstacle corners are a few ulps
            // off it); `routes_of` string-pulls such a route before it is reported.
            let inside = self.segments.inside(w[0], w[1]).unwrap_or_else(|| {
                // A segment known to keep a positive distance from every obstacle (the
                // evaluation's clearance search just asked about most) has none of its
                // length inside one, nor along a wall of the box (which borders one).
                let apart = match self.segments.clearance(w[0], w[1]) {
                    Some(Known::Exactly(d)) => d > 0.0,
                    Some(Known::AtLeast(lo)) => lo > 0.0,
                    None => false,
                };
                let inside = if apart {
                    0.0
                } else {
                    self.map.segment_inside_length(w[0], w[1])
                };
                self.segments.put_inside(w[0], w[1], inside);
                inside
            });
            if inside > crate::roadmap::inside_tolerance(w[0], w[1]) {
                violation += inside;
            }
            violation += self.map.segment_outside_box_length(w[0], w[1]);
        }
        if violation == 0.0
            && points
                .windows(2)
                .any(|w| self.map.segment_touches_pinch(w[0], w[1]))
        {
            violation = PINCH_VIOLATION;
        }
        violation
    }

    /// The length of the route through `points` outside the map box.
    fn outside(&self, points: &[Point]) -> f64 {
        points
            .windows(2)
            .map(|w| self.map.segment_outside_box_length(w[0], w[1]))
            .sum()
    }

    /// `true` when any segment of route `x` meets an obstacle's interior.
    pub fn collides(&self, x: &[f64]) -> bool {
        self.map.polyline_collides(&self.decoder.route(x))
    }

    /// Safety (eq. 6–7) of route `x`: its clearance (the minimum over every segment),
    /// capped.
    pub fn safety(&self, x: &[f64]) -> f64 {
        self.safety_of(&self.decoder.route(x))
    }

    /// Safety of a route given by its points (start and goal included), capped like
    /// [`safety`](Self::safety).
    pub fn safety_of(&self, points: &[Point]) -> f64 {
        self.view(points).clearance()
    }

    /// The route's points.
    pub fn route(&self, x: &[f64]) -> Vec<Point> {
        self.decoder.route(x)
    }
}

impl Problem for PathProblem<'_> {
    fn dimension(&self) -> usize {
        self.decoder.dimension()
    }

    fn n_objectives(&self) -> usize {
        self.objectives.len()
    }

    fn bounds(&self) -> Vec<(f64, f64)> {
        self.decoder.bounds().to_vec()
    }

    /// The guided encoding starts from its guides (offsets 0); the paper's encodings from
    /// a uniform colony, as printed.
    fn initial_solutions(&self) -> Vec<Vec<f64>> {
        (0..self.decoder.guides())
            .filter_map(|g| self.decoder.guide_vector(g))
            .collect()
    }

    /// The objectives first, then the violation: a route whose clearance an objective has
    /// found positive has no length inside an obstacle and passes no pinch point, so its
    /// violation is only its length outside the box, and the costlier inside-length walk
    /// runs only for the others.
    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
        let points = self.decoder.route(x);
        if self.min_turn_radius > 0.0 {
            return self.evaluate_filleted(&points, objectives);
        }
        self.evaluate_polyline(&points, &[], objectives)
    }

    /// Objectives that want whole batches ([`RouteObjective::batched`]) score the batch's
    /// routes with one call each; the others, and the violation, per route as in
    /// [`evaluate`](Self::evaluate), in parallel when `parallel` is set. The same values as
    /// route by route, whatever the thread count; with a minimum turn radius, each route's
    /// filleted path is made first and the objectives score it.
    ///
    /// [`RouteObjective::batched`]: crate::objectives::RouteObjective::batched
    fn evaluate_batch(
        &self,
        batch: &mut [imoabc_core::Solution],
        parallel: bool,
    ) -> Result<(), imoabc_core::ProblemError> {
        use rayon::prelude::*;
        let batched: Vec<usize> = (0..self.objectives.len())
            .filter(|&k| self.objectives.get(k).is_some_and(|o| o.batched()))
            .collect();
        let parallel = parallel && batch.len() > 1;
        if batched.is_empty() {
            let one = |s: &mut imoabc_core::Solution| {
                s.violation = self.evaluate(&s.x, &mut s.objectives);
            };
            if parallel {
                batch.par_iter_mut().for_each(one);
            } else {
                batch.iter_mut().for_each(one);
            }
            return Ok(());
        }
        let routes: Vec<Vec<Point>> = if parallel {
            batch.par_iter().map(|s| self.decoder.route(&s.x)).collect()
        } else {
            batch.iter().map(|s| self.decoder.route(&s.x)).collect()
        };
        // With a minimum turn radius each route is scored on its filleted path or, while it
        // collides or cannot be filleted, on its polyline (`fillet_route`).
        let fillet_route =
            |p: &Vec<Point>| (self.min_turn_radius > 0.0).then(|| self.fillet_or_violation(p));
        let filleted: Vec<Option<Filleted>> = if parallel {
            routes.par_iter().map(fillet_route).collect()
        } else {
            routes.iter().map(fillet_route).collect()
        };
        let mut given = vec![vec![None; self.objectives.len()]; batch.len()];
        for &k in &batched {
            let views: Vec<RouteView<'_>> = routes
                .iter()
                .zip(&filleted)
                .map(|(p, f)| self.view_of(p, f.as_ref()))
                .collect();
            let mut out = vec![f64::NAN; batch.len()];
            if let Some(o) = self.objectives.get(k) {
                o.evaluate_batch(&views, &mut out);
            }
            for (g, v) in given.iter_mut().zip(out) {
                g[k] = Some(v);
            }
        }
        let one = |(i, s): (usize, &mut imoabc_core::Solution)| {
            let (points, given) = (&routes[i], &given[i]);
            s.violation = match &filleted[i] {
                Some(f) => self.score_filleted(points, f, given, &mut s.objectives),
                None => self.evaluate_polyline(points, given, &mut s.objectives),
            };
        };
        if parallel {
            batch.par_iter_mut().enumerate().for_each(one);
        } else {
            batch.iter_mut().enumerate().for_each(one);
        }
        Ok(())
    }
}

/// What a route under a minimum turn radius is scored on.
enum Filleted {
    /// Its polyline, which collides or cannot be filleted: the violation.
    Not(f64),
    /// Its filleted path.
    Path(FilletedPath),
}

impl PathProblem<'_> {
    /// [`Problem::evaluate`] of the polyline through `points`, taking `given[k]` for
    /// objective `k` where it is `Some`: the objectives first, then the violation.
    fn evaluate_polyline(
        &self,
        points: &[Point],
        given: &[Option<f64>],
        objectives: &mut [f64],
    ) -> f64 {
        self.segments.warm(points);
        let view = self.view(points);
        if !self.score_given(&view, given, objectives) {
            return f64::MAX;
        }
        match view.known_clearance() {
            Some(c) if c > 0.0 => self.outside(points),
            _ => self.violation(points),
        }
    }

    /// [`Problem::evaluate`] with fillets: the polyline's objectives and violation while it
    /// collides, else those of its filleted path, the fillet's failure being the violation.
    /// A filleted path counts as colliding unless its samples keep a clearance above the
    /// sampling tolerance (so the exact arcs are collision-free).
    fn evaluate_filleted(&self, points: &[Point], objectives: &mut [f64]) -> f64 {
        let filleted = self.fillet_or_violation(points);
        self.score_filleted(points, &filleted, &[], objectives)
    }

    /// What a route under a minimum turn radius is scored on (see
    /// [`evaluate_filleted`](Self::evaluate_filleted)).
    fn fillet_or_violation(&self, points: &[Point]) -> Filleted {
        let violation = self.violation(points);
        if violation > 0.0 {
            return Filleted::Not(violation);
        }
        match fillet(self.map, points, self.min_turn_radius, self.tolerance) {
            Ok(path) => Filleted::Path(path),
            Err(failure) => Filleted::Not(failure.violation()),
        }
    }

    /// The view objectives score a route on: its filleted path when it has one.
    fn view_of<'a>(&'a self, points: &'a [Point], filleted: Option<&'a Filleted>) -> RouteView<'a> {
        match filleted {
            Some(Filleted::Path(path)) => self.view(points).with_fillet(path),
            _ => self.view(points),
        }
    }

    /// The objectives and violation of a route under a minimum turn radius, taking
    /// `given[k]` for objective `k` where it is `Some` ([`f64::MAX`] when an objective is
    /// not finite on it).
    fn score_filleted(
        &self,
        points: &[Point],
        filleted: &Filleted,
        given: &[Option<f64>],
        objectives: &mut [f64],
    ) -> f64 {
        let view = self.view_of(points, Some(filleted));
        if !self.score_given(&view, given, objectives) {
            return f64::MAX;
        }
        match filleted {
            Filleted::Not(violation) => *violation,
            Filleted::Path(_) if view.clearance() <= self.tolerance => PINCH_VIOLATION,
            Filleted::Path(_) => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::test_maps::{random_map_of, Lcg};

    /// A route's violation is the length its segments run inside obstacles, whatever the
    /// evaluations before it learnt of those segments' clearance (a segment that touches
    /// or crosses an obstacle is at distance 0, and only one at a positive distance may
    /// skip the inside length): random routes on random maps, each evaluated twice, against
    /// the sum of the geometry crate's inside lengths.
    #[test]
    fn the_violation_is_the_inside_length_after_the_clearance_was_measured() {
        let mut rng = Lcg(0x2545_F491_4F6C_DD1D);
        let (mut colliding, mut clear) = (0, 0);
        for seed in 0..8u64 {
            let map = random_map_of(seed, 40, 1);
            let b = map.bounds();
            let start = Point::new(b.min.x + 0.2, b.min.y + 0.2);
            let goal = Point::new(b.max.x - 0.2, b.max.y - 0.2);
            if map.point_in_obstacle(start) || map.point_in_obstacle(goal) {
                continue;
            }
            let guide = [start, goal];
            let decoder = Decoder::guided(start, goal, &[&guide[..]], 6, 3.0);
            let problem = PathProblem::new(&map, decoder, None, ObjectiveSet::default());
            for _ in 0..60 {
                let mut x = vec![0.0];
                x.extend((0..12).map(|_| 0.0005 * rng.below(4001) as f64 - 1.0));
                let points = problem.decoder.route(&x);
                let inside: f64 = points
                    .windows(2)
                    .map(|w| map.segment_inside_length(w[0], w[1]))
                    .filter(|&l| l > 1e-9)
                    .sum();
                let outside = problem.outside(&points);
                let mut objectives = vec![0.0; 2];
                for _ in 0..2 {
                    let violation = problem.evaluate(&x, &mut objectives);
                    if inside + outside > 0.0 {
                        assert!((violation - (inside + outside)).abs() < 1e-9, "{points:?}");
                    }
                }
                if inside > 0.0 {
                    colliding += 1;
                } else {
                    clear += 1;
                }
            }
        }
        assert!(
            colliding > 50 && clear > 50,
            "{colliding} colliding, {clear} clear"
        );
    }
}
