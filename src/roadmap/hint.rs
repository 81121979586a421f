//! Heuristics for one clearance level from a search at a lower one: per corner, a lower
//! bound on the length of every route from the corner's circle to the goal.
//!
//! A route with clearance `c₂` has clearance `c₁ < c₂` too, so the distances of the level
//! `c₁` bound those of `c₂` from below. A plain search at `c₁` from `a` to `b` (A* with the
//! straight-line heuristic, which is consistent) knows them exactly at the arrivals it
//! accepted; [`Hint::after`] turns that into a bound `H(w)` for every corner `w` on the
//! distance from `a` to any point `p` at distance `r₂` (the level-`c₂` circle's radius)
//! from `w`. A search at `c₂` from `b` to `a` then uses `max(|p − a|, H(w))` as its
//! heuristic at an arrival `p` on `w`'s circle: the route that search still has to find
//! from `p` is a level-`c₁` route from `p` to `a`, and the model is symmetric (a route
//! reversed, with its orientations, is a route). Near the lower level's route the bound is
//! close to the truth, so the search pops little beyond that corridor, where the straight
//! distance alone lets it explore every node whose straight detour is within the route's
//! excess length.
//!
//! The bound is admissible but not consistent (the least distance to a corner's circle
//! varies round the circle), so the search that uses it reopens an arrival reached again
//! at less cost (see `tangent_graph`'s `Search::reopens`), and its own accepted costs are
//! not used to bound a further level.
//!
//! # Why the bound holds
//! Let `P` be a shortest level-`c₁` route from `a` to a point `p` with `|p − w| = r₂` and
//! clearance `c₂`, and `p₁` the point on the ray from `w` through `p` at distance
//! `ρ = c₁ + (r₂ − c₂)` from `w`. Every point of the segment `p₁p` at distance `t` from
//! `w` has clearance at least `c₂ − (r₂ − t) ≥ c₁` (a disc round it lies in `p`'s free
//! disc of radius `c₂`), so `|P| ≥ d₁(a, p₁) − (c₂ − c₁)`. A shortest route to `p₁`
//! ends with a straight piece from its last bend (an arrival on some corner `x`'s circle,
//! or `a` itself), and:
//! - if the search accepted that arrival, at cost `g`, the route is at least `g`, and at
//!   least `g + |x − w| − r₁ − ρ ≥ g + |x − w| − 2r₂`, where `x` sees `w` (the argument of
//!   [`super::VisibilityGraph::visible_from`]: the piece has clearance `c₁` and ends
//!   within a hair of `c₁` from `x` and from `w`);
//! - if the last bend is `a`, the route is at least `|a − w| − r₂`, and `a` sees `w`;
//! - if some arrival on the route was not accepted, its `f = g + |t − b|` was at least the
//!   search's length `L` (A* with a consistent heuristic accepts every arrival of smaller
//!   `f` before the goal), so the route is at least `L − |p₁ − b| ≥ L − |w − b| − r₂`.
//!
//! `H(w)` is the least of these, less `c₂ − c₁` and a margin for rounding.

use imoabc_geometry::Point;

use super::inflate::inflated_radius;
use super::VisibilityGraph;

/// Per corner, a lower bound on the length of every route at one clearance level from a
/// point on the corner's circle to the goal of the search that uses it.
#[derive(Clone, Debug)]
pub(crate) struct Hint {
    bound: Vec<f64>,
}

/// What a finished plain search at clearance `c` from `from` to `to` leaves for a
/// [`Hint`].
#[derive(Clone, Debug)]
pub(crate) struct Reached {
    /// The clearance searched.
    pub c: f64,
    /// The search's start.
    pub from: Point,
    /// The search's goal.
    pub to: Point,
    /// The route's length as the search summed it.
    pub length: f64,
    /// Per corner, the least `g` of an accepted arrival on its circle (infinity: none).
    pub arrivals: Vec<f64>,
    /// The corners `from` sees, by increasing index.
    pub from_sees: Vec<u32>,
    /// The corners the search expanded, by increasing index.
    pub expanded: Vec<u32>,
}

impl Hint {
    /// The bound at corner `w`.
    #[inline]
    pub fn at(&self, w: usize) -> f64 {
        self.bound[w]
    }

    /// The hint for a search at clearance `c ≥ reached.c` from `reached.to` to
    /// `reached.from` (see the module's documentation).
    pub fn after(graph: &VisibilityGraph<'_>, reached: &Reached, c: f64) -> Hint {
        debug_assert!(c >= reached.c);
        let corners = graph.corners();
        let r = inflated_radius(c);
        let mut bound: Vec<f64> = corners
            .iter()
            .zip(&reached.arrivals)
            .map(|(&p, &g)| g.min(reached.length - (p - reached.to).norm() - r))
            .collect();
        for &w in &reached.from_sees {
            let w = w as usize;
            bound[w] = bound[w].min((corners[w] - reached.from).norm() - r);
        }
        // The arrivals accepted at a corner bound the corners it sees. (A corner with an
        // accepted arrival was expanded, so its list is at hand.)
        for &x in &reached.expanded {
            let x = x as usize;
            let g = reached.arrivals[x];
            if g == f64::INFINITY {
                continue;
            }
            let px = corners[x];
            for &w in graph.visible_from(x) {
                let w = w as usize;
                let via = g + ((px - corners[w]).norm() - 2.0 * r).max(0.0);
                bound[w] = bound[w].min(via);
            }
        }
        let margin =
            1e-9 * (1.0 + c) * (corners.len() as f64 + 16.0) + 1e-7 * (1.0 + reached.length);
        let shift = (c - reached.c) + margin;
        for b in &mut bound {
            *b -= shift;
        }
        Hint { bound }
    }
}
