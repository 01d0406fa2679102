//! The linearity check: the linear model's error against the input's amplitude.

use std::path::Path;

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use sixdof::response::LinearityCheck;

use super::{
    finite_segments, font, log_label, log_range, log_ticks, render, significant, text_size,
    DrawResult, Figure, Placer, COLORS, GREY,
};

/// The colour of the departure.
const DEPARTURE: RGBColor = RGBColor(200, 0, 0);

/// The linearity check: for each watched state, the largest difference between the
/// linear and the nonlinear response as a percentage of the nonlinear peak, against
/// the input's amplitude (deg for a surface, plain for the throttle), both axes
/// logarithmic; each line named at its end. The threshold is a dashed line, the
/// departure amplitude a red vertical line with its state and error, and the control's
/// limit a grey one where it is near the amplitudes tried. Amplitude steps that a
/// simulation ended early say so under the title.
///
/// Points with a zero or non-finite error (or amplitude) are skipped and break the
/// line; an empty curve draws the axes and the threshold.
pub fn linearity(path: &Path, title: &str, check: &LinearityCheck) -> Result<()> {
    render(path, (1200, 760), &Linearity { title, check })
}

/// The figure of [`linearity`].
struct Linearity<'a> {
    title: &'a str,
    check: &'a LinearityCheck,
}

impl Linearity<'_> {
    /// Scale from the check's amplitude unit to the displayed one, and the displayed
    /// unit.
    fn unit(&self) -> (f64, &'static str) {
        if self.check.unit == "rad" {
            (1.0f64.to_degrees(), "deg")
        } else {
            (1.0, "-")
        }
    }

    /// An amplitude for display, with its unit.
    fn amplitude(&self, a: f64) -> String {
        let (scale, unit) = self.unit();
        match unit {
            "-" => significant(a * scale),
            unit => format!("{} {unit}", significant(a * scale)),
        }
    }
}

impl Figure for Linearity<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let check = self.check;
        let (scale, unit) = self.unit();
        root.fill(&WHITE)?;
        let subtitle = check.stopped.as_ref().map(|s| {
            format!(
                "the simulation at {} stopped at {} s ({}): the sweep ends there",
                self.amplitude(s.amplitude),
                significant(s.time),
                s.reason
            )
        });
        let area = super::titled(root, self.title, subtitle.as_deref())?;

        let amplitudes: Vec<f64> = check.curve.iter().map(|p| p.amplitude * scale).collect();
        let largest_swept = amplitudes
            .iter()
            .copied()
            .filter(|a| a.is_finite())
            .fold(0.0, f64::max);
        let limit = Some(check.limit * scale).filter(|l| {
            l.is_finite() && *l > 0.0 && (largest_swept == 0.0 || *l < 3.0 * largest_swept)
        });
        let departure = check.departure.as_ref();
        let x_range = log_range(
            amplitudes
                .iter()
                .copied()
                .chain(limit)
                .chain(departure.map(|d| d.amplitude * scale)),
            0.1..10.0,
        );
        let threshold = 100.0 * check.threshold;
        let errors = check
            .curve
            .iter()
            .flat_map(|p| p.errors.iter().map(|e| 100.0 * e));
        let y_range = log_range(errors.chain([threshold]), 0.1..100.0);
        let (x_bold, x_light) = log_ticks(&x_range);
        let (y_bold, y_light) = log_ticks(&y_range);
        let mut chart = ChartBuilder::on(&area)
            .margin(16)
            .margin_right(40)
            .x_label_area_size(52)
            .y_label_area_size(84)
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
        let x_desc = format!("{} amplitude ({unit})", check.control);
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc("linear - nonlinear (% of the nonlinear peak)")
            .x_label_formatter(&|x| log_label(*x))
            .y_label_formatter(&|y| log_label(*y))
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .light_line_style(RGBColor(238, 238, 238))
            .bold_line_style(RGBColor(205, 205, 205))
            .draw()?;
        let (px, py) = chart.plotting_area().get_pixel_range();
        let mut placer = Placer::new((px.start, py.start, px.end, py.end));

        // The threshold.
        if y_range.contains(&threshold) {
            chart.draw_series(DashedLineSeries::new(
                [(x_range.start, threshold), (x_range.end, threshold)],
                10,
                6,
                BLACK.stroke_width(2),
            ))?;
            let (_, y) = chart.backend_coord(&(x_range.start, threshold));
            let text = format!("threshold {} %", significant(threshold));
            let style = font(16).color(&BLACK);
            let (w, h) = text_size(root, &text, &style);
            let at = (px.start + 8, y - h - 4);
            root.draw(&Text::new(text, at, style))?;
            placer.take((at.0, at.1, at.0 + w, at.1 + h));
            placer.take((px.start, y - 2, px.end, y + 2));
        }
        // The control limit, then the departure.
        let mut vertical = |x: f64, color: RGBColor, text: String| -> DrawResult<DB> {
            if !x_range.contains(&x) {
                return Ok(());
            }
            chart.draw_series(DashedLineSeries::new(
                [(x, y_range.start), (x, y_range.end)],
                8,
                5,
                color.stroke_width(2),
            ))?;
            let (bx, _) = chart.backend_coord(&(x, y_range.end));
            let style = font(16).color(&color);
            let (w, h) = text_size(root, &text, &style);
            // Left of the line where it fits, else right of it; at the top.
            let left = if bx - w - 6 >= px.start {
                bx - w - 6
            } else {
                bx + 6
            };
            let mut top = py.start + 6;
            while placer.overlap((left, top, left + w, top + h)) > 0 && top + h < py.end {
                top += h + 2;
            }
            root.draw(&Text::new(text, (left, top), style))?;
            placer.take((left, top, left + w, top + h));
            placer.take((bx - 2, py.start, bx + 2, py.end));
            Ok(())
        };
        if let Some(l) = limit {
            vertical(
                l,
                GREY,
                format!("{} limit {}", check.control, self.amplitude(l / scale)),
            )?;
        }
        match departure {
            Some(d) => vertical(
                d.amplitude * scale,
                DEPARTURE,
                format!(
                    "departs at {} ({}, {} %)",
                    self.amplitude(d.amplitude),
                    d.state,
                    significant(100.0 * d.error)
                ),
            )?,
            None if !check.curve.is_empty() => {
                let text = format!(
                    "no departure up to {}",
                    self.amplitude(largest_swept / scale)
                );
                let style = font(16).color(&BLACK);
                let (w, h) = text_size(root, &text, &style);
                let at = (px.end - w - 8, py.start + 8);
                root.draw(&Text::new(text, at, style))?;
                placer.take((at.0, at.1, at.0 + w, at.1 + h));
            }
            None => {}
        }

        // One line per watched state, its points marked, its name at its end.
        let positive = |v: f64| v.is_finite() && v > 0.0;
        for (j, state) in check.states.iter().enumerate() {
            let color = COLORS[j % COLORS.len()];
            let points: Vec<(f64, f64)> = check
                .curve
                .iter()
                .map(|p| {
                    let (a, e) = (
                        p.amplitude * scale,
                        p.errors.get(j).map_or(f64::NAN, |e| 100.0 * e),
                    );
                    if positive(a) && positive(e) {
                        (a, e)
                    } else {
                        (f64::NAN, f64::NAN)
                    }
                })
                .collect();
            let segments = finite_segments(&points);
            for segment in &segments {
                chart.draw_series(LineSeries::new(
                    segment.iter().copied(),
                    color.stroke_width(2),
                ))?;
                chart.draw_series(segment.iter().map(|&p| Circle::new(p, 4, color.filled())))?;
                for p in segment {
                    placer.take_point(chart.backend_coord(p), 4);
                }
            }
            if let Some(last) = segments.last().and_then(|s| s.last()) {
                let at = chart.backend_coord(last);
                let style = font(17).color(&color);
                let size = text_size(root, state, &style);
                let corner = placer.place(at, size);
                root.draw(&Text::new(state.as_str(), corner, style))?;
            }
        }
        Ok(())
    }
}
