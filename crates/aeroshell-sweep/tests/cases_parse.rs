//! Every `cases/*.toml` (one per example of the seed paper, and the prestress cases beyond it;
//! see `cases/README.md`) parses, validates and expands to the number of points its sweep
//! promises. No analysis is run.

use aeroshell_sweep::{Case, load_case, plan};
use std::path::{Path, PathBuf};

/// Each case file and the number of points its sweep expands to.
const CASES: [(&str, usize); 32] = [
    ("table2_boron_clamped_0090_2s.toml", 1),
    ("table2_boron_clamped_0090.toml", 1),
    ("fig01_unidirectional_theta_ss.toml", 13),
    ("fig01_unidirectional_theta_clamped.toml", 13),
    ("fig02_angleply_theta_clamped.toml", 7),
    ("fig03_pm45_flow_angle.toml", 10),
    ("fig04_0090_flow_angle.toml", 10),
    ("fig05_0090_flutter_modes.toml", 4),
    ("fig06_cylinder_isotropic_nscan.toml", 22),
    ("fig07_cylinder_quasi_iso_nscan.toml", 22),
    ("fig07_cylinder_quasi_iso_nscan_harmonic.toml", 22),
    ("fig08_cylinder_0pmtheta90_theta.toml", 10 * 25),
    ("fig09_cylinder_pmtheta2s_theta.toml", 10 * 25),
    ("fig10_cone_0pmtheta90_theta.toml", 10 * 13),
    ("fig11_cone_pmtheta2s_theta.toml", 10 * 13),
    ("fig12a_cylinder_theta20_nscan.toml", 25),
    ("fig12b_cylinder_theta20_n14_mode.toml", 1),
    ("table4_cone_isotropic_n4_7.toml", 4),
    ("fig13_cone_orthotropy.toml", 4 * 6),
    ("table5_cylindrical_panel_0090.toml", 1),
    ("table5_cylindrical_panel_pm45.toml", 1),
    ("table5_spherical_panel_0090.toml", 1),
    ("table5_spherical_panel_pm45.toml", 1),
    ("fig14_cylindrical_panel_0090_coalescence.toml", 1),
    ("fig15_cylindrical_panel_pm45_coalescence.toml", 1),
    ("fig16_spherical_panel_0090_coalescence.toml", 1),
    ("fig17_spherical_panel_pm45_coalescence.toml", 1),
    ("fig18_cylindrical_panel_flow_angle.toml", 5),
    ("fig19_spherical_panel_flow_angle.toml", 5),
    ("thermal_plate_ss_immovable.toml", 6),
    ("thermal_cylindrical_panel_0090s.toml", 5),
    ("thermal_cylinder_clamped.toml", 7),
];

/// The cases that carry `[expected]` (the seed's printed values: Tables 2, 4, Figs. 6–7;
/// Table 5's printed frequencies are inconsistent with its stated data, see the files),
/// and the prestress cases beyond the seed where a closed form or the reference Ritz
/// gives the value.
const WITH_EXPECTED: [&str; 7] = [
    "table2_boron_clamped_0090_2s.toml",
    "table2_boron_clamped_0090.toml",
    "fig06_cylinder_isotropic_nscan.toml",
    "fig07_cylinder_quasi_iso_nscan.toml",
    "table4_cone_isotropic_n4_7.toml",
    "thermal_plate_ss_immovable.toml",
    "thermal_cylinder_clamped.toml",
];

fn cases_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases")
}

/// The `*.toml` file names in `cases/`, sorted.
fn case_files() -> Vec<String> {
    let dir = cases_dir();
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|e| {
            e.expect("a directory entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .filter(|n| n.ends_with(".toml"))
        .collect();
    names.sort();
    names
}

fn load(name: &str) -> Case {
    let path = cases_dir().join(name);
    load_case(&path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn there_are_at_least_25_cases_and_each_is_listed() {
    let files = case_files();
    assert!(files.len() >= 25, "only {} case files", files.len());
    for f in &files {
        assert!(
            CASES.iter().any(|(n, _)| n == f),
            "{f} is not listed in CASES (add it with its point count)"
        );
    }
    for (n, _) in CASES {
        assert!(files.iter().any(|f| f == n), "{n} is listed but missing");
    }
}

#[test]
fn every_case_parses_validates_and_plans() {
    for (name, points) in CASES {
        let case = load(name);
        let planned = plan(&case).unwrap_or_else(|e| panic!("{name}: plan: {e}"));
        assert_eq!(planned.len(), points, "{name}: number of points");
        for (i, p) in planned.iter().enumerate() {
            assert_eq!(p.index, i, "{name}");
            assert!(p.case.sweep.is_none(), "{name}");
            p.case
                .laminate()
                .unwrap_or_else(|e| panic!("{name}, point {i}: {e}"));
        }
    }
}

#[test]
fn every_case_starts_with_its_description() {
    for (name, _) in CASES {
        let src = std::fs::read_to_string(cases_dir().join(name)).expect("readable");
        let head: Vec<&str> = src.lines().take_while(|l| l.starts_with('#')).collect();
        assert!(
            head.len() >= 5
                && (head[0].starts_with("# Seed ") || head[0].starts_with("# Beyond the seed")),
            "{name}: should open with `# Seed …` comment lines (what it reproduces, what the seed \
             reports, assumptions), or `# Beyond the seed …` (what it shows, its assumptions)"
        );
        assert!(!load(name).title.trim().is_empty(), "{name}: title");
    }
}

#[test]
fn expected_only_where_the_seed_prints_values() {
    for (name, _) in CASES {
        let case = load(name);
        assert_eq!(
            case.expected.is_some(),
            WITH_EXPECTED.contains(&name),
            "{name}: [expected] present = {}",
            case.expected.is_some()
        );
        if let Some(e) = &case.expected
            && e.n_min.is_some()
        {
            let sweep = case.sweep.as_ref().expect("n_min needs a sweep");
            assert!(!sweep.minimize.is_empty(), "{name}: n_min needs minimize");
            assert_eq!(sweep.minimize_over(), Some("n"), "{name}: minimised over n");
        }
    }
}

#[test]
fn minimize_sweeps_end_with_n() {
    for (name, _) in CASES {
        let case = load(name);
        if let Some(s) = &case.sweep
            && !s.minimize.is_empty()
        {
            assert_eq!(
                s.minimize_over(),
                Some("n"),
                "{name}: n must be the last swept key"
            );
        }
    }
}

#[test]
fn shells_use_the_model_cases_readme_gives() {
    use aeroshell_sweep::case::CircumferentialModel::{Harmonic, HarmonicStanding};
    for (name, model) in [
        ("fig06_cylinder_isotropic_nscan.toml", Harmonic),
        ("fig07_cylinder_quasi_iso_nscan.toml", HarmonicStanding),
        ("fig07_cylinder_quasi_iso_nscan_harmonic.toml", Harmonic),
        ("fig08_cylinder_0pmtheta90_theta.toml", HarmonicStanding),
        ("fig09_cylinder_pmtheta2s_theta.toml", HarmonicStanding),
        ("fig10_cone_0pmtheta90_theta.toml", HarmonicStanding),
        ("fig11_cone_pmtheta2s_theta.toml", HarmonicStanding),
        ("fig12a_cylinder_theta20_nscan.toml", HarmonicStanding),
        ("fig12b_cylinder_theta20_n14_mode.toml", HarmonicStanding),
        ("table4_cone_isotropic_n4_7.toml", Harmonic),
        ("fig13_cone_orthotropy.toml", Harmonic),
    ] {
        let case = load(name);
        assert_eq!(case.shell.circumferential_model, Some(model), "{name}");
        for p in plan(&case).expect("plans") {
            assert_eq!(p.case.circumferential_model(), model, "{name}");
        }
    }
}

#[test]
fn selected_sweeps_have_the_seeds_values() {
    let ns = |name: &str| -> Vec<f64> {
        plan(&load(name))
            .expect("plans")
            .iter()
            .map(|p| p.param("n").expect("n swept"))
            .collect()
    };
    let fig06 = ns("fig06_cylinder_isotropic_nscan.toml");
    assert_eq!((fig06[0], fig06[21]), (9.0, 30.0));
    assert_eq!(ns("table4_cone_isotropic_n4_7.toml"), [4.0, 5.0, 6.0, 7.0]);

    let case = load("fig06_cylinder_isotropic_nscan.toml");
    assert_eq!(case.expected.as_ref().and_then(|e| e.n_min), Some(16));
    assert_eq!(
        case.sweep.as_ref().map(|s| s.minimize.clone()),
        Some(vec!["beta_cr".into()])
    );
    let e = load("fig07_cylinder_quasi_iso_nscan.toml")
        .expected
        .expect("expected");
    assert_eq!(e.n_min, Some(17));
    let e = load("table4_cone_isotropic_n4_7.toml")
        .expected
        .expect("expected");
    assert_eq!(e.n_min, Some(5));

    let fig08 = load("fig08_cylinder_0pmtheta90_theta.toml");
    let min = &fig08.sweep.as_ref().expect("sweep").minimize;
    assert_eq!(
        min,
        &["beta_cr", "frequency_1", "frequency_2", "beta_star_g"]
    );
    let p = &plan(&fig08).expect("plans")[2 * 25];
    assert_eq!(
        (p.param("theta_deg"), p.param("n")),
        (Some(20.0), Some(6.0))
    );
    let angles: Vec<f64> = p
        .case
        .laminate()
        .expect("laminate")
        .plies()
        .iter()
        .map(|q| q.angle_deg)
        .collect();
    assert_eq!(angles, [0.0, 20.0, -20.0, 90.0, 90.0, -20.0, 20.0, 0.0]);

    let fig13 = plan(&load("fig13_cone_orthotropy.toml")).expect("plans");
    let keys: Vec<&str> = fig13[0].params.iter().map(|(k, _)| k.as_str()).collect();
    assert_eq!(keys, ["geometry.semi_vertex_deg", "materials.ortho.e2"]);
    let last = &fig13[23].case;
    assert_eq!(last.geometry.semi_vertex_deg, Some(20.0));
    assert_eq!(last.materials["ortho"].e2, last.materials["ortho"].e1);
    assert_eq!(last.shell.n, Some(5));

    let fig12b = load("fig12b_cylinder_theta20_n14_mode.toml");
    assert_eq!(fig12b.shell.n, Some(14));
}
