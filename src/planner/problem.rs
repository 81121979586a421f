//! The path-planning problem (paper §2.2): length × safety, with the length of the
//! route inside obstacles or outside the map as its constraint violation.

use super::encoding::Decoder;
use super::smooth::{fillet, fillet_tolerance, turning, FilletFailure, FilletedPath};
use imoabc_core::Problem;
use imoabc_geometry::{ObstacleMap, Point};
use serde::{Deserialize, Serialize};

/// What a route is optimised for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Objectives {
    /// Two objectives, both minimised: (length, −safety) (eq. 4). The default.
    #[default]
    LengthAndSafety,
    /// Three objectives, all minimised: (length, −safety, smoothness), smoothness being
    /// the total turning ([`turning`]).
    LengthSafetyAndSmoothness,
    /// One objective: the length (the paper's single-objective ABC baseline).
    LengthOnly,
}

impl Objectives {
    /// Every objective set, as named by [`Objectives::name`].
    pub const ALL: [Objectives; 3] = [
        Objectives::LengthAndSafety,
        Objectives::LengthSafetyAndSmoothness,
        Objectives::LengthOnly,
    ];

    /// The objectives' names in order: "length", "safety", "smoothness".
    pub fn names(self) -> &'static [&'static str] {
        match self {
            Objectives::LengthAndSafety => &["length", "safety"],
            Objectives::LengthSafetyAndSmoothness => &["length", "safety", "smoothness"],
            Objectives::LengthOnly => &["length"],
        }
    }

    /// The names joined by commas, as the CLI's `--objectives` takes them.
    pub fn name(self) -> String {
        self.names().join(",")
    }

    /// Number of objectives.
    pub fn count(self) -> usize {
        self.names().len()
    }

    /// Whether smoothness is one of them.
    pub fn has_smoothness(self) -> bool {
        self == Objectives::LengthSafetyAndSmoothness
    }

    /// The set named by `names` ("length", "safety", "smoothness", in this order).
    pub fn from_names<S: AsRef<str>>(names: &[S]) -> Result<Self, String> {
        let wanted: Vec<String> = names
            .iter()
            .map(|s| s.as_ref().trim().to_ascii_lowercase())
            .collect();
        Self::ALL
            .into_iter()
            .find(|o| {
                o.names()
                    .iter()
                    .copied()
                    .eq(wanted.iter().map(String::as_str))
            })
            .ok_or_else(|| {
                format!(
                    "unknown objectives '{}' (expected {})",
                    wanted.join(","),
                    Self::ALL.map(Self::name).join(" or ")
                )
            })
    }
}

impl std::str::FromStr for Objectives {
    type Err = String;
    /// Parses "length,safety", "length,safety,smoothness" or "length".
    fn from_str(s: &str) -> Result<Self, String> {
        Self::from_names(&s.split(',').collect::<Vec<_>>())
    }
}

impl std::fmt::Display for Objectives {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

/// Violation charged to a route whose only contact with the obstacles is passing through
/// a pinch point (two diagonal obstacle pixels): its inside length is zero, yet it
/// collides (DESIGN; `imoabc_geometry` "Interior and touching").
pub const PINCH_VIOLATION: f64 = 1e-6;

/// The path problem on one map between one start and goal, for one encoding.
///
/// * Length (eq. 8): the sum of the segment lengths.
/// * Safety (eq. 6–7): the minimum distance from the whole polyline (every segment, not
///   only its nodes) to the obstacles, capped at `safe_distance` when given (eq. 6's
///   const) and at the map box diagonal otherwise (so an obstacle-free map gives a
///   finite value).
/// * Violation: the length of the route inside obstacles plus the length outside the
///   map box, plus [`PINCH_VIOLATION`] when it passes through a pinch point only.
/// * Smoothness (third objective when selected): the total turning ([`turning`]).
/// * With a minimum turn radius R > 0 ([`PathProblem::with_min_turn_radius`]): length
///   and safety are those of the filleted path ([`fillet`]), and a route whose corners
///   cannot all be filleted collision-free with radius ≥ R is infeasible, its violation
///   being [`FilletFailure::violation`].
pub struct PathProblem<'m> {
    map: &'m ObstacleMap,
    decoder: Decoder,
    safety_cap: f64,
    objectives: Objectives,
    min_turn_radius: f64,
    tolerance: f64,
}

impl<'m> PathProblem<'m> {
    /// The problem for `decoder`'s start, goal and encoding on `map`.
    pub fn new(
        map: &'m ObstacleMap,
        decoder: Decoder,
        safe_distance: Option<f64>,
        objectives: Objectives,
    ) -> Self {
        let b = map.bounds();
        let diagonal = (b.max - b.min).norm();
        let safety_cap = safe_distance.map_or(diagonal, |d| d.min(diagonal));
        Self {
            map,
            decoder,
            safety_cap,
            objectives,
            min_turn_radius: 0.0,
            tolerance: fillet_tolerance(map),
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
    pub fn objectives(&self) -> Objectives {
        self.objectives
    }

    /// The filleted path of the route through `points` for this problem's minimum turn
    /// radius (`None` when there is none).
    pub fn fillet(&self, points: &[Point]) -> Option<Result<FilletedPath, FilletFailure>> {
        (self.min_turn_radius > 0.0)
            .then(|| fillet(self.map, points, self.min_turn_radius, self.tolerance))
    }

    /// The decoder.
    pub fn decoder(&self) -> &Decoder {
        &self.decoder
    }

    /// The map.
    pub fn map(&self) -> &'m ObstacleMap {
        self.map
    }

    /// Length (eq. 8) and violation of the route through `points`, without the clearance.
    fn length_and_violation(&self, points: &[Point]) -> (f64, f64) {
        let (mut length, mut violation) = (0.0, 0.0);
        for w in points.windows(2) {
            length += (w[1] - w[0]).norm();
            // An inside length within rounding of zero is a route that touches obstacles
            // (waypoints on a guide's segment between two obstacle corners are a few ulps
            // off it); `routes_of` string-pulls such a route before it is reported.
            let inside = self.map.segment_inside_length(w[0], w[1]);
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
        (length, violation)
    }

    /// Length (eq. 8) of the route through `points` and its length outside the map box.
    fn length_and_outside(&self, points: &[Point]) -> (f64, f64) {
        let (mut length, mut outside) = (0.0, 0.0);
        for w in points.windows(2) {
            length += (w[1] - w[0]).norm();
            outside += self.map.segment_outside_box_length(w[0], w[1]);
        }
        (length, outside)
    }

    /// `true` when any segment of route `x` meets an obstacle's interior.
    pub fn collides(&self, x: &[f64]) -> bool {
        self.map.polyline_collides(&self.decoder.route(x))
    }

    /// Safety (eq. 6–7) of route `x`: its clearance (the minimum over every segment),
    /// capped. Each segment only searches for obstacles closer than the best so far.
    pub fn safety(&self, x: &[f64]) -> f64 {
        self.safety_of_points(&self.decoder.route(x))
    }

    /// [`safety`](Self::safety) of the route through `points`.
    ///
    /// On raster maps the first limit is the least
    /// [`ObstacleMap::clearance_upper_bound`] of the route's points (a little raised against
    /// rounding): a segment through that point is closer than it, so the minimum is found
    /// below it, and no search looks farther.
    pub(crate) fn safety_of_points(&self, points: &[Point]) -> f64 {
        let least = points
            .iter()
            .map(|&p| self.map.clearance_upper_bound(p))
            .fold(f64::INFINITY, f64::min);
        let limit = least * (1.0 + 1e-9) + 1e-12;
        if limit < self.safety_cap {
            if let Some(d) = self.clearance_below(points, limit) {
                return d;
            }
        }
        self.clearance_below(points, self.safety_cap)
            .unwrap_or(self.safety_cap)
    }

    /// The clearance of the route through `points` when it is below `limit`, else `None`.
    /// Each segment only searches for obstacles closer than the best so far.
    fn clearance_below(&self, points: &[Point], limit: f64) -> Option<f64> {
        let mut best: Option<f64> = None;
        for w in points.windows(2) {
            if let Some(d) = self
                .map
                .segment_distance_below(w[0], w[1], best.unwrap_or(limit))
            {
                best = Some(d);
                if d == 0.0 {
                    break;
                }
            }
        }
        best
    }

    /// Safety of a route given by its points (start and goal included), capped like
    /// [`safety`](Self::safety).
    pub fn safety_of(&self, points: &[Point]) -> f64 {
        self.map
            .polyline_clearance(points)
            .distance
            .min(self.safety_cap)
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
        self.objectives.count()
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

    /// Safety first: a route at a positive distance from every obstacle has no length
    /// inside one and passes no pinch point, so its violation is only its length outside
    /// the box, and the costlier inside-length walk runs only for routes of safety 0.
    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
        let points = self.decoder.route(x);
        if self.objectives.has_smoothness() {
            objectives[2] = turning(&points);
        }
        if self.min_turn_radius > 0.0 {
            return self.evaluate_filleted(&points, objectives);
        }
        let with_safety = self.objectives != Objectives::LengthOnly;
        let mut safety = 0.0;
        if with_safety {
            safety = self.safety_of_points(&points);
            if safety > 0.0 {
                let (length, outside) = self.length_and_outside(&points);
                objectives[0] = length;
                objectives[1] = if outside > 0.0 { 0.0 } else { -safety };
                return outside;
            }
        }
        let (length, violation) = self.length_and_violation(&points);
        objectives[0] = length;
        if with_safety {
            // Infeasible routes need no clearance: Deb's rules compare their violations.
            objectives[1] = if violation > 0.0 { 0.0 } else { -safety };
        }
        violation
    }
}

impl PathProblem<'_> {
    /// [`Problem::evaluate`]'s length, safety and violation with fillets: those of the
    /// polyline while it collides, else those of its filleted path, the fillet's failure
    /// being the violation. A filleted path counts as colliding unless its samples keep a
    /// clearance above the sampling tolerance (so the exact arcs are collision-free).
    fn evaluate_filleted(&self, points: &[Point], objectives: &mut [f64]) -> f64 {
        let with_safety = self.objectives != Objectives::LengthOnly;
        let (length, violation) = self.length_and_violation(points);
        objectives[0] = length;
        if with_safety {
            objectives[1] = 0.0;
        }
        if violation > 0.0 {
            return violation;
        }
        let path = match fillet(self.map, points, self.min_turn_radius, self.tolerance) {
            Ok(path) => path,
            Err(failure) => return failure.violation(),
        };
        objectives[0] = path.length;
        if with_safety {
            let safety = self.safety_of_points(&path.points());
            if safety <= self.tolerance {
                return PINCH_VIOLATION;
            }
            objectives[1] = -safety;
        }
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objective_sets_print_and_parse_as_the_cli_names_them() {
        let expected = ["length,safety", "length,safety,smoothness", "length"];
        for (objectives, name) in Objectives::ALL.into_iter().zip(expected) {
            assert_eq!(objectives.to_string(), name);
            assert_eq!(name.parse::<Objectives>(), Ok(objectives));
            assert_eq!(objectives.count(), name.split(',').count());
        }
        assert_eq!(" Length , SAFETY ".parse(), Ok(Objectives::LengthAndSafety));
        let unknown = "safety,length".parse::<Objectives>().unwrap_err();
        assert!(
            unknown.contains("unknown objectives 'safety,length'"),
            "{unknown}"
        );
    }

    /// With a minimum turn radius the objectives are the filleted path's: its length, and
    /// its clearance as safety (negated, capped).
    #[test]
    fn filleted_routes_are_scored_by_their_filleted_path() {
        // One blocked cell in a corner: the route across the middle keeps more than 10
        // from it, so only the sign and the cap decide the safety objective.
        let mut mask = vec![false; 40 * 40];
        mask[0] = true;
        let map = ObstacleMap::from_mask(40, 40, &mask, 1.0, [0.0, 0.0]).unwrap();
        let (start, goal) = (Point::new(10.0, 20.0), Point::new(30.0, 20.0));
        let decoder = Decoder::new(crate::planner::Encoding::Line, start, goal, 2, map.bounds());
        let x = [3.0, 3.0];
        for cap in [None, Some(2.0)] {
            let problem = PathProblem::new(&map, decoder.clone(), cap, Objectives::LengthAndSafety)
                .with_min_turn_radius(1.0);
            let route = problem.route(&x);
            let path = problem
                .fillet(&route)
                .expect("a radius")
                .expect("room for it");
            let polyline: f64 = route.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
            assert!(
                path.length < polyline - 1e-3,
                "{} vs {polyline}",
                path.length
            );
            let mut f = [0.0; 2];
            assert_eq!(problem.evaluate(&x, &mut f), 0.0);
            assert!((f[0] - path.length).abs() < 1e-12, "{f:?}");
            let clearance = map.polyline_clearance(&path.points()).distance;
            assert!(clearance > 10.0, "{clearance}");
            let expected = cap.map_or(clearance, |c| clearance.min(c));
            assert!((f[1] + expected).abs() < 1e-9, "cap {cap:?}: {f:?}");
        }
    }
}
