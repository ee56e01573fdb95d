//! The report's findings sections (issue 12): errata, what survives, the verdict rules and
//! the smooth lift. Each list is checked against the audit result computed here, not
//! against typed labels; the sections are read back from the Markdown a reader gets.

use kirchhoff_audit::audit::{Audit, Ledger, Verdict, parse_ledger, run};
use kirchhoff_audit::report::findings::{errata, lift_numbers, survivors};
use kirchhoff_audit::report::numbering::Numbering;
use kirchhoff_audit::report::{self, audit_seed};
use std::collections::BTreeSet;

fn seed() -> (Audit, Ledger) {
    let ledger = parse_ledger(report::SEED_LEDGER).expect("seed ledger parses");
    (audit_seed().expect("seed ledger audits"), ledger)
}

fn markdown(audit: &Audit, ledger: &Ledger, numbering: &Numbering) -> String {
    report::markdown::render(audit, ledger, numbering, "")
}

/// The text of the `## heading` section, up to the next `## `.
fn section<'a>(md: &'a str, heading: &str) -> &'a str {
    let start = md
        .find(&format!("\n## {heading}\n"))
        .unwrap_or_else(|| panic!("no section {heading}"));
    let body = &md[start + heading.len() + 5..];
    &body[..body.find("\n## ").unwrap_or(body.len())]
}

/// The entry labels linked as [`label`](#…) in a piece of Markdown, in order.
fn linked_labels(text: &str) -> Vec<String> {
    text.split("[`")
        .skip(1)
        .filter_map(|t| t.split_once("`](#").map(|(l, _)| l.to_string()))
        .collect()
}

fn labels_where(audit: &Audit, keep: impl Fn(Verdict) -> bool) -> Vec<String> {
    audit
        .entries
        .iter()
        .filter(|e| keep(e.global))
        .map(|e| e.label.clone())
        .collect()
}

#[test]
fn findings_sections_follow_the_summary_in_order() {
    let (audit, ledger) = seed();
    let md = markdown(&audit, &ledger, &Numbering::seed());
    let at = |h: &str| {
        md.find(&format!("\n## {h}\n"))
            .unwrap_or_else(|| panic!("no section {h}"))
    };
    let order = [
        "Summary",
        "Errata",
        "What survives",
        "Verdict rules",
        "The smooth lift",
        "Conventions the paper changes silently",
    ];
    for w in order.windows(2) {
        assert!(at(w[0]) < at(w[1]), "{} before {}", w[0], w[1]);
    }
}

#[test]
fn errata_rows_are_exactly_the_entries_not_holding_globally() {
    let (audit, ledger) = seed();
    let md = markdown(&audit, &ledger, &Numbering::seed());
    let rows: Vec<String> = section(&md, "Errata")
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| equation"))
        .map(|l| linked_labels(l.split(" | ").next().unwrap_or(""))[0].clone())
        .collect();
    assert_eq!(rows, labels_where(&audit, |v| v != Verdict::Holds));
    // and the data the table renders agrees
    let data: Vec<String> = errata(&audit)
        .iter()
        .map(|r| r.entry.label.clone())
        .collect();
    assert_eq!(data, rows);
}

#[test]
fn errata_rows_give_the_papers_number_and_the_verdict() {
    let (audit, ledger) = seed();
    let numbering = Numbering::seed();
    let md = markdown(&audit, &ledger, &numbering);
    for line in section(&md, "Errata")
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| equation"))
    {
        let cells: Vec<&str> = line.split(" | ").collect();
        let label = &linked_labels(cells[0])[0];
        let place = numbering.place(label).expect("every entry has a place");
        assert!(
            cells[0].contains(place),
            "{label}: {place} not in {}",
            cells[0]
        );
        let e = audit.entries.iter().find(|e| &e.label == label).unwrap();
        assert!(
            cells[3].contains(e.global.as_str()),
            "{label}: {}",
            cells[3]
        );
    }
}

#[test]
fn every_seed_entry_has_a_place_in_the_papers_numbering() {
    let (audit, _) = seed();
    let n = Numbering::seed();
    for e in &audit.entries {
        assert!(n.place(&e.label).is_some(), "{} has no place", e.label);
    }
}

#[test]
fn consequences_fail_come_later_and_depend_on_the_erratum() {
    let (audit, ledger) = seed();
    let pos = |l: &str| audit.entries.iter().position(|e| e.label == l).unwrap();
    let rows = errata(&audit);
    assert!(rows.iter().any(|r| !r.consequences.is_empty()));
    for r in &rows {
        match r.entry.global {
            // a typo is not used by the next step: nothing inherits it
            Verdict::Typo => assert!(r.consequences.is_empty(), "{}", r.entry.label),
            Verdict::Fails => {
                for c in &r.consequences {
                    let ce = &audit.entries[pos(c)];
                    assert_eq!(ce.global, Verdict::Fails, "{c}");
                    assert!(pos(c) > pos(&r.entry.label), "{c} after {}", r.entry.label);
                    // the step of a consequence names the erratum or an entry that does
                    let step = &ledger.entries[pos(c)].steps;
                    let names_one = |l: &str| step.iter().any(|s| s.1.contains(l));
                    assert!(
                        names_one(&r.entry.label)
                            || audit.entries[..pos(c)]
                                .iter()
                                .any(|x| names_one(&x.label) && pos(&x.label) > pos(&r.entry.label)),
                        "{c} does not depend on {}",
                        r.entry.label
                    );
                }
            }
            Verdict::Convention => {
                for c in &r.consequences {
                    let ce = &audit.entries[pos(c)];
                    assert!(
                        ce.local_conventions
                            .iter()
                            .chain(&ce.global_conventions)
                            .any(|x| r.entry.global_conventions.contains(x)),
                        "{c} is not read under a convention of {}",
                        r.entry.label
                    );
                }
            }
            Verdict::Holds => panic!("a holding entry in the errata"),
        }
    }
}

#[test]
fn survival_list_is_exactly_the_entries_holding_globally() {
    let (audit, ledger) = seed();
    let md = markdown(&audit, &ledger, &Numbering::seed());
    let listed = linked_labels(section(&md, "What survives"));
    let as_set: BTreeSet<&String> = listed.iter().collect();
    assert_eq!(as_set.len(), listed.len(), "an entry listed twice");
    let holds = labels_where(&audit, |v| v == Verdict::Holds);
    assert_eq!(as_set, holds.iter().collect::<BTreeSet<_>>());
    // the groups are the same data
    let grouped: BTreeSet<String> = survivors(&audit)
        .into_iter()
        .flat_map(|g| g.labels)
        .collect();
    assert_eq!(grouped, holds.into_iter().collect::<BTreeSet<_>>());
}

#[test]
fn corrected_paper_has_no_errata_and_everything_survives() {
    let text = std::fs::read_to_string("derivations/dandoloff-grahovski-corrected/ledger.txt")
        .expect("the corrected ledger is checked in");
    let ledger = parse_ledger(&text).expect("corrected ledger parses");
    let audit = run(&ledger).expect("corrected ledger audits");
    assert!(errata(&audit).is_empty());
    let grouped: usize = survivors(&audit).iter().map(|g| g.labels.len()).sum();
    assert_eq!(grouped, audit.entries.len());
    let md = markdown(&audit, &ledger, &Numbering::default());
    assert!(linked_labels(section(&md, "Errata")).is_empty());
}

#[test]
fn verdict_rules_name_every_typo_and_convention_of_the_audit() {
    let (audit, ledger) = seed();
    let md = markdown(&audit, &ledger, &Numbering::seed());
    let rules = section(&md, "Verdict rules");
    for v in Verdict::ALL {
        assert!(
            rules.contains(&format!("**{}**", v.as_str())),
            "{v} undefined"
        );
    }
    let line = |w: &str| {
        rules
            .lines()
            .find(|l| l.starts_with(&format!("- **{w}**")))
            .unwrap()
            .to_string()
    };
    for (w, v) in [("typo", Verdict::Typo), ("convention", Verdict::Convention)] {
        let named: BTreeSet<String> = linked_labels(&line(w)).into_iter().collect();
        let expected: BTreeSet<String> = audit
            .entries
            .iter()
            .filter(|e| e.local == v || e.global == v)
            .map(|e| e.label.clone())
            .collect();
        assert_eq!(named, expected, "{w}");
    }
    // the seed audit has computed impossibilities, and the section lists them
    assert!(!linked_labels(&line("fails")).is_empty());
}

#[test]
fn smooth_lift_agrees_inside_the_quarter_period_and_jumps_at_k() {
    let n = lift_numbers().expect("the reference lattice builds");
    assert!(n.inside <= n.bound && n.beyond <= n.bound, "{n:?}");
    // independent value of the lift's slope at x = K: −(k0/μ) √((1−a)/b) · μ′ (dn K = μ′)
    let (a, b, k0, _, mu) = n.point;
    let expected = -(k0 / mu) * ((1.0 - a) / b).sqrt() * (1.0 - mu * mu).sqrt();
    use kirchhoff_audit::tolerances::{CLOSED_FORM_SLOPE_ABS, ONE_SIDED_DIFFERENCE_ABS};
    approx::assert_abs_diff_eq!(n.lifted_slope, expected, epsilon = CLOSED_FORM_SLOPE_ABS);
    let (left, right) = n.arccos_slopes;
    // the arccos form's slope flips sign at K
    approx::assert_abs_diff_eq!(left, expected, epsilon = ONE_SIDED_DIFFERENCE_ABS);
    approx::assert_abs_diff_eq!(right, -expected, epsilon = ONE_SIDED_DIFFERENCE_ABS);
    approx::assert_abs_diff_eq!(
        n.printed_jump,
        4.0 * expected.abs(),
        epsilon = ONE_SIDED_DIFFERENCE_ABS
    );
    assert!(n.at_k.0 < n.bound && n.at_k.1 < n.bound);
}

#[test]
fn smooth_lift_section_cites_the_lattice_entry() {
    let (audit, ledger) = seed();
    let md = markdown(&audit, &ledger, &Numbering::seed());
    let lift = section(&md, "The smooth lift");
    assert!(lift.contains("\\operatorname{am}(x)"));
    assert!(linked_labels(lift).contains(&"eq:periodic".to_string()));
}

#[test]
fn a_right_conclusion_through_a_false_premise_is_computed_not_remarked() {
    let (audit, ledger) = seed();
    let flagged: Vec<(&str, &Vec<String>)> = audit
        .entries
        .iter()
        .filter(|e| !e.false_premises.is_empty())
        .map(|e| (e.label.as_str(), &e.false_premises))
        .collect();
    // kink-incompatible's C0 argument rests on eq:compat-cond3, which fails globally
    assert!(
        flagged
            .iter()
            .any(|(l, p)| *l == "kink-incompatible" && p.contains(&"eq:compat-cond3".to_string())),
        "{flagged:?}"
    );
    for (label, premises) in &flagged {
        let e = audit
            .entries
            .iter()
            .find(|e| e.label == *label)
            .expect("entry");
        assert_eq!((e.local, e.global), (Verdict::Holds, Verdict::Holds));
        for p in premises.iter() {
            assert!(e.references.contains(p));
            let pe = audit
                .entries
                .iter()
                .find(|x| &x.label == p)
                .expect("premise");
            assert_eq!(pe.global, Verdict::Fails, "{p}");
        }
    }
    // fixed premise, no flag: the corrected control ledger has none
    let control = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/derivations/dandoloff-grahovski-corrected/ledger.txt"
    ))
    .expect("control");
    let c = run(&parse_ledger(&control).expect("ledger")).expect("audit");
    assert!(c.entries.iter().all(|e| e.false_premises.is_empty()));
    let md = markdown(&audit, &ledger, &Numbering::seed());
    assert!(md.contains("the conclusion holds, but the paper reaches it through [`eq:compat-cond3`](#eqcompat-cond3)"));
}
