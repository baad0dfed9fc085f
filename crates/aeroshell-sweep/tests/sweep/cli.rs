//! The `sweep` binary: output files, thread-count independence, errors, `--check`.

use super::support::{cylinder, plate, plate_flow_sweep, scratch, sweep};

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let dir = scratch("cli-threads");
    std::fs::write(dir.join("plate.toml"), plate_flow_sweep()).unwrap();
    let one = sweep(&dir, &["plate.toml", "--threads", "1", "--out", "t1"]);
    assert!(
        one.status.success(),
        "{}",
        String::from_utf8_lossy(&one.stderr)
    );
    let table = String::from_utf8(one.stdout).unwrap();
    assert_eq!(
        table.lines().filter(|l| l.ends_with(" ok")).count(),
        3,
        "{table}"
    );
    let two = sweep(
        &dir,
        &[
            "plate.toml",
            "--threads",
            "2",
            "--out",
            "t2",
            "--quiet",
            "--no-plots",
        ],
    );
    assert!(two.status.success());
    assert!(two.stdout.is_empty());
    let read = |d: &str, f: &str| std::fs::read_to_string(dir.join(d).join(f)).unwrap();
    assert_eq!(read("t1", "results.json"), read("t2", "results.json"));
    assert_eq!(read("t1", "results.csv"), read("t2", "results.csv"));
    assert_eq!(read("t1", "results.csv").lines().count(), 4);
    assert!(dir.join("t1/beta_star_cr.svg").exists());
    assert!(!dir.join("t2/beta_star_cr.svg").exists());
    // Default output directory: out/<case file stem>.
    let def = sweep(&dir, &["plate.toml", "-q"]);
    assert!(def.status.success());
    assert!(dir.join("out/plate/results.json").exists());
}

#[test]
fn an_unknown_key_is_an_error_naming_it() {
    let dir = scratch("cli-unknown");
    let src = plate("").replace("length = 10.0", "lenght = 10.0");
    std::fs::write(dir.join("bad.toml"), src).unwrap();
    let out = sweep(&dir, &["bad.toml"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with("error: ") && err.contains("lenght"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    let missing = sweep(&dir, &["nothing.toml"]);
    assert_eq!(missing.status.code(), Some(2));
}

#[test]
fn check_compares_with_expected() {
    let dir = scratch("cli-check");
    // λ_cr of this coarse plate is about 500 (converged: 512.6).
    let case = |lambda: f64| {
        plate(&format!(
            "[expected]\nlambda_cr = {lambda}\nrel_tol = 0.1\ncoalescing_modes = [1, 2]"
        ))
    };
    std::fs::write(dir.join("good.toml"), case(512.6)).unwrap();
    std::fs::write(dir.join("bad.toml"), case(900.0)).unwrap();
    let good = sweep(&dir, &["good.toml", "--check", "--no-plots", "-q"]);
    let text = String::from_utf8(good.stdout).unwrap();
    assert!(good.status.success(), "{text}");
    assert!(
        text.contains("pass point 0: lambda_cr") && text.contains("pass point 0: coalescing_modes"),
        "{text}"
    );
    let bad = sweep(&dir, &["bad.toml", "--check", "--no-plots", "-q"]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(
        String::from_utf8(bad.stdout)
            .unwrap()
            .contains("FAIL point 0: lambda_cr")
    );
}

/// `--vg`: the points with coalescence diagrams (every point of a small sweep) get their
/// loci in results.json — β, β*, and per branch the frequency and the required damping
/// g, which reaches the point's `structural_damping_g` at `beta_g` on the coalescing
/// pair's branches — and V-g, V-f plots; without it neither.
#[test]
fn vg_writes_loci_and_plots() {
    let dir = scratch("cli-vg");
    std::fs::write(dir.join("plate.toml"), plate_flow_sweep()).unwrap();
    let out = sweep(&dir, &["plate.toml", "--vg", "-q", "--out", "vg"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(dir.join("vg/results.json")).unwrap();
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    for p in json["points"].as_array().unwrap() {
        let i = p["index"].as_u64().unwrap();
        assert!(dir.join(format!("vg/vg_{i}.svg")).exists());
        assert!(dir.join(format!("vg/vf_{i}.svg")).exists());
        let loci = &p["loci"];
        let beta: Vec<f64> = serde_json::from_value(loci["beta"].clone()).unwrap();
        let g: Vec<Vec<Option<f64>>> = serde_json::from_value(loci["g"].clone()).unwrap();
        let pair: Vec<usize> = serde_json::from_value(p["coalescing_modes"].clone()).unwrap();
        let (beta_g, target) = (
            p["beta_g"].as_f64().unwrap(),
            p["structural_damping_g"].as_f64().unwrap(),
        );
        // The pair's g is below target before beta_g and reaches it past beta_g.
        let branch = &g[pair[0] - 1];
        let below = beta.iter().zip(branch).filter(|(b, _)| **b < beta_g);
        assert!(below.clone().count() > 2);
        assert!(
            below
                .map(|(_, g)| g.unwrap_or(f64::INFINITY))
                .all(|g| g < target)
        );
        let past = beta
            .iter()
            .zip(branch)
            .filter(|(b, _)| **b > beta_g * (1.0 + 1e-6))
            .map(|(_, g)| g.unwrap_or(f64::INFINITY));
        assert!(past.clone().count() > 0 && past.clone().all(|g| g >= target));
    }
    let plain = sweep(&dir, &["plate.toml", "-q", "--out", "plain"]);
    assert!(plain.status.success());
    assert!(!dir.join("plain/vg_0.svg").exists());
    let text = std::fs::read_to_string(dir.join("plain/results.json")).unwrap();
    assert!(!text.contains("\"loci\""));
}

/// `--vtu` of a ring: the closed surface around the whole circumference (8 parallels per
/// wave, at least 48, of its 7 generator nodes: 112 × 7 points on the cylinder, 112 × 6
/// quads), with the natural and flutter mode fields of the ring at every parallel.
#[test]
fn vtu_of_a_ring_maps_the_modes_around_the_circumference() {
    let dir = scratch("cli-ring-vtu");
    std::fs::write(dir.join("ring.toml"), cylinder("", "n = [14]")).unwrap();
    let out = sweep(&dir, &["ring.toml", "--vtu", "-q", "--out", "ring"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let vtu = std::fs::read(dir.join("ring/modes_0.vtu")).unwrap();
    let vtk = vtkio::Vtk::parse_xml(&vtu[..]).unwrap();
    let vtkio::model::DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
        panic!("not an unstructured grid");
    };
    let vtkio::model::Piece::Inline(piece) = &pieces[0] else {
        panic!("piece not inline");
    };
    let (stations, nodes) = (8 * 14, 7);
    assert_eq!(piece.num_points(), stations * nodes);
    assert_eq!(piece.cells.types.len(), stations * (nodes - 1));
    let points: Vec<f64> = piece.points.clone().cast_into().unwrap();
    for p in points.chunks(3) {
        assert!((p[1].hypot(p[2]) - 8.0).abs() < 1e-9, "{p:?}");
    }
    let array = |name: &str| -> Vec<f64> {
        piece
            .data
            .point
            .iter()
            .find_map(|a| match a {
                vtkio::model::Attribute::DataArray(d) if d.name == name => {
                    d.data.clone().cast_into()
                }
                _ => None,
            })
            .unwrap_or_else(|| panic!("{name} missing"))
    };
    for name in [
        "mode_1_w",
        "mode_4_v",
        "flutter_re_w",
        "flutter_im_w",
        "flutter_re_u",
    ] {
        assert_eq!(array(name).len(), stations * nodes, "{name}");
    }
    // The standing family of the isotropic wall: w ∝ cos 14θ at every generator node.
    let w = array("mode_1_w");
    let mid = nodes / 2;
    for k in 0..stations {
        let t = 2.0 * std::f64::consts::PI * k as f64 / stations as f64;
        let want = w[mid] * (14.0 * t).cos();
        assert!((w[k * nodes + mid] - want).abs() < 1e-9, "parallel {k}");
    }
    assert!(array("flutter_re_w").iter().any(|x| x.abs() > 0.0));
}
