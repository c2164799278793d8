//! Writing results: JSON and CSV to stdout or to files, atomically.
//!
//! A file is written to a temporary sibling and renamed into place, so a
//! failure never leaves a half-written result behind.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// Writes `bytes` to `path` atomically (temporary file, then rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .ok_or_else(|| std::io::Error::other(format!("not a file path: {}", path.display())))?;
    let tmp = dir.join(format!(
        ".{}.tmp{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", path.display())))
}

/// Serialises `value` as pretty JSON to stdout. A closed pipe (as with
/// `| head`) ends the output quietly instead of panicking.
pub fn print_json<T: serde::Serialize>(value: &T) -> crate::CliResult {
    let s = serde_json::to_string_pretty(value)?;
    print_text(&format!("{s}\n"))
}

/// Writes text to stdout; a closed pipe ends the output quietly.
pub fn print_text(s: &str) -> crate::CliResult {
    let mut out = std::io::stdout().lock();
    match out.write_all(s.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => Ok(r?),
    }
}

/// Appends a formatted line to a `String` (the readable output is built in
/// memory and written once with [`print_text`], so no write can panic).
#[macro_export]
macro_rules! outln {
    ($buf:expr) => { $buf.push('\n') };
    ($buf:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($buf, $($arg)*);
    }};
}

/// A readable table: a header of names, a line of units, and right-aligned
/// columns as wide as their widest cell.
pub fn aligned_table(names: &[&str], units: &[&str], rows: &[Vec<String>]) -> String {
    let n = names.len();
    let mut width: Vec<usize> = (0..n)
        .map(|j| {
            let u = units.get(j).map_or(0, |u| u.chars().count());
            names[j].chars().count().max(u)
        })
        .collect();
    for r in rows {
        for (j, c) in r.iter().enumerate().take(n) {
            width[j] = width[j].max(c.chars().count());
        }
    }
    let fmt_line = |cells: &mut dyn Iterator<Item = &str>| -> String {
        let parts: Vec<String> = cells
            .zip(&width)
            .map(|(c, &w)| format!("{c:>w$}"))
            .collect();
        parts.join("  ").trim_end().to_string() + "\n"
    };
    let mut out = fmt_line(&mut names.iter().copied());
    if !units.is_empty() {
        out.push_str(&fmt_line(&mut units.iter().copied()));
    }
    for r in rows {
        out.push_str(&fmt_line(&mut r.iter().map(String::as_str)));
    }
    out
}

/// A number for a readable table: `d` decimals, `-` when missing (NaN).
pub fn fixed(v: f64, d: usize) -> String {
    if v.is_finite() {
        let s = format!("{v:.d$}");
        // No "-0.000": a value that rounds to zero prints unsigned.
        match s.strip_prefix('-') {
            Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
            _ => s,
        }
    } else {
        "-".to_string()
    }
}

/// An optional number for readable output: `d` decimals, `-` when absent.
pub fn opt(v: Option<f64>, d: usize) -> String {
    v.map_or("-".to_string(), |v| fixed(v, d))
}

/// `PREFIX.ext`: the prefix with an extension added (not replaced).
pub fn with_ext(prefix: &Path, ext: &str) -> PathBuf {
    let mut s = prefix.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

/// A number for CSV: full precision, empty for NaN (a missing value).
pub fn format_number(v: f64) -> String {
    if v.is_nan() {
        String::new()
    } else {
        format!("{v}")
    }
}

/// The error of a CSV derived from a result's serde form.
pub type CsvError = Box<dyn std::error::Error + Send + Sync>;

/// A field for a CSV line: quoted when it holds a comma, a quote or a line
/// break (quotes doubled).
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A value's serde form with the order of its fields kept (serde_json's
/// `Value` sorts object keys): each leaf already the text of its cell.
enum Node {
    /// A number at full precision ([`format_number`]).
    Number(String),
    /// A string or a bool.
    Leaf(String),
    /// `null` (and so NaN and `None`): an empty cell.
    Null,
    /// An object's fields in the order they were serialised.
    Map(Vec<(String, Node)>),
    /// An array's items.
    Seq(Vec<Node>),
}

impl Node {
    /// The serde form of `value`, through its JSON text (exact: the
    /// floats are written shortest round-trip and read back bitwise).
    fn of<T: serde::Serialize>(value: &T) -> Result<Self, CsvError> {
        Ok(serde_json::from_str(&serde_json::to_string(value)?)?)
    }
}

impl<'de> serde::Deserialize<'de> for Node {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Node;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a JSON value")
            }
            fn visit_bool<E>(self, v: bool) -> Result<Node, E> {
                Ok(Node::Leaf(v.to_string()))
            }
            fn visit_i64<E>(self, v: i64) -> Result<Node, E> {
                Ok(Node::Number(v.to_string()))
            }
            fn visit_u64<E>(self, v: u64) -> Result<Node, E> {
                Ok(Node::Number(v.to_string()))
            }
            fn visit_f64<E>(self, v: f64) -> Result<Node, E> {
                Ok(Node::Number(format_number(v)))
            }
            fn visit_str<E>(self, v: &str) -> Result<Node, E> {
                Ok(Node::Leaf(v.to_string()))
            }
            fn visit_unit<E>(self) -> Result<Node, E> {
                Ok(Node::Null)
            }
            fn visit_none<E>(self) -> Result<Node, E> {
                Ok(Node::Null)
            }
            fn visit_some<D: serde::Deserializer<'de>>(self, d: D) -> Result<Node, D::Error> {
                serde::Deserialize::deserialize(d)
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut a: A) -> Result<Node, A::Error> {
                let mut items = Vec::new();
                while let Some(x) = a.next_element()? {
                    items.push(x);
                }
                Ok(Node::Seq(items))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, mut a: A) -> Result<Node, A::Error> {
                let mut fields = Vec::new();
                while let Some(kv) = a.next_entry::<String, Node>()? {
                    fields.push(kv);
                }
                Ok(Node::Map(fields))
            }
        }
        d.deserialize_any(V)
    }
}

/// A value's leaves, each under its path (object keys and array indices
/// joined by `.`), in the order of its fields; `null` as an empty cell.
fn leaves(prefix: &str, v: Node, out: &mut Vec<(String, String)>) {
    let key = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match v {
        Node::Map(m) => {
            for (k, x) in m {
                leaves(&key(&k), x, out);
            }
        }
        Node::Seq(a) => {
            for (i, x) in a.into_iter().enumerate() {
                leaves(&key(&i.to_string()), x, out);
            }
        }
        Node::Number(s) | Node::Leaf(s) => out.push((prefix.to_string(), s)),
        Node::Null => out.push((prefix.to_string(), String::new())),
    }
}

/// The order of the columns a record does not lead with.
#[derive(Clone, Copy, PartialEq)]
enum Order {
    /// By name.
    ByName,
    /// As the records' fields are serialised (first appearance).
    Fields,
}

/// Records as CSV lines, the columns their leaves: `lead` first, the
/// others in `order`; a record without a column leaves its cell empty.
fn table<T: serde::Serialize>(
    records: &[T],
    lead: &[&str],
    order: Order,
) -> Result<String, CsvError> {
    let mut columns: Vec<String> = lead.iter().map(|c| c.to_string()).collect();
    let mut rows = Vec::with_capacity(records.len());
    for r in records {
        let mut cells = Vec::new();
        leaves("", Node::of(r)?, &mut cells);
        for (k, _) in &cells {
            if !columns.contains(k) {
                columns.push(k.clone());
            }
        }
        rows.push(cells);
    }
    if order == Order::ByName {
        columns[lead.len()..].sort();
    }
    let mut out = columns
        .iter()
        .map(|c| csv_field(c))
        .collect::<Vec<_>>()
        .join(",");
    out.push('\n');
    for cells in rows {
        let line: Vec<String> = columns
            .iter()
            .map(|c| {
                cells
                    .iter()
                    .find(|(k, _)| k == c)
                    .map_or(String::new(), |(_, v)| csv_field(v))
            })
            .collect();
        out.push_str(&line.join(","));
        out.push('\n');
    }
    Ok(out)
}

/// Records as CSV, the columns derived from their serde form: every leaf
/// of each record (nested fields named `outer.inner`, array items
/// `name.0`, `name.1`, ...), the columns named in `lead` first, the others
/// in the order of their names; a record without a column leaves its cell
/// empty. Numbers keep full precision ([`format_number`]), `null` (and so
/// NaN) is an empty cell.
pub fn csv_records<T: serde::Serialize>(records: &[T], lead: &[&str]) -> Result<String, CsvError> {
    table(records, lead, Order::ByName)
}

/// Records as CSV, a column per leaf of their serde form (as
/// [`csv_records`]) in the order the records' fields are serialised: the
/// header is the record type's field names, in declaration order.
pub fn csv_rows<T: serde::Serialize>(records: &[T]) -> Result<String, CsvError> {
    table(records, &[], Order::Fields)
}

/// A result's parallel arrays as CSV columns, derived from its serde form:
/// every top-level field that is an array as long as the field `index`
/// (numbers or nulls) becomes a column, `index` first and the others in
/// the order of the fields; `null` an empty cell.
pub fn csv_columns<T: serde::Serialize>(value: &T, index: &str) -> Result<String, CsvError> {
    let Node::Map(fields) = Node::of(value)? else {
        return Err(CsvError::from("a CSV of columns needs a record"));
    };
    let n = fields
        .iter()
        .find(|(k, _)| k == index)
        .and_then(|(_, c)| match c {
            Node::Seq(a) => Some(a.len()),
            _ => None,
        })
        .ok_or_else(|| CsvError::from(format!("no column {index:?}")))?;
    // The index first, then the other columns in the order of the fields.
    let mut cols: Vec<(String, Vec<String>)> = fields
        .into_iter()
        .filter_map(|(k, c)| match c {
            Node::Seq(a) if a.len() == n => a
                .into_iter()
                .map(|x| match x {
                    Node::Number(s) => Some(s),
                    Node::Null => Some(String::new()),
                    _ => None,
                })
                .collect::<Option<Vec<String>>>()
                .map(|a| (k, a)),
            _ => None,
        })
        .collect();
    cols.sort_by_key(|(k, _)| k.as_str() != index);
    let mut out = cols
        .iter()
        .map(|(k, _)| csv_field(k))
        .collect::<Vec<_>>()
        .join(",");
    out.push('\n');
    for i in 0..n {
        let row: Vec<&str> = cols.iter().map(|(_, a)| a[i].as_str()).collect();
        out.push_str(&row.join(","));
        out.push('\n');
    }
    Ok(out)
}

/// A progress bar on stderr named `what`, driven by a library's
/// `Progress` callback ([`reporter`]): hidden with `quiet`, and by
/// indicatif whenever stderr is not a terminal.
pub fn bar(what: &str, quiet: bool) -> indicatif::ProgressBar {
    if quiet {
        indicatif::ProgressBar::hidden()
    } else {
        progress_bar(0, what)
    }
}

/// The callback that moves `pb` to (done, total).
pub fn reporter(pb: &indicatif::ProgressBar) -> impl Fn(usize, usize) + Sync + '_ {
    move |done, total| {
        pb.set_length(total as u64);
        pb.set_position(done as u64);
    }
}

/// Parses a list of numbers: `a:b:step` (inclusive of b within round-off)
/// or `v1,v2,...`.
pub fn parse_range(s: &str) -> Result<Vec<f64>, String> {
    capsize::ranges::parse_range(s).map_err(|e| e.to_string())
}

/// `s` with its first letter upper-case, for a sentence from a library
/// message.
pub fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map_or(String::new(), |f| f.to_uppercase().chain(c).collect())
}

/// The process-wide Ctrl-C flag, armed once.
pub(crate) fn cancel_flag() -> &'static AtomicBool {
    static CANCEL: AtomicBool = AtomicBool::new(false);
    static ARMED: std::sync::Once = std::sync::Once::new();
    ARMED.call_once(|| {
        // Without a handler Ctrl-C still kills the process; results already
        // streamed are safe either way.
        let _ = ctrlc::set_handler(|| CANCEL.store(true, Ordering::Relaxed));
    });
    &CANCEL
}

/// A progress bar of `total` steps named `what`.
pub(crate) fn progress_bar(total: u64, what: &str) -> indicatif::ProgressBar {
    let pb = indicatif::ProgressBar::new(total);
    let style = indicatif::ProgressStyle::with_template(
        "{msg} [{bar:40}] {percent:>3}% {elapsed_precise} eta {eta}",
    )
    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
    .progress_chars("=> ");
    pb.set_style(style);
    pb.set_message(what.to_string());
    pb
}

/// The heading β in words: "β = 180° (head sea)".
pub(crate) fn heading_words(beta: f64) -> String {
    let what = if beta == 0.0 {
        " (following sea)"
    } else if beta == 180.0 {
        " (head sea)"
    } else if beta == 90.0 || beta == 270.0 {
        " (beam sea)"
    } else {
        ""
    };
    format!("β = {}°{what}", format_number(beta))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_parse_inclusively_and_reject_nonsense() {
        assert_eq!(parse_range("0:10:5").unwrap(), vec![0.0, 5.0, 10.0]);
        assert_eq!(parse_range("0:0.1:0.0025").unwrap().len(), 41);
        assert_eq!(parse_range("1,2.5").unwrap(), vec![1.0, 2.5]);
        let v = parse_range("0:0.1:0.0025").unwrap();
        assert!((v[40] - 0.1).abs() < 1e-12);
        for bad in [
            "",
            "0:10",
            "0:10:0",
            "10:0:1",
            "a,b",
            "0:1:-1",
            "nan",
            "0:nan:0.1",
            "0:1e9:1e-9",
            "0,,10",
            "0,10,",
            ",",
        ] {
            assert!(parse_range(bad).is_err(), "{bad}");
        }
        assert_eq!(parse_range("10:10:1").unwrap(), vec![10.0]);
    }

    #[test]
    fn records_become_columns_by_their_fields() {
        #[derive(serde::Serialize)]
        struct Inner {
            x: f64,
            tag: Option<&'static str>,
        }
        #[derive(serde::Serialize)]
        struct Rec {
            name: &'static str,
            inner: Option<Inner>,
            centre: [f64; 2],
        }
        let recs = [
            Rec {
                name: "a, b",
                inner: None,
                centre: [0.1, 2.0],
            },
            Rec {
                name: "c",
                inner: Some(Inner {
                    x: 1.0 / 3.0,
                    tag: Some("t"),
                }),
                centre: [-1.0, 1e-300],
            },
        ];
        let text = csv_records(&recs, &["name"]).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        // The lead column first, then by name; the first record has no
        // `inner` (null, then the second's leaves), its cells there empty.
        assert_eq!(lines[0], "name,centre.0,centre.1,inner,inner.tag,inner.x");
        assert_eq!(lines[1], "\"a, b\",0.1,2,,,");
        let cells: Vec<&str> = lines[2].split(',').collect();
        assert_eq!(cells[5].parse::<f64>().unwrap(), 1.0 / 3.0);
        assert_eq!(cells[2].parse::<f64>().unwrap(), 1e-300);
        assert_eq!(cells[4], "t");
    }

    #[test]
    fn parallel_arrays_become_columns() {
        #[derive(serde::Serialize)]
        struct R {
            gm: f64,
            heel: Vec<f64>,
            gz: Vec<f64>,
            other: Vec<f64>,
            odd: Option<Vec<f64>>,
        }
        let r = R {
            gm: 1.0,
            heel: vec![0.0, 10.0],
            gz: vec![0.0, 0.25],
            other: vec![1.0],
            odd: None,
        };
        assert_eq!(csv_columns(&r, "heel").unwrap(), "heel,gz\n0,0\n10,0.25\n");
        assert!(csv_columns(&r, "none").is_err());
    }

    #[test]
    fn rows_keep_their_fields_order_and_each_cell_its_kind() {
        #[derive(serde::Serialize)]
        struct Wave {
            h_m: Option<f64>,
            ok: Option<bool>,
        }
        #[derive(serde::Serialize)]
        struct Row {
            zeta: f64,
            k: usize,
            alpha: Option<f64>,
            up: bool,
            #[serde(rename = "F")]
            f: f64,
            #[serde(skip_serializing_if = "Option::is_none")]
            gone: Option<f64>,
            #[serde(flatten)]
            wave: Option<Wave>,
        }
        let rows = [
            Row {
                zeta: 30.0,
                k: 3,
                alpha: None,
                up: true,
                f: f64::NAN,
                gone: None,
                wave: Some(Wave {
                    h_m: Some(1e-300),
                    ok: None,
                }),
            },
            Row {
                zeta: -0.0,
                k: 0,
                alpha: Some(0.1 + 0.2),
                up: false,
                f: 2.5,
                gone: None,
                wave: Some(Wave {
                    h_m: None,
                    ok: Some(false),
                }),
            },
        ];
        let text = csv_rows(&rows).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        // Declaration order (not by name), renamed, skipped and flattened
        // fields as serde writes them.
        assert_eq!(lines[0], "zeta,k,alpha,up,F,h_m,ok");
        // A whole float without ".0", an integer as an integer, NaN and
        // None empty, bools as words.
        let c: Vec<&str> = lines[1].split(',').collect();
        assert_eq!(&c[..5], ["30", "3", "", "true", ""]);
        assert_eq!(c[5].parse::<f64>().unwrap(), 1e-300);
        assert_eq!(c[6], "");
        let c: Vec<&str> = lines[2].split(',').collect();
        assert_eq!(c[0].parse::<f64>().unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(c[2].parse::<f64>().unwrap(), 0.1 + 0.2);
        assert_eq!(&c[3..], ["false", "2.5", "", "false"]);
        assert_eq!(lines.len(), 3);
    }

    #[test]
    fn a_record_serialised_as_a_map_keeps_its_keys_order() {
        struct Named(Vec<(String, f64)>);
        impl serde::Serialize for Named {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                use serde::ser::SerializeMap;
                let mut m = s.serialize_map(Some(self.0.len()))?;
                for (k, v) in &self.0 {
                    m.serialize_entry(k, v)?;
                }
                m.end()
            }
        }
        let r = Named(vec![
            ("kn_30_deg_m".into(), 1.0),
            ("kn_5_deg_m".into(), 0.5),
        ]);
        assert_eq!(csv_rows(&[r]).unwrap(), "kn_30_deg_m,kn_5_deg_m\n1,0.5\n");
        // csv_records orders the columns after the lead by name.
        #[derive(serde::Serialize)]
        struct R {
            b: u8,
            a: u8,
            c: u8,
        }
        assert_eq!(
            csv_records(&[R { b: 1, a: 2, c: 3 }], &["c"]).unwrap(),
            "c,a,b\n3,2,1\n"
        );
    }

    mod prop {
        use super::super::parse_range;
        use proptest::prelude::*;

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(1000))]

            /// Any text: a list of finite numbers or an error, never a panic.
            #[test]
            fn any_text_parses_or_errs(s in "\\PC{0,40}") {
                if let Ok(v) = parse_range(&s) {
                    prop_assert!(!v.is_empty() && v.iter().all(|x| x.is_finite()));
                }
            }

            /// Text made of the range alphabet hits the parser's branches.
            #[test]
            fn range_like_text_parses_or_errs(s in "[-+0-9.e:, naif]{0,24}") {
                if let Ok(v) = parse_range(&s) {
                    prop_assert!(!v.is_empty() && v.iter().all(|x| x.is_finite()));
                    prop_assert!(v.len() <= 1_000_001);
                }
            }

            /// A range start:stop:step holds start, steps evenly and ends
            /// within one step of stop.
            #[test]
            fn ranges_are_inclusive_and_even(
                a in -1e3f64..1e3,
                n in 0usize..500,
                h in 1e-3f64..10.0,
            ) {
                let b = a + h * n as f64;
                let v = parse_range(&format!("{a}:{b}:{h}")).unwrap();
                prop_assert_eq!(v[0], a);
                prop_assert!(v.len() == n + 1 || v.len() == n, "{} points for n = {}", v.len(), n);
                let last = *v.last().unwrap();
                prop_assert!(last <= b + 1e-9 * (1.0 + b.abs()) && b - last < h * (1.0 + 1e-9));
            }

            /// Any finite number (or a NaN) comes back from its CSV cell bit
            /// for bit (NaN as an empty cell), in a record and as a column.
            #[test]
            fn numbers_round_trip_bitwise(bits in any::<u64>(), small in -1e-300f64..1e-300) {
                #[derive(serde::Serialize)]
                struct R {
                    v: Vec<f64>,
                }
                for x in [f64::from_bits(bits), small] {
                    let rec = super::super::csv_rows(&[R { v: vec![x] }]).unwrap();
                    let col = super::super::csv_columns(&R { v: vec![x] }, "v").unwrap();
                    for text in [rec, col] {
                        let cell = text.lines().nth(1).unwrap();
                        if x.is_finite() {
                            prop_assert_eq!(cell.parse::<f64>().unwrap().to_bits(), x.to_bits());
                        } else {
                            // serde has no NaN or infinity: null, an empty cell.
                            prop_assert_eq!(cell, "");
                        }
                    }
                }
            }

            /// A list of numbers comes back as written.
            #[test]
            fn lists_round_trip(xs in prop::collection::vec(-1e6f64..1e6, 1..20)) {
                let s: Vec<String> = xs.iter().map(|x| x.to_string()).collect();
                prop_assert_eq!(parse_range(&s.join(",")).unwrap(), xs);
            }
        }
    }
}
