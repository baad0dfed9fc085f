//! Writing a run's results: `results.json`, `results.csv`, SVG plots and VTU mode shapes,
//! and while a run goes on the finished points in [`partial::PARTIAL_FILE`].
//! Every file is written atomically (a temporary file in the same directory, then renamed).

mod csv;
mod json;
pub mod partial;
mod svg;
mod vtu;

pub use csv::to_csv;
pub use json::to_json;
pub use partial::PARTIAL_FILE;
pub use svg::{STABILITY_FILE, coalescence_svg, curve_svgs, stability_svg, vg_svgs};
pub use vtu::to_vtu;

use crate::detail::PointDetail;
use crate::results::RunOutput;
use std::io;
use std::path::{Path, PathBuf};

/// An I/O error naming `path`.
fn io_error(path: &Path, e: io::Error) -> io::Error {
    io::Error::new(e.kind(), format!("cannot write {}: {e}", path.display()))
}

/// Writes `bytes` to `path` through a temporary file in the same directory.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| io_error(path, io::Error::other("not a file name")))?
        .to_string_lossy();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    std::fs::write(&tmp, bytes).map_err(|e| io_error(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io_error(path, e)
    })
}

/// Writes the results into `dir` (created if needed): `results.json`, `results.csv`, with
/// `plots` the SVGs (`beta_star_cr.svg`, `omega_star_cr.svg` for a one-key or `minimize`
/// sweep, `stability.svg` for a sweep of the prestress, `coalescence_<index>.svg` for the
/// points with details) and with `vtu` the mode shapes `modes_<index>.vtu`. Returns the
/// files written.
pub fn write_outputs(
    out: &RunOutput,
    dir: &Path,
    plots: bool,
    vtu: bool,
) -> io::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| io_error(dir, e))?;
    let mut files: Vec<(PathBuf, Vec<u8>)> = vec![
        (dir.join("results.json"), to_json(out)?.into_bytes()),
        (dir.join("results.csv"), to_csv(out).into_bytes()),
    ];
    if plots {
        for (name, svg) in curve_svgs(out)? {
            files.push((dir.join(name), svg.into_bytes()));
        }
    }
    for kind in [DetailFile::Coalescence, DetailFile::Modes] {
        if kind.wanted(plots, vtu) {
            for d in &out.details {
                files.push((dir.join(kind.name(d.index)), kind.bytes(d)?));
            }
        }
    }
    let mut written = Vec::with_capacity(files.len());
    for (path, bytes) in files {
        write_atomic(&path, &bytes)?;
        written.push(path);
    }
    Ok(written)
}

/// V-g data for the points with details (the first point, the critical points of
/// `minimize`; every point of a small sweep): their loci go into `results.json`
/// (`loci`), and with `plots` their V-g and V-f plots are written into `dir`. Returns
/// the files written.
pub fn write_vg(out: &mut RunOutput, dir: &Path, plots: bool) -> io::Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for d in &out.details {
        let Some(p) = out.points.iter_mut().find(|p| p.index == d.index) else {
            continue;
        };
        p.loci = Some(crate::record::LociRecord::new(&d.loci, &d.scales));
        if plots {
            for (name, svg) in vg_svgs(d, p)? {
                let path = dir.join(name);
                write_atomic(&path, svg.as_bytes())?;
                written.push(path);
            }
        }
    }
    Ok(written)
}

/// The per-point files of a point with details.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DetailFile {
    /// `coalescence_<index>.svg` (with plots).
    Coalescence,
    /// `modes_<index>.vtu` (with VTU output).
    Modes,
}

impl DetailFile {
    /// Whether the outputs have this file.
    pub fn wanted(self, plots: bool, vtu: bool) -> bool {
        match self {
            Self::Coalescence => plots,
            Self::Modes => vtu,
        }
    }

    /// The file name of point `index`.
    pub fn name(self, index: usize) -> String {
        match self {
            Self::Coalescence => format!("coalescence_{index}.svg"),
            Self::Modes => format!("modes_{index}.vtu"),
        }
    }

    /// The contents.
    pub fn bytes(self, d: &PointDetail) -> io::Result<Vec<u8>> {
        match self {
            Self::Coalescence => Ok(coalescence_svg(d)?.into_bytes()),
            Self::Modes => to_vtu(d),
        }
    }
}

/// Writes the per-point files of `d` that the outputs have (as [`write_outputs`] does)
/// into `dir`, which must exist.
pub fn write_detail_files(d: &PointDetail, dir: &Path, plots: bool, vtu: bool) -> io::Result<()> {
    for kind in [DetailFile::Coalescence, DetailFile::Modes] {
        if kind.wanted(plots, vtu) {
            write_atomic(&dir.join(kind.name(d.index)), &kind.bytes(d)?)?;
        }
    }
    Ok(())
}
