//! The complex plane of the modes ([`eigenvalues`]) and the MIL-F-8785C short-period
//! chart with every criterion's Level ([`handling`]).

use std::ops::Range;
use std::path::Path;

use anyhow::Result;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use sixdof::modes::handling::{Criterion, HandlingQualities, Level};
use sixdof::modes::Mode;

use super::{
    display_name, font, level_color, log_label, log_range, log_ticks, render, round_step,
    significant, text_size, tick_label, tick_step, DrawResult, Figure, Placer, GREY,
};

/// Marker colours, one per model (red is kept for unstable roots).
const MODEL_COLORS: [RGBColor; 5] = [
    RGBColor(0, 114, 178),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(0, 0, 0),
    RGBColor(230, 159, 0),
];

/// The colour of unstable roots.
const UNSTABLE: RGBColor = RGBColor(220, 0, 0);

/// Roots with `|lambda|` below this fraction of the largest are also drawn enlarged.
const SLOW_FRACTION: f64 = 1.0 / 6.0;

/// One root of the complex plane.
struct Root {
    re: f64,
    im: f64,
    /// The mode's display name on the root with `im >= 0`, `None` on its conjugate.
    label: Option<String>,
    /// Index of the model in the figure's list of models.
    model: usize,
}

impl Root {
    fn norm(&self) -> f64 {
        self.re.hypot(self.im)
    }
}

/// The complex plane of modes: one panel of all roots and, when some roots are much
/// slower than the fastest (|lambda| below a sixth of the largest), a second panel
/// enlarged on those, so that the phugoid and the spiral are not a dot on the origin.
///
/// Both roots of a conjugate pair are drawn, the upper one labelled with the mode's name
/// ("short period"). The grid is the s-plane's: rays of constant damping ratio (0.1 to
/// 0.9) and arcs of constant natural frequency (round values, rad/s), labelled; the
/// imaginary axis, the stability boundary, is drawn bold, and roots right of it are red.
/// Modes of several models (their `model` field) get a marker and a colour each, named
/// in a legend. The axes have equal scales, so the damping rays are at their true angle.
/// Non-finite eigenvalues are skipped; no modes draws an empty plane.
pub fn eigenvalues(path: &Path, title: &str, modes: &[Mode]) -> Result<()> {
    let (figure, size) = plane(title, modes);
    render(path, size, &figure)
}

/// [`eigenvalues`] as an SVG document in memory.
pub fn eigenvalues_svg(title: &str, modes: &[Mode]) -> Result<String> {
    let (figure, size) = plane(title, modes);
    super::render_svg(size, &figure)
}

/// The figure of [`eigenvalues`] and its size, px.
fn plane<'a>(title: &'a str, modes: &[Mode]) -> (Plane<'a>, (u32, u32)) {
    let mut models: Vec<String> = Vec::new();
    let mut roots = Vec::new();
    for mode in modes {
        let (re, im) = (mode.eigenvalue.re, mode.eigenvalue.im);
        if !(re.is_finite() && im.is_finite()) {
            continue;
        }
        let model = match models.iter().position(|m| *m == mode.model) {
            Some(i) => i,
            None => {
                models.push(mode.model.clone());
                models.len() - 1
            }
        };
        let label = Some(display_name(&mode.name));
        if im != 0.0 {
            roots.push(Root {
                re,
                im: im.abs(),
                label,
                model,
            });
            roots.push(Root {
                re,
                im: -im.abs(),
                label: None,
                model,
            });
        } else {
            roots.push(Root {
                re,
                im,
                label,
                model,
            });
        }
    }
    let largest = roots.iter().map(Root::norm).fold(0.0, f64::max);
    let slow_limit = SLOW_FRACTION * largest;
    let slow = roots.iter().filter(|r| r.norm() <= slow_limit).count();
    let zoom = slow < roots.len()
        && roots
            .iter()
            .any(|r| r.norm() <= slow_limit && r.norm() > 0.0);
    let figure = Plane {
        title,
        roots,
        models,
        slow_limit: zoom.then_some(slow_limit),
    };
    let size = if zoom { (1600, 820) } else { (1000, 860) };
    (figure, size)
}

/// The figure of [`eigenvalues`].
struct Plane<'a> {
    title: &'a str,
    roots: Vec<Root>,
    models: Vec<String>,
    /// The largest `|lambda|` of the enlarged panel, when there is one.
    slow_limit: Option<f64>,
}

/// A panel's view of the plane: its ranges and whether it is the enlarged one.
struct View {
    x: Range<f64>,
    y: Range<f64>,
}

impl View {
    /// The view that shows the points (and the origin) with equal scales on both axes
    /// in a plot of `(w, h)` px, some of the unstable side always visible.
    fn of(points: &[(f64, f64)], (w, h): (f64, f64)) -> Self {
        let (mut lo, mut hi, mut m) = (0.0f64, 0.0f64, 0.0f64);
        for &(re, im) in points {
            lo = lo.min(re);
            hi = hi.max(re);
            m = m.max(im.abs());
        }
        let mut span = (hi - lo).max(2.0 * m);
        if !(span > 0.0 && span.is_finite()) {
            span = 1.0;
        }
        let pad = 0.1 * span;
        let (mut lo, mut hi, mut half) = (lo - pad, hi + pad, m + pad);
        // Equal scales: widen the narrower direction, the x axis mostly to the left.
        let scale = ((hi - lo) / w).max(2.0 * half / h);
        let extra = scale * w - (hi - lo);
        lo -= 0.8 * extra;
        hi += 0.2 * extra;
        half = 0.5 * scale * h;
        View {
            x: lo..hi,
            y: -half..half,
        }
    }

    fn contains(&self, (x, y): (f64, f64)) -> bool {
        self.x.contains(&x) && self.y.contains(&y)
    }
}

type PlaneChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

impl Figure for Plane<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let area = super::titled(root, self.title, None)?;
        let cells: Vec<DrawingArea<DB, Shift>> = match self.slow_limit {
            Some(_) => area.split_evenly((1, 2)),
            None => vec![area.clone()],
        };
        let all: Vec<&Root> = self.roots.iter().collect();
        let full_view = View::of(&points(&all), plot_size(&cells[0]));
        let zoom = self.slow_limit.map(|limit| {
            let slow: Vec<&Root> = self.roots.iter().filter(|r| r.norm() <= limit).collect();
            let view = View::of(&points(&slow), plot_size(&cells[cells.len() - 1]));
            (limit, slow, view)
        });
        // In the overview, the slow roots are labelled in the enlarged panel only.
        let overview_labels = |r: &Root| self.slow_limit.is_none_or(|limit| r.norm() > limit);
        draw_plane(
            root,
            &cells[0],
            &PlanePanel {
                caption: if zoom.is_some() { "all roots" } else { "" },
                roots: &all,
                view: &full_view,
                labelled: &overview_labels,
                zoom: zoom.as_ref().map(|(_, _, v)| v),
                models: &self.models,
            },
        )?;
        if let Some((limit, slow, view)) = &zoom {
            let caption = format!("slow roots (|λ| < {} rad/s), enlarged", significant(*limit));
            draw_plane(
                root,
                &cells[cells.len() - 1],
                &PlanePanel {
                    caption: &caption,
                    roots: slow,
                    view,
                    labelled: &|_| true,
                    zoom: None,
                    models: &[],
                },
            )?;
        }
        Ok(())
    }
}

fn points(roots: &[&Root]) -> Vec<(f64, f64)> {
    roots.iter().map(|r| (r.re, r.im)).collect()
}

/// The plot's size in a panel, px, as [`draw_plane`] lays it out.
fn plot_size<DB: DrawingBackend>(cell: &DrawingArea<DB, Shift>) -> (f64, f64) {
    let (w, h) = cell.dim_in_pixel();
    (
        (w as f64 - 24.0 - 80.0).max(50.0),
        (h as f64 - 24.0 - 52.0 - 34.0).max(50.0),
    )
}

/// What one panel of the complex plane shows.
struct PlanePanel<'a> {
    caption: &'a str,
    roots: &'a [&'a Root],
    view: &'a View,
    /// Which roots get their name here.
    labelled: &'a dyn Fn(&Root) -> bool,
    /// The enlarged panel's view, outlined on this one.
    zoom: Option<&'a View>,
    /// The models, named with their markers in a legend (none when empty).
    models: &'a [String],
}

/// One panel of the complex plane.
fn draw_plane<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    cell: &DrawingArea<DB, Shift>,
    panel: &PlanePanel,
) -> DrawResult<DB> {
    let PlanePanel {
        caption,
        roots,
        view,
        labelled,
        zoom,
        models,
    } = *panel;
    let x_step = tick_step(&view.x);
    let y_step = tick_step(&view.y);
    let mut chart = ChartBuilder::on(cell)
        .margin(12)
        .caption(caption, ("sans-serif", 22))
        .x_label_area_size(52)
        .y_label_area_size(80)
        .build_cartesian_2d(view.x.clone(), view.y.clone())?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("real part (1/s)")
        .y_desc("imaginary part (rad/s)")
        .x_labels(7)
        .y_labels(7)
        .x_label_formatter(&|x| tick_label(*x, x_step))
        .y_label_formatter(&|y| tick_label(*y, y_step))
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .draw()?;
    let (px, py) = chart.plotting_area().get_pixel_range();
    let mut placer = Placer::new((px.start, py.start, px.end, py.end));
    draw_grid(root, &chart, view, &mut placer)?;

    // The stability boundary.
    chart.draw_series(LineSeries::new(
        [(0.0, view.y.start), (0.0, view.y.end)],
        BLACK.stroke_width(2),
    ))?;
    let (zero_x, _) = chart.backend_coord(&(0.0, 0.0));
    let style = font(15).color(&UNSTABLE);
    let (w, h) = text_size(root, "unstable →", &style);
    if px.end - zero_x > w + 8 {
        let at = (zero_x + 5, py.end - h - 6);
        root.draw(&Text::new("unstable →", at, style))?;
        placer.take((at.0, at.1, at.0 + w, at.1 + h));
    }
    let style = font(15).color(&RGBColor(60, 60, 60));
    let (w, h) = text_size(root, "← stable", &style);
    let at = (zero_x - w - 5, py.end - h - 6);
    root.draw(&Text::new("← stable", at, style))?;
    placer.take((at.0, at.1, at.0 + w, at.1 + h));

    if let Some(zoom) = zoom {
        // The enlarged region, at least a few pixels wide to be seen.
        let (a, b) = (
            chart.backend_coord(&(zoom.x.start, zoom.y.end)),
            chart.backend_coord(&(zoom.x.end, zoom.y.start)),
        );
        let (cx, cy) = ((a.0 + b.0) / 2, (a.1 + b.1) / 2);
        let (hw, hh) = (((b.0 - a.0) / 2).max(8), ((b.1 - a.1) / 2).max(8));
        let (left, top, right, bottom) = (
            (cx - hw).max(px.start),
            (cy - hh).max(py.start),
            (cx + hw).min(px.end),
            (cy + hh).min(py.end),
        );
        root.draw(&Rectangle::new(
            [(left, top), (right, bottom)],
            RGBColor(90, 90, 90).stroke_width(1),
        ))?;
        placer.take((left, top, right, bottom));
        let text = "slow roots, enlarged at right";
        let style = font(15).color(&RGBColor(60, 60, 60));
        let size = text_size(root, text, &style);
        let at = placer.place((right, top), size);
        root.draw(&Text::new(text, at, style))?;
    }

    // Roots, then their names beside them.
    let visible: Vec<&&Root> = roots
        .iter()
        .filter(|r| view.contains((r.re, r.im)))
        .collect();
    for r in &visible {
        let color = if r.re > 0.0 {
            UNSTABLE
        } else {
            MODEL_COLORS[r.model % MODEL_COLORS.len()]
        };
        let at = chart.backend_coord(&(r.re, r.im));
        draw_marker(root, r.model, at, color)?;
        placer.take_point(at, 7);
    }
    let mut placed: Vec<(String, (i32, i32))> = Vec::new();
    for r in &visible {
        let Some(label) = r.label.as_ref().filter(|_| labelled(r)) else {
            continue;
        };
        let at = chart.backend_coord(&(r.re, r.im));
        // The same mode of another model at (nearly) the same place is named once.
        let near = |p: &(i32, i32)| (p.0 - at.0).abs() < 30 && (p.1 - at.1).abs() < 30;
        if placed.iter().any(|(t, p)| t == label && near(p)) {
            continue;
        }
        let color = if r.re > 0.0 {
            UNSTABLE
        } else {
            RGBColor(30, 30, 30)
        };
        let style = font(17).color(&color);
        let size = text_size(root, label, &style);
        let corner = placer.place(at, size);
        root.draw(&Text::new(label.as_str(), corner, style))?;
        placed.push((label.clone(), at));
    }
    if roots.is_empty() {
        root.draw(&Text::new(
            "no modes to draw",
            (px.start + 20, py.start + 40),
            font(18).color(&BLACK),
        ))?;
    }
    let style = font(14).color(&RGBColor(110, 110, 110));
    let text = "rays: damping ratio ζ;  arcs: natural frequency";
    let (w, h) = text_size(root, text, &style);
    let at = (px.start + 6, py.end - h - 6);
    if placer.overlap((at.0, at.1, at.0 + w, at.1 + h)) == 0 {
        root.draw(&Text::new(text, at, style))?;
        placer.take((at.0, at.1, at.0 + w, at.1 + h));
    }
    if !models.is_empty() && !roots.is_empty() {
        draw_legend(root, models, roots.iter().any(|r| r.re > 0.0), &placer)?;
    }
    Ok(())
}

/// The s-plane grid: damping-ratio rays and natural-frequency arcs, labelled.
fn draw_grid<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &PlaneChart<DB>,
    view: &View,
    placer: &mut Placer,
) -> DrawResult<DB> {
    let (px, py) = chart.plotting_area().get_pixel_range();
    let line = RGBColor(185, 185, 185);
    let text = RGBColor(110, 110, 110);
    chart.plotting_area().draw(&PathElement::new(
        vec![(view.x.start, 0.0), (view.x.end, 0.0)],
        line.stroke_width(1),
    ))?;
    let (left, top) = (-view.x.start, view.y.end);
    for k in 1..=9 {
        let zeta = k as f64 / 10.0;
        let s = (1.0 - zeta * zeta).sqrt();
        let t = (left / zeta).min(top / s);
        for sign in [1.0, -1.0] {
            chart.plotting_area().draw(&PathElement::new(
                vec![(0.0, 0.0), (-zeta * t, sign * s * t)],
                line.stroke_width(1),
            ))?;
        }
        let label = format!("{zeta:.1}");
        let style = font(14).color(&text);
        let (w, h) = text_size(root, &label, &style);
        let (ex, ey) = chart.backend_coord(&(-zeta * t, s * t));
        let at = if top / s <= left / zeta {
            // The ray leaves through the top edge.
            (
                (ex - w / 2).clamp(px.start + 2, px.end - w - 2),
                py.start + 3,
            )
        } else {
            (
                px.start + 3,
                (ey - h / 2).clamp(py.start + 2, py.end - h - 2),
            )
        };
        if placer.overlap((at.0, at.1, at.0 + w, at.1 + h)) == 0 {
            root.draw(&Text::new(label, at, style))?;
            placer.take((at.0, at.1, at.0 + w, at.1 + h));
        }
    }
    // Arcs at round natural frequencies across the left half plane.
    let reach = left.max(top);
    let step = round_step(reach / 4.0);
    let corner = left.hypot(top);
    let mut k = 1;
    while step > 0.0 && k as f64 * step < corner && k <= 12 {
        let r = k as f64 * step;
        k += 1;
        let arc: Vec<(f64, f64)> = (0..=180)
            .map(|i| {
                let angle = std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * i as f64 / 180.0;
                (r * angle.cos(), r * angle.sin())
            })
            .collect();
        for segment in arc.split(|p| !view.contains(*p)) {
            if segment.len() > 1 {
                chart
                    .plotting_area()
                    .draw(&PathElement::new(segment.to_vec(), line.stroke_width(1)))?;
            }
        }
        if -r > view.x.start {
            let label = format!("{} rad/s", significant(r));
            let style = font(14).color(&text);
            let (w, h) = text_size(root, &label, &style);
            let (x, y) = chart.backend_coord(&(-r, 0.0));
            let at = (x + 3, y + 3);
            if placer.overlap((at.0, at.1, at.0 + w, at.1 + h)) == 0 && at.0 + w < px.end {
                root.draw(&Text::new(label, at, style))?;
                placer.take((at.0, at.1, at.0 + w, at.1 + h));
            }
        }
    }
    Ok(())
}

/// The marker of model `kind` (circle, triangle, square, diamond, cross) at a pixel.
fn draw_marker<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    kind: usize,
    at: (i32, i32),
    color: RGBColor,
) -> DrawResult<DB> {
    let style = color.filled();
    let edge = WHITE.stroke_width(1);
    match kind % 5 {
        0 => {
            root.draw(&Circle::new(at, 6, style))?;
            root.draw(&Circle::new(at, 6, edge))
        }
        1 => root.draw(&Polygon::new(
            vec![(at.0, at.1 - 8), (at.0 + 7, at.1 + 5), (at.0 - 7, at.1 + 5)],
            style,
        )),
        2 => root.draw(&Rectangle::new(
            [(at.0 - 6, at.1 - 6), (at.0 + 6, at.1 + 6)],
            style,
        )),
        3 => root.draw(&Polygon::new(
            vec![
                (at.0, at.1 - 8),
                (at.0 + 7, at.1),
                (at.0, at.1 + 8),
                (at.0 - 7, at.1),
            ],
            style,
        )),
        _ => root.draw(&Cross::new(at, 6, color.stroke_width(3))),
    }
}

/// The legend of the models' markers (and of red for unstable roots), in the corner
/// of the plot where it hides the least.
fn draw_legend<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    models: &[String],
    unstable: bool,
    placer: &Placer,
) -> DrawResult<DB> {
    let style = font(16).color(&BLACK);
    let mut entries: Vec<(String, usize, RGBColor)> = models
        .iter()
        .enumerate()
        .map(|(i, m)| (m.clone(), i, MODEL_COLORS[i % MODEL_COLORS.len()]))
        .collect();
    if unstable {
        entries.push(("unstable root".to_string(), 0, UNSTABLE));
    }
    let row = 24;
    let text_w = entries
        .iter()
        .map(|(t, _, _)| text_size(root, t, &style).0)
        .max()
        .unwrap_or(0);
    let (w, h) = (text_w + 44, row * entries.len() as i32 + 10);
    let (left, top, right, bottom) = placer.bounds;
    let candidates = [
        (right - w - 8, top + 30),
        (left + 8, top + 30),
        (right - w - 8, bottom - h - 30),
        (left + 8, bottom - h - 30),
    ];
    let (x, y) = candidates
        .into_iter()
        .min_by_key(|&(x, y)| placer.overlap((x, y, x + w, y + h)))
        .unwrap_or(candidates[0]);
    root.draw(&Rectangle::new(
        [(x, y), (x + w, y + h)],
        WHITE.mix(0.9).filled(),
    ))?;
    root.draw(&Rectangle::new(
        [(x, y), (x + w, y + h)],
        RGBColor(160, 160, 160).stroke_width(1),
    ))?;
    for (i, (text, kind, color)) in entries.iter().enumerate() {
        let cy = y + 5 + row * i as i32 + row / 2;
        draw_marker(root, *kind, (x + 18, cy), *color)?;
        let (_, th) = text_size(root, text, &style);
        root.draw(&Text::new(
            text.as_str(),
            (x + 34, cy - th / 2),
            style.clone(),
        ))?;
    }
    Ok(())
}

use sixdof::modes::handling::short_period_bands;

/// The handling-qualities chart: on the left MIL-F-8785C's short-period regions for
/// the category, CAP (1/(g s^2)) against the short-period damping ratio on log axes,
/// the Level 1, 2 and 3 regions shaded and named and the aircraft's point marked; on
/// the right a table of every criterion rated: its value, its Level in the Level's
/// colour, and the margin to the boundary, with the notes on what was not rated.
///
/// The point needs `hq.cap` and a `short_period_damping` value; without them (no
/// short period, n/alpha not positive, a divergent short period) the chart says why.
pub fn handling(path: &Path, title: &str, hq: &HandlingQualities) -> Result<()> {
    render(path, HANDLING_SIZE, &Handling { title, hq })
}

/// [`handling`] as an SVG document in memory.
pub fn handling_svg(title: &str, hq: &HandlingQualities) -> Result<String> {
    super::render_svg(HANDLING_SIZE, &Handling { title, hq })
}

/// Size of the [`handling`] chart, px.
const HANDLING_SIZE: (u32, u32) = (1700, 820);

/// The figure of [`handling`].
struct Handling<'a> {
    title: &'a str,
    hq: &'a HandlingQualities,
}

impl Figure for Handling<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let area = super::titled(root, self.title, None)?;
        let (w, _) = area.dim_in_pixel();
        let (left, right) = area.split_horizontally(w * 46 / 100);
        draw_short_period(root, &left, self.hq)?;
        draw_criteria(&right, self.hq)
    }
}

/// The short-period chart.
fn draw_short_period<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    cell: &DrawingArea<DB, Shift>,
    hq: &HandlingQualities,
) -> DrawResult<DB> {
    let damping = criterion(hq, "short_period_damping");
    let zeta = damping.and_then(|c| c.value);
    let point = match (zeta, hq.cap) {
        (Some(z), Some(c)) if z > 0.0 && c > 0.0 && z.is_finite() && c.is_finite() => Some((z, c)),
        _ => None,
    };
    let x_range = log_range([0.1, 3.0].into_iter().chain(point.map(|p| p.0)), 0.1..3.0);
    let y_range = log_range(
        [0.01, 20.0].into_iter().chain(point.map(|p| p.1)),
        0.01..20.0,
    );
    let (x_bold, x_light) = log_ticks(&x_range);
    let (y_bold, y_light) = log_ticks(&y_range);
    let caption = format!(
        "short period, Category {} (MIL-F-8785C 3.2.2.1)",
        hq.category.name()
    );
    let mut chart = ChartBuilder::on(cell)
        .margin(14)
        .caption(caption, ("sans-serif", 22))
        .x_label_area_size(52)
        .y_label_area_size(80)
        .build_cartesian_2d(
            x_range
                .clone()
                .log_scale()
                .with_key_points(x_bold)
                .with_light_points(x_light),
            y_range
                .clone()
                .log_scale()
                .with_key_points(y_bold)
                .with_light_points(y_light),
        )?;
    let (zeta_bands, cap_bands) = short_period_bands(hq.category);
    // The regions, Level 3 first so that the better ones are drawn over it.
    for (i, level) in [Level::Three, Level::Two, Level::One]
        .into_iter()
        .enumerate()
    {
        let k = 2 - i;
        let (z0, z1) = zeta_bands[k];
        let (c0, c1) = cap_bands[k];
        let corners = [
            (z0, c1.unwrap_or(y_range.end)),
            (z1.unwrap_or(x_range.end), c0),
        ];
        let color = level_color(level);
        chart
            .plotting_area()
            .draw(&Rectangle::new(corners, color.mix(0.22).filled()))?;
        chart
            .plotting_area()
            .draw(&Rectangle::new(corners, color.stroke_width(2)))?;
        let (x, y) = chart.backend_coord(&corners[0]);
        let text = format!("Level {}", level.name());
        root.draw(&Text::new(
            text,
            (x + 6, y + 5),
            font(17).color(&darker(color)),
        ))?;
    }
    chart
        .configure_mesh()
        .x_desc("short-period damping ratio ζ_sp (-)")
        .y_desc("CAP = ω_sp² / (n/α)  (1/(g s²))")
        .x_label_formatter(&|x| log_label(*x))
        .y_label_formatter(&|y| log_label(*y))
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .light_line_style(RGBColor(238, 238, 238).mix(0.6))
        .bold_line_style(RGBColor(200, 200, 200).mix(0.6))
        .draw()?;
    let (px, py) = chart.plotting_area().get_pixel_range();
    let style = font(15).color(&RGBColor(90, 90, 90));
    let text = "worse than Level 3";
    let (_, h) = text_size(root, text, &style);
    root.draw(&Text::new(text, (px.start + 6, py.end - h - 6), style))?;
    match point {
        Some((z, c)) => {
            let at = chart.backend_coord(&(z, c));
            root.draw(&Circle::new(at, 7, BLACK.filled()))?;
            root.draw(&Circle::new(at, 7, WHITE.stroke_width(2)))?;
            let mut placer = Placer::new((px.start, py.start, px.end, py.end));
            placer.take_point(at, 8);
            let levels = [("CAP", criterion(hq, "short_period_cap")), ("ζ", damping)]
                .into_iter()
                .filter_map(|(name, c)| c.map(|c| format!("{name} Level {}", c.level.name())))
                .collect::<Vec<_>>()
                .join(", ");
            let lines = [
                format!("CAP {}, ζ {}", significant(c), significant(z)),
                levels,
            ];
            let style = font(17).color(&BLACK);
            let sizes: Vec<(i32, i32)> = lines.iter().map(|l| text_size(root, l, &style)).collect();
            let w = sizes.iter().map(|s| s.0).max().unwrap_or(0);
            let h: i32 = sizes.iter().map(|s| s.1 + 3).sum();
            let (x, y) = placer.place(at, (w + 8, h + 6));
            root.draw(&Rectangle::new(
                [(x, y), (x + w + 8, y + h + 6)],
                WHITE.mix(0.85).filled(),
            ))?;
            let mut ty = y + 3;
            for (line, size) in lines.iter().zip(&sizes) {
                root.draw(&Text::new(line.as_str(), (x + 4, ty), style.clone()))?;
                ty += size.1 + 3;
            }
        }
        None => {
            let why = if hq.cap.is_none() {
                hq.notes
                    .iter()
                    .find(|n| n.contains("short") || n.contains("CAP"))
                    .cloned()
                    .unwrap_or_else(|| "no CAP".to_string())
            } else {
                damping
                    .and_then(|c| c.note.clone())
                    .unwrap_or_else(|| "no positive short-period damping ratio".to_string())
            };
            let style = font(17).color(&UNSTABLE);
            let mut y = (py.start + py.end) / 2;
            for line in wrap(&format!("no point: {why}"), 50) {
                root.draw(&Text::new(line, (px.start + 20, y), style.clone()))?;
                y += 22;
            }
        }
    }
    Ok(())
}

/// A colour darkened for text on its own tint.
fn darker(c: RGBColor) -> RGBColor {
    RGBColor(
        (c.0 as f64 * 0.7) as u8,
        (c.1 as f64 * 0.7) as u8,
        (c.2 as f64 * 0.7) as u8,
    )
}

/// The criterion of a name.
fn criterion<'a>(hq: &'a HandlingQualities, name: &str) -> Option<&'a Criterion> {
    hq.criteria.iter().find(|c| c.name == name)
}

/// Words of `text` in lines of at most about `width` characters.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// A value with its unit (none for a ratio).
fn with_unit(value: f64, unit: &str) -> String {
    match unit {
        "1" | "" => significant(value),
        unit => format!("{} {unit}", significant(value)),
    }
}

/// The table of criteria.
fn draw_criteria<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    hq: &HandlingQualities,
) -> DrawResult<DB> {
    let (width, height) = cell.dim_in_pixel();
    let (width, height) = (width as i32, height as i32);
    let (x0, mut y) = (16, 14);
    let n_alpha = if hq.n_alpha.is_finite() {
        format!("n/α = {} g/rad", significant(hq.n_alpha))
    } else {
        "no n/α".to_string()
    };
    let header = format!(
        "Class {}, Category {}: Level {} overall;  {n_alpha}",
        hq.class.name(),
        hq.category.name(),
        hq.level().name(),
    );
    cell.draw(&Text::new(header, (x0, y), font(20).color(&BLACK)))?;
    y += 36;
    if hq.criteria.is_empty() {
        cell.draw(&Text::new(
            "no criterion could be rated",
            (x0, y),
            font(17).color(&UNSTABLE),
        ))?;
        y += 30;
    } else {
        let heads = ["criterion", "value", "Level", "margin to the boundary"];
        let rows: Vec<[String; 4]> = hq
            .criteria
            .iter()
            .map(|c| {
                let value = c.value.map_or("-".to_string(), |v| with_unit(v, c.unit));
                let margin = match (c.margin, c.boundary, c.boundary_level) {
                    (Some(m), Some(b), Some(l)) => format!(
                        "{}{} (Level {} edge {})",
                        if m >= 0.0 { "+" } else { "" },
                        significant(m),
                        l.name(),
                        significant(b),
                    ),
                    _ => c.note.clone().unwrap_or_else(|| "-".to_string()),
                };
                [
                    display_name(c.name),
                    value,
                    c.level.name().to_string(),
                    margin,
                ]
            })
            .collect();
        let notes_room = 30 + 20 * hq.notes.len().min(6) as i32;
        let row_h = ((height - y - notes_room - 40) / (rows.len() as i32 + 1)).clamp(18, 34);
        let size = if row_h >= 28 { 17 } else { 14 };
        let line_h = size + 5;
        let style = font(size as u32).color(&BLACK);
        let bold = font(size as u32).color(&RGBColor(80, 80, 80));
        // Column widths from the widest entry; the last column wraps in what is left.
        let mut widths = [0i32; 3];
        for (i, head) in heads.iter().take(3).enumerate() {
            widths[i] = text_size(cell, head, &bold).0;
        }
        for row in &rows {
            for (i, text) in row.iter().take(3).enumerate() {
                widths[i] = widths[i].max(text_size(cell, text, &style).0);
            }
        }
        widths[2] = widths[2].max(90);
        let mut columns = [x0; 4];
        for i in 1..4 {
            columns[i] = columns[i - 1] + widths[i - 1] + 18;
        }
        let last_chars = ((width - columns[3] - 12) as f64 / (0.56 * size as f64)).max(12.0);
        for (i, head) in heads.iter().enumerate() {
            cell.draw(&Text::new(*head, (columns[i], y), bold.clone()))?;
        }
        y += row_h;
        cell.draw(&PathElement::new(
            vec![(x0, y - 6), (width - 16, y - 6)],
            GREY.stroke_width(1),
        ))?;
        for (row, c) in rows.iter().zip(&hq.criteria) {
            let margin = wrap(&row[3], last_chars as usize);
            let h = row_h + line_h * (margin.len() as i32 - 1).max(0);
            let color = level_color(c.level);
            let (left, right) = (columns[2] - 6, columns[2] + widths[2] + 6);
            cell.draw(&Rectangle::new(
                [(left, y - 4), (right, y + h - 8)],
                color.mix(0.85).filled(),
            ))?;
            let on_level = if c.level == Level::Two { BLACK } else { WHITE };
            cell.draw(&Text::new(
                row[2].as_str(),
                ((left + right) / 2, y + (h - 12) / 2),
                font(size as u32)
                    .color(&on_level)
                    .pos(Pos::new(HPos::Center, VPos::Center)),
            ))?;
            for (i, text) in row.iter().take(2).enumerate() {
                cell.draw(&Text::new(text.as_str(), (columns[i], y), style.clone()))?;
            }
            for (k, line) in margin.iter().enumerate() {
                cell.draw(&Text::new(
                    line.as_str(),
                    (columns[3], y + line_h * k as i32),
                    style.clone(),
                ))?;
            }
            y += h;
        }
    }
    if !hq.notes.is_empty() {
        y += 10;
        let style = font(15).color(&RGBColor(70, 70, 70));
        let chars = ((width - 2 * x0) / 8).max(20) as usize;
        for note in &hq.notes {
            for line in wrap(&format!("• {note}"), chars) {
                if y > height - 20 {
                    return Ok(());
                }
                cell.draw(&Text::new(line, (x0, y), style.clone()))?;
                y += 20;
            }
        }
    }
    Ok(())
}
