//! What a plan's evaluations learnt about single segments, kept for the next ones.
//!
//! Colony moves change a few waypoints of a route (a run of them at most), so nearly every
//! segment an evaluation measures was measured before: on the 512 × 512 maze's top-bucket
//! scenario (routes of about 1,000 points) 195,000 of 3.5 million segment clearance
//! queries in a plan were of distinct segments (the scenario of the docs' large-maps
//! table). [`SegmentCache`] keeps, per segment (its
//! two end points, bit for bit), what a query proved about its clearance (the distance
//! itself, or that it is at least some bound) and its length inside obstacles (what the
//! violation of a colliding route sums). A segment's distance does not depend on the bound
//! the query was asked under (the nearest obstacle piece is always visited), so a
//! clearance computed with the cache is the one computed without it, to the bit, whatever
//! the order of evaluations and the number of threads.

use std::sync::Mutex;

use imoabc_geometry::Point;

/// Shards, each behind its own lock, chosen by the segment's hash: threads seldom wait.
const SHARDS: usize = 64;
/// The fewest and the most slots per shard (powers of two; slots of 72 bytes, so the
/// largest cache holds about a million segments in 75 MB). A shard's slots are allocated
/// on its first write.
const SHARD_SLOTS: (usize, usize) = (1 << 6, 1 << 14);
/// Slots per segment of a route. On the maze scenario below, 128, 512 and 2,048 slots a
/// segment answered 68 %, 83 % and 83 % of the clearance lookups (the largest table held
/// a million slots for both of the last two).
const SLOTS_PER_SEGMENT: usize = 512;

/// What is known of one segment's clearance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Known {
    /// The distance from the segment to the nearest obstacle.
    Exactly(f64),
    /// The distance is at least this.
    AtLeast(f64),
}

/// A segment as a key: its end points' bits.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
struct Key([u64; 4]);

impl Key {
    fn of(a: Point, b: Point) -> Key {
        Key([a.x.to_bits(), a.y.to_bits(), b.x.to_bits(), b.y.to_bits()])
    }

    /// The key's shard and slot in a shard of `slots` slots, from a hash of its bits.
    fn place(&self, slots: usize) -> (usize, usize) {
        let mix = self.0.iter().fold(0u64, |h, &w| {
            (h.rotate_left(17) ^ w).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        });
        let mix = mix ^ (mix >> 31);
        ((mix >> 58) as usize % SHARDS, mix as usize & (slots - 1))
    }
}

/// What is known of one segment.
#[derive(Clone, Copy, Debug, Default)]
struct Entry {
    clearance: Option<Known>,
    /// The segment's length inside obstacles, once measured.
    inside: Option<f64>,
}

/// A shard's slots: direct-mapped, a segment evicting the one in its slot (a lookup is one
/// hash and one compare, a record never allocates but the shard's first).
type Shard = Vec<Option<(Key, Entry)>>;

/// Per segment, what the evaluations of one plan proved about its clearance and its
/// length inside obstacles (see the module's documentation), for the most recent segments
/// of each slot; shared by the threads that evaluate.
pub(crate) struct SegmentCache {
    shards: Vec<Mutex<Shard>>,
    /// Slots per shard, a power of two.
    slots: usize,
}

impl SegmentCache {
    /// A cache for routes of about `segments` segments, sized to hold the segments of a
    /// colony's and an archive's routes: small routes, a small table that stays in the
    /// processor's caches (a lookup that goes to memory costs more than a segment's query
    /// on a small map).
    pub fn for_routes_of(segments: usize) -> Self {
        let per_shard = (segments.saturating_mul(SLOTS_PER_SEGMENT) / SHARDS)
            .next_power_of_two()
            .clamp(SHARD_SLOTS.0, SHARD_SLOTS.1);
        Self {
            shards: (0..SHARDS).map(|_| Mutex::new(Shard::default())).collect(),
            slots: per_shard,
        }
    }
}

impl std::fmt::Debug for SegmentCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SegmentCache").finish_non_exhaustive()
    }
}

impl SegmentCache {
    /// Everything known of segments' clearance, segment by segment in no order.
    #[cfg(test)]
    pub fn all_known(&self) -> Vec<Known> {
        self.shards
            .iter()
            .flat_map(|s| {
                let shard = s.lock().unwrap();
                shard
                    .iter()
                    .filter_map(|slot| slot.and_then(|(_, e)| e.clearance))
                    .collect::<Vec<_>>()
            })
            .collect()
    }

    /// What is known of segment `ab`'s clearance, if anything.
    pub fn clearance(&self, a: Point, b: Point) -> Option<Known> {
        self.read(a, b, |e| e.clearance)
    }

    /// Records what a query proved of segment `ab`'s clearance: an exact distance replaces
    /// a bound, and a bound only raises one.
    pub fn put_clearance(&self, a: Point, b: Point, known: Known) {
        self.write(a, b, |e| {
            e.clearance = Some(match (e.clearance, known) {
                (Some(Known::Exactly(d)), _) => Known::Exactly(d),
                (Some(Known::AtLeast(lo)), Known::AtLeast(new)) => Known::AtLeast(lo.max(new)),
                (_, known) => known,
            });
        });
    }

    /// Segment `ab`'s length inside obstacles, if measured.
    pub fn inside(&self, a: Point, b: Point) -> Option<f64> {
        self.read(a, b, |e| e.inside)
    }

    /// Records segment `ab`'s length inside obstacles.
    pub fn put_inside(&self, a: Point, b: Point, inside: f64) {
        self.write(a, b, |e| e.inside = Some(inside));
    }

    /// `f` of what is known of segment `ab`, if anything.
    fn read<T>(&self, a: Point, b: Point, f: impl FnOnce(&Entry) -> Option<T>) -> Option<T> {
        let key = Key::of(a, b);
        let (shard, slot) = key.place(self.slots);
        let shard = self.shards[shard].lock().unwrap_or_else(|e| e.into_inner());
        match shard.get(slot) {
            Some(Some((k, entry))) if *k == key => f(entry),
            _ => None,
        }
    }

    /// Updates what is known of segment `ab` by `f`, evicting another segment from its
    /// slot.
    fn write(&self, a: Point, b: Point, f: impl FnOnce(&mut Entry)) {
        let key = Key::of(a, b);
        let (shard, slot) = key.place(self.slots);
        let mut shard = self.shards[shard].lock().unwrap_or_else(|e| e.into_inner());
        if shard.is_empty() {
            shard.resize(self.slots, None);
        }
        let slot = &mut shard[slot];
        match slot {
            Some((k, entry)) if *k == key => f(entry),
            _ => {
                let mut entry = Entry::default();
                f(&mut entry);
                *slot = Some((key, entry));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_distance_replaces_a_bound_and_a_bound_only_rises() {
        let cache = SegmentCache::for_routes_of(10);
        let (a, b) = (Point::new(1.0, 2.0), Point::new(3.0, 4.0));
        assert_eq!(cache.clearance(a, b), None);
        cache.put_clearance(a, b, Known::AtLeast(0.5));
        cache.put_clearance(a, b, Known::AtLeast(0.25));
        assert_eq!(cache.clearance(a, b), Some(Known::AtLeast(0.5)));
        cache.put_clearance(a, b, Known::Exactly(0.75));
        cache.put_clearance(a, b, Known::AtLeast(0.9));
        assert_eq!(cache.clearance(a, b), Some(Known::Exactly(0.75)));
        // The reversed segment and a segment a bit away are other keys.
        assert_eq!(cache.clearance(b, a), None);
        assert_eq!(cache.clearance(a, Point::new(3.0, 4.0 + 1e-15)), None);
        // Inside lengths are kept beside the clearance.
        assert_eq!(cache.inside(a, b), None);
        cache.put_inside(a, b, 0.125);
        assert_eq!(cache.inside(a, b), Some(0.125));
        assert_eq!(cache.clearance(a, b), Some(Known::Exactly(0.75)));
        assert_eq!(cache.inside(b, a), None);
    }

    #[test]
    fn the_table_grows_with_the_routes_within_its_bounds() {
        assert_eq!(SegmentCache::for_routes_of(0).slots, SHARD_SLOTS.0);
        assert_eq!(SegmentCache::for_routes_of(100).slots, 1024);
        assert_eq!(SegmentCache::for_routes_of(usize::MAX).slots, SHARD_SLOTS.1);
    }

    /// More segments than slots: each lookup answers for its own segment or not at all,
    /// the last recorded is known, and most slots are in use.
    #[test]
    fn segments_beyond_the_slots_evict_others_and_never_answer_for_them() {
        let cache = SegmentCache::for_routes_of(usize::MAX);
        let capacity = SHARDS * SHARD_SLOTS.1;
        let n = capacity * 2;
        let segment = |i: usize| (Point::new(i as f64, 0.5), Point::new(0.25, i as f64));
        for i in 0..n {
            let (a, b) = segment(i);
            cache.put_clearance(a, b, Known::Exactly(i as f64));
        }
        let mut known = 0;
        for i in 0..n {
            let (a, b) = segment(i);
            match cache.clearance(a, b) {
                Some(Known::Exactly(d)) => {
                    assert_eq!(d, i as f64);
                    known += 1;
                }
                other => assert_eq!(other, None, "segment {i}"),
            }
        }
        let (a, b) = segment(n - 1);
        assert_eq!(cache.clearance(a, b), Some(Known::Exactly((n - 1) as f64)));
        assert!(
            2 * known >= capacity && known <= capacity,
            "{known} segments known"
        );
    }
}
