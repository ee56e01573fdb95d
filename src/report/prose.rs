//! Prose the audit computed (notes, the central answer, remarks, convention meanings)
//! carries formulas in the ledger's syntax (`9/16*b^2*k0^8*(1 - a)^4`) and in Unicode
//! shorthand (`2 × φ_s`, `cos 2φ`, `k0²`). This module finds them and typesets them with
//! the algebra's symbol rules ([`latex_name`], [`latex_call`]), links entry labels, and
//! leaves the words alone; every renderer (Markdown, HTML) reads the same [`Inline`]s.
//!
//! A formula is a maximal run of tokens that reads as `sum (relation sum)*`, where a sum
//! is built from numbers, symbols, calls, brackets and the operators `+ - * / ^ × ·`; a
//! word is a symbol only if the ledger or the model uses it, or if it looks like one (a
//! single letter, a Greek name, a name with digits or a `_` suffix). A run that is only a
//! number or a single word stays text, so "degree 2" and "a first integral" read as
//! prose.

use crate::algebra::symbol::{is_greek, latex_call, latex_name};
use std::collections::BTreeSet;

/// A piece of a sentence.
#[derive(Clone, Debug, PartialEq)]
pub enum Inline {
    /// Words.
    Text(String),
    /// A formula, as LaTeX.
    Math(String),
    /// Literal ledger text (a step, a convention name).
    Code(String),
    /// A reference to an entry, shown as its label.
    Entry(String),
}

/// What a sentence may refer to: entry labels, convention names, and the symbols the
/// ledger and the model use.
#[derive(Clone, Debug, Default)]
pub struct Vocabulary {
    /// Labels of entries, longest first (so `eq:comb-coeff:A` wins over `eq:comb-coeff`).
    pub labels: Vec<String>,
    /// Names of conventions.
    pub conventions: Vec<String>,
    /// Symbol names.
    pub symbols: BTreeSet<String>,
}

/// Function names a formula may call (with or without brackets for the one-argument
/// trigonometric and Jacobi functions: `cos 2φ`, `sn x`).
const FUNCTIONS: [&str; 16] = [
    "sin", "cos", "tan", "sqrt", "exp", "arccos", "arcsin", "arctan", "sn", "cn", "dn", "am", "K",
    "E", "cross", "dot",
];
const BARE_CALLS: [&str; 7] = ["sin", "cos", "tan", "sn", "cn", "dn", "am"];

impl Vocabulary {
    /// A vocabulary from labels, convention names and symbol-bearing texts (the identifiers
    /// of every text are taken as symbols).
    pub fn new<'a>(
        labels: impl IntoIterator<Item = &'a str>,
        conventions: impl IntoIterator<Item = &'a str>,
        formulas: impl IntoIterator<Item = &'a str>,
    ) -> Vocabulary {
        let mut labels: Vec<String> = labels.into_iter().map(str::to_string).collect();
        labels.sort_by_key(|l| std::cmp::Reverse(l.len()));
        let mut symbols = BTreeSet::new();
        for f in formulas {
            let mut word = String::new();
            for c in f.chars().chain(std::iter::once(' ')) {
                if c.is_ascii_alphanumeric() || c == '_' {
                    word.push(c);
                } else {
                    if word.starts_with(|c: char| c.is_ascii_alphabetic()) {
                        symbols.insert(std::mem::take(&mut word));
                    }
                    word.clear();
                }
            }
        }
        for f in FUNCTIONS {
            symbols.remove(f);
        }
        Vocabulary {
            labels,
            conventions: conventions.into_iter().map(str::to_string).collect(),
            symbols,
        }
    }

    fn is_symbol(&self, name: &str) -> bool {
        let stem = name.split('_').next().unwrap_or(name);
        let base = stem.trim_end_matches(|c: char| c.is_ascii_digit());
        self.symbols.contains(name)
            || name.chars().count() == 1
            || is_greek(base)
            || (base.len() <= 2 && base.len() < stem.len())
            || (name.contains('_') && self.is_symbol(stem))
            || name
                .strip_suffix("bar")
                .is_some_and(|b| !b.is_empty() && self.is_symbol(b))
    }
}

/// A label worth linking: it names an equation (`eq:`), or has a digit or a hyphen, so a
/// plain word such as "kink" stays a word.
fn linkable(label: &str) -> bool {
    label.starts_with("eq:") || label.contains(|c: char| c.is_ascii_digit() || c == '-')
}

fn is_label_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | ':' | '-' | '#')
}

/// Sentence → pieces: `$…$` kept as math, labels and convention names picked out, the rest
/// scanned for formulas.
pub fn inlines(text: &str, vocab: &Vocabulary) -> Vec<Inline> {
    let mut out = Vec::new();
    // a formula the audit cut short (`…dn*…`) ends at its last whole term
    let text = text.replace("*…", "…").replace("^…", "…");
    let mut rest = text.as_str();
    while let Some(open) = rest.find('$') {
        let Some(len) = rest[open + 1..].find('$') else {
            break;
        };
        words(&rest[..open], vocab, &mut out);
        out.push(Inline::Math(
            rest[open + 1..open + 1 + len].trim().to_string(),
        ));
        rest = &rest[open + 2 + len..];
    }
    words(rest, vocab, &mut out);
    merge_text(out)
}

fn merge_text(parts: Vec<Inline>) -> Vec<Inline> {
    let mut out: Vec<Inline> = Vec::new();
    for p in parts {
        match (out.last_mut(), p) {
            (_, Inline::Text(t)) if t.is_empty() => {}
            (Some(Inline::Text(a)), Inline::Text(b)) => a.push_str(&b),
            (_, p) => out.push(p),
        }
    }
    out
}

/// Labels and convention names, then formulas in what is left.
fn words(text: &str, vocab: &Vocabulary, out: &mut Vec<Inline>) {
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let mut last = 0;
    let mut i = 0;
    while i < chars.len() {
        let (at, c) = chars[i];
        let boundary = i == 0 || !is_label_char(chars[i - 1].1);
        if boundary && c.is_ascii_alphabetic() {
            let tail = &text[at..];
            let hit = vocab
                .labels
                .iter()
                .filter(|l| linkable(l))
                .map(|l| (l.as_str(), true))
                .chain(vocab.conventions.iter().map(|c| (c.as_str(), false)))
                .find(|(l, _)| {
                    tail.starts_with(l)
                        && !tail[l.len()..]
                            .chars()
                            .next()
                            .is_some_and(|c| is_label_char(c) && c != ':' && c != '-')
                        && !tail[l.len()..].starts_with(|c: char| {
                            (c == '-' || c == ':')
                                && tail[l.len() + 1..].starts_with(|d: char| d.is_alphanumeric())
                        })
                });
            let other_eq = || {
                tail.starts_with("eq:").then(|| {
                    let end = tail.find(|c: char| !is_label_char(c)).unwrap_or(tail.len());
                    tail[..end].trim_end_matches([':', '-'])
                })
            };
            if let Some((l, is_label)) = hit {
                formulas(&text[last..at], vocab, out);
                out.push(if is_label {
                    Inline::Entry(l.to_string())
                } else {
                    Inline::Code(l.to_string())
                });
                last = at + l.len();
                while i < chars.len() && chars[i].0 < last {
                    i += 1;
                }
                continue;
            } else if let Some(l) = other_eq() {
                formulas(&text[last..at], vocab, out);
                out.push(Inline::Code(l.to_string()));
                last = at + l.len();
                while i < chars.len() && chars[i].0 < last {
                    i += 1;
                }
                continue;
            }
        }
        i += 1;
    }
    formulas(&text[last..], vocab, out);
}

// ------------------------------------------------------------------ tokens

#[derive(Clone, Debug, PartialEq)]
enum Kind {
    Num(String),
    Name(String),
    /// `+ - * / ^ × · , ( ) [ ] { }`
    Op(char),
    /// `=`, `≠`, `≤`, `≥`, `<`, `>`, `→`
    Rel(&'static str),
    /// A superscript digit run (`²`).
    Sup(String),
    Other,
}

#[derive(Clone, Debug)]
struct Tok {
    kind: Kind,
    start: usize,
    end: usize,
    space_before: bool,
}

fn greek_of(c: char) -> Option<&'static str> {
    Some(match c {
        'α' => "alpha",
        'β' => "beta",
        'γ' => "gamma",
        'δ' => "delta",
        'ε' => "epsilon",
        'θ' => "theta",
        'κ' => "kappa",
        'λ' => "lambda",
        'μ' => "mu",
        'π' => "pi",
        'σ' => "sigma",
        'τ' => "tau",
        'φ' | 'ϕ' => "phi",
        'ψ' => "psi",
        'ω' => "omega",
        'Δ' => "Delta",
        _ => return None,
    })
}

fn superscript_digit(c: char) -> Option<char> {
    Some(match c {
        '⁰' => '0',
        '¹' => '1',
        '²' => '2',
        '³' => '3',
        '⁴' => '4',
        '⁵' => '5',
        '⁶' => '6',
        '⁷' => '7',
        '⁸' => '8',
        '⁹' => '9',
        _ => return None,
    })
}

fn tokens(text: &str) -> Vec<Tok> {
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let at = |i: usize| chars.get(i).map(|p| p.0).unwrap_or(text.len());
    let mut out = Vec::new();
    let mut i = 0;
    let mut space = false;
    while i < chars.len() {
        let (start, c) = chars[i];
        let next = chars.get(i + 1).map(|p| p.1);
        if c.is_whitespace() {
            space = true;
            i += 1;
            continue;
        }
        let (kind, len) = if c.is_ascii_alphabetic() || greek_of(c).is_some() || c == 'ā' {
            let mut name = match c {
                'ā' => "abar".to_string(),
                _ => greek_of(c)
                    .map(str::to_string)
                    .unwrap_or_else(|| c.to_string()),
            };
            let mut j = i + 1;
            // after a Greek letter only digits and a `_` suffix continue the name (φ_s, τ0)
            let mut letters = c.is_ascii_alphabetic();
            while let Some(&(_, d)) = chars.get(j) {
                if d.is_ascii_alphanumeric() && (letters || d.is_ascii_digit())
                    || d == '_'
                        && chars
                            .get(j + 1)
                            .is_some_and(|n| n.1.is_ascii_alphanumeric())
                {
                    letters |= d == '_';
                    name.push(d);
                } else if d == 'ᵢ' {
                    name.push_str("_i");
                } else if d == '′' {
                    name.push('\'');
                } else {
                    break;
                }
                j += 1;
            }
            (Kind::Name(name), j - i)
        } else if c.is_ascii_digit() {
            let mut j = i;
            let digits = |j: &mut usize| {
                while chars.get(*j).is_some_and(|p| p.1.is_ascii_digit()) {
                    *j += 1;
                }
            };
            digits(&mut j);
            if chars.get(j).is_some_and(|p| p.1 == '.')
                && chars.get(j + 1).is_some_and(|p| p.1.is_ascii_digit())
            {
                j += 1;
                digits(&mut j);
            }
            if chars.get(j).is_some_and(|p| p.1 == 'e') {
                let k = j + 1 + usize::from(chars.get(j + 1).is_some_and(|p| p.1 == '-'));
                if chars.get(k).is_some_and(|p| p.1.is_ascii_digit()) {
                    j = k;
                    digits(&mut j);
                }
            }
            (Kind::Num(text[start..at(j)].to_string()), j - i)
        } else if let Some(d) = superscript_digit(c) {
            let mut s = d.to_string();
            let mut j = i + 1;
            while let Some(d) = chars.get(j).and_then(|p| superscript_digit(p.1)) {
                s.push(d);
                j += 1;
            }
            (Kind::Sup(s), j - i)
        } else {
            match (c, next) {
                ('<', Some('=')) => (Kind::Rel("\\le"), 2),
                ('>', Some('=')) => (Kind::Rel("\\ge"), 2),
                ('-', Some('>')) => (Kind::Rel("\\to"), 2),
                ('=', _) => (Kind::Rel("="), 1),
                ('≠', _) => (Kind::Rel("\\ne"), 1),
                ('≤', _) => (Kind::Rel("\\le"), 1),
                ('≥', _) => (Kind::Rel("\\ge"), 1),
                ('<', _) => (Kind::Rel("<"), 1),
                ('>', _) => (Kind::Rel(">"), 1),
                ('→', _) => (Kind::Rel("\\to"), 1),
                ('−', _) => (Kind::Op('-'), 1),
                (
                    '+' | '-' | '*' | '/' | '^' | '×' | '·' | ',' | '(' | ')' | '[' | ']' | '{'
                    | '}',
                    _,
                ) => (Kind::Op(c), 1),
                _ => (Kind::Other, 1),
            }
        };
        out.push(Tok {
            kind,
            start,
            end: at(i + len),
            space_before: space,
        });
        space = false;
        i += len;
    }
    out
}

// ------------------------------------------------------------------ formulas

#[derive(Clone, Debug)]
enum Node {
    Num(String),
    Name(String),
    /// A letter counting multiples (`n` in `nπ/2`): not a model vector.
    Letter(String),
    Neg(Box<Node>),
    /// `+`, `-`, `×`, `·` with their operands.
    Bin(char, Box<Node>, Box<Node>),
    Mul(Box<Node>, Box<Node>),
    Div(Box<Node>, Box<Node>),
    Pow(Box<Node>, Box<Node>),
    Call(String, Vec<Node>),
    Group(char, Box<Node>),
    /// `{x = 1, y = 2}`
    Set(Vec<Node>),
    Rel(Box<Node>, Vec<(&'static str, Node)>),
}

impl Node {
    /// Whether the formula is more than a lone number or word.
    fn is_formula(&self, vocab: &Vocabulary) -> bool {
        match self {
            Node::Num(_) | Node::Letter(_) => false,
            Node::Group(_, inner) => inner.is_formula(vocab),
            Node::Name(n) => {
                !matches!(n.as_str(), "a" | "A" | "I") && vocab.is_symbol(n) && !is_word(n)
            }
            _ => true,
        }
    }
}

/// A lone single letter that is a known symbol reads as the symbol, but multi-letter
/// words of the vocabulary (`const`) alone read as words.
fn is_word(n: &str) -> bool {
    n.len() > 1 && n.chars().all(|c| c.is_ascii_lowercase()) && !is_greek(n) && !n.ends_with("bar")
}

struct Parser<'a> {
    toks: &'a [Tok],
    pos: usize,
    vocab: &'a Vocabulary,
    /// Open brackets and calls around the current token; past [`MAX_DEPTH`] a run is prose.
    depth: usize,
}

/// The deepest nesting a formula in prose may have (so text from a ledger cannot exhaust
/// the stack).
const MAX_DEPTH: usize = 32;

impl Parser<'_> {
    fn peek(&self) -> Option<&Kind> {
        self.toks.get(self.pos).map(|t| &t.kind)
    }
    fn space_at(&self, i: usize) -> bool {
        self.toks.get(i).is_some_and(|t| t.space_before)
    }
    fn op(&self, c: char) -> bool {
        self.peek() == Some(&Kind::Op(c))
    }

    fn relation(&mut self) -> Option<Node> {
        let first = self.sum()?;
        let mut rest = Vec::new();
        while let Some(Kind::Rel(r)) = self.peek().cloned() {
            let save = self.pos;
            self.pos += 1;
            match self.sum() {
                Some(x) => rest.push((r, x)),
                None => {
                    self.pos = save;
                    break;
                }
            }
        }
        Some(if rest.is_empty() {
            first
        } else {
            Node::Rel(Box::new(first), rest)
        })
    }

    fn sum(&mut self) -> Option<Node> {
        let mut acc = self.term()?;
        while let Some(Kind::Op(c @ ('+' | '-'))) = self.peek().cloned() {
            // `x -1` is a word followed by a signed number, not a difference
            if self.space_at(self.pos) && !self.space_at(self.pos + 1) {
                break;
            }
            let save = self.pos;
            self.pos += 1;
            match self.term() {
                Some(t) => acc = Node::Bin(c, Box::new(acc), Box::new(t)),
                None => {
                    self.pos = save;
                    break;
                }
            }
        }
        Some(acc)
    }

    fn term(&mut self) -> Option<Node> {
        if self.op('-') || self.op('+') {
            let neg = self.op('-');
            self.pos += 1;
            let t = self.term()?;
            return Some(if neg { Node::Neg(Box::new(t)) } else { t });
        }
        let mut acc = self.power()?;
        loop {
            match self.peek().cloned() {
                Some(Kind::Op(c @ ('*' | '/' | '×' | '·'))) => {
                    let save = self.pos;
                    self.pos += 1;
                    let Some(f) = self.signed_power() else {
                        self.pos = save;
                        break;
                    };
                    acc = match c {
                        '*' => Node::Mul(Box::new(acc), Box::new(f)),
                        '/' => Node::Div(Box::new(acc), Box::new(f)),
                        _ => Node::Bin(c, Box::new(acc), Box::new(f)),
                    };
                }
                // 2φ, 4b, 2 pi: a number times a symbol
                Some(Kind::Name(n))
                    if matches!(acc, Node::Num(_))
                        && (!self.space_at(self.pos) || is_greek(&n))
                        && self.vocab.is_symbol(&n)
                        && !BARE_CALLS.contains(&n.as_str()) =>
                {
                    let save = self.pos;
                    match self.power() {
                        Some(f) => acc = Node::Mul(Box::new(acc), Box::new(f)),
                        None => {
                            self.pos = save;
                            break;
                        }
                    }
                }
                _ => break,
            }
        }
        Some(acc)
    }

    fn signed_power(&mut self) -> Option<Node> {
        if self.op('-') {
            self.pos += 1;
            return Some(Node::Neg(Box::new(self.power()?)));
        }
        self.power()
    }

    fn power(&mut self) -> Option<Node> {
        let mut base = self.atom()?;
        loop {
            match self.peek().cloned() {
                Some(Kind::Op('^')) => {
                    let save = self.pos;
                    self.pos += 1;
                    match self.signed_power() {
                        Some(e) => base = Node::Pow(Box::new(base), Box::new(e)),
                        None => {
                            self.pos = save;
                            break;
                        }
                    }
                }
                Some(Kind::Sup(d)) => {
                    self.pos += 1;
                    base = Node::Pow(Box::new(base), Box::new(Node::Num(d)));
                }
                _ => break,
            }
        }
        Some(base)
    }

    fn list(&mut self, close: char, relations: bool) -> Option<Vec<Node>> {
        let mut items = Vec::new();
        loop {
            items.push(if relations {
                self.relation()?
            } else {
                self.sum()?
            });
            if self.op(',') {
                self.pos += 1;
            } else if self.op(close) {
                self.pos += 1;
                return Some(items);
            } else {
                return None;
            }
        }
    }

    fn atom(&mut self) -> Option<Node> {
        if self.depth >= MAX_DEPTH {
            return None;
        }
        self.depth += 1;
        let node = self.atom_inner();
        self.depth -= 1;
        node
    }

    fn atom_inner(&mut self) -> Option<Node> {
        let kind = self.peek()?.clone();
        match kind {
            Kind::Num(n) => {
                self.pos += 1;
                Some(Node::Num(n))
            }
            Kind::Op(open @ ('(' | '[')) => {
                self.pos += 1;
                let inner = self.relation()?;
                let close = if open == '(' { ')' } else { ']' };
                if !self.op(close) {
                    return None;
                }
                self.pos += 1;
                Some(Node::Group(open, Box::new(inner)))
            }
            Kind::Op('{') => {
                self.pos += 1;
                Some(Node::Set(self.list('}', true)?))
            }
            Kind::Name(n) => {
                let is_function = FUNCTIONS.contains(&n.as_str());
                if !is_function && !self.vocab.is_symbol(n.trim_end_matches('\'')) {
                    return None;
                }
                self.pos += 1;
                let called = self.op('(') && !self.space_at(self.pos);
                if called && (is_function || n.chars().count() == 1 || is_greek(&n)) {
                    self.pos += 1;
                    return Some(Node::Call(n, self.list(')', false)?));
                }
                if BARE_CALLS.contains(&n.as_str()) {
                    // `sn x` is a call, `cn*k0` the value cn
                    let save = self.pos;
                    if let Some(call) = self.bare_call(n.clone()) {
                        return Some(call);
                    }
                    self.pos = save;
                    return Some(Node::Name(n));
                }
                if is_function {
                    return None;
                }
                // nπ: a letter counting multiples of a Greek constant
                if n.len() == 1
                    && let Some(Kind::Name(g)) = self.peek()
                    && is_greek(g)
                    && !self.space_at(self.pos)
                {
                    return Some(Node::Mul(Box::new(Node::Letter(n)), Box::new(self.atom()?)));
                }
                Some(Node::Name(n))
            }
            _ => None,
        }
    }

    /// `cos 2φ`, `sin^2 phi`, `sn x`: a function applied without brackets.
    fn bare_call(&mut self, f: String) -> Option<Node> {
        let mut exponent = None;
        match self.peek().cloned() {
            Some(Kind::Sup(d)) => {
                self.pos += 1;
                exponent = Some(d);
            }
            Some(Kind::Op('^')) => {
                if let Some(Kind::Num(d)) = self.toks.get(self.pos + 1).map(|t| &t.kind) {
                    exponent = Some(d.clone());
                    self.pos += 2;
                }
            }
            _ => {}
        }
        let mut arg = match self.peek().cloned() {
            Some(Kind::Num(k)) => {
                self.pos += 1;
                Some(Node::Num(k))
            }
            _ => None,
        };
        if let Some(Kind::Name(n)) = self.peek().cloned()
            && self.vocab.is_symbol(&n)
            && !FUNCTIONS.contains(&n.as_str())
            && (arg.is_none() || !self.space_at(self.pos) || is_greek(&n))
        {
            self.pos += 1;
            let x = Node::Name(n);
            arg = Some(match arg {
                Some(k) => Node::Mul(Box::new(k), Box::new(x)),
                None => x,
            });
        }
        let call = Node::Call(f, vec![arg?]);
        Some(match exponent {
            Some(e) => Node::Pow(Box::new(call), Box::new(Node::Num(e))),
            None => call,
        })
    }
}

/// Scan a text without labels for formulas.
fn formulas(text: &str, vocab: &Vocabulary, out: &mut Vec<Inline>) {
    let toks = tokens(text);
    let mut last = 0;
    let mut i = 0;
    while i < toks.len() {
        // a word glued to an apostrophe (kink's) is prose
        // and so is a hyphen or bracket inside a word (non-constant, equation(s))
        let glued = text[..toks[i].start].ends_with(['\'', '’'])
            || (matches!(toks[i].kind, Kind::Op('-' | '('))
                && !toks[i].space_before
                && text[..toks[i].start].ends_with(|c: char| c.is_alphanumeric()));
        let mut p = Parser {
            toks: &toks,
            pos: i,
            vocab,
            depth: 0,
        };
        match p.relation() {
            Some(node) if p.pos > i && !glued && node.is_formula(vocab) => {
                let (start, end) = (toks[i].start, toks[p.pos - 1].end);
                out.push(Inline::Text(text[last..start].to_string()));
                out.push(Inline::Math(latex(&node)));
                last = end;
                i = p.pos;
            }
            _ => i += 1,
        }
    }
    out.push(Inline::Text(text[last..].to_string()));
}

// ------------------------------------------------------------------ LaTeX

fn number_latex(n: &str) -> String {
    match n.split_once('e') {
        Some(("1", e)) => format!("10^{{{e}}}"),
        Some((m, e)) => format!("{m} \\times 10^{{{e}}}"),
        None => n.to_string(),
    }
}

fn name_latex(n: &str) -> String {
    match n.strip_suffix('\'') {
        Some(base) => format!("{}'", latex_name(base)),
        None => latex_name(n),
    }
}

fn factors<'a>(n: &'a Node, below: bool, out: &mut Vec<(&'a Node, bool)>) {
    match n {
        Node::Mul(a, b) => {
            factors(a, below, out);
            factors(b, below, out);
        }
        Node::Div(a, b) => {
            factors(a, below, out);
            match &**b {
                Node::Group('(', inner) if matches!(**inner, Node::Mul(..) | Node::Div(..)) => {
                    factors(inner, !below, out)
                }
                other => factors(other, !below, out),
            }
        }
        other => out.push((other, below)),
    }
}

fn join(fs: &[&Node], alone: bool) -> String {
    let mut out = String::new();
    for (i, f) in fs.iter().enumerate() {
        let t = match f {
            Node::Bin('+' | '-', ..) => format!("\\left({}\\right)", latex(f)),
            Node::Neg(_) if i > 0 => format!("\\left({}\\right)", latex(f)),
            Node::Group('(', inner) if alone && fs.len() == 1 => latex(inner),
            _ => latex(f),
        };
        if i > 0 {
            let glue = match (fs[i - 1], f) {
                (Node::Letter(_), _) => "",
                (Node::Num(_), Node::Name(_) | Node::Letter(_) | Node::Pow(..)) => " ",
                _ if t.starts_with(|c: char| c.is_ascii_digit() || c == '-') => " \\cdot ",
                _ => "\\, ",
            };
            out.push_str(glue);
        }
        out.push_str(&t);
    }
    out
}

fn product(n: &Node) -> String {
    let mut fs = Vec::new();
    factors(n, false, &mut fs);
    let num: Vec<&Node> = fs.iter().filter(|f| !f.1).map(|f| f.0).collect();
    let den: Vec<&Node> = fs.iter().filter(|f| f.1).map(|f| f.0).collect();
    if den.is_empty() {
        return join(&num, false);
    }
    // a rational coefficient in front: \frac{9}{16} b^{2}, not \frac{9 b^{2}}{16}
    let rest: Vec<&Node> = num
        .iter()
        .copied()
        .filter(|f| !matches!(f, Node::Num(_)))
        .collect();
    if den.iter().all(|f| matches!(f, Node::Num(_))) && !rest.is_empty() && rest.len() < num.len() {
        let numbers: Vec<&Node> = num
            .iter()
            .copied()
            .filter(|f| matches!(f, Node::Num(_)))
            .collect();
        return format!(
            "\\frac{{{}}}{{{}}}\\, {}",
            join(&numbers, true),
            join(&den, true),
            join(&rest, false)
        );
    }
    format!("\\frac{{{}}}{{{}}}", join(&num, true), join(&den, true))
}

fn latex(n: &Node) -> String {
    match n {
        Node::Num(x) => number_latex(x),
        Node::Name(x) => name_latex(x),
        Node::Letter(x) => x.clone(),
        Node::Neg(x) => format!("-{}", latex(x)),
        Node::Bin(op, a, b) => {
            let op = match op {
                '×' => "\\times",
                '·' => "\\cdot",
                '+' => "+",
                _ => "-",
            };
            format!("{} {op} {}", latex(a), latex(b))
        }
        Node::Mul(..) | Node::Div(..) => product(n),
        Node::Pow(b, e) => {
            let e = match &**e {
                Node::Group('(', inner) => latex(inner),
                other => latex(other),
            };
            match &**b {
                Node::Call(f, args) if args.len() == 1 && (f == "sin" || f == "cos") => {
                    format!("\\{f}^{{{e}}} {}", trig_arg(&args[0]))
                }
                Node::Name(_) | Node::Num(_) | Node::Letter(_) => {
                    let t = latex(b);
                    if t.contains('_') || t.contains('\'') {
                        format!("{{{t}}}^{{{e}}}")
                    } else {
                        format!("{t}^{{{e}}}")
                    }
                }
                Node::Group(..) => format!("{}^{{{e}}}", latex(b)),
                other => format!("\\left({}\\right)^{{{e}}}", latex(other)),
            }
        }
        Node::Call(f, args) if args.len() == 1 && (f == "sin" || f == "cos") => {
            format!("\\{f} {}", trig_arg(&args[0]))
        }
        Node::Call(f, args) => {
            let inner: Vec<String> = args
                .iter()
                .map(|a| match a {
                    Node::Group('(', x) => latex(x),
                    other => latex(other),
                })
                .collect();
            latex_call(f, &inner)
        }
        Node::Group('[', x) => format!("\\left[{}\\right]", latex(x)),
        Node::Group(_, x) => format!("\\left({}\\right)", latex(x)),
        Node::Set(items) => format!(
            "\\lbrace {} \\rbrace",
            items.iter().map(latex).collect::<Vec<_>>().join(", ")
        ),
        Node::Rel(first, rest) => {
            let mut out = latex(first);
            for (r, x) in rest {
                out.push_str(&format!(" {r} {}", latex(x)));
            }
            out
        }
    }
}

fn trig_arg(arg: &Node) -> String {
    match arg {
        Node::Name(_) | Node::Mul(..) | Node::Num(_) => {
            latex(arg).replace("\\, ", "").replace(" \\", "\\")
        }
        _ => format!("\\left({}\\right)", latex(arg)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vocab() -> Vocabulary {
        Vocabulary::new(
            [
                "eq:phi_s",
                "eq:comb-coeff",
                "eq:comb-coeff:A",
                "kink",
                "quartic-k0",
            ],
            ["u-for-phi"],
            ["b*k0^2 + tau0*phi_s + C0 + A*B*C*m*w*s*dphi*abar"],
        )
    }

    fn math(text: &str) -> Vec<String> {
        inlines(text, &vocab())
            .into_iter()
            .filter_map(|p| match p {
                Inline::Math(m) => Some(m),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn ledger_syntax_becomes_latex() {
        assert_eq!(
            math("whose leading coefficient 9/16*b^2*k0^8*(1 - a)^4 is a product"),
            ["\\frac{9}{16}\\, b^{2}\\, {k_{0}}^{8}\\, \\left(1 - a\\right)^{4}"]
        );
        assert_eq!(
            math("Agrees up to the nonzero factor 2/b."),
            ["\\frac{2}{b}"]
        );
    }

    #[test]
    fn unicode_shorthand_becomes_latex() {
        assert_eq!(math("eliminating φ_s leaves"), ["\\phi_{s}"]);
        assert_eq!(math("in cos 2φ whose"), ["\\cos 2\\phi"]);
        assert_eq!(
            math("the only profiles are φ = nπ/2, and"),
            ["\\phi = \\frac{n\\pi}{2}"]
        );
        assert_eq!(math("with k0 ≠ 0 and a ≠ 1"), ["k_{0} \\ne 0", "a \\ne 1"]);
        assert_eq!(
            math("(dphi = −2π)"),
            ["\\left(\\Delta\\phi = -2 \\pi\\right)"]
        );
    }

    #[test]
    fn words_stay_words() {
        assert!(math("a polynomial of degree 2 in the quadratic").is_empty());
        assert!(math("The printed form is not a nonzero multiple of the derived one.").is_empty());
        assert_eq!(
            math("the quadratic -243/160·X² + 1 in X"),
            ["-\\frac{243}{160} \\cdot X^{2} + 1", "X"]
        );
    }

    #[test]
    fn labels_and_conventions_are_picked_out() {
        let parts = inlines(
            "uses eq:comb-coeff:A and eq:phi_s, read under u-for-phi; the kink",
            &vocab(),
        );
        assert!(parts.contains(&Inline::Entry("eq:comb-coeff:A".into())));
        assert!(parts.contains(&Inline::Entry("eq:phi_s".into())));
        assert!(parts.contains(&Inline::Code("u-for-phi".into())));
        assert!(
            !parts.contains(&Inline::Entry("kink".into())),
            "a plain word is not linked"
        );
    }

    #[test]
    fn deep_nesting_is_prose_not_a_stack_overflow() {
        let deep = format!("{}x{}", "(".repeat(100_000), ")".repeat(100_000));
        let parts = inlines(&deep, &vocab());
        assert!(!parts.is_empty());
    }

    proptest::proptest! {
        #[test]
        fn any_text_splits_into_pieces_without_panicking(s in "\\PC{0,80}") {
            let parts = inlines(&s, &vocab());
            // every piece of words is a substring of the input
            for p in parts {
                if let Inline::Text(t) = p {
                    proptest::prop_assert!(s.replace("*…", "…").replace("^…", "…").contains(t.as_str()));
                }
            }
        }
    }

    #[test]
    fn dollar_math_passes_through() {
        assert_eq!(math("for every $a < 1$, $b > 0$"), ["a < 1", "b > 0"]);
    }
}
