//! SVG figures with `plotters` (SVG backend only, no font files: text is written as SVG
//! `<text>` and laid out by the viewer).
//!
//! - [`category_map_svg`]: a parameter map (`rod::maps::Map`) drawn cell by cell, one
//!   colour per category, with a legend.
//! - [`line_plot_svg`]: curves `y(x)`, optionally on a log₁₀ scale in `y` (values ≤ 0
//!   are dropped there).

use crate::rod::maps::Map;
use plotters::prelude::*;
use std::fmt;

/// A figure could not be drawn.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum PlotError {
    /// The data has no points, or an axis has zero width.
    EmptyData,
    /// The drawing backend failed (message from plotters).
    Backend(String),
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::EmptyData => write!(f, "nothing to plot: no points or an empty axis range"),
            PlotError::Backend(m) => write!(f, "plotting backend failed: {m}"),
        }
    }
}

impl std::error::Error for PlotError {}

fn backend<E: std::error::Error>(e: E) -> PlotError {
    PlotError::Backend(e.to_string())
}

/// One category of a map: its legend text and colour.
#[derive(Debug, Clone)]
pub struct Category {
    pub label: String,
    pub color: RGBColor,
}

/// Cell edges around sample points: midpoints inside, half a spacing outside.
fn edges(v: &[f64]) -> Vec<f64> {
    let n = v.len();
    if n == 1 {
        return vec![v[0] - 0.5, v[0] + 0.5];
    }
    let mut e = Vec::with_capacity(n + 1);
    e.push(v[0] - 0.5 * (v[1] - v[0]));
    for w in v.windows(2) {
        e.push(0.5 * (w[0] + w[1]));
    }
    e.push(v[n - 1] + 0.5 * (v[n - 1] - v[n - 2]));
    e
}

/// Draws a map with one colour per category (`classify` maps a value to an index into
/// `categories`) and returns the SVG text.
pub fn category_map_svg<T>(
    map: &Map<T>,
    title: &str,
    categories: &[Category],
    classify: impl Fn(&T) -> usize,
) -> Result<String, PlotError> {
    if map.xs.is_empty() || map.ys.is_empty() || categories.is_empty() {
        return Err(PlotError::EmptyData);
    }
    let (xe, ye) = (edges(&map.xs), edges(&map.ys));
    let (x0, x1) = (xe[0], xe[xe.len() - 1]);
    let (y0, y1) = (ye[0], ye[ye.len() - 1]);
    if x0 >= x1 || y0 >= y1 {
        return Err(PlotError::EmptyData);
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (640, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(backend)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(backend)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(map.x_name)
            .y_desc(map.y_name)
            .draw()
            .map_err(backend)?;
        let mut cells = Vec::with_capacity(map.values.len());
        for j in 0..map.ys.len() {
            for i in 0..map.xs.len() {
                let k = classify(map.at(i, j)).min(categories.len() - 1);
                let c = categories[k].color;
                cells.push(Rectangle::new(
                    [(xe[i], ye[j]), (xe[i + 1], ye[j + 1])],
                    c.filled(),
                ));
            }
        }
        chart.draw_series(cells).map_err(backend)?;
        for cat in categories {
            let c = cat.color;
            chart
                .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())
                .map_err(backend)?
                .label(cat.label.clone())
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 10, y + 5)], c.filled()));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(backend)?;
        root.present().map_err(backend)?;
    }
    Ok(svg)
}

/// A named curve.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

/// Draws curves and returns the SVG text; with `log_y` the y axis shows log₁₀ y.
pub fn line_plot_svg(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    log_y: bool,
) -> Result<String, PlotError> {
    let tr = |y: f64| if log_y { y.log10() } else { y };
    let pts: Vec<Vec<(f64, f64)>> = series
        .iter()
        .map(|s| {
            s.points
                .iter()
                .filter(|(x, y)| x.is_finite() && y.is_finite() && (!log_y || *y > 0.0))
                .map(|&(x, y)| (x, tr(y)))
                .collect()
        })
        .collect();
    let all: Vec<(f64, f64)> = pts.iter().flatten().copied().collect();
    if all.is_empty() {
        return Err(PlotError::EmptyData);
    }
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in &all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 == x1 {
        x1 = x0 + 1.0;
    }
    if y0 == y1 {
        y1 = y0 + 1.0;
    }
    let pad = 0.05 * (y1 - y0);
    let y_desc = if log_y {
        format!("log10 {y_label}")
    } else {
        y_label.to_owned()
    };
    let palette = [RED, BLUE, GREEN, MAGENTA, CYAN, BLACK];
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (640, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(backend)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
            .map_err(backend)?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_desc)
            .draw()
            .map_err(backend)?;
        for (k, (s, p)) in series.iter().zip(&pts).enumerate() {
            let c = palette[k % palette.len()];
            chart
                .draw_series(LineSeries::new(p.clone(), c.stroke_width(2)))
                .map_err(backend)?
                .label(s.label.clone())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 15, y)], c.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(backend)?;
        root.present().map_err(backend)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rod::maps::{c0_sign_map, linspace};

    #[test]
    fn category_map_draws_one_rectangle_per_cell_and_the_legend() {
        let m = c0_sign_map(linspace(0.1, 5.0, 6), linspace(0.1, 2.0, 4), 1.0, 0.0);
        let cats = [
            Category {
                label: "C0 < 0".into(),
                color: RED,
            },
            Category {
                label: "C0 > 0".into(),
                color: BLUE,
            },
        ];
        let svg =
            category_map_svg(&m, "sign of C0", &cats, |&v| if v < 0 { 0 } else { 1 }).unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(
            svg.contains("C0 &lt; 0") || svg.contains("C0 < 0"),
            "legend missing"
        );
        assert!(svg.matches("<rect").count() >= 24, "cells missing");
    }

    #[test]
    fn line_plot_on_log_scale_drops_non_positive_values() {
        let s = Series {
            label: "drift".into(),
            points: vec![(0.0, 1e-10), (1.0, 0.0), (2.0, 1e-8)],
        };
        let svg = line_plot_svg("drift", "periods", "|Δφ|", &[s], true).unwrap();
        assert!(svg.contains("<polyline") || svg.contains("<path"));
        let none = Series {
            label: "x".into(),
            points: vec![(0.0, -1.0)],
        };
        assert_eq!(
            line_plot_svg("t", "x", "y", &[none], true).unwrap_err(),
            PlotError::EmptyData
        );
    }
}
