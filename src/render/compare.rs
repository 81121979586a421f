//! Comparison figures: several algorithms' plans on one map, a map panel each and one
//! shared front panel.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use imoabc_geometry::ObstacleMap;

use super::charts::{PointSpec, ScatterPanel};
use super::data::{count, map_data, routes_data, Drawn};
use super::map::{map_panel_size, map_plot_size, muted_line, panel_size, MapPanel, RouteLine};
use super::plan::{
    centred_panel, front_caption, front_plot, map_legend, map_summary, objective_point,
    route_summary, row_height, COMPARE_MAP_LONG,
};
use super::style::{series_color, series_marker, title_strip, Marker, NOTE, TITLE_H};
use super::{to_png, to_svg, Figure, RenderError};
use crate::objectives::{Length, RouteObjective, Safety};
use crate::planner::{PlanResult, Route};

struct CompareDrawing<'a> {
    map: &'a ObstacleMap,
    panels: &'a [(&'a str, &'a PlanResult)],
    start: [f64; 2],
    goal: [f64; 2],
    title: &'a str,
    map_plot: (u32, u32),
}

impl CompareDrawing<'_> {
    fn front_panel(&self) -> ScatterPanel {
        let mut points = Vec::new();
        let mut all: Vec<&Route> = Vec::new();
        for (i, (name, result)) in self.panels.iter().enumerate() {
            let (color, marker) = (series_color(i), series_marker(i));
            all.extend(result.routes.iter());
            points.push(PointSpec {
                name: Some((*name).to_string()),
                points: result.routes.iter().filter_map(objective_point).collect(),
                color,
                marker,
                size: 4,
                outline: false,
            });
        }
        // The best of each on top, outlined.
        for (i, (_, result)) in self.panels.iter().enumerate() {
            points.push(PointSpec {
                name: None,
                points: result
                    .best()
                    .and_then(objective_point)
                    .into_iter()
                    .collect(),
                color: series_color(i),
                marker: series_marker(i),
                size: 7,
                outline: true,
            });
        }
        points.push(PointSpec {
            name: Some("best compromise (outlined)".into()),
            points: Vec::new(),
            color: RGBColor(200, 200, 200),
            marker: Marker::Circle,
            size: 6,
            outline: true,
        });
        ScatterPanel {
            caption: Some(front_caption("Pareto fronts", &all)),
            x_desc: Length.labels().axis,
            y_desc: Safety.labels().axis,
            lines: Vec::new(),
            points,
            legend: SeriesLabelPosition::LowerRight,
            note: all
                .is_empty()
                .then(|| "no feasible route found".to_string()),
        }
    }

    fn map_panel<'b>(&'b self, i: usize, name: &str, result: &'b PlanResult) -> MapPanel<'b> {
        let routes = &result.routes;
        let mut lines: Vec<RouteLine> = routes.iter().skip(1).map(muted_line).collect();
        let (caption, caption_color) = match routes.first() {
            Some(best) => {
                lines.push(RouteLine {
                    route: best,
                    color: series_color(i),
                    width: 3,
                    waypoints: true,
                });
                (
                    format!(
                        "{name}: {} route{}; best {}",
                        routes.len(),
                        if routes.len() == 1 { "" } else { "s" },
                        route_summary(best, &result.objectives)
                    ),
                    BLACK,
                )
            }
            None => (format!("{name}: no feasible route found"), NOTE),
        };
        MapPanel {
            map: self.map,
            routes: lines,
            start: self.start,
            goal: self.goal,
            caption,
            caption_color,
            legend: map_legend(series_color(i), routes.len()),
            costs: None,
        }
    }
}

impl CompareDrawing<'_> {
    /// Columns of the grid of panels (the maps, then the front): two from three panels
    /// on, so that the figure stays near its README width and its text readable.
    fn columns(&self) -> u32 {
        let cells = self.panels.len() as u32 + 1;
        if cells >= 3 {
            2
        } else {
            cells
        }
    }

    /// Width and height of one grid cell.
    fn cell(&self) -> (u32, u32) {
        let w = map_panel_size(self.map_plot)
            .0
            .max(panel_size(front_plot(self.map_plot)).0);
        (w, row_height(self.map_plot))
    }
}

impl Figure for CompareDrawing<'_> {
    fn size(&self) -> (u32, u32) {
        let cols = self.columns();
        let rows = (self.panels.len() as u32 + 1).div_ceil(cols);
        let (cw, ch) = self.cell();
        let h = ch * rows + if self.title.is_empty() { 0 } else { TITLE_H };
        (cw * cols, h)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), RenderError> {
        let area = title_strip(root, self.title)?;
        let cols = self.columns() as usize;
        let (cw, ch) = self.cell();
        let (map_w, _) = map_panel_size(self.map_plot);
        let cell = |k: usize| {
            let (x, y) = ((k % cols) as u32 * cw, (k / cols) as u32 * ch);
            area.clone().shrink((x, y), (cw, ch))
        };
        for (i, (name, result)) in self.panels.iter().enumerate() {
            let c = cell(i);
            let panel = c.shrink(((cw - map_w) / 2, 0), (map_w, ch));
            let panel = centred_panel(&panel, self.map_plot);
            self.map_panel(i, name, result)
                .draw(&panel, self.map_plot)?;
        }
        self.front_panel().draw(&cell(self.panels.len()))
    }

    fn drawn(&self) -> Drawn {
        let panels: Vec<_> = self
            .panels
            .iter()
            .map(|(name, result)| serde_json::json!({ "name": name, "plan": routes_data(result) }))
            .collect();
        let counts: Vec<String> = self
            .panels
            .iter()
            .map(|(name, result)| format!("{name} {}", count(result.routes.len(), "route")))
            .collect();
        Drawn {
            data: serde_json::json!({
                "figure": "compare",
                "title": self.title,
                "start": self.start,
                "goal": self.goal,
                "map": map_data(self.map),
                "panels": panels,
            }),
            summary: format!("{} on a {}", counts.join(", "), map_summary(self.map)),
        }
    }
}

fn compare_drawing<'a>(
    map: &'a ObstacleMap,
    panels: &'a [(&'a str, &'a PlanResult)],
    start: [f64; 2],
    goal: [f64; 2],
    title: &'a str,
) -> Result<CompareDrawing<'a>, RenderError> {
    if panels.is_empty() {
        return Err(RenderError::InvalidInput(
            "a comparison needs at least one result".into(),
        ));
    }
    Ok(CompareDrawing {
        map,
        panels,
        start,
        goal,
        title,
        map_plot: map_plot_size(map, COMPARE_MAP_LONG),
    })
}

/// Several algorithms' plans on one map as SVG: one map panel per algorithm (its best
/// route thick in the algorithm's colour, the others thin, a legend row under each), then
/// one shared front panel with a series per algorithm (legend; each algorithm's best
/// route outlined). From three panels on they are laid out two to a row. Used by
/// `imoabc reproduce paths`, one picture per map and case.
pub fn compare_svg(
    map: &ObstacleMap,
    panels: &[(&str, &PlanResult)],
    start: [f64; 2],
    goal: [f64; 2],
    title: &str,
) -> Result<String, RenderError> {
    to_svg(&compare_drawing(map, panels, start, goal, title)?)
}

/// [`compare_svg`] as a PNG file at `path`.
pub fn compare_png(
    map: &ObstacleMap,
    panels: &[(&str, &PlanResult)],
    start: [f64; 2],
    goal: [f64; 2],
    title: &str,
    path: &Path,
) -> Result<(), RenderError> {
    to_png(&compare_drawing(map, panels, start, goal, title)?, path)
}
