//! Scatter panels of fronts (shared by the plan figures) and the stand-alone front and
//! box-plot figures.

use std::path::Path;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::{count, named_series, Drawn};
use super::map::{panel_chart, panel_size};
use super::style::{
    caption_strip, centred, fmt_num, grid_mesh, linear_range, marker, min_max, series_color,
    series_marker, text, title_strip, Marker, DESC_PX, NOTE, TICK_PX, TITLE_H,
};
use super::{to_png, to_svg, Figure, RenderError};

/// A line (possibly broken into pieces) on a scatter panel.
pub(crate) struct LineSpec {
    pub(crate) name: String,
    pub(crate) pieces: Vec<Vec<(f64, f64)>>,
    pub(crate) color: RGBColor,
    pub(crate) width: u32,
}

/// A set of markers on a scatter panel.
pub(crate) struct PointSpec {
    /// Legend entry; `None` for no entry.
    pub(crate) name: Option<String>,
    pub(crate) points: Vec<(f64, f64)>,
    pub(crate) color: RGBColor,
    pub(crate) marker: Marker,
    pub(crate) size: i32,
    /// Draw a black outline around each marker (for highlighted points).
    pub(crate) outline: bool,
}

/// A 2-D scatter panel: lines under markers, a legend, an optional note in the middle.
pub(crate) struct ScatterPanel {
    pub(crate) caption: Option<(String, RGBColor)>,
    pub(crate) x_desc: String,
    pub(crate) y_desc: String,
    pub(crate) lines: Vec<LineSpec>,
    pub(crate) points: Vec<PointSpec>,
    pub(crate) legend: SeriesLabelPosition,
    pub(crate) note: Option<String>,
}

impl ScatterPanel {
    /// Draws the panel on `area`.
    pub(crate) fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), RenderError> {
        let area = match &self.caption {
            Some((c, color)) => caption_strip(area, c, *color)?,
            None => area.clone(),
        };
        let all: Vec<(f64, f64)> = self
            .lines
            .iter()
            .flat_map(|l| l.pieces.iter().flatten())
            .chain(self.points.iter().flat_map(|p| p.points.iter()))
            .copied()
            .collect();
        let (x0, x1) = linear_range(all.iter().map(|p| p.0), (0.0, 1.0));
        let (y0, y1) = linear_range(all.iter().map(|p| p.1), (0.0, 1.0));
        let mut chart = panel_chart(&area).build_cartesian_2d(x0..x1, y0..y1)?;
        let fmt = |v: &f64| fmt_num(*v);
        grid_mesh(&mut chart.configure_mesh())
            .x_labels(6)
            .y_labels(6)
            .x_label_formatter(&fmt)
            .y_label_formatter(&fmt)
            .x_desc(self.x_desc.as_str())
            .y_desc(self.y_desc.as_str())
            .draw()?;

        let mut legend = false;
        for line in &self.lines {
            let color = line.color;
            let width = line.width;
            for (i, piece) in line.pieces.iter().enumerate() {
                let style = color.stroke_width(width);
                let anno =
                    chart.draw_series(std::iter::once(PathElement::new(piece.clone(), style)))?;
                if i == 0 {
                    legend = true;
                    anno.label(line.name.as_str()).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(width))
                    });
                }
            }
        }
        for spec in &self.points {
            let (shape, size, fill) = (spec.marker, spec.size, spec.color.filled());
            let outline = spec.outline.then(|| BLACK.stroke_width(2));
            let element = move |p: (f64, f64)| {
                let m = marker(shape, p, size, fill);
                match outline {
                    Some(o) => m.outlined(o),
                    None => m,
                }
            };
            let anno = chart.draw_series(spec.points.iter().map(|&p| element(p)))?;
            if let Some(name) = &spec.name {
                legend = true;
                anno.label(name.as_str()).legend(move |(x, y)| {
                    let m = marker(shape, (x + 10, y), size.min(6), fill);
                    match outline {
                        Some(_) => m.outlined(BLACK.stroke_width(1)),
                        None => m,
                    }
                });
            }
        }
        if legend {
            chart
                .configure_series_labels()
                .position(self.legend.clone())
                .margin(8)
                .legend_area_size(30)
                .label_font(text(TICK_PX))
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(160, 160, 160))
                .draw()?;
        }
        if let Some(note) = &self.note {
            chart.draw_series(std::iter::once(Text::new(
                note.clone(),
                ((x0 + x1) / 2.0, (y0 + y1) / 2.0),
                centred(DESC_PX).color(&NOTE),
            )))?;
        }
        Ok(())
    }
}

/// Size of a scatter plotting area on its own figure.
const CHART_PLOT: (u32, u32) = (560, 420);

/// The figure of [`fronts_svg`].
struct FrontsFigure {
    title: String,
    panel: ScatterPanel,
    /// The fronts' data, kept for the PNG's text chunks.
    drawn: Drawn,
}

impl Figure for FrontsFigure {
    fn size(&self) -> (u32, u32) {
        let (w, h) = panel_size(CHART_PLOT);
        (w, h + if self.title.is_empty() { 0 } else { TITLE_H })
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), RenderError> {
        let area = title_strip(root, &self.title)?;
        self.panel.draw(&area)
    }

    fn drawn(&self) -> Drawn {
        self.drawn.clone()
    }
}

/// The first two objectives of each point, checked.
fn two_d(points: &[Vec<f64>], what: &str) -> Result<Vec<(f64, f64)>, RenderError> {
    points
        .iter()
        .map(|p| match p.as_slice() {
            [a, b, ..] if a.is_finite() && b.is_finite() => Ok((*a, *b)),
            [_, _, ..] => Err(RenderError::InvalidInput(format!(
                "{what} has a point with a non-finite objective: {p:?}"
            ))),
            _ => Err(RenderError::InvalidInput(format!(
                "{what} has a point with fewer than two objectives: {p:?}"
            ))),
        })
        .collect()
}

/// A true front as line pieces: sorted by the first objective and broken where two
/// neighbours are much farther apart than is usual along it (disconnected fronts such as
/// UF6's). A sparse front (under 40 points, e.g. UF5's 21) is not a curve: `None`, draw it
/// as markers.
fn front_pieces(mut pts: Vec<(f64, f64)>) -> Option<Vec<Vec<(f64, f64)>>> {
    if pts.len() < 40 {
        return None;
    }
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.total_cmp(&a.1)));
    let gaps: Vec<f64> = pts
        .windows(2)
        .map(|w| ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt())
        .collect();
    let mut sorted = gaps.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[sorted.len() / 2];
    let limit = (median * 20.0).max(f64::MIN_POSITIVE);
    let mut pieces = vec![vec![pts[0]]];
    for (i, gap) in gaps.iter().enumerate() {
        if *gap > limit {
            pieces.push(Vec::new());
        }
        if let Some(last) = pieces.last_mut() {
            last.push(pts[i + 1]);
        }
    }
    Some(pieces)
}

fn fronts_figure(
    title: &str,
    true_front: Option<&[Vec<f64>]>,
    series: &[(&str, Vec<Vec<f64>>)],
) -> Result<FrontsFigure, RenderError> {
    let mut lines = Vec::new();
    let mut points = Vec::new();
    if let Some(tf) = true_front {
        let pts = two_d(tf, "the true front")?;
        match front_pieces(pts.clone()) {
            Some(pieces) => lines.push(LineSpec {
                name: "true front".into(),
                pieces,
                color: BLACK,
                width: 2,
            }),
            None => points.push(PointSpec {
                name: Some("true front".into()),
                points: pts,
                color: BLACK,
                marker: Marker::Circle,
                size: 2,
                outline: false,
            }),
        }
    }
    for (i, (name, pts)) in series.iter().enumerate() {
        points.push(PointSpec {
            name: Some((*name).to_string()),
            points: two_d(pts, &format!("series {name:?}"))?,
            color: series_color(i),
            marker: series_marker(i),
            size: 4,
            outline: false,
        });
    }
    let empty = lines.is_empty() && points.iter().all(|p| p.points.is_empty());
    let (series_data, named) = named_series(series, "points", "point");
    let against = true_front.map_or(String::new(), |tf| {
        format!(" against a true front of {}", count(tf.len(), "point"))
    });
    Ok(FrontsFigure {
        title: title.to_string(),
        drawn: Drawn {
            data: serde_json::json!({
                "figure": "fronts",
                "title": title,
                "true_front": true_front,
                "series": series_data,
            }),
            summary: format!("{named}{against}"),
        },
        panel: ScatterPanel {
            caption: None,
            x_desc: "f1".into(),
            y_desc: "f2".into(),
            lines,
            points,
            legend: SeriesLabelPosition::UpperRight,
            note: empty.then(|| "no points".to_string()),
        },
    })
}

/// 2-objective fronts of several algorithms against the true front (the paper's Figure 5).
///
/// `true_front` points (first two objectives used) are drawn as a black line, sorted by
/// f1 and broken at gaps in disconnected fronts; a front of under 40 points is drawn as
/// small black dots instead. Each series gets its own colour and marker and a legend entry.
/// Points must have at least two finite objectives.
pub fn fronts_svg(
    title: &str,
    true_front: Option<&[Vec<f64>]>,
    series: &[(&str, Vec<Vec<f64>>)],
) -> Result<String, RenderError> {
    to_svg(&fronts_figure(title, true_front, series)?)
}

/// [`fronts_svg`] as a PNG file.
pub fn fronts_png(
    title: &str,
    true_front: Option<&[Vec<f64>]>,
    series: &[(&str, Vec<Vec<f64>>)],
    path: &Path,
) -> Result<(), RenderError> {
    to_png(&fronts_figure(title, true_front, series)?, path)
}

/// Tukey box-plot statistics of one group.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxStats {
    /// First quartile (linear interpolation between order statistics, as numpy's default).
    pub q1: f64,
    /// Median.
    pub median: f64,
    /// Third quartile.
    pub q3: f64,
    /// Lower whisker end: the smallest value at or above `q1 - 1.5 IQR`.
    pub low: f64,
    /// Upper whisker end: the largest value at or below `q3 + 1.5 IQR`.
    pub high: f64,
    /// Values beyond the whiskers.
    pub outliers: Vec<f64>,
}

impl BoxStats {
    /// The statistics of `values` (non-finite values ignored); `None` when no finite
    /// value is left.
    pub fn new(values: &[f64]) -> Option<Self> {
        let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        let q = |p: f64| {
            let pos = p * (v.len() - 1) as f64;
            let i = pos.floor() as usize;
            let j = (i + 1).min(v.len() - 1);
            v[i] + (v[j] - v[i]) * (pos - i as f64)
        };
        let (q1, median, q3) = (q(0.25), q(0.5), q(0.75));
        let iqr = q3 - q1;
        let (lo_fence, hi_fence) = (q1 - 1.5 * iqr, q3 + 1.5 * iqr);
        let inside = || {
            v.iter()
                .copied()
                .filter(|&x| x >= lo_fence && x <= hi_fence)
        };
        let low = inside().fold(f64::INFINITY, f64::min).min(q1);
        let high = inside().fold(f64::NEG_INFINITY, f64::max).max(q3);
        let outliers = v
            .iter()
            .copied()
            .filter(|&x| x < lo_fence || x > hi_fence)
            .collect();
        Some(Self {
            q1,
            median,
            q3,
            low,
            high,
            outliers,
        })
    }
}

/// An axis that maps like `inner` but ticks at the given values (plotters'
/// `WithKeyPoints` loses the tick label formatter of `f64` axes).
struct Ticked<R> {
    inner: R,
    bold: Vec<f64>,
    light: Vec<f64>,
}

impl<R: Ranged<ValueType = f64>> Ranged for Ticked<R> {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.light.clone()
        } else {
            self.bold.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.inner.range()
    }

    fn axis_pixel_range(&self, limit: (i32, i32)) -> std::ops::Range<i32> {
        self.inner.axis_pixel_range(limit)
    }
}

/// Tick values for a log axis over `[lo, hi]` (both positive): the powers of ten, or
/// 1-2-5 or 1..9 multiples of them when the range spans too few decades for four ticks;
/// and the light grid values (1..9 multiples, for up to six decades).
pub(crate) fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let k0 = lo.log10().floor() as i32;
    let k1 = hi.log10().ceil() as i32;
    let within = |mults: &[f64]| -> Vec<f64> {
        (k0..=k1)
            .flat_map(|k| mults.iter().map(move |m| m * 10f64.powi(k)))
            .filter(|v| *v >= lo && *v <= hi)
            .collect()
    };
    let mut bold = within(&[1.0]);
    if bold.len() < 4 {
        bold = within(&[1.0, 2.0, 5.0]);
    }
    if bold.len() < 4 {
        bold = within(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    }
    if bold.len() > 10 {
        let step = bold.len().div_ceil(8);
        bold = bold.into_iter().step_by(step).collect();
    }
    let light = if k1 - k0 <= 6 {
        within(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0])
    } else {
        Vec::new()
    };
    (bold, light)
}

/// The figure of [`boxplot_svg`].
struct BoxFigure {
    /// The groups' data, kept for the PNG's text chunks.
    drawn: Drawn,
    title: String,
    y_label: String,
    names: Vec<String>,
    stats: Vec<Option<BoxStats>>,
    log_scale: bool,
}

/// Plotting area width per group, pixels.
const BOX_SLOT: u32 = 90;

impl Figure for BoxFigure {
    fn drawn(&self) -> Drawn {
        self.drawn.clone()
    }

    fn size(&self) -> (u32, u32) {
        let plot_w = (BOX_SLOT * self.names.len() as u32).clamp(360, 1400);
        let (w, h) = panel_size((plot_w, CHART_PLOT.1));
        (w, h + if self.title.is_empty() { 0 } else { TITLE_H })
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), RenderError> {
        let area = title_strip(root, &self.title)?;
        let area = caption_strip(&area, "", BLACK)?;
        let all = self.stats.iter().flatten().flat_map(|s| {
            [s.low, s.high]
                .into_iter()
                .chain(s.outliers.iter().copied())
        });
        let n = self.names.len().max(1);
        let xr = Ticked {
            inner: RangedCoordf64::from(-0.5..(n as f64 - 0.5)),
            bold: (0..n).map(|i| i as f64).collect(),
            light: Vec::new(),
        };
        let mut builder = panel_chart(&area);
        if self.log_scale {
            let (lo, hi) = match min_max(all) {
                Some((lo, hi)) if hi > lo => (lo / 1.25, hi * 1.25),
                Some((lo, _)) => (lo / 2.0, lo * 2.0),
                None => (0.1, 10.0),
            };
            let (bold, light) = log_ticks(lo, hi);
            let yr = Ticked {
                inner: LogCoord::from((lo..hi).log_scale()),
                bold,
                light,
            };
            let y_desc = format!("{} (log scale)", self.y_label);
            self.draw_chart(&mut builder, xr, yr, &y_desc, (lo * hi).sqrt())
        } else {
            let (lo, hi) = linear_range(all.collect::<Vec<_>>(), (0.0, 1.0));
            let yr = RangedCoordf64::from(lo..hi);
            self.draw_chart(&mut builder, xr, yr, &self.y_label, (lo + hi) / 2.0)
        }
    }
}

fn note<DB: DrawingBackend, X: Ranged<ValueType = f64>, Y: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    at: (f64, f64),
) -> Result<(), RenderError> {
    chart.draw_series(std::iter::once(Text::new(
        "no data",
        at,
        centred(DESC_PX).color(&NOTE),
    )))?;
    Ok(())
}

impl BoxFigure {
    /// The chart of the box plots: the group names under the boxes, `yr` described as
    /// `y_desc`, and "no data" at height `note_y` when no group has a value.
    fn draw_chart<DB: DrawingBackend, Y>(
        &self,
        builder: &mut ChartBuilder<'_, '_, DB>,
        xr: Ticked<RangedCoordf64>,
        yr: Y,
        y_desc: &str,
        note_y: f64,
    ) -> Result<(), RenderError>
    where
        Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
    {
        let n = self.names.len().max(1);
        let names = &self.names;
        let x_fmt = move |v: &f64| {
            let i = v.round();
            if (v - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < names.len() {
                names[i as usize].clone()
            } else {
                String::new()
            }
        };
        let y_fmt = |v: &f64| fmt_num(*v);
        let mut chart = builder.build_cartesian_2d(xr, yr)?;
        grid_mesh(chart.configure_mesh().disable_x_mesh())
            .x_labels(n)
            .y_labels(8)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .y_desc(y_desc)
            .draw()?;
        self.draw_boxes(&mut chart)?;
        if self.stats.iter().all(Option::is_none) {
            note(&mut chart, ((n as f64 - 1.0) / 2.0, note_y))?;
        }
        Ok(())
    }

    fn draw_boxes<DB: DrawingBackend, X: Ranged<ValueType = f64>, Y: Ranged<ValueType = f64>>(
        &self,
        chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    ) -> Result<(), RenderError> {
        const HALF: f64 = 0.22;
        for (i, s) in self.stats.iter().enumerate() {
            let Some(s) = s else { continue };
            let x = i as f64;
            let color = series_color(i);
            // Whiskers with caps.
            let whisker = BLACK.stroke_width(1);
            chart.draw_series([
                PathElement::new(vec![(x, s.q3), (x, s.high)], whisker),
                PathElement::new(vec![(x, s.q1), (x, s.low)], whisker),
                PathElement::new(
                    vec![(x - HALF / 2.0, s.high), (x + HALF / 2.0, s.high)],
                    whisker,
                ),
                PathElement::new(
                    vec![(x - HALF / 2.0, s.low), (x + HALF / 2.0, s.low)],
                    whisker,
                ),
            ])?;
            // Box and median.
            chart.draw_series([
                Rectangle::new(
                    [(x - HALF, s.q1), (x + HALF, s.q3)],
                    color.mix(0.35).filled(),
                ),
                Rectangle::new([(x - HALF, s.q1), (x + HALF, s.q3)], color.stroke_width(2)),
            ])?;
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(x - HALF, s.median), (x + HALF, s.median)],
                BLACK.stroke_width(3),
            )))?;
            // Outliers.
            chart.draw_series(
                s.outliers
                    .iter()
                    .map(|&y| Circle::new((x, y), 3, color.stroke_width(1))),
            )?;
        }
        Ok(())
    }
}

fn box_figure(
    title: &str,
    y_label: &str,
    groups: &[(&str, Vec<f64>)],
    log_scale: bool,
) -> Result<BoxFigure, RenderError> {
    if log_scale {
        for (name, values) in groups {
            if let Some(v) = values.iter().find(|v| v.is_finite() && **v <= 0.0) {
                return Err(RenderError::InvalidInput(format!(
                    "group {name:?} has the value {v}, which a log scale cannot show"
                )));
            }
        }
    }
    let (groups_data, summary) = named_series(groups, "values", "value");
    Ok(BoxFigure {
        drawn: Drawn {
            data: serde_json::json!({
                "figure": "boxplot",
                "title": title,
                "y_label": y_label,
                "log_scale": log_scale,
                "groups": groups_data,
            }),
            summary,
        },
        title: title.to_string(),
        y_label: y_label.to_string(),
        names: groups.iter().map(|(n, _)| (*n).to_string()).collect(),
        stats: groups.iter().map(|(_, v)| BoxStats::new(v)).collect(),
        log_scale,
    })
}

/// Box plots of one indicator per group (the paper's Figure 4: IGD per algorithm).
///
/// Each box spans the quartiles with a thick line at the median; whiskers reach the most
/// extreme values within 1.5 IQR of the box; values beyond are drawn as outlier circles
/// (see [`BoxStats`]). Non-finite values are ignored; a group with no value leaves an
/// empty slot. With `log_scale`, every value must be positive, and the y axis says
/// "(log scale)" after `y_label`.
pub fn boxplot_svg(
    title: &str,
    y_label: &str,
    groups: &[(&str, Vec<f64>)],
    log_scale: bool,
) -> Result<String, RenderError> {
    to_svg(&box_figure(title, y_label, groups, log_scale)?)
}

/// [`boxplot_svg`] as a PNG file.
pub fn boxplot_png(
    title: &str,
    y_label: &str,
    groups: &[(&str, Vec<f64>)],
    log_scale: bool,
    path: &Path,
) -> Result<(), RenderError> {
    to_png(&box_figure(title, y_label, groups, log_scale)?, path)
}
