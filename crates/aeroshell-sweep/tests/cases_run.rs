//! Runs every case in `cases/`: a case with an `[expected]` table runs whole and its
//! checks must pass (seed Table 2, Table 4, Table 5, Figs. 6 and 7), mesh check and all;
//! every other case runs its first sweep point with quick settings (its own mesh, no
//! mesh-convergence check: that check has its own tests in `tests/sweep/`) and must give
//! a finite flutter boundary.

use aeroshell_sweep::verify::check;
use aeroshell_sweep::{RunOptions, load_case, plan, run_case};
use std::path::PathBuf;

fn cases() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_case_runs_and_expected_values_hold() {
    let opts = RunOptions {
        threads: None,
        progress: false,
    };
    let mut failures = Vec::new();
    for path in cases() {
        let name = path.file_stem().unwrap().to_string_lossy().to_string();
        let case = load_case(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        if case.expected.is_some() {
            let out = run_case(&case, &opts).unwrap_or_else(|e| panic!("{name}: {e}"));
            for l in check(&out, case.expected.as_ref()) {
                println!(
                    "{name}: {} {}",
                    if l.pass { "pass" } else { "FAIL" },
                    l.message
                );
                if !l.pass {
                    failures.push(format!("{name}: {}", l.message));
                }
            }
        } else {
            let mut first = plan(&case).unwrap().into_iter().next().unwrap();
            first.case.mesh.converge = Some(false);
            let out = run_case(&first.case, &opts).unwrap_or_else(|e| panic!("{name}: {e}"));
            let p = &out.points[0];
            println!(
                "{name}: status {} beta_star_cr {:?}",
                p.status, p.beta_star_cr
            );
            if p.status != "ok" || !p.beta_star_cr.is_some_and(|b| b.is_finite() && b > 0.0) {
                failures.push(format!(
                    "{name}: status {} beta_star_cr {:?}",
                    p.status, p.beta_star_cr
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
