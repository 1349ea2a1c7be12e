//! Line plots for the CLI (simulate, sweep, showcase, campbell), PNG or SVG by the file's
//! extension: stacked panels sharing an x axis, legends beside the panels (never over a
//! curve).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use std::path::Path;
use std::sync::Once;

/// One curve: legend ("" for none), x values, y values.
pub struct Curve<'a> {
    /// Legend.
    pub legend: &'a str,
    /// X values.
    pub x: &'a [f64],
    /// Y values.
    pub y: &'a [f64],
}

/// One panel: a y label and its curves.
pub struct Panel<'a> {
    /// Y-axis label with unit.
    pub ylabel: &'a str,
    /// Curves.
    pub curves: Vec<Curve<'a>>,
    /// Also mark every point (for few points, e.g. a sweep).
    pub markers: bool,
    /// A fixed y range (lo, hi), the curves cut at its edges; `None`: the range of the values.
    pub y_range: Option<(f64, f64)>,
}

impl<'a> Panel<'a> {
    /// A panel of lines.
    pub fn lines(ylabel: &'a str, curves: Vec<Curve<'a>>) -> Self {
        Self {
            ylabel,
            curves,
            markers: false,
            y_range: None,
        }
    }
}

/// The image formats, by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Png,
    Svg,
}

fn format_of(path: &Path) -> Result<Format, String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("png") => Ok(Format::Png),
        Some("svg") => Ok(Format::Svg),
        _ => Err(format!(
            "--plot {}: unsupported image format (use a .png or .svg file name)",
            path.display()
        )),
    }
}

/// Checks, before a run, that a plot can be written to `path`: a .png or .svg name in an
/// existing folder, and the font for the labels.
pub fn check_path(path: &Path) -> Result<(), String> {
    format_of(path)?;
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
    if let Some(dir) = dir.filter(|d| !d.is_dir()) {
        return Err(format!(
            "--plot {}: the folder {} does not exist",
            path.display(),
            dir.display()
        ));
    }
    if path.is_dir() {
        return Err(format!("--plot {}: is a folder", path.display()));
    }
    ensure_font()
}

const FONT_PATHS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

/// Registers a TrueType font for plotters once per process (plotters keeps a process-wide
/// font registry; the font is read-only data).
fn ensure_font() -> Result<(), String> {
    static ONCE: Once = Once::new();
    let mut result = Ok(());
    ONCE.call_once(|| {
        let found = FONT_PATHS.iter().find_map(|p| std::fs::read(p).ok());
        result = match found {
            Some(bytes) => {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                register_font("sans-serif", FontStyle::Normal, bytes)
                    .map_err(|_| "could not load the DejaVu Sans font".to_string())
            }
            None => Err(format!(
                "no font for plot labels: install fonts-dejavu-core (looked in {FONT_PATHS:?})"
            )),
        };
    });
    result
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// The axis range of `vals`, padded by 5 %. A span below 1e-3 of the values' magnitude is
/// widened to that around its centre, so that round-off never looks like a trend and a single
/// value sits in the middle of a readable axis.
fn range(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let min_span = 1e-3 * lo.abs().max(hi.abs());
    if hi - lo < min_span {
        let c = 0.5 * (lo + hi);
        (lo, hi) = (c - 0.5 * min_span, c + 0.5 * min_span);
    }
    if hi == lo {
        // all zero
        return (-1.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-12 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// A tick label: plain decimals with a resolution that suits the axis range, exponent form
/// for very large or small magnitudes.
fn tick_label(v: f64, (lo, hi): (f64, f64)) -> String {
    let mag = lo.abs().max(hi.abs());
    if (1e-2..1e5).contains(&mag) {
        let span = (hi - lo).abs().max(1e-300);
        let decimals = (2.0 - span.log10().floor()).clamp(0.0, 6.0) as usize;
        format!("{v:.decimals$}")
    } else {
        // enough significant digits that neighbouring ticks differ
        let span = (hi - lo).abs().max(mag * 1e-15).max(1e-300);
        let digits = ((mag / span).log10().ceil() as usize + 1).clamp(2, 12);
        format!("{v:.digits$e}")
    }
}

/// The parts of the polyline `points` with lo <= y <= hi, cut where it crosses lo or hi (a
/// point with a NaN y is outside).
fn clip(points: &[(f64, f64)], (lo, hi): (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: &(f64, f64)| p.1 >= lo && p.1 <= hi;
    let cross =
        |a: (f64, f64), b: (f64, f64), y: f64| (a.0 + (b.0 - a.0) * (y - a.1) / (b.1 - a.1), y);
    let mut parts: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut part: Vec<(f64, f64)> = Vec::new();
    for (i, &p) in points.iter().enumerate() {
        let prev = i.checked_sub(1).map(|j| points[j]);
        match (prev, inside(&p)) {
            (Some(q), true) if !inside(&q) => part.push(cross(q, p, q.1.clamp(lo, hi))),
            (Some(q), false) if inside(&q) => {
                part.push(cross(q, p, p.1.clamp(lo, hi)));
                parts.push(std::mem::take(&mut part));
            }
            // from below lo to above hi, or back, within one segment
            (Some(q), false) if (q.1 < lo && p.1 > hi) || (q.1 > hi && p.1 < lo) => {
                parts.push(vec![
                    cross(q, p, q.1.clamp(lo, hi)),
                    cross(q, p, p.1.clamp(lo, hi)),
                ]);
            }
            _ => {}
        }
        if inside(&p) {
            part.push(p);
        }
    }
    if !part.is_empty() {
        parts.push(part);
    }
    parts
}

/// Writes `panels` stacked vertically to `path` (PNG or SVG by its extension), x axis labelled
/// `xlabel`, the x intervals in `shade` (e.g. the hub stuck) shaded grey in every panel.
pub fn stacked(
    path: &Path,
    title: &str,
    xlabel: &str,
    panels: &[Panel],
    shade: &[(f64, f64)],
) -> Result<(), String> {
    stacked_over(path, title, xlabel, &[], panels, shade)
}

/// [`stacked`], with an x axis that spans `x_extent` as well as the curves (e.g. every
/// velocity of a sweep, those whose runs failed too).
pub fn stacked_over(
    path: &Path,
    title: &str,
    xlabel: &str,
    x_extent: &[f64],
    panels: &[Panel],
    shade: &[(f64, f64)],
) -> Result<(), String> {
    let format = format_of(path)?;
    ensure_font()?;
    let size = (1000, 300 * panels.len() as u32 + 60);
    let err = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    let xr = range(
        panels
            .iter()
            .flat_map(|p| p.curves.iter().flat_map(|c| c.x.iter().copied()))
            .chain(x_extent.iter().copied()),
    );
    let figure = Figure {
        title,
        xlabel,
        xr,
        panels,
        shade,
    };
    match format {
        Format::Png => figure
            .draw(BitMapBackend::new(path, size).into_drawing_area())
            .map_err(|e| err(&e)),
        Format::Svg => figure
            .draw(SVGBackend::new(path, size).into_drawing_area())
            .map_err(|e| err(&e)),
    }
}

/// What [`stacked_over`] draws: the panels over the shared x range `xr`.
struct Figure<'a> {
    title: &'a str,
    xlabel: &'a str,
    xr: (f64, f64),
    panels: &'a [Panel<'a>],
    shade: &'a [(f64, f64)],
}

/// The label that stands for the shading in a legend.
const SHADE_LABEL: &str = "hub stuck";

impl Figure<'_> {
    /// The width (px) of the legend column right of the panels: room for the longest legend,
    /// 0 without legends. The same for every panel, so that their x axes line up.
    fn legend_width(&self) -> u32 {
        let labels = self
            .panels
            .iter()
            .flat_map(|p| p.curves.iter().map(|c| c.legend));
        let shade = (!self.shade.is_empty()).then_some(SHADE_LABEL);
        let longest = labels.chain(shade).map(|l| l.chars().count()).max();
        match longest {
            Some(n) if n > 0 => 48 + 8 * n as u32,
            _ => 0,
        }
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        root.fill(&WHITE)?;
        let root = root.titled(self.title, ("sans-serif", 24))?;
        let areas = root.split_evenly((self.panels.len(), 1));
        for (area, panel) in areas.iter().zip(self.panels) {
            self.draw_panel(area, panel)?;
        }
        root.present()
    }

    fn draw_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        panel: &Panel,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let (xr, shade) = (self.xr, self.shade);
        let grey = RGBColor(0, 0, 0).mix(0.08);
        let legend_width = self.legend_width();
        let yr = panel
            .y_range
            .unwrap_or_else(|| range(panel.curves.iter().flat_map(|c| c.y.iter().copied())));
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .margin_right(12 + legend_width)
            .x_label_area_size(40)
            .y_label_area_size(90)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)?;
        let x_ticks = |v: &f64| tick_label(*v, xr);
        let y_ticks = |v: &f64| tick_label(*v, yr);
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(self.xlabel)
            .y_desc(panel.ylabel)
            .label_style(("sans-serif", 15))
            .y_label_formatter(&y_ticks);
        if panel.markers {
            // few points over a possibly narrow span: decimals that suit it
            mesh.x_label_formatter(&x_ticks);
        }
        mesh.draw()?;
        // (label, colour, a line or a filled box) of what the panel shows
        let mut legend: Vec<(&str, RGBAColor, bool)> = Vec::new();
        if !shade.is_empty() {
            chart.draw_series(shade.iter().map(|&(a, b)| {
                Rectangle::new([(a.max(xr.0), yr.0), (b.min(xr.1), yr.1)], grey.filled())
            }))?;
            legend.push((SHADE_LABEL, grey, false));
        }
        for (k, c) in panel.curves.iter().enumerate() {
            let color = COLORS[k % COLORS.len()];
            let points: Vec<(f64, f64)> = c.x.iter().copied().zip(c.y.iter().copied()).collect();
            let parts = match panel.y_range {
                Some(r) => clip(&points, r),
                None => vec![points],
            };
            for part in &parts {
                chart.draw_series(LineSeries::new(part.iter().copied(), color.stroke_width(2)))?;
                if panel.markers {
                    chart.draw_series(part.iter().map(|&p| Circle::new(p, 4, color.filled())))?;
                }
            }
            if !c.legend.is_empty() && parts.iter().any(|p| !p.is_empty()) {
                legend.push((c.legend, color.to_rgba(), true));
            }
        }
        // the legend column, right of the plot, one entry per line
        let x0 = area.dim_in_pixel().0 as i32 - legend_width as i32;
        for (i, (label, color, line)) in legend.into_iter().enumerate() {
            let y = 24 + 22 * i as i32;
            if line {
                area.draw(&PathElement::new(
                    vec![(x0, y), (x0 + 24, y)],
                    color.stroke_width(2),
                ))?;
            } else {
                area.draw(&Rectangle::new(
                    [(x0, y - 7), (x0 + 24, y + 7)],
                    color.filled(),
                ))?;
            }
            area.draw(&Text::new(label, (x0 + 32, y - 8), ("sans-serif", 15)))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A polyline is cut where it leaves and enters the band, also within one segment that
    /// crosses the whole band.
    #[test]
    fn clip_cuts_at_the_edges() {
        let p = [(0.0, 0.0), (1.0, 2.0), (2.0, 0.0), (3.0, -2.0), (4.0, 2.0)];
        assert_eq!(
            clip(&p, (-1.0, 1.0)),
            [
                vec![(0.0, 0.0), (0.5, 1.0)],
                vec![(1.5, 1.0), (2.0, 0.0), (2.5, -1.0)],
                vec![(3.25, -1.0), (3.75, 1.0)],
            ]
        );
        assert!(clip(&[(0.0, 5.0), (1.0, f64::NAN)], (-1.0, 1.0)).is_empty());
    }
}
