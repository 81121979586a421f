//! Obstacle pixels that proved a tangent edge blocked at one clearance level, kept for the
//! other levels of the same query.
//!
//! The edges of a corner node at every level are the tangents to the same targets (the
//! corners it sees, in both orientations), and on random clutter most fail at every
//! level `c > 0` because their segment crosses an obstacle pixel. The first such pixel
//! is kept per edge; at another level the edge is dropped before it is pushed when its
//! segment there passes that pixel's box closer than `c` (with a relative margin of
//! `10⁻⁹`), which is a proof that the geometry crate's test would fail it too. A kept
//! pixel only saves work: an edge it does not rule out is tested as before. So the
//! routes do not depend on which level or thread stored a pixel first, and the slots are
//! plain relaxed atomics shared by the levels searched in parallel.

use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::OnceLock;

/// No pixel kept.
const NONE: u32 = u32::MAX;

/// Per corner node (a corner in one orientation), per candidate edge (target position
/// `j` in the corner's visible list and target orientation `o`: slot `2j + o`), the
/// obstacle pixel (row-major index, rows from the bottom) that last proved it blocked.
pub(super) struct Witnesses {
    nodes: Vec<OnceLock<Box<[AtomicU32]>>>,
}

impl Witnesses {
    /// Slots for `nodes` corner nodes, each allocated on first use.
    pub(super) fn new(nodes: usize) -> Self {
        Witnesses {
            nodes: (0..nodes).map(|_| OnceLock::new()).collect(),
        }
    }

    /// The slots of node `v`, `edges` of them (the same number at every call for a node).
    pub(super) fn of(&self, v: usize, edges: usize) -> Slots<'_> {
        Slots(self.nodes[v].get_or_init(|| (0..edges).map(|_| AtomicU32::new(NONE)).collect()))
    }
}

/// One node's slots.
#[derive(Clone, Copy)]
pub(super) struct Slots<'w>(&'w [AtomicU32]);

impl Slots<'_> {
    /// The pixel kept for edge slot `k`, if any.
    #[inline]
    pub(super) fn get(self, k: usize) -> Option<u32> {
        let p = self.0[k].load(Ordering::Relaxed);
        (p != NONE).then_some(p)
    }

    /// Keeps `pixel` for edge slot `k`.
    #[inline]
    pub(super) fn set(self, k: usize, pixel: u32) {
        self.0[k].store(pixel, Ordering::Relaxed);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slots_keep_the_last_pixel_per_edge_and_start_empty() {
        let w = Witnesses::new(3);
        let s = w.of(1, 4);
        assert_eq!((0..4).map(|k| s.get(k)).collect::<Vec<_>>(), [None; 4]);
        s.set(2, 7);
        s.set(2, 9);
        s.set(0, 0);
        // The same slots on a later call, whatever length it asks for.
        let again = w.of(1, 4);
        assert_eq!(again.get(2), Some(9));
        assert_eq!(again.get(0), Some(0));
        assert_eq!(again.get(1), None);
        assert_eq!(w.of(0, 2).get(1), None);
    }
}
