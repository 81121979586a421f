//! Export and description: the map as polygon JSON, as SVG (obstacle pixels as grey
//! squares merged into horizontal runs, the traced polygons drawn over them), and as a
//! summary for the command line.

use std::fmt::Write;

use super::ObstacleMap;
use crate::polygon::{MapJson, PolygonJson};
use crate::Point;

/// Appends one ring as an SVG path fragment, flipping y so that north is up.
fn ring_path(out: &mut String, ring: &[Point], flip: impl Fn(Point) -> (f64, f64)) {
    for (i, &p) in ring.iter().enumerate() {
        let (x, y) = flip(p);
        let _ = write!(
            out,
            "{}{} {} ",
            if i == 0 { "M" } else { "L" },
            fmt(x),
            fmt(y)
        );
    }
    out.push_str("Z ");
}

/// Formats a coordinate compactly.
fn fmt(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

impl ObstacleMap {
    /// The map in the JSON format of `imoabc map --json` (world coordinates).
    pub fn to_json(&self) -> MapJson {
        MapJson {
            width: self.width_cells,
            height: self.height_cells,
            resolution: self.resolution,
            origin: self.origin,
            obstacles: self.polygons.iter().map(PolygonJson::from).collect(),
        }
    }

    /// [`to_json`](Self::to_json) as pretty-printed JSON text.
    pub fn to_json_string(&self) -> String {
        serde_json::to_string_pretty(&self.to_json()).unwrap_or_default()
    }

    /// A one-paragraph description for the CLI: size, resolution, regions, vertices, pieces.
    pub fn summary(&self) -> String {
        let s = self.stats;
        let kind = if self.grid.is_some() {
            "cells"
        } else {
            "units (polygon map)"
        };
        format!(
            "size: {} x {} {kind}, resolution {} ({} x {} world units, origin [{}, {}])\n\
             regions: {} ({} holes)\nvertices: {}\nconvex pieces: {}\npinch points: {}",
            self.width_cells,
            self.height_cells,
            self.resolution,
            self.width(),
            self.height(),
            self.origin[0],
            self.origin[1],
            s.regions,
            s.holes,
            s.vertices,
            s.pieces,
            s.pinches
        )
    }

    /// Draws the map as standalone SVG text: white map box, obstacle pixels as grey squares
    /// (merged into runs), and the obstacle polygons (exterior and holes) outlined in red
    /// over them. Coordinates are world coordinates with y pointing up.
    pub fn render_svg(&self) -> String {
        let b = self.bounds();
        let (w, h) = (self.width(), self.height());
        let scale = 600.0 / w.max(h);
        let flip = |p: Point| (p.x - b.min.x, b.max.y - p.y);
        let mut out = String::new();
        let _ = writeln!(
            out,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}">"#,
            fmt(w * scale),
            fmt(h * scale),
            fmt(w),
            fmt(h)
        );
        let _ = writeln!(
            out,
            r#"<rect x="0" y="0" width="{}" height="{}" fill="white" stroke="black" stroke-width="{}"/>"#,
            fmt(w),
            fmt(h),
            fmt(1.0 / scale)
        );
        if let Some(g) = self.occupancy() {
            let r = g.resolution();
            let _ = writeln!(out, r##"<g fill="#9a9a9a" stroke="none">"##);
            for row in 0..g.height() {
                let mut col = 0;
                while col < g.width() {
                    if g.is_obstacle(col, row) {
                        let start = col;
                        while col < g.width() && g.is_obstacle(col, row) {
                            col += 1;
                        }
                        let _ = writeln!(
                            out,
                            r#"<rect x="{}" y="{}" width="{}" height="{}"/>"#,
                            fmt(start as f64 * r),
                            fmt(row as f64 * r),
                            fmt((col - start) as f64 * r),
                            fmt(r)
                        );
                    } else {
                        col += 1;
                    }
                }
            }
            out.push_str("</g>\n");
        }
        let stroke = fmt(1.5 / scale);
        let _ = writeln!(
            out,
            r##"<g fill="#d04040" fill-opacity="0.25" fill-rule="evenodd" stroke="#c00000" stroke-width="{stroke}" stroke-linejoin="round">"##
        );
        for poly in self.polygons() {
            let mut d = String::new();
            ring_path(&mut d, &poly.exterior, flip);
            for hole in &poly.holes {
                ring_path(&mut d, hole, flip);
            }
            let _ = writeln!(out, r#"<path d="{}"/>"#, d.trim_end());
        }
        out.push_str("</g>\n</svg>\n");
        out
    }
}

impl std::fmt::Display for ObstacleMap {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.summary())
    }
}
