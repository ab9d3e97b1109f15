//! The figures of the plotting examples (`paper_fig3`, `hybrid_switching`; included with
//! `#[path]`): stacked panels sharing one horizontal axis, written as SVG by `plotters`.
//! Text stays `<text>` elements and every coordinate a whole pixel, so the same data give
//! the same file on every machine (tools/plots.sh --check relies on it).
// Each example uses only some of the kinds of lines and legends.
#![allow(dead_code)]

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Result of drawing: any backend or I/O error, as text.
pub type Drawn = Result<(), Box<dyn std::error::Error>>;

/// Ten distinguishable line colours (the "tab10" palette of matplotlib's default cycle).
pub const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// The colour of limit lines and of the marked instants.
pub const LIMIT: RGBColor = RGBColor(200, 30, 30);
const GRID: RGBColor = RGBColor(150, 150, 150);
const SHADE: RGBColor = RGBColor(255, 165, 0);

/// One curve of a panel.
pub struct Series {
    pub label: String,
    pub color: RGBColor,
    pub points: Vec<(f64, f64)>,
    /// Whether a dot marks the first point and a cross the last.
    pub ends: bool,
}

/// A horizontal or vertical line across a panel.
pub enum Line {
    /// A limit: dotted, red, labelled at its right end (horizontal) or top (vertical).
    Limit(f64, String),
    /// A bound between segments: dashed, grey.
    Bound(f64),
    /// An instant: solid, red, labelled at the top of the first panel.
    Instant(f64, String),
}

/// A horizontal interval shaded in every panel and named (vertically) in the first.
pub struct Span {
    pub from: f64,
    pub to: f64,
    pub label: String,
}

/// Where a panel's legend goes.
#[derive(Clone, Copy, PartialEq)]
pub enum Legend {
    None,
    UpperLeft,
    UpperRight,
    LowerLeft,
    LowerRight,
}

pub struct Panel {
    pub y_label: String,
    pub series: Vec<Series>,
    /// Horizontal lines (limits).
    pub lines: Vec<Line>,
    pub legend: Legend,
}

pub struct Figure {
    pub title: String,
    pub subtitle: String,
    pub x_label: String,
    pub size: (u32, u32),
    /// Vertical lines in every panel.
    pub lines: Vec<Line>,
    pub spans: Vec<Span>,
    pub panels: Vec<Panel>,
    /// Whether the first panel's legend explains the bounds, limits and spans too.
    pub key: bool,
    /// Whether the first panel's series are named in one row under the title instead.
    pub row: bool,
}

/// The options of a plotting example.
pub struct Options {
    /// Where the SVG files go (created).
    pub out: PathBuf,
    /// The seed of `--seed N`, where the example takes one.
    pub seed: u64,
}

/// The options from the command line (`--out DIR`, default `target/plots/`; `--seed N`
/// where `seed` gives a default), the directory created; or the exit code (`--help`: 0, a
/// bad option: 2 after the usage on standard error).
pub fn options_or_exit(name: &str, about: &str, seed: Option<u64>) -> Result<Options, ExitCode> {
    let seed_line = match seed {
        Some(s) => format!("\n  --seed N    seed of the simulation (default {s})"),
        None => String::new(),
    };
    let usage = format!(
        "usage: {name} [--out DIR]{}\n\n{about}\n\n  --out DIR   directory of the SVG files (default target/plots/){seed_line}\n  -h, --help  this text",
        if seed.is_some() { " [--seed N]" } else { "" }
    );
    let opts = super::usage::options_or_exit(name, &usage, || {
        let mut opts = Options {
            out: PathBuf::from("target/plots"),
            seed: seed.unwrap_or(0),
        };
        let mut args = std::env::args().skip(1);
        while let Some(a) = args.next() {
            match a.as_str() {
                "-h" | "--help" => return Ok(None),
                "--out" => opts.out = args.next().ok_or("--out needs a directory")?.into(),
                "--seed" if seed.is_some() => {
                    let v = args.next().ok_or("--seed needs a number")?;
                    opts.seed = v
                        .parse()
                        .ok()
                        .filter(|&s| s != 0)
                        .ok_or(format!("--seed {v:?}: not a positive integer"))?;
                }
                other => return Err(format!("unknown option {other:?}")),
            }
        }
        Ok(Some(opts))
    })?;
    std::fs::create_dir_all(&opts.out).map_err(|e| {
        eprintln!("{name}: cannot create {}: {e}", opts.out.display());
        ExitCode::FAILURE
    })?;
    Ok(opts)
}

/// A tick label: the value to 6 decimals, without trailing zeros or a negative zero.
fn tick(v: &f64) -> String {
    let r = (v * 1e6).round() / 1e6;
    format!("{}", if r == 0.0 { 0.0 } else { r }).replace('-', "−")
}

/// The range of `values`, widened by 6 % on each side (and to ±1 where they are all equal).
fn padded(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if lo >= hi || !lo.is_finite() || !hi.is_finite() {
        let c = if lo.is_finite() { lo } else { 0.0 };
        return c - 1.0..c + 1.0;
    }
    let pad = 0.06 * (hi - lo);
    lo - pad..hi + pad
}

fn at(line: &Line) -> f64 {
    match *line {
        Line::Limit(v, _) | Line::Bound(v) | Line::Instant(v, _) => v,
    }
}

/// Draws `fig` into the SVG file `path`.
pub fn draw(path: &Path, fig: &Figure) -> Drawn {
    let root = SVGBackend::new(path, fig.size).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(if fig.row { 76 } else { 52 });
    let centre = Pos::new(HPos::Center, VPos::Center);
    let x = fig.size.0 as i32 / 2;
    top.draw(&Text::new(
        fig.title.as_str(),
        (x, 16),
        ("sans-serif", 19).into_font().color(&BLACK).pos(centre),
    ))?;
    top.draw(&Text::new(
        fig.subtitle.as_str(),
        (x, 38),
        ("sans-serif", 15).into_font().color(&BLACK).pos(centre),
    ))?;
    if let (true, Some(panel)) = (fig.row, fig.panels.first()) {
        // Each entry: an 18-pixel stroke, a gap, the label; centred as a whole.
        let font = ("sans-serif", 15).into_font();
        let widths: Vec<i32> = panel
            .series
            .iter()
            .map(|s| 24 + font.box_size(&s.label).map_or(60, |b| b.0 as i32) + 18)
            .collect();
        let mut x = (fig.size.0 as i32 - widths.iter().sum::<i32>()) / 2;
        for (s, w) in panel.series.iter().zip(widths) {
            top.draw(&PathElement::new(
                [(x, 62), (x + 18, 62)],
                s.color.stroke_width(3),
            ))?;
            top.draw(&Text::new(
                s.label.as_str(),
                (x + 24, 62),
                font.clone()
                    .color(&BLACK)
                    .pos(Pos::new(HPos::Left, VPos::Center)),
            ))?;
            x += w;
        }
    }
    let x_range = padded(
        fig.panels
            .iter()
            .flat_map(|p| &p.series)
            .flat_map(|s| s.points.iter().map(|q| q.0))
            .chain(fig.lines.iter().map(at)),
    );
    let n = fig.panels.len();
    let areas = body.split_evenly((n, 1));
    for (k, (panel, area)) in fig.panels.iter().zip(&areas).enumerate() {
        draw_panel(fig, panel, area, x_range.clone(), k == 0, k + 1 == n)?;
    }
    root.present()?;
    Ok(())
}

fn draw_panel(
    fig: &Figure,
    panel: &Panel,
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    x_range: std::ops::Range<f64>,
    first: bool,
    last: bool,
) -> Drawn {
    let y_range = padded(
        panel
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|q| q.1))
            .chain(panel.lines.iter().map(at)),
    );
    let (y0, y1) = (y_range.start, y_range.end);
    let mut chart = ChartBuilder::on(area)
        .margin_left(8)
        .margin_right(24)
        .margin_top(6)
        .margin_bottom(4)
        .x_label_area_size(if last { 44 } else { 22 })
        .y_label_area_size(78)
        .build_cartesian_2d(x_range, y_range)?;
    let mut mesh = chart.configure_mesh();
    mesh.light_line_style(WHITE)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .bold_line_style(RGBColor(232, 232, 232))
        .y_desc(panel.y_label.as_str())
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16));
    if last {
        mesh.x_desc(fig.x_label.as_str());
    }
    mesh.draw()?;

    for span in &fig.spans {
        chart.draw_series(std::iter::once(Rectangle::new(
            [(span.from, y0), (span.to, y1)],
            SHADE.mix(0.18).filled(),
        )))?;
        if first {
            chart.draw_series(std::iter::once(Text::new(
                span.label.clone(),
                (0.5 * (span.from + span.to), y1),
                ("sans-serif", 13)
                    .into_font()
                    .transform(FontTransform::Rotate270)
                    .color(&RGBColor(140, 80, 0))
                    .pos(Pos::new(HPos::Right, VPos::Center)),
            )))?;
        }
    }
    // A label of a vertical line goes on its right, or on its left in the right half.
    let mid = 0.5 * (chart.x_range().start + chart.x_range().end);
    let side = |left: bool| if left { HPos::Right } else { HPos::Left };
    let beside = |label: &str, left: bool| {
        if left {
            format!("{label} ")
        } else {
            format!(" {label}")
        }
    };
    for line in &fig.lines {
        match line {
            Line::Bound(x) => {
                chart.draw_series(DashedLineSeries::new(
                    [(*x, y0), (*x, y1)],
                    6,
                    4,
                    GRID.stroke_width(1),
                ))?;
            }
            Line::Instant(x, label) => {
                chart.draw_series(LineSeries::new([(*x, y0), (*x, y1)], LIMIT.stroke_width(2)))?;
                if first {
                    chart.draw_series(std::iter::once(Text::new(
                        beside(label, *x > mid),
                        (*x, y1),
                        ("sans-serif", 14)
                            .into_font()
                            .color(&LIMIT)
                            .pos(Pos::new(side(*x > mid), VPos::Top)),
                    )))?;
                }
            }
            Line::Limit(x, label) => {
                chart.draw_series(DashedLineSeries::new(
                    [(*x, y0), (*x, y1)],
                    2,
                    3,
                    LIMIT.stroke_width(1),
                ))?;
                // At the bottom: the horizontal limits' labels take the right end.
                chart.draw_series(std::iter::once(Text::new(
                    beside(label, *x > mid),
                    (*x, y0),
                    ("sans-serif", 13)
                        .into_font()
                        .color(&LIMIT)
                        .pos(Pos::new(side(*x > mid), VPos::Bottom)),
                )))?;
            }
        }
    }
    let (x0, x1) = (chart.x_range().start, chart.x_range().end);
    for line in &panel.lines {
        if let Line::Limit(y, label) = line {
            chart.draw_series(DashedLineSeries::new(
                [(x0, *y), (x1, *y)],
                2,
                3,
                LIMIT.stroke_width(1),
            ))?;
            chart.draw_series(std::iter::once(Text::new(
                label.clone(),
                (x1, *y),
                ("sans-serif", 13)
                    .into_font()
                    .color(&LIMIT)
                    .pos(Pos::new(HPos::Right, VPos::Bottom)),
            )))?;
        }
    }
    for s in &panel.series {
        let color = s.color;
        let drawn = chart.draw_series(LineSeries::new(
            s.points.iter().copied(),
            color.stroke_width(2),
        ))?;
        if panel.legend != Legend::None {
            drawn.label(s.label.as_str()).legend(move |(x, y)| {
                PathElement::new([(x, y), (x + 18, y)], color.stroke_width(2))
            });
        }
        if let (true, Some(&a), Some(&b)) = (s.ends, s.points.first(), s.points.last()) {
            chart.draw_series([Circle::new(a, 4, color.filled())])?;
            chart.draw_series([Cross::new(b, 5, color.stroke_width(2))])?;
        }
    }
    if first && fig.key {
        // A thick stroke stands for the shading.
        let key: [(&str, ShapeStyle); 3] = [
            ("segment bounds (dashed)", GRID.stroke_width(1)),
            ("limits (dotted)", LIMIT.stroke_width(1)),
            ("brake pieces", SHADE.mix(0.35).stroke_width(10)),
        ];
        for (label, style) in key {
            chart
                .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
                .label(label)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], style));
        }
    }
    let pos = match panel.legend {
        Legend::None => return Ok(()),
        Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
        Legend::UpperRight => SeriesLabelPosition::UpperRight,
        Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
        Legend::LowerRight => SeriesLabelPosition::LowerRight,
    };
    {
        chart
            .configure_series_labels()
            .position(pos)
            .label_font(("sans-serif", 14))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .draw()?;
    }
    Ok(())
}
