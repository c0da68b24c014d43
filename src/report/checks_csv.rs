//! `checks.csv`: one row per check, the comparator's record, units in the headers; written by
//! the one CSV exporter ([`crate::export`]: fields quoted where they hold a comma, a quote or a
//! line break).

use crate::harness::CaseOutput;
use crate::harness::compare::{Expected, Relation};
use crate::numfmt::sig;

pub const HEADER: [&str; 17] = [
    "case",
    "id",
    "kind",
    "check",
    "source",
    "computed",
    "reference",
    "unit",
    "abs_error",
    "rel_error",
    "relation",
    "tolerance_abs",
    "tolerance_rel",
    "allowance",
    "tolerance_reason",
    "expected",
    "status",
];

pub fn render(outputs: &[CaseOutput]) -> String {
    let mut w = crate::export::CsvRows::with_header(Vec::new(), &HEADER.join(","))
        .expect("writing to memory");
    for o in outputs {
        for r in &o.checks {
            let c = &r.check;
            let relation = match c.relation {
                Relation::Near => "near",
                Relation::AtMost => "at_most",
                Relation::AtLeast => "at_least",
            };
            let expected = match &c.expected {
                Expected::Pass => "pass".to_string(),
                Expected::KnownDiscrepancy { cause } => format!("known discrepancy: {cause}"),
            };
            w.row(&[
                c.case.as_str(),
                &c.id,
                c.kind.label(),
                &c.name,
                &c.source,
                &sig(c.computed, 10),
                &sig(c.reference, 10),
                &c.unit,
                &sig(r.abs_error, 4),
                &sig(r.rel_error, 4),
                relation,
                &sig(c.tolerance.abs, 4),
                &sig(c.tolerance.rel, 4),
                &sig(r.allowance, 4),
                &c.tolerance.reason,
                &expected,
                r.status.label(),
            ])
            .expect("writing to memory");
        }
    }
    String::from_utf8(w.into_inner().expect("in-memory CSV")).expect("UTF-8 fields")
}
