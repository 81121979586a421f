//! Plan figures: a map with its routes beside the routes' Pareto front, for one plan (the
//! comparison of several algorithms' plans is `compare.rs`).

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use imoabc_geometry::ObstacleMap;

use super::charts::{LineSpec, PointSpec, ScatterPanel};
use super::data::{count, map_data, routes_data, Drawn};
use super::map::{
    map_panel_size, map_plot_size, muted_line, panel_size, LegendKey, MapPanel, RouteLine,
};
use super::style::{fmt_num, title_strip, Marker, BEST, MUTED, NOTE, TITLE_H};
use super::{to_png, to_svg, Figure, RenderError};
use crate::objectives::Labels;
use crate::planner::{PlanResult, Route};
use crate::reference::Yardstick;

/// What [`plan_svg`] and [`plan_png`] draw: one plan on its map.
#[derive(Clone, Debug)]
pub struct PlanFigure<'a> {
    /// The map the plan was made on.
    pub map: &'a ObstacleMap,
    /// The plan; `routes[0]` (the best fuzzy membership) is highlighted.
    pub result: &'a PlanResult,
    /// The start point, world coordinates.
    pub start: [f64; 2],
    /// The goal point, world coordinates.
    pub goal: [f64; 2],
    /// The figure's title (empty for none).
    pub title: String,
    /// (length, clearance) points of an exact reference Pareto front, drawn as a line on
    /// the front panel when present (non-finite points are skipped).
    pub reference_front: Option<&'a [[f64; 2]]>,
    /// A cost map drawn as a heat layer under the routes (a plan with a cost objective).
    pub cost_map: Option<&'a imoabc_geometry::CostMap>,
}

/// Long side of a map's plotting area in a plan figure, pixels.
const PLAN_MAP_LONG: u32 = 500;
/// Long side of each map's plotting area in a comparison, pixels.
pub(super) const COMPARE_MAP_LONG: u32 = 400;

/// The front panel's plotting area beside a map panel whose plotting area is `map_plot`.
pub(super) fn front_plot(map_plot: (u32, u32)) -> (u32, u32) {
    let h = map_plot.1.max(300);
    (((h as f64) * 1.15).round().clamp(400.0, 560.0) as u32, h)
}

/// The panels are as tall as the taller of the two.
pub(super) fn row_height(map_plot: (u32, u32)) -> u32 {
    map_panel_size(map_plot)
        .1
        .max(panel_size(front_plot(map_plot)).1)
}

/// The part of a row-high `area` that a map panel takes: its own height, centred.
pub(super) fn centred_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    map_plot: (u32, u32),
) -> DrawingArea<DB, Shift> {
    let map_h = map_panel_size(map_plot).1;
    let (_, h) = area.dim_in_pixel();
    let top = h.saturating_sub(map_h) / 2;
    let (_, rest) = area.split_vertically(top);
    rest.split_vertically(map_h).0
}

/// A route's (length, safety) as a chart point, when both are finite.
pub(super) fn objective_point(r: &Route) -> Option<(f64, f64)> {
    (r.length.is_finite() && r.safety.is_finite()).then_some((r.length, r.safety))
}

/// "length 12.3, safety 4.56": the route's values of the objectives `names` (its length
/// and safety when it has no value by that name).
pub(super) fn route_summary(r: &Route, names: &[String]) -> String {
    names
        .iter()
        .map(|n| {
            let v = objective_value(r, n);
            let shown = if v.is_finite() {
                fmt_num(v)
            } else {
                "unbounded".into()
            };
            format!("{n} {shown}")
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// "2 routes with unbounded safety not shown" when some are.
fn unbounded_note(routes: &[&Route]) -> Option<String> {
    let n = routes
        .iter()
        .filter(|r| objective_point(r).is_none())
        .count();
    (n > 0).then(|| {
        format!(
            "{n} route{} with unbounded safety not shown",
            if n == 1 { "" } else { "s" }
        )
    })
}

/// A front panel's caption: `label`, with the note of [`unbounded_note`] (in the note
/// colour) when some of `routes` cannot be shown.
pub(super) fn front_caption(label: &str, routes: &[&Route]) -> (String, RGBColor) {
    match unbounded_note(routes) {
        Some(n) => (format!("{label} ({n})"), NOTE),
        None => (label.to_string(), BLACK),
    }
}

/// Colours of the least and the most turning route when routes are coloured by
/// smoothness (Okabe–Ito blue and reddish purple; the best route stays orange).
pub(crate) const SMOOTHEST_COLOR: RGBColor = RGBColor(0, 114, 178);
pub(crate) const MOST_TURNING_COLOR: RGBColor = RGBColor(204, 121, 167);

/// The colour of smoothness `s` on the ramp from `lo` (blue) to `hi` (purple).
fn smoothness_color(s: f64, lo: f64, hi: f64) -> RGBColor {
    let t = if hi > lo {
        ((s - lo) / (hi - lo)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mix = |a: u8, b: u8| (a as f64 + t * (b as f64 - a as f64)).round() as u8;
    RGBColor(
        mix(SMOOTHEST_COLOR.0, MOST_TURNING_COLOR.0),
        mix(SMOOTHEST_COLOR.1, MOST_TURNING_COLOR.1),
        mix(SMOOTHEST_COLOR.2, MOST_TURNING_COLOR.2),
    )
}

/// A legend's end of a colour ramp: "smoothest (1.2 rad)", "least cost (30)".
fn ramp_end(label: &str, value: f64, unit: &str) -> String {
    if unit.is_empty() {
        format!("{label} ({})", fmt_num(value))
    } else {
        format!("{label} ({} {unit})", fmt_num(value))
    }
}

/// The objective called `name` of a route, in its own direction (NaN when the route does
/// not carry it).
fn objective_value(r: &Route, name: &str) -> f64 {
    r.objectives.get(name).copied().unwrap_or(f64::NAN)
}

/// The smallest and largest value of the objective called `name` over `routes`.
fn value_range(routes: &[Route], name: &str) -> (f64, f64) {
    routes
        .iter()
        .map(|r| objective_value(r, name))
        .filter(|s| s.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s), hi.max(s))
        })
}

/// The legend row of a map panel: the best route in `best`, the others, start and goal.
pub(super) fn map_legend(best: RGBColor, routes: usize) -> Vec<(LegendKey, String)> {
    let mut legend = Vec::new();
    if routes > 0 {
        legend.push((LegendKey::Line(best, 3), "best compromise".to_string()));
    }
    if routes > 1 {
        legend.push((
            LegendKey::Line(MUTED, 1),
            format!("other Pareto routes ({})", routes - 1),
        ));
    }
    legend.push((LegendKey::Start, "start".to_string()));
    legend.push((LegendKey::Goal, "goal".to_string()));
    legend
}

struct PlanDrawing<'a> {
    fig: &'a PlanFigure<'a>,
    map_plot: (u32, u32),
}

impl PlanDrawing<'_> {
    /// The front's series: the reference front as a line (when `reference` names it), the
    /// other routes' points and the best route's, each at `point(route)`.
    fn front_series(
        &self,
        point: impl Fn(&Route) -> Option<(f64, f64)>,
        reference: Option<&str>,
        best_label: &str,
    ) -> (Vec<LineSpec>, Vec<PointSpec>) {
        let routes = &self.fig.result.routes;
        let mut lines = Vec::new();
        if let (Some(front), Some(name)) = (self.fig.reference_front, reference) {
            let mut pts: Vec<(f64, f64)> = front
                .iter()
                .filter(|p| p[0].is_finite() && p[1].is_finite())
                .map(|p| (p[0], p[1]))
                .collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
            if !pts.is_empty() {
                lines.push(LineSpec {
                    name: name.into(),
                    pieces: vec![pts],
                    color: BLACK,
                    width: 2,
                });
            }
        }
        let mut points = Vec::new();
        if routes.len() > 1 {
            points.push(PointSpec {
                name: Some(format!("other Pareto routes ({})", routes.len() - 1)),
                points: routes[1..].iter().filter_map(&point).collect(),
                color: MUTED,
                marker: Marker::Circle,
                size: 4,
                outline: false,
            });
        }
        if let Some(best) = routes.first() {
            points.push(PointSpec {
                name: Some(format!("{best_label} {}", fmt_num(best.membership))),
                points: point(best).into_iter().collect(),
                color: BEST,
                marker: Marker::Circle,
                size: 7,
                outline: true,
            });
        }
        (lines, points)
    }

    /// The name of objective `k` of the plan ("" past the last).
    fn name(&self, k: usize) -> &str {
        self.fig.result.objectives.get(k).map_or("", String::as_str)
    }

    /// How the pictures name objective `k` (by its name alone when the result does not
    /// carry its labels).
    fn labels(&self, k: usize) -> Labels {
        self.fig
            .result
            .labels
            .get(k)
            .cloned()
            .unwrap_or_else(|| Labels::named(self.name(k)))
    }

    fn front_panel(&self) -> ScatterPanel {
        // The first two objectives against their exact front when they have one (a third,
        // smoothness, is projected away).
        let objectives = &self.fig.result.objectives;
        let pair = &objectives[..objectives.len().min(2)];
        if Yardstick::of(pair) != Some(Yardstick::LengthSafety) {
            return self.projection_panel(0, 1);
        }
        let routes = &self.fig.result.routes;
        let (lines, points) = self.front_series(
            objective_point,
            Some("reference front"),
            "best compromise: fuzzy membership (eq. 12)",
        );
        let all: Vec<&Route> = routes.iter().collect();
        ScatterPanel {
            caption: Some(front_caption("Pareto front", &all)),
            x_desc: self.labels(0).axis,
            y_desc: self.labels(1).axis,
            lines,
            points,
            legend: SeriesLabelPosition::LowerRight,
            note: routes
                .is_empty()
                .then(|| "no feasible route found".to_string()),
        }
    }

    /// Whether the plan has a third objective.
    fn three(&self) -> bool {
        self.fig.result.objectives.len() == 3
    }

    /// The (length, safety, smoothness) front as three 2-D projections: objective `x`
    /// against objective `y`, the best compromise marked.
    fn projection_panel(&self, x: usize, y: usize) -> ScatterPanel {
        let routes = &self.fig.result.routes;
        let point = |r: &Route| {
            let (a, b) = (
                objective_value(r, self.name(x)),
                objective_value(r, self.name(y)),
            );
            (a.is_finite() && b.is_finite()).then_some((a, b))
        };
        let (lines, points) = self.front_series(
            point,
            ((x, y) == (0, 1)).then_some("exact 2-D front"),
            "best compromise: membership (eq. 12)",
        );
        ScatterPanel {
            caption: Some((
                format!("Pareto front: {} against {}", self.name(y), self.name(x)),
                BLACK,
            )),
            x_desc: self.labels(x).axis,
            y_desc: self.labels(y).axis,
            lines,
            points,
            legend: if y == 1 {
                SeriesLabelPosition::LowerRight
            } else {
                SeriesLabelPosition::UpperRight
            },
            note: routes
                .is_empty()
                .then(|| "no feasible route found".to_string()),
        }
    }

    fn map_panel(&self) -> MapPanel<'_> {
        let routes = &self.fig.result.routes;
        let (lo, hi) = value_range(routes, self.name(2));
        let three = self.three();
        let mut lines: Vec<RouteLine> = routes
            .iter()
            .skip(1)
            .map(|r| {
                let mut line = muted_line(r);
                if three {
                    line.color = smoothness_color(objective_value(r, self.name(2)), lo, hi);
                }
                line
            })
            .collect();
        let (caption, caption_color) = match routes.first() {
            Some(best) => {
                lines.push(RouteLine {
                    route: best,
                    color: BEST,
                    width: 3,
                    waypoints: true,
                });
                (
                    format!(
                        "{} route{}; best: {}",
                        routes.len(),
                        if routes.len() == 1 { "" } else { "s" },
                        route_summary(best, &self.fig.result.objectives)
                    ),
                    BLACK,
                )
            }
            None => ("no feasible route found".to_string(), NOTE),
        };
        let mut legend = map_legend(BEST, routes.len());
        if three && routes.len() > 1 {
            // The other routes are coloured by the third objective: name the ramp's ends.
            let third = self.labels(2);
            legend.retain(|(k, _)| !matches!(k, LegendKey::Line(c, 1) if *c == MUTED));
            legend.insert(
                1,
                (
                    LegendKey::Line(SMOOTHEST_COLOR, 2),
                    ramp_end(&third.least, lo, &third.unit),
                ),
            );
            legend.insert(
                2,
                (
                    LegendKey::Line(MOST_TURNING_COLOR, 2),
                    ramp_end(&third.most, hi, &third.unit),
                ),
            );
        }
        MapPanel {
            map: self.fig.map,
            routes: lines,
            start: self.fig.start,
            goal: self.fig.goal,
            caption,
            caption_color,
            legend,
            costs: self.fig.cost_map,
        }
    }
}

impl Figure for PlanDrawing<'_> {
    /// Two objectives: the map beside the front. Three: the map beside the (length,
    /// safety) projection, the (length, smoothness) and (smoothness, safety) projections
    /// in a second row.
    fn size(&self) -> (u32, u32) {
        let front = panel_size(front_plot(self.map_plot));
        let mut w = map_panel_size(self.map_plot).0 + front.0;
        let mut h = row_height(self.map_plot)
            + if self.fig.title.is_empty() {
                0
            } else {
                TITLE_H
            };
        if self.three() {
            w = w.max(2 * front.0);
            h += front.1;
        }
        (w, h)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), RenderError> {
        let area = title_strip(root, &self.fig.title)?;
        let (top, bottom) = if self.three() {
            let split = area.split_vertically(row_height(self.map_plot));
            (split.0, Some(split.1))
        } else {
            (area, None)
        };
        let (left, right) = top.split_horizontally(panel_size(self.map_plot).0);
        let left = centred_panel(&left, self.map_plot);
        self.map_panel().draw(&left, self.map_plot)?;
        let Some(bottom) = bottom else {
            return self.front_panel().draw(&right);
        };
        self.projection_panel(0, 1).draw(&right)?;
        let front_w = panel_size(front_plot(self.map_plot)).0;
        let (a, b) = bottom.split_horizontally(front_w);
        self.projection_panel(0, 2).draw(&a)?;
        self.projection_panel(2, 1)
            .draw(&b.split_horizontally(front_w).0)
    }

    fn drawn(&self) -> Drawn {
        let fig = self.fig;
        let reference = fig.reference_front.map_or(String::new(), |f| {
            format!(" against a reference front of {}", count(f.len(), "point"))
        });
        Drawn {
            data: serde_json::json!({
                "figure": "plan",
                "title": fig.title,
                "start": fig.start,
                "goal": fig.goal,
                "map": map_data(fig.map),
                "cost_map": fig.cost_map.map(super::data::cost_map_data),
                "plan": routes_data(fig.result),
                "reference_front": fig.reference_front,
            }),
            summary: format!(
                "{} on a {}{reference}",
                count(fig.result.routes.len(), "route"),
                map_summary(fig.map)
            ),
        }
    }
}

/// "60 × 60 map" (world units).
pub(super) fn map_summary(map: &ObstacleMap) -> String {
    format!("{} × {} map", fmt_num(map.width()), fmt_num(map.height()))
}

fn plan_drawing<'a>(fig: &'a PlanFigure<'a>) -> PlanDrawing<'a> {
    PlanDrawing {
        fig,
        map_plot: map_plot_size(fig.map, PLAN_MAP_LONG),
    }
}

/// One plan as SVG: the map (obstacles dark grey, every route thin, the best-membership
/// route thick with its waypoints, start and goal marked; world units, equal aspect)
/// beside the Pareto front (length against safety, the best route highlighted, the
/// reference front as a line when given). A result without routes draws the map and the
/// note "no feasible route found".
pub fn plan_svg(fig: &PlanFigure) -> Result<String, RenderError> {
    to_svg(&plan_drawing(fig))
}

/// [`plan_svg`] as a PNG file at `path`.
pub fn plan_png(fig: &PlanFigure, path: &Path) -> Result<(), RenderError> {
    to_png(&plan_drawing(fig), path)
}

/// The pixel size of [`plan_svg`]'s and [`plan_png`]'s picture.
#[cfg(test)]
pub(crate) fn plan_size(fig: &PlanFigure) -> (u32, u32) {
    plan_drawing(fig).size()
}
