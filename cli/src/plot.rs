//! The step-response plot: a PNG with the position and the setpoint over time (top) and the
//! input with its limits (bottom).
//!
//! Drawn with plotters' bitmap backend and encoded with the `png` crate, without any font
//! dependency: plotters cannot render text without a font library, so tick labels, axis
//! names and the legend are drawn with the small built-in pixel font of this module (digits,
//! `.`, `-` and the few letters the labels use).

use crate::closed_loop::Run;
use crate::error::{Error, Result};
use plotters::prelude::*;
use std::path::Path;

/// Image width, px.
pub const WIDTH: u32 = 1000;
/// Image height, px.
pub const HEIGHT: u32 = 660;

const GLYPH_W: i32 = 3;
const GLYPH_H: i32 = 5;
const SCALE: i32 = 3;

/// 3x5 glyphs, rows top to bottom.
fn glyph(c: char) -> Option<[&'static str; 5]> {
    Some(match c {
        '0' => ["###", "#.#", "#.#", "#.#", "###"],
        '1' => [".#.", "##.", ".#.", ".#.", "###"],
        '2' => ["###", "..#", "###", "#..", "###"],
        '3' => ["###", "..#", ".##", "..#", "###"],
        '4' => ["#.#", "#.#", "###", "..#", "..#"],
        '5' => ["###", "#..", "###", "..#", "###"],
        '6' => ["###", "#..", "###", "#.#", "###"],
        '7' => ["###", "..#", "..#", ".#.", ".#."],
        '8' => ["###", "#.#", "###", "#.#", "###"],
        '9' => ["###", "#.#", "###", "..#", "###"],
        '.' => ["...", "...", "...", "...", ".#."],
        '-' => ["...", "...", "###", "...", "..."],
        ' ' => ["...", "...", "...", "...", "..."],
        't' => [".#.", "###", ".#.", ".#.", ".##"],
        's' => [".##", "#..", ".#.", "..#", "##."],
        'y' => ["#.#", "#.#", ".##", "..#", "##."],
        'r' => ["...", "#.#", "##.", "#..", "#.."],
        'm' => ["...", "###", "###", "#.#", "#.#"],
        'u' => ["...", "#.#", "#.#", "#.#", "###"],
        _ => return None,
    })
}

/// Width in pixels of `text` in the pixel font.
fn text_width(text: &str) -> i32 {
    text.chars().count() as i32 * (GLYPH_W + 1) * SCALE
}

/// Draws `text` with its top-left corner at `(x, y)`.
fn draw_text<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    text: &str,
    (x, y): (i32, i32),
    color: &RGBColor,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    for (i, c) in text.chars().enumerate() {
        let Some(rows) = glyph(c) else { continue };
        let x0 = x + i as i32 * (GLYPH_W + 1) * SCALE;
        for (r, row) in rows.iter().enumerate() {
            for (col, px) in row.chars().enumerate() {
                if px == '#' {
                    let px0 = x0 + col as i32 * SCALE;
                    let py0 = y + r as i32 * SCALE;
                    area.draw(&Rectangle::new(
                        [(px0, py0), (px0 + SCALE - 1, py0 + SCALE - 1)],
                        color.filled(),
                    ))?;
                }
            }
        }
    }
    Ok(())
}

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` ticks.
pub fn tick_step(span: f64, target: f64) -> f64 {
    let raw = (span / target).max(f64::MIN_POSITIVE);
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    let nice = if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    nice * mag
}

fn label(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".to_string()
    } else {
        s
    }
}

fn padded(lo: f64, hi: f64) -> (f64, f64) {
    let (lo, hi) = if hi - lo < 1e-9 {
        (lo - 1.0, hi + 1.0)
    } else {
        (lo, hi)
    };
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

const GRID: RGBColor = RGBColor(225, 225, 225);
const AXIS: RGBColor = RGBColor(60, 60, 60);
const POSITION: RGBColor = RGBColor(31, 119, 180);
const SETPOINT: RGBColor = RGBColor(214, 39, 40);
const INPUT: RGBColor = RGBColor(44, 160, 44);
const LIMIT: RGBColor = RGBColor(150, 150, 150);

/// One panel: series `(points, color)`, horizontal reference lines, y label.
struct Panel<'a> {
    series: Vec<(Vec<(f64, f64)>, RGBColor)>,
    references: Vec<(f64, RGBColor)>,
    name: &'a str,
    legend: Vec<(&'a str, RGBColor)>,
}

type DrawResult<T> = std::result::Result<T, Box<dyn std::error::Error>>;

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    root: &DrawingArea<DB, plotters::coord::Shift>,
    t_end: f64,
    panel: &Panel,
    x_labels: bool,
) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for (pts, _) in &panel.series {
        for &(_, v) in pts {
            if v.is_finite() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    for &(v, _) in &panel.references {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    let (lo, hi) = padded(lo, hi);
    let mut chart = ChartBuilder::on(area)
        .margin_top(24)
        .margin_right(20)
        .margin_left(90)
        .margin_bottom(if x_labels { 54 } else { 8 })
        .build_cartesian_2d(0.0..t_end, lo..hi)?;

    let xs = tick_step(t_end, 10.0);
    let ys = tick_step(hi - lo, 6.0);
    let mut ticks_x = Vec::new();
    let mut t = 0.0;
    while t <= t_end + 1e-9 {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(t, lo), (t, hi)],
            GRID,
        )))?;
        ticks_x.push(t);
        t += xs;
    }
    let mut ticks_y = Vec::new();
    let mut v = (lo / ys).ceil() * ys;
    while v <= hi {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, v), (t_end, v)],
            GRID,
        )))?;
        ticks_y.push(v);
        v += ys;
    }
    for &(r, c) in &panel.references {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, r), (t_end, r)],
            c.stroke_width(1),
        )))?;
    }
    for (pts, c) in &panel.series {
        chart.draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))?;
    }
    // Frame.
    chart.draw_series(std::iter::once(PathElement::new(
        vec![(0.0, lo), (t_end, lo), (t_end, hi), (0.0, hi), (0.0, lo)],
        AXIS,
    )))?;
    // Labels, in pixels of the whole image.
    let glyph_h = GLYPH_H * SCALE;
    for &v in &ticks_y {
        let (px, py) = chart.backend_coord(&(0.0, v));
        let s = label(v, ys);
        draw_text(root, &s, (px - 8 - text_width(&s), py - glyph_h / 2), &AXIS)?;
    }
    if x_labels {
        for &t in &ticks_x {
            let (px, py) = chart.backend_coord(&(t, lo));
            let s = label(t, xs);
            draw_text(root, &s, (px - text_width(&s) / 2, py + 8), &AXIS)?;
        }
        let (px, py) = chart.backend_coord(&(t_end, lo));
        draw_text(root, "t s", (px - text_width("t s"), py + 26), &AXIS)?;
    }
    let (px, py) = chart.backend_coord(&(0.0, hi));
    draw_text(root, panel.name, (px - 75, py - 18), &AXIS)?;
    // Legend, top right.
    let (rx, ry) = chart.backend_coord(&(t_end, hi));
    let mut x = rx - 20;
    for (name, c) in panel.legend.iter().rev() {
        x -= text_width(name);
        draw_text(root, name, (x, ry + 10), c)?;
        x -= 26;
        root.draw(&Rectangle::new(
            [(x, ry + 14), (x + 18, ry + 16)],
            c.filled(),
        ))?;
        x -= 16;
    }
    Ok(())
}

/// Draws `run` (with input limits `u_limits`) into an RGB buffer of WIDTH x HEIGHT.
pub fn render(run: &Run, u_limits: (f64, f64)) -> DrawResult<Vec<u8>> {
    let mut buf = vec![255u8; (WIDTH * HEIGHT * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE)?;
        let (top, bottom) = root.split_vertically((HEIGHT as f64 * 0.64) as u32);
        let ts = run.sample_period;
        let n = run.position.len();
        let t_end = ((n.max(2) - 1) as f64 * ts).max(ts);
        let time = |k: usize| k as f64 * ts;
        let position: Vec<(f64, f64)> = (0..n).map(|k| (time(k), run.position[k])).collect();
        let mut setpoint = vec![(0.0, 0.0), (0.0, run.setpoint)];
        setpoint.push((t_end, run.setpoint));
        let u: Vec<(f64, f64)> = (0..n).map(|k| (time(k), run.u[k])).collect();
        draw_panel(
            &top,
            &root,
            t_end,
            &Panel {
                series: vec![(setpoint, SETPOINT), (position, POSITION)],
                references: vec![],
                name: "y mm",
                legend: vec![("y", POSITION), ("r", SETPOINT)],
            },
            false,
        )?;
        draw_panel(
            &bottom,
            &root,
            t_end,
            &Panel {
                series: vec![(u, INPUT)],
                references: vec![(u_limits.0, LIMIT), (u_limits.1, LIMIT)],
                name: "u",
                legend: vec![("u", INPUT)],
            },
            true,
        )?;
        root.present()?;
    }
    Ok(buf)
}

/// Writes the plot of `run` to `path` as PNG.
pub fn write_png(path: &Path, run: &Run, u_limits: (f64, f64)) -> Result<()> {
    let buf =
        render(run, u_limits).map_err(|e| Error::failure(format!("cannot draw the plot: {e}")))?;
    let file = std::fs::File::create(path)
        .map_err(|e| Error::failure(format!("cannot write {}: {e}", path.display())))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), WIDTH, HEIGHT);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let werr =
        |e: png::EncodingError| Error::failure(format!("cannot write {}: {e}", path.display()));
    let mut writer = encoder.write_header().map_err(werr)?;
    writer.write_image_data(&buf).map_err(werr)?;
    writer.finish().map_err(werr)?;
    Ok(())
}
