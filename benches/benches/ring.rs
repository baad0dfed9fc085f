//! One converged shell point (`Model::new` + `Model::flutter_converged` with the default
//! flutter and study options: mode-count loop and mesh check) on ONE core, the ring model
//! against the strip it replaces as the default:
//! - `fig6_n16`: the seed's Fig. 6 steel cylinder (L = 40, R = 20, h = 0.04, simply
//!   supported) at n = 16, `harmonic` (one standing family on this isotropic wall) against
//!   the default symmetric strip (20 × 4, quarter wave);
//! - `fig9_pm30_n14`: the seed's Fig. 9 wall, graphite–epoxy [(±30)2]s on the same cylinder,
//!   at n = 14, `harmonic` (both families: the wall couples them) against the cyclic strip
//!   (20 × 8), on β_g (the helical pair is complex at every β > 0).
//!
//! Before the criterion runs a plain loop prints, for each pair, β_g of both models, their
//! relative difference, the minimum of 5 wall times and the strip-to-ring time ratio.

#[path = "common/mod.rs"]
mod common;

use aeroshell::flutter::{Flow, FlutterOptions};
use aeroshell::laminate::{Laminate, Material};
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::study::StudyOptions;
use aeroshell::{CircumferentialModel, Model, ModelOptions};
use criterion::{Criterion, criterion_group};
use std::time::Instant;

/// The seed's graphite–epoxy (Figs. 7–11).
fn graphite_epoxy() -> Material {
    Material::new(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3).expect("material")
}

/// The seed's simply supported cylinder with `wall` at n waves.
fn cylinder(wall: Laminate, n: usize, circumferential: CircumferentialModel) -> Model {
    Model::new(
        common::CYLINDER,
        wall,
        Boundary::all(EdgeCondition::SimplySupported),
        ModelOptions {
            n: Some(n),
            circumferential,
            ..Default::default()
        },
    )
    .expect("cylinder model")
}

/// β_g of one converged point.
fn converged(m: &Model) -> Option<f64> {
    let (r, _) = m
        .flutter_converged(
            &Flow::default(),
            &FlutterOptions::default(),
            &StudyOptions::default(),
        )
        .expect("flutter");
    r.beta_g
}

/// (name, ring builder, strip builder).
type Pair = (&'static str, fn() -> Model, fn() -> Model);

fn bench(c: &mut Criterion) {
    faer::set_global_parallelism(faer::Par::Seq);
    let pairs: [Pair; 2] = [
        (
            "fig6_n16",
            || cylinder(common::steel_wall(), 16, CircumferentialModel::Harmonic),
            || {
                cylinder(
                    common::steel_wall(),
                    16,
                    CircumferentialModel::SymmetricStrip,
                )
            },
        ),
        (
            "fig9_pm30_n14",
            || cylinder(pm30_wall(), 14, CircumferentialModel::Harmonic),
            || cylinder(pm30_wall(), 14, CircumferentialModel::CyclicStrip),
        ),
    ];
    for (name, ring, strip) in pairs {
        let time = |build: fn() -> Model| {
            (0..5)
                .map(|_| {
                    let t = Instant::now();
                    let b = converged(&build());
                    (t.elapsed().as_secs_f64(), b)
                })
                .fold((f64::INFINITY, None), |(t, _), (s, b)| (t.min(s), b))
        };
        let (tr, br) = time(ring);
        let (ts, bs) = time(strip);
        let (br, bs) = (br.expect("ring beta_g"), bs.expect("strip beta_g"));
        eprintln!(
            "{name}: ring beta_g {br:.6} ({:.1} ms), strip beta_g {bs:.6} ({:.1} ms): difference {:+.3} %, strip / ring time {:.1}",
            1e3 * tr,
            1e3 * ts,
            100.0 * (br - bs) / bs,
            ts / tr
        );
    }
    let mut g = c.benchmark_group("ring_vs_strip_1core");
    for (name, ring, strip) in pairs {
        g.bench_function(format!("{name}/ring"), |b| b.iter(|| converged(&ring())));
        g.bench_function(format!("{name}/strip"), |b| b.iter(|| converged(&strip())));
    }
    g.finish();
}

/// Graphite–epoxy [(±30)2]s, h = 0.04.
fn pm30_wall() -> Laminate {
    Laminate::from_layup(graphite_epoxy(), "[(±θ)2]s", 0.04, &[("θ", 30.0)]).expect("wall")
}

criterion_group! {
    name = benches;
    config = common::short(5);
    targets = bench
}

fn main() {
    common::rayon_threads(1);
    benches();
    Criterion::default().configure_from_args().final_summary();
}
