//! Moving AI pathfinding benchmark files (Sturtevant 2012): octile `.map` grids and `.scen`
//! scenario lists.
//!
//! ## `.map`
//! ```text
//! type octile
//! height H
//! width W
//! map
//! <H rows of W characters>
//! ```
//! `height` and `width` may come in either order (blank lines in the header are skipped). Passable cells are `.`, `G` and `S`;
//! blocked cells are `@`, `O`, `T` and `W`; any other character is an error that names its
//! line and column. CRLF line ends and trailing blank lines are accepted.
//!
//! Cell `(x, y)` is column `x`, row `y` counted from the **top**, and covers
//! `[x, x+1] × [H−1−y, H−y]` in world units (resolution 1, origin `[0, 0]`), exactly like an
//! image pixel: the grid is the one an image of the same cells would give, and
//! [`OccupancyGrid::is_obstacle`]`(x, y)` answers for cell `(x, y)`.
//!
//! A map of more than the cell limit ([`MAX_MOVINGAI_CELLS`] = 2^28 by default, the image
//! loader's limit; see [`limits`](mod@crate::limits)) is
//! refused from its header, before anything is allocated.
//!
//! ## `.scen`
//! ```text
//! version 1
//! bucket  map  width  height  start_x  start_y  goal_x  goal_y  optimal_length
//! ```
//! One scenario a line, fields separated by whitespace (tabs in the published files); blank
//! lines are skipped. Coordinates are cells as above. See [`Scenario`].
//!
//! ## Example
//! ```
//! use imoabc_geometry::{parse_scenarios, ObstacleMap, Point};
//! let map = ObstacleMap::from_movingai_str("type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n")?;
//! // Cell (1, 0) is the '@' in the top row: it covers [1, 2] x [1, 2].
//! assert!(map.point_in_obstacle(Point::new(1.5, 1.5)));
//! assert!(!map.point_in_obstacle(Point::new(1.5, 0.5)));
//! let scen = parse_scenarios("version 1\n0\tm.map\t3\t2\t0\t0\t2\t0\t4\n")?;
//! // No corner cutting past the '@': the octile optimum goes round it, 4 orthogonal steps.
//! assert_eq!(scen[0].optimal_length, 4.0);
//! assert_eq!(scen[0].start_point(), Point::new(0.5, 1.5)); // top-left cell's centre
//! assert!(map.segment_collides(scen[0].start_point(), scen[0].goal_point()));
//! # Ok::<(), imoabc_geometry::MapError>(())
//! ```

use std::path::{Path, PathBuf};

use crate::error::{memory_path, MapError};
use crate::grid::OccupancyGrid;
use crate::limits::MAX_CELLS;
use crate::load::read_file;
use crate::Point;

/// The largest Moving AI map accepted by default, in cells (`width * height`): 2^28, the
/// same limit as for images ([`limits::set`](crate::limits::set) changes both).
pub const MAX_MOVINGAI_CELLS: usize = MAX_CELLS;

fn map_err(path: &Path, line: usize, reason: impl Into<String>) -> MapError {
    MapError::MovingAi {
        path: path.to_path_buf(),
        line,
        reason: reason.into(),
    }
}

fn scen_err(path: &Path, line: usize, reason: impl Into<String>) -> MapError {
    MapError::MovingAiScenario {
        path: path.to_path_buf(),
        line,
        reason: reason.into(),
    }
}

/// Lines of a text with their 1-based numbers, without `\n` or a trailing `\r`.
fn numbered_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.split('\n')
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .enumerate()
        .map(|(i, l)| (i + 1, l))
}

/// Parses the text of an octile `.map` file into an occupancy grid (resolution 1, origin
/// `[0, 0]`, row 0 = the top row of the file).
pub fn parse_movingai_map(text: &str) -> Result<OccupancyGrid, MapError> {
    parse_map_at(text, &memory_path())
}

/// Reads an octile `.map` file into an occupancy grid (see [`parse_movingai_map`]).
pub fn load_movingai_map(path: impl AsRef<Path>) -> Result<OccupancyGrid, MapError> {
    let path = path.as_ref();
    let bytes = read_file(path)?;
    // Invalid UTF-8 becomes U+FFFD, which the parser reports with its line and column.
    parse_map_at(&String::from_utf8_lossy(&bytes), path)
}

pub(crate) fn parse_map_at(text: &str, path: &Path) -> Result<OccupancyGrid, MapError> {
    let mut lines = numbered_lines(text);
    // The next non-blank header line, split into words.
    let mut header = |what: &str| -> Result<(usize, Vec<&str>), MapError> {
        match lines.by_ref().find(|(_, l)| !l.trim().is_empty()) {
            Some((n, l)) => Ok((n, l.split_whitespace().collect())),
            None => Err(map_err(
                path,
                text.split('\n').count(),
                format!("the file ends before {what}"),
            )),
        }
    };
    let (n, words) = header("the header line `type octile`")?;
    match words.as_slice() {
        ["type", "octile"] => {}
        ["type", other] => {
            return Err(map_err(
                path,
                n,
                format!("unsupported map type `{other}`; only `type octile` is read"),
            ))
        }
        _ => {
            return Err(map_err(
                path,
                n,
                "missing header: a Moving AI map starts with `type octile`",
            ))
        }
    }
    let mut height: Option<usize> = None;
    let mut width: Option<usize> = None;
    let map_line = loop {
        let (n, words) = header("the `map` line")?;
        let (key, value) = match words.as_slice() {
            ["map"] => break n,
            [key @ ("height" | "width"), value] => (*key, *value),
            _ => {
                return Err(map_err(
                    path,
                    n,
                    "expected `height H`, `width W` or `map` in the header",
                ))
            }
        };
        let v: usize = value.parse().map_err(|_| {
            map_err(
                path,
                n,
                format!("`{key}` must be a whole number of cells, not `{value}`"),
            )
        })?;
        if v == 0 {
            return Err(map_err(path, n, format!("`{key}` must be at least 1")));
        }
        let slot = if key == "height" {
            &mut height
        } else {
            &mut width
        };
        if slot.replace(v).is_some() {
            return Err(map_err(path, n, format!("`{key}` is given twice")));
        }
    };
    let (Some(h), Some(w)) = (height, width) else {
        let missing = if height.is_none() { "height" } else { "width" };
        return Err(map_err(
            path,
            map_line,
            format!("the header has no `{missing}` line before `map`"),
        ));
    };
    let limit = crate::limits::current().max_cells;
    if w.checked_mul(h).is_none_or(|c| c > limit) {
        return Err(map_err(
            path,
            map_line,
            format!("the map is {w} x {h} cells, more than the limit of {limit} cells"),
        ));
    }
    // Grow with the rows actually present: a short file claiming a huge size allocates little.
    let mut cells: Vec<bool> = Vec::with_capacity((w * h).min(text.len()));
    // Lines after the last non-blank one are trailing blank lines, not empty rows.
    let last_text_line = numbered_lines(text)
        .filter(|(_, l)| !l.trim().is_empty())
        .last()
        .map_or(0, |(n, _)| n);
    for row in 0..h {
        let Some((n, line)) = lines.next().filter(|&(n, _)| n <= last_text_line) else {
            return Err(map_err(
                path,
                text.split('\n').count(),
                format!("too few rows: the header says {h} rows, the file has {row}"),
            ));
        };
        let mut count = 0usize;
        for (i, c) in line.chars().enumerate() {
            if i >= w {
                return Err(map_err(
                    path,
                    n,
                    format!(
                        "row {row} has {} cells, expected width {w}",
                        line.chars().count()
                    ),
                ));
            }
            let blocked = match c {
                '.' | 'G' | 'S' => false,
                '@' | 'O' | 'T' | 'W' => true,
                other => {
                    return Err(map_err(
                        path,
                        n,
                        format!(
                            "column {}: unknown cell character {other:?} (passable: . G S; blocked: @ O T W)",
                            i + 1
                        ),
                    ))
                }
            };
            cells.push(blocked);
            count += 1;
        }
        if count < w {
            return Err(map_err(
                path,
                n,
                format!("row {row} has {count} cells, expected width {w}"),
            ));
        }
    }
    if let Some((n, _)) = lines.find(|(_, l)| !l.trim().is_empty()) {
        return Err(map_err(
            path,
            n,
            format!("unexpected text after the {h} map rows"),
        ));
    }
    OccupancyGrid::new(w, h, cells, 1.0, [0.0, 0.0])
}

/// One Moving AI scenario: a start and a goal cell on a map, with the length of the
/// shortest 8-connected grid path between their centres that never cuts a blocked cell's
/// corner (diagonal steps cost √2).
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The bucket (scenarios of similar difficulty share one; `optimal_length / 4`, rounded down, in the published sets).
    pub bucket: u32,
    /// The map file name as written in the scenario file.
    pub map: String,
    /// Map width in cells.
    pub width: usize,
    /// Map height in cells.
    pub height: usize,
    /// Start cell `[x, y]`: column x, row y counted from the top.
    pub start: [usize; 2],
    /// Goal cell `[x, y]`: column x, row y counted from the top.
    pub goal: [usize; 2],
    /// Length of the optimal octile grid path (no corner cutting), as printed in the file.
    pub optimal_length: f64,
}

impl Scenario {
    /// World coordinates of the centre of cell `[x, y]` of this scenario's map (resolution
    /// 1, origin bottom-left): `(x + 0.5, H − 1 − y + 0.5)`.
    pub fn cell_centre(&self, cell: [usize; 2]) -> Point {
        Point::new(
            cell[0] as f64 + 0.5,
            self.height as f64 - cell[1] as f64 - 0.5,
        )
    }

    /// The start cell's centre in world coordinates.
    pub fn start_point(&self) -> Point {
        self.cell_centre(self.start)
    }

    /// The goal cell's centre in world coordinates.
    pub fn goal_point(&self) -> Point {
        self.cell_centre(self.goal)
    }
}

/// Parses the text of a `.scen` file (`version 1`, then one scenario a line).
///
/// Every scenario's start and goal must lie inside its `width × height`, and its optimal
/// length must be a finite number `>= 0`; a line that breaks a rule is an error naming it.
pub fn parse_scenarios(text: &str) -> Result<Vec<Scenario>, MapError> {
    parse_scenarios_at(text, &memory_path())
}

/// How [`scenario_map_path`] found a scenario's map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapLookup {
    /// At the path the scenario names, relative to the scenario file's folder.
    AsWritten,
    /// By its file name in the scenario file's folder (scenario files in the wild name
    /// their map by its place in the benchmark's own tree, e.g. `maps/rooms/32room_000.map`).
    Beside,
}

/// The map file of a scenario whose map is named `map` in scenario file `scenarios`: the
/// path as written, relative to the scenario file's folder, if that file exists, else the
/// map's file name beside the scenario file.
///
/// # Errors
/// [`MapError::ScenarioMapNotFound`] naming both paths tried ([`MapError::NotFound`] when
/// the scenario names the map by its file name alone).
pub fn scenario_map_path(scenarios: &Path, map: &str) -> Result<(PathBuf, MapLookup), MapError> {
    let dir = scenarios.parent().unwrap_or_else(|| Path::new(""));
    let as_written = dir.join(map);
    if as_written.is_file() {
        return Ok((as_written, MapLookup::AsWritten));
    }
    let beside = dir.join(Path::new(map).file_name().unwrap_or_default());
    if beside.is_file() {
        return Ok((beside, MapLookup::Beside));
    }
    if beside == as_written {
        return Err(MapError::NotFound { path: as_written });
    }
    Err(MapError::ScenarioMapNotFound {
        scenarios: scenarios.to_path_buf(),
        name: map.to_string(),
        as_written,
        beside,
    })
}

/// Reads a `.scen` file (see [`parse_scenarios`]).
pub fn load_scenarios(path: impl AsRef<Path>) -> Result<Vec<Scenario>, MapError> {
    let path = path.as_ref();
    let bytes = read_file(path)?;
    parse_scenarios_at(&String::from_utf8_lossy(&bytes), path)
}

fn parse_scenarios_at(text: &str, path: &Path) -> Result<Vec<Scenario>, MapError> {
    let mut lines = numbered_lines(text).filter(|(_, l)| !l.trim().is_empty());
    match lines.next() {
        Some((n, l)) => {
            let words: Vec<&str> = l.split_whitespace().collect();
            let ok = matches!(words.as_slice(), ["version", v] if v.parse::<f64>() == Ok(1.0));
            if !ok {
                return Err(scen_err(
                    path,
                    n,
                    "missing header: a scenario file starts with `version 1`",
                ));
            }
        }
        None => {
            return Err(scen_err(
                path,
                1,
                "the file is empty (expected `version 1`)",
            ))
        }
    }
    let mut out = Vec::new();
    for (n, line) in lines {
        out.push(parse_scenario_line(line).map_err(|reason| scen_err(path, n, reason))?);
    }
    Ok(out)
}

fn parse_scenario_line(line: &str) -> Result<Scenario, String> {
    let f: Vec<&str> = line.split_whitespace().collect();
    if f.len() != 9 {
        return Err(format!(
            "expected 9 fields (bucket map width height start_x start_y goal_x goal_y optimal_length), found {}",
            f.len()
        ));
    }
    let int = |i: usize, name: &str| -> Result<usize, String> {
        f[i].parse::<usize>()
            .map_err(|_| format!("`{name}` must be a whole number >= 0, not `{}`", f[i]))
    };
    let bucket =
        u32::try_from(int(0, "bucket")?).map_err(|_| "`bucket` is too large".to_string())?;
    let (width, height) = (int(2, "width")?, int(3, "height")?);
    if width == 0 || height == 0 {
        return Err(format!("the map size {width} x {height} has no cells"));
    }
    let start = [int(4, "start_x")?, int(5, "start_y")?];
    let goal = [int(6, "goal_x")?, int(7, "goal_y")?];
    for (name, c) in [("start", start), ("goal", goal)] {
        if c[0] >= width || c[1] >= height {
            return Err(format!(
                "{name} cell ({}, {}) is outside the {width} x {height} map",
                c[0], c[1]
            ));
        }
    }
    let optimal_length: f64 = f[8]
        .parse()
        .map_err(|_| format!("`optimal_length` must be a number, not `{}`", f[8]))?;
    if !(optimal_length.is_finite() && optimal_length >= 0.0) {
        return Err(format!(
            "`optimal_length` must be finite and >= 0, not {optimal_length}"
        ));
    }
    Ok(Scenario {
        bucket,
        map: f[1].to_string(),
        width,
        height,
        start,
        goal,
        optimal_length,
    })
}

/// The scenario file that conventionally goes with a map file: `X.map` → `X.map.scen`.
pub fn scenario_path_for(map: impl AsRef<Path>) -> PathBuf {
    let mut s = map.as_ref().as_os_str().to_owned();
    s.push(".scen");
    PathBuf::from(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_top_down() {
        let g = parse_movingai_map("type octile\nheight 2\nwidth 3\nmap\n@..\n..T\n").unwrap();
        assert_eq!(g.cells(), &[true, false, false, false, false, true]);
        assert!(g.occ(0, 1) && g.occ(2, 0));
    }

    #[test]
    fn huge_header_is_refused_before_allocating() {
        let e = parse_movingai_map("type octile\nheight 100000\nwidth 100000\nmap\n").unwrap_err();
        assert!(matches!(e, MapError::MovingAi { line: 4, .. }), "{e}");
    }
}
