//! Interpretations: where the paper is ambiguous or possibly misprinted, each alternative reading
//! scored against the paper's own printed numbers, and a gate that fails when the evidence stops
//! supporting the reading the model uses.

use super::compare::{Check, CheckList, Kind, Relation, Tolerance};

/// One evaluated alternative reading of an ambiguous passage.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadingScore {
    pub label: String,
    /// Root-mean-square relative error against the paper's printed values.
    pub rms_rel_error: f64,
    pub max_rel_error: f64,
}

impl ReadingScore {
    /// Score a reading by its relative errors.
    pub fn new(label: &str, rel_errors: &[f64]) -> ReadingScore {
        let (rms, max) = rms_and_max(rel_errors);
        ReadingScore {
            label: label.into(),
            rms_rel_error: rms,
            max_rel_error: max,
        }
    }
}

/// An ambiguity, its alternative readings, and which one the evidence supports.
#[derive(Debug, Clone, PartialEq)]
pub struct Interpretation {
    pub question: String,
    pub evidence: String,
    pub readings: Vec<ReadingScore>,
    /// Index of the reading the model gates on (the library default).
    pub gated: usize,
}

impl Interpretation {
    /// Index of the best-supported reading (smallest RMS error).
    pub fn supported(&self) -> usize {
        self.readings
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.rms_rel_error.total_cmp(&b.1.rms_rel_error))
            .map_or(0, |(i, _)| i)
    }

    /// The check that gates the model on this interpretation: the gated reading's error must be
    /// the smallest of all readings (the evidence must support the library default).
    pub fn gate(&self, checks: &mut CheckList, id: &str, name: &str) {
        checks.add(
            Kind::Reproduction,
            format!("interpretation/{id}"),
            Check {
                name: name.into(),
                source: format!("RMS relative error over {}", self.evidence),
                computed: self.readings[self.gated].rms_rel_error,
                reference: self.readings[self.supported()].rms_rel_error,
                unit: "1".into(),
                relation: Relation::AtMost,
                tolerance: Tolerance::absolute(
                    0.0,
                    "the gated reading must have the smallest error of all readings",
                ),
                ..Check::default()
            },
        );
    }
}

/// Root-mean-square and maximum of relative errors.
pub fn rms_and_max(rel_errors: &[f64]) -> (f64, f64) {
    let n = rel_errors.len().max(1) as f64;
    let rms = (rel_errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
    let max = rel_errors.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    (rms, max)
}
