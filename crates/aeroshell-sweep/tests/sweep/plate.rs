//! A flow-angle sweep of a plate through the library API.

use super::support::{plate_flow_sweep, scratch};
use aeroshell_sweep::{Case, RunOptions, run_case, write_outputs};

#[test]
fn flow_angle_sweep_runs_in_order_and_writes_results() {
    let case = Case::from_toml_str(&plate_flow_sweep()).unwrap();
    let out = run_case(&case, &RunOptions::default()).unwrap();
    assert_eq!(out.points.len(), 3);
    for (i, (p, angle)) in out.points.iter().zip([0.0, 30.0, 60.0]).enumerate() {
        assert_eq!(p.index, i);
        assert_eq!(p.params.get("flow_angle_deg"), Some(angle));
        assert_eq!(p.status, "ok");
        let b = p.beta_cr.unwrap();
        assert!(b.is_finite() && b > 0.0, "{b}");
        assert_eq!(p.modes_used, Some(12));
        assert_eq!(p.boundary.x0, "simply_supported");
        assert_eq!(p.circumferential_model, None);
        assert_eq!(p.frequencies_rad_s.as_ref().unwrap().len(), 12);
    }
    // Flow-angle points share one structure: identical natural frequencies.
    assert_eq!(
        out.points[0].frequencies_rad_s,
        out.points[2].frequencies_rad_s
    );
    // β* and λ of an isotropic plate: λ = 12 (1 − ν²) β*.
    let p = &out.points[0];
    let ratio = p.lambda_cr.unwrap() / p.beta_star_cr.unwrap();
    assert!((ratio - 12.0 * 0.91).abs() < 1e-9, "{ratio}");
    assert!(out.critical.is_empty());

    let dir = scratch("plate-api");
    let files = write_outputs(&out, &dir, true, true).unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    let points = json["points"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    assert_eq!(points[1]["flow_angle_deg"], 30);
    assert!(points[2]["beta_cr"].as_f64().unwrap().is_finite());
    assert_eq!(json["case"]["modes"]["count"], 12);
    assert_eq!(json["critical"].as_array().unwrap().len(), 0);
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4);
    assert!(csv.starts_with("index,flow_angle_deg,status,beta_cr,"));
    for name in [
        "beta_star_cr.svg",
        "omega_star_cr.svg",
        "coalescence_0.svg",
        "modes_2.vtu",
    ] {
        assert!(files.contains(&dir.join(name)), "{name} not written");
    }
    let svg = std::fs::read_to_string(dir.join("coalescence_1.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("branch 6"));
    let vtu = std::fs::read(dir.join("modes_0.vtu")).unwrap();
    let vtk = vtkio::Vtk::parse_xml(&vtu[..]).unwrap();
    let vtkio::model::DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
        panic!("not an unstructured grid");
    };
    let vtkio::model::Piece::Inline(piece) = &pieces[0] else {
        panic!("piece not inline");
    };
    assert_eq!(piece.num_points(), 25);
    assert_eq!(piece.cells.types.len(), 16);
    let names: Vec<String> = piece
        .data
        .point
        .iter()
        .map(|a| match a {
            vtkio::model::Attribute::DataArray(d) => d.name.clone(),
            vtkio::model::Attribute::Field { name, .. } => name.clone(),
        })
        .collect();
    for n in [
        "mode_1_w",
        "mode_4_w",
        "flutter_re_w",
        "flutter_im_w",
        "flutter_re_u",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} missing from {names:?}");
    }
}

/// The β*_cr plot of a one-key sweep draws β*_g beside the onset β*_cr where they differ
/// (the clamped [0] plate of the seed's Fig. 1 at the default g = 0.01: its hump of modes
/// 3–4 at β* ≈ 104 is passed, β_cr is the strong onset at ≈ 288, β_g just above it); at
/// g = 0 β_g is the first onset and the plot has one curve.
#[test]
fn curve_plots_add_beta_g_where_it_differs() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/fig01_unidirectional_theta_clamped.toml"
    );
    let src = std::fs::read_to_string(path).unwrap();
    let src = src
        .lines()
        .map(|l| match l.starts_with("theta_deg = ") {
            true => "theta_deg = [0, 15]",
            false => l,
        })
        .collect::<Vec<_>>()
        .join("\n");
    let out = run_case(&Case::from_toml_str(&src).unwrap(), &RunOptions::default()).unwrap();
    let p = &out.points[0];
    let hump = &p.humps.as_ref().unwrap()[0];
    assert_eq!(hump.modes, [3, 4], "{p:?}");
    assert!(hump.peak_g.unwrap() < 0.01);
    assert!(
        p.beta_star_cr.unwrap() > 2.0 * hump.beta_star_onset,
        "{p:?}"
    );
    assert!(p.beta_star_g.unwrap() > p.beta_star_cr.unwrap());
    let dir = scratch("plate-beta-g-curve");
    write_outputs(&out, &dir, true, false).unwrap();
    let svg = std::fs::read_to_string(dir.join("beta_star_cr.svg")).unwrap();
    assert!(svg.contains("required damping reaches g"));

    let src = format!("{src}\n[flutter]\nstructural_damping_g = 0.0\n");
    let out = run_case(&Case::from_toml_str(&src).unwrap(), &RunOptions::default()).unwrap();
    let p = &out.points[0];
    assert_eq!(p.beta_star_g, p.beta_star_cr);
    assert!(
        p.beta_star_cr.unwrap() < 1.1 * hump.beta_star_onset,
        "{p:?}"
    );
    let dir = scratch("plate-no-beta-g-curve");
    write_outputs(&out, &dir, true, false).unwrap();
    let svg = std::fs::read_to_string(dir.join("beta_star_cr.svg")).unwrap();
    assert!(!svg.contains("required damping reaches g"));
}

/// A simply supported T300 [45/−45]s square plate (a = 0.3, h = 0.002), default mesh.
const T300_PLATE: &str = r#"
title = "T300 [45/-45]s square plate"
[materials.t300]
e1 = 181.0e9
e2 = 10.3e9
g12 = 7.17e9
nu12 = 0.28
rho = 1600.0
[laminate]
material = "t300"
layup = "[45/-45]s"
thickness = 0.002
[geometry]
kind = "plate"
length = 0.3
width = 0.3
[boundary]
edges = "simply_supported"
[aero]
"#;

/// A hump (peak g below the structural g) that opens before β_cr is listed in `humps` and
/// `coalescences` but does not name the pair: `coalescing_modes` is β_cr's own (a T300
/// [45/−45]s square plate on 12 × 12: modes 6–7 couple weakly from β* ≈ 34 to 320 with
/// a peak g of 5.1e-3, β_cr is modes 1–2 at β* ≈ 223). That peak lies within a factor 2
/// of g = 0.01, so the point warns that its boundary depends on the chosen g.
#[test]
fn coalescing_modes_are_those_of_beta_cr_not_of_an_earlier_hump() {
    let src = format!("{T300_PLATE}[mesh]\nnx = 12\nny = 12\n");
    let out = run_case(&Case::from_toml_str(&src).unwrap(), &RunOptions::default()).unwrap();
    let p = &out.points[0];
    let all = p.coalescences.as_ref().unwrap();
    let beta = p.beta_cr.unwrap();
    let first = &all[0];
    assert!(
        first.beta_onset < beta && first.peak_g.unwrap() < 0.01,
        "{all:?}"
    );
    // The hump's peak is over its part below β_g; the interval's over the whole search.
    let hump = &p.humps.as_ref().unwrap()[0];
    assert_eq!(
        (hump.modes, hump.beta_onset),
        (first.modes, first.beta_onset)
    );
    assert!(hump.peak_g <= first.peak_g && hump.beta_peak <= p.beta_g.unwrap());
    let critical = all.iter().find(|c| c.beta_onset == beta).unwrap();
    assert_ne!(first.modes, critical.modes);
    assert_eq!(p.coalescing_modes, Some(critical.modes), "{all:?}");
    assert_eq!(p.coalescing_modes, Some([1, 2]));
    assert!(hump.peak_g.unwrap() >= 0.005, "{hump:?}");
    assert_eq!(p.warnings.len(), 1, "{:?}", p.warnings);
    assert!(p.warnings[0].contains("modes 6-7"), "{:?}", p.warnings);
}

/// The mesh-convergence check judges β_g. A T300 [45/−45]s square plate on its default
/// 8 × 8 mesh has a hump of modes 6–7 at β* 44.7 (on finer meshes it opens elsewhere or
/// not at all) and β_cr, β_g at the strong modes 1–2, β* ≈ 223.4: the hump sets nothing
/// off, and β_g is confirmed by one refinement (12 × 12) within 0.5 %, and within 0.5 %
/// of a 24 × 24 solution; `converge = false` keeps the default mesh's value, a given mesh
/// is not checked, and the [0/90]s plate is confirmed likewise.
#[test]
fn beta_g_is_confirmed_on_a_finer_mesh() {
    let base = T300_PLATE;
    let run = |extra: &str| {
        let src = format!("{base}{extra}");
        let out = run_case(&Case::from_toml_str(&src).unwrap(), &RunOptions::default()).unwrap();
        out.points[0].clone()
    };
    let b = |s: &aeroshell_sweep::record::MeshStepRecord| s.beta_g.unwrap();
    let checked = run("");
    let history = checked.mesh_history.clone().unwrap();
    let meshes: Vec<(usize, usize)> = history.iter().map(|s| (s.nx, s.ny)).collect();
    assert_eq!(meshes, [(8, 8), (12, 12)], "{history:?}");
    assert_eq!(checked.mesh_converged, Some(true));
    assert_eq!((checked.mesh_nx, checked.mesh_ny), (12, 12));
    assert_eq!(checked.beta_g, history[1].beta_g);
    assert!((b(&history[1]) / b(&history[0]) - 1.0).abs() <= 5e-3);
    assert_eq!(checked.coalescing_modes, Some([1, 2]));

    let plain = run("[mesh]\nconverge = false\n");
    assert_eq!(plain.mesh_history, None);
    assert_eq!((plain.mesh_nx, plain.mesh_ny), (8, 8));
    assert_eq!(plain.beta_g, history[0].beta_g);
    assert!(!plain.humps.as_ref().unwrap().is_empty(), "{plain:?}");

    let fine = run("[mesh]\nnx = 24\nny = 24\n");
    assert_eq!(fine.mesh_history, None, "a given mesh is not checked");
    let rel = checked.beta_g.unwrap() / fine.beta_g.unwrap() - 1.0;
    assert!(rel.abs() <= 5e-3, "{rel}");

    let src = base.replace("[45/-45]s", "[0/90]s");
    let cross = run_case(&Case::from_toml_str(&src).unwrap(), &RunOptions::default()).unwrap();
    let p = &cross.points[0];
    let history = p.mesh_history.clone().unwrap();
    let meshes: Vec<(usize, usize)> = history.iter().map(|s| (s.nx, s.ny)).collect();
    assert_eq!(meshes, [(8, 8), (12, 12)], "{history:?}");
    assert_eq!(p.mesh_converged, Some(true));
    assert!((b(&history[1]) / b(&history[0]) - 1.0).abs() <= 5e-3);
}

/// A fixed `modes.count` runs no mode-count loop: `mode_count_converged` is null (the
/// fixture plate has 12 modes); left to the solver, the loop's verdict is reported.
#[test]
fn a_fixed_mode_count_reports_no_convergence_verdict() {
    let fixed = run_case(
        &Case::from_toml_str(&super::support::plate("")).unwrap(),
        &RunOptions::default(),
    )
    .unwrap();
    assert_eq!(fixed.points[0].mode_count_converged, None);
    let free = super::support::plate("").replace("count = 12", "");
    let free = run_case(&Case::from_toml_str(&free).unwrap(), &RunOptions::default()).unwrap();
    assert_eq!(free.points[0].mode_count_converged, Some(true));
}

/// One convergence driver: the case runner's point and the core's
/// `Model::flutter_converged` on the case's model give the same β_g, β_cr, mesh history
/// and verdict, bit for bit (the T300 [45/−45]s plate, whose β_g is confirmed on 12 × 12,
/// and a 60° [0/90/0] T300 cone strip at n = 2, refined around the circumference).
#[test]
fn the_case_runner_and_the_core_study_agree() {
    use aeroshell::study::StudyOptions;
    let cone =
        super::support::t300_cone(60.0, "x0 = \"clamped\"\nx1 = \"simply_supported\"", 2, "");
    for src in [T300_PLATE.to_string(), cone] {
        let case = Case::from_toml_str(&src).unwrap();
        let out = run_case(&case, &RunOptions::default()).unwrap();
        let p = &out.points[0];
        let point = aeroshell_sweep::plan(&case).unwrap().remove(0).case;
        let c = aeroshell_sweep::model::build(&point).unwrap();
        let model = aeroshell::Model::new(c.geometry, c.laminate, c.boundary, c.model).unwrap();
        let (r, verdict) = model
            .flutter_converged(&c.flow, &c.flutter, &StudyOptions::default())
            .unwrap();
        let v = verdict.expect("a studied point");
        assert_eq!(r.beta_g, p.beta_g);
        assert_eq!(r.beta_cr, p.beta_cr);
        assert_eq!(Some(v.converged), p.mesh_converged);
        let runner: Vec<_> = p
            .mesh_history
            .as_ref()
            .unwrap()
            .iter()
            .map(|s| (s.nx, s.ny, s.beta_g, s.beta_cr))
            .collect();
        let core: Vec<_> = v
            .history
            .iter()
            .map(|s| (s.nx, s.ny, s.beta_g, s.beta_cr))
            .collect();
        assert_eq!(runner, core);
    }
}
