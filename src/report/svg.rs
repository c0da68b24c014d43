//! SVG rendering of the report's figures (harness data: panels of series), drawn with plotters: panels of time histories or sweeps, with a
//! legend, axis labels with units, and deterministic bytes (no timestamps; fixed palette; series
//! decimated to a bounded number of points so that files stay reviewable).

use plotters::prelude::*;

pub use crate::harness::figure::{Panel, Series};

const PALETTE: [RGBColor; 7] = [
    RGBColor(204, 0, 0),
    RGBColor(0, 90, 200),
    RGBColor(0, 140, 60),
    RGBColor(230, 130, 0),
    RGBColor(120, 60, 170),
    RGBColor(90, 90, 90),
    RGBColor(0, 160, 170),
];
/// How many series of one panel the renderer draws in styles of their own (one colour each).
pub const DISTINCT_STYLES: usize = PALETTE.len();
const MAX_POINTS: usize = 1500;

fn decimate(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    if points.len() <= MAX_POINTS {
        return points.to_vec();
    }
    let step = points.len().div_ceil(MAX_POINTS);
    let mut out: Vec<(f64, f64)> = points.iter().step_by(step).copied().collect();
    if out.last() != points.last() {
        out.push(*points.last().expect("non-empty"));
    }
    out
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

/// A tick label without needless digits: "10000", "0.5", "2.5e-5", "-40".
pub fn tick_label(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let s = format!("{v:.2e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        return format!("{mantissa}e{exponent}");
    }
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// Legend columns of a panel: two when the labels fit side by side in the 560 px panel
/// (about 6.5 px per character at 12 px), else one.
fn legend_columns(panel: &Panel) -> usize {
    let longest = panel
        .series
        .iter()
        .map(|s| s.label.chars().count())
        .max()
        .unwrap_or(0);
    if longest as f64 * 6.5 + 40.0 < (560.0 - 76.0) / 2.0 {
        2
    } else {
        1
    }
}

/// Height of the legend band under a panel \[px\].
fn legend_height(panel: &Panel) -> u32 {
    let n = panel.series.len();
    if n == 0 {
        0
    } else {
        8 + 16 * n.div_ceil(legend_columns(panel)) as u32
    }
}

/// Render panels in a grid of `columns` columns into one SVG document. Each panel's legend sits
/// in a band below its plot, so that it never covers data.
pub fn render_svg(panels: &[Panel], columns: usize) -> String {
    let columns = columns.max(1);
    let rows = panels.len().div_ceil(columns).max(1);
    let band = panels.iter().map(legend_height).max().unwrap_or(0);
    let (w, h) = (560 * columns as u32, (380 + band) * rows as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).expect("in-memory SVG");
        let areas = root.split_evenly((rows, columns));
        for (panel, area) in panels.iter().zip(areas.iter()) {
            let (plot, legend) = area.split_vertically(380);
            draw_panel(panel, &plot, &legend);
        }
        root.present().expect("in-memory SVG");
    }
    svg
}

/// A decimated series: label, points, markers, point labels.
type Drawn = (String, Vec<(f64, f64)>, bool, Vec<String>);

/// When a curve starts with a spike that dwarfs the rest of the history (as an acceleration does
/// at the arrival of the wave), the y range is taken from the history after the first 2 % of the
/// x range; returns that range and the clipped extreme, or `None` when nothing needs clipping.
fn spike_clipped_range(series: &[Drawn]) -> Option<((f64, f64), f64)> {
    let (x0, x1) = series
        .iter()
        .flat_map(|s| s.1.iter().map(|p| p.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    let split = x0 + 0.02 * (x1 - x0);
    let peak = |after: bool| {
        series
            .iter()
            .flat_map(|s| s.1.iter())
            .filter(|p| (p.0 > split) == after)
            .fold(0.0f64, |m, p| m.max(p.1.abs()))
    };
    let (early, late) = (peak(false), peak(true));
    if !(late > 0.0 && early > 5.0 * late) {
        return None;
    }
    let ys = range(
        series
            .iter()
            .flat_map(|s| s.1.iter().filter(|p| p.0 > split).map(|p| p.1)),
    );
    let extreme = series
        .iter()
        .flat_map(|s| s.1.iter())
        .map(|p| p.1)
        .fold(0.0f64, |m, y| if y.abs() > m.abs() { y } else { m });
    Some((ys, extreme))
}

fn draw_panel(
    panel: &Panel,
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    legend: &DrawingArea<SVGBackend, plotters::coord::Shift>,
) {
    let series: Vec<Drawn> = panel
        .series
        .iter()
        .map(|s| {
            let labels = if s.point_labels.len() == s.points.len() {
                s.point_labels.clone()
            } else {
                Vec::new()
            };
            (s.label.clone(), decimate(&s.points), s.markers, labels)
        })
        .collect();
    let mut xs = range(series.iter().flat_map(|s| s.1.iter().map(|p| p.0)));
    if series.iter().any(|s| !s.3.is_empty()) {
        // Room on the right for the labels of the rightmost points.
        xs.1 += 0.2 * (xs.1 - xs.0);
    }
    let clipped = spike_clipped_range(&series);
    let ys = clipped.map_or_else(
        || range(series.iter().flat_map(|s| s.1.iter().map(|p| p.1))),
        |c| c.0,
    );
    let title = match clipped {
        Some((_, extreme)) => format!(
            "{} (initial peak {} clipped)",
            panel.title,
            crate::numfmt::sig(extreme, 3)
        ),
        None => panel.title.clone(),
    };
    let mut chart = ChartBuilder::on(area)
        .caption(&title, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(64)
        .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)
        .expect("finite ranges");
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .x_labels(6)
        .y_labels(6)
        // A tick at zero may carry rounding noise of the axis arithmetic (1e-18): shown as 0.
        .x_label_formatter(&|v| {
            tick_label(if v.abs() < 1e-9 * (xs.1 - xs.0) {
                0.0
            } else {
                *v
            })
        })
        .y_label_formatter(&|v| {
            tick_label(if v.abs() < 1e-9 * (ys.1 - ys.0) {
                0.0
            } else {
                *v
            })
        })
        .label_style(("sans-serif", 12))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .expect("mesh");
    // Points beyond a clipped range are drawn on its edge.
    let clamp = |p: &(f64, f64)| (p.0, p.1.clamp(ys.0, ys.1));
    let mut entries = Vec::new();
    for (k, (label, points, markers, labels)) in series.into_iter().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        let style = ShapeStyle::from(&color).stroke_width(2);
        let points: Vec<(f64, f64)> = points.iter().map(clamp).collect();
        if markers {
            chart
                .draw_series(points.iter().map(|p| Circle::new(*p, 4, style)))
                .expect("markers");
            // Labels beside their markers, alternately above and below so neighbours do not
            // overlap.
            chart
                .draw_series(points.iter().zip(&labels).enumerate().map(|(i, (p, l))| {
                    let dy = if i % 2 == 0 { -14 } else { 4 };
                    EmptyElement::at(*p)
                        + Text::new(
                            l.trim().to_string(),
                            (7, dy),
                            ("sans-serif", 10).into_font().color(&color),
                        )
                }))
                .expect("point labels");
        } else {
            chart
                .draw_series(LineSeries::new(points, style))
                .expect("line");
        }
        entries.push((label, style, markers));
    }
    // The legend, in one or two columns, in the band below the plot.
    let (width, _) = legend.dim_in_pixel();
    let columns = legend_columns(panel);
    for (k, (label, style, markers)) in entries.into_iter().enumerate() {
        let x = 76 + (k % columns) as i32 * (width as i32 - 76) / 2;
        let y = 8 + 16 * (k / columns) as i32;
        if markers {
            legend
                .draw(&Circle::new((x + 10, y + 6), 4, style))
                .expect("legend marker");
        } else {
            legend
                .draw(&PathElement::new(vec![(x, y + 6), (x + 20, y + 6)], style))
                .expect("legend line");
        }
        legend
            .draw(&Text::new(label, (x + 28, y), ("sans-serif", 12)))
            .expect("legend text");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_carry_no_needless_digits() {
        for (v, label) in [
            (10000.0, "10000"),
            (0.5, "0.5"),
            (-40.0, "-40"),
            (2.5e-5, "2.5e-5"),
            (1.2e6, "1.2e6"),
            (0.0, "0"),
        ] {
            assert_eq!(tick_label(v), label, "{v}");
        }
    }
}
