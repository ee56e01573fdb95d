//! Interned symbol names: a `Sym` is a small copyable handle to a name such as `phi_s`.
//!
//! Interning is global and append-only, so a `Sym` means the same name in every thread.
//! Internal orders (monomials, maps) use the handle; everything printed is ordered by name,
//! so output never depends on the order in which symbols were first seen.

use std::collections::HashMap;
use std::fmt;
use std::sync::{OnceLock, RwLock};

/// A named symbol.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Sym(u32);

struct Interner {
    names: Vec<&'static str>,
    ids: HashMap<&'static str, u32>,
}

fn interner() -> &'static RwLock<Interner> {
    static INTERNER: OnceLock<RwLock<Interner>> = OnceLock::new();
    INTERNER.get_or_init(|| {
        RwLock::new(Interner {
            names: Vec::new(),
            ids: HashMap::new(),
        })
    })
}

impl Sym {
    /// The symbol with this name (created on first use).
    pub fn new(name: &str) -> Sym {
        if let Some(&id) = interner()
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .ids
            .get(name)
        {
            return Sym(id);
        }
        let mut w = interner().write().unwrap_or_else(|e| e.into_inner());
        if let Some(&id) = w.ids.get(name) {
            return Sym(id);
        }
        // Names are few (tens per ledger) and live for the whole run.
        let leaked: &'static str = Box::leak(name.to_owned().into_boxed_str());
        let id = w.names.len() as u32;
        w.names.push(leaked);
        w.ids.insert(leaked, id);
        Sym(id)
    }

    /// The symbol's name.
    pub fn name(self) -> &'static str {
        interner().read().unwrap_or_else(|e| e.into_inner()).names[self.0 as usize]
    }
}

impl fmt::Debug for Sym {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl fmt::Display for Sym {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The LaTeX spelling of a symbol name: Greek bases (`phi`, `tau`, `kappa`, …) become
/// commands, trailing digits and `_s…` jet suffixes become subscripts (`F1_s` → `F_{1,s}`),
/// `mp` is the paper's complementary modulus `m'`, and `sin(phi)` prints as `\sin\phi`.
pub fn latex_name(name: &str) -> String {
    if let Some(inner) = name.strip_prefix("sin(").and_then(|r| r.strip_suffix(')')) {
        return format!("\\sin {}", latex_name(inner));
    }
    if let Some(inner) = name.strip_prefix("cos(").and_then(|r| r.strip_suffix(')')) {
        return format!("\\cos {}", latex_name(inner));
    }
    match name {
        "mp" => return "m'".to_string(),
        "pi" => return "\\pi".to_string(),
        "K" => return "K(m)".to_string(),
        "E" => return "E(m)".to_string(),
        _ => {}
    }
    let (stem, jet) = match name.find("_") {
        Some(i) => (&name[..i], &name[i + 1..]),
        None => (name, ""),
    };
    let digits_at = stem
        .char_indices()
        .rev()
        .take_while(|(_, c)| c.is_ascii_digit())
        .last()
        .map(|(i, _)| i)
        .unwrap_or(stem.len());
    let (base, digits) = stem.split_at(digits_at);
    const GREEK: [&str; 12] = [
        "alpha", "beta", "gamma", "delta", "phi", "psi", "tau", "kappa", "theta", "omega", "sigma",
        "mu",
    ];
    let base_tex = if GREEK.contains(&base) {
        format!("\\{base}")
    } else if base.chars().count() > 1 {
        format!("\\mathrm{{{base}}}")
    } else {
        base.to_string()
    };
    let sub: Vec<&str> = [digits, jet]
        .into_iter()
        .filter(|p| !p.is_empty())
        .collect();
    match sub.len() {
        0 => base_tex,
        _ => format!("{base_tex}_{{{}}}", sub.join(",")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interning_gives_one_handle_per_name() {
        assert_eq!(Sym::new("phi_s"), Sym::new("phi_s"));
        assert_ne!(Sym::new("phi_s"), Sym::new("phi_ss"));
        assert_eq!(Sym::new("tau0").name(), "tau0");
    }

    #[test]
    fn latex_names_follow_the_paper() {
        assert_eq!(latex_name("tau0"), "\\tau_{0}");
        assert_eq!(latex_name("F1_s"), "F_{1,s}");
        assert_eq!(latex_name("phi_ss"), "\\phi_{ss}");
        assert_eq!(latex_name("mp"), "m'");
        assert_eq!(latex_name("sin(phi)"), "\\sin \\phi");
        assert_eq!(latex_name("a"), "a");
    }
}
