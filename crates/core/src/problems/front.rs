//! Samplers of analytic Pareto fronts.
//!
//! Two-objective fronts are unions of parametric curve pieces (and isolated points);
//! [`sample_pieces_2d`] spreads `n` points over them evenly by arc length, the ends of
//! every piece included. Three-objective fronts are sampled on the positive octant of
//! the unit sphere ([`sphere_octant`]) or on a triangular lattice of the plane
//! `f1 + f2 + f3 = 1` ([`simplex_lattice`]).

use std::f64::consts::FRAC_PI_2;

/// One connected piece of a two-objective front.
#[derive(Clone, Copy, Debug)]
pub enum Piece {
    /// A single isolated front point `(f1, f2)`.
    Point([f64; 2]),
    /// The curve `t ↦ curve(t)` for `t ∈ [t0, t1]` (continuous in `t`).
    Curve {
        /// The parametrisation of the piece.
        curve: fn(f64) -> [f64; 2],
        /// Start of the parameter range.
        t0: f64,
        /// End of the parameter range.
        t1: f64,
    },
}

/// The front curve `f2 = 1 − √f1`, parametrised by `t = √f1` (smooth at `f1 = 0`).
pub(crate) fn sqrt_curve(t: f64) -> [f64; 2] {
    [t * t, 1.0 - t]
}

/// The front curve `f2 = 1 − f1²`, parametrised by `t = f1`.
pub(crate) fn square_curve(t: f64) -> [f64; 2] {
    [t, 1.0 - t * t]
}

/// The front line `f2 = 1 − f1`, parametrised by `t = f1`.
pub(crate) fn line_curve(t: f64) -> [f64; 2] {
    [t, 1.0 - t]
}

/// Resolution of the arc-length tables (polyline segments per curve piece).
const ARC_TABLE: usize = 4096;

/// Cumulative arc length of a curve piece at `ARC_TABLE + 1` equally spaced parameters.
fn arc_table(curve: fn(f64) -> [f64; 2], t0: f64, t1: f64) -> Vec<f64> {
    let mut table = Vec::with_capacity(ARC_TABLE + 1);
    table.push(0.0);
    let mut previous = curve(t0);
    let mut total = 0.0;
    for i in 1..=ARC_TABLE {
        let t = t0 + (t1 - t0) * (i as f64 / ARC_TABLE as f64);
        let p = curve(t);
        total += (p[0] - previous[0]).hypot(p[1] - previous[1]);
        table.push(total);
        previous = p;
    }
    table
}

/// The parameter at arc length `s` of a piece, by linear interpolation in its table.
fn parameter_at(table: &[f64], t0: f64, t1: f64, s: f64) -> f64 {
    let last = table.len() - 1;
    // First index whose cumulative length is >= s.
    let hi = table.partition_point(|&c| c < s).clamp(1, last);
    let lo = hi - 1;
    let span = table[hi] - table[lo];
    let frac = if span > 0.0 {
        ((s - table[lo]) / span).clamp(0.0, 1.0)
    } else {
        0.0
    };
    t0 + (t1 - t0) * ((lo as f64 + frac) / last as f64)
}

/// Splits `n` points over items of real-valued `shares` (summing to about `n`) by the
/// largest-remainder rule, so the integer counts sum to exactly `n`.
fn largest_remainder(shares: &[f64], n: usize) -> Vec<usize> {
    let mut counts: Vec<usize> = shares.iter().map(|s| s.max(0.0).floor() as usize).collect();
    let assigned: usize = counts.iter().sum();
    if assigned > n {
        // Can only happen through rounding of inconsistent shares: trim from the end.
        let mut excess = assigned - n;
        for c in counts.iter_mut().rev() {
            let cut = (*c).min(excess);
            *c -= cut;
            excess -= cut;
        }
        return counts;
    }
    let mut order: Vec<usize> = (0..shares.len()).collect();
    order.sort_by(|&a, &b| {
        let ra = shares[a] - shares[a].floor();
        let rb = shares[b] - shares[b].floor();
        rb.total_cmp(&ra).then(a.cmp(&b))
    });
    let mut missing = n - assigned;
    let mut k = 0;
    while missing > 0 && !order.is_empty() {
        counts[order[k % order.len()]] += 1;
        missing -= 1;
        k += 1;
    }
    counts
}

/// Samples `n` points over the pieces of a two-objective front, evenly by arc length.
///
/// Every isolated point is kept once; the remaining points go to the curve pieces so
/// that the spacing along every piece is about the same, each piece's two ends included
/// (a piece given a single point contributes its start). Returns exactly `n` points when
/// `n >=` the number of pieces, otherwise `n` points spread over the longest pieces.
pub fn sample_pieces_2d(pieces: &[Piece], n: usize) -> Vec<Vec<f64>> {
    if n == 0 || pieces.is_empty() {
        return Vec::new();
    }
    let tables: Vec<Option<Vec<f64>>> = pieces
        .iter()
        .map(|piece| match *piece {
            Piece::Point(_) => None,
            Piece::Curve { curve, t0, t1 } => Some(arc_table(curve, t0, t1)),
        })
        .collect();
    let lengths: Vec<f64> = tables
        .iter()
        .map(|t| t.as_ref().map_or(0.0, |t| t[t.len() - 1]))
        .collect();
    let total: f64 = lengths.iter().sum();
    let counts = if n >= pieces.len() {
        // (m_i - 1) * delta = L_i for every piece, sum m_i = n.
        let free = (n - pieces.len()) as f64;
        let shares: Vec<f64> = pieces
            .iter()
            .zip(&lengths)
            .map(|(piece, &len)| match piece {
                Piece::Point(_) => 1.0,
                Piece::Curve { .. } if total > 0.0 => 1.0 + free * len / total,
                Piece::Curve { .. } => 1.0 + free / pieces.len() as f64,
            })
            .collect();
        let mut counts = largest_remainder(&shares, n);
        // Isolated points get exactly one sample; move any surplus to the curves.
        let mut surplus = 0;
        for (c, piece) in counts.iter_mut().zip(pieces) {
            if matches!(piece, Piece::Point(_)) && *c > 1 {
                surplus += *c - 1;
                *c = 1;
            }
        }
        if surplus > 0 {
            if let Some(longest) =
                (0..pieces.len()).max_by(|&a, &b| lengths[a].total_cmp(&lengths[b]))
            {
                counts[longest] += surplus;
            }
        }
        counts
    } else {
        let weights: Vec<f64> = if total > 0.0 {
            lengths.iter().map(|l| n as f64 * l / total).collect()
        } else {
            vec![n as f64 / pieces.len() as f64; pieces.len()]
        };
        largest_remainder(&weights, n)
    };

    let mut out = Vec::with_capacity(n);
    for ((piece, table), &m) in pieces.iter().zip(&tables).zip(&counts) {
        if m == 0 {
            continue;
        }
        match (*piece, table) {
            (Piece::Point(p), _) => out.push(p.to_vec()),
            (Piece::Curve { curve, t0, t1 }, Some(table)) => {
                let len = table[table.len() - 1];
                for i in 0..m {
                    let t = if m == 1 || i == 0 {
                        t0
                    } else if i == m - 1 {
                        t1
                    } else {
                        parameter_at(table, t0, t1, len * i as f64 / (m - 1) as f64)
                    };
                    out.push(curve(t).to_vec());
                }
            }
            (Piece::Curve { .. }, None) => {}
        }
    }
    out
}

/// About `n` points on the positive octant of the unit sphere `f1² + f2² + f3² = 1`.
///
/// Rings of equal polar spacing `δ` around the `f3` axis, each ring holding points at
/// about the same spacing `δ` along it, both of its ends (on the `f1 = 0` and `f2 = 0`
/// planes) included; the pole `(0, 0, 1)` is one point. Returns at least one point for
/// `n >= 1`, the count within a few percent of `n` for `n` of a few hundred or more.
pub fn sphere_octant(n: usize) -> Vec<Vec<f64>> {
    if n == 0 {
        return Vec::new();
    }
    if n == 1 {
        return vec![vec![0.0, 0.0, 1.0]];
    }
    // With m rings (m - 1 = q gaps): count ≈ 2 q² / π + q + 1. Solve for q.
    let target = n as f64;
    let a = 2.0 / std::f64::consts::PI;
    let q = ((-1.0 + (1.0 + 4.0 * a * (target - 1.0)).sqrt()) / (2.0 * a))
        .round()
        .max(1.0) as usize;
    let mut out = Vec::with_capacity(n + q);
    for i in 0..=q {
        let theta = FRAC_PI_2 * i as f64 / q as f64;
        let (s, c) = theta.sin_cos();
        let along = (q as f64 * s).round() as usize;
        if along == 0 {
            out.push(vec![s, 0.0, c]);
            continue;
        }
        for k in 0..=along {
            let phi = FRAC_PI_2 * k as f64 / along as f64;
            let (sp, cp) = phi.sin_cos();
            out.push(vec![s * cp, s * sp, c]);
        }
    }
    out
}

/// The triangular lattice `(i, j, H − i − j) / H` of the plane `f1 + f2 + f3 = 1`
/// (`f ≥ 0`), keeping the points for which `keep(i, j, H)` holds, with the smallest
/// `H` whose kept count reaches `n` (or the one before, when it is closer to `n`).
pub fn simplex_lattice(n: usize, keep: fn(usize, usize, usize) -> bool) -> Vec<Vec<f64>> {
    if n == 0 {
        return Vec::new();
    }
    let count = |h: usize| {
        let mut c = 0usize;
        for i in 0..=h {
            for j in 0..=h - i {
                if keep(i, j, h) {
                    c += 1;
                }
            }
        }
        c
    };
    let mut h = 1;
    let mut previous = 0;
    loop {
        let c = count(h);
        if c >= n || h > 100_000 {
            if h > 1 && n.abs_diff(previous) < c.abs_diff(n) && previous > 0 {
                h -= 1;
            }
            break;
        }
        previous = c;
        h += 1;
    }
    let scale = h as f64;
    let mut out = Vec::new();
    for i in 0..=h {
        for j in 0..=h - i {
            if keep(i, j, h) {
                let k = h - i - j;
                out.push(vec![i as f64 / scale, j as f64 / scale, k as f64 / scale]);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(t: f64) -> [f64; 2] {
        [t, 1.0 - t]
    }

    #[test]
    fn counts_are_exact_for_any_n() {
        let pieces = [
            Piece::Point([0.0, 1.0]),
            Piece::Curve {
                curve: line,
                t0: 0.25,
                t1: 0.5,
            },
            Piece::Curve {
                curve: line,
                t0: 0.75,
                t1: 1.0,
            },
        ];
        for n in 0..50 {
            let front = sample_pieces_2d(&pieces, n);
            assert_eq!(front.len(), n, "n = {n}");
            assert!(front.iter().all(|p| (p[0] + p[1] - 1.0).abs() < 1e-15));
        }
        // With at least one point per piece the isolated point is always there.
        assert!(sample_pieces_2d(&pieces, 3).contains(&vec![0.0, 1.0]));
        assert!(sample_pieces_2d(&[], 10).is_empty());
    }

    #[test]
    fn three_objective_samplers_handle_small_n() {
        assert!(sphere_octant(0).is_empty());
        for n in 1..40 {
            let s = sphere_octant(n);
            assert!(!s.is_empty());
            assert!(s
                .iter()
                .all(|p| (p.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12));
            let l = simplex_lattice(n, |_, _, _| true);
            assert!(!l.is_empty());
            assert!(l
                .iter()
                .all(|p| (p.iter().sum::<f64>() - 1.0).abs() < 1e-12));
        }
        assert!(simplex_lattice(0, |_, _, _| true).is_empty());
        // The full lattice of order H has (H + 1)(H + 2)/2 points.
        assert_eq!(simplex_lattice(66, |_, _, _| true).len(), 66);
    }
}
