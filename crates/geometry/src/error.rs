//! The one error type of this crate: every way a map can fail to load or build.

use std::path::PathBuf;

use crate::ros_mode::RosMode;

/// Why a map could not be loaded or built.
///
/// Every variant names the file involved (where there is one) and reads as a sentence a
/// user can act on. No loader panics on bad input: it returns one of these.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MapError {
    /// The map file does not exist.
    #[error("map file not found: {}", path.display())]
    NotFound {
        /// The path that was asked for.
        path: PathBuf,
    },
    /// A scenario file's map is neither where the scenario names it nor beside the
    /// scenario file.
    #[error(
        "the map `{name}` of scenario file {} was not found: tried {} (as written) and {} (its file name beside the scenario file)",
        scenarios.display(), as_written.display(), beside.display()
    )]
    ScenarioMapNotFound {
        /// The scenario file.
        scenarios: PathBuf,
        /// The map as the scenario names it.
        name: String,
        /// The path as written, relative to the scenario file's folder.
        as_written: PathBuf,
        /// The map's file name in the scenario file's folder.
        beside: PathBuf,
    },
    /// The file exists but could not be read.
    #[error("cannot read map file {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },
    /// The file extension is not one this crate reads.
    #[error(
        "unsupported map format for {}: expected .bmp, .png, .pgm, .yaml, .yml, .json or .map",
        path.display()
    )]
    UnsupportedFormat {
        /// The file.
        path: PathBuf,
    },
    /// The image could not be decoded (corrupt, truncated, or an unsupported variant).
    #[error("cannot decode image {}: {source}", path.display())]
    Image {
        /// The file (`<memory>` for bytes).
        path: PathBuf,
        /// What the decoder said.
        #[source]
        source: image::ImageError,
    },
    /// The image has no pixels.
    #[error("image {} is empty ({width}x{height} pixels)", path.display())]
    EmptyImage {
        /// The file (`<memory>` for bytes).
        path: PathBuf,
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// A ROS map YAML file does not parse or lacks a required field.
    #[error("invalid ROS map YAML {}: {message}", path.display())]
    Yaml {
        /// The YAML file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A ROS map YAML names an image file that does not exist.
    #[error("ROS map YAML {} names image {}, which does not exist", yaml.display(), image.display())]
    MissingRosImage {
        /// The YAML file.
        yaml: PathBuf,
        /// The image path, resolved against the YAML file's folder.
        image: PathBuf,
    },
    /// A ROS map YAML asks for something this crate does not support (e.g. a rotated origin).
    #[error("unsupported ROS map YAML {}: {what}", path.display())]
    UnsupportedRos {
        /// The YAML file.
        path: PathBuf,
        /// What is not supported.
        what: String,
    },
    /// The resolution (world units per pixel) is not a finite positive number in a sane range.
    #[error("absurd map resolution {value}: it must be a finite number between 1e-9 and 1e6 world units per pixel")]
    BadResolution {
        /// The value given.
        value: f64,
    },
    /// The map origin is not finite, or lies beyond ±[`MAX_COORDINATE`](crate::MAX_COORDINATE).
    #[error("map origin [{x}, {y}] is not a finite point within ±1e15")]
    BadOrigin {
        /// x of the origin.
        x: f64,
        /// y of the origin.
        y: f64,
    },
    /// An inflation parameter of a cost map is out of range.
    #[error("invalid inflation parameter {name} = {value}: {expected}")]
    BadInflation {
        /// Which parameter.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The valid range, in words.
        expected: &'static str,
    },
    /// A cost-map file cannot be a cost map (not an 8-bit grey image, ...).
    #[error("invalid cost map {}: {reason}", path.display())]
    BadCostMap {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// A ROS map YAML loaded as a cost map ([`CostMap::load`](crate::CostMap::load)) has
    /// another `mode` than `raw` (no `mode` at all is map_server's default, trinary).
    #[error(
        "the cost map YAML {} has mode `{mode}`{}: a cost map YAML needs `mode: raw` (the pixel value is the cost)",
        path.display(),
        if *mode == RosMode::Trinary { " (map_server's default when there is no `mode`)" } else { "" }
    )]
    CostMapMode {
        /// The YAML file.
        path: PathBuf,
        /// Its mode.
        mode: RosMode,
    },
    /// A cost map is not the size of the map it goes with
    /// ([`CostMap::check_same_size`](crate::CostMap::check_same_size)).
    #[error(
        "the cost map {} is {width} x {height} cells, the map {map_width} x {map_height}: they must be the same size",
        path.display()
    )]
    CostMapSize {
        /// The cost map's file.
        path: PathBuf,
        /// The cost map's width in cells.
        width: usize,
        /// The cost map's height in cells.
        height: usize,
        /// The map's width in cells.
        map_width: usize,
        /// The map's height in cells.
        map_height: usize,
    },
    /// A threshold is outside its valid range.
    #[error("invalid threshold {name} = {value}: {expected}")]
    BadThreshold {
        /// Which threshold.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The valid range, in words.
        expected: &'static str,
    },
    /// A Moving AI `.map` file is malformed (bad header, wrong row length, unknown cell
    /// character, too few rows, too many cells, ...).
    #[error("invalid Moving AI map {}, line {line}: {reason}", path.display())]
    MovingAi {
        /// The file (`<memory>` for text).
        path: PathBuf,
        /// The 1-based line where the problem is.
        line: usize,
        /// What is wrong (naming the column for a bad character).
        reason: String,
    },
    /// A Moving AI `.scen` scenario file is malformed (missing `version 1` header, a line
    /// without 9 fields, a number that does not parse, a cell outside the map, ...).
    #[error("invalid Moving AI scenario file {}, line {line}: {reason}", path.display())]
    MovingAiScenario {
        /// The file (`<memory>` for text).
        path: PathBuf,
        /// The 1-based line where the problem is.
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// A polygon JSON file does not parse.
    #[error("invalid polygon JSON {}: {source}", path.display())]
    Json {
        /// The file (`<memory>` for text).
        path: PathBuf,
        /// What the parser said.
        #[source]
        source: serde_json::Error,
    },
    /// A polygon is unusable (too few vertices, non-finite coordinates, zero area, ...).
    #[error("obstacle polygon {index} is invalid: {reason}")]
    BadPolygon {
        /// Index of the obstacle in the input list.
        index: usize,
        /// What is wrong.
        reason: String,
    },
    /// The map size is zero, negative, not finite, or too large.
    #[error("invalid map size {width} x {height}: {reason}")]
    BadSize {
        /// Width as given.
        width: f64,
        /// Height as given.
        height: f64,
        /// What is wrong.
        reason: &'static str,
    },
    /// A mask's length does not match `width * height`.
    #[error("occupancy mask has {got} cells but the map is {width} x {height} = {} cells", width * height)]
    MaskSize {
        /// Width in cells.
        width: usize,
        /// Height in cells.
        height: usize,
        /// Number of cells given.
        got: usize,
    },
    /// A polygon passed validation but could not be decomposed into convex pieces that
    /// cover it exactly (an internal limitation: the map is refused rather than built with
    /// a part of the obstacle missing).
    #[error("obstacle polygon {index} could not be decomposed into convex pieces; is it self-intersecting?")]
    Decomposition {
        /// Index of the obstacle in the input list.
        index: usize,
    },
    /// An input is larger than one of the documented limits ([`MAX_CELLS`](crate::MAX_CELLS),
    /// [`MAX_POLYGONS`](crate::MAX_POLYGONS), [`MAX_POLYGON_VERTICES`](crate::MAX_POLYGON_VERTICES)).
    /// It is checked before anything of that size is allocated.
    #[error(
        "{subject} has {got} {unit}, more than the limit of {limit} (raise it with \
         imoabc_geometry::limits::set, pyimoabc.set_limits or, on the command line, {})",
        limit_variable(unit)
    )]
    TooLarge {
        /// What is too large, e.g. `image big.png (20000 x 20000)`.
        subject: String,
        /// How many there are.
        got: u64,
        /// Of what: `pixels`, `cells`, `polygons`, `vertices`.
        unit: &'static str,
        /// The limit.
        limit: u64,
    },
    /// Two obstacle polygons overlap: their boundaries cross or share a piece of an edge,
    /// or one lies inside the other. Obstacles must be disjoint (they may touch at a vertex
    /// they both have); merge overlapping obstacles into one polygon.
    #[error("obstacle polygons {first} and {second} overlap: {reason}")]
    PolygonsOverlap {
        /// Index of the first obstacle in the input list.
        first: usize,
        /// Index of the second obstacle (greater than `first`).
        second: usize,
        /// Where and how.
        reason: String,
    },
}

/// The path used in errors for maps that come from memory rather than a file.
pub(crate) fn memory_path() -> PathBuf {
    PathBuf::from("<memory>")
}

/// The command line's environment variable for the limit on `unit` (see `imoabc --help`).
fn limit_variable(unit: &str) -> &'static str {
    match unit {
        "polygons" => "IMOABC_MAX_POLYGONS",
        "vertices" => "IMOABC_MAX_POLYGON_VERTICES",
        _ => "IMOABC_MAX_CELLS",
    }
}
