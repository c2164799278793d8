//! Report-quality plots with plotters: line charts and categorical rasters,
//! to PNG or SVG by the file's extension. Text uses a bundled DejaVu Sans, so
//! no system fonts are needed.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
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

/// A shaded area under a curve: (points, colour index, label).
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
        "png" => draw(BitMapBackend::new(&tmp, size).into_drawing_area()),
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

impl LineChart {
    /// Draws the chart to `path` (.png or .svg), 1200×800 px.
    pub fn save(&self, path: &Path) -> DrawResult {
        on_backend(path, (1200, 800), |a| self.draw(a), |a| self.draw(a))
    }

    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let xs = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0));
        let ys = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1));
        let x_range = self
            .x_range
            .unwrap_or_else(|| finite_extent(xs).unwrap_or((0.0, 1.0)));
        let y_range = self
            .y_range
            .unwrap_or_else(|| padded(finite_extent(ys).unwrap_or((0.0, 1.0)), 0.06));
        let x_range = if x_range.1 > x_range.0 {
            x_range
        } else {
            padded(x_range, 0.5)
        };
        let mut chart = ChartBuilder::on(&root)
            .caption(
                &self.title,
                ("sans-serif", caption_size(&root, &self.title, 30)),
            )
            .margin(20)
            .margin_right(40)
            .x_label_area_size(60)
            .y_label_area_size(90)
            .build_cartesian_2d(x_range.0..x_range.1, y_range.0..y_range.1)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .label_style(("sans-serif", 20))
            .axis_desc_style(("sans-serif", 22))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| e.to_string())?;
        let mut labelled: Vec<&str> = vec![];
        for (x0, x1, label) in &self.bands {
            let band = Rectangle::new(
                [(*x0, y_range.0), (*x1, y_range.1)],
                RGBColor(255, 200, 200).mix(0.5).filled(),
            );
            let anno = chart
                .draw_series(std::iter::once(band))
                .map_err(|e| e.to_string())?;
            if !labelled.contains(&label.as_str()) {
                labelled.push(label);
                anno.label(label.clone()).legend(|(x, y)| {
                    Rectangle::new(
                        [(x, y - 8), (x + 20, y + 8)],
                        RGBColor(255, 200, 200).filled(),
                    )
                });
            }
        }
        for (pts, color, label) in &self.areas {
            let c = PALETTE[color % PALETTE.len()];
            chart
                .draw_series(AreaSeries::new(pts.iter().copied(), 0.0, c.mix(0.18)))
                .map_err(|e| e.to_string())?
                .label(label.clone())
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 8), (x + 20, y + 8)], c.mix(0.18).filled())
                });
        }
        // A horizontal zero line when zero is in range.
        if y_range.0 < 0.0 && y_range.1 > 0.0 {
            chart
                .draw_series(LineSeries::new(
                    [(x_range.0, 0.0), (x_range.1, 0.0)],
                    BLACK.stroke_width(1),
                ))
                .map_err(|e| e.to_string())?;
        }
        for s in &self.series {
            let c = PALETTE[s.color % PALETTE.len()];
            let name = s.name.clone();
            match s.style {
                Style::Points => {
                    chart
                        .draw_series(
                            s.points
                                .iter()
                                .filter(|p| p.0.is_finite() && p.1.is_finite())
                                .map(|&p| Circle::new(p, 2, c.filled())),
                        )
                        .map_err(|e| e.to_string())?
                        .label(name)
                        .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
                }
                Style::Line | Style::Dashed => {
                    let pieces = split_at_gaps(&s.points);
                    let mut first = true;
                    for piece in pieces {
                        let stroke = c.stroke_width(3);
                        let anno = if s.style == Style::Line {
                            chart
                                .draw_series(LineSeries::new(piece, stroke))
                                .map_err(|e| e.to_string())?
                        } else {
                            chart
                                .draw_series(DashedLineSeries::new(piece, 12, 8, stroke))
                                .map_err(|e| e.to_string())?
                        };
                        // An empty name draws without a legend entry.
                        if first && !name.is_empty() {
                            anno.label(name.clone()).legend(move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(3))
                            });
                            first = false;
                        }
                    }
                }
            }
        }
        for (x, y, text) in &self.markers {
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((*x, *y))
                        + Circle::new((0, 0), 6, BLACK.filled())
                        + Text::new(text.clone(), (-60, 12), ("sans-serif", 20)),
                ))
                .map_err(|e| e.to_string())?;
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 20))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(self.legend.position())
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
        Ok(())
    }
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
}

impl Legend {
    fn position(self) -> SeriesLabelPosition {
        match self {
            Self::UpperLeft => SeriesLabelPosition::UpperLeft,
            Self::UpperRight => SeriesLabelPosition::UpperRight,
            Self::LowerLeft => SeriesLabelPosition::LowerLeft,
            Self::LowerRight => SeriesLabelPosition::LowerRight,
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

/// A categorical raster (e.g. a safe basin): `cells[j * nx + i]` is the
/// category of cell (i, j), drawn with `colors[category]` over the window
/// `x_range × y_range`, with a legend of `labels`, and optional markers.
#[derive(Clone, Debug, Default)]
pub struct Raster {
    /// The title over the plot.
    pub title: String,
    /// The x-axis label.
    pub x_label: String,
    /// The y-axis label.
    pub y_label: String,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// The window in x.
    pub x_range: (f64, f64),
    /// The window in y.
    pub y_range: (f64, f64),
    /// Category per cell, row-major from the lowest y.
    pub cells: Vec<u8>,
    /// Colour per category.
    pub colors: Vec<RGBColor>,
    /// Legend label per category.
    pub labels: Vec<String>,
    /// Marked points: (x, y, text).
    pub markers: Vec<(f64, f64, String)>,
}

impl Raster {
    /// Draws the raster to `path` (.png or .svg), 1000×900 px.
    pub fn save(&self, path: &Path) -> DrawResult {
        on_backend(path, (1000, 900), |a| self.draw(a), |a| self.draw(a))
    }

    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        if self.cells.len() != self.nx * self.ny {
            return Err(format!(
                "raster has {} cells, expected {}×{}",
                self.cells.len(),
                self.nx,
                self.ny
            )
            .into());
        }
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (x0, x1) = self.x_range;
        let (y0, y1) = self.y_range;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                &self.title,
                ("sans-serif", caption_size(&root, &self.title, 28)),
            )
            .margin(20)
            .x_label_area_size(60)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .label_style(("sans-serif", 20))
            .axis_desc_style(("sans-serif", 22))
            .draw()
            .map_err(|e| e.to_string())?;
        let dx = (x1 - x0) / self.nx as f64;
        let dy = (y1 - y0) / self.ny as f64;
        let colors = &self.colors;
        chart
            .draw_series((0..self.ny).flat_map(|j| {
                (0..self.nx).map(move |i| {
                    let c = colors[self.cells[j * self.nx + i] as usize % colors.len()];
                    let xa = x0 + i as f64 * dx;
                    let ya = y0 + j as f64 * dy;
                    Rectangle::new([(xa, ya), (xa + dx, ya + dy)], c.filled())
                })
            }))
            .map_err(|e| e.to_string())?;
        for (k, label) in self.labels.iter().enumerate() {
            let c = colors[k % colors.len()];
            chart
                .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())
                .map_err(|e| e.to_string())?
                .label(label.clone())
                .legend(move |(x, y)| Rectangle::new([(x, y - 8), (x + 20, y + 8)], c.filled()));
        }
        for (x, y, text) in &self.markers {
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((*x, *y))
                        + Cross::new((0, 0), 9, BLACK.stroke_width(3))
                        + Text::new(text.clone(), (10, -25), ("sans-serif", 20)),
                ))
                .map_err(|e| e.to_string())?;
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 20))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
        Ok(())
    }
}
