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
//! Edges are generated from geometry alone; the expensive test (the geometry crate's
//! `segment_collides` for `c = 0`, `segment_clearance_at_least(c)` otherwise, plus the
//! arc's polyline and the map box) runs only when A* pops an edge, so most of the `O(n²)`
//! candidate tangents are never tested. Every accepted edge was tested piece by piece, so
//! the route returned is feasible by the geometry crate's own measure.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use imoabc_geometry::{ObstacleMap, Point};

use super::inflate::{
    arc_bulge, arc_length, arc_vertices, cross, perp, tangent, turn, Obstacles, Vec2, TURN_EPS,
};
use super::ReferencePoint;

/// The circle radius used for clearance `c`: a hair more, so that tangent segments pass
/// the geometry crate's "clearance >= c" test despite rounding.
#[inline]
pub(crate) fn inflated_radius(c: f64) -> f64 {
    if c > 0.0 {
        c * (1.0 + 1e-9) + 1e-9
    } else {
        0.0
    }
}

/// A map, its convex corners and a checked start and goal: what every level shares.
pub(crate) struct Context<'m> {
    pub map: &'m ObstacleMap,
    pub obstacles: Obstacles,
    pub start: Point,
    pub goal: Point,
    /// Length of the map box's diagonal: the cap on reported clearances.
    pub diagonal: f64,
}

/// One outgoing candidate edge of a node, independent of how the node was reached.
#[derive(Clone, Copy, Debug)]
struct Out {
    to: usize,
    u_out: Vec2,
    t_out: Point,
    u_in: Vec2,
    t_in: Point,
    len: f64,
}

/// A candidate edge pushed on the heap (lazily checked when popped).
#[derive(Clone, Copy, Debug)]
struct Cand {
    g: f64,
    parent: usize,
    from: usize,
    to: usize,
    t_out: Point,
    u_in: Vec2,
    t_in: Point,
    /// The turn on `from`'s circle, from its arrival to `u_out`.
    delta: f64,
}

/// A fixed-size bit set (the keys are dense: `from · (nodes + 2) + to`).
struct Bits(Vec<u64>);

impl Bits {
    fn new(n: usize) -> Self {
        Bits(vec![0; n.div_ceil(64)])
    }
    #[inline]
    fn get(&self, i: usize) -> bool {
        self.0[i / 64] >> (i % 64) & 1 == 1
    }
    #[inline]
    fn set(&mut self, i: usize) {
        self.0[i / 64] |= 1 << (i % 64);
    }
}

#[derive(PartialEq)]
struct Item {
    f: f64,
    idx: usize,
}
impl Eq for Item {}
impl Ord for Item {
    fn cmp(&self, other: &Self) -> Ordering {
        // Min-heap on f, then on insertion order (deterministic ties).
        other
            .f
            .total_cmp(&self.f)
            .then_with(|| other.idx.cmp(&self.idx))
    }
}
impl PartialOrd for Item {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// One search at one clearance level.
struct Search<'c, 'm> {
    ctx: &'c Context<'m>,
    c: f64,
    r: f64,
    n_nodes: usize,
    start_node: usize,
    goal_node: usize,
    outs: Vec<Option<Vec<Out>>>,
    /// Edges (by key) whose segment was tested, and those that passed.
    seg_tested: Bits,
    seg_ok: Bits,
    /// Edges whose far node was reached (A*'s closed set: an edge fixes the arrival point).
    closed: Bits,
    cands: Vec<Cand>,
    heap: BinaryHeap<Item>,
}

impl<'m> Context<'m> {
    /// A context for a start and goal that the caller has checked (finite, in the box, not
    /// inside an obstacle, distinct).
    pub fn new(map: &'m ObstacleMap, start: Point, goal: Point) -> Self {
        let b = map.bounds();
        Context {
            map,
            obstacles: Obstacles::new(map),
            start,
            goal,
            diagonal: (b.max - b.min).norm(),
        }
    }

    /// The shortest route with clearance at least `c` (see [`super::shortest_path`]).
    pub fn solve(&self, c: f64) -> Option<ReferencePoint> {
        let r = inflated_radius(c);
        let n_nodes = 2 * self.obstacles.corners.len();
        let mut s = Search {
            ctx: self,
            c,
            r,
            n_nodes,
            start_node: n_nodes,
            goal_node: n_nodes + 1,
            outs: vec![None; n_nodes],
            seg_tested: Bits::new(0),
            seg_ok: Bits::new(0),
            closed: Bits::new(0),
            cands: Vec::new(),
            heap: BinaryHeap::new(),
        };
        let keys = (n_nodes + 2) * (n_nodes + 2);
        s.seg_tested = Bits::new(keys);
        s.seg_ok = Bits::new(keys);
        s.closed = Bits::new(keys);
        let goal_idx = s.run()?;
        let waypoints = s.waypoints(goal_idx);
        let length = waypoints.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        let clearance = self
            .map
            .polyline_clearance(&waypoints)
            .distance
            .min(self.diagonal);
        Some(ReferencePoint {
            clearance,
            length,
            waypoints: waypoints.iter().map(|p| [p.x, p.y]).collect(),
        })
    }
}

impl Search<'_, '_> {
    #[inline]
    fn key(&self, from: usize, to: usize) -> usize {
        from * (self.n_nodes + 2) + to
    }

    /// Centre and orientation of a corner node.
    #[inline]
    fn node(&self, v: usize) -> (Point, f64) {
        let s = if v % 2 == 0 { 1.0 } else { -1.0 };
        (self.ctx.obstacles.corners[v / 2].p, s)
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
            to: self.start_node,
            t_out: start,
            u_in: Vec2::zeros(),
            t_in: start,
            delta: 0.0,
        });
        self.expand(0);
        while let Some(Item { idx, .. }) = self.heap.pop() {
            let cand = self.cands[idx];
            let key = self.key(cand.from, cand.to);
            if self.closed.get(key) || !self.edge_free(&cand, key) {
                continue;
            }
            if cand.to == self.goal_node {
                return Some(idx);
            }
            self.closed.set(key);
            self.expand(idx);
        }
        None
    }

    /// The lazy test of a popped edge: the arc on the parent's circle, then the segment.
    fn edge_free(&mut self, cand: &Cand, key: usize) -> bool {
        let seg = if self.seg_tested.get(key) {
            self.seg_ok.get(key)
        } else {
            let obstacles = &self.ctx.obstacles;
            let (a, b, c) = (cand.t_out, cand.t_in, self.c);
            let near = |v: usize| v < self.n_nodes && obstacles.locally_blocked(v / 2, a, b, c);
            let ok = !near(cand.from) && !near(cand.to) && self.segment_free(a, b);
            self.seg_tested.set(key);
            if ok {
                self.seg_ok.set(key);
            }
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
        let mut pts = vec![parent.t_in];
        arc_vertices(center, self.r, parent.u_in, s, cand.delta, &mut pts);
        pts.push(cand.t_out);
        let map = self.ctx.map;
        if !pts.iter().all(|&p| map.point_in_box(p)) {
            return false;
        }
        // One query for the whole arc when its chord is clear by the polyline's bulge.
        let margin = arc_bulge(self.r, cand.delta) * (1.0 + 1e-9) + 1e-12;
        map.segment_clearance_at_least(parent.t_in, cand.t_out, self.c + margin)
            || pts.windows(2).all(|w| self.segment_free(w[0], w[1]))
    }

    /// Tangents from a circle (centre `a`, signed radius `sr`; a point has `sr = 0`) to
    /// every corner circle in both orientations and to the goal, with both ends in their
    /// cones and tangent points in the map box. `own` is the source corner and orientation.
    fn tangents_from(&self, a: Point, sr: f64, own: Option<(usize, f64)>) -> Vec<Out> {
        let map = self.ctx.map;
        let r = self.r;
        let mut list = Vec::new();
        let corners = &self.ctx.obstacles.corners;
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
        for (k, corner) in corners.iter().enumerate() {
            if own.is_some_and(|(j, _)| j == k) {
                continue;
            }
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
                list.push(Out {
                    to: 2 * k + si,
                    u_out,
                    t_out,
                    u_in,
                    t_in,
                    len,
                });
            }
        }
        let goal = self.ctx.goal;
        if let Some((d, len)) = tangent(a, sr, goal, 0.0) {
            if let Some((u_out, t_out)) = source_ok(d) {
                list.push(Out {
                    to: self.goal_node,
                    u_out,
                    t_out,
                    u_in: Vec2::zeros(),
                    t_in: goal,
                    len,
                });
            }
        }
        list
    }

    fn push(&mut self, parent: usize, from: usize, o: &Out, delta: f64, g: f64) {
        if self.closed.get(self.key(from, o.to)) {
            return;
        }
        let idx = self.cands.len();
        self.cands.push(Cand {
            g,
            parent,
            from,
            to: o.to,
            t_out: o.t_out,
            u_in: o.u_in,
            t_in: o.t_in,
            delta,
        });
        let f = g + (self.ctx.goal - o.t_in).norm();
        self.heap.push(Item { f, idx });
    }

    fn expand(&mut self, idx: usize) {
        let cand = self.cands[idx];
        let v = cand.to;
        if v == self.start_node {
            let outs = self.tangents_from(self.ctx.start, 0.0, None);
            for o in &outs {
                self.push(idx, v, o, 0.0, o.len);
            }
            return;
        }
        let (a, s) = self.node(v);
        let r = self.r;
        let list = match self.outs[v].take() {
            Some(list) => list,
            None => self.tangents_from(a, s * r, Some((v / 2, s))),
        };
        for o in &list {
            if s * cross(cand.u_in, o.u_out) < -TURN_EPS {
                continue;
            }
            let delta = turn(cand.u_in, o.u_out, s);
            let g = cand.g + arc_length(r, delta) + o.len;
            self.push(idx, v, o, delta, g);
        }
        self.outs[v] = Some(list);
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
