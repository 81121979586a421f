use imoabc_geometry::{ring_area, ObstacleMap};
fn main() {
    let map = ObstacleMap::load("maps/map4.bmp").unwrap();
    for (i, p) in map.polygons().iter().enumerate() {
        let m = ObstacleMap::from_polygons(100.0, 100.0, vec![p.clone()]).unwrap();
        let area: f64 = m.pieces().iter().map(|q| ring_area(q.points())).sum();
        if (area - p.area()).abs() > 1e-9 {
            println!(
                "polygon {i}: area {} pieces {area} verts {} holes {} pinches {}",
                p.area(),
                p.exterior.len(),
                p.holes.len(),
                m.stats().pinches
            );
            println!(
                "{:?}",
                p.exterior.iter().map(|q| (q.x, q.y)).collect::<Vec<_>>()
            );
        }
    }
}
