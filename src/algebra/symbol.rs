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

/// The Greek letters a name may spell out; `phi` is typeset `\phi`, `Delta` `\Delta`.
const GREEK: [&str; 35] = [
    "alpha",
    "beta",
    "gamma",
    "delta",
    "epsilon",
    "varepsilon",
    "zeta",
    "eta",
    "theta",
    "vartheta",
    "iota",
    "kappa",
    "lambda",
    "mu",
    "nu",
    "xi",
    "pi",
    "rho",
    "sigma",
    "tau",
    "upsilon",
    "phi",
    "varphi",
    "chi",
    "psi",
    "omega",
    "Gamma",
    "Delta",
    "Theta",
    "Lambda",
    "Xi",
    "Pi",
    "Sigma",
    "Phi",
    "Omega",
];

/// Whether `name` spells a Greek letter (`phi`, `tau`, `Delta`).
pub fn is_greek(name: &str) -> bool {
    GREEK.contains(&name)
}

fn typeset_table() -> &'static RwLock<HashMap<String, String>> {
    static TABLE: OnceLock<RwLock<HashMap<String, String>>> = OnceLock::new();
    TABLE.get_or_init(|| RwLock::new(HashMap::new()))
}

/// Declare how a name is typeset when no general rule of [`latex_name`] fits it: the rod
/// model declares its vectors (`bv` → `\mathbf{b}`), a ledger could declare a
/// paper's names. The form applies to the name's jets too (`bv_s` → `\mathbf{b}_{s}`), not
/// to other names with the same stem (`F1` is a component of `F`, not a vector).
/// A later declaration of the same name replaces the earlier one.
pub fn declare_typeset(name: &str, latex: &str) {
    typeset_table()
        .write()
        .unwrap_or_else(|e| e.into_inner())
        .insert(name.to_string(), latex.to_string());
}

fn declared_typeset(name: &str) -> Option<String> {
    typeset_table()
        .read()
        .unwrap_or_else(|e| e.into_inner())
        .get(name)
        .cloned()
}

/// `base` with `sub` appended to its subscript: `\mathbf{d}_{1}` and `s` give
/// `\mathbf{d}_{1,s}`, `F` and `1` give `F_{1}`.
fn with_subscript(base: &str, sub: &str) -> String {
    if sub.is_empty() {
        return base.to_string();
    }
    if let Some(open) = base.rfind("_{")
        && base.ends_with('}')
        && !base[open + 2..base.len() - 1].contains(['{', '}'])
    {
        let inner = &base[open + 2..base.len() - 1];
        return format!("{}_{{{inner},{sub}}}", &base[..open]);
    }
    format!("{base}_{{{sub}}}")
}

/// The stem of a name (no `_` suffix): a declared form, a Greek letter, `d` + Greek (a
/// difference: `dphi` → `\Delta\phi`), NAME + `bar` (`abar` → `\bar{a}`), then a
/// letter, or upright text for longer names; trailing digits become a subscript.
fn stem_latex(stem: &str) -> String {
    if let Some(t) = declared_typeset(stem) {
        return t;
    }
    let digits_at = stem
        .char_indices()
        .rev()
        .take_while(|(_, c)| c.is_ascii_digit())
        .last()
        .map(|(i, _)| i)
        .unwrap_or(stem.len());
    let (base, digits) = stem.split_at(digits_at);
    if base.is_empty() {
        return stem.to_string();
    }
    let base_tex = if is_greek(base) {
        format!("\\{base}")
    } else if let Some(g) = base.strip_prefix('d').filter(|g| is_greek(g)) {
        format!("\\Delta\\{g}")
    } else if let Some(b) = base.strip_suffix("bar").filter(|b| !b.is_empty()) {
        format!("\\bar{{{}}}", stem_latex(b))
    } else if base.chars().count() > 1 {
        format!("\\mathrm{{{base}}}")
    } else {
        base.to_string()
    };
    with_subscript(&base_tex, digits)
}

/// The subscript a `_` suffix gives: jets (`s`, `ss`, …) and single characters as they
/// are, words upright (`twist` → `\text{twist}`).
fn suffix_latex(suffix: &str) -> String {
    if suffix.chars().count() <= 1
        || suffix.chars().all(|c| c == 's')
        || suffix.chars().all(|c| c.is_ascii_digit())
    {
        suffix.to_string()
    } else if is_greek(suffix) {
        format!("\\{suffix}")
    } else {
        format!("\\text{{{suffix}}}")
    }
}

/// LaTeX of a call `f(args)` whose arguments are already typeset: `\sqrt{…}`, `e^{…}`,
/// `a \times b` for `cross`, `a \cdot b` for `dot`, `\arccos\left[…\right]`, `K(m)`,
/// and `\operatorname{f}\left(…\right)` for the rest (`sn`, `cn`, `dn`, `am`).
pub fn latex_call(f: &str, args: &[String]) -> String {
    let joined = args.join(", ");
    match (f, args) {
        ("sqrt", [x]) => format!("\\sqrt{{{x}}}"),
        ("exp", [x]) => format!("e^{{{x}}}"),
        ("cross", [x, y]) => format!("{x} \\times {y}"),
        ("dot", [x, y]) => format!("{x} \\cdot {y}"),
        ("sin" | "cos" | "tan", [x]) => format!("\\{f}\\left({x}\\right)"),
        ("arccos" | "arcsin" | "arctan", _) => format!("\\{f}\\left[{joined}\\right]"),
        ("K" | "E", _) => format!("{f}({joined})"),
        _ if is_greek(f) || f.chars().count() == 1 => {
            format!("{}\\left({joined}\\right)", stem_latex(f))
        }
        _ => format!("\\operatorname{{{f}}}\\left({joined}\\right)"),
    }
}

/// Split `a, b(c, d)` at its top-level commas.
fn split_args(s: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let (mut depth, mut start) = (0i32, 0);
    for (i, c) in s.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                out.push(s[start..i].trim());
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(s[start..].trim());
    out
}

/// The LaTeX spelling of a symbol name, by general rules so that a new paper's names need
/// no table: a declared form first ([`declare_typeset`]); Greek names become commands
/// (`tau0` → `\tau_{0}`); trailing digits and `_` suffixes become subscripts, jets and
/// single characters as they are, words upright (`F1_s` → `F_{1,s}`, `E_twist` →
/// `E_{\text{twist}}`); `d` + a Greek name is a difference (`dphi` → `\Delta\phi`);
/// NAME + `bar` is barred (`abar` → `\bar{a}`); other names of several letters are upright;
/// a name spelled as a call (`sin(phi)`, `cross(d3,F)`) is typeset as the call.
/// `mp` is the paper's complementary modulus `m'`, `K` and `E` its complete integrals.
pub fn latex_name(name: &str) -> String {
    if let Some(open) = name.find('(')
        && name.ends_with(')')
        && open > 0
    {
        let f = &name[..open];
        let args: Vec<String> = split_args(&name[open + 1..name.len() - 1])
            .into_iter()
            .map(latex_name)
            .collect();
        if (f == "sin" || f == "cos") && args.len() == 1 {
            return format!("\\{f} {}", args[0]);
        }
        return latex_call(f, &args);
    }
    if let Some(t) = declared_typeset(name) {
        return t;
    }
    match name {
        "mp" => return "m'".to_string(),
        "K" => return "K(m)".to_string(),
        "E" => return "E(m)".to_string(),
        _ => {}
    }
    let (stem, suffix) = match name.find('_') {
        Some(i) if i > 0 => (&name[..i], &name[i + 1..]),
        _ => (name, ""),
    };
    with_subscript(&stem_latex(stem), &suffix_latex(suffix))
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

    #[test]
    fn latex_names_follow_general_rules() {
        assert_eq!(latex_name("k0"), "k_{0}");
        assert_eq!(latex_name("kappa1"), "\\kappa_{1}");
        assert_eq!(latex_name("phi_s"), "\\phi_{s}");
        assert_eq!(latex_name("E_twist"), "E_{\\text{twist}}");
        assert_eq!(latex_name("dphi"), "\\Delta\\phi");
        assert_eq!(latex_name("abar"), "\\bar{a}");
        assert_eq!(latex_name("const"), "\\mathrm{const}");
        assert_eq!(latex_name("d"), "d");
    }

    #[test]
    fn declared_forms_reach_digits_and_jets() {
        declare_typeset("vq", "\\mathbf{q}");
        assert_eq!(latex_name("vq"), "\\mathbf{q}");
        assert_eq!(latex_name("vq_s"), "\\mathbf{q}_{s}");
        assert_eq!(
            latex_name("vq2"),
            "\\mathrm{vq}_{2}",
            "a component is not the vector"
        );
        declare_typeset("ew3", "\\mathbf{e}_{3}");
        assert_eq!(latex_name("ew3_s"), "\\mathbf{e}_{3,s}");
        assert_eq!(
            latex_name("cross(vq,ew3)"),
            "\\mathbf{q} \\times \\mathbf{e}_{3}"
        );
    }
}
