//! The map panel: obstacles, routes, start and goal, in world units with equal aspect.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use imoabc_geometry::{CostMap, ObstacleMap, OccupancyGrid};

use super::style::{
    caption_strip, fmt_num, text, CAPTION_H, DESC_PX, GOAL, MUTED, OBSTACLE, OUTSIDE, START,
    TICK_PX,
};
use super::RenderError;
use crate::planner::Route;

/// The map axes' descriptions (world units: pixels for an image, metres for a ROS map).
pub(crate) const X_MAP_DESC: &str = "x (world units)";
/// See [`X_MAP_DESC`].
pub(crate) const Y_MAP_DESC: &str = "y (world units)";

/// Margins around a panel's chart, pixels.
pub(crate) const MARGIN_TOP: u32 = 6;
pub(crate) const MARGIN_BOTTOM: u32 = 6;
pub(crate) const MARGIN_LEFT: u32 = 8;
pub(crate) const MARGIN_RIGHT: u32 = 22;
/// Room for the x tick labels and description.
pub(crate) const X_LABEL_AREA: u32 = 46;
/// Room for the y tick labels and description.
pub(crate) const Y_LABEL_AREA: u32 = 66;

/// A chart builder on a panel's `area` with the panels' margins and label areas.
pub(crate) fn panel_chart<'a, 'b, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
) -> ChartBuilder<'a, 'b, DB> {
    let mut builder = ChartBuilder::on(area);
    builder
        .margin_top(MARGIN_TOP)
        .margin_bottom(MARGIN_BOTTOM)
        .margin_left(MARGIN_LEFT)
        .margin_right(MARGIN_RIGHT)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA);
    builder
}

/// Height of the legend strip under a map panel.
pub(crate) const LEGEND_H: u32 = 26;

/// Width and height in pixels of a map panel (with its legend strip) whose plotting area
/// is `plot`.
pub(crate) fn map_panel_size(plot: (u32, u32)) -> (u32, u32) {
    let (w, h) = panel_size(plot);
    (w, h + LEGEND_H)
}

/// Width and height in pixels of a panel whose plotting area is `plot`.
pub(crate) fn panel_size(plot: (u32, u32)) -> (u32, u32) {
    (
        plot.0 + Y_LABEL_AREA + MARGIN_LEFT + MARGIN_RIGHT,
        plot.1 + X_LABEL_AREA + MARGIN_TOP + MARGIN_BOTTOM + CAPTION_H,
    )
}

/// The plotting area for a map: the longer side `long` pixels, the other in proportion,
/// but never under a third of `long` (very elongated maps get padding instead).
pub(crate) fn map_plot_size(map: &ObstacleMap, long: u32) -> (u32, u32) {
    let (w, h) = (map.width(), map.height());
    let aspect = if w > 0.0 && h > 0.0 && (w / h).is_finite() {
        w / h
    } else {
        1.0
    };
    let long_f = long as f64;
    let min_short = long_f / 3.0;
    if aspect >= 1.0 {
        (long, (long_f / aspect).max(min_short).round() as u32)
    } else {
        ((long_f * aspect).max(min_short).round() as u32, long)
    }
}

/// One route to draw, with its style.
pub(crate) struct RouteLine<'a> {
    pub(crate) route: &'a Route,
    pub(crate) color: RGBColor,
    pub(crate) width: u32,
    /// Mark the intermediate waypoints with dots.
    pub(crate) waypoints: bool,
}

/// A map with routes on it.
pub(crate) struct MapPanel<'a> {
    pub(crate) map: &'a ObstacleMap,
    /// Drawn in order: put the highlighted route last.
    pub(crate) routes: Vec<RouteLine<'a>>,
    pub(crate) start: [f64; 2],
    pub(crate) goal: [f64; 2],
    pub(crate) caption: String,
    pub(crate) caption_color: RGBColor,
    /// The legend row under the map (route styles, start, goal).
    pub(crate) legend: Vec<(LegendKey, String)>,
    /// A cost map drawn as a heat layer under the obstacles and routes.
    pub(crate) costs: Option<&'a CostMap>,
}

/// Bands of the cost heat layer: costs 1–252 fall into this many shades.
const COST_BANDS: u8 = 8;

/// The heat layer of `costs`: one rectangle per run of neighbouring cells of a row in the
/// same band of graded cost (1–252; free and untraversable cells are left out), with the
/// band's shade (light yellow to orange).
pub(crate) fn cost_rects(costs: &CostMap) -> Vec<([(f64, f64); 2], RGBColor)> {
    let (w, h, res, o) = (
        costs.width(),
        costs.height(),
        costs.resolution(),
        costs.origin(),
    );
    let band = |c: u8| {
        (c > 0 && c <= imoabc_geometry::MAX_GRADED)
            .then(|| ((u32::from(c) - 1) * u32::from(COST_BANDS) / 252) as u8)
    };
    let shade = |b: u8| {
        let t = (f64::from(b) + 0.5) / f64::from(COST_BANDS);
        let mix = |a: f64, z: f64| (a + t * (z - a)).round() as u8;
        RGBColor(mix(255.0, 230.0), mix(245.0, 120.0), mix(200.0, 20.0))
    };
    let mut out = Vec::new();
    for row in 0..h {
        let cells = &costs.cells()[row * w..(row + 1) * w];
        let y0 = o[1] + (h - 1 - row) as f64 * res;
        let mut col = 0;
        while col < w {
            let Some(b) = band(cells[col]) else {
                col += 1;
                continue;
            };
            let start = col;
            while col < w && band(cells[col]) == Some(b) {
                col += 1;
            }
            let (x0, x1) = (o[0] + start as f64 * res, o[0] + col as f64 * res);
            out.push(([(x0, y0), (x1, y0 + res)], shade(b)));
        }
    }
    out
}

/// The path a route's line follows as chart points: its filleted path (arcs sampled) when
/// it has one, else its waypoints; `None` if any point is not finite or there are fewer
/// than two.
fn route_points(route: &Route) -> Option<Vec<(f64, f64)>> {
    let line = route
        .fillet
        .as_ref()
        .map_or(&route.waypoints, |f| &f.polyline);
    if line.len() < 2 || line.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }
    Some(line.iter().map(|p| (p[0], p[1])).collect())
}

/// World ranges showing the map box, padded on one axis so that the world aspect equals
/// the pixel aspect of the plotting area.
fn equal_aspect_ranges(map: &ObstacleMap, plot: (u32, u32)) -> ((f64, f64), (f64, f64)) {
    let b = map.bounds();
    let (mut x0, mut x1, mut y0, mut y1) = (b.min.x, b.max.x, b.min.y, b.max.y);
    if !(x1 > x0 && y1 > y0 && x0.is_finite() && x1.is_finite() && y0.is_finite()) {
        return ((0.0, 1.0), (0.0, 1.0));
    }
    let want = plot.0 as f64 / plot.1.max(1) as f64;
    let have = (x1 - x0) / (y1 - y0);
    if have < want {
        let pad = ((y1 - y0) * want - (x1 - x0)) / 2.0;
        x0 -= pad;
        x1 += pad;
    } else if have > want {
        let pad = ((x1 - x0) / want - (y1 - y0)) / 2.0;
        y0 -= pad;
        y1 += pad;
    }
    ((x0, x1), (y0, y1))
}

/// Obstacle cells merged into rectangles: horizontal runs of a row, extended downwards
/// while the rows below have the same run. World `(min, max)` corners.
pub(crate) fn obstacle_rects(grid: &OccupancyGrid) -> Vec<((f64, f64), (f64, f64))> {
    let (w, h) = (grid.width(), grid.height());
    let mut out = Vec::new();
    // Open rectangles: (col0, col1, top image row).
    let mut open: Vec<(usize, usize, usize)> = Vec::new();
    let close = |c0: usize, c1: usize, top: usize, end: usize, out: &mut Vec<_>| {
        // Image rows top..end (exclusive) are bottom-up cells h-end .. h-top.
        let y_lo = grid.world_y((h - end) as i64);
        let y_hi = grid.world_y((h - top) as i64);
        out.push((
            (grid.world_x(c0 as i64), y_lo),
            (grid.world_x(c1 as i64), y_hi),
        ));
    };
    for row in 0..=h {
        let mut runs = Vec::new();
        if row < h {
            let mut col = 0;
            while col < w {
                if grid.is_obstacle(col, row) {
                    let c0 = col;
                    while col < w && grid.is_obstacle(col, row) {
                        col += 1;
                    }
                    runs.push((c0, col));
                } else {
                    col += 1;
                }
            }
        }
        let mut next = Vec::with_capacity(runs.len());
        for &(c0, c1, top) in &open {
            if runs.contains(&(c0, c1)) {
                next.push((c0, c1, top));
            } else {
                close(c0, c1, top, row, &mut out);
            }
        }
        for &(c0, c1) in &runs {
            if !open.iter().any(|&(a, b, _)| (a, b) == (c0, c1)) {
                next.push((c0, c1, row));
            }
        }
        open = next;
    }
    out
}

impl MapPanel<'_> {
    /// Draws the panel on `area` (of [`map_panel_size`] for `plot`).
    pub(crate) fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        plot: (u32, u32),
    ) -> Result<(), RenderError> {
        let area = caption_strip(area, &self.caption, self.caption_color)?;
        let (_, h) = area.dim_in_pixel();
        let (area, legend) = area.split_vertically(h.saturating_sub(LEGEND_H));
        draw_legend(&legend, &self.legend)?;
        let ((x0, x1), (y0, y1)) = equal_aspect_ranges(self.map, plot);
        let mut chart = panel_chart(&area).build_cartesian_2d(x0..x1, y0..y1)?;

        // The map box on a grey surround (the surround shows only for padded maps).
        let b = self.map.bounds();
        chart.draw_series(std::iter::once(Rectangle::new(
            [(x0, y0), (x1, y1)],
            OUTSIDE.filled(),
        )))?;
        chart.draw_series(std::iter::once(Rectangle::new(
            [(b.min.x, b.min.y), (b.max.x, b.max.y)],
            WHITE.filled(),
        )))?;

        // The cost heat layer, then the obstacles.
        if let Some(costs) = self.costs {
            chart.draw_series(
                cost_rects(costs)
                    .into_iter()
                    .map(|(corners, color)| Rectangle::new(corners, color.filled())),
            )?;
        }
        if let Some(grid) = self.map.occupancy() {
            chart.draw_series(
                obstacle_rects(grid)
                    .into_iter()
                    .map(|(lo, hi)| Rectangle::new([lo, hi], OBSTACLE.filled())),
            )?;
        } else {
            let mut polys: Vec<_> = self.map.polygons().iter().collect();
            polys.sort_by(|a, b| {
                let area =
                    |p: &imoabc_geometry::Polygon| imoabc_geometry::ring_area(&p.exterior).abs();
                area(b).total_cmp(&area(a))
            });
            for p in polys {
                let ring = |r: &[imoabc_geometry::Point]| -> Vec<(f64, f64)> {
                    r.iter().map(|q| (q.x, q.y)).collect()
                };
                chart.draw_series(std::iter::once(Polygon::new(
                    ring(&p.exterior),
                    OBSTACLE.filled(),
                )))?;
                chart.draw_series(
                    p.holes
                        .iter()
                        .map(|h| Polygon::new(ring(h), WHITE.filled())),
                )?;
            }
        }

        // Routes.
        for line in &self.routes {
            let Some(points) = route_points(line.route) else {
                continue;
            };
            let style = if line.width <= 1 {
                line.color.mix(0.8).stroke_width(1)
            } else {
                line.color.stroke_width(line.width)
            };
            let corners = &line.route.waypoints;
            if line.waypoints && corners.len() > 2 {
                // Dots on the waypoints (the corners a filleted path rounds).
                let inner: Vec<(f64, f64)> = corners[1..corners.len() - 1]
                    .iter()
                    .map(|p| (p[0], p[1]))
                    .collect();
                chart.draw_series(std::iter::once(PathElement::new(points, style)))?;
                chart.draw_series(
                    inner
                        .into_iter()
                        .map(|p| Circle::new(p, line.width.max(2) + 1, line.color.filled())),
                )?;
            } else {
                chart.draw_series(std::iter::once(PathElement::new(points, style)))?;
            }
        }

        let fmt = |v: &f64| fmt_num(*v);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(6)
            .y_labels(6)
            .x_label_formatter(&fmt)
            .y_label_formatter(&fmt)
            .label_style(text(TICK_PX))
            .axis_desc_style(text(DESC_PX))
            .x_desc(X_MAP_DESC)
            .y_desc(Y_MAP_DESC)
            .draw()?;
        // The map border over the routes.
        chart.draw_series(std::iter::once(Rectangle::new(
            [(b.min.x, b.min.y), (b.max.x, b.max.y)],
            BLACK.stroke_width(1),
        )))?;

        // Start and goal last, over everything, each labelled on a white box on the side
        // facing the map's centre (so the label stays inside the frame).
        let mid = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let finite = |p: [f64; 2]| p[0].is_finite() && p[1].is_finite();
        for (p, name) in [(self.start, "start"), (self.goal, "goal")] {
            if !finite(p) {
                continue;
            }
            let marker = EmptyElement::at((p[0], p[1]));
            if name == "start" {
                chart.draw_series(std::iter::once(
                    marker
                        + Circle::new((0, 0), 7, START.filled())
                        + Circle::new((0, 0), 7, BLACK.stroke_width(2)),
                ))?;
            } else {
                chart.draw_series(std::iter::once(
                    marker
                        + Rectangle::new([(-6, -6), (6, 6)], GOAL.filled())
                        + Rectangle::new([(-7, -7), (7, 7)], WHITE.stroke_width(1)),
                ))?;
            }
            let right = p[0] <= mid.0;
            let above = p[1] <= mid.1;
            let style = text(DESC_PX).pos(Pos::new(
                if right { HPos::Left } else { HPos::Right },
                if above { VPos::Bottom } else { VPos::Top },
            ));
            let (tw, th) = area.estimate_text_size(name, &style)?;
            let (tw, th) = (tw as i32, th as i32);
            let dx = if right { 11 } else { -11 };
            let dy = if above { -9 } else { 9 };
            let (bx0, bx1) = if right { (dx, dx + tw) } else { (dx - tw, dx) };
            let (by0, by1) = if above { (dy - th, dy) } else { (dy, dy + th) };
            chart.draw_series(std::iter::once(
                EmptyElement::at((p[0], p[1]))
                    + Rectangle::new(
                        [(bx0 - 3, by0 - 2), (bx1 + 3, by1 + 2)],
                        WHITE.mix(0.9).filled(),
                    )
                    + Rectangle::new(
                        [(bx0 - 3, by0 - 2), (bx1 + 3, by1 + 2)],
                        RGBColor(150, 150, 150).stroke_width(1),
                    )
                    + Text::new(name, (dx, dy), style),
            ))?;
        }
        Ok(())
    }
}

/// One entry of a map panel's legend.
pub(crate) enum LegendKey {
    /// A route line of this colour and width.
    Line(RGBColor, u32),
    /// The start marker.
    Start,
    /// The goal marker.
    Goal,
}

/// Draws a legend row centred in `area`: a sample of each key, then its label.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(LegendKey, String)],
) -> Result<(), RenderError> {
    const SAMPLE: i32 = 22;
    const GAP: i32 = 5;
    const SPACE: i32 = 16;
    let style = text(TICK_PX).pos(Pos::new(HPos::Left, VPos::Center));
    let mut widths = Vec::with_capacity(entries.len());
    for (_, label) in entries {
        widths.push(area.estimate_text_size(label, &style)?.0 as i32);
    }
    let total: i32 =
        widths.iter().map(|w| SAMPLE + GAP + w).sum::<i32>() + SPACE * (entries.len() as i32 - 1);
    let (w, h) = area.dim_in_pixel();
    let mut x = (w as i32 - total).max(0) / 2;
    let y = h as i32 / 2;
    for ((key, label), tw) in entries.iter().zip(widths) {
        let c = (x + SAMPLE / 2, y);
        match key {
            LegendKey::Line(color, width) => {
                // A bar, not a path: the routes are the only polylines of a picture.
                let half = (*width as i32).max(1);
                area.draw(&Rectangle::new(
                    [(x, y - half / 2), (x + SAMPLE, y - half / 2 + half)],
                    color.filled(),
                ))?;
            }
            LegendKey::Start => {
                area.draw(&Circle::new(c, 6, START.filled()))?;
                area.draw(&Circle::new(c, 6, BLACK.stroke_width(2)))?;
            }
            LegendKey::Goal => {
                area.draw(&Rectangle::new(
                    [(c.0 - 5, c.1 - 5), (c.0 + 5, c.1 + 5)],
                    GOAL.filled(),
                ))?;
            }
        }
        area.draw(&Text::new(
            label.clone(),
            (x + SAMPLE + GAP, y),
            style.clone(),
        ))?;
        x += SAMPLE + GAP + tw + SPACE;
    }
    Ok(())
}

/// Default style for routes other than the highlighted one.
pub(crate) fn muted_line(route: &Route) -> RouteLine<'_> {
    RouteLine {
        route,
        color: MUTED,
        width: 1,
        waypoints: false,
    }
}
