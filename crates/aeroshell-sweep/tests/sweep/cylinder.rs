//! Shells of revolution: `minimize` over n, and a failing point inside a sweep.

use super::support::{cylinder, first_point, t300_cone};
use aeroshell_sweep::{Case, RunOptions, run_case};

#[test]
fn minimize_picks_the_argmin_over_n() {
    let src = cylinder(
        "",
        "n = [11, 12, 13]\nminimize = [\"beta_cr\", \"frequency_1\"]",
    );
    let out = run_case(&Case::from_toml_str(&src).unwrap(), &RunOptions::default()).unwrap();
    assert_eq!(out.points.len(), 3);
    assert_eq!(out.critical.len(), 2);
    for (c, q) in out.critical.iter().zip(["beta_cr", "frequency_1"]) {
        assert_eq!((c.quantity.as_str(), c.over.as_str()), (q, "n"));
        let (best, min) = out
            .points
            .iter()
            .map(|p| (p.index, p.quantity(q).unwrap()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert_eq!(c.index, Some(best), "{q}");
        assert_eq!(c.minimum, Some(min));
        let n = c.value.as_ref().unwrap();
        assert_eq!(n.value, [11.0, 12.0, 13.0][best]);
        assert!(n.integer);
        assert_eq!(c.points, [0, 1, 2]);
    }
    for p in &out.points {
        assert_eq!(p.status, "ok");
        assert_eq!(p.circumferential_model.as_deref(), Some("symmetric_strip"));
        assert_eq!(
            (p.boundary.x1.as_str(), p.boundary.y0.as_str()),
            ("simply_supported", "symmetry")
        );
        // ω_1 is the lowest elastic mode: the axial translation (free u) is left out.
        assert!(p.quantity("frequency_1").unwrap() > 0.0);
        assert!(p.beta_star_cr.unwrap() > 0.0);
    }
    let json = serde_json::to_value(&out).unwrap();
    assert_eq!(json["critical"][0]["over"], "n");
    assert_eq!(json["points"][2]["n"], 13);
}

#[test]
fn a_failing_point_reports_its_error_and_the_sweep_goes_on() {
    // A periodic (cyclic) mesh needs ny >= 2: the core rejects ny = 1 for that point only.
    let src = cylinder(
        "n = 4\ncircumferential_model = \"cyclic_strip\"",
        "\"mesh.ny\" = [1, 2]",
    );
    let out = run_case(&Case::from_toml_str(&src).unwrap(), &RunOptions::default()).unwrap();
    let (bad, good) = (&out.points[0], &out.points[1]);
    assert!(bad.status.contains("mesh.ny"), "{}", bad.status);
    assert_eq!(
        (bad.beta_cr, bad.lambda_cr, bad.frequencies_rad_s.as_ref()),
        (None, None, None)
    );
    assert_eq!(good.status, "ok");
    assert_eq!(good.circumferential_model.as_deref(), Some("cyclic_strip"));
    assert_eq!(good.boundary.y1, "periodic");
}

/// A hump is not chased: a simply supported 20° aluminium cone at n = 3 has a weak pair
/// (modes 20–21, growth 2.6e-4 of its frequency past onset) that opens 45 % below the
/// boundary on the default 20 × 4 strip and moves with the mesh; at the default g = 0.01
/// it is a hump, and β_g, checked around the circumference (the pair's modes are not pure
/// harmonics of 3 on the default strip), is within 0.5 % of a 90 × 10 strip's.
#[test]
fn a_strip_hump_is_not_chased() {
    let cone = |mesh: &str| {
        format!(
            r#"
title = "20 deg aluminium cone, n = 3"
[materials.alu]
e1 = 70.0e9
e2 = 70.0e9
g12 = 26.923076923e9
nu12 = 0.3
rho = 2700.0
[laminate]
material = "alu"
layup = "[0]"
thickness = 0.0015
[geometry]
kind = "cone"
length = 0.8
radius = 0.3
semi_vertex_deg = 20.0
[boundary]
edges = "simply_supported"
[aero]
[shell]
n = 3
{mesh}
"#
        )
    };
    let run = |src: String| first_point(&src);
    let checked = run(cone(""));
    let history = checked.mesh_history.clone().unwrap();
    assert_eq!((history[0].nx, history[0].ny), (20, 4), "{history:?}");
    assert_eq!(checked.mesh_converged, Some(true), "{history:?}");
    let plain = run(cone("[mesh]\nconverge = false\n"));
    let humps = plain.humps.as_ref().unwrap();
    assert!(
        humps.iter().all(|h| h.peak_g.unwrap() < 0.01) && !humps.is_empty(),
        "{humps:?}"
    );
    assert!(
        humps[0].beta_onset < 0.7 * plain.beta_g.unwrap(),
        "{humps:?}"
    );
    let fine = run(cone("[mesh]\nnx = 90\nny = 10\n"));
    assert_eq!(fine.mesh_history, None);
    let (b, f) = (checked.beta_g.unwrap(), fine.beta_g.unwrap());
    assert!((b / f - 1.0).abs() <= 5e-3, "{b} vs {f}");
}

/// The mesh check in the circumferential mesh: a 60° [0/90/0] T300 cone (clamped small
/// end, simply supported large end) at n = 2 has a strong β_cr (modes 3–4, 0.022) that
/// the generator check would leave, but on the default 2-element quarter strip a 14-wave
/// mode near-degenerate with the 2-wave mode 2 leaks into it (harmonic-2 share 0.985,
/// frequencies right to 5 digits): β_cr 3 % low. The check refines ny (4, 6, 10) with nx
/// and settles within 0.5 % of a 16-element strip (8 elements on the quarter wave) with
/// 40 elements along the generator; the cyclic strip (no symmetry imposed, every
/// harmonic of 2 on one full wave) agrees.
#[test]
fn an_aliased_strip_mode_is_checked_around_the_circumference() {
    let cone = |extra: &str| {
        t300_cone(
            60.0,
            "x0 = \"clamped\"\nx1 = \"simply_supported\"",
            2,
            extra,
        )
    };
    let run = |src: String| first_point(&src);
    let checked = run(cone(""));
    let history = checked.mesh_history.clone().unwrap();
    let meshes: Vec<_> = history.iter().map(|s| (s.nx, s.ny)).collect();
    // Refined along the generator (every point is confirmed there) and around it.
    assert_eq!(meshes, [(20, 4), (30, 6), (45, 10)], "{history:?}");
    assert_eq!(checked.mesh_converged, Some(true), "{history:?}");
    assert!(
        checked.circumferential_purity.unwrap() > 0.9999,
        "{checked:?}"
    );
    let fine = run(cone("[mesh]\nnx = 40\nny = 16\n"));
    assert_eq!(fine.mesh_history, None);
    assert_eq!(fine.mode_count_converged, Some(true));
    let cyclic = run(cone(
        "circumferential_model = \"cyclic_strip\"\n[mesh]\nnx = 20\nny = 16\n",
    ));
    let (b, f, c) = (
        checked.beta_cr.unwrap(),
        fine.beta_cr.unwrap(),
        cyclic.beta_cr.unwrap(),
    );
    assert!((b / f - 1.0).abs() <= 5e-3, "{b} vs {f}");
    assert!((c / f - 1.0).abs() <= 5e-3, "cyclic {c} vs {f}");
    let default = history[0].beta_cr.unwrap();
    assert!(default < 0.98 * f, "{default} vs {f}");
}

/// A simply supported 15° [0/90/0] T300 cone at n = 5: on every mesh a weak pair opens
/// below the boundary (a hump at g = 0.01); β_g, confirmed on a finer strip, is within
/// 0.5 % of a 90 × 12 strip's on the default mesh already.
#[test]
fn a_cone_with_a_hump_converges_on_beta_g() {
    let cone = |extra: &str| t300_cone(15.0, "edges = \"simply_supported\"", 5, extra);
    let run = |src: String| first_point(&src);
    let checked = run(cone(""));
    let history = checked.mesh_history.clone().unwrap();
    assert_eq!((history[0].nx, history[0].ny), (20, 4), "{history:?}");
    assert_eq!(checked.mesh_converged, Some(true), "{history:?}");
    assert_eq!(checked.mode_count_converged, Some(true), "{checked:?}");
    let fine = run(cone("[mesh]\nnx = 90\nny = 12\n"));
    assert_eq!(fine.mesh_history, None);
    let (b, f) = (checked.beta_g.unwrap(), fine.beta_g.unwrap());
    assert!((b / f - 1.0).abs() <= 5e-3, "{b} vs {f}");
    let default = history[0].beta_g.unwrap();
    assert!((default / f - 1.0).abs() <= 5e-3, "{default} vs {f}");
}
