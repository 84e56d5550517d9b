//! A minimal SVG line plot (log-scale y) for the demo's error curves.
//!
//! Hand-written on purpose: plotters 0.3.7 with only its SVG backend and
//! line series gives the same plot in about half the lines, but adds three
//! crates (plotters, plotters-backend, plotters-svg; 16 Cargo.lock entries
//! with its wasm-only ones) and about 5 s of CPU to a clean release build,
//! and matches this output only by working around its log axis (labels on
//! every other decade) and in-plot legend, with text sized by an estimate
//! (no font crate).

use std::fmt::Write as _;

/// One curve: a label and `(t, value)` points.
pub struct Series<'a> {
    pub label: &'a str,
    pub points: &'a [(f64, f64)],
}

const COLORS: [&str; 7] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2",
];

/// Writes `series` as an SVG with a log-scale y axis (values below `floor`
/// are drawn at `floor`).
pub fn plot(
    path: &std::path::Path,
    title: &str,
    y_label: &str,
    series: &[Series<'_>],
    floor: f64,
) -> std::io::Result<()> {
    let (w, h, left, right, top, bottom) = (720.0, 360.0, 70.0, 170.0, 30.0, 45.0);
    let t_max = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .fold(0.0f64, f64::max)
        .max(1e-9);
    let logs = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1.abs().max(floor).log10()));
    let (lo, hi) = logs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    let (lo, hi) = if lo.is_finite() {
        (lo.floor(), hi.ceil().max(lo.floor() + 1.0))
    } else {
        (-16.0, 0.0)
    };
    let x = |t: f64| left + (w - left - right) * t / t_max;
    let y = |v: f64| {
        let l = v.abs().max(floor).log10();
        top + (h - top - bottom) * (hi - l) / (hi - lo)
    };
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="18" font-size="14">{}</text>"#,
        left,
        escape(title)
    );
    // Axes and decade grid.
    let _ = writeln!(
        s,
        r#"<rect x="{left}" y="{top}" width="{}" height="{}" fill="none" stroke="black"/>"#,
        w - left - right,
        h - top - bottom
    );
    let mut d = lo;
    while d <= hi {
        let yy = top + (h - top - bottom) * (hi - d) / (hi - lo);
        let _ = writeln!(
            s,
            r#"<line x1="{left}" x2="{}" y1="{yy:.1}" y2="{yy:.1}" stroke="lightgray"/><text x="{}" y="{:.1}" text-anchor="end">1e{d}</text>"#,
            w - right,
            left - 5.0,
            yy + 4.0
        );
        d += 1.0;
    }
    for k in 0..=4 {
        let t = t_max * f64::from(k) / 4.0;
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{}" text-anchor="middle">{t:.1}</text>"#,
            x(t),
            h - bottom + 16.0
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{}" text-anchor="middle">time (s)</text>"#,
        left + (w - left - right) / 2.0,
        h - 8.0
    );
    let _ = writeln!(
        s,
        r#"<text x="14" y="{:.1}" transform="rotate(-90 14 {:.1})" text-anchor="middle">{}</text>"#,
        top + (h - top - bottom) / 2.0,
        top + (h - top - bottom) / 2.0,
        escape(y_label)
    );
    for (i, series) in series.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        let step = (series.points.len() / 1500).max(1);
        let pts: Vec<String> = series
            .points
            .iter()
            .step_by(step)
            .map(|&(t, v)| format!("{:.1},{:.1}", x(t), y(v)))
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline fill="none" stroke="{color}" stroke-width="1.5" points="{}"/>"#,
            pts.join(" ")
        );
        let ly = top + 16.0 * (i as f64 + 1.0);
        let _ = writeln!(
            s,
            r#"<line x1="{}" x2="{}" y1="{ly}" y2="{ly}" stroke="{color}" stroke-width="2"/><text x="{}" y="{}">{}</text>"#,
            w - right + 10.0,
            w - right + 30.0,
            w - right + 35.0,
            ly + 4.0,
            escape(series.label)
        );
    }
    s.push_str("</svg>\n");
    std::fs::write(path, s)
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
