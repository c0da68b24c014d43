//! The one comparator: every check of the harness — tests, CLI and report alike — is decided
//! here, so they can never disagree.
//!
//! A check passes when `|computed − reference| ≤ abs + rel·|reference|` (the absolute part is
//! the zero floor that keeps a zero reference meaningful). One-sided claims ("at most",
//! "at least") use the same allowance on one side only. Each check declares its expected
//! outcome: a pass, or a known discrepancy with its cause and the band its difference must stay
//! in, derived from that cause ([`Band`]). A known discrepancy outside its band is a FAIL (the
//! cause no longer explains the gap: a corrupted reference, a model change), and one that
//! starts passing is flagged just like a failure, so the ledger of causes stays honest.

use super::claims::Claim;
use std::fmt;

/// Allowed deviation with the reason it is what it is.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Tolerance {
    pub abs: f64,
    pub rel: f64,
    pub reason: String,
}

impl Tolerance {
    pub fn new(abs: f64, rel: f64, reason: impl Into<String>) -> Tolerance {
        Tolerance {
            abs,
            rel,
            reason: reason.into(),
        }
    }
    pub fn absolute(abs: f64, reason: impl Into<String>) -> Tolerance {
        Tolerance::new(abs, 0.0, reason)
    }
    pub fn relative(rel: f64, reason: impl Into<String>) -> Tolerance {
        Tolerance::new(0.0, rel, reason)
    }
    /// The allowance for a given reference value.
    pub fn allowance(&self, reference: f64) -> f64 {
        self.abs + self.rel * reference.abs()
    }
}

/// How computed and reference must relate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Relation {
    /// |computed − reference| ≤ allowance.
    #[default]
    Near,
    /// computed ≤ reference + allowance.
    AtMost,
    /// computed ≥ reference − allowance.
    AtLeast,
}

impl Relation {
    pub fn symbol(&self) -> &'static str {
        match self {
            Relation::Near => "≈",
            Relation::AtMost => "≤",
            Relation::AtLeast => "≥",
        }
    }
}

/// What the check is expected to show.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Expected {
    #[default]
    Pass,
    /// The model is known not to meet this reference, for the stated cause, by a difference
    /// that stays in `band`.
    KnownDiscrepancy { cause: String, band: Band },
}

/// The range the difference of a known discrepancy must stay in, derived from its cause: the
/// signed difference computed − reference, relative to |reference| (`relative`) or in the
/// check's unit. Outside it the cause no longer explains the gap and the check is a FAIL.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Band {
    pub lo: f64,
    pub hi: f64,
    pub relative: bool,
    /// How the band follows from the cause.
    pub reason: String,
}

impl Band {
    /// A band on the relative difference (computed − reference)/|reference|.
    pub fn relative(lo: f64, hi: f64, reason: impl Into<String>) -> Band {
        Band {
            lo,
            hi,
            relative: true,
            reason: reason.into(),
        }
    }

    /// A band on the difference computed − reference, in the check's unit.
    pub fn absolute(lo: f64, hi: f64, reason: impl Into<String>) -> Band {
        Band {
            lo,
            hi,
            relative: false,
            reason: reason.into(),
        }
    }

    /// `centre ± half_width` on the relative difference: a measured gap and what its cause
    /// allows around it.
    pub fn relative_around(centre: f64, half_width: f64, reason: impl Into<String>) -> Band {
        Band::relative(centre - half_width, centre + half_width, reason)
    }

    /// The band's measure of a check: its relative or absolute signed difference.
    pub fn measure(&self, computed: f64, reference: f64) -> f64 {
        let d = computed - reference;
        if self.relative {
            d / reference.abs()
        } else {
            d
        }
    }

    /// How far inside the band `measure` sits: min(m − lo, hi − m)/(hi − lo), 0.5 at its
    /// centre, 0 at an edge, negative outside (NaN for a non-finite measure).
    pub fn depth(&self, measure: f64) -> f64 {
        if !measure.is_finite() {
            return f64::NAN;
        }
        let width = self.hi - self.lo;
        let inside = (measure - self.lo).min(self.hi - measure);
        if width > 0.0 && width.is_finite() {
            inside / width
        } else if inside >= 0.0 {
            0.5
        } else {
            -1.0
        }
    }

    /// "[−0.5 %, −0.1 %] of the reference" or "[0.30, 0.90] Hz".
    pub fn describe(&self, unit: &str) -> String {
        use crate::numfmt::sig;
        let bound = |x: f64| {
            if x.is_infinite() {
                if x > 0.0 {
                    "+∞".to_string()
                } else {
                    "−∞".to_string()
                }
            } else if self.relative {
                format!("{} %", sig(100.0 * x, 3))
            } else {
                sig(x, 3)
            }
        };
        if self.relative {
            format!("[{}, {}] of the reference", bound(self.lo), bound(self.hi))
        } else {
            format!("[{}, {}] {unit}", bound(self.lo), bound(self.hi))
        }
    }
}

/// The outcome of one check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Pass,
    KnownDiscrepancy,
    /// Expected to pass, did not.
    Fail,
    /// Declared a known discrepancy, but it now passes: the declaration must be revisited.
    UnexpectedPass,
}

impl Status {
    /// Whether the outcome is the one declared.
    pub fn as_expected(&self) -> bool {
        matches!(self, Status::Pass | Status::KnownDiscrepancy)
    }
    pub fn label(&self) -> &'static str {
        match self {
            Status::Pass => "pass",
            Status::KnownDiscrepancy => "known discrepancy",
            Status::Fail => "FAIL",
            Status::UnexpectedPass => "UNEXPECTED PASS",
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.label())
    }
}

/// What a check measures the model against: the report and `checks.csv` carry it, and tests
/// select checks by it and by their id, never by their free-text names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub enum Kind {
    /// The paper's own evidence: a value its tables, prose or figures print, or one of its
    /// claims (the LS-DYNA/USA values it prints included).
    #[default]
    Reproduction,
    /// Our numerics against an exact solution or an independent computation of the same
    /// equations (the exact integrator, closed forms, limits, convergence, cost counts).
    Verification,
    /// Evidence the paper does not use: published benchmarks, the exact added mass, the exact
    /// acoustics.
    BeyondThePaper,
    /// The paper's printed numbers against each other (a discrepancy column recomputed from
    /// the printed frequencies, I0 from the printed P0 and τ): computed from reference data
    /// alone, so no model change can fail them; counted apart from the model's evidence.
    Audit,
}

impl Kind {
    pub const ALL: [Kind; 4] = [
        Kind::Reproduction,
        Kind::Verification,
        Kind::BeyondThePaper,
        Kind::Audit,
    ];
    /// The label in `checks.csv`.
    pub fn label(&self) -> &'static str {
        match self {
            Kind::Reproduction => "reproduction",
            Kind::Verification => "verification",
            Kind::BeyondThePaper => "beyond_the_paper",
            Kind::Audit => "audit",
        }
    }
    /// The heading in the report.
    pub fn title(&self) -> &'static str {
        match self {
            Kind::Reproduction => "Reproduction (the paper's evidence)",
            Kind::Verification => "Verification (exact and independent solutions)",
            Kind::BeyondThePaper => "Beyond the paper (other published and exact evidence)",
            Kind::Audit => {
                "Audits (the paper's printed numbers against each other: no model change can fail them)"
            }
        }
    }
}

/// A check as a case declares it: one struct literal, with the claim of the paper's prose it
/// tests, if any (the claims ledger is derived from these). Defaults: relation "near",
/// expected to pass, no claim.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Check {
    /// Filled in by [`CheckList::add`].
    pub case: String,
    /// Stable key within the case, `group/item` (e.g. `whitney_pagano/a_h_10`): lower-case
    /// ASCII letters, digits, `_`, `.` and `-`, unique in the case. Filled in by
    /// [`CheckList::add`].
    pub id: String,
    /// Filled in by [`CheckList::add`].
    pub kind: Kind,
    /// Free text for readers.
    pub name: String,
    /// Provenance of the reference value (table/row/column, equation, sentence, exact solution).
    pub source: String,
    pub computed: f64,
    pub reference: f64,
    pub unit: String,
    pub relation: Relation,
    pub tolerance: Tolerance,
    pub expected: Expected,
    /// The claim of the paper's prose this check tests.
    pub claim: Option<Claim>,
}

impl Check {
    /// A one-sided claim of the paper's prose, `computed` ≤ `bound` (unit `unit`), exactly:
    /// the claim states an ordering, not a value with digits.
    pub fn claim_at_most(
        name: impl Into<String>,
        source: impl Into<String>,
        (computed, bound): (f64, f64),
        unit: &str,
        claim: Claim,
    ) -> Check {
        Check {
            name: name.into(),
            source: source.into(),
            computed,
            reference: bound,
            unit: unit.into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(0.0, "one-sided claim"),
            claim: Some(claim),
            ..Check::default()
        }
    }

    /// The reference, unit and tolerance of a check against a printed value: ± half a unit of
    /// its last printed digit, `reason` saying why nothing else enters (or what the digits
    /// resolve). The one helper of the printed-digit checks; the caller adds name, source,
    /// computed value and expected outcome (`Check { …, ..Check::against_printed(…) }`).
    pub fn against_printed(
        printed: &crate::reference::PrintedValue,
        unit: &str,
        reason: impl Into<String>,
    ) -> Check {
        Check {
            reference: printed.value,
            unit: unit.into(),
            tolerance: Tolerance::absolute(printed.half_unit, reason),
            ..Check::default()
        }
    }
}

/// A decided check: the record written to `checks.csv` and the report.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckRecord {
    pub check: Check,
    pub abs_error: f64,
    /// |computed − reference|/|reference|; NaN when the reference is 0.
    pub rel_error: f64,
    pub allowance: f64,
    pub status: Status,
    /// For a known discrepancy: its band's measure and how far inside the band it sits
    /// ([`Band::depth`]).
    pub band_measure: Option<(f64, f64)>,
}

impl CheckRecord {
    /// Whether a known discrepancy has left its band (a FAIL for that reason).
    pub fn outside_band(&self) -> bool {
        self.band_measure
            .is_some_and(|(_, depth)| depth.is_nan() || depth < 0.0)
    }
}

/// Decide one check. NaN or infinite computed values never pass.
pub fn evaluate(check: Check) -> CheckRecord {
    let diff = check.computed - check.reference;
    let abs_error = diff.abs();
    let rel_error = if check.reference == 0.0 {
        f64::NAN
    } else {
        abs_error / check.reference.abs()
    };
    let allowance = check.tolerance.allowance(check.reference);
    let within = check.computed.is_finite()
        && match check.relation {
            Relation::Near => abs_error <= allowance,
            Relation::AtMost => diff <= allowance,
            Relation::AtLeast => -diff <= allowance,
        };
    let band_measure = match &check.expected {
        Expected::KnownDiscrepancy { band, .. } => {
            let m = band.measure(check.computed, check.reference);
            Some((m, band.depth(m)))
        }
        Expected::Pass => None,
    };
    let in_band = band_measure.is_none_or(|(_, depth)| depth >= 0.0);
    let status = match (&check.expected, within) {
        (Expected::Pass, true) => Status::Pass,
        (Expected::Pass, false) => Status::Fail,
        (Expected::KnownDiscrepancy { .. }, false) if in_band => Status::KnownDiscrepancy,
        (Expected::KnownDiscrepancy { .. }, false) => Status::Fail,
        (Expected::KnownDiscrepancy { .. }, true) => Status::UnexpectedPass,
    };
    CheckRecord {
        check,
        abs_error,
        rel_error,
        allowance,
        status,
        band_measure,
    }
}

/// Collects the checks of one case with shared case name and defaults.
#[derive(Debug, Default)]
pub struct CheckList {
    case: String,
    pub records: Vec<CheckRecord>,
}

impl CheckList {
    pub fn new(case: &str) -> CheckList {
        CheckList {
            case: case.to_string(),
            records: Vec::new(),
        }
    }

    /// Decide a check of `kind` and add it under `id` (see [`Check::id`]).
    pub fn add(&mut self, kind: Kind, id: impl Into<String>, check: Check) -> &CheckRecord {
        self.records.push(evaluate(Check {
            case: self.case.clone(),
            id: id.into(),
            kind,
            ..check
        }));
        self.records.last().expect("just added")
    }
}

impl Check {
    /// The group of the id: the part before its first `/`.
    pub fn group(&self) -> &str {
        self.id.split('/').next().unwrap_or_default()
    }
}

/// `text` as an id part: lower-case ASCII letters, digits and `.` kept, every other run of
/// characters one `_` (`"0.100 m × 0.100 m plate"` → `"0.100_m_0.100_m_plate"`).
pub fn slug(text: &str) -> String {
    let mut out = String::new();
    for c in text.chars() {
        let c = c.to_ascii_lowercase();
        if c.is_ascii_lowercase() || c.is_ascii_digit() || c == '.' {
            out.push(c);
        } else if !out.is_empty() && !out.ends_with('_') {
            out.push('_');
        }
    }
    out.trim_end_matches('_').to_string()
}

/// Whether an id is well formed: one or more `/`-separated parts of lower-case ASCII letters,
/// digits, `_`, `.` and `-`.
pub fn id_is_well_formed(id: &str) -> bool {
    !id.is_empty()
        && id.split('/').all(|part| {
            !part.is_empty()
                && part.bytes().all(|b| {
                    b.is_ascii_lowercase() || b.is_ascii_digit() || matches!(b, b'_' | b'.' | b'-')
                })
        })
}

/// The ids of `records` that are malformed or repeated, with what is wrong; empty when all are
/// well formed and unique.
pub fn id_faults(records: &[CheckRecord]) -> Vec<String> {
    let mut seen = std::collections::HashSet::new();
    let mut faults = Vec::new();
    for r in records {
        let id = &r.check.id;
        if !id_is_well_formed(id) {
            faults.push(format!("{}: malformed id {id:?}", r.check.name));
        } else if !seen.insert(id.as_str()) {
            faults.push(format!("{}: repeated id {id:?}", r.check.name));
        }
    }
    faults
}

#[cfg(test)]
mod tests;
