use imoabc::geometry::ObstacleMap;
use std::time::Instant;

#[test]
#[ignore]
fn scratch_search() {
    rayon::ThreadPoolBuilder::new().num_threads(1).build_global().unwrap();
    let map = ObstacleMap::load("/tmp/mai/boston.pgm").unwrap();
    let g = imoabc::roadmap::VisibilityGraph::new(&map);
    let t = Instant::now();
    for i in 0..g.corners().len() { g.visible_from(i); }
    println!("all lists {:?}", t.elapsed());
    let top = imoabc::reference::max_clearance_with(&g, [125.5, 254.5], [26.5, 22.5]);
    imoabc::roadmap::counts();
    let t = Instant::now();
    let f = imoabc::reference::reference_front_with(&g, [125.5, 254.5], [26.5, 22.5], 40).unwrap();
    println!("front {:?} {}", t.elapsed(), f.points.len());
    imoabc::roadmap::counts();
    for k in [1, 10, 20, 30, 39] {
        let c = top * k as f64 / 39.0;
        let t = Instant::now();
        let p = imoabc::reference::shortest_path_with(&g, [125.5, 254.5], [26.5, 22.5], c).unwrap();
        println!("{k}:{:.1}ms {}", t.elapsed().as_secs_f64()*1e3, imoabc::roadmap::counts());
        let _ = p;
    }
}
