//! Figures as data: panels of series, each a labelled list of points. `src/report/svg.rs` draws them.

use crate::simulate::{History, Sample};

/// One curve of a panel.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Draw markers instead of a line (reference points, sweeps).
    pub markers: bool,
    /// A label beside each marker (e.g. the time step of a work-precision point); empty: none.
    pub point_labels: Vec<String>,
}

/// One plot.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
}

/// A figure of a case: its file name under `figures/`, its caption, its panels in a grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub file_name: String,
    pub caption: String,
    pub panels: Vec<Panel>,
    pub columns: usize,
}

impl Figure {
    pub fn new(file_name: &str, caption: &str, panels: Vec<Panel>, columns: usize) -> Figure {
        Figure {
            file_name: file_name.into(),
            caption: caption.into(),
            panels,
            columns,
        }
    }
}

/// A plotted series from a history: x in ms, y by `f`.
pub fn history_series(label: &str, h: &History, f: impl Fn(&Sample) -> f64) -> Series {
    Series {
        label: label.into(),
        points: h.samples.iter().map(|s| (s.t_s * 1e3, f(s))).collect(),
        markers: false,
        point_labels: Vec::new(),
    }
}
