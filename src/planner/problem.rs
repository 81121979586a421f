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

    /// Length (eq. 8) and violation of the route `x`, without the clearance.
    #[inline]
    fn length_and_violation(&self, x: &[f64]) -> (f64, f64) {
        let n = self.decoder.waypoints();
        let (mut length, mut violation) = (0.0, 0.0);
        let mut a = self.decoder.point(x, 0);
        for k in 1..=n + 1 {
            let b = self.decoder.point(x, k);
            length += (b - a).norm();
            violation +=
                self.map.segment_inside_length(a, b) + self.map.segment_outside_box_length(a, b);
            a = b;
        }
        if violation == 0.0 && self.touches_pinch(x) {
            violation = PINCH_VIOLATION;
        }
        (length, violation)
    }

    /// `true` when any segment of route `x` meets an obstacle's interior.
    pub fn collides(&self, x: &[f64]) -> bool {
        let mut a = self.decoder.point(x, 0);
        (1..=self.decoder.waypoints() + 1).any(|k| {
            let b = self.decoder.point(x, k);
            let hit = self.map.segment_collides(a, b);
            a = b;
            hit
        })
    }

    /// `true` when a segment of route `x` passes through a pinch point.
    fn touches_pinch(&self, x: &[f64]) -> bool {
        let mut a = self.decoder.point(x, 0);
        (1..=self.decoder.waypoints() + 1).any(|k| {
            let b = self.decoder.point(x, k);
            let hit = self.map.segment_touches_pinch(a, b);
            a = b;
            hit
        })
    }

    /// Safety (eq. 6–7) of route `x`: its clearance (the minimum over every segment),
    /// capped. Each segment only searches for obstacles closer than the best so far.
    pub fn safety(&self, x: &[f64]) -> f64 {
        let mut a = self.decoder.point(x, 0);
        let mut clearance = self.safety_cap;
        for k in 1..=self.decoder.waypoints() + 1 {
            let b = self.decoder.point(x, k);
            if let Some(d) = self.map.segment_distance_below(a, b, clearance) {
                clearance = d;
                if d == 0.0 {
                    break;
                }
            }
            a = b;
        }
        clearance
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

    fn evaluate(&self, x: &[f64], objectives: &mut [f64]) -> f64 {
        let (length, violation) = self.length_and_violation(x);
        objectives[0] = length;
        if self.objectives == Objectives::LengthAndSafety {
            // Infeasible routes need no clearance: Deb's rules compare their violations.
            objectives[1] = if violation > 0.0 {
                0.0
            } else {
                -self.safety(x)
            };
        }
        violation
    }
}
