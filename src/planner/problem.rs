//! The path-planning problem (paper §2.2): length × safety, with the length of the
//! route inside obstacles or outside the map as its constraint violation.

use super::encoding::Decoder;
use imoabc_core::Problem;
use imoabc_geometry::{ObstacleMap, Point};

/// What a route is optimised for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Objectives {
    /// Two objectives, both minimised: (length, −safety) (eq. 4).
    LengthAndSafety,
    /// One objective: the length (the paper's single-objective ABC baseline).
    LengthOnly,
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
pub struct PathProblem<'m> {
    map: &'m ObstacleMap,
    decoder: Decoder,
    safety_cap: f64,
    objectives: Objectives,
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
        }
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
            violation += self.map.segment_inside_length(w[0], w[1])
                + self.map.segment_outside_box_length(w[0], w[1]);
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
        match self.objectives {
            Objectives::LengthAndSafety => 2,
            Objectives::LengthOnly => 1,
        }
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
        let mut safety = 0.0;
        if self.objectives == Objectives::LengthAndSafety {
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
        if self.objectives == Objectives::LengthAndSafety {
            // Infeasible routes need no clearance: Deb's rules compare their violations.
            objectives[1] = if violation > 0.0 { 0.0 } else { -safety };
        }
        violation
    }
}
