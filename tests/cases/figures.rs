//! Every figure of the report rendered to PNG (`target/figures-png/`), so that it can be looked
//! at as a reader sees it, and checked for what a reader needs: it renders, it is not blank,
//! every series of every panel has points and a style of its own, and every text (titles, tick
//! labels, legends, point labels), as laid out by the renderer with a real font, lies inside the
//! canvas.
use resvg::{tiny_skia, usvg};
use std::path::{Path, PathBuf};

/// What a rendered figure shows a reader: the share of pixels that are not white, the canvas
/// size and every text with its laid-out box.
pub struct Rendered {
    pub ink: f64,
    pub size: (f32, f32),
    pub texts: Vec<(String, usvg::Rect)>,
}

impl Rendered {
    /// The texts whose box reaches outside the canvas (by more than half a pixel).
    pub fn texts_outside_the_canvas(&self) -> Vec<String> {
        let (w, h) = self.size;
        self.texts
            .iter()
            .filter(|(_, b)| {
                b.left() < -0.5 || b.top() < -0.5 || b.right() > w + 0.5 || b.bottom() > h + 0.5
            })
            .map(|(t, b)| {
                format!(
                    "\"{t}\" at x {:.0}..{:.0}, y {:.0}..{:.0}",
                    b.left(),
                    b.right(),
                    b.top(),
                    b.bottom()
                )
            })
            .collect()
    }
}

impl Rendered {
    /// What a reader needs of the texts of the figure `what`: none outside the canvas, none over
    /// another.
    pub fn assert_legible(&self, what: &str) {
        let outside = self.texts_outside_the_canvas();
        assert!(
            outside.is_empty(),
            "{what}: text outside the {:.0} × {:.0} canvas: {outside:?}",
            self.size.0,
            self.size.1
        );
        let over = self.texts_over_each_other();
        assert!(over.is_empty(), "{what}: texts over each other: {over:?}");
    }

    /// At least `axes` axes in the figure `what`, each with three labelled ticks or more.
    pub fn assert_ticks(&self, what: &str, axes: usize) {
        let ticks = self.tick_groups();
        assert!(
            ticks.iter().all(|(_, n)| *n >= 3) && ticks.len() >= axes,
            "{what}: every axis needs three labelled ticks or more; tick groups {ticks:?}"
        );
    }

    /// The pairs of texts whose boxes overlap (by more than a pixel both ways): a label over
    /// another label cannot be read.
    pub fn texts_over_each_other(&self) -> Vec<String> {
        let mut pairs = Vec::new();
        for (i, (ta, a)) in self.texts.iter().enumerate() {
            for (tb, b) in &self.texts[i + 1..] {
                let dx = a.right().min(b.right()) - a.left().max(b.left());
                let dy = a.bottom().min(b.bottom()) - a.top().max(b.top());
                if dx > 1.0 && dy > 1.0 {
                    pairs.push(format!("\"{ta}\" over \"{tb}\""));
                }
            }
        }
        pairs
    }

    /// The tick labels (texts that are numbers) grouped by axis, with each group's count. The
    /// labels of one y axis share their right edge, values rising upwards; where the values
    /// fall back or the spacing changes, the next panel's axis begins. The labels of one x axis, among the numbers of
    /// no y axis, sit on one line with values rising to the right. A lone number (a contour
    /// label) forms no group.
    pub fn tick_groups(&self) -> Vec<(String, usize)> {
        let numbers: Vec<(f64, usvg::Rect)> = self
            .texts
            .iter()
            .filter_map(|(t, b)| Some((t.trim().replace('−', "-").parse::<f64>().ok()?, *b)))
            .collect();
        /// Runs of rising values along lines: `key` names the line of a text, `along` its place
        /// on the line, `rising` the sign of the value's rise with `along`. Returns each run of
        /// two or more: (line key, the indices of its texts).
        fn runs(
            numbers: &[(f64, usvg::Rect)],
            members: &[usize],
            key: impl Fn(&usvg::Rect) -> f32,
            along: impl Fn(&usvg::Rect) -> f32,
            rising: f64,
        ) -> Vec<(f32, Vec<usize>)> {
            let mut lines: Vec<(f32, Vec<usize>)> = Vec::new();
            for &i in members {
                let k = key(&numbers[i].1);
                match lines.iter_mut().find(|(lk, _)| (lk - k).abs() < 1.0) {
                    Some((_, m)) => m.push(i),
                    None => lines.push((k, vec![i])),
                }
            }
            let mut out = Vec::new();
            for (k, mut m) in lines {
                m.sort_by(|&a, &b| along(&numbers[a].1).total_cmp(&along(&numbers[b].1)));
                let mut run = vec![m[0]];
                let place = |i: usize| along(&numbers[i].1);
                for w in m.windows(2) {
                    // Ticks of one axis are evenly spaced: a different gap starts a new axis.
                    let even = run.len() < 2 || {
                        let last = run[run.len() - 1];
                        let before = run[run.len() - 2];
                        ((place(w[1]) - place(last)) - (place(last) - place(before))).abs() < 3.0
                    };
                    if even && (numbers[w[1]].0 - numbers[w[0]].0) * rising > 0.0 {
                        run.push(w[1]);
                    } else {
                        if run.len() >= 2 {
                            out.push((k, std::mem::take(&mut run)));
                        }
                        run = vec![w[1]];
                    }
                }
                if run.len() >= 2 {
                    out.push((k, run));
                }
            }
            out
        }
        let all: Vec<usize> = (0..numbers.len()).collect();
        let y_axes = runs(
            &numbers,
            &all,
            |r| r.right(),
            |r| (r.top() + r.bottom()) / 2.0,
            -1.0,
        );
        let on_y: Vec<usize> = y_axes.iter().flat_map(|(_, m)| m.clone()).collect();
        let rest: Vec<usize> = all.into_iter().filter(|i| !on_y.contains(i)).collect();
        let x_axes = runs(
            &numbers,
            &rest,
            |r| (r.top() + r.bottom()) / 2.0,
            |r| (r.left() + r.right()) / 2.0,
            1.0,
        );
        y_axes
            .iter()
            .map(|(k, m)| (format!("y axis at x = {k:.0}"), m.len()))
            .chain(
                x_axes
                    .iter()
                    .map(|(k, m)| (format!("x axis at y = {k:.0}"), m.len())),
            )
            .collect()
    }
}

fn texts_in(group: &usvg::Group, out: &mut Vec<(String, usvg::Rect)>) {
    for node in group.children() {
        match node {
            usvg::Node::Group(g) => texts_in(g, out),
            usvg::Node::Text(t) => {
                let text: String = t.chunks().iter().map(|c| c.text()).collect();
                out.push((text, t.abs_bounding_box()));
            }
            _ => {}
        }
    }
}

/// Render `svg` to a PNG at `path`, with what a reader sees of it.
pub fn render(svg: &str, path: &Path) -> Rendered {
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
    let mut texts = Vec::new();
    texts_in(tree.root(), &mut texts);
    Rendered {
        ink: inked as f64 / pixmap.pixels().len() as f64,
        size: (tree.size().width(), tree.size().height()),
        texts,
    }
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
            for p in &f.panels {
                assert!(
                    p.series.len() <= undex_daa::report::svg::DISTINCT_STYLES,
                    "{}: {} has {} series, more than the {} styles the renderer tells apart",
                    f.file_name,
                    p.title,
                    p.series.len(),
                    undex_daa::report::svg::DISTINCT_STYLES
                );
            }
            let svg = undex_daa::report::svg::render_svg(&f.panels, f.columns);
            let png = dir.join(f.file_name.replace(".svg", ".png"));
            let shown = render(&svg, &png);
            assert!(
                shown.texts.len() > 10,
                "{}: {} texts laid out (titles, ticks, legend)",
                f.file_name,
                shown.texts.len()
            );
            shown.assert_legible(&f.file_name);
            shown.assert_ticks(&f.file_name, 2 * f.panels.len());
            for p in &f.panels {
                assert!(
                    !p.title.trim().is_empty(),
                    "{}: a panel without a title",
                    f.file_name
                );
            }
            let ink = shown.ink;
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
    let shown = render(&timing, &dir.join("timing_work_precision.png"));
    assert!(shown.ink > 0.01, "timing figure: {:.3} inked", shown.ink);
    shown.assert_legible("timing figure");
    shown.assert_ticks("timing figure", 4);
    assert_eq!(rendered, 16, "every figure of the report");
}

/// The README's `sweep` maps (docs/sweep/ and docs/sweep_failure/, written by `undex-daa sweep
/// examples/scenarios/cfrp_sweep[_failure].toml --out docs/…`) render, with ink, every text on
/// the canvas (the failure map's longer legend included).
#[test]
fn the_sweep_map_renders_to_png() {
    for map in [
        "sweep",
        "sweep_large_deflection",
        "sweep_failure",
        "sweep_by_region",
        "sweep_panel_by_region",
    ] {
        let svg = std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("docs/{map}/sweep.svg")),
        )
        .unwrap();
        let shown = render(&svg, &png_folder().join(format!("{map}.png")));
        assert!(
            shown.ink > 0.01 && shown.ink < 0.8,
            "{map} map: {:.3} inked",
            shown.ink
        );
        shown.assert_legible(map);
        // The contour labels drawn in the plot stay inside its frame.
        let (left, right, top, bottom) = undex_daa::report::sweep_map::plot_frame();
        let (left, right, top, bottom) = (left as f32, right as f32, top as f32, bottom as f32);
        let crossing: Vec<&String> = shown
            .texts
            .iter()
            .filter(|(_, b)| {
                let (cx, cy) = ((b.left() + b.right()) / 2.0, (b.top() + b.bottom()) / 2.0);
                let centre_inside = cx > left && cx < right && cy > top && cy < bottom;
                centre_inside
                    && (b.left() < left
                        || b.right() > right
                        || b.top() < top
                        || b.bottom() > bottom)
            })
            .map(|(t, _)| t)
            .collect();
        assert!(
            crossing.is_empty(),
            "{map} map: labels across the plot frame: {crossing:?}"
        );
    }
}

/// The canvas check sees a text that runs past the edge (a long label near the right border),
/// and passes one inside.
#[test]
fn a_text_past_the_canvas_edge_is_seen() {
    let svg = |x: u32| {
        format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100"><text x="{x}" y="50" font-family="sans-serif" font-size="12">a label of some length</text></svg>"#
        )
    };
    let dir = png_folder();
    let inside = render(&svg(10), &dir.join("canvas_check_inside.png"));
    assert_eq!(inside.texts.len(), 1);
    assert!(inside.texts_outside_the_canvas().is_empty());
    let past = render(&svg(150), &dir.join("canvas_check_past.png"));
    assert_eq!(past.texts_outside_the_canvas().len(), 1);
}

/// Issue 47: a map whose every point is invalid (both bounds) and fails was a brown field with
/// × marks; with the hatchings its iso-lines, marks and labels stay readable, every text is on
/// the canvas and none over another, and the crossing hatchings have their own legend entry.
#[test]
fn a_map_of_invalid_points_only_stays_legible() {
    use undex_daa::sweep::{InvalidReason, PointStress, SweepPoint};
    let (charges, standoffs): ([f64; 3], [f64; 3]) = ([1.0, 10.0, 100.0], [5.0, 20.0, 80.0]);
    let mut points = Vec::new();
    for &c in &charges {
        for &r in &standoffs {
            let w_max_over_h = 2.0 * c.sqrt() / r * 10.0;
            points.push(SweepPoint {
                charge_mass_kg: c,
                standoff_m: r,
                peak_pressure_pa: 1e6,
                decay_time_s: 1e-4,
                shock_factor: c.sqrt() / r,
                psi: 5.0,
                w_max_m: w_max_over_h * 5e-3,
                t_max_s: 1e-3,
                w_max_over_h,
                tau_over_t0: 0.5,
                min_p_total_pa: -1e5,
                largest_slope_rad: None,
                invalid_reason: InvalidReason::of(1.0, 0.5),
                stress: Some(PointStress {
                    max_judged: 2.0 * w_max_over_h,
                    failure_ratio: 2.0 * w_max_over_h,
                    fails: true,
                }),
                answered_by: None,
                model_spread: None,
                time_step_s: None,
            });
        }
    }
    let svg = undex_daa::report::sweep_map::sweep_svg(
        &points,
        &charges,
        &standoffs,
        "every point invalid",
        Some("index ≥ 1"),
    );
    assert!(svg.contains("invalid: both (cross-hatched)"), "{svg}");
    let shown = render(&svg, &png_folder().join("sweep_all_invalid.png"));
    shown.assert_legible("all-invalid map");
    assert!(shown.ink > 0.01, "{:.3} inked", shown.ink);
}
