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

/// The unit of an axis label "name [unit]", unless dimensionless ("-", "–", "1").
fn axis_unit(label: &str) -> Option<&str> {
    let (_, rest) = label.rsplit_once('[')?;
    let unit = rest.strip_suffix(']')?.trim();
    (!["", "-", "–", "1"].contains(&unit)).then_some(unit)
}

/// Ticks of [lo, hi] at the finest step 1, 2 or 5 × 10^k that gives at most `max` (the rule
/// plotters applies to an f64 axis given `max` labels).
fn tick_count(lo: f64, hi: f64, max: usize) -> usize {
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        return 0;
    }
    let count = |step: f64| ((hi / step).floor() - (lo / step).ceil() + 1.0).max(0.0) as usize;
    let mut best = 0;
    let mut k = (hi - lo).log10().ceil() as i32 + 1;
    while k > -330 {
        for m in [5.0, 2.0, 1.0] {
            let c = count(m * 10f64.powi(k));
            if c > max {
                return best;
            }
            best = c;
        }
        k -= 1;
    }
    best
}

/// The label count to ask of an axis over [lo, hi]: 6, or more where 6 would leave fewer than
/// three labelled ticks (a range of 13 gets ticks every 5, two of them, at 6; every 2 at 7).
pub fn axis_label_count(lo: f64, hi: f64) -> usize {
    (6..=15)
        .find(|&max| tick_count(lo, hi, max) >= 3)
        .unwrap_or(6)
}

/// The font size of point labels \[px\].
const POINT_LABEL_PX: u32 = 10;
/// A generous width of one character of a point label \[px\] (sans-serif at 10 px averages
/// 5.5–6), so that the estimated boxes are never smaller than the drawn ones.
const POINT_LABEL_CHAR_PX: i32 = 7;
/// The height of a point label's box \[px\].
const POINT_LABEL_HEIGHT_PX: i32 = 12;

/// Where each point label goes (its top-left corner, absolute pixels): `labels` are (marker
/// position, characters). Each label takes the first place beside its marker, tried outwards
/// above and below, right and left, that covers no label already placed and no marker, and
/// stays inside the frame (x0, x1, y0, y1); when none does, the last place tried.
pub fn place_point_labels(
    labels: &[((i32, i32), usize)],
    markers: &[(i32, i32)],
    frame: (i32, i32, i32, i32),
) -> Vec<(i32, i32)> {
    let overlaps = |a: (i32, i32, i32, i32), b: (i32, i32, i32, i32)| {
        a.0 < b.1 && b.0 < a.1 && a.2 < b.3 && b.2 < a.3
    };
    let mut placed: Vec<(i32, i32, i32, i32)> = Vec::new();
    let mut corners = Vec::new();
    for &((px, py), chars) in labels {
        let w = chars as i32 * POINT_LABEL_CHAR_PX;
        let h = POINT_LABEL_HEIGHT_PX;
        let mut candidates = Vec::new();
        for step in 0..8 {
            let up = py - h - 2 - step * h;
            let down = py + 2 + step * h;
            for y in [up, down] {
                candidates.push((px + 7, y));
                candidates.push((px - 7 - w, y));
            }
        }
        let fits = |&(x, y): &(i32, i32)| {
            let b = (x, x + w, y, y + h);
            b.0 >= frame.0
                && b.1 <= frame.1
                && b.2 >= frame.2
                && b.3 <= frame.3
                && placed.iter().all(|p| !overlaps(b, *p))
                && markers
                    .iter()
                    .all(|&(mx, my)| !overlaps(b, (mx - 5, mx + 5, my - 5, my + 5)))
        };
        let at = candidates
            .iter()
            .copied()
            .find(fits)
            .unwrap_or(*candidates.last().expect("candidates"));
        placed.push((at.0, at.0 + w, at.1, at.1 + h));
        corners.push(at);
    }
    corners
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
            "{} (initial peak {}{} clipped)",
            panel.title,
            crate::numfmt::sig(extreme, 3),
            axis_unit(&panel.y_label).map_or(String::new(), |u| format!(" {u}"))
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
        .x_labels(axis_label_count(xs.0, xs.1))
        .y_labels(axis_label_count(ys.0, ys.1))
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
    // Point labels are placed once every marker is known, so that none covers another.
    let mut markers_px: Vec<(i32, i32)> = Vec::new();
    let mut labelled: Vec<((i32, i32), String, RGBColor)> = Vec::new();
    for (k, (label, points, markers, labels)) in series.into_iter().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        let style = ShapeStyle::from(&color).stroke_width(2);
        let points: Vec<(f64, f64)> = points.iter().map(clamp).collect();
        if markers {
            chart
                .draw_series(points.iter().map(|p| Circle::new(*p, 4, style)))
                .expect("markers");
            markers_px.extend(points.iter().map(|p| chart.backend_coord(p)));
            labelled.extend(
                points
                    .iter()
                    .zip(&labels)
                    .map(|(p, l)| (chart.backend_coord(p), l.trim().to_string(), color)),
            );
        } else {
            chart
                .draw_series(LineSeries::new(points, style))
                .expect("line");
        }
        entries.push((label, style, markers));
    }
    let frame = chart.plotting_area().get_pixel_range();
    let base = area.get_base_pixel();
    let corners = place_point_labels(
        &labelled
            .iter()
            .map(|(p, t, _)| (*p, t.chars().count()))
            .collect::<Vec<_>>(),
        &markers_px,
        (frame.0.start, frame.0.end, frame.1.start, frame.1.end),
    );
    for (at, (p, text, color)) in corners.into_iter().zip(&labelled) {
        // A label moved away from its marker is tied to it by a thin line.
        let w = text.chars().count() as i32 * POINT_LABEL_CHAR_PX;
        let end = (
            if at.0 >= p.0 { at.0 } else { at.0 + w },
            at.1 + POINT_LABEL_HEIGHT_PX / 2,
        );
        if (end.1 - p.1).abs() > POINT_LABEL_HEIGHT_PX + 4 {
            area.draw(&PathElement::new(
                vec![
                    (p.0 - base.0, p.1 - base.1),
                    (end.0 - base.0, end.1 - base.1),
                ],
                ShapeStyle::from(&color.mix(0.6)).stroke_width(1),
            ))
            .expect("leader line");
        }
        area.draw(&Text::new(
            text.clone(),
            (at.0 - base.0, at.1 - base.1),
            ("sans-serif", POINT_LABEL_PX).into_font().color(color),
        ))
        .expect("point label");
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
    fn a_clipped_peak_is_given_with_the_axis_unit() {
        assert_eq!(axis_unit("a [km/s²]"), Some("km/s²"));
        assert_eq!(axis_unit("P_tot/P0 [-]"), None);
        assert_eq!(axis_unit("no unit"), None);
    }

    #[test]
    fn every_axis_asks_for_at_least_three_ticks() {
        // The work-precision figure's error axis: at 6 labels, ticks every 5 (two of them).
        assert_eq!(tick_count(-14.2, -1.3, 6), 2);
        let n = axis_label_count(-14.2, -1.3);
        assert!(tick_count(-14.2, -1.3, n) >= 3, "{n}");
        // Ordinary ranges keep 6.
        for (lo, hi) in [
            (0.0, 1.0),
            (-4.2, 4.8),
            (0.0, 0.6),
            (-150.0, 170.0),
            (0.0, 15.5),
        ] {
            assert_eq!(axis_label_count(lo, hi), 6, "{lo}..{hi}");
            assert!(tick_count(lo, hi, 6) >= 3, "{lo}..{hi}");
        }
    }

    #[test]
    fn point_labels_are_placed_apart() {
        // Five markers in a tight cluster, as the exact scheme's runs are.
        let markers: Vec<(i32, i32)> = (0..5).map(|k| (200 + 3 * k, 300 + 2 * k)).collect();
        let labels: Vec<((i32, i32), usize)> = markers.iter().map(|&m| (m, 14)).collect();
        let at = place_point_labels(&labels, &markers, (0, 560, 0, 420));
        let boxes: Vec<(i32, i32, i32, i32)> = at
            .iter()
            .map(|&(x, y)| {
                (
                    x,
                    x + 14 * POINT_LABEL_CHAR_PX,
                    y,
                    y + POINT_LABEL_HEIGHT_PX,
                )
            })
            .collect();
        for (i, a) in boxes.iter().enumerate() {
            for b in &boxes[i + 1..] {
                assert!(
                    !(a.0 < b.1 && b.0 < a.1 && a.2 < b.3 && b.2 < a.3),
                    "{a:?} and {b:?} overlap"
                );
            }
            assert!(a.0 >= 0 && a.1 <= 560 && a.2 >= 0 && a.3 <= 420, "{a:?}");
        }
    }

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
