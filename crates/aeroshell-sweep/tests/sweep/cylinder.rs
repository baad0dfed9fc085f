//! Shells of revolution: `minimize` over n, and a failing point inside a sweep.

use super::support::{cylinder, first_point, t300_cone};
use aeroshell_sweep::{Case, RunOptions, run_case};

#[test]
fn minimize_picks_the_argmin_over_n() {
    let src = cylinder(
        "circumferential_model = \"symmetric_strip\"",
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
circumferential_model = "symmetric_strip"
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
            &extra.replace("{model}", "circumferential_model = \"symmetric_strip\""),
        )
    };
    let run = |src: String| first_point(&src);
    let checked = run(cone("{model}"));
    let history = checked.mesh_history.clone().unwrap();
    let meshes: Vec<_> = history.iter().map(|s| (s.nx, s.ny)).collect();
    // Refined along the generator (every point is confirmed there) and around it.
    assert_eq!(meshes, [(20, 4), (30, 6), (45, 10)], "{history:?}");
    assert_eq!(checked.mesh_converged, Some(true), "{history:?}");
    assert!(
        checked.circumferential_purity.unwrap() > 0.9999,
        "{checked:?}"
    );
    let fine = run(cone("{model}\n[mesh]\nnx = 40\nny = 16\n"));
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
    let cone = |extra: &str| {
        let strip = "circumferential_model = \"symmetric_strip\"";
        t300_cone(
            15.0,
            "edges = \"simply_supported\"",
            5,
            &format!("{strip}\n{extra}"),
        )
    };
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

/// The default model of a shell is the ring (`harmonic`): an n-scan through the runner on
/// one element row (6 × 1), every point `periodic` around, with the frequencies and β_cr
/// of the symmetric strip's n-wave family within the strip's circumferential
/// discretisation (an isotropic wall: both exact in kind), and the same minima over n.
#[test]
fn a_ring_n_scan_agrees_with_the_symmetric_strip() {
    let scan = "n = [11, 12, 13]\nminimize = [\"beta_cr\", \"frequency_1\"]";
    let run = |shell: &str| {
        run_case(
            &Case::from_toml_str(&cylinder(shell, scan)).unwrap(),
            &RunOptions::default(),
        )
        .unwrap()
    };
    let ring = run("");
    let strip = run("circumferential_model = \"symmetric_strip\"");
    for (r, s) in ring.points.iter().zip(&strip.points) {
        assert_eq!(r.status, "ok");
        assert_eq!(r.circumferential_model.as_deref(), Some("harmonic"));
        assert_eq!((r.mesh_nx, r.mesh_ny), (6, 1));
        assert_eq!(
            (r.boundary.y0.as_str(), r.boundary.y1.as_str()),
            ("periodic", "periodic")
        );
        assert_eq!(r.circumferential_purity, None);
        assert!(r.dofs.unwrap() < s.dofs.unwrap());
        let (fr, fs) = (
            r.frequencies_rad_s.as_ref().unwrap(),
            s.frequencies_rad_s.as_ref().unwrap(),
        );
        for (a, b) in fr.iter().zip(fs).take(6) {
            assert!((a / b - 1.0).abs() < 1e-3, "{a} vs {b}");
        }
        assert_eq!(r.coalescing_modes, s.coalescing_modes);
        let (a, b) = (r.beta_cr.unwrap(), s.beta_cr.unwrap());
        assert!((a / b - 1.0).abs() < 1e-3, "{a} vs {b}");
    }
    for (r, s) in ring.critical.iter().zip(&strip.critical) {
        assert_eq!(
            (r.quantity.as_str(), r.index),
            (s.quantity.as_str(), s.index)
        );
    }
    assert_eq!(ring.critical[0].index, Some(1), "beta_cr least at n = 12");
}

/// The mesh check of a ring refines the generator only (ny stays 1): the 15° [0/90/0]
/// T300 cone at n = 5 of `a_cone_with_a_hump_converges_on_beta_g` settles on 20, 30, 45
/// ring elements within 0.5 % of a 60-element ring and of a 90 × 12 symmetric strip.
#[test]
fn a_ring_mesh_check_refines_along_the_generator_only() {
    let cone = |extra: &str| t300_cone(15.0, "edges = \"simply_supported\"", 5, extra);
    let checked = first_point(&cone(""));
    let history = checked.mesh_history.clone().unwrap();
    assert!(history.len() >= 2, "{history:?}");
    for (k, s) in history.iter().enumerate() {
        assert_eq!((s.nx, s.ny), ([20, 30, 45, 68][k], 1), "{history:?}");
    }
    assert_eq!(checked.mesh_converged, Some(true), "{history:?}");
    assert_eq!(
        (checked.mesh_nx, checked.mesh_ny),
        (history.last().unwrap().nx, 1)
    );
    let fine = first_point(&cone("[mesh]\nnx = 60\n"));
    let strip = first_point(&cone(
        "circumferential_model = \"symmetric_strip\"\n[mesh]\nnx = 90\nny = 12\n",
    ));
    let b = checked.beta_g.unwrap();
    for other in [fine.beta_g.unwrap(), strip.beta_g.unwrap()] {
        assert!((b / other - 1.0).abs() <= 5e-3, "{b} vs {other}");
    }
}

/// Flow at an angle to the generator of a mirror-symmetric wall: `harmonic` (one standing
/// family there) is solved as `harmonic_pair` at every flow angle of the case, and says
/// so; along the generator the pair (a mode and its rotation, twice the modes) has the
/// standing family's β_g.
#[test]
fn flow_at_an_angle_on_a_mirror_symmetric_ring_is_the_pair() {
    let cone = |modes: usize, sweep: &str| {
        t300_cone(
            15.0,
            "edges = \"simply_supported\"",
            5,
            &format!("[mesh]\nnx = 12\nconverge = false\n[modes]\ncount = {modes}\n{sweep}"),
        )
    };
    let run = |src: String| {
        run_case(&Case::from_toml_str(&src).unwrap(), &RunOptions::default())
            .unwrap()
            .points
    };
    let pair = run(cone(24, "[sweep]\nflow_angle_deg = [0, 30]"));
    for p in &pair {
        assert_eq!(p.status, "ok");
        assert_eq!(p.circumferential_model.as_deref(), Some("harmonic_pair"));
        assert!(p.beta_g.is_some_and(|b| b.is_finite() && b > 0.0));
    }
    let standing = &run(cone(12, ""))[0];
    assert_eq!(standing.circumferential_model.as_deref(), Some("harmonic"));
    let f = standing.frequencies_rad_s.as_ref().unwrap();
    let fp = pair[0].frequencies_rad_s.as_ref().unwrap();
    for (k, w) in f.iter().enumerate().take(6) {
        for w2 in &fp[2 * k..2 * k + 2] {
            assert!((w2 / w - 1.0).abs() < 1e-9, "{w2} vs {w}");
        }
    }
    let (a, b) = (pair[0].beta_g.unwrap(), standing.beta_g.unwrap());
    assert!((a / b - 1.0).abs() < 1e-6, "{a} vs {b}");
}

/// An angle-ply wall (the seed's Fig. 7 cylinder at n = 17): `harmonic` is the exact pair
/// of helical families, a travelling wave complex from β = 0⁺ whose β_g is an order of
/// magnitude below the coalescence of the one standing family (`harmonic_standing`, the
/// seed's standing-wave assumption).
#[test]
fn an_angle_ply_ring_shows_the_travelling_wave() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/fig07_cylinder_quasi_iso_nscan.toml"
    );
    let base = std::fs::read_to_string(path).unwrap();
    // The case without its n-scan and [expected], at n = 17 on its default mesh.
    let head = &base[..base.find("[sweep]").unwrap()];
    let at = |model: &str| {
        let src: String = head
            .lines()
            .filter(|l| !l.starts_with("circumferential_model"))
            .map(|l| match l {
                "[shell]" => format!("[shell]\nn = 17\ncircumferential_model = \"{model}\"\n"),
                _ => format!("{l}\n"),
            })
            .collect();
        first_point(&format!("{src}[mesh]\nconverge = false\n"))
    };
    let exact = at("harmonic");
    let standing = at("harmonic_standing");
    assert_eq!(exact.circumferential_model.as_deref(), Some("harmonic"));
    assert_eq!(exact.beta_cr, exact.beta_g);
    assert!(
        exact
            .warnings
            .iter()
            .any(|w| w.contains("complex from beta = 0+")),
        "{exact:?}"
    );
    assert!(standing.warnings.is_empty(), "{standing:?}");
    let (e, s) = (exact.beta_g.unwrap(), standing.beta_g.unwrap());
    assert!(e < 0.2 * s, "{e} vs {s}");
}

/// A fibre-angle sweep on the default ring with a modal damping ratio: at θ = 0 the
/// [0/0/0/90]s wall is mirror-symmetric (one standing family, a coalescence), at θ = 45°
/// the [0/±45/90]s wall carries the helical pair (a travelling wave from β = 0⁺); with
/// ζ = 0.005 both report the damped boundary, which the travelling wave's damping lifts
/// off β = 0.
#[test]
fn a_ring_theta_sweep_with_modal_damping() {
    let src = r#"
title = "graphite-epoxy [0/±θ/90]s cylinder, n = 12"
[materials.ge]
e1 = 20.0e6
e2 = 1.4e6
g12 = 0.8e6
nu12 = 0.3
rho = 0.148e-3
[laminate]
material = "ge"
layup = "[0/±θ/90]s"
thickness = 0.04
[geometry]
kind = "cylinder"
length = 40.0
radius = 20.0
[boundary]
edges = "simply_supported"
[mesh]
nx = 12
[modes]
damping_ratio = 0.005
[aero]
[shell]
n = 12
[sweep]
theta_deg = [0, 45]
"#;
    let out = run_case(&Case::from_toml_str(src).unwrap(), &RunOptions::default()).unwrap();
    let (cross, angle) = (&out.points[0], &out.points[1]);
    for p in [cross, angle] {
        assert_eq!(p.status, "ok");
        assert_eq!(p.circumferential_model.as_deref(), Some("harmonic"));
        assert_eq!(p.mesh_ny, 1);
        let d = p.damped.as_ref().unwrap();
        assert!(d.beta.is_some_and(|b| b.is_finite() && b > 0.0), "{p:?}");
        assert_eq!(p.beta_cr, d.beta);
    }
    // One family at θ = 0: distinct frequencies; the pair at 45°: each twice.
    let f = cross.frequencies_rad_s.as_ref().unwrap();
    assert!(f[1] > f[0] * (1.0 + 1e-6));
    let f = angle.frequencies_rad_s.as_ref().unwrap();
    assert!((f[1] / f[0] - 1.0).abs() < 1e-9);
    assert!(angle.undamped_beta_cr.unwrap() < 0.5 * cross.undamped_beta_cr.unwrap());
}
