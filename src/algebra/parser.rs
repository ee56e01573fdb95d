//! The plain-text transcription syntax: a tokenizer and a recursive-descent parser into a
//! small syntax tree (kept so that the paper's printed form can be shown as written), and
//! the evaluation of that tree into an exact [`Expr`] against a [`Context`].
//!
//! Grammar: `equation := expr ('=' expr)*`, `expr := term (('+'|'-') term)*`,
//! `term := unary (('*'|'/') unary)*`, `unary := '-' unary | power`,
//! `power := atom ('^' ['-'] integer)?`, `atom := number | name | name '(' args ')' |
//! '(' expr ')' | '[' expr ']'`. Multiplication is always written with `*`.

use super::context::Context;
use super::error::AlgebraError;
use super::expr::Expr;
use super::poly::Q;
use super::print;
use super::symbol::{Sym, latex_call, latex_name};
use super::trig;
use num_bigint::BigInt;
use num_traits::Zero;
use std::fmt;

/// The largest exponent (and multiple of an angle) a transcription may use: the paper needs
/// a handful; the bound keeps a typo like `x^99999999` from hanging the audit.
pub const MAX_EXPONENT: u64 = 64;

/// The most tokens one transcribed expression may have (the paper's longest has about 90):
/// the bound keeps the syntax tree's depth, and so the recursion that reads it, small.
pub const MAX_TOKENS: usize = 1000;

/// The deepest nesting of brackets, function calls and unary minus signs in one expression.
pub const MAX_NESTING: usize = 64;

/// The most digits one numeric literal may have.
pub const MAX_DIGITS: usize = 100;

/// The largest total degree an expression may reach when expanded (estimated from the
/// syntax tree before any arithmetic, so that `((x+y)^64)^64` is refused at once).
pub const MAX_DEGREE: u64 = 64;

/// The most terms an expression may reach when expanded (an upper bound from the syntax
/// tree: a sum of t terms to the power n has at most C(n+t−1, t−1) terms).
pub const MAX_TERMS: u64 = 5000;

/// A position in the source: 1-based line and column.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Pos {
    /// Line, from 1.
    pub line: usize,
    /// Column, from 1.
    pub col: usize,
}

/// What went wrong while reading a transcription.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ParseErrorKind {
    /// A character the syntax does not use.
    UnexpectedChar(char),
    /// A token where something else was needed.
    Unexpected {
        /// What was found.
        found: String,
        /// What would have been accepted.
        expected: String,
    },
    /// A bracket opened at `open` and never closed (or closed by the wrong bracket).
    Unbalanced {
        /// The opening bracket.
        bracket: char,
        /// Where it was opened.
        open: Pos,
    },
    /// `^` followed by something other than an integer.
    NonIntegerPower(String),
    /// A name no declaration introduces.
    UnknownSymbol(String),
    /// A function the syntax does not know (or that is only allowed in a profile).
    UnknownFunction(String),
    /// A division by something not declared nonzero.
    NotInvertible(String),
    /// A size limit of the transcription syntax (tokens, nesting, digits, degree, terms).
    TooLarge {
        /// What was counted.
        what: &'static str,
        /// The limit.
        limit: u64,
    },
    /// A function applied to an argument it cannot take.
    BadArgument {
        /// The function.
        function: String,
        /// What the argument must be.
        needed: String,
    },
}

/// A parse error with its position.
#[derive(Clone, Debug, PartialEq)]
pub struct ParseError {
    /// Where.
    pub pos: Pos,
    /// What.
    pub kind: ParseErrorKind,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}, column {}: ", self.pos.line, self.pos.col)?;
        match &self.kind {
            ParseErrorKind::UnexpectedChar(c) => write!(
                f,
                "unexpected character `{c}`; expected a number, a name, an operator (+ - * / ^ =) or a bracket"
            ),
            ParseErrorKind::Unexpected { found, expected } => {
                write!(f, "found {found}, expected {expected}")
            }
            ParseErrorKind::Unbalanced { bracket, open } => write!(
                f,
                "unbalanced `{bracket}` opened at line {}, column {}: it is never closed by its partner",
                open.line, open.col
            ),
            ParseErrorKind::NonIntegerPower(p) => write!(
                f,
                "non-integer power `{p}`: only integer exponents are allowed (write sqrt(…) for a declared root)"
            ),
            ParseErrorKind::UnknownSymbol(s) => write!(
                f,
                "unknown symbol `{s}`: declare it (constant, function, angle) before using it"
            ),
            ParseErrorKind::UnknownFunction(s) => write!(
                f,
                "unknown function `{s}`: expressions allow sin, cos, sqrt, K, E (arccos, arctan, sn, exp only in a profile)"
            ),
            ParseErrorKind::NotInvertible(d) => write!(
                f,
                "division by `{d}`, which is not a product of quantities declared nonzero"
            ),
            ParseErrorKind::TooLarge { what, limit } => write!(
                f,
                "the expression exceeds the limit of {limit} {what}; split it into smaller entries"
            ),
            ParseErrorKind::BadArgument { function, needed } => {
                write!(f, "bad argument of {function}: it must be {needed}")
            }
        }
    }
}

impl std::error::Error for ParseError {}

/// A node of the syntax tree.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// A number as written.
    Num(Q, String),
    /// A name.
    Name(String, Pos),
    /// `-x`.
    Neg(Box<Node>),
    /// `x + y`.
    Add(Box<Node>, Box<Node>),
    /// `x - y`.
    Sub(Box<Node>, Box<Node>),
    /// `x * y`.
    Mul(Box<Node>, Box<Node>),
    /// `x / y`, with the position of `/`.
    Div(Box<Node>, Box<Node>, Pos),
    /// `x ^ n`.
    Pow(Box<Node>, i64, Pos),
    /// `f(args)`.
    Call(String, Vec<Node>, Pos),
    /// `( x )` or `[ x ]`.
    Group(Box<Node>, char),
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(String),
    Name(String),
    Op(char),
}

struct Lexer {
    toks: Vec<(Tok, Pos)>,
}

fn lex(src: &str, start: Pos) -> Result<Lexer, ParseError> {
    let mut toks = Vec::new();
    let chars: Vec<char> = src.chars().collect();
    let (mut line, mut col) = (start.line, start.col);
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let pos = Pos { line, col };
        if c == '\n' {
            line += 1;
            col = 1;
            i += 1;
            continue;
        }
        if c.is_whitespace() {
            i += 1;
            col += 1;
            continue;
        }
        if toks.len() >= MAX_TOKENS {
            return Err(ParseError {
                pos,
                kind: ParseErrorKind::TooLarge {
                    what: "tokens",
                    limit: MAX_TOKENS as u64,
                },
            });
        }
        if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let st = i;
            while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                i += 1;
            }
            if i - st > MAX_DIGITS {
                return Err(ParseError {
                    pos,
                    kind: ParseErrorKind::TooLarge {
                        what: "digits in one number",
                        limit: MAX_DIGITS as u64,
                    },
                });
            }
            let text: String = chars[st..i].iter().collect();
            col += i - st;
            toks.push((Tok::Num(text), pos));
            continue;
        }
        if c.is_alphabetic() || c == '_' {
            let st = i;
            while i < chars.len()
                && (chars[i].is_alphanumeric() || chars[i] == '_' || chars[i] == '\'')
            {
                i += 1;
            }
            let text: String = chars[st..i].iter().collect();
            col += i - st;
            toks.push((Tok::Name(text), pos));
            continue;
        }
        if "+-*/^()[],=".contains(c) {
            toks.push((Tok::Op(c), pos));
            i += 1;
            col += 1;
            continue;
        }
        return Err(ParseError {
            pos,
            kind: ParseErrorKind::UnexpectedChar(c),
        });
    }
    Ok(Lexer { toks })
}

struct Parser {
    toks: Vec<(Tok, Pos)>,
    at: usize,
    end: Pos,
    /// Current nesting of brackets, calls and unary minus signs.
    depth: usize,
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Num(n) => format!("the number `{n}`"),
        Tok::Name(n) => format!("the name `{n}`"),
        Tok::Op(c) => format!("`{c}`"),
    }
}

impl Parser {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.at).map(|(t, _)| t)
    }
    fn pos(&self) -> Pos {
        self.toks.get(self.at).map(|(_, p)| *p).unwrap_or(self.end)
    }
    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(&Tok::Op(c)) {
            self.at += 1;
            true
        } else {
            false
        }
    }
    fn unexpected(&self, expected: &str) -> ParseError {
        ParseError {
            pos: self.pos(),
            kind: ParseErrorKind::Unexpected {
                found: self
                    .peek()
                    .map(describe)
                    .unwrap_or_else(|| "the end of the expression".into()),
                expected: expected.into(),
            },
        }
    }

    fn expr(&mut self) -> Result<Node, ParseError> {
        let mut lhs = self.term()?;
        loop {
            if self.eat('+') {
                lhs = Node::Add(Box::new(lhs), Box::new(self.term()?));
            } else if self.eat('-') {
                lhs = Node::Sub(Box::new(lhs), Box::new(self.term()?));
            } else {
                return Ok(lhs);
            }
        }
    }

    fn term(&mut self) -> Result<Node, ParseError> {
        let mut lhs = self.unary()?;
        loop {
            if self.eat('*') {
                lhs = Node::Mul(Box::new(lhs), Box::new(self.unary()?));
            } else if self.peek() == Some(&Tok::Op('/')) {
                let p = self.pos();
                self.at += 1;
                lhs = Node::Div(Box::new(lhs), Box::new(self.unary()?), p);
            } else {
                return Ok(lhs);
            }
        }
    }

    /// Enter one level of nesting, refusing past [`MAX_NESTING`].
    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_NESTING {
            return Err(ParseError {
                pos: self.pos(),
                kind: ParseErrorKind::TooLarge {
                    what: "levels of nesting (brackets, calls, unary minus)",
                    limit: MAX_NESTING as u64,
                },
            });
        }
        Ok(())
    }

    fn unary(&mut self) -> Result<Node, ParseError> {
        if self.eat('-') {
            self.enter()?;
            let inner = self.unary()?;
            self.depth -= 1;
            return Ok(Node::Neg(Box::new(inner)));
        }
        self.power()
    }

    fn power(&mut self) -> Result<Node, ParseError> {
        let base = self.atom()?;
        if self.peek() == Some(&Tok::Op('^')) {
            let p = self.pos();
            self.at += 1;
            let neg = self.eat('-');
            let tpos = self.pos();
            match self.peek().cloned() {
                Some(Tok::Num(n)) if n.chars().all(|c| c.is_ascii_digit()) => {
                    self.at += 1;
                    let v: i64 = n.parse().map_err(|_| ParseError {
                        pos: tpos,
                        kind: ParseErrorKind::NonIntegerPower(n.clone()),
                    })?;
                    return Ok(Node::Pow(Box::new(base), if neg { -v } else { v }, p));
                }
                Some(t) => {
                    let text = match t {
                        Tok::Num(n) => n,
                        Tok::Name(n) => n,
                        Tok::Op(c) => c.to_string(),
                    };
                    return Err(ParseError {
                        pos: tpos,
                        kind: ParseErrorKind::NonIntegerPower(text),
                    });
                }
                None => return Err(self.unexpected("an integer exponent")),
            }
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Node, ParseError> {
        let p = self.pos();
        match self.peek().cloned() {
            Some(Tok::Num(n)) => {
                self.at += 1;
                let q = parse_decimal(&n).ok_or(ParseError {
                    pos: p,
                    kind: ParseErrorKind::Unexpected {
                        found: format!("the number `{n}`"),
                        expected: "a number such as 3 or 0.25".into(),
                    },
                })?;
                Ok(Node::Num(q, n))
            }
            Some(Tok::Name(name)) => {
                self.at += 1;
                if self.peek() == Some(&Tok::Op('(')) {
                    self.at += 1;
                    self.enter()?;
                    let mut args = vec![self.expr()?];
                    while self.eat(',') {
                        args.push(self.expr()?);
                    }
                    if !self.eat(')') {
                        return Err(self.close_error('(', p));
                    }
                    self.depth -= 1;
                    Ok(Node::Call(name, args, p))
                } else {
                    Ok(Node::Name(name, p))
                }
            }
            Some(Tok::Op(c @ ('(' | '['))) => {
                self.at += 1;
                self.enter()?;
                let inner = self.expr()?;
                self.depth -= 1;
                let close = if c == '(' { ')' } else { ']' };
                if !self.eat(close) {
                    return Err(self.close_error(c, p));
                }
                Ok(Node::Group(Box::new(inner), c))
            }
            _ => Err(self.unexpected("a number, a name or an opening bracket")),
        }
    }

    fn close_error(&self, bracket: char, open: Pos) -> ParseError {
        match self.peek() {
            None | Some(Tok::Op(')' | ']' | '=')) => ParseError {
                pos: self.pos(),
                kind: ParseErrorKind::Unbalanced { bracket, open },
            },
            Some(_) => self.unexpected(&format!(
                "an operator or the `{}` closing the bracket opened at line {}, column {}",
                if bracket == '(' { ')' } else { ']' },
                open.line,
                open.col
            )),
        }
    }
}

fn parse_decimal(s: &str) -> Option<Q> {
    match s.split_once('.') {
        None => s.parse::<BigInt>().ok().map(Q::from_integer),
        Some((i, f)) => {
            if f.contains('.') {
                return None;
            }
            let digits = format!("{i}{f}");
            let n: BigInt = digits.parse().ok()?;
            let d = num_traits::pow(BigInt::from(10), f.len());
            Some(Q::new(n, d))
        }
    }
}

/// Parse one expression (no `=`).
pub fn parse_expr(src: &str, start: Pos) -> Result<Node, ParseError> {
    let sides = parse_equation(src, start)?;
    if sides.len() != 1 {
        return Err(ParseError {
            pos: start,
            kind: ParseErrorKind::Unexpected {
                found: "`=`".into(),
                expected: "a single expression".into(),
            },
        });
    }
    Ok(sides.into_iter().next().expect("one side"))
}

/// Parse `e1 = e2 = …` into its sides (one side: an expression, read as `= 0`).
pub fn parse_equation(src: &str, start: Pos) -> Result<Vec<Node>, ParseError> {
    let lexer = lex(src, start)?;
    let end = {
        let mut p = start;
        for c in src.chars() {
            if c == '\n' {
                p.line += 1;
                p.col = 1;
            } else {
                p.col += 1;
            }
        }
        p
    };
    let mut p = Parser {
        toks: lexer.toks,
        at: 0,
        end,
        depth: 0,
    };
    let mut sides = vec![p.expr()?];
    while p.eat('=') {
        sides.push(p.expr()?);
    }
    for side in &sides {
        let (degree, terms) = side.expansion_bound();
        for (value, limit, what) in [
            (degree, MAX_DEGREE, "in total degree when expanded"),
            (terms, MAX_TERMS, "terms when expanded"),
        ] {
            if value > limit {
                return Err(ParseError {
                    pos: start,
                    kind: ParseErrorKind::TooLarge { what, limit },
                });
            }
        }
    }
    if p.at < p.toks.len() {
        if let Some(Tok::Op(c @ (')' | ']'))) = p.peek() {
            return Err(ParseError {
                pos: p.pos(),
                kind: ParseErrorKind::Unexpected {
                    found: format!("`{c}`"),
                    expected: "no closing bracket here: it has no opening partner".into(),
                },
            });
        }
        return Err(p.unexpected("an operator (+ - * / ^ =) or the end of the expression"));
    }
    Ok(sides)
}

/// C(n + t − 1, t − 1), the number of monomials of degree n in t variables: the most terms
/// a sum of t terms can have at the power n (saturating).
fn multinomial_terms(t: u64, n: u64) -> u64 {
    if t <= 1 || n == 0 {
        return 1;
    }
    let k = (t - 1).min(n);
    let mut acc: u128 = 1;
    for i in 1..=k as u128 {
        acc = acc * (n as u128 + t as u128 - 1 - k as u128 + i) / i;
        if acc > u64::MAX as u128 {
            return u64::MAX;
        }
    }
    acc as u64
}

impl Node {
    /// An upper bound on the total degree and the number of terms of the expanded value,
    /// from the tree alone (saturating), so that a size limit is checked before any work.
    pub fn expansion_bound(&self) -> (u64, u64) {
        match self {
            Node::Num(..) => (0, 1),
            Node::Name(..) => (1, 1),
            Node::Neg(x) | Node::Group(x, _) => x.expansion_bound(),
            Node::Add(a, b) | Node::Sub(a, b) => {
                let ((da, ta), (db, tb)) = (a.expansion_bound(), b.expansion_bound());
                (da.max(db), ta.saturating_add(tb))
            }
            Node::Mul(a, b) | Node::Div(a, b, _) => {
                let ((da, ta), (db, tb)) = (a.expansion_bound(), b.expansion_bound());
                (da.saturating_add(db), ta.saturating_mul(tb))
            }
            Node::Pow(b, n, _) => {
                let (d, t) = b.expansion_bound();
                let n = n.unsigned_abs();
                (d.saturating_mul(n), multinomial_terms(t, n))
            }
            Node::Call(f, args, _) => match (f.as_str(), args.as_slice()) {
                // sin(k x), cos(k x): a polynomial of degree |k| in sin x, cos x
                ("sin" | "cos", [arg]) => {
                    let k = match arg {
                        Node::Mul(c, _) => match &**c {
                            Node::Num(q, _) => q
                                .to_integer()
                                .magnitude()
                                .to_u64_digits()
                                .first()
                                .copied()
                                .unwrap_or(0)
                                .max(1),
                            _ => 1,
                        },
                        _ => 1,
                    };
                    (k, k + 1)
                }
                _ => (1, 1),
            },
        }
    }

    /// Evaluate into an exact expression, reduced modulo the context's relations.
    pub fn eval(&self, ctx: &Context) -> Result<Expr, ParseError> {
        Ok(ctx.reduce(&self.eval_raw(ctx)?))
    }

    fn eval_raw(&self, ctx: &Context) -> Result<Expr, ParseError> {
        Ok(match self {
            Node::Num(q, _) => Expr::rational(q.clone()),
            Node::Name(n, p) => eval_name(n, *p, ctx)?,
            Node::Neg(x) => x.eval_raw(ctx)?.neg(),
            Node::Add(a, b) => a.eval_raw(ctx)?.add(&b.eval_raw(ctx)?),
            Node::Sub(a, b) => a.eval_raw(ctx)?.sub(&b.eval_raw(ctx)?),
            Node::Mul(a, b) => a.eval_raw(ctx)?.mul(&b.eval_raw(ctx)?),
            Node::Div(a, b, p) => {
                let d = ctx.reduce(&b.eval_raw(ctx)?);
                // ctx.invert also rationalises declared roots: 1/w = w/w²
                let inv = ctx.invert(&d).ok_or_else(|| ParseError {
                    pos: *p,
                    kind: ParseErrorKind::NotInvertible(print::plain(&d)),
                })?;
                a.eval_raw(ctx)?.mul(&inv)
            }
            Node::Pow(b, n, p) => {
                if n.unsigned_abs() > MAX_EXPONENT {
                    return Err(ParseError {
                        pos: *p,
                        kind: ParseErrorKind::BadArgument {
                            function: "^".into(),
                            needed: format!("an exponent of at most {MAX_EXPONENT} in size"),
                        },
                    });
                }
                let base = b.eval_raw(ctx)?;
                if *n >= 0 {
                    base.pow(*n as u32)
                } else {
                    let base = ctx.reduce(&base);
                    base.inverse(&ctx.nonzero)
                        .map_err(|_| ParseError {
                            pos: *p,
                            kind: ParseErrorKind::NotInvertible(print::plain(&base)),
                        })?
                        .pow(n.unsigned_abs() as u32)
                }
            }
            Node::Group(x, _) => x.eval_raw(ctx)?,
            Node::Call(f, args, p) => eval_call(f, args, *p, ctx)?,
        })
    }

    /// LaTeX of the tree as written.
    pub fn latex(&self) -> String {
        match self {
            Node::Num(_, text) => text.clone(),
            Node::Name(n, _) => latex_name(n),
            Node::Neg(x) => format!("-{}", x.latex()),
            Node::Add(a, b) => format!("{} + {}", a.latex(), b.latex()),
            Node::Sub(a, b) => format!("{} - {}", a.latex(), b.latex()),
            Node::Mul(..) | Node::Div(..) => product_latex(self),
            Node::Pow(b, n, _) => match &**b {
                Node::Call(f, args, _) if f == "sin" || f == "cos" => {
                    format!("\\{f}^{{{n}}} {}", trig_arg_latex(&args[0]))
                }
                Node::Name(..) | Node::Num(..) | Node::Group(..) | Node::Call(..) => {
                    let t = b.latex();
                    if t.contains('_') || t.contains('\'') {
                        format!("{{{t}}}^{{{n}}}")
                    } else {
                        format!("{t}^{{{n}}}")
                    }
                }
                _ => format!("\\left({}\\right)^{{{n}}}", b.latex()),
            },
            Node::Call(f, args, _) => match (f.as_str(), args.as_slice()) {
                ("sin" | "cos", [x]) => format!("\\{f} {}", trig_arg_latex(x)),
                _ => {
                    let inner: Vec<String> = args.iter().map(|a| strip_group(a).latex()).collect();
                    latex_call(f, &inner)
                }
            },
            Node::Group(x, '[') => format!("\\left[{}\\right]", x.latex()),
            Node::Group(x, _) => format!("\\left({}\\right)", x.latex()),
        }
    }
}

/// The factors of a product or quotient as written, each with whether it divides:
/// `1/3*x^2/m*(1 - a)/b` is `1, x^2, (1 - a)` over `3, m, b`.
fn product_factors<'a>(n: &'a Node, below: bool, out: &mut Vec<(&'a Node, bool)>) {
    match n {
        Node::Mul(a, b) => {
            product_factors(a, below, out);
            product_factors(b, below, out);
        }
        Node::Div(a, b, _) => {
            product_factors(a, below, out);
            match &**b {
                Node::Group(inner, '(') if matches!(**inner, Node::Mul(..) | Node::Div(..)) => {
                    product_factors(inner, !below, out)
                }
                other => product_factors(other, !below, out),
            }
        }
        other => out.push((other, below)),
    }
}

/// Factors joined the way the paper writes a product: numbers first, `\cdot` before a
/// number or a sign, a thin space otherwise; a factor `1` is dropped beside others.
fn join_factors(factors: &[&Node], alone: bool) -> String {
    let mut numbers: Vec<&Node> = factors
        .iter()
        .copied()
        .filter(|f| matches!(f, Node::Num(..)))
        .collect();
    let rest: Vec<&Node> = factors
        .iter()
        .copied()
        .filter(|f| !matches!(f, Node::Num(..)))
        .collect();
    if numbers.len() + rest.len() > 1 {
        numbers.retain(|f| !matches!(f, Node::Num(_, t) if t == "1"));
    }
    let mut out = String::new();
    let count = numbers.len() + rest.len();
    for (i, f) in numbers.iter().chain(rest.iter()).enumerate() {
        let t = match f {
            // a sum or a sign inside a product needs its parentheses back
            Node::Add(..) | Node::Sub(..) => format!("\\left({}\\right)", f.latex()),
            Node::Neg(_) if i > 0 => format!("\\left({}\\right)", f.latex()),
            // a lone bracketed factor over a fraction bar loses its brackets
            Node::Group(inner, '(') if alone && count == 1 => inner.latex(),
            _ => f.latex(),
        };
        if i > 0 {
            let numeric = t.starts_with(|c: char| c.is_ascii_digit() || c == '-');
            out.push_str(if numeric { " \\cdot " } else { "\\, " });
        }
        out.push_str(&t);
    }
    if out.is_empty() { "1".into() } else { out }
}

/// A product or quotient as one fraction: `\frac{numerator factors}{denominator factors}`.
fn product_latex(n: &Node) -> String {
    let mut factors = Vec::new();
    product_factors(n, false, &mut factors);
    let num: Vec<&Node> = factors.iter().filter(|f| !f.1).map(|f| f.0).collect();
    let den: Vec<&Node> = factors.iter().filter(|f| f.1).map(|f| f.0).collect();
    if den.is_empty() {
        return join_factors(&num, false);
    }
    // a rational coefficient in front, as the paper writes it: \frac{1}{2}\, (…), not \frac{(…)}{2}
    let is_num = |f: &&Node| matches!(f, Node::Num(..));
    if den.iter().all(is_num) && num.iter().any(is_num) && !num.iter().all(is_num) {
        let numbers: Vec<&Node> = num.iter().copied().filter(is_num).collect();
        let rest: Vec<&Node> = num.iter().copied().filter(|f| !is_num(f)).collect();
        return format!(
            "\\frac{{{}}}{{{}}}\\, {}",
            join_factors(&numbers, true),
            join_factors(&den, true),
            join_factors(&rest, false)
        );
    }
    // a leading sign goes in front of the fraction
    let (sign, num): (&str, Vec<&Node>) = match num.first() {
        Some(Node::Neg(x)) => (
            "-",
            std::iter::once(&**x)
                .chain(num[1..].iter().copied())
                .collect(),
        ),
        _ => ("", num),
    };
    format!(
        "{sign}\\frac{{{}}}{{{}}}",
        join_factors(&num, true),
        join_factors(&den, true)
    )
}

fn strip_group(n: &Node) -> &Node {
    match n {
        Node::Group(x, _) => x,
        other => other,
    }
}

fn trig_arg_latex(arg: &Node) -> String {
    match arg {
        Node::Name(..) | Node::Mul(..) => arg.latex().replace("\\, ", ""),
        _ => format!("\\left({}\\right)", arg.latex()),
    }
}

fn eval_name(n: &str, p: Pos, ctx: &Context) -> Result<Expr, ParseError> {
    let s = ctx.resolve_alias(Sym::new(n));
    if let Some((k, angle)) = ctx.angle_alias_of(s) {
        return Ok(Expr::symbol(angle).scale(&Q::from_integer(BigInt::from(k))));
    }
    // jets of an angle alias: u_ss = 2·phi_ss
    if let Some(i) = n.rfind('_') {
        let (base, suffix) = (&n[..i], &n[i + 1..]);
        if !suffix.is_empty()
            && suffix.chars().all(|c| c == 's')
            && let Some((k, angle)) = ctx.angle_alias_of(Sym::new(base))
        {
            let jet = ctx.jet(angle, suffix.len() as u32);
            return Ok(Expr::symbol(jet).scale(&Q::from_integer(BigInt::from(k))));
        }
        // jets of an alias: kappa0 → k0 has no jets; F_1,s style names are not aliased.
    }
    if !ctx.is_known(s) {
        return Err(ParseError {
            pos: p,
            kind: ParseErrorKind::UnknownSymbol(n.to_string()),
        });
    }
    Ok(Expr::symbol(s))
}

fn eval_call(f: &str, args: &[Node], p: Pos, ctx: &Context) -> Result<Expr, ParseError> {
    let bad = |needed: &str| ParseError {
        pos: p,
        kind: ParseErrorKind::BadArgument {
            function: f.to_string(),
            needed: needed.to_string(),
        },
    };
    if f == "cross" {
        // cross(u, v) of two declared vector names, kept as one symbol `cross(u,v)`.
        return match args {
            [Node::Name(u, pu), Node::Name(v, pv)] => {
                for (n, p) in [(u, pu), (v, pv)] {
                    if !ctx.is_known(Sym::new(n)) {
                        return Err(ParseError {
                            pos: *p,
                            kind: ParseErrorKind::UnknownSymbol(n.clone()),
                        });
                    }
                }
                Ok(Expr::symbol(Sym::new(&format!("cross({u},{v})"))))
            }
            _ => Err(bad("two vector names, as in cross(d3, F)")),
        };
    }
    if args.len() != 1 {
        return Err(bad("a single argument"));
    }
    match f {
        "sin" | "cos" => {
            let arg = ctx.reduce(&args[0].eval_raw(ctx)?);
            let (n, angle) = trig::as_angle_multiple(&arg, ctx)
                .filter(|(n, _)| n.unsigned_abs() <= MAX_EXPONENT)
                .ok_or_else(|| {
                    bad("an integer multiple (at most 64) of a declared angle, such as 2*phi")
                })?;
            Ok(if f == "sin" {
                trig::sin_multiple(n, angle, ctx)
            } else {
                trig::cos_multiple(n, angle, ctx)
            })
        }
        "sqrt" => {
            let arg = ctx.reduce(&args[0].eval_raw(ctx)?);
            for root in ctx.roots() {
                if ctx.reduce(&arg.sub(&root.radicand)).is_zero() {
                    return Ok(Expr::symbol(root.sym));
                }
                // sqrt(1/r) = w / r
                if let Ok(inv) = root.radicand.inverse(&ctx.nonzero)
                    && ctx.reduce(&arg.sub(&inv)).is_zero()
                {
                    return Ok(Expr::symbol(root.sym).mul(&inv));
                }
            }
            if let Some(c) = arg.as_constant()
                && let Some(r) = rational_sqrt(&c)
            {
                return Ok(Expr::rational(r));
            }
            // a square times a declared radicand (or a product of two), with the square's
            // sign decided by the declarations: sqrt(b*(1 - a)) = b*w for b > 0
            if let Some(v) = ctx.sqrt_of(&arg) {
                return Ok(v);
            }
            Err(bad(
                "a declared radicand (or its reciprocal, or a square of declared-positive quantities times one or two of them), or a perfect rational square",
            ))
        }
        f if f == "K" || f == "E" || {
            let (k, e) = ctx.complete_integrals();
            f == k.name() || f == e.name()
        } =>
        {
            let s = Sym::new(f);
            if !ctx.is_known(s) {
                return Err(ParseError {
                    pos: p,
                    kind: ParseErrorKind::UnknownSymbol(f.to_string()),
                });
            }
            match &args[0] {
                Node::Name(..) => Ok(Expr::symbol(s)),
                _ => Err(bad("the name of the modulus")),
            }
        }
        _ => Err(ParseError {
            pos: p,
            kind: ParseErrorKind::UnknownFunction(f.to_string()),
        }),
    }
}

fn rational_sqrt(c: &Q) -> Option<Q> {
    if c < &Q::zero() {
        return None;
    }
    let n = c.numer().sqrt();
    let d = c.denom().sqrt();
    let r = Q::new(n, d);
    if &(&r * &r) == c { Some(r) } else { None }
}

/// Parse and evaluate `lhs = rhs` (or a lone expression) into `lhs − rhs`, with a chained
/// `a = b = c` giving `[a − b, a − c]` (every side equal to the first).
pub fn parse_equations(
    src: &str,
    start: Pos,
    ctx: &Context,
) -> Result<(Vec<Node>, Vec<Expr>), AlgebraError> {
    let sides = parse_equation(src, start)?;
    let values: Vec<Expr> = sides
        .iter()
        .map(|s| s.eval(ctx))
        .collect::<Result<_, _>>()?;
    let eqs = if values.len() == 1 {
        values
    } else {
        values[1..]
            .iter()
            .map(|v| ctx.reduce(&values[0].sub(v)))
            .collect()
    };
    Ok((sides, eqs))
}

/// Parse a lone expression and evaluate it.
pub fn parse(src: &str, ctx: &Context) -> Result<Expr, AlgebraError> {
    Ok(parse_expr(src, Pos { line: 1, col: 1 })?.eval(ctx)?)
}

/// Split at `sep` outside brackets, keeping the pieces' positions (by length).
pub(crate) fn split_top_level(s: &str, sep: char) -> Vec<&str> {
    let mut out = Vec::new();
    let mut depth = 0i32;
    let mut start = 0;
    for (i, c) in s.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            c if c == sep && depth == 0 => {
                out.push(&s[start..i]);
                start = i + c.len_utf8();
            }
            _ => {}
        }
    }
    out.push(&s[start..]);
    if out.iter().all(|p| p.trim().is_empty()) {
        return Vec::new();
    }
    out
}

#[cfg(test)]
mod latex_tests {
    use super::*;

    fn tex(src: &str) -> String {
        parse_expr(src, Pos { line: 1, col: 1 })
            .expect("parses")
            .latex()
    }

    #[test]
    fn a_product_or_quotient_is_one_fraction() {
        // no nested \frac and no factor 1 (the old report's energy-inequality and period-d)
        assert_eq!(
            tex("1/3*kappa0^2/m*(1 - a)/b*d"),
            "\\frac{{\\kappa_{0}}^{2}\\, \\left(1 - a\\right)\\, d}{3\\, m\\, b}"
        );
        assert_eq!(
            tex("sqrt(b/(1 - a))*1/k0*4*m*K"),
            "\\frac{4\\, \\sqrt{\\frac{b}{1 - a}}\\, m\\, K(m)}{k_{0}}"
        );
        assert_eq!(tex("1/2*(x + y)"), "\\frac{1}{2}\\, \\left(x + y\\right)");
        assert_eq!(tex("cross(q3, G)"), "q_{3} \\times G");
    }
}
