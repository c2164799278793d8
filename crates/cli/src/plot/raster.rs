//! The categorical raster (a safe basin, an integrity map's cells).

use super::*;

/// The colours of a basin's four classes: safe (settling), capsized to
/// port (x > 0), capsized to starboard (x < 0), safe otherwise (another
/// attractor, a transient, parametric roll).
pub const BASIN_COLORS: [RGBColor; 4] = [
    RGBColor(250, 236, 170),
    RGBColor(30, 60, 150),
    RGBColor(190, 40, 30),
    RGBColor(150, 210, 150),
];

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
    /// Where the legend goes: a corner of the plot, or
    /// [`Legend::Outside`]: in two columns under the plot, off the data.
    pub legend: Legend,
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
        // The legend outside: rows of two entries under the plot.
        let (plot_area, legend_area) = if self.legend == Legend::Outside && !self.labels.is_empty()
        {
            let h = root.dim_in_pixel().1;
            let rows = self.labels.len().div_ceil(2) as u32;
            let (a, b) = root.split_vertically(h.saturating_sub(rows * 32 + 16));
            (a, Some(b))
        } else {
            (root.clone(), None)
        };
        let (x0, x1) = self.x_range;
        let (y0, y1) = self.y_range;
        let mut chart = map_axes(
            &plot_area,
            (&self.title, 28),
            (&self.x_label, &self.y_label),
            (x0, x1),
            (y0, y1),
        )?;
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
        if let Some(area) = legend_area {
            for (k, label) in self.labels.iter().enumerate() {
                let c = colors[k % colors.len()];
                let (x, y) = (100 + 440 * (k % 2) as i32, 4 + 32 * (k / 2) as i32);
                area.draw(&Rectangle::new([(x, y), (x + 20, y + 16)], c.filled()))
                    .map_err(|e| e.to_string())?;
                area.draw(&Text::new(
                    label.clone(),
                    (x + 28, y - 1),
                    ("sans-serif", 20),
                ))
                .map_err(|e| e.to_string())?;
            }
        } else {
            chart
                .configure_series_labels()
                .label_font(("sans-serif", 20))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .position(self.legend.position())
                .draw()
                .map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
        Ok(())
    }
}
