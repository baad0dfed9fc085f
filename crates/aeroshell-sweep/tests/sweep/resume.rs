//! No lost work: a checkpointed run keeps its finished points in
//! `results.partial.jsonl`, and `--resume` starts from them.

use super::determinism::angle_ply_sweep;
use super::support::{graphite_plate, scratch, sweep};
use aeroshell_sweep::output::PARTIAL_FILE;
use aeroshell_sweep::run::{Checkpoint, RunError, run_case_checkpointed};
use aeroshell_sweep::{Case, RunOptions, run_case, write_outputs};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A clamped [±θ/0]s plate on a 12 × 12 mesh at 8 values of θ: 8 structures, about
/// 0.3 s each on one thread (8 × 8 became too quick to be caught between its second and
/// last point under a loaded test run).
fn slow_sweep() -> String {
    graphite_plate(
        "[±θ/0]s",
        "[mesh]\nnx = 12\nny = 12\n[sweep]\ntheta_deg = [0, 10, 20, 30, 40, 50, 60, 70]",
    )
}

/// The `done` count of a partial results file, if it can be read.
fn recorded(path: &Path) -> Option<usize> {
    let text = std::fs::read_to_string(path).ok()?;
    let header: serde_json::Value = serde_json::from_str(text.lines().next()?).ok()?;
    let done = header["done"].as_u64()? as usize;
    assert_eq!(text.lines().count(), done + 1, "torn partial file");
    Some(done)
}

/// The files of `dir` (but the partial file and the temporary files a killed run may leave),
/// sorted, with their contents.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n != PARTIAL_FILE && !(n.starts_with('.') && n.ends_with(".tmp"))
        })
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap();
            (p.file_name().unwrap().to_string_lossy().into_owned(), bytes)
        })
        .collect();
    v.sort();
    v
}

fn names(files: &[(String, Vec<u8>)]) -> Vec<&str> {
    files.iter().map(|(n, _)| n.as_str()).collect()
}

#[test]
fn a_killed_sweep_resumes_to_the_uninterrupted_results() {
    let dir = scratch("resume-kill");
    std::fs::write(dir.join("slow.toml"), slow_sweep()).unwrap();
    let whole = sweep(
        &dir,
        &["slow.toml", "--out", "whole", "--threads", "2", "-q"],
    );
    assert!(
        whole.status.success(),
        "{}",
        String::from_utf8_lossy(&whole.stderr)
    );
    assert!(
        !dir.join("whole").join(PARTIAL_FILE).exists(),
        "partial file left behind"
    );

    let partial = dir.join("cut").join(PARTIAL_FILE);
    let mut child = Command::new(env!("CARGO_BIN_EXE_sweep"))
        .current_dir(&dir)
        .args(["slow.toml", "--out", "cut", "--threads", "1", "-q"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let mut seen = 0;
    while seen < 2 {
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "no progress saved"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before it was killed"
        );
        seen = recorded(&partial).unwrap_or(0);
        std::thread::sleep(Duration::from_millis(10));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let kept = recorded(&partial).unwrap();
    assert!((2..8).contains(&kept), "{kept} points saved");
    println!("killed the run with {kept} of 8 points saved");
    assert!(!dir.join("cut/results.json").exists());
    // The plots of the saved points are there already.
    for i in 0..kept {
        assert!(
            dir.join(format!("cut/coalescence_{i}.svg")).exists(),
            "point {i}"
        );
    }

    let resumed = sweep(
        &dir,
        &["slow.toml", "--out", "cut", "--threads", "2", "--resume"],
    );
    let text = String::from_utf8_lossy(&resumed.stdout);
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    assert!(
        text.contains(&format!("resumed {kept} of 8 points")),
        "{text}"
    );
    assert!(!partial.exists(), "partial file left behind");
    let read = |d: &str, f: &str| std::fs::read_to_string(dir.join(d).join(f)).unwrap();
    let points = |d: &str| {
        let v: serde_json::Value = serde_json::from_str(&read(d, "results.json")).unwrap();
        serde_json::to_string(&v["points"]).unwrap()
    };
    assert_eq!(points("cut"), points("whole"));
    let (cut, whole) = (files(&dir.join("cut")), files(&dir.join("whole")));
    assert_eq!(names(&cut), names(&whole));
    for ((name, a), (_, b)) in cut.iter().zip(&whole) {
        assert!(a == b, "{name} differs");
    }

    // --resume without a partial file runs everything.
    let again = sweep(
        &dir,
        &[
            "slow.toml",
            "--out",
            "cut",
            "--threads",
            "2",
            "--resume",
            "--no-plots",
        ],
    );
    assert!(again.status.success());
    assert!(String::from_utf8_lossy(&again.stdout).contains("resumed 0 of 8 points"));
    assert_eq!(read("cut", "results.json"), read("whole", "results.json"));
}

#[test]
fn resuming_from_some_points_gives_the_same_output() {
    let case = Case::from_toml_str(&angle_ply_sweep()).unwrap();
    let opts = RunOptions {
        threads: Some(2),
        progress: false,
    };
    let whole = run_case(&case, &opts).unwrap();
    let root = scratch("resume-lib");
    let (wdir, cdir) = (root.join("whole"), root.join("cut"));
    write_outputs(&whole, &wdir, true, true).unwrap();
    std::fs::create_dir_all(&cdir).unwrap();
    let cp = Checkpoint {
        path: cdir.join(PARTIAL_FILE),
        resume: false,
        interval: Duration::ZERO,
        plots: true,
        vtu: true,
    };
    let first = run_case_checkpointed(&case, &opts, &cp).unwrap();
    assert_eq!(recorded(&cp.path), Some(6));
    let json = |o: &aeroshell_sweep::RunOutput| serde_json::to_string(o).unwrap();
    assert_eq!(json(&first.output), json(&whole));
    assert_eq!(first.output.details, whole.details);
    // Per-point files are written as the points finish.
    assert!(cdir.join("coalescence_5.svg").exists() && cdir.join("modes_5.vtu").exists());

    // Keep points 1, 4 and 5 only, in another order, and lose the plot of point 4.
    let text = std::fs::read_to_string(&cp.path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let header = lines[0].replace("\"done\":6", "\"done\":3");
    let kept = [header.as_str(), lines[5], lines[2], lines[6], ""].join("\n");
    std::fs::write(&cp.path, kept).unwrap();
    std::fs::remove_file(cdir.join("coalescence_4.svg")).unwrap();
    let resume = Checkpoint {
        resume: true,
        ..cp.clone()
    };
    let second = run_case_checkpointed(&case, &opts, &resume).unwrap();
    assert_eq!(second.resumed, 3);
    assert_eq!(json(&second.output), json(&whole));
    // Details: the points solved now, and point 4 again for its lost plot.
    let idx =
        |o: &aeroshell_sweep::RunOutput| o.details.iter().map(|d| d.index).collect::<Vec<_>>();
    assert_eq!(idx(&second.output), [0, 2, 3, 4]);
    for d in &second.output.details {
        assert_eq!(Some(d), whole.details.iter().find(|w| w.index == d.index));
    }
    write_outputs(&second.output, &cdir, true, true).unwrap();
    let (cut, all) = (files(&cdir), files(&wdir));
    assert_eq!(names(&cut), names(&all));
    for ((name, a), (_, b)) in cut.iter().zip(&all) {
        assert!(a == b, "{name} differs");
    }
    // The file is complete again: resuming once more solves nothing.
    assert_eq!(recorded(&cp.path), Some(6));
    let third = run_case_checkpointed(&case, &opts, &resume).unwrap();
    assert_eq!((third.resumed, third.saves), (6, 0));
    assert_eq!(json(&third.output), json(&whole));
    assert!(third.output.details.is_empty());
    // A resumed run that wants VTU files the earlier one did not write solves again.
    let no_vtu = Checkpoint {
        vtu: false,
        resume: false,
        ..cp.clone()
    };
    run_case_checkpointed(&case, &opts, &no_vtu).unwrap();
    let fourth = run_case_checkpointed(&case, &opts, &resume).unwrap();
    assert_eq!(idx(&fourth.output), [0, 1, 2, 3, 4, 5]);
}

#[test]
fn a_partial_file_of_another_case_is_refused() {
    let dir = scratch("resume-other");
    let opts = RunOptions {
        threads: Some(1),
        progress: false,
    };
    let cp = Checkpoint {
        resume: true,
        interval: Duration::ZERO,
        ..Checkpoint::in_dir(&dir, true)
    };
    let src = angle_ply_sweep().replace("theta_deg = [15, 40]", "theta_deg = [15]");
    run_case_checkpointed(&Case::from_toml_str(&src).unwrap(), &opts, &cp).unwrap();
    let other = Case::from_toml_str(&src.replace("thickness = 0.1", "thickness = 0.11")).unwrap();
    let e = run_case_checkpointed(&other, &opts, &cp).unwrap_err();
    let m = e.to_string();
    assert!(matches!(e, RunError::Checkpoint(_)), "{e:?}");
    assert!(
        m.contains("another case") && m.contains(PARTIAL_FILE) && m.contains("--resume"),
        "{m}"
    );
    // Through the binary: exit code 2 and the reason.
    std::fs::write(
        dir.join("other.toml"),
        src.replace("thickness = 0.1", "thickness = 0.12"),
    )
    .unwrap();
    std::fs::create_dir_all(dir.join("o")).unwrap();
    std::fs::copy(&cp.path, dir.join("o").join(PARTIAL_FILE)).unwrap();
    let out = sweep(
        &dir,
        &["other.toml", "--out", "o", "--resume", "-q", "--no-plots"],
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("error: cannot resume") && err.contains("another case"),
        "{err}"
    );
    // Without --resume the file is simply replaced.
    let fresh = Checkpoint {
        resume: false,
        ..cp.clone()
    };
    run_case_checkpointed(&other, &opts, &fresh).unwrap();
    assert_eq!(
        run_case_checkpointed(&other, &opts, &cp).unwrap().resumed,
        3
    );
    // A damaged file is an error naming the line.
    let text = std::fs::read_to_string(&cp.path).unwrap();
    std::fs::write(
        &cp.path,
        text.replacen("\"status\":\"ok\"", "\"status\":7", 1),
    )
    .unwrap();
    let m = run_case_checkpointed(&other, &opts, &cp)
        .unwrap_err()
        .to_string();
    assert!(m.contains("line 2"), "{m}");
    std::fs::write(&cp.path, "garbage\n").unwrap();
    let m = run_case_checkpointed(&other, &opts, &cp)
        .unwrap_err()
        .to_string();
    assert!(m.contains("line 1"), "{m}");
}
