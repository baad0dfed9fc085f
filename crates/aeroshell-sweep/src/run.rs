//! Running a case: plan the points, solve them in parallel with rayon (the core's linear
//! algebra sequential inside each point), collect the records in sweep order and find
//! the `minimize` critical points. The output does not depend on the thread count.
//!
//! [`run_case_checkpointed`] also saves the finished points as it goes
//! ([`crate::output::partial`]) and can resume an interrupted run from them.

use crate::case::{Case, CaseError, Point, check::invalid, plan};
use crate::critical::CriticalRecord;
use crate::critical::critical;
use crate::detail::{DETAIL_POINTS, PointDetail};
use crate::output::partial::{
    PartialHeader, parse_record, read_partial, record_line, write_partial,
};
use crate::output::{DetailFile, PARTIAL_FILE, write_detail_files};
use crate::record::{Param, Params, PointRecord};
pub use crate::results::RunOutput;
use crate::solve::{Outcome, integer_keys, solve_points};
use indicatif::{ProgressBar, ProgressStyle};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// How to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RunOptions {
    /// Worker threads (`None`: rayon's current pool).
    pub threads: Option<usize>,
    /// Show a progress bar on stderr.
    pub progress: bool,
}

/// Where a run keeps its finished points, and whether it starts from them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Checkpoint {
    /// The partial results file (normally `DIR/results.partial.jsonl`, see
    /// [`crate::output::partial`]); its directory must exist.
    pub path: PathBuf,
    /// Read `path` first (when it exists) and solve only the points it lacks.
    pub resume: bool,
    /// Least time between two rewrites of the file (it is also rewritten after the first
    /// chunk of points and after the last one).
    pub interval: Duration,
    /// The outputs will have `coalescence_<index>.svg` files: they are written next to
    /// `path` as the points with details are solved, before the points are saved.
    pub plots: bool,
    /// The same for `modes_<index>.vtu`.
    pub vtu: bool,
}

impl Checkpoint {
    /// `DIR/results.partial.jsonl`, rewritten at most once a second, no per-point files.
    pub fn in_dir(dir: &Path, resume: bool) -> Self {
        Self {
            path: dir.join(PARTIAL_FILE),
            resume,
            interval: Duration::from_secs(1),
            plots: false,
            vtu: false,
        }
    }

    /// The directory of the partial file.
    fn dir(&self) -> &Path {
        self.path.parent().unwrap_or(Path::new("."))
    }
}

/// A checkpointed run: its output, and how much of it came from the partial file.
#[derive(Debug, Clone)]
pub struct Checkpointed {
    /// The results, equal to those of an uninterrupted [`run_case`] except that
    /// `details` lacks the resumed points whose per-point files are already written.
    pub output: RunOutput,
    /// Points read from the partial file instead of solved.
    pub resumed: usize,
    /// Times the partial file was written.
    pub saves: usize,
}

/// What can go wrong in a checkpointed run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    /// The case (or a run option) is invalid.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The partial results file (or a per-point file) cannot be written, or the partial
    /// file cannot be read back on resume.
    #[error("{0}")]
    Checkpoint(String),
}

/// Plans and solves every point of `case`. A point that fails carries its error as its
/// status; only an invalid case is an error.
pub fn run_case(case: &Case, opts: &RunOptions) -> Result<RunOutput, CaseError> {
    run(case, opts, None)
        .map(|c| c.output)
        .map_err(|e| match e {
            RunError::Case(e) => e,
            RunError::Checkpoint(message) => CaseError::Parse { message },
        })
}

/// As [`run_case`], saving the finished points in `checkpoint.path` as the run goes on:
/// the points are solved in chunks of twice the thread count, in sweep order, and after a
/// chunk the file is rewritten atomically (at most once per `checkpoint.interval`). With
/// `checkpoint.resume` the run starts from the points already in the file, which must
/// belong to the same case (same canonical case JSON, same point count, same
/// aeroshell-sweep version); the records, the critical points and so `results.json` and
/// `results.csv` equal those of an uninterrupted run, bit for bit. Resumed points with
/// details are solved again only when their per-point files (see [`Checkpoint::plots`])
/// are missing. Without `checkpoint.resume` an existing file is removed first. The file is
/// left in place, complete, at the end.
pub fn run_case_checkpointed(
    case: &Case,
    opts: &RunOptions,
    checkpoint: &Checkpoint,
) -> Result<Checkpointed, RunError> {
    run(case, opts, Some(checkpoint))
}

fn run(
    case: &Case,
    opts: &RunOptions,
    checkpoint: Option<&Checkpoint>,
) -> Result<Checkpointed, RunError> {
    faer::set_global_parallelism(faer::Par::Seq);
    let points = plan(case)?;
    let case_json = serde_json::to_value(case).map_err(|e| CaseError::Parse {
        message: e.to_string(),
    })?;
    let integer = integer_keys(case);
    if let Some(c) = checkpoint
        && !c.resume
    {
        // A fresh run: points (and per-point files) of an earlier run must not be taken
        // for this one's, even if it is killed before its first save.
        match std::fs::remove_file(&c.path) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => {
                let m = format!("cannot remove {}: {e}", c.path.display());
                return Err(RunError::Checkpoint(m));
            }
        }
    }
    let mut saver = checkpoint.map(|c| Saver::new(c, &case_json, points.len()));
    let mut done: Vec<Option<PointRecord>> = vec![None; points.len()];
    // Resumed points whose per-point files the earlier run wrote.
    let mut filed = BTreeSet::new();
    let mut resumed = 0;
    if let (Some(c), Some(s)) = (checkpoint, saver.as_mut())
        && c.resume
        && let Some((old, records)) = resume(&c.path, &s.header, &points, &integer)?
    {
        for r in records {
            let i = r.index;
            let present = |k: DetailFile, wrote: bool| {
                !k.wanted(c.plots, c.vtu) || (wrote && c.dir().join(k.name(i)).is_file())
            };
            if present(DetailFile::Coalescence, old.plots) && present(DetailFile::Modes, old.vtu) {
                filed.insert(i);
            }
            s.keep(&r);
            done[i] = Some(r);
            resumed += 1;
        }
    }
    let work = || {
        solve_all(
            case,
            &points,
            &integer,
            opts.progress,
            done,
            saver.as_mut(),
            &filed,
        )
    };
    let (records, details, critical) = match opts.threads {
        None => work(),
        Some(0) => return Err(invalid("threads", 0, ">= 1").into()),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| invalid("threads", n, format!("a usable thread count ({e})")))?
            .install(work),
    }?;
    let sweep_keys = case
        .sweep
        .as_ref()
        .map(|s| s.axes.iter().map(|a| a.key.clone()).collect())
        .unwrap_or_default();
    Ok(Checkpointed {
        output: RunOutput {
            case_json,
            points: records,
            critical,
            sweep_keys,
            details,
        },
        resumed,
        saves: saver.map_or(0, |s| s.saves),
    })
}

/// The swept values of a point as its record has them.
fn params_of(point: &Point, integer: &[String]) -> Params {
    Params(
        point
            .params
            .iter()
            .map(|(k, v)| Param {
                key: k.clone(),
                value: *v,
                integer: integer.contains(k),
            })
            .collect(),
    )
}

/// The header and records of the partial file at `path` (`None` when there is no file),
/// checked to belong to the run with header `want`.
fn resume(
    path: &Path,
    want: &PartialHeader,
    points: &[Point],
    integer: &[String],
) -> Result<Option<(PartialHeader, Vec<PointRecord>)>, RunError> {
    let fail =
        |m: String| RunError::Checkpoint(format!("cannot resume from {}: {m}", path.display()));
    let Some((header, lines)) = read_partial(path).map_err(fail)? else {
        return Ok(None);
    };
    if let Some(m) = header.mismatch(want) {
        return Err(fail(format!("{m}; delete it or run without --resume")));
    }
    let mut seen = vec![false; points.len()];
    let mut out = Vec::with_capacity(lines.len());
    for (n, line) in lines {
        let index = serde_json::from_str::<serde_json::Value>(&line)
            .ok()
            .and_then(|v| v.get("index").and_then(serde_json::Value::as_u64))
            .and_then(|i| usize::try_from(i).ok())
            .filter(|&i| i < points.len())
            .ok_or_else(|| fail(format!("line {n} has no valid point index")))?;
        if std::mem::replace(&mut seen[index], true) {
            return Err(fail(format!("line {n} repeats point {index}")));
        }
        let r = parse_record(&line, params_of(&points[index], integer))
            .map_err(|e| fail(format!("line {n}: {e}")))?;
        out.push(r);
    }
    Ok(Some((header, out)))
}

/// Keeps the partial results file (and the per-point files) of a run up to date.
struct Saver {
    path: PathBuf,
    dir: PathBuf,
    header: PartialHeader,
    interval: Duration,
    /// The line of each finished point that reads back exactly.
    lines: Vec<Option<String>>,
    last: Option<Instant>,
    /// How long the last write took: writes are spaced by at least 20 times that.
    cost: Duration,
    saves: usize,
}

impl Saver {
    fn new(c: &Checkpoint, case_json: &serde_json::Value, points: usize) -> Self {
        let header = PartialHeader {
            plots: c.plots,
            vtu: c.vtu,
            ..PartialHeader::new(case_json, points)
        };
        Self {
            path: c.path.clone(),
            dir: c.dir().to_path_buf(),
            lines: vec![None; points],
            header,
            interval: c.interval,
            last: None,
            cost: Duration::ZERO,
            saves: 0,
        }
    }

    /// Notes a finished point.
    fn keep(&mut self, r: &PointRecord) {
        self.lines[r.index] = record_line(r);
    }

    /// Writes the per-point files of a point with details.
    fn files(&self, d: &PointDetail) -> Result<(), RunError> {
        write_detail_files(d, &self.dir, self.header.plots, self.header.vtu)
            .map_err(|e| RunError::Checkpoint(e.to_string()))
    }

    /// Rewrites the partial file when it is due (always when `last`).
    fn save(&mut self, last: bool) -> Result<(), RunError> {
        if let Some(t) = self.last
            && !last
            && t.elapsed() < self.interval.max(20 * self.cost)
        {
            return Ok(());
        }
        let start = Instant::now();
        let lines = self.lines.iter().flatten().map(String::as_str);
        write_partial(&self.path, &self.header, lines)
            .map_err(|e| RunError::Checkpoint(e.to_string()))?;
        self.cost = start.elapsed();
        self.last = Some(Instant::now());
        self.saves += 1;
        Ok(())
    }
}

type Solved = (Vec<PointRecord>, Vec<PointDetail>, Vec<CriticalRecord>);

/// Every point not `done` (in chunks when saving), then the details of the critical
/// points. Resumed points that keep details but are not `filed` are solved again first,
/// for their details only.
fn solve_all(
    case: &Case,
    points: &[Point],
    integer: &[String],
    progress: bool,
    mut done: Vec<Option<PointRecord>>,
    saver: Option<&mut Saver>,
    filed: &BTreeSet<usize>,
) -> Result<Solved, RunError> {
    let all = points.len() <= DETAIL_POINTS;
    let keeps_detail = |i: usize| all || i == 0;
    let mut details = Vec::new();
    let redo: Vec<&Point> = points
        .iter()
        .filter(|p| done[p.index].is_some() && keeps_detail(p.index) && !filed.contains(&p.index))
        .collect();
    if !redo.is_empty() {
        for o in solve_points(&redo, integer, &|_| true, &|_| {}) {
            if let (Some(s), Some(d)) = (saver.as_deref(), &o.detail) {
                s.files(d)?;
            }
            details.extend(o.detail);
        }
    }
    let todo: Vec<&Point> = points.iter().filter(|p| done[p.index].is_none()).collect();
    let bar = progress.then(|| {
        let b = ProgressBar::new(points.len() as u64);
        if let Ok(s) = ProgressStyle::with_template(
            "{bar:40} {pos}/{len} points  {elapsed_precise} (eta {eta})",
        ) {
            b.set_style(s);
        }
        b.set_position((points.len() - todo.len()) as u64);
        b
    });
    // Every point in one parallel pass (no barrier between batches: the points' costs
    // differ by 20×); each finished point is handed to the saver at once, which rewrites
    // the partial file when due. The records do not depend on the order they finish in.
    let saving = std::sync::Mutex::new((saver, None::<RunError>));
    let solved = |o: &Outcome| {
        if let Some(b) = &bar {
            b.inc(1);
        }
        let Ok(mut guard) = saving.lock() else {
            return;
        };
        let (saver, error) = &mut *guard;
        if let (Some(s), None) = (saver.as_deref_mut(), &error) {
            let r = o
                .detail
                .as_ref()
                .map_or(Ok(()), |d| s.files(d))
                .and_then(|()| {
                    s.keep(&o.record);
                    s.save(false)
                });
            if let Err(e) = r {
                *error = Some(e);
            }
        }
    };
    let outcomes = solve_points(&todo, integer, &keeps_detail, &solved);
    let (saver_back, error) = saving
        .into_inner()
        .map_err(|_| RunError::Checkpoint("a point's saver panicked".into()))?;
    if let Some(e) = error {
        return Err(e);
    }
    if let Some(s) = saver_back
        && !todo.is_empty()
    {
        s.save(true)?;
    }
    for o in outcomes {
        details.extend(o.detail);
        let i = o.record.index;
        done[i] = Some(o.record);
    }
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let records: Vec<PointRecord> = done
        .into_iter()
        .map(|r| r.expect("every point solved or resumed"))
        .collect();
    let critical = match &case.sweep {
        Some(s) if !s.minimize.is_empty() => {
            let over = s.minimize_over().unwrap_or_default();
            critical(points, &records, over, &s.minimize)
        }
        _ => Vec::new(),
    };
    let missing: Vec<&Point> = critical
        .iter()
        .filter_map(|c| c.index)
        .collect::<BTreeSet<usize>>()
        .into_iter()
        .filter(|&i| !keeps_detail(i))
        .take(DETAIL_POINTS)
        .map(|i| &points[i])
        .collect();
    if !missing.is_empty() {
        let again = solve_points(&missing, integer, &|_| true, &|_| {});
        details.extend(again.into_iter().filter_map(|o| o.detail));
    }
    details.sort_by_key(|d| d.index);
    Ok((records, details, critical))
}
