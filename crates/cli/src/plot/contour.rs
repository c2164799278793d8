//! The contour map: a field on a grid of nodes, its colour map and its
//! labelled contour lines by marching squares.

use super::*;

/// A field z(x, y) on a grid of nodes drawn as a colour map (bilinear
/// between the nodes) with labelled contour lines at given levels, a dot on
/// every node and a colour bar; nodes without a value are grey and carry
/// no contour.
pub struct ContourMap {
    /// The title over the plot.
    pub title: String,
    /// The x-axis label.
    pub x_label: String,
    /// The y-axis label.
    pub y_label: String,
    /// The colour bar's label.
    pub z_label: String,
    /// The nodes along x (increasing, at least 2).
    pub x: Vec<f64>,
    /// The nodes along y (increasing, at least 2).
    pub y: Vec<f64>,
    /// z per node, row-major from the lowest y.
    pub z: Vec<Option<f64>>,
    /// The contour levels with their labels.
    pub levels: Vec<(f64, String)>,
}

/// The segments of the contour z = `level` of a grid (nodes `x`, `y`, z
/// row-major from the lowest y) by marching squares: on each cell whose
/// four corners have a value, the points where the level crosses an edge
/// (linear along the edge, as the bilinear field is), joined in pairs; a
/// saddle is resolved by the cell's mean.
pub fn contour_segments(
    x: &[f64],
    y: &[f64],
    z: &[Option<f64>],
    level: f64,
) -> Vec<[(f64, f64); 2]> {
    let (nx, ny) = (x.len(), y.len());
    let mut out = Vec::new();
    if nx < 2 || ny < 2 || z.len() != nx * ny {
        return out;
    }
    for j in 0..ny - 1 {
        for i in 0..nx - 1 {
            let corner = |di: usize, dj: usize| z[(j + dj) * nx + i + di];
            let (Some(z00), Some(z10), Some(z11), Some(z01)) =
                (corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1))
            else {
                continue;
            };
            // Corners counter-clockwise from (i, j); edge k joins corner k
            // to corner k + 1.
            let p = [
                (x[i], y[j], z00),
                (x[i + 1], y[j], z10),
                (x[i + 1], y[j + 1], z11),
                (x[i], y[j + 1], z01),
            ];
            let cut = |k: usize| -> Option<(f64, f64)> {
                let (xa, ya, za) = p[k];
                let (xb, yb, zb) = p[(k + 1) % 4];
                let (a, b) = (za >= level, zb >= level);
                if a == b {
                    return None;
                }
                let t = (level - za) / (zb - za);
                Some((xa + t * (xb - xa), ya + t * (yb - ya)))
            };
            let cuts: Vec<(usize, (f64, f64))> =
                (0..4).filter_map(|k| cut(k).map(|q| (k, q))).collect();
            match cuts.as_slice() {
                [(_, a), (_, b)] => out.push([*a, *b]),
                [(k0, a), (_, b), (_, c), (_, d)] => {
                    // A saddle: corners 0 and 2 on one side. If the centre
                    // is on corner 0's side, the level cuts off corners 1
                    // and 3 (edges 0–1 and 2–3), else corners 0 and 2.
                    let centre = 0.25 * (z00 + z10 + z11 + z01) >= level;
                    debug_assert_eq!(*k0, 0);
                    if centre == (z00 >= level) {
                        out.push([*a, *b]);
                        out.push([*c, *d]);
                    } else {
                        out.push([*d, *a]);
                        out.push([*b, *c]);
                    }
                }
                _ => {}
            }
        }
    }
    out
}

impl ContourMap {
    /// Draws the map to `path` (.png or .svg), 1100×900 px.
    pub fn save(&self, path: &Path) -> DrawResult {
        on_backend(path, (1100, 900), |a| self.draw(a), |a| self.draw(a))
    }

    /// The colour of `t` in [0, 1]: dark blue, teal, yellow, red.
    fn colour(t: f64) -> RGBColor {
        const STOPS: [(f64, (f64, f64, f64)); 4] = [
            (0.0, (40.0, 50.0, 150.0)),
            (0.35, (40.0, 160.0, 160.0)),
            (0.7, (240.0, 220.0, 80.0)),
            (1.0, (200.0, 40.0, 40.0)),
        ];
        let t = if t.is_finite() {
            t.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let k = STOPS.iter().rposition(|s| s.0 <= t).unwrap_or(0).min(2);
        let (t0, a) = STOPS[k];
        let (t1, b) = STOPS[k + 1];
        let u = (t - t0) / (t1 - t0);
        let mix = |p: f64, q: f64| (p + u * (q - p)).round() as u8;
        RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
    }

    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let (nx, ny) = (self.x.len(), self.y.len());
        if nx < 2 || ny < 2 || self.z.len() != nx * ny {
            return Err(format!(
                "contour map has {} values, expected {nx}×{ny} with at least 2 each way",
                self.z.len()
            )
            .into());
        }
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (main, bar) = root.split_horizontally(930);
        let (x0, x1) = (self.x[0], self.x[nx - 1]);
        let (y0, y1) = (self.y[0], self.y[ny - 1]);
        let (zlo, zhi) = finite_extent(self.z.iter().flatten().copied())
            .map(widen_tiny)
            .unwrap_or((0.0, 1.0));
        let t_of = |z: f64| (z - zlo) / (zhi - zlo);
        let mut chart = map_axes(
            &main,
            (&self.title, 26),
            (&self.x_label, &self.y_label),
            (x0, x1),
            (y0, y1),
        )?;
        // The field, bilinear inside each cell of four values.
        const SUB: usize = 24;
        let z = |i: usize, j: usize| self.z[j * nx + i];
        let mut rects = Vec::new();
        for j in 0..ny - 1 {
            for i in 0..nx - 1 {
                let (dx, dy) = (self.x[i + 1] - self.x[i], self.y[j + 1] - self.y[j]);
                let corners = (z(i, j), z(i + 1, j), z(i, j + 1), z(i + 1, j + 1));
                for b in 0..SUB {
                    for a in 0..SUB {
                        let (u, v) = ((a as f64 + 0.5) / SUB as f64, (b as f64 + 0.5) / SUB as f64);
                        let c = match corners {
                            (Some(p), Some(q), Some(r), Some(s)) => Self::colour(t_of(
                                (1.0 - v) * ((1.0 - u) * p + u * q) + v * ((1.0 - u) * r + u * s),
                            )),
                            _ => RGBColor(225, 225, 225),
                        };
                        let xa = self.x[i] + dx * a as f64 / SUB as f64;
                        let ya = self.y[j] + dy * b as f64 / SUB as f64;
                        rects.push(Rectangle::new(
                            [(xa, ya), (xa + dx / SUB as f64, ya + dy / SUB as f64)],
                            c.filled(),
                        ));
                    }
                }
            }
        }
        chart.draw_series(rects).map_err(|e| e.to_string())?;
        for (level, label) in &self.levels {
            let segs = contour_segments(&self.x, &self.y, &self.z, *level);
            if segs.is_empty() {
                continue;
            }
            chart
                .draw_series(
                    segs.iter()
                        .map(|s| PathElement::new(vec![s[0], s[1]], BLACK.stroke_width(2))),
                )
                .map_err(|e| e.to_string())?;
            let s = segs[segs.len() / 2];
            let at = (0.5 * (s[0].0 + s[1].0), 0.5 * (s[0].1 + s[1].1));
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at(at)
                        + Rectangle::new(
                            [(-4, -12), (8 * label.len() as i32 + 4, 12)],
                            WHITE.mix(0.8).filled(),
                        )
                        + Text::new(label.clone(), (0, -9), ("sans-serif", 18)),
                ))
                .map_err(|e| e.to_string())?;
        }
        chart
            .draw_series(
                (0..ny)
                    .flat_map(|j| (0..nx).map(move |i| (i, j)))
                    .map(|(i, j)| Circle::new((self.x[i], self.y[j]), 4, BLACK.filled())),
            )
            .map_err(|e| e.to_string())?;
        // The colour bar.
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(60)
            .margin_bottom(80)
            .margin_right(10)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..1.0, zlo..zhi)
            .map_err(|e| e.to_string())?;
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&self.z_label)
            .label_style(("sans-serif", 18))
            .axis_desc_style(("sans-serif", 20))
            .draw()
            .map_err(|e| e.to_string())?;
        const BAR: usize = 200;
        cb.draw_series((0..BAR).map(|k| {
            let a = zlo + (zhi - zlo) * k as f64 / BAR as f64;
            let b = zlo + (zhi - zlo) * (k + 1) as f64 / BAR as f64;
            Rectangle::new(
                [(0.0, a), (1.0, b)],
                Self::colour(t_of(0.5 * (a + b))).filled(),
            )
        }))
        .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
        Ok(())
    }
}

#[cfg(test)]
mod contour_tests {
    use super::*;

    #[test]
    fn contours_of_a_plane_lie_on_its_level_line_and_a_saddle_splits() {
        // z = x + 2y is bilinear exactly: every contour point lies on x + 2y = c.
        let x = [0.0, 1.0, 2.5, 3.0];
        let y = [0.0, 0.5, 2.0];
        let z: Vec<Option<f64>> = y
            .iter()
            .flat_map(|&b| x.iter().map(move |&a| Some(a + 2.0 * b)))
            .collect();
        for c in [0.7, 2.0, 4.4] {
            let s = contour_segments(&x, &y, &z, c);
            assert!(!s.is_empty());
            for p in s.iter().flatten() {
                assert!((p.0 + 2.0 * p.1 - c).abs() < 1e-12, "{p:?}");
            }
        }
        // Out of range: none; a missing node removes its cells.
        assert!(contour_segments(&x, &y, &z, 100.0).is_empty());
        let mut holed = z.clone();
        holed[0] = None;
        let s = contour_segments(&x, &y, &holed, 0.7);
        assert!(s.iter().flatten().all(|p| p.0 >= 1.0 || p.1 >= 0.5));
        // A saddle, high on the diagonal (0,0)–(1,1): the centre's mean is
        // high, so the level cuts off the two low corners (1,0) and (0,1).
        let sx = [0.0, 1.0];
        let sz = [Some(1.0), Some(0.0), Some(0.0), Some(0.9)];
        let mut mids: Vec<(f64, f64)> = contour_segments(&sx, &sx, &sz, 0.45)
            .iter()
            .map(|s| (0.5 * (s[0].0 + s[1].0), 0.5 * (s[0].1 + s[1].1)))
            .collect();
        mids.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(mids.len(), 2);
        assert!(mids[0].0 < 0.5 && mids[0].1 > 0.5, "{mids:?}");
        assert!(mids[1].0 > 0.5 && mids[1].1 < 0.5, "{mids:?}");
        // Low on the centre instead: the high corners are cut off.
        let sz = [Some(1.0), Some(0.0), Some(0.0), Some(0.5)];
        let mids: Vec<(f64, f64)> = contour_segments(&sx, &sx, &sz, 0.45)
            .iter()
            .map(|s| (0.5 * (s[0].0 + s[1].0), 0.5 * (s[0].1 + s[1].1)))
            .collect();
        assert_eq!(mids.len(), 2);
        assert!(mids.iter().all(|m| (m.0 < 0.5) == (m.1 < 0.5)), "{mids:?}");
    }

    #[test]
    fn a_line_past_the_frame_is_cut_where_it_crosses_it() {
        // y = x from −1 to 3 in the unit square: one piece from (0, 0) to (1, 1).
        let p = clip_polyline(&[(-1.0, -1.0), (3.0, 3.0)], (0.0, 1.0), (0.0, 1.0));
        assert_eq!(p, vec![vec![(0.0, 0.0), (1.0, 1.0)]]);
        // Out over the top and back in: two pieces, none along the frame.
        let p = clip_polyline(
            &[(0.0, 0.5), (0.25, 1.5), (0.5, 1.5), (0.75, 0.5)],
            (0.0, 1.0),
            (0.0, 1.0),
        );
        assert_eq!(p.len(), 2);
        assert_eq!(p[0], vec![(0.0, 0.5), (0.125, 1.0)]);
        assert_eq!(p[1], vec![(0.625, 1.0), (0.75, 0.5)]);
        // A single point inside stays one point (drawn as a marker).
        assert_eq!(
            clip_polyline(&[(0.5, 0.5)], (0.0, 1.0), (0.0, 1.0)),
            vec![vec![(0.5, 0.5)]]
        );
    }

    #[test]
    fn a_polygon_is_clipped_to_the_frame() {
        // The square [−1, 1]² clipped to [0, 2]²: the unit square.
        let sq = [
            (-1.0, -1.0),
            (1.0, -1.0),
            (1.0, 1.0),
            (-1.0, 1.0),
            (-1.0, -1.0),
        ];
        let c = clip_polygon(&sq, (0.0, 2.0), (0.0, 2.0));
        let area = 0.5
            * (0..c.len())
                .map(|k| {
                    let (p, q) = (c[k], c[(k + 1) % c.len()]);
                    p.0 * q.1 - q.0 * p.1
                })
                .sum::<f64>();
        assert!((area.abs() - 1.0).abs() < 1e-12, "{area}");
        assert!(c.iter().all(|p| p.0 >= 0.0 && p.1 >= 0.0));
    }
}
