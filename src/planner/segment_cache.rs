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

use std::sync::atomic::{fence, AtomicU32, AtomicU64, Ordering};

use imoabc_geometry::Point;

/// The fewest and the most slots of a cache (powers of two; slots of 64 bytes, so the
/// largest cache holds about a million segments in 64 MB).
const SLOTS: (usize, usize) = (1 << 12, 1 << 20);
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
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct Key([u64; 4]);

impl Key {
    fn of(a: Point, b: Point) -> Key {
        Key([a.x.to_bits(), a.y.to_bits(), b.x.to_bits(), b.y.to_bits()])
    }

    /// The key's slot in a table of `slots` slots, from a hash of its bits.
    fn place(&self, slots: usize) -> usize {
        let mix = self.0.iter().fold(0u64, |h, &w| {
            (h.rotate_left(17) ^ w).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        });
        let mix = mix ^ (mix >> 31);
        mix as usize & (slots - 1)
    }
}

/// What is known of one segment.
#[derive(Clone, Copy, Debug, Default)]
struct Entry {
    clearance: Option<Known>,
    /// The segment's length inside obstacles, once measured.
    inside: Option<f64>,
}

/// The words of a [`Slot`]: the key's four, then the kind, the clearance and the inside
/// length.
const WORDS: usize = 7;
/// [`Slot`]'s kind word: no segment.
const EMPTY: u64 = 0;
/// [`Slot`]'s kind word: a segment whose clearance is not known.
const UNKNOWN: u64 = 1;
/// [`Slot`]'s kind word: the clearance word is the distance.
const EXACTLY: u64 = 2;
/// [`Slot`]'s kind word: the distance is at least the clearance word.
const AT_LEAST: u64 = 3;

/// One slot of the table, one cache line, guarded by a sequence lock: a reader copies the
/// words and keeps them only when the version was even (no write under way) and the same
/// before and after; a writer makes the version odd while it writes, and a writer that
/// finds it odd leaves the slot as it is. A lookup thus never waits for a lock, and what
/// it returns is what some write stored.
#[repr(C, align(64))]
#[derive(Default)]
struct Slot {
    version: AtomicU32,
    words: [AtomicU64; WORDS],
}

impl Slot {
    /// The slot's words as they are now (a reader checks the version round them).
    fn words(&self) -> [u64; WORDS] {
        std::array::from_fn(|i| self.words[i].load(Ordering::Relaxed))
    }

    /// What the slot knows of segment `key`, if it holds it and no write is under way.
    fn entry(&self, key: &Key) -> Option<Entry> {
        let before = self.version.load(Ordering::Acquire);
        if before & 1 == 1 {
            return None;
        }
        let w = self.words();
        fence(Ordering::Acquire);
        if self.version.load(Ordering::Relaxed) != before {
            return None;
        }
        decode(&w, key)
    }

    /// Replaces what the slot holds by `f` of what it knows of segment `key` (nothing if
    /// it holds another); nothing happens while another thread writes the slot.
    fn update(&self, key: &Key, f: impl FnOnce(&mut Entry)) {
        let v = self.version.load(Ordering::Relaxed);
        if v & 1 == 1
            || self
                .version
                .compare_exchange(v, v.wrapping_add(1), Ordering::Acquire, Ordering::Relaxed)
                .is_err()
        {
            return;
        }
        // The odd version is ordered before the words' stores: a reader that sees one of
        // them sees the version changed.
        fence(Ordering::Release);
        let w = self.words();
        let mut entry = decode(&w, key).unwrap_or_default();
        f(&mut entry);
        for (word, value) in self.words.iter().zip(encode(key, &entry)) {
            word.store(value, Ordering::Relaxed);
        }
        self.version.store(v.wrapping_add(2), Ordering::Release);
    }
}

/// A slot's words for segment `key` knowing `entry`.
fn encode(key: &Key, entry: &Entry) -> [u64; WORDS] {
    let (kind, clearance) = match entry.clearance {
        None => (UNKNOWN, 0.0),
        Some(Known::Exactly(d)) => (EXACTLY, d),
        Some(Known::AtLeast(lo)) => (AT_LEAST, lo),
    };
    // A measured inside length is never NaN: NaN marks none.
    let inside = entry.inside.unwrap_or(f64::NAN);
    let [k0, k1, k2, k3] = key.0;
    [k0, k1, k2, k3, kind, clearance.to_bits(), inside.to_bits()]
}

/// What the words `w` know of segment `key`, if they hold it.
fn decode(w: &[u64; WORDS], key: &Key) -> Option<Entry> {
    if w[4] == EMPTY || w[..4] != key.0 {
        return None;
    }
    let value = f64::from_bits(w[5]);
    let clearance = match w[4] {
        EXACTLY => Some(Known::Exactly(value)),
        AT_LEAST => Some(Known::AtLeast(value)),
        _ => None,
    };
    let inside = f64::from_bits(w[6]);
    Some(Entry {
        clearance,
        inside: (!inside.is_nan()).then_some(inside),
    })
}

/// Per segment, what the evaluations of one plan proved about its clearance and its
/// length inside obstacles (see the module's documentation), for the most recent segments
/// of each slot; shared by the threads that evaluate. Direct-mapped: a segment evicts the
/// one in its slot (a lookup is one hash and one compare, a record never allocates).
pub(crate) struct SegmentCache {
    slots: Box<[Slot]>,
}

impl SegmentCache {
    /// A cache for routes of about `segments` segments, sized to hold the segments of a
    /// colony's and an archive's routes: small routes, a small table that stays in the
    /// processor's caches (a lookup that goes to memory costs more than a segment's query
    /// on a small map).
    pub fn for_routes_of(segments: usize) -> Self {
        let n = segments
            .saturating_mul(SLOTS_PER_SEGMENT)
            .clamp(SLOTS.0, SLOTS.1)
            .next_power_of_two();
        Self {
            slots: (0..n).map(|_| Slot::default()).collect(),
        }
    }

    /// The slot of segment `ab`, with its key.
    fn slot(&self, a: Point, b: Point) -> (&Slot, Key) {
        let key = Key::of(a, b);
        (&self.slots[key.place(self.slots.len())], key)
    }

    /// Everything known of segments' clearance, segment by segment in no order.
    #[cfg(test)]
    pub fn all_known(&self) -> Vec<Known> {
        self.slots
            .iter()
            .filter_map(|slot| {
                let w = slot.words();
                let key = Key([w[0], w[1], w[2], w[3]]);
                decode(&w, &key).and_then(|e| e.clearance)
            })
            .collect()
    }

    /// Brings the slots of the route's segments into the processor's caches: one load per
    /// slot, none depending on another, so their misses overlap, where the lookups one by
    /// one (each followed by the work its answer decides) would wait for each in turn.
    pub fn warm(&self, points: &[Point]) {
        let seen = points.windows(2).fold(0u32, |acc, w| {
            acc ^ self.slot(w[0], w[1]).0.version.load(Ordering::Relaxed)
        });
        std::hint::black_box(seen);
    }

    /// What is known of segment `ab`'s clearance, if anything.
    pub fn clearance(&self, a: Point, b: Point) -> Option<Known> {
        let (slot, key) = self.slot(a, b);
        slot.entry(&key)?.clearance
    }

    /// Records what a query proved of segment `ab`'s clearance: an exact distance replaces
    /// a bound, and a bound only raises one.
    pub fn put_clearance(&self, a: Point, b: Point, known: Known) {
        let (slot, key) = self.slot(a, b);
        slot.update(&key, |e| {
            e.clearance = Some(match (e.clearance, known) {
                (Some(Known::Exactly(d)), _) => Known::Exactly(d),
                (Some(Known::AtLeast(lo)), Known::AtLeast(new)) => Known::AtLeast(lo.max(new)),
                (_, known) => known,
            });
        });
    }

    /// Segment `ab`'s length inside obstacles, if measured.
    pub fn inside(&self, a: Point, b: Point) -> Option<f64> {
        let (slot, key) = self.slot(a, b);
        slot.entry(&key)?.inside
    }

    /// Records segment `ab`'s length inside obstacles.
    pub fn put_inside(&self, a: Point, b: Point, inside: f64) {
        let (slot, key) = self.slot(a, b);
        slot.update(&key, |e| e.inside = Some(inside));
    }
}

impl std::fmt::Debug for SegmentCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SegmentCache").finish_non_exhaustive()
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
        assert_eq!(SegmentCache::for_routes_of(0).slots.len(), SLOTS.0);
        assert_eq!(SegmentCache::for_routes_of(100).slots.len(), 65_536);
        assert_eq!(SegmentCache::for_routes_of(usize::MAX).slots.len(), SLOTS.1);
    }

    /// Threads writing and reading segments that share slots: every answer is what a write
    /// stored for that very segment (a read that meets a write under way answers nothing).
    #[test]
    fn concurrent_writers_and_readers_only_ever_see_a_segments_own_values() {
        let cache = SegmentCache::for_routes_of(0);
        let n = 4 * cache.slots.len();
        let segment = |i: usize| (Point::new(i as f64, 1.0), Point::new(2.0, i as f64));
        let answered = std::sync::atomic::AtomicUsize::new(0);
        std::thread::scope(|scope| {
            for t in 0..4usize {
                let (cache, answered) = (&cache, &answered);
                scope.spawn(move || {
                    for round in 0..20 {
                        for k in 0..n {
                            let i = (k * 7 + t * 13 + round) % n;
                            let (a, b) = segment(i);
                            if (k + t) % 2 == 0 {
                                cache.put_clearance(a, b, Known::Exactly(i as f64));
                                cache.put_inside(a, b, 0.5 * i as f64);
                            }
                            if let Some(known) = cache.clearance(a, b) {
                                assert_eq!(known, Known::Exactly(i as f64), "segment {i}");
                                answered.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                            }
                            if let Some(inside) = cache.inside(a, b) {
                                assert_eq!(inside, 0.5 * i as f64, "segment {i}");
                            }
                        }
                    }
                });
            }
        });
        assert!(
            answered.into_inner() > n,
            "too few answers to test anything"
        );
    }

    /// More segments than slots: each lookup answers for its own segment or not at all,
    /// the last recorded is known, and most slots are in use.
    #[test]
    fn segments_beyond_the_slots_evict_others_and_never_answer_for_them() {
        let cache = SegmentCache::for_routes_of(usize::MAX);
        let capacity = SLOTS.1;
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
