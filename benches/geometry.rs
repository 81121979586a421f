//! Geometry benchmarks (being written).
fn main() {}
