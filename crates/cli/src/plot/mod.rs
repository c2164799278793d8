//! Report-quality plots with plotters: line charts and categorical rasters,
//! to PNG or SVG by the file's extension. Text uses a bundled DejaVu Sans, so
//! no system fonts are needed.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

mod clip;
mod contour;
mod line;
mod raster;

use clip::clip_polygon;
pub use clip::clip_polyline;
pub use contour::ContourMap;
pub use raster::{BASIN_COLORS, Raster};

static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

fn register_font() {
    REGISTER.call_once(|| {
        // The bundled font is valid; a failure here would be a build error.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// A palette that prints well in colour and in grey.
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 90, 181),
    RGBColor(220, 50, 32),
    RGBColor(26, 133, 55),
    RGBColor(230, 159, 0),
    RGBColor(120, 60, 160),
    RGBColor(0, 158, 200),
    RGBColor(90, 90, 90),
    RGBColor(204, 121, 167),
];

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Style {
    /// A solid line; NaN values break it into pieces (gaps).
    Line,
    /// A dashed line.
    Dashed,
    /// A dotted line.
    Dotted,
    /// Points only.
    Points,
}

/// One named series of (x, y) points.
#[derive(Clone, Debug)]
pub struct Series {
    /// The legend label.
    pub name: String,
    /// The points; a NaN y leaves a gap.
    pub points: Vec<(f64, f64)>,
    /// How to draw it.
    pub style: Style,
    /// Index into [`PALETTE`].
    pub color: usize,
}

impl Series {
    /// A solid line.
    pub fn line(name: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Self {
        Self {
            name: name.into(),
            points,
            style: Style::Line,
            color,
        }
    }
    /// A dashed line.
    pub fn dashed(name: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Self {
        Self {
            name: name.into(),
            points,
            style: Style::Dashed,
            color,
        }
    }
    /// The k-th of many curves: a colour of the palette each, and once the
    /// colours run out the next line style (solid, dashed, dotted).
    pub fn nth(name: impl Into<String>, points: Vec<(f64, f64)>, k: usize) -> Self {
        let styles = [Style::Line, Style::Dashed, Style::Dotted];
        Self {
            name: name.into(),
            points,
            style: styles[(k / PALETTE.len()) % styles.len()],
            color: k % PALETTE.len(),
        }
    }
    /// Points.
    pub fn points(name: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Self {
        Self {
            name: name.into(),
            points,
            style: Style::Points,
            color,
        }
    }
}

/// A shaded area: (points, colour index, label). Open points shade the
/// area between the curve and y = 0; a closed outline (its first point
/// repeated at the end) is filled as a polygon.
pub type ShadedArea = (Vec<(f64, f64)>, usize, String);

/// A line chart: title, axis labels, series, optional shaded x-intervals and
/// annotated markers.
#[derive(Clone, Debug, Default)]
pub struct LineChart {
    /// The title over the plot.
    pub title: String,
    /// The x-axis label, with its unit.
    pub x_label: String,
    /// The y-axis label, with its unit.
    pub y_label: String,
    /// The data.
    pub series: Vec<Series>,
    /// Shaded areas under a curve: (points, colour index, label).
    pub areas: Vec<ShadedArea>,
    /// Annotated points: (x, y, text).
    pub markers: Vec<(f64, f64, String)>,
    /// Shaded vertical bands (x0, x1, label), e.g. unbalanced gaps.
    pub bands: Vec<(f64, f64, String)>,
    /// A fixed y range; by default it fits the data.
    pub y_range: Option<(f64, f64)>,
    /// A fixed x range; by default it fits the data.
    pub x_range: Option<(f64, f64)>,
    /// Where the legend goes.
    pub legend: Legend,
    /// Smaller fonts and margins, for a panel of [`Panels`].
    pub compact: bool,
}

/// Small line charts side by side under one title, e.g. hydrostatic curves
/// sharing the draught axis: each quantity on its own axis and unit.
#[derive(Clone, Debug, Default)]
pub struct Panels {
    /// The title over all panels.
    pub title: String,
    /// The panels, row by row.
    pub charts: Vec<LineChart>,
    /// Panels per row.
    pub cols: usize,
}

impl Panels {
    /// Draws the panels to `path` (.png or .svg), 500×480 px a panel.
    pub fn save(&self, path: &Path) -> DrawResult {
        let cols = self.cols.max(1);
        let rows = self.charts.len().div_ceil(cols).max(1);
        let size = (500 * cols as u32, 480 * rows as u32 + 60);
        on_backend(path, size, |a| self.draw(a), |a| self.draw(a))
    }

    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let cols = self.cols.max(1);
        let rows = self.charts.len().div_ceil(cols).max(1);
        let inner = root
            .titled(
                &self.title,
                ("sans-serif", caption_size(&root, &self.title, 30)),
            )
            .map_err(|e| e.to_string())?;
        for (area, chart) in inner
            .split_evenly((rows, cols))
            .into_iter()
            .zip(&self.charts)
        {
            let mut c = chart.clone();
            c.compact = true;
            c.draw(area)?;
        }
        root.present().map_err(|e| e.to_string())?;
        Ok(())
    }
}

/// The axes of a map (a raster or a contour map): the title at `caption`'s
/// size or smaller, labelled axes without a grid.
fn map_axes<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    caption: (&str, u32),
    labels: (&str, &str),
    x: (f64, f64),
    y: (f64, f64),
) -> Result<
    ChartContext<
        'a,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    String,
> {
    let mut chart = ChartBuilder::on(area)
        .caption(
            caption.0,
            ("sans-serif", caption_size(area, caption.0, caption.1)),
        )
        .margin(20)
        .x_label_area_size(60)
        .y_label_area_size(80)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(labels.0)
        .y_desc(labels.1)
        .label_style(("sans-serif", 20))
        .axis_desc_style(("sans-serif", 22))
        .draw()
        .map_err(|e| e.to_string())?;
    Ok(chart)
}

/// The largest font size up to `base` at which `title` fits across the
/// drawing area (long mesh specs in a title would be cut off).
fn caption_size<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, title: &str, base: u32) -> u32 {
    let room = root.dim_in_pixel().0.saturating_sub(40);
    let mut size = base;
    while size > 12 {
        match root.estimate_text_size(title, &("sans-serif", size).into_text_style(root)) {
            Ok((w, _)) if w > room => size -= 2,
            _ => break,
        }
    }
    size
}

fn finite_extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    (lo <= hi).then_some((lo, hi))
}

/// A range at least 1e-6 of its magnitude wide (or ±0.5 about 0): values
/// equal up to round-off (the LCB of a symmetric hull) draw as a straight
/// line, not as magnified noise.
fn widen_tiny((lo, hi): (f64, f64)) -> (f64, f64) {
    let scale = lo.abs().max(hi.abs()).max(1.0);
    if hi - lo > 1e-6 * scale {
        (lo, hi)
    } else {
        let c = 0.5 * (lo + hi);
        let half = 0.5 * scale.min(c.abs().max(1.0));
        (c - half, c + half)
    }
}

fn padded((lo, hi): (f64, f64), frac: f64) -> (f64, f64) {
    let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
    (lo - frac * span, hi + frac * span)
}

type DrawResult = Result<(), Box<dyn std::error::Error + Send + Sync>>;

fn on_backend(
    path: &Path,
    size: (u32, u32),
    draw: impl Fn(DrawingArea<BitMapBackend, Shift>) -> DrawResult,
    draw_svg: impl Fn(DrawingArea<SVGBackend, Shift>) -> DrawResult,
) -> DrawResult {
    register_font();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let tmp = path.with_extension(format!("tmp.{ext}"));
    let cannot = |reason: &dyn std::fmt::Display| -> Box<dyn std::error::Error + Send + Sync> {
        format!("cannot write plot {}: {reason}", path.display()).into()
    };
    // Check the place before drawing, so that a bad path gets a plain reason.
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !dir.is_dir() {
        return Err(cannot(&format!("no directory {}", dir.display())));
    }
    if matches!(ext.as_str(), "png" | "svg") {
        std::fs::File::create(&tmp).map_err(|e| cannot(&e))?;
    }
    let result = match ext.as_str() {
        "png" => {
            let mut rgb = vec![0u8; size.0 as usize * size.1 as usize * 3];
            draw(BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area())
                .and_then(|()| write_png(&tmp, size, &rgb))
        }
        "svg" => draw_svg(SVGBackend::new(&tmp, size).into_drawing_area()),
        _ => Err(format!("plot file must end in .png or .svg, got {}", path.display()).into()),
    };
    match result {
        Ok(()) => std::fs::rename(&tmp, path).map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            cannot(&e)
        }),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(e)
        }
    }
}

/// Writes an RGB8 raster of `size` as a PNG file (adaptive filtering, as
/// plotters' own encoder writes it).
fn write_png(path: &Path, (w, h): (u32, u32), rgb: &[u8]) -> DrawResult {
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut encoder = png::Encoder::new(file, w, h);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(rgb)?;
    writer.finish()?;
    Ok(())
}

/// The corner of the plot that holds the legend.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[allow(dead_code)]
pub enum Legend {
    /// Upper left (the default).
    #[default]
    UpperLeft,
    /// Upper right.
    UpperRight,
    /// Lower left.
    LowerLeft,
    /// Lower right.
    LowerRight,
    /// Outside the plot, in a column on its right.
    Outside,
}

impl Legend {
    fn position(self) -> SeriesLabelPosition {
        match self {
            Self::UpperLeft => SeriesLabelPosition::UpperLeft,
            Self::UpperRight => SeriesLabelPosition::UpperRight,
            Self::LowerLeft => SeriesLabelPosition::LowerLeft,
            Self::LowerRight => SeriesLabelPosition::LowerRight,
            Self::Outside => SeriesLabelPosition::UpperRight,
        }
    }
}

/// A tick label: up to 4 significant decimals, trailing zeros trimmed.
fn tick(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Splits a polyline at NaN or infinite points.
fn split_at_gaps(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![];
    let mut cur = vec![];
    for &p in points {
        if p.0.is_finite() && p.1.is_finite() {
            cur.push(p);
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}
