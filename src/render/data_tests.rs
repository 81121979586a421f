//! The text chunks of the PNGs: the same figure gives the same data hash, other data
//! another, and the summary counts what is drawn.

use super::tests::{figure, small_map, three_routes, tmp};
use super::*;

/// The text chunks of a PNG by keyword, `tEXt` and `iTXt` alike.
fn png_text(path: &std::path::Path) -> std::collections::BTreeMap<String, String> {
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let reader = png::Decoder::new(file).read_info().unwrap();
    let info = reader.info();
    let latin1 = info
        .uncompressed_latin1_text
        .iter()
        .map(|c| (c.keyword.clone(), c.text.clone()));
    let utf8 = info
        .utf8_text
        .iter()
        .map(|c| (c.keyword.clone(), c.get_text().unwrap()));
    latin1.chain(utf8).collect()
}

#[test]
fn pngs_carry_the_hash_and_summary_of_what_they_draw() {
    let map = small_map();
    let res = three_routes();
    let (_dir, a) = tmp("a.png");
    let b = a.with_file_name("b.png");
    let c = a.with_file_name("c.png");
    plan_png(&figure(&map, &res), &a).unwrap();
    plan_png(&figure(&map, &res), &b).unwrap();
    let (ta, tb) = (png_text(&a), png_text(&b));
    let hash = &ta[DATA_KEY];
    assert_eq!(hash.len(), 64, "{hash}");
    assert!(hash.bytes().all(|c| c.is_ascii_hexdigit()));
    assert_eq!(ta, tb, "the same figure twice");
    assert_eq!(ta[SUMMARY_KEY], "3 routes on a 20 × 20 map");

    // One route fewer is other data; so is another title; the search's bookkeeping is not.
    let mut fewer = res.clone();
    fewer.routes.pop();
    plan_png(&figure(&map, &fewer), &c).unwrap();
    assert_ne!(png_text(&c)[DATA_KEY], *hash);
    assert_eq!(png_text(&c)[SUMMARY_KEY], "2 routes on a 20 × 20 map");
    let mut retitled = figure(&map, &res);
    retitled.title = "another title".into();
    plan_png(&retitled, &c).unwrap();
    assert_ne!(png_text(&c)[DATA_KEY], *hash);
    let mut longer = res.clone();
    longer.evaluations += 1;
    longer.cycles += 1;
    plan_png(&figure(&map, &longer), &c).unwrap();
    assert_eq!(png_text(&c)[DATA_KEY], *hash);

    let series = vec![("IMOABC", vec![vec![0.1, 0.9], vec![0.5, 0.5]])];
    fronts_png("UF1", None, &series, &c).unwrap();
    assert_eq!(png_text(&c)[SUMMARY_KEY], "IMOABC 2 points");
    let fronts = png_text(&c)[DATA_KEY].clone();
    let moved = vec![("IMOABC", vec![vec![0.1, 0.9], vec![0.5, 0.6]])];
    fronts_png("UF1", None, &moved, &c).unwrap();
    assert_ne!(png_text(&c)[DATA_KEY], fronts);

    let groups = vec![("IMOABC", vec![1.0, 2.0, 3.0]), ("MOABC", vec![2.0])];
    boxplot_png("UF1 IGD", "IGD", &groups, false, &c).unwrap();
    assert_eq!(png_text(&c)[SUMMARY_KEY], "IMOABC 3 values, MOABC 1 value");
    let boxes = png_text(&c)[DATA_KEY].clone();
    boxplot_png("UF1 IGD", "IGD", &groups, true, &c).unwrap();
    assert_ne!(png_text(&c)[DATA_KEY], boxes, "the log scale is drawn");

    let panels = [("IMOABC", &res), ("MOABC", &fewer)];
    compare_png(&map, &panels, [1.0, 1.0], [19.0, 19.0], "", &c).unwrap();
    assert_eq!(
        png_text(&c)[SUMMARY_KEY],
        "IMOABC 3 routes, MOABC 2 routes on a 20 × 20 map"
    );
}
