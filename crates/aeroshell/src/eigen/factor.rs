//! The factorization of K − σM that the shift-invert operator (K − σM)⁻¹ M applies:
//! a supernodal sparse Cholesky whose symbolic analysis is reused for every shift.

use super::default_shift;
use crate::assembly::spmm_into;
use crate::error::{Error, Result};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::matrix_free::LinOp;
use faer::reborrow::ReborrowMut;
use faer::sparse::SparseColMat;
use faer::sparse::linalg::cholesky::{
    LltRef, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::{Conj, MatMut, MatRef, Par, Side};

/// A factorization of K − σM, reusable for many solves.
#[derive(Debug)]
pub struct ShiftInvert {
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    m: SparseColMat<usize, f64>,
    shift: f64,
}

impl ShiftInvert {
    /// Factors K − σM; `shift = None` takes the default σ < 0 of [`super::modes`].
    pub fn new(
        k: &SparseColMat<usize, f64>,
        m: &SparseColMat<usize, f64>,
        shift: Option<f64>,
        par: Par,
    ) -> Result<Self> {
        let shift = shift.unwrap_or_else(|| default_shift(k, m));
        // Supernodal always: faer's flop-ratio rule picks the simplicial (scalar) kernels
        // for the 1 000-DOF shell strips, whose block solves of 8–16 columns are faster
        // on the supernodal (dense-block) kernels.
        let symbolic = factorize_symbolic_cholesky(
            k.symbolic(),
            Side::Lower,
            SymmetricOrdering::Amd,
            faer::sparse::linalg::cholesky::CholeskySymbolicParams {
                supernodal_flop_ratio_threshold:
                    faer::sparse::linalg::SupernodalThreshold::FORCE_SUPERNODAL,
                ..Default::default()
            },
        )
        .map_err(|e| Error::linalg("symbolic Cholesky of K - sigma M", e))?;
        let mut this = Self {
            symbolic,
            values: Vec::new(),
            m: m.clone(),
            shift,
        };
        this.refactor(k, shift, par)?;
        Ok(this)
    }

    /// Refactors K − σM for a new σ, reusing the symbolic analysis.
    pub(crate) fn refactor(
        &mut self,
        k: &SparseColMat<usize, f64>,
        shift: f64,
        par: Par,
    ) -> Result<()> {
        let mut a = k.clone();
        for (x, b) in a.val_mut().iter_mut().zip(self.m.val()) {
            *x -= shift * b;
        }
        let mut values = vec![0.0; self.symbolic.len_val()];
        let mut mem = MemBuffer::new(
            self.symbolic
                .factorize_numeric_llt_scratch::<f64>(par, Default::default()),
        );
        self.symbolic
            .factorize_numeric_llt(
                &mut values,
                a.as_ref(),
                Side::Lower,
                Default::default(),
                par,
                MemStack::new(&mut mem),
                Default::default(),
            )
            .map_err(|e| {
                Error::linalg(
                    "sparse Cholesky of K - sigma M (is the structure constrained?)",
                    e,
                )
            })?;
        self.values = values;
        self.shift = shift;
        Ok(())
    }

    /// The shift σ.
    pub(crate) fn shift(&self) -> f64 {
        self.shift
    }

    /// Solves (K − σM) x = b in place.
    pub fn solve_in_place(&self, rhs: MatMut<'_, f64>, par: Par) {
        let mut mem = MemBuffer::new(
            self.symbolic
                .solve_in_place_scratch::<f64>(rhs.ncols(), par),
        );
        LltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            par,
            MemStack::new(&mut mem),
        );
    }
}

impl LinOp<f64> for ShiftInvert {
    fn apply_scratch(&self, rhs_ncols: usize, par: Par) -> StackReq {
        self.symbolic.solve_in_place_scratch::<f64>(rhs_ncols, par)
    }
    fn nrows(&self) -> usize {
        self.m.nrows()
    }
    fn ncols(&self) -> usize {
        self.m.ncols()
    }
    fn apply(
        &self,
        mut out: MatMut<'_, f64>,
        rhs: MatRef<'_, f64>,
        par: Par,
        stack: &mut MemStack,
    ) {
        spmm_into(&self.m, rhs, out.rb_mut());
        LltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            out,
            par,
            stack,
        );
    }
    fn conj_apply(
        &self,
        out: MatMut<'_, f64>,
        rhs: MatRef<'_, f64>,
        par: Par,
        stack: &mut MemStack,
    ) {
        self.apply(out, rhs, par, stack)
    }
}
