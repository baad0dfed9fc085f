//! The results of a sweep do not depend on the thread count, nor on the chunks a
//! checkpointed run solves its points in.

use super::support::{graphite_plate, scratch};
use aeroshell_sweep::run::{Checkpoint, run_case_checkpointed};
use aeroshell_sweep::{Case, RunOptions, run_case};
use std::time::Duration;

/// A clamped orthotropic [±θ]s plate on a 4 × 4 mesh, 3 flow angles × 2 θ (6 points,
/// two structures of three points each).
pub fn angle_ply_sweep() -> String {
    graphite_plate(
        "[±θ]s",
        "[mesh]\nnx = 4\nny = 4\n[modes]\ncount = 12\n[sweep]\ntheta_deg = [15, 40]\nflow_angle_deg = [0, 30, 60]",
    )
}

fn points_json(out: &aeroshell_sweep::RunOutput) -> String {
    serde_json::to_string(&out.points).unwrap()
}

#[test]
fn points_are_bitwise_identical_on_one_and_two_threads() {
    let case = Case::from_toml_str(&angle_ply_sweep()).unwrap();
    let run = |threads| {
        run_case(
            &case,
            &RunOptions {
                threads: Some(threads),
                progress: false,
            },
        )
        .unwrap()
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one.points.len(), 6);
    assert!(
        one.points
            .iter()
            .all(|p| p.status == "ok" && p.beta_cr.is_some()),
        "{}",
        points_json(&one)
    );
    assert_eq!(points_json(&one), points_json(&two));
    assert_eq!(
        serde_json::to_string(&one).unwrap(),
        serde_json::to_string(&two).unwrap()
    );
    let idx =
        |o: &aeroshell_sweep::RunOutput| o.details.iter().map(|d| d.index).collect::<Vec<_>>();
    assert_eq!(idx(&one), idx(&two));

    // Checkpointed: every finished point handed to the saver as it finishes (interval 0:
    // a save whenever the last one took less than 1/20 of the time since), the last one
    // always saved; the same points again.
    let dir = scratch("determinism-chunks");
    for threads in [1, 2] {
        let cp = Checkpoint {
            path: dir.join(format!("t{threads}.partial.jsonl")),
            resume: false,
            interval: Duration::ZERO,
            plots: false,
            vtu: false,
        };
        let opts = RunOptions {
            threads: Some(threads),
            progress: false,
        };
        let c = run_case_checkpointed(&case, &opts, &cp).unwrap();
        assert_eq!(c.resumed, 0);
        assert!(
            (1..=7).contains(&c.saves),
            "threads {threads}: {} saves",
            c.saves
        );
        assert_eq!(
            points_json(&c.output),
            points_json(&one),
            "threads {threads}"
        );
        assert_eq!(idx(&c.output), idx(&one));
    }
}
