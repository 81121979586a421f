//! Shared look: colours, text styles, number formatting, axis ranges, markers.

use plotters::chart::MeshStyle;
use plotters::coord::Shift;
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::{BackendCoord, DrawingErrorKind};

use super::{RenderError, FONT};

/// Obstacles.
pub(crate) const OBSTACLE: RGBColor = RGBColor(64, 64, 64);
/// Outside the map box (padding kept for equal aspect).
pub(crate) const OUTSIDE: RGBColor = RGBColor(225, 225, 225);
/// Routes other than the best, on maps and fronts.
pub(crate) const MUTED: RGBColor = RGBColor(120, 155, 200);
/// The best-membership route.
pub(crate) const BEST: RGBColor = RGBColor(213, 94, 0);
/// The start marker.
pub(crate) const START: RGBColor = RGBColor(0, 158, 115);
/// The goal marker.
pub(crate) const GOAL: RGBColor = RGBColor(0, 0, 0);
/// Notes such as "no feasible route found".
pub(crate) const NOTE: RGBColor = RGBColor(170, 20, 20);

/// Colours for series of several algorithms (Okabe–Ito, colour-blind safe), in order.
pub(crate) const SERIES: [RGBColor; 7] = [
    RGBColor(213, 94, 0),
    RGBColor(0, 114, 178),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(120, 120, 120),
];

/// The colour of series `i`.
pub(crate) fn series_color(i: usize) -> RGBColor {
    SERIES[i % SERIES.len()]
}

/// Marker shapes for series, so they stay apart in grey print.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Marker {
    Circle,
    Triangle,
    Square,
    Cross,
    Diamond,
}

/// The marker of series `i`.
pub(crate) fn series_marker(i: usize) -> Marker {
    [
        Marker::Circle,
        Marker::Triangle,
        Marker::Square,
        Marker::Cross,
        Marker::Diamond,
    ][i % 5]
}

/// A marker at one point: a shape `size` pixels in radius, filled (or stroked) with
/// `style`, optionally outlined with `outline`.
#[derive(Clone, Debug)]
pub(crate) struct MarkerElement<C> {
    at: C,
    shape: Marker,
    size: i32,
    style: ShapeStyle,
    outline: Option<ShapeStyle>,
}

/// A marker at `at` (any coordinate), `size` pixels in radius.
pub(crate) fn marker<C>(shape: Marker, at: C, size: i32, style: ShapeStyle) -> MarkerElement<C> {
    MarkerElement {
        at,
        shape,
        size,
        style,
        outline: None,
    }
}

impl<C> MarkerElement<C> {
    /// The same marker with an outline.
    pub(crate) fn outlined(mut self, outline: ShapeStyle) -> Self {
        self.outline = Some(outline);
        self
    }
}

impl<'a, C> PointCollection<'a, C> for &'a MarkerElement<C> {
    type Point = &'a C;
    type IntoIter = std::iter::Once<&'a C>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.at)
    }
}

/// Draws one shape at `(x, y)`.
fn draw_shape<DB: DrawingBackend>(
    backend: &mut DB,
    (x, y): BackendCoord,
    shape: Marker,
    s: i32,
    style: &ShapeStyle,
) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
    let polygon = |backend: &mut DB, pts: Vec<BackendCoord>| {
        if style.filled {
            backend.fill_polygon(pts, style)
        } else {
            let mut closed = pts.clone();
            closed.push(pts[0]);
            backend.draw_path(closed, style)
        }
    };
    match shape {
        Marker::Circle => backend.draw_circle((x, y), s.max(0) as u32, style, style.filled),
        Marker::Square => backend.draw_rect((x - s, y - s), (x + s, y + s), style, style.filled),
        Marker::Triangle => {
            let r = f64::from(s) * 1.25;
            let h = (r * 0.866).round() as i32;
            let half = (r * 0.5).round() as i32;
            let r = r.round() as i32;
            polygon(
                backend,
                vec![(x, y - r), (x + h, y + half), (x - h, y + half)],
            )
        }
        Marker::Diamond => {
            let r = s + 1;
            polygon(
                backend,
                vec![(x, y - r), (x + r, y), (x, y + r), (x - r, y)],
            )
        }
        Marker::Cross => {
            let line = ShapeStyle {
                stroke_width: style.stroke_width.max(2),
                ..*style
            };
            backend.draw_line((x - s, y - s), (x + s, y + s), &line)?;
            backend.draw_line((x - s, y + s), (x + s, y - s), &line)
        }
    }
}

impl<C, DB: DrawingBackend> Drawable<DB> for MarkerElement<C> {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut points: I,
        backend: &mut DB,
        _parent_dim: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        let Some(at) = points.next() else {
            return Ok(());
        };
        draw_shape(backend, at, self.shape, self.size, &self.style)?;
        if let Some(outline) = &self.outline {
            let outline = ShapeStyle {
                filled: false,
                ..*outline
            };
            draw_shape(backend, at, self.shape, self.size, &outline)?;
        }
        Ok(())
    }
}

/// Text of `px` pixels in the bundled font.
pub(crate) fn text(px: u32) -> TextStyle<'static> {
    (FONT, px).into_font().color(&BLACK)
}

/// Text of `px` pixels, centred on its position.
pub(crate) fn centred(px: u32) -> TextStyle<'static> {
    text(px).pos(Pos::new(HPos::Center, VPos::Center))
}

/// Tick labels.
pub(crate) const TICK_PX: u32 = 13;
/// Axis descriptions.
pub(crate) const DESC_PX: u32 = 15;
/// Panel captions.
pub(crate) const CAPTION_PX: u32 = 16;
/// Figure titles.
pub(crate) const TITLE_PX: u32 = 20;
/// Height of a figure's title strip.
pub(crate) const TITLE_H: u32 = 36;
/// Height of a panel's caption strip.
pub(crate) const CAPTION_H: u32 = 28;

/// Draws `title` centred in a strip of [`TITLE_H`] pixels at the top of `area` and returns
/// the rest of the area. An empty title takes no room.
pub(crate) fn title_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>, RenderError> {
    if title.is_empty() {
        return Ok(area.clone());
    }
    let (top, rest) = area.split_vertically(TITLE_H);
    let (w, h) = top.dim_in_pixel();
    top.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, h as i32 / 2 + 2),
        centred(TITLE_PX),
    ))?;
    Ok(rest)
}

/// Draws a caption centred in a strip of [`CAPTION_H`] pixels at the top of `area`
/// (in `color`) and returns the rest.
pub(crate) fn caption_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    color: RGBColor,
) -> Result<DrawingArea<DB, Shift>, RenderError> {
    let (top, rest) = area.split_vertically(CAPTION_H);
    let (w, h) = top.dim_in_pixel();
    top.draw(&Text::new(
        caption.to_string(),
        (w as i32 / 2, h as i32 / 2 + 2),
        centred(CAPTION_PX).color(&color),
    ))?;
    Ok(rest)
}

/// A tick label: up to 4 significant digits, no trailing zeros, scientific notation for
/// very large or very small magnitudes.
pub(crate) fn fmt_num(v: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let a = v.abs();
    if a < 1e-12 {
        return "0".into();
    }
    if !(1e-3..1e5).contains(&a) {
        let s = format!("{v:.2e}");
        // 1.50e-4 -> 1.5e-4, 1.00e6 -> 1e6
        if let Some((m, e)) = s.split_once('e') {
            let m = m.trim_end_matches('0').trim_end_matches('.');
            return format!("{m}e{e}");
        }
        return s;
    }
    let digits = (4 - (a.log10().floor() as i32 + 1)).clamp(0, 8) as usize;
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A padded linear axis range around finite values (`fallback` when there are none).
pub(crate) fn linear_range(
    values: impl IntoIterator<Item = f64>,
    fallback: (f64, f64),
) -> (f64, f64) {
    let (lo, hi) = min_max(values).unwrap_or(fallback);
    if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
        let d = if lo.abs() > 0.0 { lo.abs() * 0.1 } else { 1.0 };
        return (lo - d, hi + d);
    }
    let pad = (hi - lo) * 0.06;
    (lo - pad, hi + pad)
}

/// The smallest and largest of the finite values.
pub(crate) fn min_max(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// The style of a chart's mesh with a grid: tick labels and axis descriptions in the
/// figures' text sizes, grid lines light grey.
pub(crate) fn grid_mesh<'m, 'a, 'b, X, Y, DB>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB>
where
    X: Ranged,
    Y: Ranged,
    DB: DrawingBackend,
{
    mesh.label_style(text(TICK_PX))
        .axis_desc_style(text(DESC_PX))
        .light_line_style(RGBColor(240, 240, 240))
        .bold_line_style(RGBColor(215, 215, 215))
}
