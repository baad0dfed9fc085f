//! `sweep CASE.toml [--out DIR] [--threads N] [--quiet] [--vtu] [--vg] [--no-plots] [--check]
//! [--resume]`: runs a case file and writes `results.json`, `results.csv`, plots and mode
//! shapes.
//!
//! While it runs, the finished points are kept in `DIR/results.partial.jsonl` (rewritten
//! atomically at most once a second, per-point plots and mode shapes written as their
//! points finish); the file is removed once the results are written. `--resume` starts
//! from that file (after checking it belongs to the same case) and solves only the points
//! it lacks: the results equal those of an uninterrupted run.
//!
//! A point that cannot be solved (say `modes.count` above the free DOFs of its mesh)
//! carries its error as its `status` in the results, and a warning naming it goes to
//! stderr; the sweep goes on with the other points.
//!
//! Exit codes: 0 success, 1 a `--check` comparison failed, 2 an error (bad case file,
//! bad option, unwritable output, or not one point solved).

use aeroshell_sweep::run::{Checkpoint, run_case_checkpointed};
use aeroshell_sweep::summary::summary;
use aeroshell_sweep::verify::check;
use aeroshell_sweep::{RunOptions, load_case, write_outputs, write_vg};
use clap::Parser;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Supersonic flutter of laminated plates and shells: run a case file (a single analysis
/// or a parameter sweep) and write its results.
#[derive(Debug, Parser)]
#[command(name = "sweep", version)]
struct Cli {
    /// The case file (TOML, see case-format.md).
    case: PathBuf,
    /// Output directory (default: out/<case file stem>).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    threads: Option<u32>,
    /// No summary table and no progress bar.
    #[arg(long, short)]
    quiet: bool,
    /// Also write mode shapes as modes_<index>.vtu (natural, flutter and, with a
    /// prestress, the lowest buckling mode and the prestress resultants).
    #[arg(long)]
    vtu: bool,
    /// V-g data: the loci of the points with coalescence diagrams go into results.json,
    /// and their V-g and V-f plots into vg_<index>.svg, vf_<index>.svg.
    #[arg(long)]
    vg: bool,
    /// Write SVG plots (the default).
    #[arg(long, overrides_with = "no_plots")]
    plots: bool,
    /// Do not write SVG plots.
    #[arg(long, overrides_with = "plots")]
    no_plots: bool,
    /// Compare the results with the case's [expected] table; exit 1 when one differs.
    #[arg(long)]
    check: bool,
    /// Resume an interrupted run: take the points already in DIR/results.partial.jsonl
    /// (which must belong to this case) and solve only the others.
    #[arg(long)]
    resume: bool,
}

/// out/<stem of the case file>.
fn default_out(case: &Path) -> PathBuf {
    let stem = case
        .file_stem()
        .map_or("case".into(), |s| s.to_string_lossy().into_owned());
    Path::new("out").join(stem)
}

fn run(cli: &Cli) -> Result<bool, String> {
    let case = load_case(&cli.case).map_err(|e| e.to_string())?;
    let opts = RunOptions {
        threads: cli.threads.map(|n| n as usize),
        progress: !cli.quiet && std::io::stderr().is_terminal(),
    };
    let dir = cli.out.clone().unwrap_or_else(|| default_out(&cli.case));
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let checkpoint = Checkpoint {
        plots: !cli.no_plots,
        vtu: cli.vtu,
        ..Checkpoint::in_dir(&dir, cli.resume)
    };
    if !cli.resume && !cli.quiet && checkpoint.path.exists() {
        eprintln!(
            "note: discarding the partial results in {} (use --resume to keep them)",
            checkpoint.path.display()
        );
    }
    let run = run_case_checkpointed(&case, &opts, &checkpoint).map_err(|e| e.to_string())?;
    let mut out = run.output;
    if cli.vg {
        write_vg(&mut out, &dir, !cli.no_plots).map_err(|e| e.to_string())?;
    }
    write_outputs(&out, &dir, !cli.no_plots, cli.vtu).map_err(|e| e.to_string())?;
    match std::fs::remove_file(&checkpoint.path) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => eprintln!("warning: cannot remove {}: {e}", checkpoint.path.display()),
    }
    let failed: Vec<_> = out.points.iter().filter(|p| p.status != "ok").collect();
    if let Some(first) = failed.first() {
        let what = format!("point {}: {}", first.index, first.status);
        if failed.len() == out.points.len() {
            return Err(format!(
                "no point solved ({} of {} failed; results in {}); {what}",
                failed.len(),
                out.points.len(),
                dir.display()
            ));
        }
        eprintln!(
            "warning: {} of {} points failed (see their status in the results); {what}",
            failed.len(),
            out.points.len()
        );
    }
    if !cli.quiet {
        print!("{}", summary(&out));
        if cli.resume {
            println!(
                "resumed {} of {} points from {}",
                run.resumed,
                out.points.len(),
                checkpoint.path.display()
            );
        }
        println!("wrote {} ({} points)", dir.display(), out.points.len());
    }
    if !cli.check {
        return Ok(true);
    }
    let lines = check(&out, case.expected.as_ref());
    for l in &lines {
        println!("{} {}", if l.pass { "pass" } else { "FAIL" }, l.message);
    }
    let failed = lines.iter().filter(|l| !l.pass).count();
    println!("check: {} passed, {failed} failed", lines.len() - failed);
    Ok(failed == 0)
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(&cli) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
