//! The shortest route with clearance at least `c`: A* over the tangent (reduced
//! visibility) graph of the obstacles inflated by `c`, with lazily checked edges.
//!
//! Nodes are the start, the goal and the tangent points on the circles of radius
//! `r = c·(1 + 10⁻⁹) + 10⁻⁹` round the convex corners, each with the orientation in which
//! the route goes round the circle. An edge is a common tangent whose ends lie in the two
//! corners' normal cones, followed at the far corner by the arc to the next departure
//! (turning the same way, inside the cone). For `c = 0` the radius is 0 and this is the
//! classic visibility graph over the convex vertices (Lozano-Pérez & Wesley 1979), with
//! the taut-string rule that a route bends only round the obstacle.
//!
//! Candidate edges of corner `i` go only to the corners `i` sees in the map's
//! [`VisibilityGraph`] (segment `P_iP_j` with zero inside length; see
//! [`VisibilityGraph::visible_from`] for why no feasible tangent of any clearance is lost),
//! and the start's and goal's candidates are found the same way once per query. The
//! graph's lists are computed once per corner and shared by all levels. Within them, edges
//! are generated from geometry alone; the expensive test (the geometry crate's
//! `segment_collides` for `c = 0`, `segment_clearance_at_least(c)` otherwise, plus the
//! arc's polyline and the map box) runs only when A* pops an edge, so most candidate
//! tangents are never tested. Every accepted edge was tested piece by piece, so the route
//! returned is feasible by the geometry crate's own measure. On raster maps an arc's pieces
//! are first measured against the few obstacle pixels near its corner (cached per corner
//! in the graph), which settles the crate's verdict unless a pixel is within a relative
//! `10⁻⁹` of `c`; then the crate decides.
//!
//! Compared with A* over all `n` corners (every expansion generating `O(n)` tangents and
//! a heap of `O(expansions · n)` candidates), these restrictions only drop candidate
//! edges that would fail their lazy test; the others keep their order (ties on the heap go
//! by insertion), so the search pops, accepts and returns the same route. Likewise an edge
//! whose segment already failed is not pushed again when another arrival at its node is
//! expanded (a node is reached along several edges, each arrival with its own arc, and
//! would push every failed edge once per arrival). Two more savings change nothing the
//! search pops in a way that matters: a candidate of an edge that already has one on the
//! heap at no greater cost is held back until that one fails on its arc
//! ([`Search::held_back`]), and at `c > 0` an edge whose segment crossed an obstacle
//! pixel at another level is dropped before it is pushed when it still passes that pixel
//! closer than `c` (`super::witness`).
//!
//! At `c = 0` a corner node is expanded only on its first (cheapest) arrival. Every
//! arrival is at the corner itself, so a later one costs at least as much; a departure
//! that is taut after the later arrival but not after the first is a route through the
//! first that turns the wrong way round the corner, which a shorter route beats, and the
//! other departures the first already pushed at no more cost. So the route's length is
//! the same; only where two routes tie exactly, as when a corner lies on the segment
//! between two others on a grid map's diagonal, may the route list that corner or not (the
//! same polyline: rounding can let an arrival that is no longer expanded win the tie).
//! Where a node is reached from many directions this halves the candidates (and the
//! memory) of the zero-clearance search, which finds the shortest guide of every plan.
//! For `c > 0` the arrivals lie at different points of the circle, and each is expanded.
//! The one expansion of a corner at `c = 0` pushes only departures that turn the corner's
//! way from its arrival, within its normal cone, so it scans only that wedge for the
//! corners it sees ([`VisibilityGraph::visible_within`]) unless the whole list is at hand.
//! A route that winds (the least `f` on the heap beyond [`WINDING`] times the straight
//! distance) is searched again with the grid's consistent bound (`super::grid_bound`) as
//! the heuristic where it exceeds the straight distance: the same length, far fewer
//! corners on a maze.
//!
//! A search may be given a [`Hint`] (see `super::hint`): per corner, a lower bound on the
//! rest of the route that a search of the same start and goal at a lower clearance
//! proved. The heuristic is then the larger of that bound and the straight distance. It
//! is admissible but not consistent, so an arrival popped first need not be a node's
//! cheapest: the search then reopens (an edge already accepted is accepted again from a
//! cheaper arrival, [`Search::reopens`]) and takes none of the expand-once shortcuts,
//! and A* with an admissible heuristic and reopening returns a shortest route.

use std::borrow::Cow;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::sync::OnceLock;

use imoabc_geometry::{ObstacleMap, Point};

use super::grid_bound::GridBound;
use super::hint::{Hint, Reached};
use super::inflate::{
    arc_bulge, arc_length, arc_vertices, cross, inflated_radius, perp, tangent, turn, Obstacles,
    Vec2, TURN_EPS,
};
use super::raster::segment_box_dist2;
use super::witness::{Slots, Witnesses};
use super::VisibilityGraph;

impl VisibilityGraph<'_> {
    /// The shortest collision-free route from `start` to `goal` (touching obstacles
    /// allowed, squeezing through a pinch point not; see ARCHITECTURE.md, "Maps and geometry"), as its
    /// polyline: start, the convex corners it bends round, goal. `None` when there is none, or when `start`
    /// or `goal` is not a finite point of the map box or lies inside an obstacle.
    /// `start == goal` gives the one-point route.
    ///
    /// Its length equals that of [`crate::reference::shortest_path`] at clearance 0 (the
    /// same search, `tangent_graph`, here over this graph's cached lists).
    pub fn shortest_path(&self, start: Point, goal: Point) -> Option<Vec<Point>> {
        let ok = |p: Point| {
            p.x.is_finite()
                && p.y.is_finite()
                && self.map.point_in_box(p)
                && !self.map.point_in_obstacle(p)
        };
        if !(ok(start) && ok(goal)) {
            return None;
        }
        if start == goal {
            return Some(vec![start]);
        }
        Context::new(self, start, goal).route(0.0)
    }
}

/// At `c = 0`, the ratio of the least `f` on the heap to the straight distance beyond
/// which the search starts again with the grid's bound (`super::grid_bound`): on a maze,
/// whose routes are many times their straight distance, it expands a fifth of the
/// corners it would without; where routes are nearly straight (random clutter, open
/// rooms) the straight distance is as good, and the bound's Dijkstra over every cell
/// corner (130 ms on a 1,202 × 1,337 office map) would cost more than the search.
const WINDING: f64 = 1.25;

/// A map's visibility graph and a checked start and goal: what every level shares.
pub(crate) struct Context<'g, 'm> {
    pub map: &'m ObstacleMap,
    pub graph: &'g VisibilityGraph<'m>,
    pub start: Point,
    pub goal: Point,
    /// Length of the map box's diagonal: the cap on reported clearances.
    pub diagonal: f64,
    /// The corners the start sees, by increasing index.
    start_sees: Vec<u32>,
    /// Per corner, whether it sees the goal.
    goal_sees: Vec<bool>,
    /// Whether the segment from start to goal has zero inside length.
    direct: bool,
    /// The pixels that proved corner nodes' edges blocked, shared by all levels (made on
    /// the first search at `c > 0`).
    witnesses: OnceLock<Witnesses>,
    /// The grid's bound on the corners' zero-clearance distances to the goal (made on the
    /// first shortest-route search at `c = 0`; `None` off raster maps).
    grid_bound: OnceLock<Option<GridBound>>,
}

/// One outgoing candidate edge of a node, independent of how the node was reached: the
/// far node, the unit normals at both ends and the tangent's length. (The tangent points
/// are the ends' centres plus `r` times the normals, made where a candidate is pushed:
/// a node's edges, hundreds on random clutter, are then 48 bytes each, not 80.)
#[derive(Clone, Copy, Debug)]
struct Out {
    /// The far node (`u32`, with `slot`, keeps an edge at 48 bytes: a map has fewer than
    /// 2³¹ convex corners).
    to: u32,
    u_out: Vec2,
    u_in: Vec2,
    len: f64,
    /// The edge's slot among its node's [`Witnesses`] ([`NONE`] from the start and to
    /// the goal).
    slot: u32,
}

/// Edge state bits in [`Outs::state`].
const TESTED: u8 = 1;
const SEG_OK: u8 = 2;
/// The edge's far node was reached (A*'s closed set: an edge fixes the arrival point).
const CLOSED: u8 = 4;
/// A candidate of the edge failed on its arc: every later candidate goes on the heap.
const ARC_FAILED: u8 = 8;

/// No candidate (the end of a list of held-back candidates).
const NONE: u32 = u32::MAX;

/// A node's outgoing candidate edges at one level, with the state of each.
struct Outs {
    list: Vec<Out>,
    state: Vec<u8>,
    /// Per edge, the least `g` of its candidates on the heap; empty when none are held
    /// back.
    least_g: Vec<f64>,
    /// Per edge, the last of its held-back candidates (see [`Search::held_back`]); empty
    /// when none are held back.
    held_back: Vec<u32>,
    /// Per edge, the cost `g` at which it was last accepted (see [`Search::reopens`]);
    /// empty when arrivals are not reopened.
    closed_g: Vec<f64>,
}

impl Outs {
    /// The edges `list`, none closed or tested, with room to hold candidates back when
    /// `hold_back`.
    fn new(list: Vec<Out>, hold_back: bool, reopen: bool) -> Self {
        let n = list.len();
        let per_edge = if hold_back { n } else { 0 };
        Outs {
            list,
            state: vec![0; n],
            least_g: vec![f64::INFINITY; per_edge],
            held_back: vec![NONE; per_edge],
            closed_g: vec![f64::INFINITY; if reopen { n } else { 0 }],
        }
    }

    /// Whether edge `e` is closed to a candidate at cost `g`: accepted, and (when arrivals
    /// are reopened) at no greater cost.
    #[inline]
    fn closed_to(&self, e: usize, g: f64) -> bool {
        self.state[e] & CLOSED != 0 && self.closed_g.get(e).is_none_or(|&c| g >= c)
    }
}

/// A candidate edge pushed on the heap (lazily checked when popped).
#[derive(Clone, Copy, Debug)]
struct Cand {
    g: f64,
    parent: usize,
    from: usize,
    /// The edge's index in `from`'s [`Outs`].
    edge: usize,
    to: usize,
    t_out: Point,
    u_in: Vec2,
    t_in: Point,
    /// The turn on `from`'s circle, from its arrival to `u_out`.
    delta: f64,
}

/// A heap entry: a candidate's key `f` and index. The heap pops the least `f` (in
/// `f64::total_cmp`'s order), then the first pushed (deterministic ties). The key is kept
/// as the integer whose order is that total order ([`Item::new`]), so a comparison on the
/// heap is one integer comparison.
#[derive(PartialEq, Eq)]
struct Item {
    key: u64,
    idx: usize,
}
impl Item {
    const SIGN: u64 = 1 << 63;

    fn new(f: f64, idx: usize) -> Self {
        // As `total_cmp`: a negative number's other bits are flipped, so that the bits
        // order as signed integers; the sign bit flipped orders them as unsigned.
        let bits = f.to_bits();
        let flip = if bits & Self::SIGN != 0 {
            !Self::SIGN
        } else {
            0
        };
        Item {
            key: (bits ^ flip) ^ Self::SIGN,
            idx,
        }
    }

    /// The `f` the entry was made with.
    fn f(&self) -> f64 {
        let bits = self.key ^ Self::SIGN;
        let flip = if bits & Self::SIGN != 0 {
            !Self::SIGN
        } else {
            0
        };
        f64::from_bits(bits ^ flip)
    }
}
impl Ord for Item {
    fn cmp(&self, other: &Self) -> Ordering {
        // A min-heap: the least key first, then the first pushed.
        (other.key, other.idx).cmp(&(self.key, self.idx))
    }
}
impl PartialOrd for Item {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// One search at one clearance level.
struct Search<'c, 'g, 'm> {
    ctx: &'c Context<'g, 'm>,
    obstacles: &'g Obstacles,
    c: f64,
    r: f64,
    n_nodes: usize,
    start_node: usize,
    goal_node: usize,
    /// Per node (corners in both orientations, then the start), its candidate edges once
    /// it was expanded.
    outs: Vec<Option<Outs>>,
    cands: Vec<Cand>,
    /// Per candidate, the edge's previous held-back candidate ([`NONE`] for those on the
    /// heap and the first held back); empty when none are held back.
    ///
    /// A candidate of an edge that already has one on the heap at no greater `g` is held
    /// back rather than pushed (with `shortcuts`). The edge's candidates share their
    /// segment and their arrival, and the one on the heap pops first (lower `f`, or equal
    /// `f` and inserted earlier); when it is accepted the edge is closed, and when its
    /// segment fails so does every other's, so a held-back candidate would be popped only
    /// to be dropped. Only when that candidate fails on its arc (which depends on its own
    /// arrival) are the held-back ones pushed, with their own `f` and index, so they pop
    /// exactly when they would have. About half of all candidates are held back on random
    /// clutter at `c > 0`.
    held_back: Vec<u32>,
    heap: BinaryHeap<Item>,
    /// Whether the search takes shortcuts that change no route's length (`false` only in
    /// the tests that compare): an edge whose segment failed its test is not pushed again
    /// by a later arrival at its node; at `c = 0` a corner node is expanded only once,
    /// scanning only the directions it may leave in ([`VisibilityGraph::visible_within`]),
    /// and a winding route is searched with the grid's bound ([`WINDING`]).
    shortcuts: bool,
    /// Whether candidates are popped by their straight distance to the goal alone (greedy
    /// best-first), for [`Context::reachable`]: the first route found is then not the
    /// shortest, but whether one is found does not depend on the order (see there).
    greedy: bool,
    /// The number of edges whose held-back candidates were pushed.
    released: usize,
    /// Per corner, a lower bound on the rest of a route from its circle (see
    /// `super::hint`; `None`: the straight distance alone). The bound is not consistent,
    /// so with it an accepted arrival is reopened when a candidate reaches it at less cost
    /// (A* with reopening, which an admissible heuristic keeps exact).
    hint: Option<&'c Hint>,
    /// At `c = 0`, per corner, the grid's lower bound on the rest of the route (see
    /// `super::grid_bound`; consistent, so the search stays plain A*). Not with
    /// [`Context::route_reaching`], whose [`Reached`] bounds the unreached corners by the
    /// straight distance.
    grid: Option<&'c GridBound>,
    /// Per corner, the least `g` of an accepted arrival on its circle (kept only for
    /// [`Context::route_reaching`]; empty otherwise).
    arrivals: Vec<f64>,
    /// The number of arrivals accepted again at less cost (with a hint).
    reopened: usize,
    /// The search gives up (and [`gave_up`](Self::gave_up) is set) when it pops a
    /// candidate of greater `f` (infinity: never).
    f_limit: f64,
    /// Whether the search stopped at `f_limit`.
    gave_up: bool,
    /// The buffer of an arc's polyline (see [`edge_free`](Self::edge_free)).
    arc: Vec<Point>,
    /// The buffer [`tangents_from`](Self::tangents_from) fills and returns a copy of, at
    /// its length: a node's list is allocated once, not grown push by push.
    tangents: Vec<Out>,
}

impl<'g, 'm> Context<'g, 'm> {
    /// A context for a start and goal that the caller has checked (finite, in the box, not
    /// inside an obstacle, distinct). Finds the corners they see (`O(n)` segment tests).
    pub fn new(graph: &'g VisibilityGraph<'m>, start: Point, goal: Point) -> Self {
        let map = graph.map();
        let b = map.bounds();
        let n = graph.corners().len();
        let start_sees = graph.visible_from_point(start);
        let mut goal_sees = vec![false; n];
        for j in graph.visible_from_point(goal) {
            goal_sees[j as usize] = true;
        }
        let direct = graph.segment_clear(start, goal);
        Context {
            map,
            graph,
            start,
            goal,
            diagonal: (b.max - b.min).norm(),
            start_sees,
            goal_sees,
            direct,
            witnesses: OnceLock::new(),
            grid_bound: OnceLock::new(),
        }
    }

    /// The kept pixels (see [`Witnesses`]).
    fn witnesses(&self) -> &Witnesses {
        let nodes = 2 * self.graph.corners().len();
        self.witnesses.get_or_init(|| Witnesses::new(nodes))
    }

    /// The waypoints of the shortest route with clearance at least `c` (see
    /// [`crate::reference::shortest_path`]).
    pub fn route(&self, c: f64) -> Option<Vec<Point>> {
        self.search(c, true, false)
    }

    /// Whether a route with clearance at least `c` exists: exactly when
    /// [`route`](Self::route)`(c)` is `Some`, found far sooner when it is.
    ///
    /// The search pops candidates by their straight distance to the goal alone and stops
    /// at the first route. Whether the goal is reached does not depend on that order: an
    /// edge is accepted when some candidate of it, from an accepted arrival at its node,
    /// passes its tests (the segment's verdict is cached per edge, the arc's depends only
    /// on that arrival), and an accepted edge fixes its arrival whichever candidate it
    /// came from. So the accepted edges are the same closure in any order, and A* pops all
    /// of them before it gives up. The zero-clearance shortcut of expanding a corner once
    /// relies on A*'s order and is not taken.
    pub fn reachable(&self, c: f64) -> bool {
        self.search(c, true, true).is_some()
    }

    /// [`route`](Self::route), with or without the search's shortcuts (see
    /// [`Search::shortcuts`]), by A* or greedily (see [`Search::greedy`]).
    fn search(&self, c: f64, shortcuts: bool, greedy: bool) -> Option<Vec<Point>> {
        self.search_counting(c, shortcuts, greedy).0
    }

    /// [`search`](Self::search), with the number of edges whose held-back candidates were
    /// released (see [`Search::held_back`]).
    fn search_counting(
        &self,
        c: f64,
        shortcuts: bool,
        greedy: bool,
    ) -> (Option<Vec<Point>>, usize) {
        let mut s = Search::new(self, c, shortcuts, greedy);
        // At c = 0 a route that winds (a corridor longer than `WINDING` times the straight
        // distance) is searched again with the grid's bound.
        let winding = c == 0.0 && shortcuts && !greedy;
        if winding {
            s.f_limit = WINDING * (self.goal - self.start).norm();
        }
        let mut route = s.run().map(|goal_idx| s.waypoints(goal_idx));
        if s.gave_up {
            s = Search::new(self, c, shortcuts, greedy);
            s.grid = self.grid_bound();
            route = s.run().map(|goal_idx| s.waypoints(goal_idx));
        }
        (route, s.released)
    }

    /// The grid's bound on the corners' zero-clearance distances to the goal, on raster
    /// maps (see `super::grid_bound`).
    fn grid_bound(&self) -> Option<&GridBound> {
        self.grid_bound
            .get_or_init(|| {
                let raster = self.graph.raster.as_ref()?;
                GridBound::new(raster, self.graph.corners(), &self.goal_sees, self.goal)
            })
            .as_ref()
    }

    /// [`route`](Self::route)`(c)` with what the search reached, from which
    /// [`Hint::after`] bounds a higher level's distances to this context's start.
    pub(crate) fn route_reaching(&self, c: f64) -> Option<(Vec<Point>, Reached)> {
        let n = self.graph.corners().len();
        let mut s = Search::new(self, c, true, false);
        s.arrivals = vec![f64::INFINITY; n];
        let goal_idx = s.run()?;
        let route = s.waypoints(goal_idx);
        let expanded = s.expanded_corners().map(|k| k as u32).collect();
        let reached = Reached {
            c,
            from: self.start,
            to: self.goal,
            length: s.cands[goal_idx].g,
            arrivals: std::mem::take(&mut s.arrivals),
            from_sees: self.start_sees.clone(),
            expanded,
        };
        Some((route, reached))
    }

    /// [`route`](Self::route)`(c)`, searched with `hint`'s bounds in the heuristic (see
    /// `super::hint`): a shortest route (where several tie, possibly another of them).
    pub(crate) fn route_hinted(&self, c: f64, hint: &Hint) -> Option<Vec<Point>> {
        let mut s = Search::new(self, c, true, false);
        s.hint = Some(hint);
        s.run().map(|goal_idx| s.waypoints(goal_idx))
    }
}

impl<'c, 'g, 'm> Search<'c, 'g, 'm> {
    /// A search at clearance `c` with nothing pushed yet.
    fn new(ctx: &'c Context<'g, 'm>, c: f64, shortcuts: bool, greedy: bool) -> Self {
        let n_nodes = 2 * ctx.graph.corners().len();
        Search {
            ctx,
            obstacles: ctx.graph.obstacles(),
            c,
            r: inflated_radius(c),
            n_nodes,
            start_node: n_nodes,
            goal_node: n_nodes + 1,
            outs: (0..=n_nodes).map(|_| None).collect(),
            cands: Vec::new(),
            held_back: Vec::new(),
            heap: BinaryHeap::new(),
            shortcuts,
            greedy,
            released: 0,
            hint: None,
            grid: None,
            arrivals: Vec::new(),
            reopened: 0,
            f_limit: f64::INFINITY,
            gave_up: false,
            arc: Vec::new(),
            tangents: Vec::new(),
        }
    }
}

impl Search<'_, '_, '_> {
    /// Centre and orientation of a corner node.
    #[inline]
    fn node(&self, v: usize) -> (Point, f64) {
        let s = if v % 2 == 0 { 1.0 } else { -1.0 };
        (self.obstacles.corners[v / 2].p, s)
    }

    /// The heuristic at an arrival at `t_in` on node `to`: the straight distance to the
    /// goal, or the hint's or the grid's bound on `to`'s corner when that is larger.
    #[inline]
    fn heuristic(&self, to: usize, t_in: Point) -> f64 {
        let straight = (self.ctx.goal - t_in).norm();
        if to >= self.n_nodes {
            return straight;
        }
        let hinted = self
            .hint
            .map_or(straight, |hint| straight.max(hint.at(to / 2)));
        self.grid.map_or(hinted, |grid| hinted.max(grid.at(to / 2)))
    }

    #[inline]
    fn segment_free(&self, a: Point, b: Point) -> bool {
        let map = self.ctx.map;
        if !(map.point_in_box(a) && map.point_in_box(b)) {
            return false;
        }
        if self.c > 0.0 {
            map.segment_clearance_at_least(a, b, self.c)
        } else {
            !map.segment_collides(a, b)
        }
    }

    fn run(&mut self) -> Option<usize> {
        let start = self.ctx.start;
        self.cands.push(Cand {
            g: 0.0,
            parent: usize::MAX,
            from: usize::MAX,
            edge: usize::MAX,
            to: self.start_node,
            t_out: start,
            u_in: Vec2::zeros(),
            t_in: start,
            delta: 0.0,
        });
        if self.holds_back() {
            self.held_back.push(NONE);
        }
        self.expand(0);
        while let Some(item) = self.heap.pop() {
            let (f, idx) = (item.f(), item.idx);
            if f > self.f_limit {
                self.gave_up = true;
                return None;
            }
            let cand = self.cands[idx];
            let state = self.state(&cand);
            if self.closed_to(&cand) {
                continue;
            }
            if !self.edge_free(&cand, state) {
                if self.state(&cand) & SEG_OK != 0 {
                    self.release_held_back(&cand);
                }
                continue;
            }
            if cand.to == self.goal_node {
                return Some(idx);
            }
            self.reopened += usize::from(state & CLOSED != 0);
            self.close(&cand);
            if let Some(a) = self.arrivals.get_mut(cand.to / 2) {
                *a = a.min(cand.g);
            }
            self.expand(idx);
        }
        None
    }

    #[inline]
    fn state(&self, cand: &Cand) -> u8 {
        self.outs[cand.from]
            .as_ref()
            .map_or(0, |o| o.state[cand.edge])
    }

    /// Whether the candidate's edge is closed to it (see [`Outs::closed_to`]).
    #[inline]
    fn closed_to(&self, cand: &Cand) -> bool {
        self.outs[cand.from]
            .as_ref()
            .is_some_and(|o| o.closed_to(cand.edge, cand.g))
    }

    /// Accepts the candidate's arrival: closes its edge at its cost.
    #[inline]
    fn close(&mut self, cand: &Cand) {
        if let Some(o) = self.outs[cand.from].as_mut() {
            o.state[cand.edge] |= CLOSED;
            if let Some(c) = o.closed_g.get_mut(cand.edge) {
                *c = cand.g;
            }
        }
    }

    /// The corners expanded in either orientation, by increasing index.
    fn expanded_corners(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.n_nodes / 2)
            .filter(|&k| self.outs[2 * k].is_some() || self.outs[2 * k + 1].is_some())
    }

    /// Whether accepted arrivals are reopened (with a hint, which is not consistent).
    #[inline]
    fn reopens(&self) -> bool {
        self.hint.is_some()
    }

    #[inline]
    fn set_state(&mut self, cand: &Cand, bits: u8) {
        if let Some(o) = self.outs[cand.from].as_mut() {
            o.state[cand.edge] |= bits;
        }
    }

    /// For an edge between corner nodes at `c > 0`: whether the pixel walk finds its
    /// segment `ab` crossing an obstacle pixel (so its clearance is 0 and the geometry
    /// crate's test would fail it), keeping that pixel for the other levels (see
    /// [`Witnesses`]).
    fn crosses_pixel(&self, cand: &Cand, a: Point, b: Point) -> bool {
        if self.c <= 0.0 || cand.from >= self.n_nodes {
            return false;
        }
        let Some(pixel) = self.ctx.graph.crossed_pixel(a, b) else {
            return false;
        };
        let slot = self.outs[cand.from]
            .as_ref()
            .map_or(NONE, |o| o.list[cand.edge].slot);
        if slot != NONE {
            let edges = 2 * self.ctx.graph.visible_from(cand.from / 2).len();
            self.ctx
                .witnesses()
                .of(cand.from, edges)
                .set(slot as usize, pixel);
        }
        true
    }

    /// After a candidate of an edge failed on its arc: pushes the edge's held-back
    /// candidates and holds none back from then on.
    fn release_held_back(&mut self, cand: &Cand) {
        let Some(outs) = self.outs[cand.from].as_mut() else {
            return;
        };
        outs.state[cand.edge] |= ARC_FAILED;
        let Some(head) = outs.held_back.get_mut(cand.edge) else {
            return;
        };
        let mut i = std::mem::replace(head, NONE);
        self.released += usize::from(i != NONE);
        while i != NONE {
            let held = &self.cands[i as usize];
            let h = self.heuristic(held.to, held.t_in);
            let f = if self.greedy { h } else { held.g + h };
            self.heap.push(Item::new(f, i as usize));
            i = self.held_back[i as usize];
        }
    }

    /// The lazy test of a popped edge: the arc on the parent's circle, then the segment.
    fn edge_free(&mut self, cand: &Cand, state: u8) -> bool {
        let seg = if state & TESTED != 0 {
            state & SEG_OK != 0
        } else {
            let obstacles = self.obstacles;
            let (a, b, c) = (cand.t_out, cand.t_in, self.c);
            let near = |v: usize| v < self.n_nodes && obstacles.locally_blocked(v / 2, a, b, c);
            let ok = !near(cand.from)
                && !near(cand.to)
                && !self.crosses_pixel(cand, a, b)
                && self.segment_free(a, b);
            self.set_state(cand, if ok { TESTED | SEG_OK } else { TESTED });
            ok
        };
        if !seg {
            return false;
        }
        if self.r == 0.0 || cand.from >= self.n_nodes {
            return true;
        }
        let parent = &self.cands[cand.parent];
        let (center, s) = self.node(cand.from);
        // The arc's polyline, in a buffer the search keeps for the next arc.
        let mut pts = std::mem::take(&mut self.arc);
        pts.clear();
        pts.push(parent.t_in);
        arc_vertices(center, self.r, parent.u_in, s, cand.delta, &mut pts);
        pts.push(cand.t_out);
        let ok = self.arc_free(cand, &pts);
        self.arc = pts;
        ok
    }

    /// The arc part of [`edge_free`](Self::edge_free): whether the polyline `pts` of the
    /// arc from `cand`'s parent's arrival to its departure lies in the box and keeps the
    /// clearance.
    fn arc_free(&self, cand: &Cand, pts: &[Point]) -> bool {
        let parent = &self.cands[cand.parent];
        let map = self.ctx.map;
        if !pts.iter().all(|&p| map.point_in_box(p)) {
            return false;
        }
        // One query for the whole arc when its chord is clear by the polyline's bulge. The
        // chord passes the corner itself (an obstacle point) at r·cos(δ/2), so the query
        // is made only when that is not certainly too close.
        let margin = arc_bulge(self.r, cand.delta) * (1.0 + 1e-9) + 1e-12;
        let reach = self.c + margin;
        if self.r * (0.5 * cand.delta).cos() >= reach * (1.0 - 1e-10)
            && map.segment_clearance_at_least(parent.t_in, cand.t_out, reach)
        {
            return true;
        }
        if let Some(ok) = self.arc_near_pixels(cand.from / 2, pts) {
            return ok;
        }
        pts.windows(2).all(|w| self.segment_free(w[0], w[1]))
    }

    /// The decision of "every piece of the arc polyline `pts` round corner `k` has
    /// clearance at least `c`" from the obstacle pixels near the corner, when they settle
    /// it: `None` on polygon maps, when the pixels listed do not reach far enough, or when
    /// the nearest pixel is within a relative `10⁻⁹` of `c` (then the geometry crate's
    /// own per-piece test decides, as it would anyway).
    ///
    /// The polyline stays within the corner's normal cone, at least `r > c` from the
    /// corner, so the pixels in the corner's own wedge are at least `r` away from it;
    /// pixels farther from the corner than the polyline's radius plus `c` cannot come
    /// within `c`. The rest are measured. On a raster map the obstacle pieces are exactly
    /// the obstacle pixels (`ObstacleMap::from_grid` decomposes them into rectangles), so
    /// the verdict, being clear of the boundary by the relative margin, is the crate's.
    fn arc_near_pixels(&self, k: usize, pts: &[Point]) -> Option<bool> {
        let near = self.ctx.graph.near_pixels(k)?;
        let p = self.obstacles.corners[k].p;
        let radius = pts.iter().map(|&q| (q - p).norm()).fold(0.0f64, f64::max);
        let need = (radius + self.c) * (1.0 + 1e-9);
        if need >= near.reach {
            return None;
        }
        let mut d2 = f64::INFINITY;
        for &(_, lo, hi) in near.boxes.iter().take_while(|b| b.0 < need) {
            for w in pts.windows(2) {
                d2 = d2.min(segment_box_dist2(w[0], w[1], lo, hi));
            }
        }
        let c2 = self.c * self.c;
        if d2 >= c2 * (1.0 + 1e-9) {
            Some(true)
        } else if d2 < c2 * (1.0 - 1e-9) {
            Some(false)
        } else {
            None
        }
    }

    /// Tangents from a circle (centre `a`, signed radius `sr`; a point has `sr = 0`) to
    /// the corner circles in both orientations of the corners in `targets` (by increasing
    /// index) and to the goal when `to_goal`, with both ends in their cones and tangent
    /// points in the map box. `own` is the source corner and orientation. `witness` holds
    /// the source node's kept pixels (see `super::witness`), one slot per target and
    /// orientation (`2·j + si` for the `j`-th target): at `c > 0`, with `shortcuts`, a
    /// tangent whose segment passes its slot's pixel closer than `c` is left out, since the
    /// geometry crate's test would fail it.
    fn tangents_from(
        &mut self,
        a: Point,
        sr: f64,
        own: Option<(usize, f64)>,
        targets: &[u32],
        to_goal: bool,
        witness: Option<Slots<'_>>,
    ) -> Vec<Out> {
        let map = self.ctx.map;
        let r = self.r;
        let mut list = std::mem::take(&mut self.tangents);
        list.clear();
        let corners = &self.obstacles.corners;
        // The departure direction and point, if `d` leaves the source inside its cone
        // (checked first: it rejects most targets); the box test comes last.
        let source_cone = |d: Vec2| -> Option<Vec2> {
            match own {
                Some((j, s)) => {
                    let u = -s * perp(d);
                    corners[j].in_cone(u).then_some(u)
                }
                None => Some(Vec2::zeros()),
            }
        };
        let source_ok = |d: Vec2| -> Option<(Vec2, Point)> {
            let u = source_cone(d)?;
            let t = a + u * r;
            map.point_in_box(t).then_some((u, t))
        };
        let use_witnesses = self.c > 0.0 && self.shortcuts;
        for (j, &k) in targets.iter().enumerate() {
            let k = k as usize;
            if own.is_some_and(|(j, _)| j == k) {
                continue;
            }
            let corner = &corners[k];
            for (si, sk) in [(0, 1.0), (1, -1.0)] {
                let Some((d, len)) = tangent(a, sr, corner.p, sk * r) else {
                    continue;
                };
                let Some(u_out) = source_cone(d) else {
                    continue;
                };
                let u_in = -sk * perp(d);
                if !corner.in_cone(u_in) {
                    continue;
                }
                let t_out = a + u_out * r;
                let t_in = corner.p + u_in * r;
                if !(map.point_in_box(t_in) && map.point_in_box(t_out)) {
                    continue;
                }
                let slot = 2 * j + si;
                let kept = witness.filter(|_| use_witnesses).and_then(|w| w.get(slot));
                if kept.is_some_and(|p| self.ctx.graph.passes_pixel_within(p, t_out, t_in, self.c))
                {
                    continue;
                }
                list.push(Out {
                    to: (2 * k + si) as u32,
                    u_out,
                    u_in,
                    len,
                    slot: slot as u32,
                });
            }
        }
        let goal = self.ctx.goal;
        if to_goal {
            if let Some((d, len)) = tangent(a, sr, goal, 0.0) {
                if let Some((u_out, _)) = source_ok(d) {
                    list.push(Out {
                        to: self.goal_node as u32,
                        u_out,
                        u_in: Vec2::zeros(),
                        len,
                        slot: NONE,
                    });
                }
            }
        }
        let exact = list.clone();
        self.tangents = list;
        exact
    }

    /// Pushes the candidate of `from`'s edge `edge`, reached at cost `g` after turning by
    /// `delta`, unless the edge is closed to it, or (with `shortcuts`) its segment already
    /// failed its test; with `shortcuts` it is held back
    /// instead when the edge has a candidate on the heap at no greater `g` (see
    /// [`Search::held_back`]). Its key on the heap is `f`, or with `greedy` its straight
    /// distance to the goal.
    fn push(
        &mut self,
        outs: &mut Outs,
        parent: usize,
        from: usize,
        edge: usize,
        delta: f64,
        g: f64,
    ) {
        let state = outs.state[edge];
        if outs.closed_to(edge, g) || (self.shortcuts && state & (TESTED | SEG_OK) == TESTED) {
            return;
        }
        let o = &outs.list[edge];
        let (t_out, t_in) = self.tangent_points(from, o);
        let h = self.heuristic(o.to as usize, t_in);
        let f = g + h;
        let idx = self.cands.len();
        self.cands.push(Cand {
            g,
            parent,
            from,
            edge,
            to: o.to as usize,
            t_out,
            u_in: o.u_in,
            t_in,
            delta,
        });
        if let Some(least) = outs.least_g.get_mut(edge) {
            if state & ARC_FAILED == 0 && g >= *least {
                self.held_back.push(outs.held_back[edge]);
                outs.held_back[edge] = idx as u32;
                return;
            }
            *least = least.min(g);
            self.held_back.push(NONE);
        }
        self.heap
            .push(Item::new(if self.greedy { h } else { f }, idx));
    }

    /// The tangent points of `from`'s edge `o`: its departure, `from`'s centre (the start
    /// for the start node) plus `r` times the departure normal, and its arrival, the far
    /// corner's centre plus `r` times the arrival normal (the goal for the goal node), as
    /// [`tangents_from`](Self::tangents_from) tested them.
    #[inline]
    fn tangent_points(&self, from: usize, o: &Out) -> (Point, Point) {
        let a = if from == self.start_node {
            self.ctx.start
        } else {
            self.node(from).0
        };
        let to = o.to as usize;
        let t_in = if to == self.goal_node {
            self.ctx.goal
        } else {
            self.node(to).0 + o.u_in * self.r
        };
        (a + o.u_out * self.r, t_in)
    }

    /// Whether candidates are held back (see [`Search::held_back`]): with `shortcuts`,
    /// except at `c = 0` by A*, where a node is expanded once, so an edge has one
    /// candidate.
    fn holds_back(&self) -> bool {
        self.shortcuts && (self.r > 0.0 || self.greedy)
    }

    /// Whether a corner node is expanded only on its first arrival (at `c = 0`, by A*
    /// with `shortcuts` and a consistent heuristic; see the module's documentation).
    #[inline]
    fn expands_once(&self) -> bool {
        self.shortcuts && !self.greedy && !self.reopens() && self.r == 0.0
    }

    /// The directions in which a route may leave corner `i` turning its way `s` after
    /// arriving with normal `u_in`, at `c = 0`: the wedge (counter-clockwise from the
    /// first to the second, at most the normal cone's angle) of the directions
    /// `d = s·perp(u)` for the departure normals `u` of the cone that turn `s`'s way from
    /// `u_in` (the tests of `tangents_from` and `expand`).
    fn departures(&self, i: usize, s: f64, u_in: Vec2) -> (Vec2, Vec2) {
        let (n0, n1) = self.obstacles.corners[i].normals();
        let (first, last) = if s > 0.0 { (u_in, n1) } else { (n0, u_in) };
        (s * perp(first), s * perp(last))
    }

    fn expand(&mut self, idx: usize) {
        let cand = self.cands[idx];
        let v = cand.to;
        if self.expands_once() && self.outs[v].is_some() {
            return;
        }
        let hold_back = self.holds_back();
        let reopen = self.reopens();
        let mut outs = match self.outs[v].take() {
            Some(outs) => outs,
            None => Outs::new(
                if v == self.start_node {
                    let ctx = self.ctx;
                    self.tangents_from(ctx.start, 0.0, None, &ctx.start_sees, ctx.direct, None)
                } else {
                    let (a, s) = self.node(v);
                    let i = v / 2;
                    let ctx = self.ctx;
                    let targets = if self.expands_once() {
                        let (from, to) = self.departures(i, s, cand.u_in);
                        ctx.graph.visible_within(i, from, to)
                    } else {
                        Cow::Borrowed(ctx.graph.visible_from(i))
                    };
                    let to_goal = ctx.goal_sees[i];
                    // (Pixels are kept only at c > 0, by `crosses_pixel`.)
                    let witness = (self.c > 0.0).then(|| ctx.witnesses().of(v, 2 * targets.len()));
                    self.tangents_from(a, s * self.r, Some((i, s)), &targets, to_goal, witness)
                },
                hold_back,
                reopen,
            ),
        };
        let at_start = v == self.start_node;
        let s = if at_start { 0.0 } else { self.node(v).1 };
        for e in 0..outs.list.len() {
            let o = outs.list[e];
            // From the start a tangent leaves straight; at a corner it follows the arc from
            // the arrival, turning the corner's way.
            let (delta, g) = if at_start {
                (0.0, o.len)
            } else if s * cross(cand.u_in, o.u_out) < -TURN_EPS {
                continue;
            } else {
                let delta = turn(cand.u_in, o.u_out, s);
                (delta, cand.g + arc_length(self.r, delta) + o.len)
            };
            self.push(&mut outs, idx, v, e, delta, g);
        }
        self.outs[v] = Some(outs);
    }

    /// The route ending with candidate `goal_idx`: start, per corner the arrival tangent
    /// point, the arc's polyline and the departure point, then the goal (consecutive
    /// duplicates removed). Every piece is one the search tested.
    fn waypoints(&self, goal_idx: usize) -> Vec<Point> {
        let mut chain = Vec::new();
        let mut i = goal_idx;
        while i != usize::MAX {
            chain.push(i);
            i = self.cands[i].parent;
        }
        chain.reverse();
        let mut pts = vec![self.ctx.start];
        for w in chain.windows(2) {
            let (arrive, leave) = (&self.cands[w[0]], &self.cands[w[1]]);
            if arrive.to >= self.n_nodes {
                continue;
            }
            let (center, s) = self.node(arrive.to);
            pts.push(arrive.t_in);
            if self.r > 0.0 {
                arc_vertices(center, self.r, arrive.u_in, s, leave.delta, &mut pts);
            }
            pts.push(leave.t_out);
        }
        pts.push(self.ctx.goal);
        pts.dedup();
        pts
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::roadmap::hint::Hint;
    use crate::roadmap::tests::Rng;

    /// The heap's integer keys order as `f64::total_cmp` does, ties by insertion, and give
    /// back the very `f` they were made from.
    #[test]
    fn heap_keys_order_as_the_total_order_of_their_f() {
        let values = [
            f64::NEG_INFINITY,
            -1e300,
            -2.5,
            -f64::MIN_POSITIVE,
            -0.0,
            0.0,
            f64::MIN_POSITIVE,
            1.0,
            1.0 + f64::EPSILON,
            380.92,
            f64::MAX,
            f64::INFINITY,
            f64::NAN,
        ];
        for (i, &a) in values.iter().enumerate() {
            assert_eq!(Item::new(a, 7).f().to_bits(), a.to_bits());
            for (j, &b) in values.iter().enumerate() {
                // The heap is a max-heap of `Item`: the greater item is the one popped first.
                let popped_first = Item::new(a, i).cmp(&Item::new(b, j)) == Ordering::Greater;
                let expected = a.total_cmp(&b).then(i.cmp(&j)) == Ordering::Less;
                assert_eq!(popped_first, expected, "{a} {b}");
            }
        }
        let mut heap: BinaryHeap<Item> = [(2.0, 0), (1.0, 1), (2.0, 2), (0.5, 3), (1.0, 4)]
            .into_iter()
            .map(|(f, i)| Item::new(f, i))
            .collect();
        let order: Vec<usize> = std::iter::from_fn(|| heap.pop().map(|it| it.idx)).collect();
        assert_eq!(order, [3, 1, 4, 0, 2]);
    }

    /// A `w × h` map with about one pixel in `one_in` blocked at random (xorshift from
    /// `state`), the 3 × 3 cells at two opposite corners free.
    /// A serpentine of `w × h` cells: a wall across every sixth row, open for three cells
    /// at alternate ends, and one cell in `one_in` of the rest blocked at random (but for
    /// the three columns at each end): a route from the bottom-left to the top-left winds
    /// through every lane.
    fn serpentine(seed: u64, one_in: u64, w: usize, h: usize) -> ObstacleMap {
        let mut rng = Rng(seed);
        let mask: Vec<bool> = (0..w * h)
            .map(|i| {
                let (col, row) = (i % w, i / w);
                let wall = row % 6 == 5 && row + 2 < h;
                let door = if (row / 6) % 2 == 0 {
                    col + 3 >= w
                } else {
                    col < 3
                };
                let by_door = col < 3 || col + 3 >= w;
                let random = rng.next() % one_in == 0;
                (wall && !door) || (!wall && !by_door && random)
            })
            .collect();
        ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap()
    }

    #[test]
    fn winding_routes_keep_their_length_with_the_grid_bound_and_the_departure_scans() {
        for seed in 1..=6u64 {
            let map = serpentine(0xA076_1D64_78BD_642F ^ seed, 20, 40, 40);
            let graph = VisibilityGraph::new(&map);
            let (start, goal) = (Point::new(1.5, 1.5), Point::new(1.5, 38.5));
            let ctx = Context::new(&graph, start, goal);
            // The plain search gives up at the winding limit: the grid's bound is used.
            let mut plain = Search::new(&ctx, 0.0, true, false);
            plain.f_limit = WINDING * (goal - start).norm();
            assert!(plain.run().is_none() && plain.gave_up, "seed {seed}");
            let length = |r: Option<Vec<Point>>| {
                let r = r.expect("a route");
                r.windows(2).map(|w| (w[1] - w[0]).norm()).sum::<f64>()
            };
            // Without shortcuts: every arrival expanded, the whole lists, no grid bound.
            let fast = length(ctx.search(0.0, true, false));
            let slow = length(ctx.search(0.0, false, false));
            assert!(
                (fast - slow).abs() <= 1e-9 * slow,
                "seed {seed}: {fast} vs {slow}"
            );
            // The grid's bound prunes: the search expands fewer corners than without it.
            let mut bounded = Search::new(&ctx, 0.0, true, false);
            bounded.grid = ctx.grid_bound();
            assert!(bounded.grid.is_some());
            bounded.run().expect("a route");
            let mut straight = Search::new(&ctx, 0.0, true, false);
            straight.run().expect("a route");
            let (b, s) = (
                bounded.expanded_corners().count(),
                straight.expanded_corners().count(),
            );
            assert!(
                b < s,
                "seed {seed}: {b} corners expanded with the bound, {s} without"
            );
        }
    }

    fn map_blocking_one_in(state: u64, one_in: u64, w: usize, h: usize) -> ObstacleMap {
        let mut rng = Rng(state);
        let mask: Vec<bool> = (0..w * h)
            .map(|i| {
                let blocked = rng.next() % one_in == 0;
                let (col, row) = (i % w, i / w);
                let corner = (col < 3 && row < 3) || (col + 3 >= w && row + 3 >= h);
                !corner && blocked
            })
            .collect();
        ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap()
    }

    /// A hint from a plain search at `c₁` never exceeds a distance at `c₂ > c₁` from the
    /// same start: the cost of every arrival on a corner's circle that the plain search
    /// at `c₂` accepted. Most bounds there say more than the straight distance.
    #[test]
    fn a_hint_bounds_the_distances_of_a_higher_level() {
        let (mut checked, mut informative) = (0, 0);
        for seed in 1..=5u64 {
            let map = random_map(0x5DEE_CE66_D1CE_4E5B ^ seed, 96, 96);
            let graph = VisibilityGraph::new(&map);
            let (start, goal) = (Point::new(1.5, 1.5), Point::new(94.5, 94.5));
            let ctx = Context::new(&graph, start, goal);
            for (c1, c2) in [
                (0.0, 0.05),
                (0.0, 0.3),
                (0.1, 0.15),
                (0.2, 0.21),
                (0.2, 0.4),
            ] {
                let (Some((_, below)), Some((_, at))) =
                    (ctx.route_reaching(c1), ctx.route_reaching(c2))
                else {
                    continue;
                };
                let hint = Hint::after(&graph, &below, c2);
                let r2 = inflated_radius(c2);
                for (w, &d) in at.arrivals.iter().enumerate() {
                    if d.is_finite() {
                        assert!(
                            hint.at(w) <= d,
                            "seed {seed}, {c1} -> {c2}, corner {w}: bound {} above {d}",
                            hint.at(w)
                        );
                        checked += 1;
                        let straight = (graph.corners()[w] - start).norm() + r2;
                        informative += usize::from(hint.at(w) > straight);
                    }
                }
            }
        }
        assert!(
            checked >= 2000 && 2 * informative >= checked,
            "{informative} of {checked} bounds above the straight distance"
        );
    }

    /// What `super::hint` proves, at points of the circles no search arrives at: the
    /// bound at a corner is at most the length of the shortest route at `c₂` from the
    /// start to any point of the corner's level-`c₂` circle that has clearance `c₂` (eight
    /// points round each of the corners where the bound is above the straight distance,
    /// each a search of its own).
    #[test]
    fn a_hint_bounds_the_distance_to_every_point_of_a_circle() {
        let (mut checked, mut tight) = (0, 0);
        for seed in 1..=3u64 {
            let map = random_map(0x9E37_79B9_7F4A_7C15 ^ seed, 40, 40);
            let graph = VisibilityGraph::new(&map);
            let (start, goal) = (Point::new(1.5, 1.5), Point::new(38.5, 38.5));
            let ctx = Context::new(&graph, start, goal);
            let inside = map.bounds();
            for (c1, c2) in [(0.0, 0.1), (0.2, 0.4), (0.3, 0.31)] {
                let Some((_, below)) = ctx.route_reaching(c1) else {
                    continue;
                };
                let hint = Hint::after(&graph, &below, c2);
                let r2 = inflated_radius(c2);
                for (w, &corner) in graph.corners().iter().enumerate() {
                    if hint.at(w) <= (corner - start).norm() {
                        continue;
                    }
                    for k in 0..8 {
                        let angle = std::f64::consts::FRAC_PI_4 * k as f64;
                        let p = corner + r2 * Vec2::new(angle.cos(), angle.sin());
                        if p.x <= inside.min.x
                            || p.y <= inside.min.y
                            || p.x >= inside.max.x
                            || p.y >= inside.max.y
                            || map.segment_clearance(p, p).distance < c2
                        {
                            continue;
                        }
                        let Some((_, to_p)) = Context::new(&graph, start, p).route_reaching(c2)
                        else {
                            continue;
                        };
                        assert!(
                            hint.at(w) <= to_p.length,
                            "seed {seed}, {c1} -> {c2}, corner {w}, point {k}: bound {} above {}",
                            hint.at(w),
                            to_p.length
                        );
                        checked += 1;
                        tight += usize::from(to_p.length - hint.at(w) < 0.5);
                    }
                }
            }
        }
        assert!(
            checked >= 300 && 10 * tight >= checked,
            "{tight} of {checked} bounds within 0.5 of the distance"
        );
    }

    /// With a hint from a lower level, searched from the goal, the search finds the plain
    /// search's length, expands fewer corners, and reopens arrivals (the hint is not
    /// consistent).
    #[test]
    fn a_hinted_search_finds_the_plain_length_expanding_fewer_corners() {
        let (mut hinted, mut plain, mut reopened, mut compared) = (0, 0, 0, 0);
        for seed in 1..=5u64 {
            let map = random_map(0x2545_F491_4F6C_DD1D ^ seed, 96, 96);
            let graph = VisibilityGraph::new(&map);
            let (start, goal) = (Point::new(1.5, 1.5), Point::new(94.5, 94.5));
            let ctx = Context::new(&graph, start, goal);
            let back = Context::new(&graph, goal, start);
            for (c1, c2) in [
                (0.0, 0.02),
                (0.0, 0.2),
                (0.1, 0.12),
                (0.25, 0.3),
                (0.3, 0.42),
            ] {
                let Some((_, below)) = back.route_reaching(c1) else {
                    continue;
                };
                let hint = Hint::after(&graph, &below, c2);
                let mut with = Search::new(&ctx, c2, true, false);
                with.hint = Some(&hint);
                let found = with.run().map(|i| with.cands[i].g);
                let mut without = Search::new(&ctx, c2, true, false);
                let expected = without.run().map(|i| without.cands[i].g);
                match (found, expected) {
                    (Some(a), Some(b)) => {
                        assert!(
                            (a - b).abs() <= 1e-9 * b,
                            "seed {seed}, {c2}: {a} against {b}"
                        )
                    }
                    (a, b) => assert_eq!(a, b, "seed {seed}, {c2}"),
                }
                compared += 1;
                hinted += with.expanded_corners().count();
                plain += without.expanded_corners().count();
                reopened += with.reopened;
            }
        }
        assert!(compared >= 20, "only {compared} levels compared");
        assert!(
            3 * hinted < 2 * plain,
            "{hinted} corners expanded against {plain}"
        );
        assert!(reopened > 0, "no arrival reopened");
    }

    /// Maps with about a tenth of their pixels blocked at random (fixed seeds).
    fn sparse_map(seed: u64, w: usize, h: usize) -> ObstacleMap {
        map_blocking_one_in(0x9E37_79B9_7F4A_7C15 ^ seed, 10, w, h)
    }

    /// Maps with about a sixth of their pixels blocked at random (fixed seeds).
    fn random_map(seed: u64, w: usize, h: usize) -> ObstacleMap {
        map_blocking_one_in(seed, 6, w, h)
    }

    /// A candidate of an edge that has one on the heap at no greater `g` is held back;
    /// when a candidate of the edge fails on its arc, the held-back ones go on the heap
    /// with their own `f` and index, and none is held back from then on.
    #[test]
    fn held_back_candidates_go_on_the_heap_with_their_own_keys_when_released() {
        let map = random_map(7, 8, 8);
        let graph = VisibilityGraph::new(&map);
        let goal = Point::new(7.5, 7.5);
        let ctx = Context::new(&graph, Point::new(0.5, 0.5), goal);
        let mut s = Search::new(&ctx, 0.25, true, false);
        let out = Out {
            to: 0,
            u_out: Vec2::new(1.0, 0.0),
            u_in: Vec2::new(1.0, 0.0),
            len: 2.0,
            slot: NONE,
        };
        let t_in = s.obstacles.corners[0].p + Vec2::new(1.0, 0.0) * s.r;
        let mut outs = Outs::new(vec![out], true, false);
        let (from, h) = (1, (goal - t_in).norm());
        for g in [5.0, 7.0, 6.0, 5.0] {
            s.push(&mut outs, usize::MAX, from, 0, 0.0, g);
        }
        assert_eq!(s.cands.len(), 4);
        let keys = |s: &Search| {
            let mut k: Vec<(f64, usize)> = s.heap.iter().map(|i| (i.f(), i.idx)).collect();
            k.sort_by(|a, b| a.partial_cmp(b).unwrap());
            k
        };
        assert_eq!(keys(&s), [(5.0 + h, 0)], "only the first is on the heap");
        s.outs[from] = Some(outs);
        let first = s.cands[0];
        s.release_held_back(&first);
        assert_eq!(s.released, 1);
        assert_eq!(
            keys(&s),
            [(5.0 + h, 0), (5.0 + h, 3), (6.0 + h, 2), (7.0 + h, 1)]
        );
        let mut outs = s.outs[from].take().unwrap();
        s.push(&mut outs, usize::MAX, from, 0, 0.0, 9.0);
        assert_eq!(s.heap.len(), 5, "after an arc failure nothing is held back");
        assert_eq!(outs.held_back[0], NONE);
    }

    /// Where arcs fail (sparse clutter, clearances up to 0.9), releasing held-back
    /// candidates gives the routes of the search that holds none back.
    #[test]
    fn held_back_candidates_released_after_an_arc_fails_change_no_route() {
        let mut released = 0;
        let mut rng = Rng(0xD1B5_4A32_D192_ED03);
        for seed in 1..=12u64 {
            let map = sparse_map(seed, 40, 40);
            let graph = VisibilityGraph::new(&map);
            for _ in 0..4 {
                let mut free = || loop {
                    let p = Point::new(
                        (rng.next() % 40) as f64 + 0.5,
                        (rng.next() % 40) as f64 + 0.5,
                    );
                    if !map.point_in_obstacle(p) {
                        return p;
                    }
                };
                let (start, goal) = (free(), free());
                if start == goal {
                    continue;
                }
                let ctx = Context::new(&graph, start, goal);
                for k in 4..=10 {
                    let c = 0.09 * k as f64;
                    let (with, n) = ctx.search_counting(c, true, false);
                    let without = ctx.search(c, false, false);
                    assert_eq!(
                        with, without,
                        "seed {seed}, {start:?} -> {goal:?}, clearance {c}"
                    );
                    released += n;
                }
            }
        }
        assert!(released >= 20, "only {released} releases");
    }

    /// On random maps (no exact ties) the shortcuts change no route at any clearance: the
    /// routes are those of the search
    /// that pushes failed edges again and expands a node once per arrival at `c = 0`.
    #[test]
    fn the_shortcuts_change_no_route() {
        let mut compared = 0;
        for seed in 1..=6u64 {
            let map = random_map(0x2545_F491_4F6C_DD1D ^ seed, 64, 64);
            let graph = VisibilityGraph::new(&map);
            let (start, goal) = (Point::new(1.5, 1.5), Point::new(62.5, 62.5));
            let ctx = Context::new(&graph, start, goal);
            // Down, then up: pixels kept at one level are used at lower and at higher ones.
            for k in (1..8).rev().chain(0..8) {
                let c = 0.06 * k as f64;
                let with = ctx.search(c, true, false);
                let without = ctx.search(c, false, false);
                assert_eq!(with, without, "seed {seed}, clearance {c}");
                compared += usize::from(with.is_some());
            }
        }
        assert!(compared >= 60, "only {compared} routes compared");
    }
}
