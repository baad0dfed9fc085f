//! A prestressed case through the runner: a heated simply supported immovable isotropic
//! square plate (a = 10, h = 0.1, E = 1e7, ν = 0.3, α = 1.2e-5; ΔT_cr = 2π² D (1 − ν)/
//! (E α h a²) = 10.544), swept over `prestress.delta_t` up to 0.9 ΔT_cr, and scaled by
//! `prestress.buckling_fraction`.
//! Each point's flutter boundary is the core's `Model::prestressed(...).flutter(...)` on
//! the same inputs, its `buckling_factor` and `delta_t_cr` the core's buckling.

use aeroshell::eigen::EigenOptions;
use aeroshell::flutter::{Flow, FlutterOptions};
use aeroshell::laminate::{Laminate, Material};
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::prestress::{BucklingOptions, Prestress};
use aeroshell::{Geometry, Model, ModelOptions};
use aeroshell_sweep::{Case, RunOptions, run_case};
use std::f64::consts::PI;

const CASE: &str = r#"
title = "heated SS immovable isotropic square plate"
[materials.alu]
e1 = 1.0e7
e2 = 1.0e7
g12 = 3846153.846153846
nu12 = 0.3
rho = 2.5e-4
alpha1 = 1.2e-5
alpha2 = 1.2e-5
[laminate]
material = "alu"
layup = "[0]"
thickness = 0.1
[geometry]
kind = "plate"
length = 10.0
width = 10.0
[boundary]
edges = "simply_supported_immovable"
[mesh]
nx = 8
ny = 8
converge = false
[aero]
[prestress]
"#;

fn opts() -> RunOptions {
    RunOptions {
        threads: Some(1),
        progress: false,
    }
}

/// The core's flutter boundary of the plate heated by `delta_t`.
fn core_beta_cr(delta_t: f64) -> f64 {
    let m = Material::isotropic(1.0e7, 0.3, 2.5e-4)
        .unwrap()
        .with_expansion(1.2e-5, 1.2e-5)
        .unwrap();
    let base = Model::new(
        Geometry::Plate {
            length: 10.0,
            width: 10.0,
        },
        Laminate::single(m, 0.1).unwrap(),
        Boundary::all(EdgeCondition::SimplySupportedImmovable),
        ModelOptions {
            nx: Some(8),
            ny: Some(8),
            ..Default::default()
        },
    )
    .unwrap();
    let model = if delta_t == 0.0 {
        base
    } else {
        base.prestressed(&Prestress::thermal(delta_t)).unwrap()
    };
    let fo = FlutterOptions {
        eigen: EigenOptions {
            par: faer::Par::Seq,
            ..EigenOptions::default()
        },
        ..FlutterOptions::default()
    };
    model
        .flutter(&Flow::default(), &fo)
        .unwrap()
        .beta_cr
        .unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn heated_plate_flutter_falls_as_the_core_says() {
    let d = 1.0e7 * 1e-3 / (12.0 * (1.0 - 0.09));
    let closed = 2.0 * PI * PI * d * 0.7 / (1.0e7 * 1.2e-5 * 0.1 * 100.0);
    let src = format!(
        "{CASE}delta_t = 1.0\n[sweep]\n\"prestress.delta_t\" = [0.0, 3.0, 6.0, 9.0, 9.49]\n"
    );
    let case = Case::from_toml_str(&src).unwrap();
    let out = run_case(&case, &opts()).unwrap();
    let mut last = f64::INFINITY;
    for (p, dt) in out.points.iter().zip([0.0, 3.0, 6.0, 9.0, 9.49]) {
        assert_eq!(p.status, "ok", "{dt}");
        let beta = p.beta_cr.unwrap();
        let core = core_beta_cr(dt);
        println!(
            "dT = {dt}: lambda_cr {:.4}, buckling factor {:?}, dT_cr {:?}, beta_cr vs core {:.1e}",
            p.lambda_cr.unwrap(),
            p.buckling_factor,
            p.delta_t_cr,
            rel(beta, core)
        );
        assert!(rel(beta, core) <= 1e-12, "dT = {dt}: {beta} vs {core}");
        assert!(p.lambda_cr.unwrap() < last);
        last = p.lambda_cr.unwrap();
        if dt == 0.0 {
            // No load: no buckling reported, no warning.
            assert_eq!((p.buckling_factor, p.delta_t_cr), (None, None));
        } else {
            let dtcr = p.delta_t_cr.unwrap();
            assert!(rel(dtcr, closed) < 1e-4, "{dtcr} vs {closed}");
            assert!(rel(p.buckling_factor.unwrap() * dt, dtcr) < 1e-12);
        }
        assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    }
    // λ_cr falls from 512.36 unstressed to 359.45 at 0.9 ΔT_cr on this mesh (the
    // reference Ritz of tests/prestress.rs: 512.65, 359.56).
    assert!(rel(last, 359.56) < 1e-3, "{last}");
}

#[test]
fn buckling_fraction_scales_the_load_to_buckling() {
    let src =
        format!("{CASE}delta_t = 1.0\n[sweep]\n\"prestress.buckling_fraction\" = [0.0, 0.5]\n");
    let out = run_case(&Case::from_toml_str(&src).unwrap(), &opts()).unwrap();
    // A fraction 0 is the unstressed plate: ΔT_cr known, no factor of a zero load.
    let z = &out.points[0];
    assert_eq!((z.status.as_str(), z.buckling_factor), ("ok", None));
    assert_eq!(z.delta_t_cr, out.points[1].delta_t_cr);
    assert_eq!(z.beta_cr, Some(core_beta_cr(0.0)));
    let p = &out.points[1];
    assert_eq!(p.status, "ok");
    assert!(rel(p.buckling_factor.unwrap(), 2.0) < 1e-15);
    let dtcr = p.delta_t_cr.unwrap();
    let core = core_beta_cr(0.5 * dtcr);
    assert!(rel(p.beta_cr.unwrap(), core) <= 1e-12);
    // The core's buckling of ΔT = 1 on the same model.
    let c = Case::from_toml_str(&format!("{CASE}delta_t = 1.0\n")).unwrap();
    let inputs = aeroshell_sweep::model::build(&c).unwrap();
    let base = Model::new(
        inputs.geometry,
        inputs.laminate,
        inputs.boundary,
        inputs.model,
    )
    .unwrap();
    let b = base
        .buckling(&Prestress::thermal(1.0), &BucklingOptions::default())
        .unwrap();
    assert!(rel(dtcr, b.delta_t_cr.unwrap()) < 1e-9);
}

#[test]
fn tension_has_no_buckling_factor_and_says_so() {
    let src = CASE.replace("simply_supported_immovable", "simply_supported_movable");
    let out = run_case(
        &Case::from_toml_str(&format!("{src}nx = 50.0\n")).unwrap(),
        &opts(),
    )
    .unwrap();
    let p = &out.points[0];
    assert_eq!(p.status, "ok");
    assert_eq!(p.buckling_factor, None);
    assert!(
        p.warnings
            .iter()
            .any(|w| w.starts_with("prestress: no buckling factor")),
        "{:?}",
        p.warnings
    );
    // Tension stiffens the plate.
    assert!(p.beta_cr.unwrap() > core_beta_cr(0.0));
    // Beyond buckling the point fails with the core's reason.
    let over = format!("{CASE}delta_t = 12.0\n");
    let out = run_case(&Case::from_toml_str(&over).unwrap(), &opts()).unwrap();
    let s = &out.points[0].status;
    assert!(s.contains("below the buckling load"), "{s}");
}

/// The outputs of a sweep over `prestress.buckling_fraction`: each prestressed record
/// carries the resultants it was solved with (on SS-immovable edges the solved state is
/// the held expansion, N11 = N22 = −E α h ΔT/(1 − ν), N12 = 0, uniform: within 1e-9 at
/// every Gauss point, and in every element of the VTU's cell data); `modes_<index>.vtu`
/// carries the lowest buckling mode, sin(πx/a) sin(πy/a) at the nodes (the mode of the
/// uniform state is the sine product there: observed 6e-14 of its largest value,
/// asserted 1e-9) with no in-plane motion; `stability.svg` is the stability diagram and `results.csv` has the ranges.
#[test]
fn outputs_carry_the_resultants_the_buckling_mode_and_the_stability_diagram() {
    let src = format!(
        "{CASE}delta_t = 1.0\n[sweep]\n\"prestress.buckling_fraction\" = [0.0, 0.5, 0.9]\n"
    );
    let out = run_case(&Case::from_toml_str(&src).unwrap(), &opts()).unwrap();
    assert!(out.points[0].prestress_resultants.is_none());
    let dtcr = out.points[1].delta_t_cr.unwrap();
    for (p, f) in out.points.iter().zip([0.0, 0.5, 0.9]).skip(1) {
        let r = p.prestress_resultants.as_ref().unwrap();
        let held = -1.0e7 * 1.2e-5 * 0.1 * f * dtcr / 0.7;
        for range in [r.n11, r.n22] {
            assert!(
                rel(range[0], held) < 1e-9 && rel(range[1], held) < 1e-9,
                "{range:?}"
            );
        }
        assert!(r.n12[0].abs() < 1e-9 * held.abs() && r.n12[1].abs() < 1e-9 * held.abs());
        assert_eq!(r.elements.len(), 64);
        assert!(r.elements.iter().all(|e| rel(e[0], held) < 1e-9));
    }
    let dir = std::env::temp_dir().join(format!("aeroshell-prestress-out-{}", std::process::id()));
    let files = aeroshell_sweep::write_outputs(&out, &dir, true, true).unwrap();
    assert!(files.contains(&dir.join("stability.svg")));
    let svg = std::fs::read_to_string(dir.join("stability.svg")).unwrap();
    assert!(
        svg.starts_with("<svg")
            && svg.contains("stability diagram")
            && svg.contains("flutter λ_cr")
    );
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    let head: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let row: Vec<&str> = csv.lines().nth(2).unwrap().split(',').collect();
    let col = head.iter().position(|c| *c == "n22_min").unwrap();
    let held = -1.0e7 * 1.2e-5 * 0.1 * 0.5 * dtcr / 0.7;
    assert!(rel(row[col].parse().unwrap(), held) < 1e-9);
    let vtu = std::fs::read(dir.join("modes_1.vtu")).unwrap();
    let vtk = vtkio::Vtk::parse_xml(&vtu[..]).unwrap();
    let vtkio::model::DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
        panic!("not an unstructured grid");
    };
    let vtkio::model::Piece::Inline(piece) = &pieces[0] else {
        panic!("piece not inline");
    };
    let find = |attrs: &[vtkio::model::Attribute], name: &str| -> Vec<f64> {
        attrs
            .iter()
            .find_map(|a| match a {
                vtkio::model::Attribute::DataArray(d) if d.name == name => {
                    d.data.clone().cast_into()
                }
                _ => None,
            })
            .unwrap_or_else(|| panic!("{name} missing"))
    };
    for name in ["prestress_N11", "prestress_N22"] {
        let cells = find(&piece.data.cell, name);
        assert_eq!(cells.len(), 64);
        assert!(cells.iter().all(|&n| rel(n, held) < 1e-9), "{name}");
    }
    let points: Vec<f64> = piece.points.clone().cast_into().unwrap();
    let w = find(&piece.data.point, "buckling_1_w");
    let sign = w
        .iter()
        .copied()
        .fold(0.0, |a: f64, x| if x.abs() > a.abs() { x } else { a })
        .signum();
    let mut worst = 0.0f64;
    for (p, &wk) in points.chunks(3).zip(&w) {
        let want = sign * (PI * p[0] / 10.0).sin() * (PI * p[1] / 10.0).sin();
        worst = worst.max((wk - want).abs());
    }
    println!("buckling mode: largest nodal difference from sin sin {worst:.1e}");
    assert!(worst < 1e-9);
    for name in ["buckling_1_u", "buckling_1_v"] {
        assert!(
            find(&piece.data.point, name).iter().all(|x| x.abs() < 1e-9),
            "{name}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
