//! The numbers the paper's prose states (`reference/paper/prose_values.csv`), each with the
//! tolerance its wording implies and the sentence it comes from.

use super::claims::Claim;
use super::compare::{Check, Tolerance};
use crate::error::InputError;
use crate::harness::HarnessError;
use crate::reference::{PrintedValue, ReferenceStore};

const FILE: &str = "paper/prose_values.csv";

/// A number the paper's prose states.
#[derive(Debug, Clone)]
pub struct ProseValue {
    pub id: String,
    pub printed: PrintedValue,
    pub unit: String,
    pub section: String,
    pub wording: String,
    pub quote: String,
}

impl ProseValue {
    /// Tolerance implied by the wording: a number stated exactly carries ½ unit of its last
    /// digit; one stated "about"/"approximately" (read off a plot by the authors) is taken as
    /// good to one full unit of its last digit.
    pub fn tolerance(&self, to_si: f64) -> Tolerance {
        let unit = 2.0 * self.printed.half_unit;
        match self.wording.as_str() {
            "exact" => Tolerance::absolute(
                self.printed.half_unit * to_si,
                format!(
                    "stated as {} {}: ±½ unit of the last digit",
                    self.printed.value, self.unit
                ),
            ),
            w => Tolerance::absolute(
                unit * to_si,
                format!(
                    "stated \"{w}\" {} {}: ±1 unit of the last digit",
                    self.printed.value, self.unit
                ),
            ),
        }
    }

    /// The check of a computed value against this stated one: the value in SI units (`to_si`
    /// per unit of the file), its source, and its tolerance by the wording
    /// ([`ProseValue::tolerance`]); a case adds its claim or expected outcome.
    pub fn check(&self, name: impl Into<String>, computed: f64, unit: &str, to_si: f64) -> Check {
        Check {
            name: name.into(),
            source: self.source(),
            computed,
            reference: self.si(to_si),
            unit: unit.into(),
            tolerance: self.tolerance(to_si),
            ..Check::default()
        }
    }

    /// The value in SI units (`to_si` per unit of the file).
    pub fn si(&self, to_si: f64) -> f64 {
        self.printed.value * to_si
    }

    pub fn source(&self) -> String {
        format!(
            "{}, prose: \"{}\" (reference/{FILE} id {})",
            self.section, self.quote, self.id
        )
    }

    /// The sentence as a claim of the paper.
    pub fn claim(&self) -> Claim {
        Claim::new(&self.section, &self.quote)
    }
}

/// Every prose value of the store.
#[derive(Debug, Clone)]
pub struct Prose {
    values: Vec<ProseValue>,
}

impl Prose {
    pub fn load(store: &ReferenceStore) -> Result<Prose, HarnessError> {
        let t = store.table(FILE)?;
        let values = (0..t.rows.len())
            .map(|i| {
                Ok(ProseValue {
                    id: t.text(i, "id")?.into(),
                    printed: t.printed(i, "value")?,
                    unit: t.text(i, "unit")?.into(),
                    section: t.text(i, "section")?.into(),
                    wording: t.text(i, "wording")?.into(),
                    quote: t.text(i, "quote")?.into(),
                })
            })
            .collect::<Result<_, HarnessError>>()?;
        Ok(Prose { values })
    }

    /// The value with this id.
    pub fn get(&self, id: &str) -> Result<ProseValue, HarnessError> {
        self.values
            .iter()
            .find(|v| v.id == id)
            .cloned()
            .ok_or_else(|| {
                InputError::Malformed {
                    file: format!("reference/{FILE}").into(),
                    message: format!("no row with id `{id}`"),
                }
                .into()
            })
    }
}
