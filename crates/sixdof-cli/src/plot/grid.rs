//! Maps over a sweep's grid: a value as colour ([`map`]) or a category ([`category_map`]);
//! over a sweep of one quantity, a value as a line against it ([`profile`]).

use std::ops::Range;
use std::path::Path;

use anyhow::{bail, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use sixdof::sweep::{Axis, Variable};

use super::{
    display_name, font, level_color, padded_range, render, series, significant, text_size,
    tick_label, tick_step, DrawResult, Figure, Line, Panel,
};
use sixdof::modes::handling::Level;

/// The colour of a cell without a value.
const MISSING: RGBColor = RGBColor(200, 200, 200);

/// Colours of categories without a colour of their own.
const CATEGORY_COLORS: [RGBColor; 9] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(240, 228, 66),
    RGBColor(0, 0, 0),
    RGBColor(140, 86, 75),
    RGBColor(148, 103, 189),
];

/// A heat map of a value over a sweep's grid: one cell per grid point, coloured on a
/// perceptually uniform scale (viridis) with a colour bar labelled `value_label` (give
/// the unit in it, `"alpha (deg)"`, and the values in that unit), cells without a value
/// (`None`, or not finite) grey. With few enough cells each is also written in.
///
/// `x` runs along the horizontal axis, `y` (when the sweep has a second axis) along the
/// vertical; `values` is row-major with `y` outer: `values[iy * nx + ix]`, so
/// `nx * ny` long (`nx` for a one-axis sweep, `y = None`, drawn as one row). A
/// sweep's points are in this order when its axes are `[y, x]`. The axes are labelled
/// with the variable's name and unit, angles (gamma, bank) in degrees. Each cell spans
/// halfway to its neighbours, so unevenly spaced values are drawn where they are.
///
/// Fails, before writing, when `values` does not have `nx * ny` entries.
pub fn map(
    path: &Path,
    title: &str,
    x: &Axis,
    y: Option<&Axis>,
    values: &[Option<f64>],
    value_label: &str,
) -> Result<()> {
    let grid = Grid::new(x, y, values.len())?;
    let values: Vec<Option<f64>> = values.iter().map(|v| v.filter(|v| v.is_finite())).collect();
    let figure = GridFigure {
        title,
        grid,
        fill: Fill::Values {
            values,
            label: value_label,
        },
    };
    render(path, figure.size(), &figure)
}

/// A value along a one-axis sweep, drawn as a line against the swept quantity: `x`
/// along the horizontal axis (labelled as for [`map`], angles in degrees), `values[i]`
/// at `x.values[i]` on the vertical axis labelled `value_label` (give the unit in it).
/// Points without a value (`None`, or not finite) break the line.
///
/// Fails, before writing, when `values` is not as long as `x`.
pub fn profile(
    path: &Path,
    title: &str,
    x: &Axis,
    values: &[Option<f64>],
    value_label: &str,
) -> Result<()> {
    if values.len() != x.values.len() {
        bail!(
            "cannot draw the line: {} values for {} values of {}",
            values.len(),
            x.values.len(),
            x.variable.name()
        );
    }
    let axis = GridAxis::new(x);
    let scale = display_scale(x.variable);
    let points = x
        .values
        .iter()
        .zip(values)
        .map(|(x, v)| (x * scale, v.unwrap_or(f64::NAN)))
        .collect();
    let panel = Panel {
        y_label: value_label.to_string(),
        lines: vec![Line::new(value_label, points)],
    };
    series(path, title, &axis.label, &[panel])
}

/// The grid of a sweep coloured by category: a trim's outcome (`"trimmed"`, or why not:
/// `"alpha"`, `"throttle"`, `"elevator"`, `"no convergence"`, ...) or a handling Level
/// (`"1"`, `"2"`, `"3"`, `"worse than 3"`), with a legend of the categories and how many
/// cells each has. `"trimmed"` and the Levels have fixed colours (green for trimmed and
/// Level 1, then amber, vermilion, red); other categories take colours in order of
/// first appearance, numbers in numeric order. `None` cells are grey ("no value").
///
/// The grid, its order and the one-axis case are as for [`map`]: `categories[iy * nx +
/// ix]`, `nx * ny` long, which is checked before writing.
pub fn category_map(
    path: &Path,
    title: &str,
    x: &Axis,
    y: Option<&Axis>,
    categories: &[Option<String>],
) -> Result<()> {
    let grid = Grid::new(x, y, categories.len())?;
    let names = category_order(categories);
    let colors = category_colors(&names);
    let cells = categories
        .iter()
        .map(|c| c.as_ref().and_then(|c| names.iter().position(|n| n == c)))
        .collect();
    let figure = GridFigure {
        title,
        grid,
        fill: Fill::Categories {
            names,
            colors,
            cells,
        },
    };
    render(path, figure.size(), &figure)
}

/// The distinct categories: numbers in numeric order if all are numbers, else in order
/// of first appearance with `trimmed` first.
fn category_order(categories: &[Option<String>]) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for c in categories.iter().flatten() {
        if !names.contains(c) {
            names.push(c.clone());
        }
    }
    let number = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    if names.iter().all(|n| number(n).is_some()) {
        names.sort_by(|a, b| {
            number(a)
                .unwrap_or(0.0)
                .total_cmp(&number(b).unwrap_or(0.0))
        });
    } else if let Some(i) = names.iter().position(|n| n == "trimmed") {
        let trimmed = names.remove(i);
        names.insert(0, trimmed);
    }
    names
}

/// A colour per category: fixed ones for `trimmed` and the Levels, the palette in order
/// for the rest.
fn category_colors(names: &[String]) -> Vec<RGBColor> {
    let fixed = |name: &str| match name {
        "trimmed" | "1" => Some(level_color(Level::One)),
        "2" => Some(level_color(Level::Two)),
        "3" => Some(level_color(Level::Three)),
        "worse than 3" => Some(level_color(Level::WorseThanThree)),
        _ => None,
    };
    let used: Vec<RGBColor> = names.iter().filter_map(|n| fixed(n)).collect();
    let mut palette = CATEGORY_COLORS
        .iter()
        .copied()
        .filter(|c| !used.contains(c))
        .cycle();
    names
        .iter()
        .map(|n| fixed(n).unwrap_or_else(|| palette.next().unwrap_or(CATEGORY_COLORS[0])))
        .collect()
}

/// One axis of the grid as drawn.
struct GridAxis {
    label: String,
    /// The cells' extents, display units (non-finite for a non-finite value).
    cells: Vec<(f64, f64)>,
    range: Range<f64>,
}

impl GridAxis {
    fn new(axis: &Axis) -> Self {
        let scale = display_scale(axis.variable);
        let unit = match axis.variable {
            Variable::Gamma | Variable::Bank => "deg",
            v if v.unit() == "1" => "-",
            v => v.unit(),
        };
        let name = match axis.variable {
            Variable::Mach => "Mach".to_string(),
            Variable::Xcg => "CG position".to_string(),
            v => display_name(v.name()),
        };
        let unit = match axis.variable {
            Variable::Xcg => "fraction of the chord",
            _ => unit,
        };
        let values: Vec<f64> = axis.values.iter().map(|v| v * scale).collect();
        let cells = cell_extents(&values);
        let range = padded_range(
            cells
                .iter()
                .flat_map(|&(a, b)| [a, b])
                .filter(|v| v.is_finite()),
        );
        // No padding: the cells fill the plot.
        let (lo, hi) = cells
            .iter()
            .flat_map(|&(a, b)| [a, b])
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        let range = if lo < hi { lo..hi } else { range };
        Self {
            label: format!("{name} ({unit})"),
            cells,
            range,
        }
    }
}

/// The factor from a variable's SI values to the unit its axis shows (degrees for angles).
fn display_scale(variable: Variable) -> f64 {
    match variable {
        Variable::Gamma | Variable::Bank => 1.0f64.to_degrees(),
        _ => 1.0,
    }
}

/// Each value's cell: halfway to its neighbours, as far beyond the ends as the nearest
/// neighbour is (a single value: 5 % of itself, at least 0.5, either side).
fn cell_extents(values: &[f64]) -> Vec<(f64, f64)> {
    let n = values.len();
    (0..n)
        .map(|i| {
            let v = values[i];
            let half_to = |j: usize| 0.5 * (values[j] - v);
            let (before, after) = match (i.checked_sub(1), (i + 1 < n).then_some(i + 1)) {
                (Some(a), Some(b)) => (half_to(a), half_to(b)),
                (Some(a), None) => (half_to(a), -half_to(a)),
                (None, Some(b)) => (-half_to(b), half_to(b)),
                (None, None) => {
                    let h = (0.05 * v.abs()).max(0.5);
                    (-h, h)
                }
            };
            let (a, b) = (v + before, v + after);
            if a.is_finite() && b.is_finite() && a != b {
                (a.min(b), a.max(b))
            } else if v.is_finite() {
                let h = (0.05 * v.abs()).max(0.5);
                (v - h, v + h)
            } else {
                (f64::NAN, f64::NAN)
            }
        })
        .collect()
}

/// The grid of a map: one or two axes.
struct Grid {
    x: GridAxis,
    y: Option<GridAxis>,
}

impl Grid {
    /// The grid, checking that it has `len` cells.
    fn new(x: &Axis, y: Option<&Axis>, len: usize) -> Result<Self> {
        let (nx, ny) = (x.values.len(), y.map_or(1, |y| y.values.len()));
        if nx * ny != len {
            bail!(
                "cannot draw the map: {len} values for a grid of {nx} {} x {ny} {}",
                x.variable.name(),
                y.map_or("(no second axis)", |y| y.variable.name())
            );
        }
        Ok(Self {
            x: GridAxis::new(x),
            y: y.map(GridAxis::new),
        })
    }

    fn nx(&self) -> usize {
        self.x.cells.len()
    }

    /// The cells' rectangles (data coordinates, `y` 0..1 for one axis), row-major.
    fn cells(&self) -> Vec<[(f64, f64); 2]> {
        let rows: Vec<(f64, f64)> = match &self.y {
            Some(y) => y.cells.clone(),
            None => vec![(0.0, 1.0)],
        };
        rows.iter()
            .flat_map(|&(y0, y1)| {
                self.x
                    .cells
                    .iter()
                    .map(move |&(x0, x1)| [(x0, y0), (x1, y1)])
            })
            .collect()
    }
}

/// What colours the cells.
enum Fill<'a> {
    /// A value on a colour scale.
    Values {
        values: Vec<Option<f64>>,
        label: &'a str,
    },
    /// Categories: their names, colours and each cell's index among them.
    Categories {
        names: Vec<String>,
        colors: Vec<RGBColor>,
        cells: Vec<Option<usize>>,
    },
}

/// The figure of [`map`] and [`category_map`].
struct GridFigure<'a> {
    title: &'a str,
    grid: Grid,
    fill: Fill<'a>,
}

impl GridFigure<'_> {
    /// The figure's size, px: a one-axis map is a strip.
    fn size(&self) -> (u32, u32) {
        match self.grid.y {
            Some(_) => (1200, 800),
            None => (1200, 440),
        }
    }
}

/// The colour of `t` in 0..1 on a viridis-like scale.
fn viridis(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + f * (q - p)).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The value range of a colour scale: the finite values' extent, widened when they are
/// all equal.
fn value_range(values: &[Option<f64>]) -> Range<f64> {
    let (lo, hi) = values
        .iter()
        .flatten()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(*v), hi.max(*v))
        });
    if lo > hi {
        0.0..1.0
    } else if hi - lo <= 1e-9 * lo.abs().max(hi.abs()).max(1e-300) {
        padded_range([lo, hi].into_iter())
    } else {
        lo..hi
    }
}

impl Figure for GridFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let area = super::titled(root, self.title, None)?;
        let (w, _) = area.dim_in_pixel();
        let side = match &self.fill {
            Fill::Values { .. } => 200,
            Fill::Categories { names, .. } => {
                let style = font(16);
                let widest = names
                    .iter()
                    .map(|n| text_size(root, &format!("Level {n} (0000)"), &style).0)
                    .max()
                    .unwrap_or(0)
                    .max(text_size(root, "no value (0000)", &style).0);
                (widest + 60).clamp(160, w as i32 / 3) as u32
            }
        };
        let (main, legend) = area.split_horizontally(w.saturating_sub(side));
        let grid = &self.grid;
        let y_range = grid.y.as_ref().map_or(0.0..1.0, |y| y.range.clone());
        let x_step = tick_step(&grid.x.range);
        let y_step = tick_step(&y_range);
        let mut chart = ChartBuilder::on(&main)
            .margin(14)
            .x_label_area_size(56)
            .y_label_area_size(if grid.y.is_some() { 84 } else { 20 })
            .build_cartesian_2d(grid.x.range.clone(), y_range.clone())?;
        let colors: Vec<RGBColor> = match &self.fill {
            Fill::Values { values, .. } => {
                let range = value_range(values);
                values
                    .iter()
                    .map(|v| {
                        v.map_or(MISSING, |v| {
                            viridis((v - range.start) / (range.end - range.start))
                        })
                    })
                    .collect()
            }
            Fill::Categories { colors, cells, .. } => cells
                .iter()
                .map(|c| c.map_or(MISSING, |i| colors[i]))
                .collect(),
        };
        let rects = grid.cells();
        let finite = |r: &[(f64, f64); 2]| r.iter().all(|p| p.0.is_finite() && p.1.is_finite());
        for (rect, color) in rects.iter().zip(&colors) {
            if finite(rect) {
                chart
                    .plotting_area()
                    .draw(&Rectangle::new(*rect, color.filled()))?;
            }
        }
        // Thin white edges between cells large enough to show them.
        let cell_px = |r: &[(f64, f64); 2]| {
            let (a, b) = (chart.backend_coord(&r[0]), chart.backend_coord(&r[1]));
            ((b.0 - a.0).abs(), (b.1 - a.1).abs())
        };
        let smallest = rects
            .iter()
            .filter(|r| finite(r))
            .map(cell_px)
            .fold((i32::MAX, i32::MAX), |m, s| (m.0.min(s.0), m.1.min(s.1)));
        if smallest.0 >= 8 && smallest.1 >= 8 {
            for rect in rects.iter().filter(|r| finite(r)) {
                chart
                    .plotting_area()
                    .draw(&Rectangle::new(*rect, WHITE.stroke_width(1)))?;
            }
        }
        // The values written in when the cells have room.
        if let Fill::Values { values, .. } = &self.fill {
            let range = value_range(values);
            if smallest.0 >= 56 && smallest.1 >= 22 {
                let style = font(15).pos(Pos::new(HPos::Center, VPos::Center));
                for (rect, value) in rects.iter().zip(values) {
                    let (Some(v), true) = (value, finite(rect)) else {
                        continue;
                    };
                    let t = (v - range.start) / (range.end - range.start);
                    let color = if t < 0.6 { WHITE } else { BLACK };
                    let centre = (0.5 * (rect[0].0 + rect[1].0), 0.5 * (rect[0].1 + rect[1].1));
                    chart.plotting_area().draw(&Text::new(
                        significant(*v),
                        centre,
                        style.color(&color),
                    ))?;
                }
            }
        }
        let x_format = |x: &f64| tick_label(*x, x_step);
        let y_format = |y: &f64| tick_label(*y, y_step);
        let mut mesh = chart.configure_mesh();
        mesh.disable_mesh()
            .x_desc(grid.x.label.as_str())
            .x_labels(8)
            .x_label_formatter(&x_format)
            .y_label_formatter(&y_format)
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18));
        match &grid.y {
            Some(y) => mesh.y_desc(y.label.as_str()).y_labels(8),
            None => mesh.y_labels(0),
        };
        mesh.draw()?;
        if grid.nx() == 0 {
            let (px, py) = chart.plotting_area().get_pixel_range();
            root.draw(&Text::new(
                "no grid points",
                (px.start + 20, (py.start + py.end) / 2),
                font(18).color(&BLACK),
            ))?;
        }

        match &self.fill {
            Fill::Values { values, label } => draw_color_bar(&legend, values, label),
            Fill::Categories {
                names,
                colors,
                cells,
            } => draw_categories(&legend, names, colors, cells),
        }
    }
}

/// The colour bar of a map, with a "no value" swatch below it when cells are missing.
fn draw_color_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    values: &[Option<f64>],
    label: &str,
) -> DrawResult<DB> {
    let range = value_range(values);
    let step = tick_step(&range);
    let mut bar = ChartBuilder::on(area)
        .margin_top(14)
        .margin_bottom(14 + 40)
        .margin_left(10)
        .margin_right(10)
        .x_label_area_size(56)
        .right_y_label_area_size(95)
        .build_cartesian_2d(0.0..1.0, range.clone())?;
    let n = 100;
    let span = range.end - range.start;
    bar.draw_series((0..n).map(|i| {
        let (a, b) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
        Rectangle::new(
            [(0.0, range.start + a * span), (1.0, range.start + b * span)],
            viridis(0.5 * (a + b)).filled(),
        )
    }))?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(label)
        .y_labels(7)
        .y_label_formatter(&|y| tick_label(*y, step))
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .draw()?;
    if values.iter().any(Option::is_none) {
        let (_, h) = area.dim_in_pixel();
        let y = h as i32 - 14 - 56 - 40 + 12;
        let x = 10;
        area.draw(&Rectangle::new(
            [(x, y), (x + 22, y + 18)],
            MISSING.filled(),
        ))?;
        area.draw(&Text::new("no value", (x + 30, y), font(16).color(&BLACK)))?;
    }
    Ok(())
}

/// The legend of a category map: a swatch, the name and the count of each category.
fn draw_categories<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    names: &[String],
    colors: &[RGBColor],
    cells: &[Option<usize>],
) -> DrawResult<DB> {
    let style = font(16).color(&BLACK);
    let (x, mut y) = (10, 30);
    let missing = cells.iter().filter(|c| c.is_none()).count();
    let entries = names
        .iter()
        .enumerate()
        .map(|(i, n)| {
            let count = cells.iter().filter(|c| **c == Some(i)).count();
            let name = match n.as_str() {
                "1" | "2" | "3" | "worse than 3" => format!("Level {n}"),
                _ => n.clone(),
            };
            (format!("{name} ({count})"), colors[i])
        })
        .chain((missing > 0).then(|| (format!("no value ({missing})"), MISSING)));
    for (text, color) in entries {
        area.draw(&Rectangle::new([(x, y), (x + 24, y + 20)], color.filled()))?;
        area.draw(&Rectangle::new(
            [(x, y), (x + 24, y + 20)],
            RGBColor(120, 120, 120).stroke_width(1),
        ))?;
        area.draw(&Text::new(text, (x + 34, y + 1), style.clone()))?;
        y += 30;
    }
    Ok(())
}
