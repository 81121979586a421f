//! Pictures of maps, routes, Pareto fronts and indicator statistics, drawn with
//! [plotters](https://docs.rs/plotters) (ARCHITECTURE.md, "Pictures").
//!
//! Every figure is available as SVG text (`*_svg`, no fonts needed) and as a PNG file
//! (`*_png`). PNG text is drawn with the DejaVu Sans font that the crate carries
//! (`assets/fonts/DejaVuSans.ttf`, through plotters' `ab_glyph` feature), so no system
//! font, fontconfig or freetype is needed. PNGs are encoded with the `png` crate and say
//! what they draw in text chunks: the SHA-256 of the data drawn ([`DATA_KEY`]), a summary
//! of it ([`SUMMARY_KEY`]) and the command that drew them ([`COMMAND_KEY`], see
//! [`set_png_command`]).
//!
//! - [`plan_svg`] / [`plan_png`]: one plan, the map with its routes beside its Pareto front.
//! - [`compare_svg`] / [`compare_png`]: several algorithms on one map, one map panel each
//!   and a shared front panel.
//! - [`fronts_svg`] / [`fronts_png`]: 2-objective fronts of several algorithms against a
//!   true front (the paper's Figure 5).
//! - [`boxplot_svg`] / [`boxplot_png`]: box plots of an indicator per algorithm (the
//!   paper's Figure 4).
//!
//! ```
//! use imoabc::geometry::ObstacleMap;
//! use imoabc::planner::Planner;
//! use imoabc::render::{plan_svg, PlanFigure};
//! let map = ObstacleMap::from_mask(20, 20, &vec![false; 400], 1.0, [0.0, 0.0]).unwrap();
//! let result = Planner::new(&map).iterations(5).colony(10).seed(1).plan().unwrap();
//! let fig = PlanFigure {
//!     map: &map,
//!     result: &result,
//!     start: [0.0, 0.0],
//!     goal: [20.0, 20.0],
//!     title: "an empty map".into(),
//!     reference_front: None,
//!     cost_map: None,
//! };
//! let svg = plan_svg(&fig).unwrap();
//! assert!(svg.starts_with("<svg"));
//! ```
//!
//! Nothing here panics: bad input (non-finite numbers, points with fewer than two
//! objectives, non-positive values on a log scale) and drawing or file errors come back
//! as [`RenderError`].

mod charts;
mod compare;
mod data;
mod map;
mod plan;
mod style;

#[cfg(test)]
mod data_tests;
#[cfg(test)]
mod tests;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;

pub use charts::{boxplot_png, boxplot_svg, fronts_png, fronts_svg, BoxStats};
pub use compare::{compare_png, compare_svg};
pub use data::{set_png_command, COMMAND_KEY, DATA_KEY, SUMMARY_KEY};
pub use plan::{plan_png, plan_svg, PlanFigure};

/// Why a picture could not be drawn or written.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The data cannot be drawn as asked (the message says what is wrong).
    #[error("cannot draw the picture: {0}")]
    InvalidInput(String),
    /// plotters failed while drawing.
    #[error("drawing failed: {0}")]
    Draw(String),
    /// The bundled font could not be loaded.
    #[error("the bundled font could not be loaded: {0}")]
    Font(String),
    /// A file could not be written.
    #[error("cannot write {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A PNG could not be encoded or written.
    #[error("cannot write the PNG {}: {source}", path.display())]
    Png {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: image::ImageError,
    },
}

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for RenderError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        RenderError::Draw(e.to_string())
    }
}

/// The bundled font (DejaVu Sans, see `assets/fonts/DejaVuSans-LICENSE.txt`).
static FONT_BYTES: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// The font family every figure uses; the bundled font is registered under this name.
pub(crate) const FONT: &str = "sans-serif";

/// Registers the bundled font with plotters once per process. Every figure calls this
/// first: plotters measures text (for label areas and anchors) even for SVG output.
pub(crate) fn ensure_font() -> Result<(), RenderError> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES)
                .map_err(|_| "DejaVuSans.ttf is not a valid font".to_string())
        })
        .clone()
        .map_err(RenderError::Font)
}

/// Writes SVG text (from one of the `*_svg` functions) to a file.
pub fn write_svg(path: impl AsRef<Path>, svg: &str) -> Result<(), RenderError> {
    let path = path.as_ref();
    std::fs::write(path, svg).map_err(|source| RenderError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Something that draws itself on a drawing area of a known pixel size, whatever the
/// backend (SVG or bitmap).
pub(crate) trait Figure {
    /// Width and height in pixels.
    fn size(&self) -> (u32, u32);
    /// Draws the whole figure on `root` (already filled white).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), RenderError>
    where
        DB::ErrorType: 'static;
    /// The data the figure draws (hashed into the PNG's [`DATA_KEY`] chunk).
    fn drawn(&self) -> data::Drawn;
}

/// Renders a figure as SVG text.
pub(crate) fn to_svg<F: Figure>(fig: &F) -> Result<String, RenderError> {
    ensure_font()?;
    let size = fig.size();
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        root.fill(&WHITE)?;
        fig.draw(&root)?;
        root.present()?;
    }
    Ok(text)
}

/// Renders a figure as a PNG file (8-bit RGB, the `image` crate's default compression and
/// filter) with the text chunks of [`data`]: the data hash, the summary and the command.
pub(crate) fn to_png<F: Figure>(fig: &F, path: &Path) -> Result<(), RenderError> {
    ensure_font()?;
    let (w, h) = fig.size();
    let mut buf = vec![255u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE)?;
        fig.draw(&root)?;
        root.present()?;
    }
    let drawn = fig.drawn();
    let png_error = |e: png::EncodingError| RenderError::Png {
        path: path.to_path_buf(),
        source: match e {
            png::EncodingError::IoError(io) => image::ImageError::IoError(io),
            other => image::ImageError::Encoding(image::error::EncodingError::new(
                image::ImageFormat::Png.into(),
                other,
            )),
        },
    };
    let file = std::fs::File::create(path).map_err(|e| png_error(e.into()))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), w, h);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Balanced);
    encoder.set_filter(png::Filter::Adaptive);
    encoder
        .add_text_chunk(DATA_KEY.into(), drawn.digest())
        .map_err(png_error)?;
    encoder
        .add_itxt_chunk(SUMMARY_KEY.into(), drawn.summary)
        .map_err(png_error)?;
    if let Some(command) = data::png_command() {
        encoder
            .add_itxt_chunk(COMMAND_KEY.into(), command.into())
            .map_err(png_error)?;
    }
    let mut writer = encoder.write_header().map_err(png_error)?;
    writer.write_image_data(&buf).map_err(png_error)?;
    writer.finish().map_err(png_error)
}
