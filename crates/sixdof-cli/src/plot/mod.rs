//! Plots for `--plot FILE.png|.svg`: the standard time-history figure, a general
//! multi-panel line plot ([`series`]), the complex plane of the modes ([`eigenvalues`]),
//! the handling-qualities chart ([`handling`]), the linearity check ([`linearity`]) and
//! maps over a sweep's grid ([`map`], [`category_map`]) or lines along a one-axis sweep
//! ([`profile`]).
//!
//! Every function writes PNG or SVG by the path's extension (`.png`, `.svg`, any case)
//! and refuses any other extension before creating a file. Degenerate data (empty
//! slices, NaN, a single point, constant values) are drawn, never a panic.
//!
//! Drawn with plotters and the bundled DejaVu Sans font (`assets/DejaVuSans.ttf`, its
//! license beside it), so no system font library is needed. The library's results are
//! SI with angles in radians; this module converts angles to degrees for display only.

use std::ops::Range;
use std::path::Path;
use std::sync::OnceLock;

use anyhow::{anyhow, bail, Context, Result};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};
use sixdof::simulate::TimeHistory;

mod grid;
mod linearity;
mod modes;

pub use grid::{category_map, map, profile};
pub use linearity::linearity;
pub use modes::{eigenvalues, eigenvalues_svg, handling, handling_svg};

/// The bundled font, registered as plotters' `sans-serif`.
static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// Line colours, in order (a colour-blind-friendly set: Okabe and Ito).
const COLORS: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

/// Size of the time-history figure, px.
const TIME_HISTORY_SIZE: (u32, u32) = (1600, 1200);

/// One panel of a [`series`] plot: a y axis and the lines drawn against it.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The y-axis label, with its unit: `"alpha (deg)"`.
    pub y_label: String,
    /// The lines; a legend is drawn when there is more than one.
    pub lines: Vec<Line>,
}

/// One line of a [`Panel`].
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// The legend entry.
    pub label: String,
    /// `(x, y)` points in drawing order. Non-finite points are skipped and break the line.
    pub points: Vec<(f64, f64)>,
}

impl Line {
    /// A line from its legend entry and points.
    pub fn new(label: &str, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.to_string(),
            points,
        }
    }
}

/// The file formats plots are written in.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Format {
    Png,
    Svg,
}

/// The format of a plot file from its extension (`.png` or `.svg`, any case).
fn format_of(path: &Path) -> Result<Format> {
    let extension = path.extension().map(|e| e.to_string_lossy().to_lowercase());
    match extension.as_deref() {
        Some("png") => Ok(Format::Png),
        Some("svg") => Ok(Format::Svg),
        Some(other) => bail!(
            "cannot plot to '{}': unknown extension '.{other}' (use .png or .svg)",
            path.display()
        ),
        None => bail!(
            "cannot plot to '{}': the file name has no extension (use .png or .svg)",
            path.display()
        ),
    }
}

/// Registers the bundled font with plotters, once.
fn register_bundled_font() -> Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok =
        *REGISTERED.get_or_init(|| register_font("sans-serif", FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err(anyhow!(
            "the bundled font could not be loaded (a build defect)"
        ))
    }
}

/// The standard figure of a simulation: a 3 x 3 grid of airspeed, alpha, beta, body
/// rates, Euler angles, altitude, load factor, control surfaces and throttle against
/// time, 1600 x 1200 px. PNG or SVG by the path's extension.
///
/// Roll and heading are unwrapped (no jumps of 360 deg) for display.
pub fn time_history(path: &Path, title: &str, history: &TimeHistory) -> Result<()> {
    let samples = &history.samples;
    let t: Vec<f64> = samples.iter().map(|s| s.time).collect();
    let line = |label: &str, y: Vec<f64>| Line::new(label, t.iter().copied().zip(y).collect());
    let get = |f: &dyn Fn(&sixdof::simulate::Sample) -> f64| -> Vec<f64> {
        samples.iter().map(f).collect()
    };
    let deg = |f: &dyn Fn(&sixdof::simulate::Sample) -> f64| -> Vec<f64> {
        samples.iter().map(|s| f(s).to_degrees()).collect()
    };
    let panel = |y_label: &str, lines: Vec<Line>| Panel {
        y_label: y_label.to_string(),
        lines,
    };
    let panels = [
        panel(
            "airspeed (m/s)",
            vec![line("airspeed", get(&|s| s.outputs.airspeed))],
        ),
        panel(
            "alpha (deg)",
            vec![line("alpha", deg(&|s| s.outputs.alpha))],
        ),
        panel("beta (deg)", vec![line("beta", deg(&|s| s.outputs.beta))]),
        panel(
            "body rates (deg/s)",
            vec![
                line("p", deg(&|s| s.state.p)),
                line("q", deg(&|s| s.state.q)),
                line("r", deg(&|s| s.state.r)),
            ],
        ),
        panel(
            "attitude (deg)",
            vec![
                line("phi", unwrap_degrees(deg(&|s| s.state.phi))),
                line("theta", deg(&|s| s.state.theta)),
                line("psi", unwrap_degrees(deg(&|s| s.state.psi))),
            ],
        ),
        panel(
            "altitude (m)",
            vec![line("altitude", get(&|s| s.state.altitude))],
        ),
        panel(
            "load factor (-)",
            vec![line("load factor", get(&|s| s.outputs.load_factor))],
        ),
        panel(
            "control surfaces (deg)",
            vec![
                line("elevator", deg(&|s| s.controls.elevator)),
                line("aileron", deg(&|s| s.controls.aileron)),
                line("rudder", deg(&|s| s.controls.rudder)),
            ],
        ),
        panel(
            "throttle (-)",
            vec![line("throttle", get(&|s| s.controls.throttle))],
        ),
    ];
    // The throttle axis always shows its whole travel, 0 to 1.
    let throttle = padded_range(
        panels[8]
            .lines
            .iter()
            .flat_map(|l| &l.points)
            .map(|(_, y)| *y)
            .chain([0.0, 1.0]),
    );
    let mut y_ranges = vec![None; panels.len()];
    y_ranges[8] = Some(throttle);
    let subtitle = history.stop.as_ref().map(|stop| stop.to_string());
    let lines = Lines {
        title,
        subtitle: subtitle.as_deref(),
        x_label: "time (s)",
        panels: &panels,
        y_ranges: &y_ranges,
        grid: (3, 3),
    };
    render(path, TIME_HISTORY_SIZE, &lines)
}

/// A general multi-panel line plot: every panel shares the x axis (`x_label`, with its
/// unit) and its range; the panels fill a near-square grid. PNG or SVG by the path's
/// extension.
///
/// Degenerate data are drawn, not refused: non-finite points are skipped (breaking the
/// line), a single point is drawn as a dot, and a constant or empty range is padded.
pub fn series(path: &Path, title: &str, x_label: &str, panels: &[Panel]) -> Result<()> {
    series_figure(title, x_label, panels, |size, figure| {
        render(path, size, figure)
    })
}

/// [`series`] as an SVG document in memory.
pub fn series_svg(title: &str, x_label: &str, panels: &[Panel]) -> Result<String> {
    series_figure(title, x_label, panels, |size, figure| {
        render_svg(size, figure)
    })
}

/// Lays out the figure of [`series`] and hands it, with its size, to `draw`.
fn series_figure<T>(
    title: &str,
    x_label: &str,
    panels: &[Panel],
    draw: impl FnOnce((u32, u32), &Lines) -> Result<T>,
) -> Result<T> {
    let n = panels.len().max(1);
    let cols = (n as f64).sqrt().ceil() as usize;
    let rows = n.div_ceil(cols);
    let width = match cols {
        1 => 1000,
        2 => 1300,
        _ => 1600,
    };
    let height = (rows as u32 * 420).clamp(600, 1200);
    let lines = Lines {
        title,
        subtitle: None,
        x_label,
        panels,
        y_ranges: &vec![None; panels.len()],
        grid: (rows, cols),
    };
    draw((width, height), &lines)
}

/// What plotters' drawing calls return on a backend.
type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// A figure that can be drawn on any backend.
trait Figure {
    /// Draws the whole figure on the root area.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// Draws a figure to a file in the format its extension names, `size` px.
fn render(path: &Path, size: (u32, u32), figure: &impl Figure) -> Result<()> {
    let format = format_of(path)?;
    register_bundled_font()?;
    let context = || format!("cannot write the plot '{}'", path.display());
    // Opened here first so that a file that cannot be written is said in words.
    crate::output::create(path).with_context(context)?;
    // plotters' errors borrow the backend's error type; carry them as text.
    match format {
        Format::Png => {
            let root = BitMapBackend::new(path, size).into_drawing_area();
            figure
                .draw(&root)
                .and_then(|()| root.present())
                .map_err(|e| anyhow!("{e}"))
                .with_context(context)
        }
        Format::Svg => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            figure
                .draw(&root)
                .and_then(|()| root.present())
                .map_err(|e| anyhow!("{e}"))
                .with_context(context)
        }
    }
}

/// Draws a figure as an SVG document in memory, `size` px.
fn render_svg(size: (u32, u32), figure: &impl Figure) -> Result<String> {
    register_bundled_font()?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        figure
            .draw(&root)
            .and_then(|()| root.present())
            .map_err(|e| anyhow!("{e}"))
            .context("cannot draw the plot")?;
    }
    Ok(svg)
}

/// Line panels sharing an x axis, in a grid.
struct Lines<'a> {
    title: &'a str,
    subtitle: Option<&'a str>,
    x_label: &'a str,
    panels: &'a [Panel],
    /// One per panel: fixes a panel's y range where it is not `None`.
    y_ranges: &'a [Option<Range<f64>>],
    /// Rows and columns.
    grid: (usize, usize),
}

impl Figure for Lines<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let area = titled(root, self.title, self.subtitle)?;
        let x_range = padded_range(
            self.panels
                .iter()
                .flat_map(|p| &p.lines)
                .flat_map(|l| &l.points)
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .map(|(x, _)| *x),
        );
        for (i, (panel, cell)) in self
            .panels
            .iter()
            .zip(area.split_evenly(self.grid))
            .enumerate()
        {
            let y_range = self.y_ranges.get(i).cloned().flatten();
            draw_panel(&cell, self.x_label, x_range.clone(), y_range, panel)?;
        }
        Ok(())
    }
}

/// The figure's title (30 px) and, in red below it, a subtitle; the area left below.
fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    subtitle: Option<&str>,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut area = root.margin(8, 0, 0, 0).titled(title, ("sans-serif", 30))?;
    if let Some(subtitle) = subtitle {
        area = area.titled(subtitle, ("sans-serif", 20).into_font().color(&RED))?;
    }
    Ok(area)
}

/// One panel: axes, grid, lines and (for more than one line) a legend.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    x_label: &str,
    x_range: Range<f64>,
    y_range: Option<Range<f64>>,
    panel: &Panel,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let y_range = y_range.unwrap_or_else(|| {
        padded_range(
            panel
                .lines
                .iter()
                .flat_map(|l| &l.points)
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .map(|(_, y)| *y),
        )
    });
    let x_step = tick_step(&x_range);
    let y_step = tick_step(&y_range);
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(78)
        .build_cartesian_2d(x_range, y_range)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(panel.y_label.as_str())
        .x_labels(7)
        .y_labels(6)
        .x_label_formatter(&|x| tick_label(*x, x_step))
        .y_label_formatter(&|y| tick_label(*y, y_step))
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(205, 205, 205))
        .draw()?;

    let mut labelled = false;
    for (i, line) in panel.lines.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        let style = color.stroke_width(2);
        let mut first = true;
        for segment in finite_segments(&line.points) {
            let drawn = if segment.len() == 1 {
                chart.draw_series(segment.iter().map(|&p| Circle::new(p, 3, color.filled())))?
            } else {
                chart.draw_series(LineSeries::new(segment.iter().copied(), style))?
            };
            if first && !line.label.is_empty() {
                drawn
                    .label(line.label.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
                labelled = true;
            }
            first = false;
        }
    }
    if labelled && panel.lines.len() > 1 {
        let font = TextStyle::from(("sans-serif", 16).into_font());
        let position = legend_position(&chart, panel, &font);
        chart
            .configure_series_labels()
            .position(position)
            .label_font(font)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .draw()?;
    }
    Ok(())
}

/// The corner (or edge middle) of the plot where the legend hides the fewest points
/// of the lines, upper right when there is a tie.
fn legend_position<DB: DrawingBackend>(
    chart: &ChartContext<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    panel: &Panel,
    font: &TextStyle,
) -> SeriesLabelPosition {
    use SeriesLabelPosition::*;
    let area = chart.plotting_area();
    let (width, height) = area.dim_in_pixel();
    let (base_x, base_y) = area.get_base_pixel();
    // The legend's size as plotters lays it out: a 30 px sample, 10 px margins.
    let (mut text_w, mut text_h) = (0, 0);
    for line in &panel.lines {
        let (w, h) = area
            .estimate_text_size(&line.label, font)
            .unwrap_or((100, 16));
        text_w = text_w.max(w as i32);
        text_h += h as i32 + 4;
    }
    let (legend_w, legend_h) = (text_w + 30 + 20 + 8, text_h + 20 + 8);
    // Where the lines pass, in pixels relative to the plot, sampled along each segment.
    let mut pixels = Vec::new();
    for line in &panel.lines {
        for segment in finite_segments(&line.points) {
            pixels.push(chart.backend_coord(&segment[0]));
            for pair in segment.windows(2) {
                let ((x0, y0), (x1, y1)) = (pair[0], pair[1]);
                pixels.extend((1..=8).map(|k| {
                    let f = k as f64 / 8.0;
                    chart.backend_coord(&(x0 + f * (x1 - x0), y0 + f * (y1 - y0)))
                }));
            }
        }
    }
    let (w, h) = (width as i32, height as i32);
    let candidates = [
        (UpperRight, w - legend_w, 0),
        (UpperLeft, 0, 0),
        (LowerRight, w - legend_w, h - legend_h),
        (LowerLeft, 0, h - legend_h),
        (MiddleRight, w - legend_w, (h - legend_h) / 2),
        (MiddleLeft, 0, (h - legend_h) / 2),
        (UpperMiddle, (w - legend_w) / 2, 0),
        (LowerMiddle, (w - legend_w) / 2, h - legend_h),
    ];
    let hidden = |x: i32, y: i32| {
        pixels
            .iter()
            .filter(|(px, py)| {
                let (px, py) = (px - base_x, py - base_y);
                (x..x + legend_w).contains(&px) && (y..y + legend_h).contains(&py)
            })
            .count()
    };
    candidates
        .into_iter()
        .map(|(position, x, y)| (hidden(x, y), position))
        .min_by_key(|(count, _)| *count)
        .map(|(_, position)| position)
        .unwrap_or(UpperRight)
}

/// The runs of consecutive finite points.
fn finite_segments(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    points
        .split(|(x, y)| !(x.is_finite() && y.is_finite()))
        .filter(|s| !s.is_empty())
        .map(<[_]>::to_vec)
        .collect()
}

/// The range of finite values with a 5 % margin; never empty or of zero width, and at
/// least a thousandth of the values' magnitude wide, so that rounding noise on a
/// constant signal is drawn flat rather than magnified.
fn padded_range(values: impl Iterator<Item = f64>) -> Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return -1.0..1.0;
    }
    let magnitude = lo.abs().max(hi.abs());
    let min_span = (1e-3 * magnitude).max(1e-6);
    let (lo, hi) = if hi - lo < min_span {
        let mid = 0.5 * (lo + hi);
        (mid - 0.5 * min_span, mid + 0.5 * min_span)
    } else {
        (lo, hi)
    };
    let pad = 0.05 * (hi - lo);
    (lo - pad)..(hi + pad)
}

/// A round tick spacing for about six ticks across the range.
fn tick_step(range: &Range<f64>) -> f64 {
    round_step((range.end - range.start) / 6.0)
}

/// The round value (1, 2 or 5 times a power of ten) nearest `raw`; 0 for a step that is
/// not positive and finite.
fn round_step(raw: f64) -> f64 {
    if !(raw > 0.0 && raw.is_finite()) {
        return 0.0;
    }
    let power = 10f64.powf(raw.log10().floor());
    let mantissa = raw / power;
    let nice = if mantissa < 1.5 {
        1.0
    } else if mantissa < 3.5 {
        2.0
    } else if mantissa < 7.5 {
        5.0
    } else {
        10.0
    };
    nice * power
}

/// A tick label with as many decimals as the tick spacing needs.
fn tick_label(value: f64, step: f64) -> String {
    if value == 0.0 {
        return "0".to_string();
    }
    if value.abs() >= 1e6 || step < 1e-4 {
        return format!("{value:.2e}");
    }
    let decimals = (-step.log10().floor()).clamp(0.0, 8.0) as usize;
    let text = format!("{value:.decimals$}");
    // No "-0.0" for a tick at zero.
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        text.trim_start_matches('-').to_string()
    } else {
        text
    }
}

/// The bundled font at a size, px.
fn font(size: u32) -> TextStyle<'static> {
    TextStyle::from(("sans-serif", size).into_font())
}

/// A mid grey for missing values and secondary lines.
const GREY: RGBColor = RGBColor(150, 150, 150);

/// The colour of a handling-qualities Level (1, 2, 3, worse than 3).
fn level_color(level: sixdof::modes::handling::Level) -> RGBColor {
    use sixdof::modes::handling::Level;
    match level {
        Level::One => RGBColor(0, 158, 115),
        Level::Two => RGBColor(230, 159, 0),
        Level::Three => RGBColor(213, 94, 0),
        Level::WorseThanThree => RGBColor(200, 0, 0),
    }
}

/// A name for display: underscores become spaces.
fn display_name(name: &str) -> String {
    name.replace('_', " ")
}

/// A number with three significant digits, no exponent between 1e-4 and 1e6.
fn significant(value: f64) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    if value == 0.0 {
        return "0".to_string();
    }
    let magnitude = value.abs().log10().floor();
    if !(-4.0..6.0).contains(&magnitude) {
        return format!("{value:.2e}");
    }
    let decimals = (2.0 - magnitude).max(0.0) as usize;
    let text = format!("{value:.decimals$}");
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// The range of the positive finite values on a log axis, padded by 5 % of its decades
/// (and to at least a factor of 2 overall); `default` when there are none.
fn log_range(values: impl Iterator<Item = f64>, default: Range<f64>) -> Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return default;
    }
    let (lo, hi) = (lo.log10(), hi.log10());
    let (lo, hi) = if hi - lo < 0.3 {
        let mid = 0.5 * (lo + hi);
        (mid - 0.15, mid + 0.15)
    } else {
        (lo, hi)
    };
    let pad = 0.05 * (hi - lo);
    10f64.powf(lo - pad)..10f64.powf(hi + pad)
}

/// Tick values of a log axis: the labelled ones (1, 2, 5 times a power of ten over a
/// few decades, powers of ten over more) and the unlabelled grid lines.
fn log_ticks(range: &Range<f64>) -> (Vec<f64>, Vec<f64>) {
    let (lo, hi) = (range.start.min(range.end), range.start.max(range.end));
    if !(lo > 0.0 && hi.is_finite()) {
        return (vec![], vec![]);
    }
    let decades = (hi / lo).log10();
    let labelled: &[f64] = if decades <= 0.7 {
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
    } else if decades <= 1.5 {
        &[1.0, 2.0, 3.0, 5.0]
    } else if decades <= 4.0 {
        &[1.0, 2.0, 5.0]
    } else {
        &[1.0]
    };
    let every = (decades / 8.0).ceil().max(1.0) as i32;
    let (first, last) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let (mut bold, mut light) = (Vec::new(), Vec::new());
    for k in first..=last {
        let power = 10f64.powi(k);
        for m in 1..10 {
            let v = m as f64 * power;
            if v < lo * (1.0 - 1e-9) || v > hi * (1.0 + 1e-9) {
                continue;
            }
            if labelled.contains(&(m as f64)) && (m != 1 || k.rem_euclid(every) == 0) {
                bold.push(v);
            } else if decades <= 8.0 {
                light.push(v);
            }
        }
        if decades <= 0.7 {
            let v = 1.5 * power;
            if v >= lo && v <= hi {
                bold.push(v);
            }
        }
    }
    bold.sort_by(f64::total_cmp);
    (bold, light)
}

/// A label for a tick of a log axis.
fn log_label(value: f64) -> String {
    if !(1e-4..1e5).contains(&value) {
        format!("{value:.0e}")
    } else {
        significant(value)
    }
}

/// A rectangle in backend pixels, `(left, top, right, bottom)`.
type PixelRect = (i32, i32, i32, i32);

/// Places text labels beside points so that they overlap neither each other nor the
/// rectangles registered as taken (markers), within a bounding rectangle.
struct Placer {
    bounds: PixelRect,
    taken: Vec<PixelRect>,
}

impl Placer {
    fn new(bounds: PixelRect) -> Self {
        Self {
            bounds,
            taken: Vec::new(),
        }
    }

    /// Marks a rectangle as taken.
    fn take(&mut self, rect: PixelRect) {
        self.taken.push(rect);
    }

    /// Marks a square of half-width `r` around a point as taken.
    fn take_point(&mut self, (x, y): (i32, i32), r: i32) {
        self.take((x - r, y - r, x + r, y + r));
    }

    /// How much of `rect` the taken rectangles cover, px^2.
    fn overlap(&self, rect: PixelRect) -> i64 {
        self.taken
            .iter()
            .map(|t| {
                let w = (rect.2.min(t.2) - rect.0.max(t.0)).max(0) as i64;
                let h = (rect.3.min(t.3) - rect.1.max(t.1)).max(0) as i64;
                w * h
            })
            .sum()
    }

    fn inside(&self, rect: PixelRect) -> bool {
        rect.0 >= self.bounds.0
            && rect.1 >= self.bounds.1
            && rect.2 <= self.bounds.2
            && rect.3 <= self.bounds.3
    }

    /// The top-left corner, in backend pixels, for a label of `size` beside `anchor`:
    /// the first free spot among right, above, below, left (near, then farther), else
    /// the spot inside the bounds that overlaps least. The spot is then taken.
    fn place(&mut self, anchor: (i32, i32), (w, h): (i32, i32)) -> (i32, i32) {
        let (x, y) = anchor;
        let mut spots = Vec::new();
        for d in [8, 22, 40] {
            spots.extend([
                (x + d, y - h / 2),
                (x + d / 2, y - h - d / 2),
                (x + d / 2, y + d / 2),
                (x - w - d, y - h / 2),
                (x - w / 2, y - h - d),
                (x - w / 2, y + d),
                (x - w - d / 2, y - h - d / 2),
                (x - w - d / 2, y + d / 2),
            ]);
        }
        let rect = |(left, top): (i32, i32)| (left, top, left + w, top + h);
        let chosen = spots
            .iter()
            .copied()
            .find(|&s| self.inside(rect(s)) && self.overlap(rect(s)) == 0)
            .or_else(|| {
                spots
                    .iter()
                    .copied()
                    .filter(|&s| self.inside(rect(s)))
                    .min_by_key(|&s| self.overlap(rect(s)))
            })
            .unwrap_or(spots[0]);
        self.take(rect(chosen));
        chosen
    }
}

/// The estimated size of a text, px.
fn text_size<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    text: &str,
    style: &TextStyle,
) -> (i32, i32) {
    let (w, h) = area
        .estimate_text_size(text, style)
        .unwrap_or((8 * text.len() as u32, 16));
    (w as i32, h as i32)
}

/// Angles in degrees with the jumps of 360 deg (wrapping at +-180) taken out.
fn unwrap_degrees(mut angles: Vec<f64>) -> Vec<f64> {
    let mut offset = 0.0;
    let mut previous: Option<f64> = None;
    for a in angles.iter_mut() {
        if !a.is_finite() {
            continue;
        }
        let raw = *a;
        if let Some(p) = previous {
            let jump = raw - p;
            offset -= 360.0 * (jump / 360.0).round();
        }
        previous = Some(raw);
        *a = raw + offset;
    }
    angles
}

#[cfg(test)]
mod tests {
    use super::*;

    use sixdof::eom::Outputs;
    use sixdof::simulate::{Sample, Stop, StopReason};
    use sixdof::{Controls, State};
    use std::path::PathBuf;

    /// A fresh directory under the system's temporary directory.
    fn temp_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!(
            "sixdof-plot-{}-{}-{name}",
            std::process::id(),
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .unwrap()
                .as_nanos()
        ));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// A short made-up history: a pitch oscillation after an elevator doublet, with a
    /// heading that wraps through 180 deg.
    fn synthetic_history() -> TimeHistory {
        let samples = (0..=200)
            .map(|i| {
                let t = i as f64 * 0.05;
                let wave = (-0.3 * t).exp() * (2.0 * t).sin();
                let elevator = if (1.0..2.0).contains(&t) {
                    -0.05
                } else if (2.0..3.0).contains(&t) {
                    0.05
                } else {
                    0.0
                };
                Sample {
                    time: t,
                    state: State {
                        u: 53.0 + wave,
                        w: 2.0,
                        p: 0.01 * wave,
                        q: 0.1 * wave,
                        r: -0.02 * wave,
                        phi: 0.05 * wave,
                        theta: 0.04 + 0.05 * wave,
                        psi: std::f64::consts::PI - 0.1 + 0.02 * t,
                        north: 53.0 * t,
                        altitude: 1000.0 + 20.0 * wave,
                        ..State::zero()
                    },
                    controls: Controls::new(elevator, 0.0, 0.0, 0.5),
                    outputs: Outputs {
                        alpha: 0.04 + 0.03 * wave,
                        beta: 0.0,
                        airspeed: 53.0 + wave,
                        mach: 0.16,
                        dynamic_pressure: 1600.0,
                        load_factor: 1.0 + 0.8 * wave,
                        lateral_load_factor: 0.0,
                        alpha_dot: 0.0,
                    },
                }
            })
            .collect();
        TimeHistory {
            samples,
            stop: None,
            warnings: vec![],
            turbulence: vec![],
            earth: vec![],
        }
    }

    fn size(path: &Path) -> u64 {
        std::fs::metadata(path)
            .unwrap_or_else(|e| panic!("{} was not written: {e}", path.display()))
            .len()
    }

    #[test]
    fn time_history_to_png_and_svg() {
        let dir = temp_dir("history");
        let history = synthetic_history();
        let png = dir.join("history.png");
        let svg = dir.join("history.svg");
        time_history(&png, "navion: elevator doublet", &history).unwrap();
        time_history(&svg, "navion: elevator doublet", &history).unwrap();
        assert!(size(&png) > 20_000, "PNG is only {} bytes", size(&png));
        assert!(size(&svg) > 20_000, "SVG is only {} bytes", size(&svg));
        let text = std::fs::read_to_string(&svg).unwrap();
        for label in [
            "time (s)",
            "alpha (deg)",
            "body rates (deg/s)",
            "throttle (-)",
        ] {
            assert!(text.contains(label), "the SVG has no '{label}'");
        }
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn a_stopped_history_says_why() {
        let dir = temp_dir("stopped");
        let mut history = synthetic_history();
        history.stop = Some(Stop {
            time: 10.0,
            reason: StopReason::Ground,
        });
        let svg = dir.join("stopped.svg");
        time_history(&svg, "stopped", &history).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.contains("reached the ground"));
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn bad_extension_is_an_error_naming_it() {
        let dir = temp_dir("bad");
        let history = synthetic_history();
        let e = time_history(&dir.join("history.jpg"), "t", &history).unwrap_err();
        assert!(e.to_string().contains(".jpg"), "{e}");
        let e = series(&dir.join("history"), "t", "x", &[]).unwrap_err();
        assert!(e.to_string().contains("no extension"), "{e}");
        assert!(!dir.join("history.jpg").exists());
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn degenerate_series_do_not_panic() {
        let dir = temp_dir("degenerate");
        let panels = vec![
            Panel {
                y_label: "constant (m)".into(),
                lines: vec![Line::new("c", vec![(0.0, 5.0), (1.0, 5.0), (2.0, 5.0)])],
            },
            Panel {
                y_label: "single point (-)".into(),
                lines: vec![Line::new("one", vec![(1.0, 0.0)])],
            },
            Panel {
                y_label: "with NaN (-)".into(),
                lines: vec![
                    Line::new(
                        "gap",
                        vec![
                            (0.0, 1.0),
                            (0.5, f64::NAN),
                            (1.0, 2.0),
                            (1.5, 3.0),
                            (f64::INFINITY, 1.0),
                        ],
                    ),
                    Line::new("all NaN", vec![(0.0, f64::NAN)]),
                ],
            },
            Panel {
                y_label: "empty (-)".into(),
                lines: vec![],
            },
            Panel {
                y_label: "tiny noise (m/s)".into(),
                lines: vec![Line::new("u", vec![(0.0, 53.6), (2.0, 53.6 + 1e-12)])],
            },
        ];
        for name in ["degenerate.png", "degenerate.svg"] {
            let path = dir.join(name);
            series(&path, "degenerate data", "x (-)", &panels).unwrap();
            assert!(size(&path) > 5_000);
        }
        // No panels at all, and a history of one sample.
        series(&dir.join("empty.png"), "nothing", "x (-)", &[]).unwrap();
        let mut history = synthetic_history();
        history.samples.truncate(1);
        time_history(&dir.join("one.png"), "one sample", &history).unwrap();
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn ranges_and_labels() {
        assert_eq!(padded_range([].into_iter()), -1.0..1.0);
        let r = padded_range([0.0, 10.0].into_iter());
        assert!((r.start + 0.5).abs() < 1e-12 && (r.end - 10.5).abs() < 1e-12);
        let r = padded_range([100.0, 100.0].into_iter());
        assert!(r.start < 100.0 && r.end > 100.0);
        assert_eq!(tick_step(&(0.0..10.0)), 2.0);
        assert_eq!(tick_label(0.25, 0.05), "0.25");
        assert_eq!(tick_label(-0.0, 0.5), "0");
        assert_eq!(tick_label(-1e-17, 0.5), "0.0");
        assert_eq!(tick_label(1500.0, 500.0), "1500");
        let unwrapped = unwrap_degrees(vec![170.0, 179.0, -179.0, -170.0]);
        assert_eq!(unwrapped, vec![170.0, 179.0, 181.0, 190.0]);
    }

    use sixdof::lti::Complex;
    use sixdof::modes::handling::{evaluate, AircraftClass, Category, Level};
    use sixdof::modes::{Mode, ModeKind};
    use sixdof::response::{AmplitudeStop, Departure, LinearityCheck, LinearityPoint};
    use sixdof::sweep::{Axis, Variable};

    /// A mode with the eigenvalue `re + i im` (`im >= 0`), its measures filled in.
    fn mode(name: &str, kind: ModeKind, model: &str, re: f64, im: f64) -> Mode {
        let lambda = Complex::new(re, im);
        let oscillatory = im > 0.0;
        let wn = lambda.norm();
        Mode {
            name: name.to_string(),
            kind,
            model: model.to_string(),
            eigenvalue: lambda,
            oscillatory,
            split: false,
            natural_frequency: oscillatory.then_some(wn),
            damping_ratio: oscillatory.then_some(-re / wn),
            damped_frequency: oscillatory.then_some(im),
            period: oscillatory.then(|| 2.0 * std::f64::consts::PI / im),
            time_constant: (!oscillatory && re != 0.0).then(|| 1.0 / re.abs()),
            time_to_half: (re < 0.0).then(|| std::f64::consts::LN_2 / -re),
            time_to_double: (re > 0.0).then(|| std::f64::consts::LN_2 / re),
            cycles_to_half: None,
            cycles_to_double: None,
            shape: vec![],
            shape_reference: "theta".to_string(),
            near_defective: false,
        }
    }

    /// The modes of a light airplane: longitudinal and lateral models, and a full model
    /// with slightly different roots.
    fn airplane_modes() -> Vec<Mode> {
        let mut modes = vec![
            mode(
                "short_period",
                ModeKind::ShortPeriod,
                "longitudinal",
                -2.2,
                3.4,
            ),
            mode("phugoid", ModeKind::Phugoid, "longitudinal", -0.012, 0.21),
            mode(
                "dutch_roll",
                ModeKind::DutchRoll,
                "lateral_beta",
                -0.45,
                2.4,
            ),
            mode("roll", ModeKind::Roll, "lateral_beta", -8.4, 0.0),
            mode("spiral", ModeKind::Spiral, "lateral_beta", 0.009, 0.0),
        ];
        let full: Vec<Mode> = modes
            .iter()
            .map(|m| {
                let mut m = m.clone();
                m.model = "full".to_string();
                m.eigenvalue *= 1.02;
                m
            })
            .chain([mode("heading", ModeKind::Heading, "full", 0.0, 0.0)])
            .collect();
        modes.extend(full);
        modes
    }

    /// Every function refuses a bad extension before writing.
    #[test]
    fn every_plot_refuses_a_bad_extension() {
        let dir = temp_dir("extensions");
        let bad = dir.join("plot.jpg");
        let axis = Axis {
            variable: Variable::Speed,
            values: vec![40.0, 50.0],
        };
        let hq = evaluate(&airplane_modes(), 5.0, AircraftClass::I, Category::A);
        let errors = [
            series(&bad, "t", "x", &[]).unwrap_err(),
            eigenvalues(&bad, "t", &airplane_modes()).unwrap_err(),
            handling(&bad, "t", &hq).unwrap_err(),
            linearity(&bad, "t", &linearity_check()).unwrap_err(),
            map(&bad, "t", &axis, None, &[Some(1.0), None], "v (-)").unwrap_err(),
            category_map(&bad, "t", &axis, None, &[None, None]).unwrap_err(),
        ];
        for e in errors {
            assert!(e.to_string().contains(".jpg"), "{e}");
        }
        assert!(!bad.exists());
        std::fs::remove_dir_all(dir).unwrap();
    }

    /// Draws a plot to PNG and SVG and returns the SVG's text.
    fn both(dir: &Path, name: &str, draw: impl Fn(&Path) -> Result<()>) -> String {
        let png = dir.join(format!("{name}.png"));
        let svg = dir.join(format!("{name}.svg"));
        draw(&png).unwrap();
        draw(&svg).unwrap();
        assert!(
            size(&png) > 10_000,
            "{name}.png is only {} bytes",
            size(&png)
        );
        assert!(
            size(&svg) > 5_000,
            "{name}.svg is only {} bytes",
            size(&svg)
        );
        std::fs::read_to_string(&svg).unwrap()
    }

    #[test]
    fn series_overlays_linear_and_nonlinear() {
        let dir = temp_dir("series");
        let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.1).collect();
        let panel = |name: &str, k: f64| Panel {
            y_label: format!("{name} (deg)"),
            lines: vec![
                Line::new("linear", t.iter().map(|&t| (t, (k * t).sin())).collect()),
                Line::new(
                    "nonlinear",
                    t.iter().map(|&t| (t, 1.1 * (k * t).sin())).collect(),
                ),
            ],
        };
        let panels = [panel("alpha", 1.0), panel("q", 2.0), panel("theta", 0.5)];
        let text = both(&dir, "series", |p| {
            series(p, "linear and nonlinear", "time (s)", &panels)
        });
        assert!(text.contains("nonlinear") && text.contains("alpha (deg)"));
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn eigenvalues_of_several_models() {
        let dir = temp_dir("eigenvalues");
        let modes = airplane_modes();
        let text = both(&dir, "eigenvalues", |p| {
            eigenvalues(p, "navion: modes", &modes)
        });
        for label in [
            "short period",
            "phugoid",
            "spiral",
            "full",
            "real part (1/s)",
        ] {
            assert!(text.contains(label), "the SVG has no '{label}'");
        }
        // One model, no slow roots: one panel.
        let fast = &modes[..1];
        both(&dir, "one", |p| eigenvalues(p, "short period", fast));
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn degenerate_eigenvalues_do_not_panic() {
        let dir = temp_dir("eigen-degenerate");
        let cases = [
            vec![],
            vec![mode("heading", ModeKind::Heading, "full", 0.0, 0.0)],
            vec![mode("x", ModeKind::Unidentified, "m", f64::NAN, 1.0)],
            vec![
                mode("a", ModeKind::Unidentified, "m", -1.0, 0.0),
                mode("b", ModeKind::Unidentified, "m", -1.0, 0.0),
            ],
            vec![mode("up", ModeKind::Unidentified, "m", 3.0, 0.0)],
            vec![mode("osc", ModeKind::Unidentified, "m", 0.0, 2.0)],
        ];
        for (i, modes) in cases.iter().enumerate() {
            for ext in ["png", "svg"] {
                let path = dir.join(format!("case{i}.{ext}"));
                eigenvalues(&path, "degenerate", modes).unwrap();
                assert!(size(&path) > 2_000);
            }
        }
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn handling_chart_and_criteria() {
        let dir = temp_dir("handling");
        let hq = evaluate(&airplane_modes(), 5.0, AircraftClass::I, Category::A);
        assert!(hq.cap.is_some());
        let text = both(&dir, "handling", |p| handling(p, "navion: handling", &hq));
        for label in [
            "Level 1",
            "Level 3",
            "short period damping",
            "spiral time to double",
        ] {
            assert!(text.contains(label), "the SVG has no '{label}'");
        }
        // Nothing to rate, and a divergent short period.
        let none = evaluate(&[], 0.0, AircraftClass::IV, Category::C);
        let text = both(&dir, "none", |p| handling(p, "nothing", &none));
        assert!(text.contains("no criterion"));
        let divergent = evaluate(
            &[
                mode("short_period_real_1", ModeKind::ShortPeriod, "l", 1.5, 0.0),
                mode("short_period_real_2", ModeKind::ShortPeriod, "l", -4.0, 0.0),
            ],
            f64::NAN,
            AircraftClass::IIL,
            Category::B,
        );
        both(&dir, "divergent", |p| handling(p, "divergent", &divergent));
        std::fs::remove_dir_all(dir).unwrap();
    }

    /// The short-period regions drawn are the ones `evaluate` rates with: just inside
    /// each drawn edge the Level is the region's, just outside it is worse.
    #[test]
    fn short_period_regions_match_the_ratings() {
        let rated = |category, zeta: f64, cap: f64| {
            // n/alpha = 1 g/rad: CAP = omega_n^2.
            let wn = cap.sqrt();
            let sp = if zeta < 1.0 {
                let im = wn * (1.0 - zeta * zeta).sqrt();
                vec![mode("sp", ModeKind::ShortPeriod, "l", -zeta * wn, im)]
            } else {
                // Two real roots with the same product and sum.
                let d = wn * (zeta * zeta - 1.0).sqrt();
                vec![
                    mode("sp_1", ModeKind::ShortPeriod, "l", -zeta * wn + d, 0.0),
                    mode("sp_2", ModeKind::ShortPeriod, "l", -zeta * wn - d, 0.0),
                ]
            };
            let hq = evaluate(&sp, 1.0, AircraftClass::I, category);
            let level = |name: &str| {
                hq.criteria
                    .iter()
                    .find(|c| c.name == name)
                    .map(|c| c.level)
                    .unwrap()
            };
            (level("short_period_damping"), level("short_period_cap"))
        };
        let levels = [Level::One, Level::Two, Level::Three, Level::WorseThanThree];
        // The Level the drawn regions give: the best whose band holds the value.
        let drawn = |bands: &[sixdof::modes::handling::LevelBand; 3], x: f64| {
            let inside = |&(lo, hi): &sixdof::modes::handling::LevelBand| {
                x >= lo && hi.is_none_or(|hi| x <= hi)
            };
            levels[bands.iter().position(inside).unwrap_or(3)]
        };
        for category in [Category::A, Category::B, Category::C] {
            let (zeta, cap) = sixdof::modes::handling::short_period_bands(category);
            // Just either side of every edge, the other quantity in Level 1.
            let edges = |bands: &[sixdof::modes::handling::LevelBand; 3]| {
                bands
                    .iter()
                    .flat_map(|&(lo, hi)| [Some(lo), hi])
                    .flatten()
                    .flat_map(|e| [0.99 * e, 1.01 * e])
                    .collect::<Vec<f64>>()
            };
            for z in edges(&zeta) {
                assert_eq!(
                    rated(category, z, 1.0).0,
                    drawn(&zeta, z),
                    "{category:?} {z}"
                );
            }
            for c in edges(&cap) {
                assert_eq!(
                    rated(category, 0.7, c).1,
                    drawn(&cap, c),
                    "{category:?} {c}"
                );
            }
        }
    }

    fn linearity_check() -> LinearityCheck {
        let deg = 1f64.to_radians();
        let curve = (0..12)
            .map(|i| {
                let a = 0.1 * deg * 1.5f64.powi(i);
                let errors = vec![0.02 * a / deg, 0.01 * (a / deg).powi(2) + 0.001];
                let largest = errors.iter().copied().fold(0.0, f64::max);
                LinearityPoint {
                    amplitude: a,
                    largest,
                    state: if errors[0] >= errors[1] { "alpha" } else { "q" }.to_string(),
                    errors,
                }
            })
            .collect();
        LinearityCheck {
            model: "longitudinal".into(),
            control: "elevator".into(),
            unit: "rad".into(),
            states: vec!["alpha".into(), "q".into()],
            threshold: 0.1,
            limit: 12.0 * deg,
            curve,
            departure: Some(Departure {
                amplitude: 3.1 * deg,
                last_within: Some(3.09 * deg),
                state: "q".into(),
                error: 0.101,
            }),
            stopped: None,
        }
    }

    #[test]
    fn linearity_against_amplitude() {
        let dir = temp_dir("linearity");
        let check = linearity_check();
        let text = both(&dir, "linearity", |p| {
            linearity(p, "navion: linearity", &check)
        });
        for label in [
            "elevator amplitude (deg)",
            "threshold 10 %",
            "departs at 3.1 deg",
        ] {
            assert!(text.contains(label), "the SVG has no '{label}'");
        }
        // Throttle, stopped early, no departure; then an empty curve; then NaN and zeros.
        let mut throttle = check.clone();
        throttle.control = "throttle".into();
        throttle.unit = "1".into();
        throttle.limit = 0.5;
        throttle.departure = None;
        throttle.stopped = Some(AmplitudeStop {
            amplitude: 0.3,
            time: 4.2,
            reason: "reached the ground".into(),
        });
        let text = both(&dir, "throttle", |p| linearity(p, "throttle", &throttle));
        assert!(text.contains("throttle amplitude (-)") && text.contains("no departure"));
        let mut empty = check.clone();
        empty.curve.clear();
        empty.departure = None;
        both(&dir, "empty", |p| linearity(p, "empty", &empty));
        let mut bad = check.clone();
        bad.curve[0].errors = vec![f64::NAN, 0.0];
        bad.curve[1].errors = vec![];
        bad.curve[2].amplitude = f64::NAN;
        bad.curve.truncate(4);
        both(&dir, "bad", |p| linearity(p, "bad", &bad));
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn maps_of_a_grid() {
        let dir = temp_dir("maps");
        let speed = Axis {
            variable: Variable::Speed,
            values: sixdof::sweep::linspace(40.0, 90.0, 11),
        };
        let gamma = Axis {
            variable: Variable::Gamma,
            values: sixdof::sweep::linspace(-0.1, 0.1, 5),
        };
        let values: Vec<Option<f64>> = (0..55)
            .map(|k| {
                let (iy, ix) = (k / 11, k % 11);
                (ix > 0).then_some(10.0 - 0.5 * ix as f64 + iy as f64)
            })
            .collect();
        let text = both(&dir, "map", |p| {
            map(
                p,
                "navion: alpha",
                &speed,
                Some(&gamma),
                &values,
                "alpha (deg)",
            )
        });
        for label in ["speed (m/s)", "gamma (deg)", "alpha (deg)", "no value"] {
            assert!(text.contains(label), "the SVG has no '{label}'");
        }
        let reasons = ["trimmed", "alpha", "throttle", "elevator", "no convergence"];
        let categories: Vec<Option<String>> = (0..55)
            .map(|k| (k % 13 != 0).then(|| reasons[(k / 7) % 5].to_string()))
            .collect();
        let text = both(&dir, "categories", |p| {
            category_map(p, "navion: trim", &speed, Some(&gamma), &categories)
        });
        assert!(text.contains("no convergence") && text.contains("gamma (deg)"));
        // One axis: values and Levels.
        let levels: Vec<Option<String>> = (0..11)
            .map(|i| Some(["3", "2", "1", "1", "1", "2", "1", "1", "2", "3", "1"][i].to_string()))
            .collect();
        let one: Vec<Option<f64>> = (0..11).map(|i| Some(i as f64)).collect();
        both(&dir, "map1", |p| {
            map(p, "1-D", &speed, None, &one, "CAP (1/(g s^2))")
        });
        both(&dir, "levels1", |p| {
            category_map(p, "Levels", &speed, None, &levels)
        });
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn degenerate_maps_do_not_panic() {
        let dir = temp_dir("maps-degenerate");
        let one = Axis {
            variable: Variable::Bank,
            values: vec![0.5],
        };
        let none = Axis {
            variable: Variable::Mass,
            values: vec![],
        };
        let odd = Axis {
            variable: Variable::Altitude,
            values: vec![1000.0, f64::NAN, 3000.0, 3000.0],
        };
        type Case<'a> = (&'a Axis, Option<&'a Axis>, Vec<Option<f64>>);
        let cases: Vec<Case> = vec![
            (&one, None, vec![Some(1.0)]),
            (&one, Some(&one), vec![Some(f64::NAN)]),
            (&none, None, vec![]),
            (&none, Some(&one), vec![]),
            (&odd, None, vec![Some(2.0); 4]),
            (&odd, Some(&one), vec![None; 4]),
        ];
        for (i, (x, y, values)) in cases.iter().enumerate() {
            for ext in ["png", "svg"] {
                let path = dir.join(format!("map{i}.{ext}"));
                map(&path, "degenerate", x, *y, values, "v (-)").unwrap();
                assert!(size(&path) > 2_000);
                let path = dir.join(format!("categories{i}.{ext}"));
                let categories: Vec<Option<String>> =
                    values.iter().map(|v| v.map(|v| format!("{v}"))).collect();
                category_map(&path, "degenerate", x, *y, &categories).unwrap();
                assert!(size(&path) > 2_000);
            }
        }
        // A grid and values that do not match are an error, and nothing is written.
        let path = dir.join("mismatch.png");
        let e = map(&path, "t", &odd, Some(&one), &[Some(1.0)], "v").unwrap_err();
        assert!(e.to_string().contains("1 values for a grid of 4"), "{e}");
        assert!(category_map(&path, "t", &odd, None, &[]).is_err());
        assert!(!path.exists());
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn helpers() {
        assert_eq!(significant(0.123456), "0.123");
        assert_eq!(significant(1234.5), "1234");
        assert_eq!(significant(2.0), "2");
        assert_eq!(significant(-0.05), "-0.05");
        assert_eq!(log_label(0.01), "0.01");
        let (bold, light) = log_ticks(&(0.01..20.0));
        assert_eq!(
            bold,
            vec![0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0]
        );
        assert!(light.contains(&0.03));
        let (bold, _) = log_ticks(&(1e-6..1e6));
        assert!(bold.len() <= 13 && bold.contains(&1.0));
        assert_eq!(log_ticks(&(0.0..1.0)), (vec![], vec![]));
        assert_eq!(log_range([].into_iter(), 1.0..2.0), 1.0..2.0);
        let r = log_range([5.0].into_iter(), 1.0..2.0);
        assert!(r.start < 5.0 && r.end > 5.0);
    }
}
