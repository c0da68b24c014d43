//! Every figure of the report rendered to PNG (`target/figures-png/`), so that it can be looked
//! at as a reader sees it, and checked for what a reader needs: it renders, it is not blank, and
//! every series of every panel has points.
use resvg::{tiny_skia, usvg};
use std::path::{Path, PathBuf};

/// Render `svg` to a PNG at `path`; returns the share of pixels that are not white.
pub fn render_png(svg: &str, path: &Path) -> f64 {
    let mut options = usvg::Options::default();
    let fonts = options.fontdb_mut();
    fonts.load_system_fonts();
    // The figures ask for "sans-serif"; map it to a font the machine has.
    let families: Vec<String> = fonts
        .faces()
        .flat_map(|f| f.families.iter().map(|(name, _)| name.clone()))
        .collect();
    if let Some(sans) = ["DejaVu Sans", "Liberation Sans", "Arial", "Helvetica"]
        .into_iter()
        .find(|f| families.iter().any(|n| n == f))
    {
        fonts.set_sans_serif_family(sans);
    }
    let tree = usvg::Tree::from_str(svg, &options).expect("the SVG parses");
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height()).expect("a pixmap");
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap.save_png(path).expect("the PNG is written");
    let inked = pixmap
        .pixels()
        .iter()
        .filter(|p| (p.red(), p.green(), p.blue()) != (255, 255, 255))
        .count();
    inked as f64 / pixmap.pixels().len() as f64
}

pub fn png_folder() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/figures-png");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn every_figure_renders_to_png_with_ink_and_data() {
    // The cases' own tests share these runs (`support::run_case`).
    let outputs: Vec<_> = undex_daa::harness::registry()
        .iter()
        .map(|c| super::support::run_case(c.name))
        .collect();
    let dir = png_folder();
    let mut rendered = 0;
    for o in &outputs {
        for f in &o.figures {
            for p in &f.panels {
                for s in &p.series {
                    assert!(
                        !s.points.is_empty(),
                        "{}: {} / {} has no points",
                        f.file_name,
                        p.title,
                        s.label
                    );
                }
            }
            let svg = undex_daa::report::svg::render_svg(&f.panels, f.columns);
            let png = dir.join(f.file_name.replace(".svg", ".png"));
            let ink = render_png(&svg, &png);
            assert!(
                ink > 0.01 && ink < 0.6,
                "{}: {:.3} of the pixels inked",
                f.file_name,
                ink
            );
            rendered += 1;
        }
    }
    // The timing figure of `bench`, as committed.
    let timing = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("report/timing_work_precision.svg"),
    )
    .unwrap();
    let ink = render_png(&timing, &dir.join("timing_work_precision.png"));
    assert!(ink > 0.01, "timing figure: {ink:.3} inked");
    assert_eq!(rendered, 14, "every figure of the report");
}

/// The README's `sweep` map (docs/sweep/, written by `undex-daa sweep
/// examples/scenarios/cfrp_sweep.toml --out docs/sweep`) renders, with ink.
#[test]
fn the_sweep_map_renders_to_png() {
    let svg =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/sweep/sweep.svg"))
            .unwrap();
    let ink = render_png(&svg, &png_folder().join("sweep.png"));
    assert!(ink > 0.01 && ink < 0.8, "sweep map: {ink:.3} inked");
}
