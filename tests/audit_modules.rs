//! The audit's modules form no import cycle: each file's `super::NAME` references (outside
//! comments) point only down a directed acyclic graph, so every module can be read after
//! the ones it uses.

use std::collections::{BTreeMap, BTreeSet};

fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/src/audit");
    let mut g = BTreeMap::new();
    for f in std::fs::read_dir(dir).expect("src/audit") {
        let path = f.expect("entry").path();
        let name = path
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .to_string();
        if name == "mod" || path.extension().is_none_or(|e| e != "rs") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("source");
        let mut deps = BTreeSet::new();
        for line in text.lines() {
            let code = line.split("//").next().unwrap_or("");
            let mut rest = code;
            while let Some(i) = rest.find("super::") {
                rest = &rest[i + "super::".len()..];
                let module: String = rest
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                if !module.is_empty() && module != name {
                    deps.insert(module);
                }
            }
        }
        g.insert(name, deps);
    }
    g
}

#[test]
fn the_audit_modules_import_each_other_without_cycles() {
    let g = graph();
    assert!(g.len() > 20, "the audit's files are read");
    // depth-first search with colours; a grey node met again closes a cycle
    fn visit(
        u: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        colour: &mut BTreeMap<String, u8>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        colour.insert(u.to_string(), 1);
        path.push(u.to_string());
        for v in g.get(u).into_iter().flatten() {
            if !g.contains_key(v) {
                continue;
            }
            match colour.get(v.as_str()).copied().unwrap_or(0) {
                1 => {
                    let start = path.iter().position(|p| p == v).unwrap_or(0);
                    let mut cycle = path[start..].to_vec();
                    cycle.push(v.clone());
                    return Some(cycle);
                }
                0 => {
                    if let Some(c) = visit(v, g, colour, path) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        path.pop();
        colour.insert(u.to_string(), 2);
        None
    }
    let mut colour = BTreeMap::new();
    for u in g.keys() {
        if colour.get(u.as_str()).copied().unwrap_or(0) == 0
            && let Some(c) = visit(u, &g, &mut colour, &mut Vec::new())
        {
            panic!("import cycle in src/audit: {}", c.join(" -> "));
        }
    }
}
