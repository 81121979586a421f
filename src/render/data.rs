//! What a picture draws, as data, and the text chunks that carry it in a PNG.
//!
//! Every figure describes the data it draws as JSON ([`Figure::drawn`](super::Figure)):
//! the routes, points and values plotted, the map's obstacles, the titles. A PNG written
//! by [`to_png`](super::to_png) carries the SHA-256 of that JSON's compact text as the
//! `tEXt` chunk [`DATA_KEY`], a one-line summary of it as the `iTXt` chunk
//! [`SUMMARY_KEY`] and, once a program has called [`set_png_command`], the command that
//! drew it as the `iTXt` chunk [`COMMAND_KEY`]. Two pictures with the same data hash
//! draw the same data, whatever their pixels; `scripts/pictures.sh --check` compares the
//! committed pictures of `docs/` with what their commands draw now this way.

use std::sync::OnceLock;

use serde_json::{json, Value};
use sha2::{Digest, Sha256};

use imoabc_geometry::{CostMap, ObstacleMap};

use super::map::obstacle_rects;
use crate::planner::PlanResult;

/// The `tEXt` keyword of the SHA-256 (lowercase hex) of the JSON of what a PNG draws.
pub const DATA_KEY: &str = "imoabc:data";
/// The `iTXt` keyword of a one-line summary of what a PNG draws ("56 routes on a 60 × 60
/// map").
pub const SUMMARY_KEY: &str = "imoabc:summary";
/// The `iTXt` keyword of the command that drew a PNG (see [`set_png_command`]).
pub const COMMAND_KEY: &str = "imoabc:command";

/// The command recorded in the PNGs of this process.
static COMMAND: OnceLock<String> = OnceLock::new();

/// Records `command` (a shell command line) as the command that draws every PNG this
/// process writes from now on: each carries it as the `iTXt` chunk [`COMMAND_KEY`]. The
/// first call wins; without one, PNGs carry no command. The `imoabc` binary records its
/// own command line.
pub fn set_png_command(command: impl Into<String>) {
    // A second call changes nothing: the PNGs of one process name one command.
    let _ = COMMAND.set(command.into());
}

/// The command recorded by [`set_png_command`], if any.
pub(crate) fn png_command() -> Option<&'static str> {
    COMMAND.get().map(String::as_str)
}

/// What a figure draws: the JSON that its hash is taken of, and a one-line summary.
#[derive(Clone, Debug)]
pub(crate) struct Drawn {
    /// The data, as built by the figure.
    pub(crate) data: Value,
    /// One line for people ("3 series, 300 points").
    pub(crate) summary: String,
}

impl Drawn {
    /// The SHA-256, lowercase hex, of the data's compact JSON text (object keys in the
    /// order serde_json keeps them, floats in their shortest round-trip form, non-finite
    /// numbers as `null`).
    pub(crate) fn digest(&self) -> String {
        let text = self.data.to_string();
        hex(&Sha256::digest(text.as_bytes()))
    }
}

/// Lowercase hex of `bytes`.
fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// "1 route" / "3 routes".
pub(crate) fn count(n: usize, what: &str) -> String {
    format!("{n} {what}{}", if n == 1 { "" } else { "s" })
}

/// Named series as drawn, `[{"name": name, key: values}, ...]`, and their summary
/// ("imoabc 3 points, moabc 1 point", each counted as `what`).
pub(crate) fn named_series<T: serde::Serialize>(
    items: &[(&str, Vec<T>)],
    key: &str,
    what: &str,
) -> (Value, String) {
    let data = items
        .iter()
        .map(|(name, values)| {
            let mut entry = serde_json::Map::new();
            entry.insert("name".into(), json!(name));
            entry.insert(key.into(), json!(values));
            Value::Object(entry)
        })
        .collect();
    let summary = items
        .iter()
        .map(|(name, values)| format!("{name} {}", count(values.len(), what)))
        .collect::<Vec<_>>()
        .join(", ");
    (data, summary)
}

/// The map as drawn: its box and its obstacles (the occupancy grid's cells merged into
/// rectangles, or the polygons' rings).
pub(crate) fn map_data(map: &ObstacleMap) -> Value {
    let b = map.bounds();
    let obstacles = match map.occupancy() {
        Some(grid) => json!({
            "rectangles": obstacle_rects(grid)
                .into_iter()
                .map(|(lo, hi)| [lo.0, lo.1, hi.0, hi.1])
                .collect::<Vec<_>>()
        }),
        None => {
            let ring = |r: &[imoabc_geometry::Point]| -> Vec<[f64; 2]> {
                r.iter().map(|q| [q.x, q.y]).collect()
            };
            json!({
                "polygons": map
                    .polygons()
                    .iter()
                    .map(|p| json!({
                        "exterior": ring(&p.exterior),
                        "holes": p.holes.iter().map(|h| ring(h)).collect::<Vec<_>>(),
                    }))
                    .collect::<Vec<_>>()
            })
        }
    };
    json!({
        "bounds": [b.min.x, b.min.y, b.max.x, b.max.y],
        "obstacles": obstacles,
    })
}

/// A cost map as drawn under the routes: its grid and the SHA-256 of its cells.
pub(crate) fn cost_map_data(costs: &CostMap) -> Value {
    json!({
        "width": costs.width(),
        "height": costs.height(),
        "resolution": costs.resolution(),
        "origin": costs.origin(),
        "cells_sha256": hex(&Sha256::digest(costs.cells())),
    })
}

/// A plan's routes as drawn: the objective names and every route (waypoints, filleted
/// path, values, membership, rank). The search's bookkeeping (evaluations, cycles,
/// history, why it stopped) is not drawn and not included.
pub(crate) fn routes_data(result: &PlanResult) -> Value {
    json!({
        "objectives": result.objectives,
        "min_turn_radius": result.min_turn_radius,
        "routes": result.routes,
    })
}
