//! How close a planner run comes to the reference front: hypervolume ratio and length gaps.

use imoabc_core::indicators::hypervolume;
use serde::{Deserialize, Serialize};

use super::ReferenceFront;

/// Relative slack above the reference's top clearance within which a route is still
/// compared with the top point (the top is a bracket's lower end, 10⁻⁴ below the truth).
const TOP_SLACK: f64 = 1e-3;

/// The length scale of the hypervolume's reference point: the longer of the straight
/// start–goal distance and the exact shortest route (on maps where routes wind, the
/// shortest route can be many times the straight line).
fn straight_length(reference: &ReferenceFront) -> f64 {
    let [sx, sy] = reference.start;
    let [gx, gy] = reference.goal;
    let shortest = reference.points.first().map_or(0.0, |p| p.length);
    (gx - sx).hypot(gy - sy).max(shortest)
}

/// The hypervolume of a planner run's front divided by that of the reference front.
///
/// `front` holds the run's routes as `(length, safety)` pairs. Both fronts are taken in the
/// minimised space `(length, −safety)` with the reference point `(2 × L, 0)`, where `L` is
/// the longer of the straight start–goal distance and the exact shortest route (so a map
/// where routes wind gets a reference point beyond its routes), and measured with
/// [`imoabc_core::indicators::hypervolume`]. Routes longer than `2 L` or with zero safety
/// add nothing.
///
/// The reference front is the physical limit, so the ratio is at most 1 up to the
/// reference's arc approximation (its lengths are within 0.03 % above exact) and clearance
/// bracket (10⁻⁴ relative); a run whose safety is capped at a safe distance is compared as
/// it is. Returns NaN when the reference front has zero hypervolume (its best clearance is
/// 0, e.g. a start touching an obstacle) or contains non-finite values.
pub fn hypervolume_ratio(front: &[[f64; 2]], reference: &ReferenceFront) -> f64 {
    let straight = straight_length(reference);
    let refs: Vec<[f64; 2]> = reference
        .points
        .iter()
        .map(|p| [p.length, p.clearance])
        .collect();
    let (a, b) = (
        path_hypervolume(front, straight),
        path_hypervolume(&refs, straight),
    );
    if b > 0.0 && b.is_finite() {
        a / b
    } else {
        f64::NAN
    }
}

/// Hypervolume of a (length, safety) front in the minimised space (length, −safety) with
/// reference point (2 × `straight`, 0): the area the routes dominate between twice the
/// straight line's length and zero clearance (NaN for malformed points).
pub fn path_hypervolume(front: &[[f64; 2]], straight: f64) -> f64 {
    let points: Vec<[f64; 2]> = front.iter().map(|&[l, s]| [l, -s]).collect();
    hypervolume(&points, &[2.0 * straight, 0.0]).unwrap_or(f64::NAN)
}

/// The reference's shortest length among its points with clearance at least `safety`
/// (the top point for a safety up to [`TOP_SLACK`] above the top clearance), if any.
fn reference_length(reference: &ReferenceFront, safety: f64) -> Option<f64> {
    let pts = &reference.points;
    if let Some(p) = pts.iter().find(|p| p.clearance >= safety) {
        return Some(p.length);
    }
    let top = pts.last()?;
    (safety <= top.clearance * (1.0 + TOP_SLACK)).then_some(top.length)
}

/// For each route `(length, safety)` of a planner run (in the given order), its safety and
/// its relative length gap to the reference:
/// `(length − L_ref(safety)) / L_ref(safety)`, where `L_ref(safety)` is the length of the
/// shortest reference route whose clearance is at least `safety`.
///
/// The reference front is sampled at clearance levels, so `L_ref` is taken from the first
/// level at or above the route's safety: it can only overstate the exact limit, and a route
/// between two levels may show a small negative gap. A route up to 0.1 % safer than the
/// reference's top point is compared with that point; a route safer still (more than any
/// route can have, so a sign of a measuring mismatch) gets a NaN gap.
pub fn length_gap(front: &[[f64; 2]], reference: &ReferenceFront) -> Vec<(f64, f64)> {
    front
        .iter()
        .map(|&[length, safety]| {
            let gap = reference_length(reference, safety)
                .map_or(f64::NAN, |l_ref| (length - l_ref) / l_ref);
            (safety, gap)
        })
        .collect()
}

/// Summary statistics of [`length_gap`]: the median and the largest relative gap over the
/// routes with a defined gap.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GapSummary {
    /// Routes with a defined (non-NaN) gap.
    pub routes: usize,
    /// Routes whose gap is NaN (safer than the reference's top point).
    pub undefined: usize,
    /// Median relative gap (mean of the middle two for an even count; NaN for no routes).
    pub median: f64,
    /// Largest relative gap (NaN for no routes).
    pub max: f64,
}

/// Summarises the per-route gaps of [`length_gap`].
pub fn gap_summary(gaps: &[(f64, f64)]) -> GapSummary {
    let mut g: Vec<f64> = gaps
        .iter()
        .map(|&(_, x)| x)
        .filter(|x| !x.is_nan())
        .collect();
    g.sort_by(f64::total_cmp);
    let n = g.len();
    let median = match n {
        0 => f64::NAN,
        _ if n % 2 == 1 => g[n / 2],
        _ => 0.5 * (g[n / 2 - 1] + g[n / 2]),
    };
    GapSummary {
        routes: n,
        undefined: gaps.len() - n,
        median,
        max: g.last().copied().unwrap_or(f64::NAN),
    }
}
