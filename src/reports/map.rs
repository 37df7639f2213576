//! `gallop map` (docs/cli.md): the critical speeds of a case continued in one parameter, as
//! curves in the `(value, wind)` plane, with and without `H`.

use super::SectionReport;
use crate::assemblers::AssemblerKind;
use crate::output::{csv_text, header};
use crate::plot::{MapCurve, MapPlot, Shade};
use anyhow::Result;
use gallop_model::map::{Curve, CurveEnd, Map};
use gallop_model::stability::{Bifurcation, Circulatory, CrossingKind};
use gallop_model::{Case, Parameter};
use serde::Serialize;

/// One point of a curve (docs/cli.md `map`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MapPoint {
    /// The parameter's value (units of the case file).
    pub value: f64,
    /// The critical wind speed (m/s).
    pub wind: f64,
    /// `|Im lambda|` of the crossing eigenvalue (rad/s); 0 on a fold curve.
    pub frequency: f64,
    /// `loses` or `regains`: what happens there as the wind rises.
    pub kind: CrossingKind,
    /// The swing of the equilibrium there (degrees).
    pub phi_deg: f64,
}

/// One curve (docs/cli.md `map`): its points in continuation order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurveReport {
    /// `hopf` or `fold`.
    pub bifurcation: Bifurcation,
    /// Why it ends at its first and last point: `range`, `winds`, `masked`, `closed`,
    /// `lost`.
    pub ends: [&'static str; 2],
    /// The points.
    pub points: Vec<MapPoint>,
}

impl From<&Curve> for CurveReport {
    fn from(c: &Curve) -> Self {
        Self {
            bifurcation: c.bifurcation,
            ends: c.ends.map(CurveEnd::name),
            points: c
                .points
                .iter()
                .map(|p| MapPoint {
                    value: p.value,
                    wind: p.wind,
                    frequency: p.frequency,
                    kind: p.kind,
                    phi_deg: p.phi.to_degrees(),
                })
                .collect(),
        }
    }
}

/// The seed analyses of a map: how coarse the grid that finds the curves is.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeedsReport {
    /// How many full analyses.
    pub count: usize,
    /// At which values.
    pub values: Vec<f64>,
    /// Their spacing: a region that starts and ends between two of them can be missed.
    pub spacing: f64,
}

/// `gallop map` (docs/cli.md).
#[derive(Debug, Serialize)]
pub struct MapReport {
    /// The parameter varied (`sag`, `damping`, …).
    pub parameter: Parameter,
    /// Its unit.
    pub unit: &'static str,
    /// The range mapped.
    pub from: f64,
    /// The range mapped.
    pub to: f64,
    /// The points asked for across the range.
    pub points: usize,
    /// The seed analyses.
    pub seeds: SeedsReport,
    /// The wind grid `[from, to]` (m/s) the curves are confined to.
    pub winds: [f64; 2],
    /// Curves with `H`.
    pub with_circulatory: Vec<CurveReport>,
    /// Curves with `H` neglected.
    pub without_circulatory: Vec<CurveReport>,
    /// The trial set, in matrix order.
    pub trial: Vec<String>,
    /// The assembler used.
    pub assembler: AssemblerKind,
    /// The section.
    pub section: SectionReport,
    /// Per seed value: stable at the first wind of the grid with and without `H` (for the
    /// shading of the plot).
    #[serde(skip)]
    stable_at_start: Vec<(f64, [bool; 2])>,
}

impl MapReport {
    /// `gallop map`'s report of `request` for `case` with the assembler `chosen`.
    pub fn compute(
        case: &Case,
        chosen: &crate::assemblers::Chosen,
        request: &gallop_model::map::MapRequest,
    ) -> Result<Self, gallop_model::ModelError> {
        let map = gallop_model::map::map(case, chosen.assembler.as_ref(), request)?;
        Ok(Self::new(case, chosen.kind, &map))
    }

    /// The report of `map` for `case`.
    pub fn new(case: &Case, assembler: AssemblerKind, map: &Map) -> Self {
        let r = &map.request;
        let values: Vec<f64> = map.seeds.iter().map(|s| s.value).collect();
        let spacing = (r.to - r.from) / (values.len().max(2) - 1) as f64;
        Self {
            parameter: r.parameter,
            unit: r.parameter.unit(),
            from: r.from,
            to: r.to,
            points: r.points,
            seeds: SeedsReport {
                count: values.len(),
                values,
                spacing,
            },
            winds: [map.winds.0, map.winds.1],
            with_circulatory: map.with_circulatory.iter().map(CurveReport::from).collect(),
            without_circulatory: map
                .without_circulatory
                .iter()
                .map(CurveReport::from)
                .collect(),
            trial: case.trial.names(),
            assembler,
            section: SectionReport::of(case),
            stable_at_start: map
                .seeds
                .iter()
                .map(|s| (s.value, s.stable_at_start))
                .collect(),
        }
    }

    fn curves(&self, circulatory: Circulatory) -> &[CurveReport] {
        match circulatory {
            Circulatory::Kept => &self.with_circulatory,
            Circulatory::Neglected => &self.without_circulatory,
        }
    }

    /// A readable summary: the seed grid and, per curve, where it starts, turns and ends.
    pub fn table(&self) -> String {
        let name = self.parameter.name();
        let unit = self.unit;
        let mut out = format!(
            "section {}{}; trial set {}; {} assembler\n",
            self.section.name,
            self.section.illustrative_label(),
            self.trial.join(", "),
            self.assembler
        );
        out += &format!(
            "{name} from {} to {} {unit}, winds {} to {} m/s; curves seeded by {} full analyses {} {unit} apart (a region narrower than that can be missed)\n",
            self.from, self.to, self.winds[0], self.winds[1], self.seeds.count, self.seeds.spacing
        );
        for (title, circulatory) in [
            ("with circulatory matrix H", Circulatory::Kept),
            ("H neglected", Circulatory::Neglected),
        ] {
            out += &format!("{title}:\n");
            let curves = self.curves(circulatory);
            if curves.is_empty() {
                out += "  no change of stability over the range\n";
            }
            for c in curves {
                out += &format!(
                    "  {} curve, {} points, ends: {} / {}\n",
                    c.bifurcation.name(),
                    c.points.len(),
                    c.ends[0],
                    c.ends[1]
                );
                for (label, p) in landmarks(&c.points) {
                    let what = if label == "turns" {
                        "a loss and a regain meet"
                    } else {
                        p.kind.as_str()
                    };
                    out += &format!(
                        "    {label:<7} {name} = {:>12.6} {unit:<5} U = {:>10.6} m/s  {what:<8} frequency {:.6} rad/s\n",
                        p.value, p.wind, p.frequency
                    );
                }
            }
        }
        out
    }

    /// CSV: one row per point, `circulatory, curve, bifurcation, value, wind, frequency,
    /// kind, phi_deg`.
    pub fn csv(&self) -> Result<String> {
        let columns = header(&[
            "circulatory",
            "curve",
            "bifurcation",
            self.parameter.name(),
            "wind",
            "frequency",
            "kind",
            "phi_deg",
        ]);
        let mut rows = Vec::new();
        for (label, circulatory) in [
            ("with", Circulatory::Kept),
            ("without", Circulatory::Neglected),
        ] {
            for (i, c) in self.curves(circulatory).iter().enumerate() {
                for p in &c.points {
                    rows.push(vec![
                        label.to_string(),
                        i.to_string(),
                        c.bifurcation.name().to_string(),
                        format!("{}", p.value),
                        format!("{}", p.wind),
                        format!("{}", p.frequency),
                        p.kind.as_str().to_string(),
                        format!("{}", p.phi_deg),
                    ]);
                }
            }
        }
        csv_text(&columns, rows)
    }

    /// The map as an SVG picture: the `(value, wind)` plane with the region where the cable
    /// gallops shaded, with `H` and with `H` neglected overlaid, folds in their own style.
    pub fn svg(&self) -> Result<String> {
        let mut curves = Vec::new();
        let mut shades = Vec::new();
        for (c, circulatory) in Circulatory::BOTH.into_iter().enumerate() {
            for curve in self.curves(circulatory) {
                curves.push(MapCurve {
                    points: curve.points.iter().map(|p| (p.value, p.wind)).collect(),
                    closed: curve.ends == ["closed"; 2],
                    with_circulatory: circulatory.is_kept(),
                    fold: curve.bifurcation == Bifurcation::Fold,
                });
            }
            shades.push(Shade {
                with_circulatory: circulatory.is_kept(),
                columns: self.unstable_columns(circulatory, c),
            });
        }
        MapPlot {
            title: format!(
                "where the cable gallops: wind speed against {}",
                self.parameter.name()
            ),
            x_label: format!("{} ({})", self.parameter.name(), self.unit),
            y_label: "U (m/s)".into(),
            x_range: (self.from, self.to),
            y_range: (self.winds[0], self.winds[1]),
            curves,
            shades,
        }
        .to_svg()
    }

    /// The unstable wind intervals at 240 columns across the range, for the shading: at
    /// each column the crossings of the curves there (interpolated between their points,
    /// for the picture only), walked up from the grid's first wind, unstable there as at the
    /// nearest seed value.
    fn unstable_columns(&self, circulatory: Circulatory, c: usize) -> Vec<(f64, Vec<(f64, f64)>)> {
        const COLUMNS: usize = 240;
        let (lo, hi) = (self.winds[0], self.winds[1]);
        let curves = self.curves(circulatory);
        (0..COLUMNS)
            .map(|i| {
                let x = self.from + (self.to - self.from) * (i as f64 + 0.5) / COLUMNS as f64;
                let mut crossings: Vec<(f64, CrossingKind)> = Vec::new();
                for curve in curves {
                    let closing = match (curve.points.first(), curve.points.last()) {
                        (Some(&first), Some(&last)) if curve.ends == ["closed"; 2] => {
                            Some([last, first])
                        }
                        _ => None,
                    };
                    let pairs = curve.points.windows(2).map(|w| [w[0], w[1]]).chain(closing);
                    for [p, q] in pairs {
                        if (p.value - x) * (q.value - x) <= 0.0 && p.value != q.value {
                            let t = (x - p.value) / (q.value - p.value);
                            crossings.push((p.wind + t * (q.wind - p.wind), p.kind));
                        }
                    }
                }
                crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
                let unstable_at_start = self
                    .stable_at_start
                    .iter()
                    .min_by(|a, b| (a.0 - x).abs().total_cmp(&(b.0 - x).abs()))
                    .is_some_and(|s| !s.1[c]);
                let mut intervals = Vec::new();
                let mut start = unstable_at_start.then_some(lo);
                for (wind, kind) in crossings {
                    match (kind, start) {
                        (CrossingKind::Loses, None) => start = Some(wind),
                        (CrossingKind::Regains, Some(s)) => {
                            intervals.push((s, wind));
                            start = None;
                        }
                        _ => {}
                    }
                }
                if let Some(s) = start {
                    intervals.push((s, hi));
                }
                (x, intervals)
            })
            .collect()
    }
}

/// The first point, every turn of the curve in the parameter, and the last point.
fn landmarks(points: &[MapPoint]) -> Vec<(&'static str, MapPoint)> {
    let mut out = Vec::new();
    if let Some(first) = points.first() {
        out.push(("from", *first));
    }
    for w in points.windows(3) {
        let (a, b, c) = (w[0].value, w[1].value, w[2].value);
        if (b - a) * (c - b) < 0.0 {
            out.push(("turns", w[1]));
        }
    }
    if let Some(last) = points.last()
        && points.len() > 1
    {
        out.push(("to", *last));
    }
    out
}
