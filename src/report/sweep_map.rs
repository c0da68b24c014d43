//! `sweep.svg`: the charge–standoff map of a [`crate::sweep`] run, log axes (standoff across,
//! charge mass up), iso-lines of w_max/h (0.5, the linear theory's limit, in bold) by marching
//! squares on log10(w_max/h), iso-lines of the shock factor √C/R (straight in log–log), and the
//! points outside the model's validity shaded by the bound they fail (large deflection,
//! cavitation, the far field; overlaid where several fail). Plain SVG text, deterministic.

use crate::numfmt::sig;
use crate::report::svg::tick_label;
use crate::sweep::SweepPoint;
use std::fmt::Write;

const WIDTH: f64 = 820.0;
const HEIGHT: f64 = 580.0;
const LEFT: f64 = 80.0;
const RIGHT: f64 = 230.0;
const TOP: f64 = 50.0;
const BOTTOM: f64 = 60.0;
/// Iso-levels of w_max/h drawn when inside the data.
const DEFLECTION_LEVELS: [f64; 10] = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0];
/// The shade of a point whose w_max/h exceeds the linear limit (Sec. 5.1): orange hatching
/// rising to the right, so that the iso-lines and marks under it stay readable and an overlap
/// with another bound's hatching is a cross-hatch.
const LARGE_DEFLECTION_SHADE: &str = "fill=\"url(#hatch-deflection)\"";
/// The paper's region boundaries τ/T0 = 0.57 and 2.1 on a map with `solver.approach`.
const REGION_STYLE: &str = "stroke=\"#2e7d32\" stroke-width=\"2\" stroke-dasharray=\"9,3,2,3\"";
/// The shade of a point below τ/T0 = 2.1, where cavitation matters (Sec. 5.2.2): blue hatching
/// falling to the right.
const CAVITATION_SHADE: &str = "fill=\"url(#hatch-cavitation)\"";
/// The hatch patterns of the shades (and a light tint under each, so that a cell reads as
/// shaded at a glance).
const HATCH_PATTERNS: &str = "<defs>\n<pattern id=\"hatch-deflection\" patternUnits=\"userSpaceOnUse\" width=\"7\" height=\"7\" patternTransform=\"rotate(45)\"><rect width=\"7\" height=\"7\" fill=\"#ef6c00\" fill-opacity=\"0.08\"/><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"7\" stroke=\"#ef6c00\" stroke-width=\"2\" stroke-opacity=\"0.55\"/></pattern>\n<pattern id=\"hatch-cavitation\" patternUnits=\"userSpaceOnUse\" width=\"7\" height=\"7\" patternTransform=\"rotate(-45)\"><rect width=\"7\" height=\"7\" fill=\"#3949ab\" fill-opacity=\"0.08\"/><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"7\" stroke=\"#3949ab\" stroke-width=\"2\" stroke-opacity=\"0.55\"/></pattern>\n</defs>\n";
/// The legend's swatch of a point failing both bounds: the two hatchings overlaid (drawn by the
/// legend as two rectangles).
const BOTH_SHADES: &str = "fill=\"url(#hatch-deflection)\" both";
/// The shade of a point outside the far field of the plane-wave load (Sec. 2, Eq. (2)).
const FAR_FIELD_SHADE: &str = "fill=\"#616161\" fill-opacity=\"0.35\"";
/// The failure boundary (failure ratio = 1) and the cross on a failing point.
const FAILURE_STYLE: &str = "stroke=\"#6a1b9a\" stroke-width=\"3\"";
const FAILED_POINT_STYLE: &str = "stroke=\"#6a1b9a\" stroke-width=\"1.2\"";
/// Iso-levels of the shock factor \[kg^½/m\].
const SHOCK_FACTOR_LEVELS: [f64; 9] = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0];

/// Log-scaled map of a value range onto a pixel span.
struct LogAxis {
    lo: f64,
    hi: f64,
    from_px: f64,
    to_px: f64,
}

impl LogAxis {
    fn px(&self, v: f64) -> f64 {
        let f = if self.hi > self.lo {
            (v / self.lo).ln() / (self.hi / self.lo).ln()
        } else {
            0.5
        };
        self.from_px + f * (self.to_px - self.from_px)
    }

    /// Tick values 1, 2, 5 × 10^k inside the range.
    fn ticks(&self) -> Vec<f64> {
        let (a, b) = (
            self.lo.log10().floor() as i32,
            self.hi.log10().ceil() as i32,
        );
        (a..=b)
            .flat_map(|k| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(k)))
            .filter(|v| *v >= self.lo * (1.0 - 1e-9) && *v <= self.hi * (1.0 + 1e-9))
            .collect()
    }
}

/// Segments of the iso-line log10(field) = log10(level) over a grid of (x, y) pixel positions,
/// by marching squares with linear interpolation on each cell edge.
fn iso_segments(
    xs: &[f64],
    ys: &[f64],
    field: &dyn Fn(usize, usize) -> f64,
    level: f64,
) -> Vec<[(f64, f64); 2]> {
    let l = level.log10();
    let g = |i: usize, j: usize| field(i, j).log10() - l;
    let mut out = Vec::new();
    for i in 0..ys.len().saturating_sub(1) {
        for j in 0..xs.len().saturating_sub(1) {
            // Corners counter-clockwise: (i, j), (i, j+1), (i+1, j+1), (i+1, j).
            let c = [(i, j), (i, j + 1), (i + 1, j + 1), (i + 1, j)];
            let mut hits = Vec::new();
            for e in 0..4 {
                let (p, q) = (c[e], c[(e + 1) % 4]);
                let (a, b) = (g(p.0, p.1), g(q.0, q.1));
                if !(a.is_finite() && b.is_finite()) || (a < 0.0) == (b < 0.0) {
                    continue;
                }
                let t = a / (a - b);
                let (x0, y0, x1, y1) = (xs[p.1], ys[p.0], xs[q.1], ys[q.0]);
                hits.push((x0 + t * (x1 - x0), y0 + t * (y1 - y0)));
            }
            for pair in hits.chunks_exact(2) {
                out.push([pair[0], pair[1]]);
            }
        }
    }
    out
}

fn polyline(points: &[(f64, f64)], style: &str) -> String {
    let mut d = String::new();
    for (k, (x, y)) in points.iter().enumerate() {
        let _ = write!(d, "{}{x:.1},{y:.1}", if k == 0 { "M" } else { " L" });
    }
    format!("<path d=\"{d}\" fill=\"none\" {style}/>\n")
}

fn text(x: f64, y: f64, anchor: &str, size: u32, body: &str) -> String {
    format!(
        "<text x=\"{x:.1}\" y=\"{y:.1}\" text-anchor=\"{anchor}\" font-family=\"sans-serif\" font-size=\"{size}\">{body}</text>\n"
    )
}

/// A label inside the plot, on a white halo (a stroke painted under the glyphs), so that it
/// stays legible where it sits on an iso-line, a mark or a hatching.
fn label(x: f64, y: f64, size: u32, body: &str) -> String {
    format!(
        "<text x=\"{x:.1}\" y=\"{y:.1}\" text-anchor=\"start\" font-family=\"sans-serif\" font-size=\"{size}\" stroke=\"white\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\">{body}</text>\n"
    )
}

/// The plot frame of the map, (left, right, top, bottom) \[px\].
pub fn plot_frame() -> (f64, f64, f64, f64) {
    (LEFT, WIDTH - RIGHT, TOP, HEIGHT - BOTTOM)
}

/// Where a start-anchored label of `body` at font `size`, wanted at (x, baseline y), goes so that
/// its box lies inside `frame` (a digit of sans-serif is 0.64 em wide; 0.65 em is assumed).
fn inside_frame(x: f64, y: f64, body: &str, size: u32, frame: (f64, f64, f64, f64)) -> (f64, f64) {
    let width = body.chars().count() as f64 * 0.65 * size as f64;
    let height = size as f64;
    (
        x.min(frame.1 - 2.0 - width).max(frame.0 + 2.0),
        y.max(frame.2 + height + 1.0).min(frame.3 - 3.0),
    )
}

/// The labels of a map's lines, placed one by one where they overlap no label placed before
/// and no failing point's cross: each line offers candidate positions along itself (then each
/// moved by one or two label heights), the first free one is taken (the first if none is).
struct Labels {
    /// Boxes taken: (left, top, right, bottom) \[px\].
    taken: Vec<(f64, f64, f64, f64)>,
}

impl Labels {
    /// The box of a start-anchored label of `body` at font `size` with its baseline at `y`.
    fn bounds(x: f64, y: f64, body: &str, size: u32) -> (f64, f64, f64, f64) {
        let width = body.chars().count() as f64 * 0.65 * size as f64;
        (x - 1.0, y - size as f64 - 1.0, x + width + 1.0, y + 3.0)
    }

    fn free(&self, b: (f64, f64, f64, f64)) -> bool {
        self.taken
            .iter()
            .all(|t| b.2 <= t.0 || b.0 >= t.2 || b.3 <= t.1 || b.1 >= t.3)
    }

    /// Place `body` at the first free candidate (x, baseline y), each kept inside the frame.
    fn place(&mut self, candidates: &[(f64, f64)], body: &str, size: u32) -> (f64, f64) {
        // Each candidate, then each moved up or down by one and two label heights.
        let step = size as f64 + 3.0;
        let inside: Vec<(f64, f64)> = [0.0, -step, step, -2.0 * step, 2.0 * step]
            .iter()
            .flat_map(|dy| candidates.iter().map(move |&(x, y)| (x, y + dy)))
            .map(|(x, y)| inside_frame(x, y, body, size, plot_frame()))
            .collect();
        let at = inside
            .iter()
            .copied()
            .find(|&(x, y)| self.free(Self::bounds(x, y, body, size)))
            .unwrap_or(inside[0]);
        self.taken.push(Self::bounds(at.0, at.1, body, size));
        at
    }
}

/// Where an iso-line's label may sit, in order of preference: beside the midpoints of its
/// segments at 1/2, 1/3, 2/3, 1/6, 5/6 of the line and at its two ends.
fn along(segments: &[[(f64, f64); 2]]) -> Vec<(f64, f64)> {
    let n = segments.len();
    [n / 2, n / 3, 2 * n / 3, n / 6, 5 * n / 6, 0, n - 1]
        .iter()
        .map(|&k| segments[k.min(n - 1)])
        .map(|[(ax, ay), (bx, by)]| ((ax + bx) / 2.0 + 3.0, (ay + by) / 2.0 - 3.0))
        .collect()
}

/// The map of `points` (charge-major, as [`crate::sweep::run`] returns them) over the grid
/// `charges` × `standoffs`; with a stress verdict (`failure`, what failing means) the failure
/// boundary, the iso-line of the failure ratio at 1, and the failing points hatched.
pub fn sweep_svg(
    points: &[SweepPoint],
    charges: &[f64],
    standoffs: &[f64],
    title: &str,
    failure: Option<&str>,
) -> String {
    let x = LogAxis {
        lo: standoffs[0],
        hi: *standoffs.last().unwrap_or(&standoffs[0]),
        from_px: LEFT,
        to_px: WIDTH - RIGHT,
    };
    let y = LogAxis {
        lo: charges[0],
        hi: *charges.last().unwrap_or(&charges[0]),
        from_px: HEIGHT - BOTTOM,
        to_px: TOP,
    };
    let at = |i: usize, j: usize| &points[i * standoffs.len() + j];
    let xs: Vec<f64> = standoffs.iter().map(|&r| x.px(r)).collect();
    let ys: Vec<f64> = charges.iter().map(|&c| y.px(c)).collect();
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{HEIGHT}\" viewBox=\"0 0 {WIDTH} {HEIGHT}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    s.push_str(HATCH_PATTERNS);
    s.push_str(&text(
        WIDTH / 2.0 - RIGHT / 2.0 + LEFT / 2.0,
        28.0,
        "middle",
        15,
        title,
    ));
    // Points outside the model's validity: a shaded cell around each.
    let half = |v: &[f64], k: usize| {
        let lo = if k == 0 {
            v[0]
        } else {
            0.5 * (v[k - 1] + v[k])
        };
        let hi = if k + 1 == v.len() {
            v[k]
        } else {
            0.5 * (v[k] + v[k + 1])
        };
        (lo.min(hi), lo.max(hi))
    };
    // Each failed bound its own shade (both: the two overlaid), so the map says why.
    for i in 0..charges.len() {
        for j in 0..standoffs.len() {
            let Some(reason) = at(i, j).invalid_reason else {
                continue;
            };
            let ((x0, x1), (y0, y1)) = (half(&xs, j), half(&ys, i));
            for (fails, fill) in [
                (reason.outside_region(), CAVITATION_SHADE),
                (reason.large_deflection(), LARGE_DEFLECTION_SHADE),
                (reason.far_field(), FAR_FIELD_SHADE),
            ] {
                if fails {
                    let _ = writeln!(
                        s,
                        "<rect x=\"{x0:.1}\" y=\"{y0:.1}\" width=\"{:.1}\" height=\"{:.1}\" {fill}/>",
                        (x1 - x0).max(1.0),
                        (y1 - y0).max(1.0)
                    );
                }
            }
        }
    }
    // Frame, ticks and labels.
    let (px0, px1, py0, py1) = (x.from_px, x.to_px, y.to_px, y.from_px);
    let _ = writeln!(
        s,
        "<rect x=\"{px0}\" y=\"{py0}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>",
        px1 - px0,
        py1 - py0
    );
    for v in x.ticks() {
        let p = x.px(v);
        let _ = writeln!(
            s,
            "<line x1=\"{p:.1}\" y1=\"{py1}\" x2=\"{p:.1}\" y2=\"{:.1}\" stroke=\"black\"/>",
            py1 + 5.0
        );
        s.push_str(&text(p, py1 + 20.0, "middle", 12, &tick_label(v)));
    }
    for v in y.ticks() {
        let p = y.px(v);
        let _ = writeln!(
            s,
            "<line x1=\"{:.1}\" y1=\"{p:.1}\" x2=\"{px0}\" y2=\"{p:.1}\" stroke=\"black\"/>",
            px0 - 5.0
        );
        s.push_str(&text(px0 - 8.0, p + 4.0, "end", 12, &tick_label(v)));
    }
    s.push_str(&text(
        (px0 + px1) / 2.0,
        HEIGHT - 18.0,
        "middle",
        13,
        "standoff R [m]",
    ));
    let _ = writeln!(
        s,
        "<text x=\"20\" y=\"{:.1}\" transform=\"rotate(-90 20 {:.1})\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"13\">TNT charge mass C [kg]</text>",
        (py0 + py1) / 2.0,
        (py0 + py1) / 2.0
    );
    // The failing points' crosses are obstacles of the labels.
    let mut labels = Labels { taken: Vec::new() };
    if failure.is_some() {
        for (i, &cy) in ys.iter().enumerate() {
            for (j, &cx) in xs.iter().enumerate() {
                if at(i, j).stress.is_some_and(|st| st.fails) {
                    labels.taken.push((cx - 4.0, cy - 4.0, cx + 4.0, cy + 4.0));
                }
            }
        }
    }
    // Shock-factor iso-lines: C = (SF·R)², straight in log–log; sampled and clipped.
    for sf in SHOCK_FACTOR_LEVELS {
        let line: Vec<(f64, f64)> = (0..=200)
            .map(|k| x.lo * (x.hi / x.lo).powf(k as f64 / 200.0))
            .map(|r| (r, (sf * r).powi(2)))
            .filter(|(_, c)| *c >= y.lo && *c <= y.hi)
            .map(|(r, c)| (x.px(r), y.px(c)))
            .collect();
        if line.len() >= 2 {
            s.push_str(&polyline(
                &line,
                "stroke=\"#1565c0\" stroke-width=\"1\" stroke-dasharray=\"5,4\"",
            ));
            let label = format!("S.F. {}", sig(sf, 2));
            let candidates: Vec<(f64, f64)> = [5, 4, 3, 2, 1, 6]
                .iter()
                .map(|k| line[(line.len() * k / 7).min(line.len() - 1)])
                .map(|(x, y)| (x + 3.0, y - 3.0))
                .collect();
            let (lx, ly) = labels.place(&candidates, &label, 10);
            s.push_str(&self::label(lx, ly, 10, &label));
        }
    }
    // w_max/h iso-lines.
    let ratio = |i: usize, j: usize| at(i, j).w_max_over_h;
    for level in DEFLECTION_LEVELS {
        let segments = iso_segments(&xs, &ys, &ratio, level);
        if segments.is_empty() {
            continue;
        }
        let style = if level == crate::model::plate::SMALL_DEFLECTION_LIMIT {
            "stroke=\"#c62828\" stroke-width=\"2.5\""
        } else {
            "stroke=\"black\" stroke-width=\"1\""
        };
        for seg in &segments {
            s.push_str(&polyline(seg, style));
        }
        let label = sig(level, 2);
        let (lx, ly) = labels.place(&along(&segments), &label, 11);
        s.push_str(&self::label(lx, ly, 11, &label));
    }
    // With solver.approach, the paper's two regions (Sec. 5.2.2): the τ/T0 iso-lines at 0.57
    // and 2.1, each labelled with the models on its two sides.
    let approach = points.iter().any(|p| p.answered_by.is_some());
    let mut region_drawn = false;
    if approach {
        let tau = |i: usize, j: usize| at(i, j).tau_over_t0;
        for (level, name) in [
            (
                crate::model::two_step::TWO_STEP_MAX_DECAY_OVER_T0,
                "two-step | band",
            ),
            (crate::model::plate::MIN_DECAY_OVER_T0, "band | DAA1"),
        ] {
            let segments = iso_segments(&xs, &ys, &tau, level);
            if segments.is_empty() {
                continue;
            }
            region_drawn = true;
            for seg in &segments {
                s.push_str(&polyline(seg, REGION_STYLE));
            }
            let (lx, ly) = labels.place(&along(&segments), name, 10);
            s.push_str(&self::label(lx, ly, 10, name));
        }
    }
    // The failure boundary: the failure ratio's iso-line at 1, and a cross on each failing point.
    if failure.is_some() {
        let ratio = |i: usize, j: usize| at(i, j).stress.map_or(f64::NAN, |st| st.failure_ratio);
        for seg in iso_segments(&xs, &ys, &ratio, 1.0) {
            s.push_str(&polyline(&seg, FAILURE_STYLE));
        }
        for (i, &cy) in ys.iter().enumerate() {
            for (j, &cx) in xs.iter().enumerate() {
                if at(i, j).stress.is_some_and(|st| st.fails) {
                    s.push_str(&polyline(
                        &[(cx - 3.0, cy - 3.0), (cx + 3.0, cy + 3.0)],
                        FAILED_POINT_STYLE,
                    ));
                    s.push_str(&polyline(
                        &[(cx - 3.0, cy + 3.0), (cx + 3.0, cy - 3.0)],
                        FAILED_POINT_STYLE,
                    ));
                }
            }
        }
    }
    // Legend: a large-deflection map shades its own deflection bound, the moderate rotations.
    let large_deflection = points.iter().any(|p| p.largest_slope_rad.is_some());
    let lx = px1 + 16.0;
    // (line style or area fill, label)
    let failure_entries = failure.map(|what| {
        [
            (
                FAILURE_STYLE,
                format!("failure: {}", what.replace('≥', "=")),
            ),
            (FAILED_POINT_STYLE, "× a point that fails".to_string()),
        ]
    });
    let mut entries: Vec<(&str, String)> = [
        (
            "stroke=\"#c62828\" stroke-width=\"2.5\"",
            "w_max/h = 0.5 (linear limit)",
        ),
        ("stroke=\"black\" stroke-width=\"1\"", "w_max/h iso-lines"),
        (
            "stroke=\"#1565c0\" stroke-width=\"1\" stroke-dasharray=\"5,4\"",
            "shock factor √C/R [kg^½/m]",
        ),
        (
            LARGE_DEFLECTION_SHADE,
            if large_deflection {
                "invalid: |∇w| &gt; 0.25 rad"
            } else {
                "invalid: w_max/h &gt; 0.5"
            },
        ),
        (
            CAVITATION_SHADE,
            if approach {
                "invalid: τ/T0 off its region"
            } else {
                "invalid: τ/T0 &lt; 2.1"
            },
        ),
    ]
    .into_iter()
    .map(|(style, label)| (style, label.to_string()))
    .collect();
    if region_drawn {
        entries.push((REGION_STYLE, "regions: τ/T0 = 0.57 | 2.1".to_string()));
    }
    // Where both bounds fail the two hatchings cross: an entry of its own, where a point has it.
    if points.iter().any(|p| {
        p.invalid_reason
            .is_some_and(|r| r.large_deflection() && r.outside_region())
    }) {
        entries.push((BOTH_SHADES, "invalid: both (cross-hatched)".to_string()));
    }
    // The far-field entry only where a point needs it (the maps of the paper's plate have none).
    if points
        .iter()
        .any(|p| p.invalid_reason.is_some_and(|r| r.far_field()))
    {
        entries.push((FAR_FIELD_SHADE, "invalid: near field".to_string()));
    }
    entries.extend(failure_entries.into_iter().flatten());
    for (k, (style, label)) in entries.iter().enumerate() {
        let ly = py0 + 14.0 + 22.0 * k as f64;
        if *style == BOTH_SHADES {
            for fill in [LARGE_DEFLECTION_SHADE, CAVITATION_SHADE] {
                let _ = writeln!(
                    s,
                    "<rect x=\"{lx}\" y=\"{:.1}\" width=\"24\" height=\"12\" {fill}/>",
                    ly - 6.0
                );
            }
        } else if style.starts_with("fill=") {
            let _ = writeln!(
                s,
                "<rect x=\"{lx}\" y=\"{:.1}\" width=\"24\" height=\"12\" {style}/>",
                ly - 6.0
            );
        } else {
            s.push_str(&polyline(&[(lx, ly), (lx + 24.0, ly)], style));
        }
        s.push_str(&text(lx + 30.0, ly + 4.0, "start", 11, label));
    }
    s.push_str(&text(
        lx,
        py0 + 14.0 + 22.0 * entries.len() as f64,
        "start",
        10,
        "T0 = 1/(4 f0), f0 in air",
    ));
    s.push_str("</svg>\n");
    s
}
