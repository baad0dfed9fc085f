//! Tiny case files and a scratch directory per test.

use aeroshell_sweep::{Case, PointRecord, RunOptions, run_case};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The first point of the case `src`, run with the default options.
pub fn first_point(src: &str) -> PointRecord {
    run_case(&Case::from_toml_str(src).unwrap(), &RunOptions::default())
        .unwrap()
        .points[0]
        .clone()
}

/// A [0/90/0] T300 cone (h = 1.5 mm, generator 0.3 m, small-end radius 0.15 m) of
/// semi-vertex angle `alpha` at n waves; `boundary` is the body of its `[boundary]`
/// table and `extra` is appended (`[mesh]`, or a key of `[shell]`).
pub fn t300_cone(alpha: f64, boundary: &str, n: usize, extra: &str) -> String {
    format!(
        r#"
title = "{alpha} deg [0/90/0] cone, n = {n}"
{wall}
[geometry]
kind = "cone"
length = 0.3
radius = 0.15
semi_vertex_deg = {alpha}
[boundary]
{boundary}
[aero]
[shell]
n = {n}
{extra}
"#,
        wall = include_str!("../fixtures/t300_wall.toml")
    )
}

/// An isotropic simply supported 10 × 10 plate on a 4 × 4 mesh with 12 modes
/// (`tests/fixtures/isotropic_plate.toml`); `extra` is appended (e.g. a `[sweep]` table).
pub fn plate(extra: &str) -> String {
    format!(
        "{}{extra}\n",
        include_str!("../fixtures/isotropic_plate.toml")
    )
}

/// A clamped orthotropic graphite-epoxy 10 × 10 plate of layup `layup`
/// (`tests/fixtures/graphite_plate.toml`); `extra` is appended (`[mesh]`, `[modes]`,
/// `[sweep]` tables).
pub fn graphite_plate(layup: &str, extra: &str) -> String {
    let base = include_str!("../fixtures/graphite_plate.toml");
    assert!(base.contains("layup = \"[±θ]s\""));
    format!(
        "{}{extra}\n",
        base.replace("layup = \"[±θ]s\"", &format!("layup = \"{layup}\""))
    )
}

/// Runs the `sweep` binary in `dir`.
pub fn sweep(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sweep"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

/// The plate swept over three flow angles.
pub fn plate_flow_sweep() -> String {
    plate("[sweep]\nflow_angle_deg = [0, 30, 60]")
}

/// A thin isotropic steel cylinder (L/R ≈ 2, R/h = 200, β*_cr least near n = 12), simply supported, 6 elements
/// along the generator, 10 modes; `shell` and `sweep` are the bodies of those tables.
pub fn cylinder(shell: &str, sweep: &str) -> String {
    format!(
        r#"
title = "tiny cylinder"
[materials.steel]
e1 = 30.0e6
e2 = 30.0e6
g12 = 11.538e6
nu12 = 0.3
rho = 7.33e-4
[laminate]
material = "steel"
angles_deg = [0]
thickness = 0.04
[geometry]
kind = "cylinder"
length = 15.0
radius = 8.0
[boundary]
edges = "simply_supported"
[mesh]
nx = 6
[modes]
count = 10
[aero]
[shell]
{shell}
[sweep]
{sweep}
"#
    )
}

/// A fresh scratch directory for test `name`.
pub fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("sweep-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
