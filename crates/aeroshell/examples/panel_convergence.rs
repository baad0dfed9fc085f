//! Mesh and mode-count convergence of the seed's Table 5 panels (clamped AS4/3501-6,
//! a = b = 10 in, h = 0.01 in, R = 200 in), printed as Markdown tables.
//!
//! `MAX_MODES=60 FIXED_MODES=120 cargo run --release -p aeroshell --example panel_convergence -- [h] [edges] [meshes...]`
//! (defaults: h = 0.01, clamped, meshes 8 12 16 24; `RADIUS=` changes R = 200). `edges` is `clamped` or
//! `simply_supported`.

use aeroshell::flutter::{Flow, FlutterOptions};
use aeroshell::laminate::{Laminate, Material};
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::{Geometry, Model, ModelOptions};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let h: f64 = args.first().map_or(0.01, |s| s.parse().unwrap());
    let edge =
        EdgeCondition::parse("edges", args.get(1).map_or("clamped", |s| s.as_str())).unwrap();
    let meshes: Vec<usize> = if args.len() > 2 {
        args[2..].iter().map(|s| s.parse().unwrap()).collect()
    } else {
        vec![8, 12, 16, 24]
    };
    let max_modes: usize = std::env::var("MAX_MODES")
        .ok()
        .map_or(60, |s| s.parse().unwrap());
    let fixed_modes: Option<usize> = std::env::var("FIXED_MODES")
        .ok()
        .map(|s| s.parse().unwrap());
    let mat = Material::new(21.0e6, 1.4e6, 0.6e6, 0.3, 0.1475e-3).unwrap();
    let r: f64 = std::env::var("RADIUS")
        .ok()
        .map_or(200.0, |s| s.parse().unwrap());
    let a = 10.0;
    let wstar = a * a * (mat.rho / (mat.e2 * h * h)).sqrt();
    let bstar = a.powi(3) / (mat.e2 * h.powi(3));
    println!(
        "h = {h}, edges {}, meshes {meshes:?}, max modes {max_modes}, fixed modes {fixed_modes:?}",
        edge.name()
    );
    println!(
        "| panel | mesh | ω*1 | ω*2 | ω*3 | ω*4 | β*cr (modes, peak g) | ω*cr | β*g | modes used, converged | history β*(N) | s |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (kind, layup) in [
        ("cyl", "[0/90]"),
        ("cyl", "[45/-45]"),
        ("sph", "[0/90]"),
        ("sph", "[45/-45]"),
    ] {
        for &n in &meshes {
            let t0 = std::time::Instant::now();
            let geometry = if kind == "cyl" {
                Geometry::CylindricalPanel {
                    length: a,
                    width: a,
                    radius: r,
                }
            } else {
                Geometry::SphericalPanel {
                    length: a,
                    width: a,
                    radius: r,
                }
            };
            let lam = Laminate::from_layup(mat, layup, h, &[]).unwrap();
            let model = Model::new(
                geometry,
                lam,
                Boundary::all(edge),
                ModelOptions {
                    nx: Some(n),
                    ny: Some(n),
                    ..Default::default()
                },
            )
            .unwrap();
            let res = model.flutter(
                &Flow::default(),
                &FlutterOptions {
                    max_modes,
                    modes: fixed_modes,
                    ..Default::default()
                },
            );
            let dt = t0.elapsed().as_secs_f64();
            match res {
                Ok(res) => {
                    let f: Vec<String> = res
                        .frequencies
                        .iter()
                        .take(4)
                        .map(|w| format!("{:.3}", w * wstar))
                        .collect();
                    let first = res.beta_cr.map_or("none".into(), |b| {
                        format!(
                            "{:.1} ({:?}, {:.2e})",
                            b * bstar,
                            res.coalescing_modes.unwrap_or((0, 0)),
                            res.critical().map_or(f64::NAN, |c| c.peak_g)
                        )
                    });
                    let wcr = res
                        .omega_cr
                        .map_or("-".into(), |w| format!("{:.2}", w * wstar));
                    let strong = res
                        .beta_g
                        .map_or("none".into(), |b| format!("{:.1}", b * bstar));
                    let hist: Vec<String> = res
                        .info
                        .history
                        .iter()
                        .map(|s| {
                            format!(
                                "{}:{}",
                                s.modes,
                                s.beta_cr
                                    .map_or("-".into(), |b| format!("{:.1}", b * bstar))
                            )
                        })
                        .collect();
                    println!(
                        "| {kind} {layup} | {n}² | {} | {first} | {wcr} | {strong} | {}, {} | {} | {dt:.1} |",
                        f.join(" | "),
                        res.info.modes_used,
                        res.info.converged,
                        hist.join(" ")
                    );
                }
                Err(e) => println!("| {kind} {layup} | {n}² | error: {e} | {dt:.1} |"),
            }
        }
    }
}
