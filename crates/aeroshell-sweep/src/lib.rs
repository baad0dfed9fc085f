//! TOML cases and parameter sweeps for aeroshell: [`case`] reads and validates a case
//! file (case-format.md), [`plan`] expands its `[sweep]` into validated points, [`run`]
//! solves them in parallel, [`output`] writes JSON, CSV, SVG and VTU results.
//!
//! ```no_run
//! use aeroshell_sweep::{RunOptions, load_case, run_case, write_outputs};
//! let case = load_case("cases/table2_boron_clamped.toml".as_ref())?;
//! let out = run_case(&case, &RunOptions::default())?;
//! println!("β*_cr = {:?}", out.points[0].beta_star_cr);
//! write_outputs(&out, "out/table2".as_ref(), true, false)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod case;
pub mod critical;
pub mod detail;
pub mod model;
pub mod nondim;
pub mod output;
pub mod record;
pub mod results;
pub mod run;
pub mod shapes;
pub mod solve;
pub mod summary;
pub mod verify;

pub use case::plan::{self, Point, minimize_groups, plan};
pub use case::{Case, CaseError, load_case};
pub use critical::CriticalRecord;
pub use output::{write_outputs, write_vg};
pub use record::PointRecord;
pub use results::RunOutput;
pub use run::{RunOptions, run_case};
