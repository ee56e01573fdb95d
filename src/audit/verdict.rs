//! The four verdicts of an audit step, ordered from best to worst.

use std::fmt;

/// How a printed equation stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Verdict {
    /// It follows (up to a nonzero factor).
    Holds,
    /// It follows only when read under a declared convention.
    Convention,
    /// The printed form is wrong, but the paper's next step uses the right one.
    Typo,
    /// It does not follow.
    Fails,
}

impl Verdict {
    /// The verdict's word.
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::Convention => "convention",
            Verdict::Typo => "typo",
            Verdict::Fails => "fails",
        }
    }

    /// Read a verdict word.
    pub fn parse(w: &str) -> Option<Verdict> {
        match w {
            "holds" => Some(Verdict::Holds),
            "convention" => Some(Verdict::Convention),
            "typo" => Some(Verdict::Typo),
            "fails" => Some(Verdict::Fails),
            _ => None,
        }
    }

    /// All verdicts, best first.
    pub const ALL: [Verdict; 4] = [
        Verdict::Holds,
        Verdict::Convention,
        Verdict::Typo,
        Verdict::Fails,
    ];
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}
