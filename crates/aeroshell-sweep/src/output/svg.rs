//! SVG plots (plotters): β*_cr and ω*_cr against the swept key for a one-key or
//! `minimize` sweep (one curve per combination of the other keys), and coalescence
//! diagrams: branch frequencies Re √λ against β* for the lowest [`BRANCHES`] branches and
//! the coalescing pair, and for a sweep of the prestress the stability diagram.

use crate::detail::PointDetail;
use crate::record::PointRecord;
use crate::results::RunOutput;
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
    /// A dashed horizontal line (e.g. at the structural damping g).
    hline: Option<f64>,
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
    let (y0, y1) = range(all().map(|p| p.1).chain(c.hline));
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
        if let Some(y) = c.hline {
            chart
                .draw_series(DashedLineSeries::new(
                    [(x0, y), (x1, y)],
                    6,
                    4,
                    RED.stroke_width(1),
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
/// coalescence comes first at some point draws the first strong one beside it. With a
/// swept prestress load, also `stability.svg` ([`stability_svg`]).
pub fn curve_svgs(out: &RunOutput) -> io::Result<Vec<(String, String)>> {
    let mut files = sweep_svgs(out)?;
    if let Some(svg) = stability_svg(out)? {
        files.push((STABILITY_FILE.to_string(), svg));
    }
    Ok(files)
}

/// The file of the stability diagram.
pub const STABILITY_FILE: &str = "stability.svg";

/// The swept prestress load of a sweep: the first swept key `prestress.<load>` or
/// `prestress.buckling_fraction`.
fn prestress_key(out: &RunOutput) -> Option<&str> {
    out.sweep_keys
        .iter()
        .map(String::as_str)
        .find(|k| k.strip_prefix("prestress.").is_some_and(|l| l != "state"))
}

/// A point's fraction of buckling: `prestress.buckling_fraction` when swept, else 1/μ₁ of
/// its prestress (0 where the swept load is 0; none for a load that does not buckle).
fn buckling_fraction(p: &PointRecord, key: &str) -> Option<f64> {
    let v = p.params.get(key)?;
    if key == "prestress.buckling_fraction" {
        return Some(v);
    }
    match p.buckling_factor {
        Some(mu) if mu > 0.0 => Some(1.0 / mu),
        _ if v == 0.0 => Some(0.0),
        _ => None,
    }
}

/// Dowell's stability diagram of a sweep of the prestress (none without a swept
/// prestress load): λ_cr = β_cr a³/D of the flutter boundary, and λ of the first static
/// divergence where one is found, against the fraction of buckling N/N_cr (= ΔT/ΔT_cr;
/// `buckling_fraction`, else 1/μ₁), with buckling at 1 dashed and circled at λ = 0 (the
/// structure buckles there without flow): the flutter boundary falls towards the
/// buckling boundary. One curve per combination of the other swept keys; with
/// `minimize` over another key, its minima.
pub fn stability_svg(out: &RunOutput) -> io::Result<Option<String>> {
    let Some(key) = prestress_key(out) else {
        return Ok(None);
    };
    // (label, points) of each curve
    let mut sets: Vec<(String, Vec<&PointRecord>)> = Vec::new();
    let shown: Vec<&PointRecord> = match out.critical.first() {
        Some(first) if first.over != key => out
            .critical
            .iter()
            .filter(|c| c.quantity == first.quantity)
            .filter_map(|c| c.index)
            .filter_map(|i| out.points.iter().find(|p| p.index == i))
            .collect(),
        _ => out.points.iter().collect(),
    };
    let over = out.critical.first().map(|c| c.over.as_str());
    for p in shown {
        let label: Vec<String> = p
            .params
            .0
            .iter()
            .filter(|q| q.key != key && Some(q.key.as_str()) != over)
            .map(|q| format!("{}={}", q.key, q.display()))
            .collect();
        let label = label.join(" ");
        match sets.iter().position(|(l, _)| *l == label) {
            Some(k) => sets[k].1.push(p),
            None if sets.len() < MAX_CURVES => sets.push((label, vec![p])),
            None => {}
        }
    }
    let curve = |pts: &[&PointRecord], f: &dyn Fn(&PointRecord) -> Option<f64>| {
        let mut c: Vec<(f64, f64)> = pts
            .iter()
            .filter_map(|p| Some((buckling_fraction(p, key)?, f(p)?)))
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .collect();
        c.sort_by(|a, b| a.0.total_cmp(&b.0));
        c
    };
    let mut curves: Vec<Curve> = Vec::new();
    for (label, pts) in &sets {
        let flutter = curve(pts, &|p| p.lambda_cr);
        let divergence = curve(pts, &|p| p.divergence.as_ref().map(|d| d.lambda));
        let name = |what: &str| match label.is_empty() {
            true => what.to_string(),
            false => format!("{what}, {label}"),
        };
        curves.push((name("flutter λ_cr"), flutter));
        if !divergence.is_empty() {
            curves.push((name("static divergence λ"), divergence));
        }
    }
    let c = Chart {
        title: "stability diagram: flutter up to buckling (dashed, N/N_cr = 1)",
        x_desc: "fraction of buckling N/N_cr = ΔT/ΔT_cr",
        y_desc: "λ = β a³/D",
        curves: &curves,
        marks: &[(1.0, 0.0)],
        vline: Some(1.0),
        hline: None,
        points: true,
    };
    draw(&c, STABILITY_FILE).map(Some)
}

/// `beta_star_cr.svg` and `omega_star_cr.svg` of [`curve_svgs`].
fn sweep_svgs(out: &RunOutput) -> io::Result<Vec<(String, String)>> {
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
    let omega = curve(&|p| p.omega_star_cr);
    let minima: Vec<(f64, f64)> = beta
        .iter()
        .filter_map(|(_, p)| p.iter().copied().min_by(|a, b| a.1.total_cmp(&b.1)))
        .collect();
    // A one-key sweep also draws β*_g, where the branch reaches the structural damping g,
    // beside its onset β*_cr.
    if let [(label, _)] = &groups[..]
        && label.is_empty()
    {
        let beta_g = curve(&|p| p.beta_star_g);
        let differs = out
            .points
            .iter()
            .any(|p| p.beta_star_g.is_some() && p.beta_star_g != p.beta_star_cr);
        if differs {
            beta[0].0 = "onset (β*_cr)".into();
            beta.push((
                "required damping reaches g (β*_g)".into(),
                beta_g.into_iter().next().map(|c| c.1).unwrap_or_default(),
            ));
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
            hline: None,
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
        hline: None,
        points: false,
    };
    draw(&c, &format!("coalescence_{}.svg", d.index))
}

/// The V-g and V-f plots of one point (`vg_<index>.svg`, `vf_<index>.svg`): the required
/// damping g and the frequency of the lowest branches (and of the coalescing pair)
/// against β*, with the structural damping g (red) and β*_g (dashed) drawn. g is shown
/// up to 4 × the structural g (0.05 at g = 0), where the branch has long fluttered.
pub fn vg_svgs(d: &PointDetail, p: &PointRecord) -> io::Result<Vec<(String, String)>> {
    let x: Vec<f64> = d.loci.beta.iter().map(|&b| d.scales.beta_star(b)).collect();
    let pair = d.coalescing_modes.unwrap_or([1, 1]);
    let g = p.structural_damping_g.unwrap_or(0.0);
    let top = if g > 0.0 { 4.0 * g } else { 0.05 };
    let shown = |k: usize| k < BRANCHES || pair.contains(&(k + 1));
    let branches = |data: &[Vec<f64>], clip: f64| -> Vec<Curve> {
        data.iter()
            .enumerate()
            .filter(|(k, _)| shown(*k))
            .map(|(k, f)| {
                let pts = x
                    .iter()
                    .copied()
                    .zip(f.iter().copied())
                    .filter(|(_, y)| y.is_finite() && *y <= clip)
                    .collect();
                (format!("branch {}", k + 1), pts)
            })
            .collect()
    };
    let damping = branches(&d.loci.damping, top);
    let frequency = branches(&d.loci.frequency, f64::INFINITY);
    let beta_g = p.beta_star_g;
    let modes = match d.coalescing_modes {
        Some([i, j]) => format!(", modes {i}-{j}"),
        None => String::new(),
    };
    let mut files = Vec::new();
    for (name, title, y_desc, curves, hline) in [
        (
            format!("vg_{}.svg", d.index),
            format!("V-g: required damping, point {}{modes}", d.index),
            "required damping g = |Im λ| / Re λ",
            &damping,
            Some(g),
        ),
        (
            format!("vf_{}.svg", d.index),
            format!("V-f: frequency, point {}{modes}", d.index),
            "frequency Re √λ (rad/s)",
            &frequency,
            None,
        ),
    ] {
        let c = Chart {
            title: &title,
            x_desc: "β* = β a³/(E₂h³)",
            y_desc,
            curves,
            marks: &[],
            vline: beta_g,
            hline,
            points: false,
        };
        let svg = draw(&c, &name)?;
        files.push((name, svg));
    }
    Ok(files)
}
