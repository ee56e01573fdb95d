//! The step language's reference (`docs/STEP_LANGUAGE.md`) is the grammar the parser
//! checks against: its table must be exactly the one `grammar::reference()` generates.

use kirchhoff_audit::audit::grammar;

const BEGIN: &str = "<!-- grammar table: generated from src/audit/grammar.rs -->\n";
const END: &str = "<!-- end of grammar table -->";

#[test]
fn the_documented_grammar_is_the_checked_grammar() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/STEP_LANGUAGE.md");
    let doc = std::fs::read_to_string(path).expect("docs/STEP_LANGUAGE.md exists");
    let table = doc
        .split_once(BEGIN)
        .and_then(|(_, rest)| rest.split_once(END))
        .map(|(t, _)| t)
        .expect("the document marks its generated table");
    let expected = grammar::reference();
    if table != expected && std::env::var_os("UPDATE_STEP_LANGUAGE_DOC").is_some() {
        let updated = doc.replacen(table, &expected, 1);
        std::fs::write(path, updated).expect("docs/STEP_LANGUAGE.md is writable");
        return;
    }
    assert_eq!(
        table, expected,
        "docs/STEP_LANGUAGE.md is out of date: regenerate it with `UPDATE_STEP_LANGUAGE_DOC=1 cargo test --test step_language_doc`"
    );
}

#[test]
fn every_form_of_the_grammar_is_documented_once() {
    let table = grammar::reference();
    for form in grammar::GRAMMAR {
        let cell = format!("`{}`", form.pattern.replace('|', "\\|"));
        assert_eq!(table.matches(&cell).count(), 1, "{cell}");
    }
}
