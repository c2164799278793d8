//! The line chart: axes fitted to the data, series, shaded areas and bands,
//! markers and the legend.

use super::*;

impl LineChart {
    /// Draws the chart to `path` (.png or .svg), 1200×800 px.
    pub fn save(&self, path: &Path) -> DrawResult {
        on_backend(path, (1200, 800), |a| self.draw(a), |a| self.draw(a))
    }

    pub(super) fn draw<DB: DrawingBackend>(&self, full: DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        full.fill(&WHITE).map_err(|e| e.to_string())?;
        let has_legend = self.series.iter().any(|s| !s.name.is_empty())
            || !self.areas.is_empty()
            || !self.bands.is_empty();
        // The legend outside: a column on the right of the plot.
        let (root, legend_area) = if self.legend == Legend::Outside && has_legend {
            let w = full.dim_in_pixel().0;
            let (a, b) = full.split_horizontally(w.saturating_sub(w * 3 / 10));
            (a, Some(b))
        } else {
            (full.clone(), None)
        };
        // Font sizes: caption, tick labels, axis descriptions, legend.
        let (f_cap, f_tick, f_desc, f_leg) = if self.compact {
            (22, 15, 17, 15)
        } else {
            (30, 20, 22, 20)
        };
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
        let (x_range, y_range) = (widen_tiny(x_range), widen_tiny(y_range));
        let mut chart = ChartBuilder::on(&root)
            .caption(
                &self.title,
                ("sans-serif", caption_size(&root, &self.title, f_cap)),
            )
            .margin(if self.compact { 10 } else { 20 })
            .margin_right(if self.compact { 24 } else { 40 })
            .x_label_area_size(if self.compact { 48 } else { 60 })
            .y_label_area_size(if self.compact { 64 } else { 90 })
            .build_cartesian_2d(x_range.0..x_range.1, y_range.0..y_range.1)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .label_style(("sans-serif", f_tick))
            .axis_desc_style(("sans-serif", f_desc))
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
            let closed = pts.len() > 3 && pts.first() == pts.last();
            let anno = if closed {
                // Clip the outline to the frame (Sutherland–Hodgman), so
                // that a part past an axis is not drawn on the frame.
                let clipped = clip_polygon(pts, x_range, y_range);
                chart
                    .draw_series(std::iter::once(Polygon::new(clipped, c.mix(0.35).filled())))
                    .map_err(|e| e.to_string())?
            } else {
                chart
                    .draw_series(AreaSeries::new(pts.iter().copied(), 0.0, c.mix(0.18)))
                    .map_err(|e| e.to_string())?
            };
            let alpha = if closed { 0.35 } else { 0.18 };
            anno.label(label.clone()).legend(move |(x, y)| {
                Rectangle::new([(x, y - 8), (x + 20, y + 8)], c.mix(alpha).filled())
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
                Style::Line | Style::Dashed | Style::Dotted => {
                    // Clipped at the frame: a curve past an axis leaves the
                    // plot there instead of running along the frame.
                    let pieces: Vec<Vec<(f64, f64)>> = split_at_gaps(&s.points)
                        .iter()
                        .flat_map(|p| clip_polyline(p, x_range, y_range))
                        .collect();
                    let mut first = true;
                    for piece in pieces {
                        if piece.len() == 1 {
                            // A single point has no line: a marker.
                            let anno = chart
                                .draw_series(std::iter::once(Circle::new(piece[0], 5, c.filled())))
                                .map_err(|e| e.to_string())?;
                            if first && !name.is_empty() {
                                anno.label(name.clone())
                                    .legend(move |(x, y)| Circle::new((x + 14, y), 5, c.filled()));
                                first = false;
                            }
                            continue;
                        }
                        let stroke = c.stroke_width(3);
                        let dashes = match s.style {
                            Style::Dashed => Some((12, 8)),
                            Style::Dotted => Some((3, 6)),
                            _ => None,
                        };
                        let anno = match dashes {
                            None => chart
                                .draw_series(LineSeries::new(piece, stroke))
                                .map_err(|e| e.to_string())?,
                            Some((on, off)) => chart
                                .draw_series(DashedLineSeries::new(piece, on, off, stroke))
                                .map_err(|e| e.to_string())?,
                        };
                        // An empty name draws without a legend entry; the
                        // legend sample shows the line style.
                        if first && !name.is_empty() {
                            let (on, off) = dashes.unwrap_or((40, 1));
                            anno.label(name.clone()).legend(move |(x, y)| {
                                DashedPathElement::new(
                                    vec![(x, y), (x + 28, y)],
                                    on,
                                    off,
                                    c.stroke_width(3),
                                )
                            });
                            first = false;
                        }
                    }
                }
            }
        }
        for (x, y, text) in &self.markers {
            // With the legend outside the plot, the label sits below and to
            // the right of its point (under a rising curve, off the lines
            // through the point and off the axis).
            let at = if self.legend == Legend::Outside {
                (12, 8)
            } else {
                (-60, 12)
            };
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((*x, *y))
                        + Circle::new((0, 0), 6, BLACK.filled())
                        + Text::new(text.clone(), at, ("sans-serif", f_leg)),
                ))
                .map_err(|e| e.to_string())?;
        }
        if !has_legend {
            full.present().map_err(|e| e.to_string())?;
            return Ok(());
        }
        if let Some(area) = legend_area {
            self.draw_legend_column(&area, f_leg)?;
            full.present().map_err(|e| e.to_string())?;
            return Ok(());
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", f_leg))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(self.legend.position())
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
        Ok(())
    }
}

impl LineChart {
    /// The legend as a column in `area`, beside the plot: one entry per
    /// band, area and named series, in drawing order.
    fn draw_legend_column<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        font: u32,
    ) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let style = ("sans-serif", font).into_font().color(&BLACK);
        let step = font as i32 + 12;
        let mut y = 80;
        let mut seen: Vec<&str> = vec![];
        for (_, _, label) in &self.bands {
            if seen.contains(&label.as_str()) {
                continue;
            }
            seen.push(label);
            area.draw(&Rectangle::new(
                [(8, y - 8), (36, y + 8)],
                RGBColor(255, 200, 200).filled(),
            ))
            .map_err(|e| e.to_string())?;
            area.draw(&Text::new(
                label.clone(),
                (44, y - font as i32 / 2),
                style.clone(),
            ))
            .map_err(|e| e.to_string())?;
            y += step;
        }
        for (pts, color, label) in &self.areas {
            let c = PALETTE[color % PALETTE.len()];
            let alpha = if pts.len() > 3 && pts.first() == pts.last() {
                0.35
            } else {
                0.18
            };
            area.draw(&Rectangle::new(
                [(8, y - 8), (36, y + 8)],
                c.mix(alpha).filled(),
            ))
            .map_err(|e| e.to_string())?;
            area.draw(&Text::new(
                label.clone(),
                (44, y - font as i32 / 2),
                style.clone(),
            ))
            .map_err(|e| e.to_string())?;
            y += step;
        }
        for s in self.series.iter().filter(|s| !s.name.is_empty()) {
            let c = PALETTE[s.color % PALETTE.len()];
            let single = s.style == Style::Points
                || s.points
                    .iter()
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .count()
                    == 1;
            if single {
                area.draw(&Circle::new((22, y), 5, c.filled()))
                    .map_err(|e| e.to_string())?;
            } else {
                let (on, off) = match s.style {
                    Style::Dashed => (12, 8),
                    Style::Dotted => (3, 6),
                    _ => (40, 1),
                };
                area.draw(&DashedPathElement::new(
                    vec![(8, y), (36, y)],
                    on,
                    off,
                    c.stroke_width(3),
                ))
                .map_err(|e| e.to_string())?;
            }
            area.draw(&Text::new(
                s.name.clone(),
                (44, y - font as i32 / 2),
                style.clone(),
            ))
            .map_err(|e| e.to_string())?;
            y += step;
        }
        Ok(())
    }
}
