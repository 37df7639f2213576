//! SVG line plots for `gallop analyse` (plotters, with the bundled DejaVu Sans font so plots
//! render the same on any machine).

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

fn register() {
    REGISTER.call_once(|| {
        // The font is bundled and known to parse; a failure would only lose text, not data.
        let _ = register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// A solid line.
    Solid,
    /// A dashed line.
    Dashed,
    /// A filled circle at each point, no line (the complete model in the paper's Figs. 3–5).
    Dots,
}

/// One labelled series of `(x, y)` points.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// The points, in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Line style.
    pub stroke: Stroke,
}

impl Series {
    /// A series from a label, points and a stroke.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>, stroke: Stroke) -> Self {
        Self {
            label: label.into(),
            points,
            stroke,
        }
    }
}

/// A plot: title, axis labels and series; `zero_line` draws `y = 0`.
#[derive(Debug, Clone)]
pub struct Plot {
    /// Title above the plot.
    pub title: String,
    /// x-axis label with units.
    pub x_label: String,
    /// y-axis label with units.
    pub y_label: String,
    /// The series.
    pub series: Vec<Series>,
    /// Draw the line `y = 0`.
    pub zero_line: bool,
}

/// The frame of a plot: caption, axes with their labels and the mesh, in the style every
/// picture of gallop shares.
struct Axes<'a> {
    title: &'a str,
    /// Size of the title (pixels).
    title_size: u32,
    x_label: &'a str,
    y_label: &'a str,
    x: (f64, f64),
    y: (f64, f64),
    /// Width of the y-axis label area (pixels).
    y_label_area: u32,
}

impl Axes<'_> {
    /// The chart on `root`, its mesh drawn.
    fn draw_on<'a, 'b>(
        &self,
        root: &'a DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
    ) -> Result<Chart<'a, 'b>> {
        let fail = |e: &dyn std::fmt::Display| anyhow!("plot {}: {e}", self.title);
        let mut chart = ChartBuilder::on(root)
            .caption(self.title, ("sans-serif", self.title_size))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(self.y_label_area)
            .build_cartesian_2d(self.x.0..self.x.1, self.y.0..self.y.1)
            .map_err(|e| fail(&e))?;
        chart
            .configure_mesh()
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(|e| fail(&e))?;
        Ok(chart)
    }
}

/// A chart of gallop's pictures: `f64` on both axes, drawn as SVG.
type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// The legend box every picture shares, drawn on `chart` of the picture titled `title`.
fn draw_legend<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>, title: &str) -> Result<()> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(|e| anyhow!("plot {title}: {e}"))
}

/// Radius of the circles of [`Stroke::Dots`] (pixels).
const DOT_RADIUS: u32 = 3;

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

fn bounds(series: &[Series], zero: bool) -> ((f64, f64), (f64, f64)) {
    let pts = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|(x, y)| x.is_finite() && y.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if zero {
        y0 = y0.min(0.0);
        y1 = y1.max(0.0);
    }
    if !x0.is_finite() {
        return ((0.0, 1.0), (0.0, 1.0));
    }
    let pad = |a: f64, b: f64| {
        let w = if b > a { b - a } else { a.abs().max(1.0) };
        (a - 0.05 * w, b + 0.05 * w)
    };
    let (x0, x1) = if x1 > x0 { (x0, x1) } else { pad(x0, x1) };
    ((x0, x1), pad(y0, y1))
}

impl Plot {
    /// Renders the plot as an SVG document.
    pub fn to_svg(&self) -> Result<String> {
        register();
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (800, 500)).into_drawing_area();
            root.fill(&WHITE)
                .map_err(|e| anyhow!("plot {}: {e}", self.title))?;
            self.draw_on(&root, 20)?;
            root.present()
                .map_err(|e| anyhow!("plot {}: {e}", self.title))?;
        }
        Ok(svg)
    }

    /// Draws the plot on `area`, its title in `title_size` pixels.
    fn draw_on(
        &self,
        area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
        title_size: u32,
    ) -> Result<()> {
        let fail = |e: &dyn std::fmt::Display| anyhow!("plot {}: {e}", self.title);
        let ((x0, x1), (y0, y1)) = bounds(&self.series, self.zero_line);
        let axes = Axes {
            title: &self.title,
            title_size,
            x_label: &self.x_label,
            y_label: &self.y_label,
            x: (x0, x1),
            y: (y0, y1),
            y_label_area: 70,
        };
        let mut chart = axes.draw_on(area)?;
        if self.zero_line {
            chart
                .draw_series(LineSeries::new([(x0, 0.0), (x1, 0.0)], BLACK.mix(0.4)))
                .map_err(|e| fail(&e))?;
        }
        for (i, s) in self.series.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect();
            let anno = match s.stroke {
                Stroke::Solid => chart.draw_series(LineSeries::new(pts, color.stroke_width(2))),
                Stroke::Dashed => {
                    chart.draw_series(DashedLineSeries::new(pts, 8, 5, color.stroke_width(2)))
                }
                Stroke::Dots => chart.draw_series(
                    pts.into_iter()
                        .map(|p| Circle::new(p, DOT_RADIUS, color.filled())),
                ),
            }
            .map_err(|e| fail(&e))?;
            let label = anno.label(s.label.as_str());
            if s.stroke == Stroke::Dots {
                label.legend(move |(x, y)| Circle::new((x + 10, y), DOT_RADIUS, color.filled()));
            } else {
                label.legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], color.stroke_width(2))
                });
            }
        }
        if self.series.len() > 1 {
            draw_legend(&mut chart, &self.title)?;
        }
        Ok(())
    }
}

/// Plots stacked one above the other under one title, each with its own y axis (quantities
/// of different size and unit against the same x, such as the components of a mode).
#[derive(Debug, Clone)]
pub struct Panels {
    /// Title above the panels.
    pub title: String,
    /// The panels, top to bottom; each panel's own title names what it shows.
    pub panels: Vec<Plot>,
}

/// Height of one panel of [`Panels`] (pixels).
const PANEL_HEIGHT: u32 = 300;

/// Height of the title band of [`Panels`] (pixels).
const PANELS_TITLE_HEIGHT: u32 = 40;

impl Panels {
    /// Renders the panels as one SVG document.
    pub fn to_svg(&self) -> Result<String> {
        register();
        let fail = |e: &dyn std::fmt::Display| anyhow!("plot {}: {e}", self.title);
        let height = PANELS_TITLE_HEIGHT + PANEL_HEIGHT * self.panels.len().max(1) as u32;
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (800, height)).into_drawing_area();
            root.fill(&WHITE).map_err(|e| fail(&e))?;
            let root = root
                .titled(&self.title, ("sans-serif", 20))
                .map_err(|e| fail(&e))?;
            let areas = root.split_evenly((self.panels.len().max(1), 1));
            for (panel, area) in self.panels.iter().zip(&areas) {
                panel.draw_on(area, 16)?;
            }
            root.present().map_err(|e| fail(&e))?;
        }
        Ok(svg)
    }
}

/// One curve of a map picture.
#[derive(Debug, Clone)]
pub struct MapCurve {
    /// `(value, wind)` points in continuation order.
    pub points: Vec<(f64, f64)>,
    /// Drawn back to its first point.
    pub closed: bool,
    /// With `H` (blue) or with `H` neglected (red).
    pub with_circulatory: bool,
    /// A fold curve (dotted) rather than a Hopf curve (solid with `H`, dashed without).
    pub fold: bool,
}

/// The unstable wind intervals of one setting of `H` at columns across the map.
#[derive(Debug, Clone)]
pub struct Shade {
    /// With `H` (blue) or with `H` neglected (red).
    pub with_circulatory: bool,
    /// `(value, [(wind from, wind to)])` per column, columns evenly spaced.
    pub columns: Vec<(f64, Vec<(f64, f64)>)>,
}

/// A map picture (docs/cli.md `map`): the `(value, wind)` plane, the region where the cable
/// gallops shaded per setting of `H`, its boundary curves drawn over it.
#[derive(Debug, Clone)]
pub struct MapPlot {
    /// Title.
    pub title: String,
    /// x-axis label with units.
    pub x_label: String,
    /// y-axis label with units.
    pub y_label: String,
    /// The parameter's range.
    pub x_range: (f64, f64),
    /// The wind grid.
    pub y_range: (f64, f64),
    /// The boundary curves.
    pub curves: Vec<MapCurve>,
    /// The shaded regions.
    pub shades: Vec<Shade>,
}

/// The colour of a setting of `H` in map pictures.
fn map_color(with_circulatory: bool) -> RGBColor {
    if with_circulatory {
        PALETTE[0]
    } else {
        PALETTE[1]
    }
}

impl MapPlot {
    /// Renders the picture as an SVG document.
    pub fn to_svg(&self) -> Result<String> {
        register();
        let fail = |e: &dyn std::fmt::Display| anyhow!("plot {}: {e}", self.title);
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (800, 560)).into_drawing_area();
            root.fill(&WHITE).map_err(|e| fail(&e))?;
            let (x0, x1) = self.x_range;
            let axes = Axes {
                title: &self.title,
                title_size: 20,
                x_label: &self.x_label,
                y_label: &self.y_label,
                x: self.x_range,
                y: self.y_range,
                y_label_area: 60,
            };
            let mut chart = axes.draw_on(&root)?;
            for shade in &self.shades {
                let color = map_color(shade.with_circulatory).mix(0.18);
                let width = if shade.columns.len() > 1 {
                    (x1 - x0) / shade.columns.len() as f64
                } else {
                    x1 - x0
                };
                let rects = shade.columns.iter().flat_map(|(x, intervals)| {
                    intervals.iter().map(move |&(a, b)| {
                        Rectangle::new([(x - 0.5 * width, a), (x + 0.5 * width, b)], color.filled())
                    })
                });
                let label = if shade.with_circulatory {
                    "gallops, with H"
                } else {
                    "gallops, H neglected"
                };
                let legend = map_color(shade.with_circulatory).mix(0.18);
                chart
                    .draw_series(rects)
                    .map_err(|e| fail(&e))?
                    .label(label)
                    .legend(move |(x, y)| {
                        Rectangle::new([(x, y - 5), (x + 20, y + 5)], legend.filled())
                    });
            }
            let mut legends_done = [[false; 2]; 2];
            for curve in &self.curves {
                let color = map_color(curve.with_circulatory);
                let mut pts = curve.points.clone();
                if curve.closed
                    && let Some(&first) = pts.first()
                {
                    pts.push(first);
                }
                let anno = if curve.fold {
                    chart.draw_series(DashedLineSeries::new(pts, 2, 4, color.stroke_width(3)))
                } else if curve.with_circulatory {
                    chart.draw_series(LineSeries::new(pts, color.stroke_width(2)))
                } else {
                    chart.draw_series(DashedLineSeries::new(pts, 8, 5, color.stroke_width(2)))
                }
                .map_err(|e| fail(&e))?;
                let done =
                    &mut legends_done[usize::from(curve.with_circulatory)][usize::from(curve.fold)];
                if !*done {
                    *done = true;
                    let what = match (curve.fold, curve.with_circulatory) {
                        (false, true) => "Hopf, with H",
                        (false, false) => "Hopf, H neglected",
                        (true, true) => "fold of the path, with H",
                        (true, false) => "fold of the path, H neglected",
                    };
                    let fold = curve.fold;
                    anno.label(what).legend(move |(x, y)| {
                        PathElement::new(
                            [(x, y), (x + 20, y)],
                            color.stroke_width(if fold { 4 } else { 2 }),
                        )
                    });
                }
            }
            draw_legend(&mut chart, &self.title)?;
            root.present().map_err(|e| fail(&e))?;
        }
        Ok(svg)
    }
}
