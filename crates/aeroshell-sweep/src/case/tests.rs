//! Parsing and validating whole case files.

use super::testing::{CONE, PLATE, drop_section, edit, with_sweep};
use super::*;

fn err(src: &str) -> String {
    Case::from_toml_str(src).unwrap_err().to_string()
}

#[test]
fn parses_the_case_format_example() {
    let c = Case::from_toml_str(PLATE).unwrap();
    assert_eq!(c.materials["boron_epoxy"].e1, 31.0e6);
    assert_eq!(c.laminate.layup.as_deref(), Some("[(0/90)2]s"));
    assert_eq!(c.laminate().unwrap().plies().len(), 8);
    assert_eq!(
        (c.geometry.kind, c.geometry.width),
        (GeometryKind::Plate, Some(10.0))
    );
    assert_eq!(
        c.boundary.edge(Edge::X0),
        Some(EdgeCondition::SimplySupported)
    );
    assert_eq!(c.boundary.edge(Edge::Y1), Some(EdgeCondition::Clamped));
    assert_eq!(
        (c.mesh.nx, c.modes.count, c.aero.mach),
        (Some(6), Some(20), Some(2.0))
    );
    assert_eq!(c.shell, ShellSpec::default());
    assert_eq!(c.expected.as_ref().unwrap().values["beta_star_cr"], 500.0);
    assert!(c.sweep.is_none());
}

#[test]
fn optional_sections_default() {
    let src = ["mesh", "modes", "shell", "expected"]
        .iter()
        .fold(PLATE.to_string(), |s, n| drop_section(&s, n));
    let src: String = edit(&src, "[aero]", "")
        .lines()
        .filter(|l| !l.starts_with("flow_angle_deg"))
        .map(|l| format!("{l}\n"))
        .collect();
    let c = Case::from_toml_str(&src).unwrap();
    assert_eq!((c.mesh, c.modes, c.shell, c.expected), Default::default());
    assert_eq!(c.aero.flow_angle_deg, 0.0);
}

#[test]
fn round_trips_through_toml() {
    for src in [PLATE, CONE] {
        let c = Case::from_toml_str(src).unwrap();
        let back = Case::from_toml_str(&toml::to_string(&c).unwrap()).unwrap();
        assert_eq!(back, c);
    }
}

#[test]
fn round_trips_through_json() {
    let c = Case::from_toml_str(CONE).unwrap();
    let back: Case = serde_json::from_str(&serde_json::to_string(&c).unwrap()).unwrap();
    assert_eq!(back, c);
}

#[test]
fn unknown_keys_name_the_key_and_line() {
    for (old, new, key) in [
        ("length", "lenght = 10.0", "lenght"),
        ("[aero]", "mahc = 2.0", "mahc"),
        ("title", "title = \"t\"\ncolour = 1", "colour"),
        ("e1", "e1 = 31.0e6\nE2 = 1.0", "E2"),
        ("[shell]", "n = 3\nmodel = \"full\"", "model"),
        ("[expected]", "beta_str_cr = 1.0", "beta_str_cr"),
    ] {
        let m = err(&edit(PLATE, old, new));
        assert!(
            m.contains(key) && m.contains("line") && m.contains("column"),
            "{m}"
        );
        assert!(matches!(
            Case::from_toml_str(&edit(PLATE, old, new)),
            Err(CaseError::Parse { .. })
        ));
    }
    let m = err(&with_sweep(PLATE, "thetadeg = [1]"));
    assert!(
        m.contains("unknown sweep key `thetadeg`") && m.contains("line"),
        "{m}"
    );
}

#[test]
fn wrong_types_name_the_key_and_line() {
    for (old, new, what) in [
        ("length", "length = \"ten\"", "length"),
        ("nx", "nx = 2.5", "nx"),
        ("nx", "nx = -1", "nx"),
        ("edges", "edges = \"clamp\"", "clamp"),
        ("kind", "kind = \"torus\"", "torus"),
        ("damping =", "damping = 1", "damping"),
    ] {
        let m = err(&edit(PLATE, old, new));
        assert!(m.contains(what) && m.contains("line"), "{m}");
    }
    let m = err(&with_sweep(PLATE, "theta_deg = [true]"));
    assert!(m.contains("expected a number") && m.contains("line"), "{m}");
    let m = err(&with_sweep(PLATE, "minimize = \"beta\""));
    assert!(
        m.contains("unknown quantity `beta`") && m.contains("line"),
        "{m}"
    );
    let m = err("title = ");
    assert!(m.contains("line 1"), "{m}");
}

#[test]
fn validation_messages() {
    for (old, new, msg) in [
        (
            "thickness",
            "thickness = -0.1",
            "laminate.thickness must be > 0, got -0.1",
        ),
        (
            "material =",
            "material = \"x\"",
            "laminate.material must be defined in [materials] (defined: boron_epoxy), got \"x\"",
        ),
        ("nx", "nx = 0", "mesh.nx must be >= 1, got 0"),
        (
            "length",
            "length = nan",
            "geometry.length must be finite, got NaN",
        ),
        (
            "e2",
            "e2 = inf",
            "materials.boron_epoxy.e2 must be finite, got inf",
        ),
        (
            "title",
            "title = \" \"",
            "title must be a non-empty string, got \"\"",
        ),
        (
            "mach",
            "mach = 0.9",
            "aero.mach must be > 1 (supersonic), got 0.9",
        ),
        (
            "[shell]",
            "n = 4",
            "shell.n must be absent for kind = \"plate\" (only cylinders and cones), got 4",
        ),
        (
            "width",
            "radius = 3.0",
            "geometry.width must be given for kind = \"plate\", got nothing",
        ),
        (
            "rel_tol",
            "rel_tol = 2.0",
            "expected.rel_tol must be in (0, 1), got 2",
        ),
    ] {
        assert_eq!(err(&edit(PLATE, old, new)), msg);
    }
    let m = err(&edit(PLATE, "nu12", "nu12 = 5.0"));
    assert!(
        m.starts_with("materials.boron_epoxy.nu12 must be such that nu12^2 < e1/e2"),
        "{m}"
    );
    assert!(matches!(
        Case::from_toml_str(&edit(PLATE, "nu12", "nu12 = 5.0")),
        Err(CaseError::Core(_))
    ));
    let m = err(&edit(PLATE, "layup", "layup = \"[0/90\""));
    assert!(m.contains("layup code \"[0/90\""), "{m}");
}

#[test]
fn cone_and_shell_rules() {
    let c = Case::from_toml_str(CONE).unwrap();
    assert_eq!(c.geometry.reference_length(), 8.0);
    let keys: Vec<&str> = c
        .sweep
        .as_ref()
        .unwrap()
        .axes
        .iter()
        .map(|a| a.key.as_str())
        .collect();
    assert_eq!(keys, ["theta_deg", "geometry.semi_vertex_deg", "n"]);
    assert_eq!(
        err(&edit(
            &edit(CONE, "semi_vertex_deg", "semi_vertex_deg = 95.0"),
            "\"geometry.semi_vertex_deg\"",
            ""
        )),
        "geometry.semi_vertex_deg must be in [0, 90), got 95"
    );
    assert_eq!(
        err(&edit(
            CONE,
            "\"geometry.semi_vertex_deg\"",
            "\"geometry.semi_vertex_deg\" = [5, 95]"
        )),
        "geometry.semi_vertex_deg must be in [0, 90), got 95"
    );
    assert_eq!(
        err(&edit(CONE, "length", "length = 20.0\nwidth = 3.0")),
        "geometry.width must be absent for kind = \"cone\", got 3"
    );
    assert_eq!(
        err(&edit(CONE, "edges", "edges = \"clamped\"\ny0 = \"free\"")),
        "boundary.y0 must be absent for kind = \"cone\" (it has only the ends x0, x1), got \"free\""
    );
    assert_eq!(
        err(&edit(CONE, "n =", "n = [0, 1]")),
        "shell.n must be >= 1, got 0"
    );
    assert_eq!(
        err(&edit(CONE, "radius", "")),
        "geometry.radius must be given for kind = \"cone\", got nothing"
    );
}

#[test]
fn sweep_rules() {
    assert_eq!(
        err(&edit(CONE, "theta_deg", "theta_deg = []")),
        "sweep.theta_deg must be a non-empty list, got []"
    );
    let m = err(&edit(CONE, "layup", "layup = \"[0/90]s\""));
    assert_eq!(
        m,
        "sweep.theta_deg must be used with a laminate.layup containing θ or theta, got laminate.layup = \"[0/90]s\""
    );
    let m = err(&edit(CONE, "n =", "n = \"12..9\""));
    assert!(
        m.starts_with("sweep.n must be a non-empty list or an inclusive integer range"),
        "{m}"
    );
    let m = err(&edit(CONE, "n =", "n = [9]\n\"shell.n\" = [3]"));
    assert_eq!(
        m,
        "sweep.\"shell.n\" must be a key not already swept (as sweep.n), got \"shell.n\""
    );
    let m = err(&edit(CONE, "theta_deg", "theta_deg = [1e400]"));
    assert!(m.contains("theta_deg") && m.contains("line"), "{m}");
}

#[test]
fn damping_rules() {
    let src = edit(PLATE, "damping =", "damping = true");
    let src = edit(&src, "velocity", "");
    assert_eq!(
        err(&src),
        "aero.velocity must be given when aero.damping = true and aero.mu is not, got nothing"
    );
    Case::from_toml_str(&edit(&src, "mach", "mu = 0.002")).unwrap();
    let src = edit(
        &edit(PLATE, "damping =", "damping = true"),
        "mach",
        "mach = 1.2",
    );
    assert!(err(&src).starts_with("aero.mach must be > √2"));
    let src = edit(
        &edit(PLATE, "curvature_correction", "curvature_correction = true"),
        "mach",
        "",
    );
    assert_eq!(
        err(&src),
        "aero.mach must be given when aero.curvature_correction = true, got nothing"
    );
}

#[test]
fn load_case_reports_io_and_path() {
    let e = load_case(Path::new("/nonexistent/case.toml")).unwrap_err();
    assert!(
        matches!(e, CaseError::Io { .. })
            && e.to_string()
                .starts_with("cannot read /nonexistent/case.toml"),
        "{e}"
    );
    let dir = std::env::temp_dir().join(format!("aeroshell-case-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("bad.toml");
    std::fs::write(&p, edit(PLATE, "length", "lenght = 1.0")).unwrap();
    let m = load_case(&p).unwrap_err().to_string();
    assert!(
        m.starts_with(&p.display().to_string()) && m.contains("lenght"),
        "{m}"
    );
    std::fs::write(&p, PLATE).unwrap();
    assert_eq!(load_case(&p).unwrap(), Case::from_toml_str(PLATE).unwrap());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn core_rules_name_the_case_key_value_and_rule() {
    for (old, new, msg) in [
        (
            "rho",
            "rho = 0.0",
            "materials.boron_epoxy.rho must be > 0, got 0",
        ),
        (
            "e1",
            "e1 = -31.0e6",
            "materials.boron_epoxy.e1 must be > 0, got -31000000",
        ),
        (
            "g12",
            "g12 = 0.0",
            "materials.boron_epoxy.g12 must be > 0, got 0",
        ),
        (
            "thickness",
            "thickness = 0.0",
            "laminate.thickness must be > 0, got 0",
        ),
        (
            "width",
            "width = -inf",
            "geometry.width must be finite, got -inf",
        ),
        (
            "flow_angle_deg",
            "flow_angle_deg = nan",
            "aero.flow_angle_deg must be finite, got NaN",
        ),
        ("ny", "ny = 0", "mesh.ny must be >= 1, got 0"),
    ] {
        assert_eq!(err(&edit(PLATE, old, new)), msg);
    }
    // ν12² ≥ E1/E2: swapping E1 and E2 of a strongly orthotropic ply with a large ν12.
    let swapped = edit(&edit(PLATE, "e1", "e1 = 2.7e6"), "e2", "e2 = 31.0e6");
    let m = err(&edit(&swapped, "nu12", "nu12 = 0.4"));
    assert!(
        m.starts_with("materials.boron_epoxy.nu12 must be such that nu12^2 < e1/e2 = 0.087097"),
        "{m}"
    );
    let m = err(&edit(PLATE, "layup", "layup = \"[0/45x]s\""));
    assert!(
        m.contains("layup code \"[0/45x]s\"") && m.contains("at character 6"),
        "{m}"
    );
    // A cone's n and semi-vertex angle outside a sweep.
    let cone = edit(&edit(CONE, "\"geometry.semi_vertex_deg\"", ""), "n =", "");
    assert_eq!(
        err(&edit(&cone, "[shell]", "n = 0")),
        "shell.n must be >= 1, got 0"
    );
    assert_eq!(
        err(&edit(&cone, "semi_vertex_deg", "semi_vertex_deg = 90.0")),
        "geometry.semi_vertex_deg must be in [0, 90), got 90"
    );
}

#[test]
fn swept_values_obey_the_case_rules() {
    for (sweep, msg) in [
        ("\"mesh.nx\" = [4, 0]", "mesh.nx must be >= 1, got 0"),
        ("\"mesh.ny\" = \"0..2\"", "mesh.ny must be >= 1, got 0"),
        (
            "flow_angle_deg = [0, nan]",
            "sweep.flow_angle_deg must be finite, got NaN",
        ),
        (
            "\"laminate.thickness\" = [0.1, -0.1]",
            "laminate.thickness must be > 0, got -0.1",
        ),
        (
            "\"materials.boron_epoxy.rho\" = [0.0]",
            "materials.boron_epoxy.rho must be > 0, got 0",
        ),
        (
            "\"modes.count\" = [1, 20]",
            "modes.count must be >= 2, got 1",
        ),
    ] {
        assert_eq!(err(&with_sweep(PLATE, sweep)), msg, "{sweep}");
    }
    assert_eq!(
        err(&edit(CONE, "n =", "n = \"0..3\"")),
        "shell.n must be >= 1, got 0"
    );
    // Every kind of empty sweep list.
    for key in ["flow_angle_deg", "\"mesh.nx\"", "\"laminate.thickness\""] {
        let m = err(&with_sweep(PLATE, &format!("{key} = []")));
        assert!(
            m.starts_with(&format!("sweep.{key} must be a non-empty list"))
                && m.ends_with("got []"),
            "{m}"
        );
    }
    assert_eq!(
        err(&edit(CONE, "n =", "n = []")),
        "sweep.n must be a non-empty list, got []"
    );
}

/// The CONE fixture with `model` (absent: the default) and no sweep of θ: a
/// [0/±θ/90]s wall at θ = `theta`, mirror-symmetric at θ = 0 and 90 only.
fn ring_cone(model: Option<&str>, theta: f64) -> String {
    let line = model.map_or(String::new(), |m| {
        format!("circumferential_model = \"{m}\"")
    });
    let src = edit(CONE, "circumferential_model", &line);
    let src = edit(&src, "theta_deg", "");
    edit(
        &src,
        "thickness",
        &format!("thickness = 0.04\n[laminate.symbols]\ntheta = {theta}"),
    )
}

#[test]
fn circumferential_models_by_the_cores_names() {
    // Every name of the core's list, and nothing else; absent is harmonic.
    for m in CircumferentialModel::ALL {
        let c = Case::parse(&ring_cone(Some(m.name()), 45.0)).unwrap();
        assert_eq!(c.shell.circumferential_model, Some(m));
        assert_eq!(c.circumferential_model(), m);
        if m != CircumferentialModel::Full {
            c.validate().unwrap();
        }
    }
    let c = Case::from_toml_str(&ring_cone(None, 45.0)).unwrap();
    assert_eq!(c.shell.circumferential_model, None);
    assert_eq!(c.shell.model(), CircumferentialModel::Harmonic);
    assert_eq!(
        crate::model::model_options(&plan(&c).unwrap()[0].case).circumferential,
        CircumferentialModel::Harmonic
    );
    let m = err(&ring_cone(Some("ring"), 45.0));
    let names: Vec<&str> = CircumferentialModel::ALL.iter().map(|m| m.name()).collect();
    assert!(
        m.contains(&format!(
            "shell.circumferential_model must be one of {}, got \"ring\"",
            names.join(", ")
        )) && m.contains("line")
            && m.contains("column"),
        "{m}"
    );
}

#[test]
fn ring_models_need_n_and_one_element_around() {
    for m in ["harmonic", "harmonic_standing", "harmonic_pair"] {
        let src = edit(&ring_cone(Some(m), 45.0), "n =", "");
        assert_eq!(
            err(&src),
            format!(
                "shell.n must be given (or swept) for circumferential_model = \"{m}\", got nothing"
            )
        );
        let src = format!("{}\n[mesh]\nny = 4\n", ring_cone(Some(m), 45.0));
        assert_eq!(
            err(&src),
            format!(
                "mesh.ny must be 1 (or absent) for shell.circumferential_model = \"{m}\" (a ring has no circumferential mesh), got 4"
            )
        );
        let one = format!("{}\n[mesh]\nny = 1\nnx = 12\n", ring_cone(Some(m), 45.0));
        Case::from_toml_str(&one).unwrap();
        // Swept, each point obeys it.
        let swept = edit(&ring_cone(Some(m), 45.0), "[sweep]", "\"mesh.ny\" = [1, 2]");
        assert!(err(&swept).starts_with("mesh.ny must be 1 (or absent)"));
    }
    // The absent model is a ring; a strip takes ny.
    let src = format!("{}\n[mesh]\nny = 4\n", ring_cone(None, 45.0));
    assert!(err(&src).contains("for shell.circumferential_model = \"harmonic\""));
    let strip = format!(
        "{}\n[mesh]\nny = 4\n",
        ring_cone(Some("symmetric_strip"), 45.0)
    );
    Case::from_toml_str(&strip).unwrap();
}

#[test]
fn harmonic_carries_flow_at_an_angle_as_the_pair() {
    let angled = |src: &str, psi: f64| edit(src, "[aero]", &format!("flow_angle_deg = {psi}"));
    let models = |src: &str| -> Vec<CircumferentialModel> {
        plan(&Case::from_toml_str(src).unwrap())
            .unwrap()
            .iter()
            .map(|p| p.case.circumferential_model())
            .collect()
    };
    use CircumferentialModel::{Harmonic, HarmonicPair};
    // A mirror-symmetric wall (θ = 0: [0/0/0/90]s): one standing family along the
    // generator, the pair at an angle; absent or given, the same.
    for model in [None, Some("harmonic")] {
        let cross = ring_cone(model, 0.0);
        assert!(models(&cross).iter().all(|&m| m == Harmonic));
        assert!(
            models(&angled(&cross, 180.0))
                .iter()
                .all(|&m| m == Harmonic)
        );
        let at = angled(&cross, 30.0);
        let c = Case::from_toml_str(&at).unwrap();
        assert_eq!(c.circumferential_model(), HarmonicPair);
        assert!(models(&at).iter().all(|&m| m == HarmonicPair));
        // In a sweep over ψ every point is the pair, ψ = 0 too.
        let swept = edit(&cross, "[sweep]", "flow_angle_deg = [0, 30]");
        let points = plan(&Case::from_toml_str(&swept).unwrap()).unwrap();
        assert_eq!(points.len(), 24);
        for p in &points {
            assert_eq!(p.case.shell.circumferential_model, Some(HarmonicPair));
        }
        let along = edit(&cross, "[sweep]", "\"aero.flow_angle_deg\" = [0, 180]");
        assert!(models(&along).iter().all(|&m| m == Harmonic));
    }
    // An angle-ply wall: harmonic is the pair in the core already, and says harmonic.
    assert!(
        models(&angled(&ring_cone(None, 45.0), 30.0))
            .iter()
            .all(|&m| m == Harmonic)
    );
    // A θ sweep: only the mirror-symmetric walls are renamed.
    let theta = edit(
        &angled(&ring_cone(None, 0.0), 30.0),
        "[sweep]",
        "theta_deg = [0, 45]",
    );
    let theta = edit(&theta, "[laminate.symbols]", "");
    let theta = edit(&theta, "theta = ", "");
    let m = models(&theta);
    assert_eq!(m.len(), 24);
    assert!(m[..12].iter().all(|&m| m == HarmonicPair), "{m:?}");
    assert!(m[12..].iter().all(|&m| m == Harmonic), "{m:?}");
    // The one standing family takes no flow at an angle, whatever the wall.
    for theta in [0.0, 45.0] {
        let m = err(&angled(&ring_cone(Some("harmonic_standing"), theta), 30.0));
        assert_eq!(
            m,
            "aero.flow_angle_deg must be 0 or 180 on a harmonic_standing shell of this wall (its modes are symmetric about the generator; use shell.circumferential_model = \"harmonic_pair\" for flow at an angle), got 30"
        );
    }
    Case::from_toml_str(&angled(&ring_cone(Some("harmonic_pair"), 0.0), 30.0)).unwrap();
}

#[test]
fn flow_at_an_angle_needs_a_strip_that_can_carry_it() {
    // The cone of the fixtures is a cyclic strip: any angle.
    let angled = edit(CONE, "[aero]", "flow_angle_deg = 30.0");
    Case::from_toml_str(&angled).unwrap().validate().unwrap();
    // On the symmetric strip only 0 or 180, in a file or in a sweep.
    let sym = edit(
        &angled,
        "circumferential_model",
        "circumferential_model = \"symmetric_strip\"",
    );
    let m = err(&sym);
    assert!(
        m.starts_with("aero.flow_angle_deg must be 0 or 180 on a symmetric_strip shell")
            && m.contains(
                "use shell.circumferential_model = \"harmonic\" (an angle-ply wall) or \"harmonic_pair\" for flow at an angle"
            ),
        "{m}"
    );
    assert!(m.ends_with("got 30"), "{m}");
    let along = edit(&sym, "flow_angle_deg", "flow_angle_deg = 180.0");
    Case::from_toml_str(&along).unwrap().validate().unwrap();
    let swept = edit(&along, "[sweep]", "flow_angle_deg = [0, 45]");
    let m = err(&swept);
    assert!(m.contains("aero.flow_angle_deg must be 0 or 180"), "{m}");
}

/// The fixture plate with expanding plies and a `[prestress]` table of `lines`.
fn prestressed(lines: &str) -> String {
    let hot = edit(
        PLATE,
        "rho = 0.192e-3",
        "rho = 0.192e-3\nalpha1 = 1.0e-6\nalpha2 = 2.0e-5",
    );
    format!("{hot}\n[prestress]\n{lines}\n")
}

#[test]
fn prestress_table_and_material_expansion() {
    let c = Case::from_toml_str(&prestressed(
        "delta_t = 10.0\ndelta_t_gradient = 1.0\nnx = -5.0\nny = -1.0\nnxy = 2.0\nstate = \"membrane\"",
    ))
    .unwrap();
    let p = c.prestress.unwrap();
    let load = p.load();
    assert_eq!(
        (
            load.delta_t,
            load.delta_t_gradient,
            load.nx,
            load.ny,
            load.nxy
        ),
        (10.0, 1.0, -5.0, -1.0, 2.0)
    );
    assert_eq!(load.state, aeroshell::prestress::PrestressState::Membrane);
    assert_eq!(p.buckling_fraction, None);
    let m = c.materials["boron_epoxy"]
        .to_material("boron_epoxy")
        .unwrap();
    assert_eq!((m.alpha1, m.alpha2), (1.0e-6, 2.0e-5));
    // Defaults: solved state, no load; no table, no prestress.
    let d = Case::from_toml_str(&prestressed("")).unwrap();
    assert_eq!(d.prestress, Some(PrestressSpec::default()));
    assert_eq!(Case::from_toml_str(PLATE).unwrap().prestress, None);
    // Round trip with the table and the expansion.
    let back = Case::from_toml_str(&toml::to_string(&c).unwrap()).unwrap();
    assert_eq!(back, c);
    // The movable edges are edge names.
    let s4 = edit(
        &edit(PLATE, "edges", "edges = \"simply_supported_movable\""),
        "x0",
        "x0 = \"clamped_movable\"",
    );
    let c = Case::from_toml_str(&s4).unwrap();
    assert_eq!(
        c.boundary.edge(Edge::Y0),
        Some(EdgeCondition::SimplySupportedMovable)
    );
    assert_eq!(
        c.boundary.edge(Edge::X0),
        Some(EdgeCondition::ClampedMovable)
    );
}

#[test]
fn prestress_errors_name_key_value_and_rule() {
    let m = err(&prestressed("delta_tt = 1.0"));
    assert!(m.contains("unknown field `delta_tt`"), "{m}");
    let m = err(&prestressed("state = \"linear\""));
    assert!(m.contains("unknown variant `linear`"), "{m}");
    let m = err(&prestressed("nx = nan"));
    assert_eq!(m, "prestress.nx must be finite, got NaN");
    let m = err(&prestressed("axial_load = -1.0"));
    assert_eq!(
        m,
        "prestress.axial_load must be 0 for kind = \"plate\" (give the edge resultants nx, ny, nxy), got -1"
    );
    let m = err(&format!("{CONE}\n[prestress]\nnx = -1.0\n"));
    assert_eq!(
        m,
        "prestress.nx must be 0 for kind = \"cone\" (give axial_load and pressure), got -1"
    );
    let m = err(&format!("{PLATE}\n[prestress]\ndelta_t = 5.0\n"));
    assert_eq!(
        m,
        "prestress.delta_t must be 0 when no material has a thermal expansion (materials.NAME.alpha1, alpha2), got 5"
    );
    let m = err(&prestressed("delta_t = 5.0\nbuckling_fraction = 1.0"));
    assert!(
        m.starts_with("prestress.buckling_fraction must be in [0, 1)") && m.ends_with("got 1"),
        "{m}"
    );
    let m = err(&prestressed("buckling_fraction = 0.5"));
    assert!(
        m.starts_with("prestress.buckling_fraction must be used with a non-zero load"),
        "{m}"
    );
    let m = err(&edit(
        PLATE,
        "rho = 0.192e-3",
        "rho = 0.192e-3\nalpha1 = inf",
    ));
    assert_eq!(m, "materials.boron_epoxy.alpha1 must be finite, got inf");
    let m = err(&edit(PLATE, "edges", "edges = \"simply_supported_movabl\""));
    assert!(
        m.contains("unknown variant `simply_supported_movabl`"),
        "{m}"
    );
}

#[test]
fn prestress_keys_are_swept_by_dotted_path() {
    let src = with_sweep(
        &prestressed("nx = -1.0"),
        "\"prestress.delta_t\" = [0.0, 2.5]\n\"prestress.buckling_fraction\" = [0.1, 0.5]",
    );
    let pts = plan(&Case::from_toml_str(&src).unwrap()).unwrap();
    assert_eq!(pts.len(), 4);
    let p = pts[3].case.prestress.unwrap();
    assert_eq!(
        (p.delta_t, p.nx, p.buckling_fraction),
        (2.5, -1.0, Some(0.5))
    );
    assert_eq!(pts[3].param("prestress.delta_t"), Some(2.5));
    // Without a [prestress] table the sweep makes one.
    let hot = edit(PLATE, "rho = 0.192e-3", "rho = 0.192e-3\nalpha1 = 1.0e-6");
    let pts =
        plan(&Case::from_toml_str(&with_sweep(&hot, "\"prestress.delta_t\" = [1, 2]")).unwrap())
            .unwrap();
    assert_eq!(pts[1].case.prestress.unwrap().delta_t, 2.0);
    // A swept value is checked like a written one.
    let m = err(&with_sweep(
        &prestressed("nx = -1.0"),
        "\"prestress.buckling_fraction\" = [0.5, 2.0]",
    ));
    assert!(
        m.starts_with("prestress.buckling_fraction must be in [0, 1)"),
        "{m}"
    );
    let m = err(&with_sweep(&prestressed(""), "\"prestress.delta\" = [1.0]"));
    assert!(m.contains("unknown field `delta`"), "{m}");
}
