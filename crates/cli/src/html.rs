//! A markdown report as one self-contained HTML page: tables, the plots
//! inline as SVG (each `![..](NAME.png)` replaced by `NAME.svg` from the
//! report's folder), and a stylesheet for screen and print.

use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd, html};
use std::path::Path;

const STYLE: &str = "body{font-family:'DejaVu Sans',Arial,sans-serif;max-width:60em;margin:2em auto;padding:0 1em;color:#111;line-height:1.4}\
table{border-collapse:collapse;margin:0.8em 0;font-size:0.9em}\
th,td{border:1px solid #999;padding:0.2em 0.5em;text-align:left;vertical-align:top}\
th{background:#eee}\
h1{border-bottom:2px solid #333}h2{border-bottom:1px solid #999;margin-top:2em}\
figure{margin:1em 0}figure svg{max-width:100%;height:auto}\
@media print{body{max-width:none;margin:0;font-size:10pt}h2{break-before:page}table,figure{break-inside:avoid}}";

/// The HTML page of the markdown `md`, titled `title`, with the plots of
/// `dir` inline.
pub fn page(title: &str, md: &str, dir: &Path) -> Result<String, String> {
    let mut events = vec![];
    let mut skipping = false;
    for e in Parser::new_ext(md, Options::ENABLE_TABLES) {
        match e {
            Event::Start(Tag::Image { dest_url, .. }) => {
                let svg = Path::new(dest_url.as_ref()).with_extension("svg");
                let path = dir.join(&svg);
                let text = std::fs::read_to_string(&path)
                    .map_err(|err| format!("{}: {err}", path.display()))?;
                // The SVG's own XML declaration has no place inside HTML.
                let body = text
                    .find("<svg")
                    .map_or(text.as_str(), |i| &text[i..])
                    .to_string();
                events.push(Event::Html(
                    format!("<figure data-plot=\"{}\">{body}</figure>", svg.display()).into(),
                ));
                skipping = true;
            }
            Event::End(TagEnd::Image) => skipping = false,
            _ if skipping => {}
            e => events.push(e),
        }
    }
    let mut body = String::new();
    html::push_html(&mut body, events.into_iter());
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n{body}</body>\n</html>\n",
        escape(title)
    ))
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
