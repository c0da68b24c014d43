//! Digitized figure curves: a WebPlotDigitizer CSV export plus its calibration sidecar (see
//! `reference/digitized/README.md`), loaded in SI units with the size of one pixel, which sets
//! the digitization part of every tolerance against it. Absurd calibrations and points off the
//! calibrated axes are input errors, never a pass.

use super::curves::Curve;
use crate::error::InputError;
use crate::reference::ReferenceTable;
use serde::Deserialize;
use std::path::Path;

/// Calibration sidecar of a digitized curve (see `reference/digitized/README.md`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    pub figure: String,
    pub curve: String,
    pub x_column: String,
    pub y_column: String,
    pub x_unit_to_si: f64,
    pub y_unit_to_si: f64,
    pub image_width_px: f64,
    pub image_height_px: f64,
    pub x_axis_min: f64,
    pub x_axis_max: f64,
    pub y_axis_min: f64,
    pub y_axis_max: f64,
    pub plot_width_px: f64,
    pub plot_height_px: f64,
}

/// Pixels of digitization uncertainty in each direction (click and line-width error).
pub const DIGITIZATION_PX: f64 = 2.0;

/// Largest pixel of a calibration against the digitized curve's own size: a figure's curve
/// spans tens of pixels at least, so one pixel is at most a tenth of it.
const MAX_PIXEL_OF_CURVE: f64 = 0.1;

/// A loaded, calibrated digitized curve in SI units, with its one-pixel sizes.
#[derive(Debug, Clone)]
pub struct DigitizedCurve {
    pub curve: Curve,
    pub x_pixel_si: f64,
    pub y_pixel_si: f64,
}

fn field_err(file: &Path, field: &str, value: impl ToString, expected: &str) -> InputError {
    InputError::Field {
        file: file.to_path_buf(),
        field: field.into(),
        value: value.to_string(),
        expected: expected.into(),
    }
}

/// Load `stem.csv` + `stem.toml`; Ok(None) when the CSV is absent.
pub fn load_digitized(dir: &Path, stem: &str) -> Result<Option<DigitizedCurve>, InputError> {
    let csv_path = dir.join(format!("{stem}.csv"));
    if !csv_path.is_file() {
        return Ok(None);
    }
    let toml_path = dir.join(format!("{stem}.toml"));
    let text = crate::files::input::read_text(&toml_path, 1 << 16).map_err(|e| match e {
        InputError::Unreadable { file, reason } => InputError::Unreadable {
            file,
            reason: format!("{reason}: a digitized curve needs its calibration sidecar (see reference/digitized/README.md)"),
        },
        other => other,
    })?;
    let cal: Calibration = toml::from_str(&text).map_err(|e| InputError::Malformed {
        file: toml_path.clone(),
        message: e.to_string().trim_end().replace('\n', " "),
    })?;
    for (field, v) in [
        ("x_axis_min", cal.x_axis_min),
        ("x_axis_max", cal.x_axis_max),
        ("y_axis_min", cal.y_axis_min),
        ("y_axis_max", cal.y_axis_max),
    ] {
        if !(v.is_finite() && v.abs() < 1e12) {
            return Err(field_err(
                &toml_path,
                field,
                v,
                "a finite axis value below 1e12 in magnitude",
            ));
        }
    }
    for (field, v) in [
        ("x_unit_to_si", cal.x_unit_to_si),
        ("y_unit_to_si", cal.y_unit_to_si),
    ] {
        if !(v.is_finite() && (1e-12..=1e12).contains(&v)) {
            return Err(field_err(
                &toml_path,
                field,
                v,
                "a unit factor from 1e-12 to 1e12",
            ));
        }
    }
    for (field, v, image) in [
        ("plot_width_px", cal.plot_width_px, cal.image_width_px),
        ("plot_height_px", cal.plot_height_px, cal.image_height_px),
    ] {
        if !(image.is_finite() && (1.0..=1e5).contains(&image)) {
            return Err(field_err(
                &toml_path,
                if field == "plot_width_px" {
                    "image_width_px"
                } else {
                    "image_height_px"
                },
                image,
                "an image size from 1 to 100000 px",
            ));
        }
        // A plot narrower than 50 px would make one pixel of digitization a large tolerance.
        if !(v.is_finite() && v >= 50.0 && v <= image) {
            return Err(field_err(
                &toml_path,
                field,
                v,
                &format!("a plot size from 50 px to the image size ({image} px)"),
            ));
        }
    }
    if cal.x_axis_max.partial_cmp(&cal.x_axis_min) != Some(std::cmp::Ordering::Greater) {
        return Err(field_err(
            &toml_path,
            "x_axis_max",
            cal.x_axis_max,
            "a value above x_axis_min",
        ));
    }
    if cal.y_axis_max.partial_cmp(&cal.y_axis_min) != Some(std::cmp::Ordering::Greater) {
        return Err(field_err(
            &toml_path,
            "y_axis_max",
            cal.y_axis_max,
            "a value above y_axis_min",
        ));
    }
    let table = ReferenceTable::load(&csv_path)?;
    // A digitized point lies on the calibrated plot: within the axis range, with 5 % of margin
    // for a curve drawn on the frame.
    let inside = |v: f64, lo: f64, hi: f64| {
        let margin = 0.05 * (hi - lo);
        v >= lo - margin && v <= hi + margin
    };
    let (mut t, mut y) = (Vec::new(), Vec::new());
    for i in 0..table.rows.len() {
        let raw_x = table.number(i, &cal.x_column)?;
        let raw_y = table.number(i, &cal.y_column)?;
        for (column, raw, lo, hi) in [
            (&cal.x_column, raw_x, cal.x_axis_min, cal.x_axis_max),
            (&cal.y_column, raw_y, cal.y_axis_min, cal.y_axis_max),
        ] {
            if !inside(raw, lo, hi) {
                return Err(InputError::Cell {
                    file: csv_path.clone(),
                    line: table.rows[i].0,
                    column: column.clone(),
                    value: table.text(i, column)?.into(),
                    expected: format!(
                        "a value on the calibrated axis, from {lo} to {hi} (±5 %), as {} states",
                        toml_path.display()
                    ),
                });
            }
        }
        let x = raw_x * cal.x_unit_to_si;
        if let Some(&prev) = t.last()
            && x <= prev
        {
            return Err(InputError::Cell {
                file: csv_path.clone(),
                line: table.rows[i].0,
                column: cal.x_column.clone(),
                value: table.text(i, &cal.x_column)?.into(),
                expected: "a value above the previous row's (x strictly increasing, no duplicates)"
                    .into(),
            });
        }
        t.push(x);
        y.push(raw_y * cal.y_unit_to_si);
    }
    if t.len() < 2 {
        return Err(InputError::Malformed {
            file: csv_path,
            message: "a digitized curve needs at least two points".into(),
        });
    }
    let x_pixel_si = (cal.x_axis_max - cal.x_axis_min) / cal.plot_width_px * cal.x_unit_to_si;
    let y_pixel_si = (cal.y_axis_max - cal.y_axis_min) / cal.plot_height_px * cal.y_unit_to_si;
    // One pixel sets the digitization tolerance, so it must be small against the curve itself:
    // an axis of ±1e11 mm over 50 px would let a curve 1000× off pass. The curve's own size is
    // its span, or its largest magnitude for a nearly flat curve.
    for (field, pixel, values) in [
        ("y_axis_max", y_pixel_si, &y),
        ("x_axis_max", x_pixel_si, &t),
    ] {
        let (lo, hi) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(*v), b.max(*v))
            });
        let size = (hi - lo).max(lo.abs().max(hi.abs()));
        if pixel > MAX_PIXEL_OF_CURVE * size {
            return Err(InputError::Malformed {
                file: toml_path.clone(),
                message: format!(
                    "the calibration makes one pixel {pixel:.3e} (SI), more than {MAX_PIXEL_OF_CURVE} of the digitized curve's own size {size:.3e}: the axis range (x_axis_min … {field}) is not that of the plotted figure; check the axis values and units"
                ),
            });
        }
    }
    Ok(Some(DigitizedCurve {
        curve: Curve::new(t, y),
        x_pixel_si,
        y_pixel_si,
    }))
}
