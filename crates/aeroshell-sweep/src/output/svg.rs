//! SVG plots (plotters): β*_cr and ω*_cr against the swept key for a one-key or
//! `minimize` sweep (one curve per combination of the other keys), and coalescence
//! diagrams: branch frequencies Re √λ against β* for the lowest [`BRANCHES`] branches and
//! the coalescing pair.

use crate::detail::PointDetail;
use crate::record::PointRecord;
use crate::run::RunOutput;
use plotters::prelude::*;
use std::io;

/// Branches drawn in a coalescence diagram.
pub const BRANCHES: usize = 6;
/// Curves drawn in one sweep plot (the legend stays readable).
pub const MAX_CURVES: usize = 12;

type Curve = (String, Vec<(f64, f64)>);

/// What to draw on one chart.
struct Chart<'a> {
    title: &'a str,
    x_desc: &'a str,
    y_desc: &'a str,
    curves: &'a [Curve],
    /// Filled markers (e.g. the minimum of each curve).
    marks: &'a [(f64, f64)],
    /// A dashed vertical line (e.g. at β*_cr).
    vline: Option<f64>,
    /// Draw the points of each curve.
    points: bool,
}

/// `[lo, hi]` padded by 5 %, never empty.
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if lo > hi {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.05 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

fn draw(c: &Chart, name: &str) -> io::Result<String> {
    let fail = |e: &dyn std::fmt::Display| io::Error::other(format!("cannot draw {name}: {e}"));
    let all = || c.curves.iter().flat_map(|(_, p)| p.iter()).chain(c.marks);
    let (x0, x1) = range(all().map(|p| p.0).chain(c.vline));
    let (y0, y1) = range(all().map(|p| p.1));
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (800, 520)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fail(&e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(c.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| fail(&e))?;
        chart
            .configure_mesh()
            .x_desc(c.x_desc)
            .y_desc(c.y_desc)
            .draw()
            .map_err(|e| fail(&e))?;
        for (k, (label, pts)) in c.curves.iter().enumerate() {
            let color = Palette99::pick(k).to_rgba();
            let s = chart
                .draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(2)))
                .map_err(|e| fail(&e))?;
            if !label.is_empty() {
                s.label(label.as_str()).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            }
            if c.points {
                chart
                    .draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
                    .map_err(|e| fail(&e))?;
            }
        }
        chart
            .draw_series(
                c.marks
                    .iter()
                    .map(|&p| Circle::new(p, 6, BLACK.stroke_width(2))),
            )
            .map_err(|e| fail(&e))?;
        if let Some(x) = c.vline {
            chart
                .draw_series(DashedLineSeries::new(
                    [(x, y0), (x, y1)],
                    6,
                    4,
                    BLACK.stroke_width(1),
                ))
                .map_err(|e| fail(&e))?;
        }
        if c.curves.iter().any(|(l, _)| !l.is_empty()) {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(|e| fail(&e))?;
        }
        root.present().map_err(|e| fail(&e))?;
    }
    Ok(buf)
}

/// Point groups plotted against the last swept key: the `minimize` groups, or all points
/// of a one-key sweep.
fn groups(out: &RunOutput) -> Vec<(String, Vec<usize>)> {
    if let Some(first) = out.critical.first() {
        return out
            .critical
            .iter()
            .filter(|c| c.quantity == first.quantity)
            .map(|c| (c.params.label(), c.points.clone()))
            .take(MAX_CURVES)
            .collect();
    }
    match out.sweep_keys.len() {
        1 => vec![(String::new(), (0..out.points.len()).collect())],
        _ => Vec::new(),
    }
}

/// `beta_star_cr.svg` and `omega_star_cr.svg` (none unless one key is swept or the sweep
/// minimises); each curve's minimum β* is circled. A one-key sweep in which a weaker
/// coalescence comes first at some point draws the first strong one beside it.
pub fn curve_svgs(out: &RunOutput) -> io::Result<Vec<(String, String)>> {
    let groups = groups(out);
    let Some(key) = out.sweep_keys.last().filter(|_| !groups.is_empty()) else {
        return Ok(Vec::new());
    };
    let curve = |f: &dyn Fn(&PointRecord) -> Option<f64>| -> Vec<Curve> {
        groups
            .iter()
            .map(|(label, idx)| {
                let pts = idx
                    .iter()
                    .map(|&i| &out.points[i])
                    .filter_map(|p| Some((p.params.get(key)?, f(p)?)))
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .collect();
                (label.clone(), pts)
            })
            .collect()
    };
    let mut beta = curve(&|p| p.beta_star_cr);
    let mut omega = curve(&|p| p.omega_star_cr);
    let minima: Vec<(f64, f64)> = beta
        .iter()
        .filter_map(|(_, p)| p.iter().copied().min_by(|a, b| a.1.total_cmp(&b.1)))
        .collect();
    // A one-key sweep also draws the first strong coalescence where a weaker one comes
    // first somewhere (the seed's curves follow the strong ones: README, Fig. 1).
    if let [(label, _)] = &groups[..]
        && label.is_empty()
    {
        let strong_beta = curve(&|p| p.first_strong.as_ref().map(|c| c.beta_star_onset));
        let strong_omega = curve(&|p| {
            let c = p.first_strong.as_ref()?;
            Some(c.omega * p.omega_star_cr? / p.omega_cr_rad_s?)
        });
        let differs = out.points.iter().any(|p| {
            p.first_strong
                .as_ref()
                .is_some_and(|c| Some(c.beta_star_onset) != p.beta_star_cr)
        });
        if differs {
            for (main, strong) in [(&mut beta, strong_beta), (&mut omega, strong_omega)] {
                main[0].0 = "first coalescence (β_cr)".into();
                main.push((
                    "first strong coalescence (strength ≥ 0.01)".into(),
                    strong.into_iter().next().map(|c| c.1).unwrap_or_default(),
                ));
            }
        }
    }
    let mut files = Vec::new();
    for (name, title, y, curves, marks) in [
        (
            "beta_star_cr.svg",
            "critical dynamic pressure",
            "β*_cr = β a³/(E₂h³)",
            &beta,
            &minima[..],
        ),
        (
            "omega_star_cr.svg",
            "flutter frequency",
            "ω*_cr = ω a² √(ρh/(E₂h³))",
            &omega,
            &[][..],
        ),
    ] {
        let c = Chart {
            title,
            x_desc: key,
            y_desc: y,
            curves,
            marks,
            vline: None,
            points: true,
        };
        files.push((name.to_string(), draw(&c, name)?));
    }
    Ok(files)
}

/// The coalescence diagram of one point: frequencies of the lowest branches (and of the
/// coalescing pair) against β*, with β*_cr dashed.
pub fn coalescence_svg(d: &PointDetail) -> io::Result<String> {
    let x: Vec<f64> = d.loci.beta.iter().map(|&b| d.scales.beta_star(b)).collect();
    let pair = d.coalescing_modes.unwrap_or([1, 1]);
    let curves: Vec<Curve> = d
        .loci
        .frequency
        .iter()
        .enumerate()
        .filter(|(k, _)| *k < BRANCHES || pair.contains(&(k + 1)))
        .map(|(k, f)| {
            let pts = x.iter().copied().zip(f.iter().copied()).collect();
            (format!("branch {}", k + 1), pts)
        })
        .collect();
    let title = match d.coalescing_modes {
        Some([i, j]) => format!("coalescence diagram, point {} (modes {i}-{j})", d.index),
        None => format!("coalescence diagram, point {}", d.index),
    };
    let c = Chart {
        title: &title,
        x_desc: "β* = β a³/(E₂h³)",
        y_desc: "frequency Re √λ (rad/s)",
        curves: &curves,
        marks: &[],
        vline: d.beta_cr.map(|b| d.scales.beta_star(b)),
        points: false,
    };
    draw(&c, &format!("coalescence_{}.svg", d.index))
}
