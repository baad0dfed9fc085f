//! What a run returns: [`RunOutput`], the object `results.json` holds. Below both the
//! runner ([`crate::run`]) and the writers ([`crate::output`], [`crate::summary`],
//! [`crate::verify`]), which read it.

use crate::critical::CriticalRecord;
use crate::detail::PointDetail;
use crate::record::PointRecord;
use serde::Serialize;

/// The results of a case: `results.json` is this object.
#[derive(Debug, Clone, Serialize)]
pub struct RunOutput {
    /// The case as read, defaults filled in.
    #[serde(rename = "case")]
    pub case_json: serde_json::Value,
    /// One record per point, in sweep order.
    pub points: Vec<PointRecord>,
    /// The `minimize` results (empty without `sweep.minimize`).
    pub critical: Vec<CriticalRecord>,
    /// Swept keys in file order (the last varies fastest).
    #[serde(skip)]
    pub sweep_keys: Vec<String>,
    /// Loci and mode shapes of a few points (see [`crate::detail::DETAIL_POINTS`]), by index.
    #[serde(skip)]
    pub details: Vec<PointDetail>,
}
