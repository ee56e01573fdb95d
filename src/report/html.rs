//! The report as one self-contained HTML file: the Markdown report read with pulldown-cmark,
//! its LaTeX written as MathML (pulldown-latex, MathML Core: browsers render it without
//! scripts or fonts from the network), its figures inlined as SVG, and each heading given
//! the id GitHub gives it, so the same `#anchor` links work in both.

use super::markdown::github_slug;
use pulldown_cmark::{CodeBlockKind, CowStr, Event, Options, Parser, Tag, TagEnd};
use pulldown_latex::config::DisplayMode;
use pulldown_latex::{RenderConfig, Storage};
use std::collections::HashMap;
use std::fmt;

/// Why the HTML could not be written.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum HtmlError {
    /// A math span is not LaTeX the MathML writer reads.
    Math {
        /// The span.
        latex: String,
        /// What the parser said.
        message: String,
    },
    /// The Markdown shows a figure that was not given.
    MissingFigure(String),
}

impl fmt::Display for HtmlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HtmlError::Math { latex, message } => {
                write!(
                    f,
                    "the math `{latex}` cannot be written as MathML: {message}"
                )
            }
            HtmlError::MissingFigure(name) => {
                write!(
                    f,
                    "the report shows figure `{name}`, which was not generated"
                )
            }
        }
    }
}

impl std::error::Error for HtmlError {}

const STYLE: &str = "body{font-family:Georgia,'DejaVu Serif',serif;max-width:72rem;margin:2rem auto;padding:0 1rem;line-height:1.45;color:#1b1b1b}\
h1,h2,h3{font-family:'DejaVu Sans',Helvetica,sans-serif;line-height:1.2}h3{margin-top:2.2rem;border-top:1px solid #ddd;padding-top:.8rem}\
table{border-collapse:collapse;margin:1rem 0;font-size:.92rem;display:block;overflow-x:auto;max-width:100%}th,td{border:1px solid #bbb;padding:.25rem .5rem;vertical-align:top}th{background:#f0f0f0}\
code{font-family:'DejaVu Sans Mono',monospace;font-size:.88em;background:#f4f4f4;padding:0 .2em}\
math{font-family:'Latin Modern Math','STIX Two Math','DejaVu Math TeX Gyre',math}\
math[display=block]{margin:.6rem 0;overflow-x:auto;overflow-y:hidden;max-width:100%}\
blockquote{border-left:3px solid #bbb;margin-left:0;padding-left:1rem;color:#333}\
figure{margin:1.5rem 0}figure svg{max-width:100%;height:auto}figcaption{font-size:.92rem;max-width:56rem}\
a{color:#0b5cad}p{overflow-x:auto;overflow-y:hidden;padding:.15em 0}";

fn mathml(latex: &str, display: bool) -> Result<String, HtmlError> {
    let storage = Storage::new();
    if let Some(e) = pulldown_latex::Parser::new(latex, &storage).find_map(Result::err) {
        return Err(HtmlError::Math {
            latex: latex.to_string(),
            message: e.to_string(),
        });
    }
    let storage = Storage::new();
    let parser = pulldown_latex::Parser::new(latex, &storage);
    let config = RenderConfig {
        display_mode: if display {
            DisplayMode::Block
        } else {
            DisplayMode::Inline
        },
        annotation: Some(latex),
        ..RenderConfig::default()
    };
    let mut out = String::new();
    pulldown_latex::push_mathml(&mut out, parser, config).map_err(|e| HtmlError::Math {
        latex: latex.to_string(),
        message: e.to_string(),
    })?;
    Ok(out)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The HTML page of a Markdown report whose figures (`figures/NAME`) are given as
/// `(NAME, svg)`.
pub fn render(
    markdown: &str,
    title: &str,
    figures: &[(String, String)],
) -> Result<String, HtmlError> {
    let options = Options::ENABLE_TABLES | Options::ENABLE_MATH | Options::ENABLE_STRIKETHROUGH;
    let mut events: Vec<Event> = Vec::new();
    let mut slugs: HashMap<String, usize> = HashMap::new();
    let mut heading: Option<(Tag, Vec<Event>, String)> = None;
    let mut math_block: Option<String> = None;
    let mut image: Option<(String, String)> = None;
    for ev in Parser::new_ext(markdown, options) {
        if let Some(block) = math_block.as_mut() {
            match ev {
                Event::Text(t) => block.push_str(&t),
                Event::End(TagEnd::CodeBlock) => {
                    let tex = math_block.take().unwrap_or_default();
                    events.push(Event::Html(CowStr::from(mathml(tex.trim(), true)?)));
                }
                _ => {}
            }
            continue;
        }
        if let Some((_, alt)) = image.as_mut() {
            match ev {
                Event::Text(t) | Event::Code(t) | Event::InlineMath(t) => alt.push_str(&t),
                Event::End(TagEnd::Image) => {
                    let (url, alt) = image.take().unwrap_or_default();
                    let name = url.strip_prefix("figures/").unwrap_or(&url);
                    let svg = figures
                        .iter()
                        .find(|(n, _)| n == name)
                        .map(|(_, s)| s.as_str())
                        .ok_or_else(|| HtmlError::MissingFigure(name.to_string()))?;
                    let svg = svg
                        .trim_start()
                        .strip_prefix("<?xml version=\"1.0\" encoding=\"UTF-8\"?>")
                        .unwrap_or(svg);
                    // the caption is the paragraph after the image; the title labels the figure
                    events.push(Event::InlineHtml(CowStr::from(format!(
                        "<figure role=\"img\" aria-label=\"{}\">{svg}</figure>",
                        escape(&alt)
                    ))));
                }
                _ => {}
            }
            continue;
        }
        let ev = match ev {
            Event::InlineMath(m) => Event::InlineHtml(CowStr::from(mathml(&m, false)?)),
            Event::DisplayMath(m) => Event::Html(CowStr::from(mathml(&m, true)?)),
            Event::Start(Tag::CodeBlock(CodeBlockKind::Fenced(lang))) if &*lang == "math" => {
                math_block = Some(String::new());
                continue;
            }
            Event::Start(Tag::Image { dest_url, .. }) => {
                image = Some((dest_url.to_string(), String::new()));
                continue;
            }
            Event::Start(tag @ Tag::Heading { .. }) => {
                heading = Some((tag, Vec::new(), String::new()));
                continue;
            }
            other => other,
        };
        if let Some((tag, inner, text)) = heading.as_mut() {
            if let Event::End(TagEnd::Heading(_)) = ev {
                let slug = github_slug(text);
                let n = slugs.entry(slug.clone()).or_insert(0);
                let id = if *n == 0 {
                    slug.clone()
                } else {
                    format!("{slug}-{n}")
                };
                *n += 1;
                let tag = match tag.clone() {
                    Tag::Heading {
                        level,
                        classes,
                        attrs,
                        ..
                    } => Tag::Heading {
                        level,
                        id: Some(CowStr::from(id)),
                        classes,
                        attrs,
                    },
                    other => other,
                };
                events.push(Event::Start(tag));
                events.append(inner);
                events.push(ev);
                heading = None;
            } else {
                if let Event::Text(t) | Event::Code(t) = &ev {
                    text.push_str(t);
                }
                inner.push(ev);
            }
            continue;
        }
        events.push(ev);
    }
    let mut body = String::new();
    pulldown_cmark::html::push_html(&mut body, events.into_iter());
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n{body}</body>\n</html>\n",
        escape(title)
    ))
}
