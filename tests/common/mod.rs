//! Helpers shared by the facade's integration tests (`mod common;` in each).
#![allow(dead_code)]

use std::cmp::Ordering;

use imoabc::geometry::{ObstacleMap, Point};
use imoabc::planner::{Decoder, Encoding, PlanResult, Planner};
use serde_json::Value;

/// Checks `value` against `schema` (the JSON Schema keywords the route-set schema uses;
/// any other keyword fails the test, so the schema cannot silently say more than is
/// checked). Returns the first violation.
pub fn validate(root: &Value, schema: &Value, value: &Value, at: &str) -> Result<(), String> {
    let Some(obj) = schema.as_object() else {
        return Err(format!("{at}: a schema must be an object"));
    };
    let fail = |m: String| Err(format!("{at}: {m}"));
    for (key, rule) in obj {
        match key.as_str() {
            "$schema" | "$id" | "title" | "description" | "$defs" => {}
            "$ref" => {
                let name = rule
                    .as_str()
                    .and_then(|r| r.strip_prefix("#/$defs/"))
                    .unwrap();
                validate(root, &root["$defs"][name], value, at)?;
            }
            "type" => {
                let types: Vec<&str> = match rule {
                    Value::String(s) => vec![s.as_str()],
                    Value::Array(a) => a.iter().filter_map(Value::as_str).collect(),
                    _ => return fail("bad type keyword".into()),
                };
                let ok = types.iter().any(|t| match *t {
                    "object" => value.is_object(),
                    "array" => value.is_array(),
                    "string" => value.is_string(),
                    "number" => value.is_number(),
                    "integer" => value.is_u64() || value.is_i64(),
                    "null" => value.is_null(),
                    "boolean" => value.is_boolean(),
                    other => panic!("unknown type {other}"),
                });
                if !ok {
                    return fail(format!("{value} is not of type {types:?}"));
                }
            }
            "enum" => {
                if !rule.as_array().unwrap().contains(value) {
                    return fail(format!("{value} is not one of {rule}"));
                }
            }
            "required" => {
                for k in rule.as_array().unwrap() {
                    if value.get(k.as_str().unwrap()).is_none() {
                        return fail(format!("missing {k}"));
                    }
                }
            }
            "properties" => {
                if let Some(map) = value.as_object() {
                    for (k, v) in map {
                        if let Some(s) = rule.get(k) {
                            validate(root, s, v, &format!("{at}.{k}"))?;
                        }
                    }
                }
            }
            "additionalProperties" => {
                if let Some(map) = value.as_object() {
                    for (k, v) in map {
                        if obj.get("properties").and_then(|p| p.get(k)).is_some() {
                            continue;
                        }
                        match rule {
                            Value::Bool(false) => return fail(format!("unexpected key {k:?}")),
                            Value::Object(_) => validate(root, rule, v, &format!("{at}.{k}"))?,
                            other => panic!("additionalProperties: false or a schema, not {other}"),
                        }
                    }
                }
            }
            "items" | "prefixItems" | "minItems" | "maxItems" => {
                let Some(items) = value.as_array() else {
                    continue;
                };
                let n = items.len() as u64;
                match key.as_str() {
                    "items" => {
                        let skip = obj
                            .get("prefixItems")
                            .and_then(Value::as_array)
                            .map_or(0, Vec::len);
                        for (i, v) in items.iter().enumerate().skip(skip) {
                            validate(root, rule, v, &format!("{at}[{i}]"))?;
                        }
                    }
                    "prefixItems" => {
                        for (i, (s, v)) in rule.as_array().unwrap().iter().zip(items).enumerate() {
                            validate(root, s, v, &format!("{at}[{i}]"))?;
                        }
                    }
                    "minItems" if n < rule.as_u64().unwrap() => {
                        return fail(format!("{n} items, fewer than {rule}"))
                    }
                    "maxItems" if n > rule.as_u64().unwrap() => {
                        return fail(format!("{n} items, more than {rule}"))
                    }
                    _ => {}
                }
            }
            "minimum" | "maximum" | "exclusiveMinimum" => {
                let Some(v) = value.as_f64() else { continue };
                let r = rule.as_f64().unwrap();
                let ok = match key.as_str() {
                    "minimum" => v >= r,
                    "maximum" => v <= r,
                    _ => v > r,
                };
                if !ok {
                    return fail(format!("{v} breaks {key} {r}"));
                }
            }
            other => panic!("the schema uses {other}, which this check does not know"),
        }
    }
    Ok(())
}

/// The route-set schema, `docs/route-set.schema.json`.
pub fn route_set_schema() -> Value {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(imoabc::dev::ROUTE_SET_SCHEMA_PATH);
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

/// The paper's map `n` (1 to 4), `maps/map{n}.bmp`.
pub fn bundled(n: usize) -> ObstacleMap {
    let path = format!("{}/maps/map{n}.bmp", env!("CARGO_MANIFEST_DIR"));
    ObstacleMap::load(&path).expect("bundled map loads")
}

/// A raster map at resolution 1 from the origin; `obstacle(col, row)` with row 0 the top
/// row.
pub fn mask_map(w: usize, h: usize, obstacle: impl Fn(usize, usize) -> bool) -> ObstacleMap {
    let mask: Vec<bool> = (0..h)
        .flat_map(|row| (0..w).map(move |col| (col, row)))
        .map(|(c, r)| obstacle(c, r))
        .collect();
    ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap()
}

/// The point of a coordinate pair.
pub fn pt(p: [f64; 2]) -> Point {
    Point::new(p[0], p[1])
}

/// The points of coordinate pairs (a route's waypoints).
pub fn points(w: &[[f64; 2]]) -> Vec<Point> {
    w.iter().map(|&p| pt(p)).collect()
}

/// The length of the polyline through `route`, written out here so that the tests check
/// the crate's own lengths against it.
pub fn length(route: &[Point]) -> f64 {
    route.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// Start and goal at the centres of two cells of a `w × h` row-major mask (row 0 the top
/// row), picked by the fractions `u` (x and y of the start, then of the goal), with both
/// cells made free: the mask, the start and the goal.
pub fn free_ends(
    w: usize,
    h: usize,
    mut mask: Vec<bool>,
    u: (f64, f64, f64, f64),
) -> (Vec<bool>, [f64; 2], [f64; 2]) {
    let mut cell = |fx: f64, fy: f64| {
        let x = ((fx * w as f64) as usize).min(w - 1);
        let y = ((fy * h as f64) as usize).min(h - 1);
        mask[(h - 1 - y) * w + x] = false;
        [x as f64 + 0.5, y as f64 + 0.5]
    };
    let start = cell(u.0, u.1);
    let goal = cell(u.2, u.3);
    (mask, start, goal)
}

/// An empty 40 × 40 map (unit cells) but for its top-left cell, blocked, and the line
/// decoder with two waypoints from (10, 20) to (30, 20): a route across the middle keeps
/// more than 10 from the obstacle, so only the sign and the cap decide its safety.
pub fn one_corner_cell() -> (ObstacleMap, Decoder) {
    let mut mask = vec![false; 40 * 40];
    mask[0] = true;
    let map = ObstacleMap::from_mask(40, 40, &mask, 1.0, [0.0, 0.0]).unwrap();
    let (start, goal) = (Point::new(10.0, 20.0), Point::new(30.0, 20.0));
    let decoder = Decoder::new(Encoding::Line, start, goal, 2, map.bounds());
    (map, decoder)
}

/// xorshift64 (Marsaglia): a tiny deterministic generator for the tests' random inputs.
/// The state must not start at 0.
pub struct XorShift(pub u64);

impl XorShift {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    /// Uniform in `[0, 1)` (the top 53 bits).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A Dijkstra heap entry (distance, index): `BinaryHeap` pops the smallest distance first,
/// then the smaller index.
#[derive(PartialEq)]
pub struct MinItem(pub f64, pub usize);
impl Eq for MinItem {}
impl Ord for MinItem {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}
impl PartialOrd for MinItem {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// `f` run on a rayon pool of one thread.
pub fn on_one_thread<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(f)
}

/// The plan of `planner()` on one thread and on two: the same result, bit for bit (a run
/// is a pure function of problem, configuration and seed; ARCHITECTURE.md, "Invariants").
/// Returns it.
pub fn same_on_one_and_two_threads<'m, 'o>(planner: impl Fn() -> Planner<'m, 'o>) -> PlanResult {
    let plan = |threads| planner().threads(Some(threads)).plan().unwrap();
    let one = plan(1);
    assert_eq!(one, plan(2), "one thread against two");
    one
}

/// The error `planner` refuses to plan with, as the user reads it.
pub fn plan_error(planner: Planner<'_, '_>) -> String {
    planner.plan().unwrap_err().to_string()
}
