//! The paper's own equation numbers for the ledger's entries, read from a `numbering.tsv`
//! beside the ledger (generated from the paper's LaTeX by the derivation's script, e.g.
//! `derivations/dandoloff-grahovski/number_equations.py`, which counts the numbered rows as
//! LaTeX does). The crate needs no LaTeX at run time: the table is data, like the ledger.
//! The same value carries the other file a derivation may keep beside its ledger: the table
//! of an independent cross-check (`crosscheck/crosscheck.md`), which the report compares
//! with the audit.

use std::collections::BTreeMap;

/// The seed paper's numbering, embedded like its ledger.
pub const SEED_NUMBERING: &str =
    include_str!("../../derivations/dandoloff-grahovski/numbering.tsv");

/// Ledger label → the place in the paper: `(N)`, `(N)–(M)`, or `text after (N)`, …; and the
/// derivation's independent cross-check table, where it has one.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Numbering {
    places: BTreeMap<String, String>,
    crosscheck: Option<String>,
}

impl Numbering {
    /// Read `label<TAB>place` lines; `#` lines are comments. A line without a tab is
    /// skipped (the file is generated; nothing a user supplies is trusted to be well formed).
    pub fn parse(text: &str) -> Numbering {
        let places = text
            .lines()
            .filter(|l| !l.starts_with('#'))
            .filter_map(|l| l.split_once('\t'))
            .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
            .filter(|(k, v)| !k.is_empty() && !v.is_empty())
            .collect();
        Numbering {
            places,
            crosscheck: None,
        }
    }

    /// The same, with the derivation's cross-check table (`crosscheck/crosscheck.md`).
    pub fn with_crosscheck(self, table: impl Into<String>) -> Numbering {
        Numbering {
            crosscheck: Some(table.into()),
            ..self
        }
    }

    /// The cross-check table, if the derivation has one.
    pub fn crosscheck(&self) -> Option<&str> {
        self.crosscheck.as_deref()
    }

    /// The seed paper's numbering and cross-check table, embedded like its ledger.
    pub fn seed() -> Numbering {
        Numbering::parse(SEED_NUMBERING).with_crosscheck(super::sections::SEED_CROSSCHECK)
    }

    /// Where the entry stands in the paper, if the table says.
    pub fn place(&self, label: &str) -> Option<&str> {
        self.places.get(label).map(String::as_str)
    }

    /// The number of a numbered equation (`(17)`, `(22)–(24)`), not an unnumbered place.
    pub fn number(&self, label: &str) -> Option<&str> {
        self.place(label).filter(|p| p.starts_with('('))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_numbering_follows_the_papers_own_references() {
        // the paper's text says "eqn.(13)" for the sine-Gordon equation, "eqn.(14)" for the lattice
        let n = Numbering::seed();
        assert_eq!(n.number("eq:Krichhoff-helix-sg"), Some("(13)"));
        assert_eq!(n.number("eq:periodic"), Some("(14)"));
        assert_eq!(n.number("eq:comb-coeff"), Some("(22)–(24)"));
        assert_eq!(n.number("quartic-k0"), None);
        assert_eq!(n.place("quartic-k0"), Some("unnumbered display after (29)"));
    }
}
