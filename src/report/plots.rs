//! SVG figures with `plotters` (SVG backend only, no font files: text is written as SVG
//! `<text>` and laid out by the viewer).
//!
//! - [`category_map_svg`]: a parameter map (`rod::maps::Map`) drawn cell by cell, one
//!   colour per category, with a legend.
//! - [`line_plot_svg`]: curves `y(x)`, optionally on a log₁₀ scale in `y` (values ≤ 0
//!   are dropped there).
//! - [`numerical_figures`]: the figures of the numerical cross-check, by file name.

use crate::rod::maps::{
    Map, c0_sign_map, energy_map_ab, energy_over_modulus, linspace, quartic_positive_root_map,
    residuals_over_modulus,
};
use crate::rod::ode::Tolerances;
use crate::rod::params::{EllipticModulus, RodParams};
use crate::rod::profiles::ProfileKind;
use crate::rod::profiles::TwistProfile;
use crate::rod::witness::{full_drift_series, reduced_drift_series};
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
    let palette = [
        RED,
        BLUE,
        GREEN,
        MAGENTA,
        CYAN,
        BLACK,
        RGBColor(255, 140, 0),
        RGBColor(128, 128, 128),
    ];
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

fn cat(label: &str, color: RGBColor) -> Category {
    Category {
        label: label.to_owned(),
        color,
    }
}

/// Where the paper's `eq:compat-cond3` gives C0 > 0, over (a, b).
pub fn c0_sign_figure(k0: f64, tau0: f64) -> Result<String, PlotError> {
    let m = c0_sign_map(linspace(0.05, 6.0, 120), linspace(0.05, 3.0, 60), k0, tau0);
    let cats = [
        cat("C0 < 0", RED),
        cat("C0 = 0", BLACK),
        cat("C0 > 0", BLUE),
    ];
    let title = format!("sign of C0 (eq:compat-cond3), k0 = {k0}, tau0 = {tau0}");
    category_map_svg(&m, &title, &cats, |&v| (v + 1) as usize)
}

/// Number of positive roots k0² of the paper's quartic, over (a, b).
pub fn quartic_roots_figure(tau0: f64) -> Result<String, PlotError> {
    let m = quartic_positive_root_map(linspace(0.05, 6.0, 120), linspace(0.01, 3.0, 60), tau0);
    let cats = [
        cat("no positive k0²", RED),
        cat("one", BLUE),
        cat("two", GREEN),
    ];
    let title = format!("positive roots k0² of the quartic, tau0 = {tau0}");
    category_map_svg(&m, &title, &cats, |&n| n as usize)
}

/// Over (a, b): is the twisted lattice lower in energy than the untwisted helix
/// (quadrature), and does the paper's final inequality hold?
pub fn energy_figure(k0: f64, tau0: f64, modulus: f64) -> Result<String, PlotError> {
    let e =
        EllipticModulus::from_modulus(modulus).map_err(|e| PlotError::Backend(e.to_string()))?;
    let m = energy_map_ab(
        linspace(0.02, 2.0, 60),
        linspace(0.05, 3.0, 40),
        k0,
        tau0,
        e,
    );
    let cats = [
        cat("no lattice", BLACK),
        cat("twist lower, paper's inequality holds", GREEN),
        cat("twist lower, inequality fails", BLUE),
        cat("twist higher, inequality holds", RED),
        cat("twist higher, inequality fails", RGBColor(200, 200, 200)),
        cat("twist lower, inequality undefined (a > 1)", CYAN),
        cat("twist higher, inequality undefined (a > 1)", MAGENTA),
    ];
    let title = format!("energy per period, k0 = {k0}, tau0 = {tau0}, modulus = {modulus}");
    category_map_svg(&m, &title, &cats, |v| match v {
        None => 0,
        Some(p) => match (p.twist_is_lower(), p.paper_inequality_holds()) {
            (true, Some(true)) => 1,
            (true, Some(false)) => 2,
            (false, Some(true)) => 3,
            (false, Some(false)) => 4,
            (true, None) => 5,
            (false, None) => 6,
        },
    })
}

/// Energy per period against the modulus: quadrature, the paper's `eq:E-periodic`, and
/// the untwisted helix over the same length.
pub fn energy_modulus_figure(p: &RodParams) -> Result<String, PlotError> {
    let mus = linspace(0.05, 0.995, 120);
    let pts = energy_over_modulus(p, &mus);
    let pick = |f: &dyn Fn(&crate::rod::maps::EnergyPoint) -> Option<f64>| -> Vec<(f64, f64)> {
        pts.iter()
            .filter_map(|(mu, e)| e.as_ref().and_then(|e| f(e).map(|v| (*mu, v))))
            .collect()
    };
    let series = [
        Series {
            label: "E_twist (quadrature)".into(),
            points: pick(&|e| Some(e.quadrature)),
        },
        Series {
            label: "E_twist (paper, eq:E-periodic)".into(),
            points: pick(&|e| e.paper),
        },
        Series {
            label: "E_no-twist (helix3)".into(),
            points: pick(&|e| Some(e.no_twist)),
        },
    ];
    let title = format!(
        "energy per period, a = {}, b = {}, k0 = {}, tau0 = {}",
        p.a(),
        p.b(),
        p.k0(),
        p.tau0()
    );
    line_plot_svg(&title, "modulus", "energy per period", &series, false)
}

/// Drift of the two ODE witnesses from the smooth lattice, and of the full witness from
/// the untwisted helix, over `periods` periods.
pub fn witness_drift_figure(
    p: &RodParams,
    modulus: f64,
    periods: f64,
) -> Result<String, PlotError> {
    let e =
        EllipticModulus::from_modulus(modulus).map_err(|e| PlotError::Backend(e.to_string()))?;
    let bad = |e: &dyn std::fmt::Display| PlotError::Backend(e.to_string());
    let smooth = TwistProfile::smooth_lattice(*p, e).map_err(|e| bad(&e))?;
    let d = smooth.length_scale().ok_or(PlotError::EmptyData)?;
    let tol = Tolerances::default();
    let n = (periods * 10.0) as usize;
    let red = reduced_drift_series(&smooth, 0.0, periods * d, n, &tol).map_err(|e| bad(&e))?;
    let full = full_drift_series(&smooth, 0.0, periods * d, n, &tol).map_err(|e| bad(&e))?;
    let helix = full_drift_series(&TwistProfile::constant(*p), 0.0, periods * d, n, &tol)
        .map_err(|e| bad(&e))?;
    let per = |s: f64| s / d;
    let series = [
        Series {
            label: "|Δφ| reduced equation, smooth lattice".into(),
            points: red.iter().map(|&(s, v)| (per(s), v)).collect(),
        },
        Series {
            label: "|Δκ| full system, smooth lattice".into(),
            points: full.iter().map(|&(s, v, _)| (per(s), v)).collect(),
        },
        Series {
            label: "|Δτ| full system, smooth lattice".into(),
            points: full.iter().map(|&(s, _, v)| (per(s), v)).collect(),
        },
        Series {
            label: "|Δκ| full system, untwisted helix".into(),
            points: helix.iter().map(|&(s, v, _)| (per(s), v)).collect(),
        },
    ];
    let title = format!(
        "ODE witnesses (DP5(4), rtol {:e}), modulus {modulus}",
        tol.rtol
    );
    line_plot_svg(&title, "periods", "drift", &series, true)
}

/// Largest scaled residual of the force balance and of the twist equation against the
/// modulus, for the smooth and the printed lattice, with the named bounds.
pub fn residual_modulus_figure(p: &RodParams) -> Result<String, PlotError> {
    use crate::tolerances::{RESIDUAL_FAILURE_FLOOR, RESIDUAL_ROUNDING_BOUND};
    let mus = linspace(0.02, 0.999, 100);
    let mut series = Vec::new();
    for kind in [ProfileKind::Smooth, ProfileKind::Printed] {
        let r = residuals_over_modulus(kind, p, &mus);
        let pts = |f: fn(&crate::rod::maps::LatticeResiduals) -> f64| -> Vec<(f64, f64)> {
            r.iter()
                .filter_map(|(mu, v)| v.as_ref().map(|v| (*mu, f(v))))
                .collect()
        };
        series.push(Series {
            label: format!("{}: force balance f1s/f2s/f3s", kind.name()),
            points: pts(|v| v.force_balance),
        });
        series.push(Series {
            label: format!("{}: twist equation f3", kind.name()),
            // A residual of exactly 0 is drawn at ε/4 so that it stays on the log scale.
            points: pts(|v| v.twist_equation.max(f64::EPSILON / 4.0)),
        });
    }
    for (label, y) in [
        ("rounding bound", RESIDUAL_ROUNDING_BOUND),
        ("failure floor", RESIDUAL_FAILURE_FLOOR),
    ] {
        series.push(Series {
            label: label.into(),
            points: vec![(mus[0], y), (mus[mus.len() - 1], y)],
        });
    }
    let title = format!(
        "largest scaled residual, a = {}, b = {}, k0 = {}, tau0 = {}",
        p.a(),
        p.b(),
        p.k0(),
        p.tau0()
    );
    line_plot_svg(&title, "modulus", "scaled residual", &series, true)
}

/// The figures of the numerical cross-check with their file names, for the report.
pub fn numerical_figures() -> Result<Vec<(String, String)>, PlotError> {
    let p = RodParams::new(0.5, 1.3, 0.8, 0.4).map_err(|e| PlotError::Backend(e.to_string()))?;
    Ok(vec![
        ("c0_sign.svg".into(), c0_sign_figure(1.0, 0.5)?),
        ("quartic_roots.svg".into(), quartic_roots_figure(1.0)?),
        ("energy_map.svg".into(), energy_figure(1.0, 0.5, 0.8)?),
        ("energy_modulus.svg".into(), energy_modulus_figure(&p)?),
        (
            "witness_drift.svg".into(),
            witness_drift_figure(&p, 0.9, 100.0)?,
        ),
        ("residual_modulus.svg".into(), residual_modulus_figure(&p)?),
    ])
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
    fn residual_figure_draws_both_lattices_and_both_bounds() {
        let p = RodParams::new(0.5, 1.3, 0.8, 0.4).unwrap();
        let svg = residual_modulus_figure(&p).unwrap();
        for label in [
            "smooth: force balance",
            "printed: twist equation",
            "rounding bound",
            "failure floor",
        ] {
            assert!(svg.contains(label), "{label}");
        }
    }

    #[test]
    fn quartic_figure_shows_every_root_count() {
        let svg = quartic_roots_figure(1.0).unwrap();
        for label in ["no positive k0²", "one", "two"] {
            assert!(svg.contains(label), "{label}");
        }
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
