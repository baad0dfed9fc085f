//! Eigenvalues (no vectors) of a small dense real nonsymmetric matrix: the kernel of
//! the flutter march, which solves Ω² + β K̄a (n ≈ 8 … 240) dozens of times a search.
//!
//! Three steps, each on a row-major copy held in a reusable [`NonsymmetricWork`]:
//!
//! 1. **Balancing** (Parlett–Reinsch): a diagonal similarity D⁻¹ A D with D of powers
//!    of 2 (so exact) that makes each off-diagonal row and column 1-norm comparable.
//!    It shrinks ‖A‖ and with it the backward error ε‖A‖ of the QR iteration on badly
//!    scaled matrices; the eigenvalues are unchanged.
//! 2. **Hessenberg reduction** by Householder reflectors Pₖ = I − τ v vᵀ (orthogonal, so
//!    backward stable): H = Qᵀ A Q upper Hessenberg, 10/3 n³ flops.
//! 3. **Francis implicit double-shift QR** (Golub & Van Loan Alg. 7.5.1–7.5.2): each
//!    sweep takes the shifts σ, σ̄ = eigenvalues of the trailing 2 × 2 of the active
//!    window, forms the first column of (H − σI)(H − σ̄I) (real), and chases the 3 × 3
//!    bulge down the window with 3-element reflectors. Only the active window
//!    [l, i] × [l, i] is updated (no Schur form outside it, no accumulated Q), which is
//!    all eigenvalues need. A subdiagonal is set to zero when it is negligible,
//!    |h_{k,k−1}| ≤ ε (|h_{k−1,k−1}| + |h_{kk}|) with the Ahues–Tisseur refinement;
//!    1 × 1 and 2 × 2 blocks deflate; an exceptional shift after 10 and 20 sweeps
//!    without deflation breaks cycles, and 30 · max(n, 10) sweeps in total is an error.
//!
//! Because the copy is read from faer's column-major storage as row-major, the kernel
//! works on Aᵀ, which has the same spectrum. A complex pair comes out of a standardised
//! 2 × 2 block as a ± ib exactly (same real part, opposite imaginary parts).

use crate::error::{Error, Result};
use faer::{MatRef, c64};

/// Unit round-off spacing ε = 2⁻⁵².
const ULP: f64 = f64::EPSILON;
/// Smallest normal number.
const SAFMIN: f64 = f64::MIN_POSITIVE;

/// Reusable buffers of [`eigenvalues_into`]: one per caller (e.g. per march), so that
/// repeated solves of one size allocate nothing.
#[derive(Debug, Clone, Default)]
pub struct NonsymmetricWork {
    /// The matrix being reduced, row-major n × n.
    h: Vec<f64>,
    /// Householder vector of the Hessenberg reduction.
    v: Vec<f64>,
    /// Row accumulator vᵀ H of the Hessenberg reduction.
    w: Vec<f64>,
}

impl NonsymmetricWork {
    /// Empty buffers (they grow on the first solve).
    pub fn new() -> Self {
        Self::default()
    }
}

/// Eigenvalues of the square real matrix `a` into `out` (cleared first; n entries, a
/// complex pair as two adjacent exactly conjugate entries). The order is that of the
/// diagonal of the real Schur form, not sorted.
///
/// Errors: a non-square or non-finite input, or no convergence within 30 · max(n, 10)
/// QR sweeps.
pub fn eigenvalues_into(
    a: MatRef<'_, f64>,
    work: &mut NonsymmetricWork,
    out: &mut Vec<c64>,
) -> Result<()> {
    let n = a.nrows();
    out.clear();
    if a.ncols() != n {
        return Err(Error::linalg(
            "nonsymmetric eigenvalues",
            format!("matrix is {} x {}, not square", n, a.ncols()),
        ));
    }
    if n == 0 {
        return Ok(());
    }
    // Column j of A is row j of Aᵀ: copy columns into rows.
    let h = &mut work.h;
    h.clear();
    h.resize(n * n, 0.0);
    for (j, row) in h.chunks_exact_mut(n).enumerate() {
        let col = a.col(j);
        match col.try_as_col_major() {
            Some(c) => row.copy_from_slice(c.as_slice()),
            None => {
                for (i, x) in row.iter_mut().enumerate() {
                    *x = col[i];
                }
            }
        }
    }
    if !h.iter().all(|x| x.is_finite()) {
        return Err(Error::linalg(
            "nonsymmetric eigenvalues",
            "matrix has a NaN or infinite entry",
        ));
    }
    work.v.resize(n, 0.0);
    work.w.resize(n, 0.0);
    balance(h, n);
    hessenberg(h, n, &mut work.v, &mut work.w);
    out.resize(n, c64::new(0.0, 0.0));
    hqr(h, n, out)
}

/// Eigenvalues of `a` in a fresh workspace (see [`eigenvalues_into`]).
pub(crate) fn nonsymmetric_eigenvalues(a: MatRef<'_, f64>) -> Result<Vec<c64>> {
    let mut out = Vec::with_capacity(a.nrows());
    eigenvalues_into(a, &mut NonsymmetricWork::new(), &mut out)?;
    Ok(out)
}

/// Parlett–Reinsch balancing in place: for each index i with off-diagonal column and
/// row 1-norms c and r, the power of 2 f nearest to √(r / c) scales column i by f and
/// row i by 1/f when that cuts c + r by at least 5 %; repeated until nothing changes.
/// No permutations (isolated eigenvalues deflate in the QR iteration at once).
fn balance(h: &mut [f64], n: usize) {
    const RADIX: f64 = 2.0;
    // Bounds on the scaling so that no entry can overflow or underflow through it.
    const FMAX: f64 = 1e150;
    const FMIN: f64 = 1e-150;
    for _ in 0..100 {
        let mut changed = false;
        for i in 0..n {
            let mut c = 0.0;
            let mut r = 0.0;
            for (j, row) in h.chunks_exact(n).enumerate() {
                if j != i {
                    c += row[i].abs();
                }
            }
            for (j, x) in h[i * n..(i + 1) * n].iter().enumerate() {
                if j != i {
                    r += x.abs();
                }
            }
            if c == 0.0 || r == 0.0 || !(c + r).is_finite() {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let mut g = r / RADIX;
            while c < g && f < FMAX {
                f *= RADIX;
                c *= RADIX * RADIX;
            }
            g = r * RADIX;
            while c >= g && f > FMIN {
                f /= RADIX;
                c /= RADIX * RADIX;
            }
            if (c + r) / f < 0.95 * s {
                changed = true;
                let g = 1.0 / f;
                for x in &mut h[i * n..(i + 1) * n] {
                    *x *= g;
                }
                for row in h.chunks_exact_mut(n) {
                    row[i] *= f;
                }
            }
        }
        if !changed {
            break;
        }
    }
}

/// ‖x‖₂, rescaled when the plain sum of squares would under- or overflow.
fn norm2(x: &[f64]) -> f64 {
    let ss = dot(x, x);
    if ss.is_finite() && ss > 1e-280 {
        return ss.sqrt();
    }
    let m = x.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    let inv = 1.0 / m;
    m * x.iter().map(|a| (a * inv) * (a * inv)).sum::<f64>().sqrt()
}

/// x · y with four partial sums (vectorisable, deterministic).
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let xc = x.chunks_exact(4);
    let yc = y.chunks_exact(4);
    let (xr, yr) = (xc.remainder(), yc.remainder());
    for (a, b) in xc.zip(yc) {
        acc[0] += a[0] * b[0];
        acc[1] += a[1] * b[1];
        acc[2] += a[2] * b[2];
        acc[3] += a[3] * b[3];
    }
    let mut s = (acc[0] + acc[2]) + (acc[1] + acc[3]);
    for (a, b) in xr.iter().zip(yr) {
        s += a * b;
    }
    s
}

/// The Householder reflector P = I − τ v vᵀ (v₀ = 1) with P x = β e₀: on return
/// x[1..] holds v[1..]; gives (β, τ). τ = 0 (P = I) when x[1..] is already zero.
/// β = −sign(x₀) ‖x‖ (the sign that avoids cancellation in x₀ − β).
fn reflector(x: &mut [f64]) -> (f64, f64) {
    let alpha = x[0];
    let tail = dot(&x[1..], &x[1..]);
    // Plain sums of squares unless they could have under- or overflowed (then the
    // scaled norm): the QR sweep calls this at every bulge step, libm hypot is slow.
    let norm = if tail == 0.0 {
        return (alpha, 0.0);
    } else if tail > 1e-280 && tail < 1e280 && alpha.abs() < 1e140 {
        (alpha * alpha + tail).sqrt()
    } else {
        let xnorm = norm2(&x[1..]);
        if xnorm == 0.0 {
            return (alpha, 0.0);
        }
        alpha.hypot(xnorm)
    };
    let beta = -norm.copysign(alpha);
    let tau = (beta - alpha) / beta;
    let scal = 1.0 / (alpha - beta);
    for t in &mut x[1..] {
        *t *= scal;
    }
    (beta, tau)
}

/// √(a² + b²) without overflow.
fn hypot(a: f64, b: f64) -> f64 {
    a.hypot(b)
}

/// Householder reduction to upper Hessenberg form in place (row-major): for column k
/// the reflector P (acting on rows k+1 … n−1) zeroes h[k+2.., k], then H ← P H P.
/// `v`, `w`: scratch of length n.
fn hessenberg(h: &mut [f64], n: usize, v: &mut [f64], w: &mut [f64]) {
    for k in 0..n.saturating_sub(2) {
        let m = n - k - 1;
        let v = &mut v[..m];
        let w = &mut w[..m];
        for (t, row) in h[(k + 1) * n..].chunks_exact(n).enumerate() {
            v[t] = row[k];
        }
        let (beta, tau) = reflector(v);
        if tau == 0.0 {
            continue;
        }
        v[0] = 1.0;
        for (t, row) in h[(k + 1) * n..].chunks_exact_mut(n).enumerate() {
            row[k] = if t == 0 { beta } else { 0.0 };
        }
        // Left: rows k+1.., columns k+1..: H ← H − τ v (vᵀ H).
        // w = vᵀ H, four rows per pass over w.
        w.fill(0.0);
        let rows = &h[(k + 1) * n..];
        let quads = rows.chunks_exact(4 * n);
        let rest = quads.remainder();
        for (q, vq) in quads.zip(v.chunks_exact(4)) {
            let (r0, r1, r2, r3) = (
                &q[k + 1..n],
                &q[n + k + 1..2 * n],
                &q[2 * n + k + 1..3 * n],
                &q[3 * n + k + 1..4 * n],
            );
            let (a, b, c, d) = (vq[0], vq[1], vq[2], vq[3]);
            for ((((wj, &x0), &x1), &x2), &x3) in w.iter_mut().zip(r0).zip(r1).zip(r2).zip(r3) {
                *wj += (a * x0 + b * x1) + (c * x2 + d * x3);
            }
        }
        for (row, &vt) in rest.chunks_exact(n).zip(&v[m - m % 4..]) {
            for (wj, &x) in w.iter_mut().zip(&row[k + 1..]) {
                *wj += vt * x;
            }
        }
        for (row, &vt) in h[(k + 1) * n..].chunks_exact_mut(n).zip(v.iter()) {
            let c = tau * vt;
            for (x, &wj) in row[k + 1..].iter_mut().zip(w.iter()) {
                *x -= c * wj;
            }
        }
        // Right: all rows, columns k+1..: H ← H − τ (H v) vᵀ.
        for row in h.chunks_exact_mut(n) {
            let r = &mut row[k + 1..];
            let c = tau * dot(r, v);
            for (x, &vj) in r.iter_mut().zip(v.iter()) {
                *x -= c * vj;
            }
        }
    }
}

/// Eigenvalues of the real 2 × 2 [[a, b], [c, d]] via its standardised Schur form
/// (a rotation makes the diagonal equal when the pair is complex): a complex pair is
/// returned as (p + iq, p − iq) exactly; real ones without cancellation (the larger
/// root from p ± √(p² + bc), p = (a − d)/2, the other from the product).
fn eig2(a: f64, b: f64, c: f64, d: f64) -> (c64, c64) {
    let real = |x: f64, y: f64| (c64::new(x, 0.0), c64::new(y, 0.0));
    if c == 0.0 || b == 0.0 {
        return real(a, d);
    }
    if a - d == 0.0 && b.signum() != c.signum() {
        let q = b.abs().sqrt() * c.abs().sqrt();
        return (c64::new(a, q), c64::new(a, -q));
    }
    let temp = a - d;
    let p = 0.5 * temp;
    let bcmax = b.abs().max(c.abs());
    let bcmis = b.abs().min(c.abs()) * b.signum() * c.signum();
    let scale = p.abs().max(bcmax);
    let z = p / scale * p + bcmax / scale * bcmis;
    if z >= 4.0 * ULP {
        // Real and distinct.
        let z = p + (scale.sqrt() * z.sqrt()).copysign(p);
        return real(d + z, d - bcmax / z * bcmis);
    }
    // Complex or nearly equal real: the rotation [cs −sn; sn cs] that equalises the
    // diagonal.
    let sigma = b + c;
    let tau = hypot(sigma, temp);
    let cs = (0.5 * (1.0 + sigma.abs() / tau)).sqrt();
    let sn = -(p / (tau * cs)) * if sigma >= 0.0 { 1.0 } else { -1.0 };
    // [aa bb; cc dd] = [a b; c d] [cs −sn; sn cs]
    let (aa, bb) = (a * cs + b * sn, -a * sn + b * cs);
    let (cc, dd) = (c * cs + d * sn, -c * sn + d * cs);
    // [a b; c d] = [cs sn; −sn cs] [aa bb; cc dd]
    let b = bb * cs + dd * sn;
    let c = -aa * sn + cc * cs;
    let m = 0.5 * ((aa * cs + cc * sn) + (-bb * sn + dd * cs));
    if c == 0.0 || b == 0.0 {
        return real(m, m);
    }
    if b.signum() == c.signum() {
        let q = (b.abs().sqrt() * c.abs().sqrt()).copysign(c);
        return real(m + q, m - q);
    }
    let q = b.abs().sqrt() * c.abs().sqrt();
    (c64::new(m, q), c64::new(m, -q))
}

/// Francis double-shift QR on the upper Hessenberg `h` (row-major n × n), eigenvalues
/// only, into `out` (length n) at the positions of the diagonal blocks.
fn hqr(h: &mut [f64], n: usize, out: &mut [c64]) -> Result<()> {
    let smlnum = SAFMIN * (n as f64 / ULP);
    let itmax = 30 * n.max(10);
    let mut sweeps = 0usize;
    // Active window [l, i]; `hi = i + 1` rows remain.
    let mut hi = n;
    let mut its = 0usize;
    let mut l = 0usize;
    let at = |i: usize, j: usize| i * n + j;
    while hi > 0 {
        let i = hi - 1;
        // Look for a negligible subdiagonal h[k, k−1] in (l, i].
        let mut k = i;
        while k > l {
            let sub = h[at(k, k - 1)].abs();
            if sub <= smlnum {
                break;
            }
            let (hkk, hk1) = (h[at(k, k)], h[at(k - 1, k - 1)]);
            let mut tst = hk1.abs() + hkk.abs();
            if tst == 0.0 {
                if k >= 2 {
                    tst += h[at(k - 1, k - 2)].abs();
                }
                if k + 1 < n {
                    tst += h[at(k + 1, k)].abs();
                }
            }
            if sub <= ULP * tst {
                // Ahues & Tisseur: negligible against the 2 × 2 it sits in.
                let sup = h[at(k - 1, k)].abs();
                let (ab, ba) = (sub.max(sup), sub.min(sup));
                let diff = (hk1 - hkk).abs();
                let (aa, bb) = (hkk.abs().max(diff), hkk.abs().min(diff));
                let s = aa + ab;
                if ba * (ab / s) <= smlnum.max(ULP * (bb * (aa / s))) {
                    break;
                }
            }
            k -= 1;
        }
        l = k;
        if l > 0 {
            h[at(l, l - 1)] = 0.0;
        }
        if l == i {
            out[i] = c64::new(h[at(i, i)], 0.0);
            hi = i;
            its = 0;
            l = 0;
            continue;
        }
        if l + 1 == i {
            let (e1, e2) = eig2(
                h[at(i - 1, i - 1)],
                h[at(i - 1, i)],
                h[at(i, i - 1)],
                h[at(i, i)],
            );
            out[i - 1] = e1;
            out[i] = e2;
            hi = i - 1;
            its = 0;
            l = 0;
            continue;
        }
        if sweeps >= itmax {
            return Err(Error::linalg(
                "nonsymmetric eigenvalues",
                format!(
                    "QR iteration did not converge in {itmax} sweeps ({} of {n} eigenvalues found)",
                    n - hi
                ),
            ));
        }
        sweeps += 1;
        its += 1;
        // Shifts: the eigenvalues of the trailing 2 × 2, or an exceptional pair.
        let (h11, h12, h21, h22) = if its == 10 {
            let s = h[at(l + 1, l)].abs() + h[at(l + 2, l + 1)].abs();
            let h11 = 0.75 * s + h[at(l, l)];
            (h11, -0.4375 * s, s, h11)
        } else if its == 20 {
            let s = h[at(i, i - 1)].abs() + h[at(i - 1, i - 2)].abs();
            let h11 = 0.75 * s + h[at(i, i)];
            (h11, -0.4375 * s, s, h11)
        } else {
            (
                h[at(i - 1, i - 1)],
                h[at(i - 1, i)],
                h[at(i, i - 1)],
                h[at(i, i)],
            )
        };
        let s = h11.abs() + h12.abs() + h21.abs() + h22.abs();
        let (rt1r, rt1i, rt2r, rt2i) = if s == 0.0 {
            (0.0, 0.0, 0.0, 0.0)
        } else {
            let (h11, h12, h21, h22) = (h11 / s, h12 / s, h21 / s, h22 / s);
            let tr = 0.5 * (h11 + h22);
            let det = (h11 - tr) * (h22 - tr) - h12 * h21;
            let rtdisc = det.abs().sqrt();
            if det >= 0.0 {
                (tr * s, rtdisc * s, tr * s, -rtdisc * s)
            } else {
                // Real: both shifts at the root nearer h22.
                let (r1, r2) = (tr + rtdisc, tr - rtdisc);
                let r = if (r1 - h22).abs() <= (r2 - h22).abs() {
                    r1
                } else {
                    r2
                };
                (r * s, 0.0, r * s, 0.0)
            }
        };
        // First column of (H − σ₁)(H − σ₂) at the lowest m where the bulge may start:
        // two consecutive small subdiagonals split the window implicitly.
        let mut m = i - 2;
        let mut v = [0.0f64; 3];
        loop {
            let hmm = h[at(m, m)];
            let sub = h[at(m + 1, m)];
            let s = (hmm - rt2r).abs() + rt2i.abs() + sub.abs();
            let h21s = sub / s;
            v[0] = h21s * h[at(m, m + 1)] + (hmm - rt1r) * ((hmm - rt2r) / s) - rt1i * (rt2i / s);
            v[1] = h21s * (hmm + h[at(m + 1, m + 1)] - rt1r - rt2r);
            v[2] = h21s * h[at(m + 2, m + 1)];
            let s = v[0].abs() + v[1].abs() + v[2].abs();
            if s > 0.0 {
                for x in &mut v {
                    *x /= s;
                }
            }
            if m == l {
                break;
            }
            let h00 = h[at(m, m - 1)].abs() * (v[1].abs() + v[2].abs());
            let h01 = ULP
                * v[0].abs()
                * (h[at(m - 1, m - 1)].abs() + hmm.abs() + h[at(m + 1, m + 1)].abs());
            if h00 <= h01 {
                break;
            }
            m -= 1;
        }
        // Chase the bulge from m down to the bottom of the window.
        for k in m..i {
            let nr = 3.min(i - k + 1);
            if k > m {
                for (t, x) in v[..nr].iter_mut().enumerate() {
                    *x = h[at(k + t, k - 1)];
                }
            }
            let (beta, t1) = reflector(&mut v[..nr]);
            if k > m {
                h[at(k, k - 1)] = beta;
                h[at(k + 1, k - 1)] = 0.0;
                if nr == 3 {
                    h[at(k + 2, k - 1)] = 0.0;
                }
            } else if m > l {
                // The reflector acts on column m − 1 only through h[m, m−1]; written as
                // a product so that underflowing v[1], v[2] do no harm.
                h[at(k, k - 1)] *= 1.0 - t1;
            }
            if t1 == 0.0 {
                continue;
            }
            let v2 = v[1];
            let t2 = t1 * v2;
            if nr == 3 {
                let v3 = v[2];
                let t3 = t1 * v3;
                // Rows k … k+2, columns k … i.
                let (r0, rest) = h[k * n..(k + 3) * n].split_at_mut(n);
                let (r1, r2) = rest.split_at_mut(n);
                for ((a, b), c) in r0[k..=i].iter_mut().zip(&mut r1[k..=i]).zip(&mut r2[k..=i]) {
                    let sum = *a + v2 * *b + v3 * *c;
                    *a -= sum * t1;
                    *b -= sum * t2;
                    *c -= sum * t3;
                }
                // Columns k … k+2, rows l … min(k+3, i).
                let last = (k + 3).min(i);
                for row in h[l * n..(last + 1) * n].chunks_exact_mut(n) {
                    if let [a, b, c] = &mut row[k..k + 3] {
                        let sum = *a + v2 * *b + v3 * *c;
                        *a -= sum * t1;
                        *b -= sum * t2;
                        *c -= sum * t3;
                    }
                }
            } else {
                let (r0, r1) = h[k * n..(k + 2) * n].split_at_mut(n);
                for (a, b) in r0[k..=i].iter_mut().zip(&mut r1[k..=i]) {
                    let sum = *a + v2 * *b;
                    *a -= sum * t1;
                    *b -= sum * t2;
                }
                for row in h[l * n..(i + 1) * n].chunks_exact_mut(n) {
                    if let [a, b] = &mut row[k..k + 2] {
                        let sum = *a + v2 * *b;
                        *a -= sum * t1;
                        *b -= sum * t2;
                    }
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::Mat;

    /// Deterministic uniform numbers in [−1, 1) (xorshift64*).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            let x = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d);
            (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

    fn random(n: usize, seed: u64) -> Mat<f64> {
        let mut r = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
        Mat::from_fn(n, n, |_, _| r.next())
    }

    fn ours(a: &Mat<f64>) -> Vec<c64> {
        let e = nonsymmetric_eigenvalues(a.as_ref()).expect("eigenvalues");
        assert_eq!(e.len(), a.nrows());
        e
    }

    /// Largest distance from each of `got` to a distinct entry of `want` (greedy,
    /// nearest pairs first).
    fn spectrum_distance(got: &[c64], want: &[c64]) -> f64 {
        assert_eq!(got.len(), want.len());
        let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
        for (i, g) in got.iter().enumerate() {
            for (j, w) in want.iter().enumerate() {
                pairs.push(((g - w).norm(), i, j));
            }
        }
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (mut ui, mut uj) = (vec![false; got.len()], vec![false; got.len()]);
        let mut worst = 0.0f64;
        let mut matched = 0;
        for (d, i, j) in pairs {
            if !ui[i] && !uj[j] {
                ui[i] = true;
                uj[j] = true;
                worst = worst.max(d);
                matched += 1;
            }
        }
        assert_eq!(matched, got.len());
        worst
    }

    fn norm(a: &Mat<f64>) -> f64 {
        a.norm_l2().max(f64::MIN_POSITIVE)
    }

    /// Complex entries come in adjacent, exactly conjugate pairs.
    fn assert_conjugate_pairs(e: &[c64]) {
        let mut k = 0;
        while k < e.len() {
            if e[k].im != 0.0 {
                assert!(k + 1 < e.len(), "unpaired complex {:?}", e[k]);
                assert_eq!(e[k].re, e[k + 1].re, "{:?} {:?}", e[k], e[k + 1]);
                assert_eq!(e[k].im, -e[k + 1].im, "{:?} {:?}", e[k], e[k + 1]);
                k += 2;
            } else {
                k += 1;
            }
        }
    }

    #[test]
    fn random_matrices_match_faer() {
        for &n in &[1usize, 2, 3, 5, 17, 60, 150] {
            for seed in 0..3 {
                let a = random(n, 1000 * n as u64 + seed);
                let got = ours(&a);
                let want: Vec<c64> = a.eigenvalues().unwrap();
                let d = spectrum_distance(&got, &want);
                assert!(
                    d <= 1e-10 * norm(&a),
                    "n = {n}, seed {seed}: distance {d:e}"
                );
                assert_conjugate_pairs(&got);
            }
        }
    }

    #[test]
    fn diagonal_and_triangular_are_exact() {
        let n = 9;
        let d: Vec<f64> = (0..n).map(|i| (i as f64 - 3.5) * 1.25).collect();
        let diag = Mat::from_fn(n, n, |i, j| if i == j { d[i] } else { 0.0 });
        let want: Vec<c64> = d.iter().map(|&x| c64::new(x, 0.0)).collect();
        assert_eq!(spectrum_distance(&ours(&diag), &want), 0.0);
        let mut r = Rng(7);
        let upper = Mat::from_fn(n, n, |i, j| match i.cmp(&j) {
            std::cmp::Ordering::Equal => d[i],
            std::cmp::Ordering::Less => r.next(),
            std::cmp::Ordering::Greater => 0.0,
        });
        let got = ours(&upper);
        assert!(spectrum_distance(&got, &want) <= 1e-14 * norm(&upper));
        assert!(got.iter().all(|z| z.im == 0.0));
    }

    #[test]
    fn rotation_blocks_give_exact_conjugate_pairs() {
        // Blocks [[a, b], [−b, a]] → a ± ib, hidden by an orthogonal similarity.
        let blocks = [(1.0, 2.0), (-0.5, 0.25), (3.0, 1e-3)];
        let n = 2 * blocks.len() + 1;
        let b = Mat::from_fn(n, n, |i, j| {
            if i == n - 1 || j == n - 1 {
                return if i == j { 7.0 } else { 0.0 };
            }
            let (p, q) = blocks[i / 2];
            match (i / 2 == j / 2, i % 2, j % 2) {
                (true, 0, 0) | (true, 1, 1) => p,
                (true, 0, 1) => q,
                (true, 1, 0) => -q,
                _ => 0.0,
            }
        });
        // Q B Qᵀ with a random orthogonal Q.
        let q = random(n, 11).qr().compute_Q();
        let a = &q * &b * q.transpose();
        let mut want: Vec<c64> = blocks
            .iter()
            .flat_map(|&(p, q)| [c64::new(p, q), c64::new(p, -q)])
            .collect();
        want.push(c64::new(7.0, 0.0));
        let got = ours(&a);
        assert_conjugate_pairs(&got);
        assert!(
            spectrum_distance(&got, &want) <= 1e-12 * norm(&a),
            "{got:?}"
        );
        assert_eq!(got.iter().filter(|z| z.im != 0.0).count(), 6);
        // A bare 2 × 2 rotation.
        let rot = Mat::from_fn(2, 2, |i, j| [[0.6, -0.8], [0.8, 0.6]][i][j]);
        let got = ours(&rot);
        assert_conjugate_pairs(&got);
        assert!(spectrum_distance(&got, &[c64::new(0.6, 0.8), c64::new(0.6, -0.8)]) < 1e-15);
    }

    #[test]
    fn companion_matrix_roots() {
        // p(x) = Π (x − r) with roots −3, −1, 0.5, 2, 4 and the pair 1 ± 2i.
        let real = [-3.0, -1.0, 0.5, 2.0, 4.0];
        // Coefficients, highest first, of the monic product.
        let mut c = vec![1.0f64];
        let mul = |c: &Vec<f64>, q: &[f64]| {
            let mut o = vec![0.0; c.len() + q.len() - 1];
            for (i, a) in c.iter().enumerate() {
                for (j, b) in q.iter().enumerate() {
                    o[i + j] += a * b;
                }
            }
            o
        };
        for r in real {
            c = mul(&c, &[1.0, -r]);
        }
        c = mul(&c, &[1.0, -2.0, 5.0]);
        let n = c.len() - 1;
        let a = Mat::from_fn(n, n, |i, j| {
            if i == 0 {
                -c[j + 1]
            } else if i == j + 1 {
                1.0
            } else {
                0.0
            }
        });
        let mut want: Vec<c64> = real.iter().map(|&r| c64::new(r, 0.0)).collect();
        want.push(c64::new(1.0, 2.0));
        want.push(c64::new(1.0, -2.0));
        let got = ours(&a);
        assert_conjugate_pairs(&got);
        let d = spectrum_distance(&got, &want);
        assert!(d <= 1e-9, "{d:e}: {got:?}");
    }

    #[test]
    fn jordan_block_within_eps_to_the_one_over_k() {
        // A k × k Jordan block at 2: perturbations of ε move its eigenvalues by ε^(1/k).
        for k in [2usize, 3, 5] {
            let j = Mat::from_fn(k, k, |i, j| {
                if i == j {
                    2.0
                } else if j == i + 1 {
                    1.0
                } else {
                    0.0
                }
            });
            let q = random(k, 17 + k as u64).qr().compute_Q();
            let a = &q * &j * q.transpose();
            let got = ours(&a);
            let tol = 10.0 * f64::EPSILON.powf(1.0 / k as f64);
            for z in &got {
                assert!((z - c64::new(2.0, 0.0)).norm() <= tol, "k = {k}: {got:?}");
            }
            assert_conjugate_pairs(&got);
        }
    }

    #[test]
    fn zero_and_empty_matrices() {
        for n in [1usize, 2, 3, 8] {
            let got = ours(&Mat::zeros(n, n));
            assert!(got.iter().all(|z| *z == c64::new(0.0, 0.0)), "{got:?}");
        }
        assert!(
            nonsymmetric_eigenvalues(Mat::<f64>::zeros(0, 0).as_ref())
                .unwrap()
                .is_empty()
        );
        assert!(nonsymmetric_eigenvalues(Mat::<f64>::zeros(2, 3).as_ref()).is_err());
    }

    #[test]
    fn badly_scaled_rows_are_balanced() {
        // D A D⁻¹ with D = diag(10^(±6)): the same spectrum as A, norm ~10¹² larger.
        let n = 12;
        let a = random(n, 99);
        let want = ours(&a);
        let d: Vec<f64> = (0..n).map(|i| 10f64.powi(6 * (i as i32 % 3 - 1))).collect();
        let b = Mat::from_fn(n, n, |i, j| d[i] * a[(i, j)] / d[j]);
        let got = ours(&b);
        // Balancing brings the error back to ε ‖A‖, not ε ‖D A D⁻¹‖.
        let dist = spectrum_distance(&got, &want);
        assert!(dist <= 1e-12 * norm(&a), "{dist:e} vs ‖B‖ = {:e}", norm(&b));
        // The balancing itself is a similarity by powers of 2.
        let mut h: Vec<f64> = (0..n * n).map(|k| b[(k / n, k % n)]).collect();
        balance(&mut h, n);
        let hn = h.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!(hn < 1e-3 * norm(&b), "balanced norm {hn:e}");
    }

    #[test]
    fn flutter_like_matrix_with_complex_pairs() {
        // D + β S: D = diag(1, 4, 9, …), S skew-symmetric; at β large enough the lowest
        // pairs coalesce into complex pairs.
        let n = 24;
        let mut r = Rng(5);
        let mut s = Mat::<f64>::zeros(n, n);
        for i in 0..n {
            for j in i + 1..n {
                let x = r.next() / (1.0 + (j - i) as f64);
                s[(i, j)] = x;
                s[(j, i)] = -x;
            }
        }
        let beta = 12.0;
        let a = Mat::from_fn(n, n, |i, j| {
            beta * s[(i, j)]
                + if i == j {
                    ((i + 1) * (i + 1)) as f64
                } else {
                    0.0
                }
        });
        let got = ours(&a);
        let want: Vec<c64> = a.eigenvalues().unwrap();
        assert!(spectrum_distance(&got, &want) <= 1e-10 * norm(&a));
        assert_conjugate_pairs(&got);
        assert!(got.iter().any(|z| z.im != 0.0), "no complex pair: {got:?}");
        assert!(
            got.iter().any(|z| z.im == 0.0),
            "no real eigenvalue: {got:?}"
        );
        // The trace is kept.
        let tr: f64 = (0..n).map(|i| a[(i, i)]).sum();
        let sum: f64 = got.iter().map(|z| z.re).sum();
        assert!((tr - sum).abs() <= 1e-12 * norm(&a) * n as f64);
    }

    #[test]
    fn non_finite_input_is_an_error() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut a = random(6, 3);
            a[(2, 4)] = bad;
            assert!(nonsymmetric_eigenvalues(a.as_ref()).is_err());
        }
    }

    #[test]
    fn workspace_is_reused_across_sizes() {
        let mut w = NonsymmetricWork::new();
        let mut out = Vec::new();
        for &n in &[10usize, 4, 10, 1] {
            let a = random(n, n as u64);
            eigenvalues_into(a.as_ref(), &mut w, &mut out).unwrap();
            assert_eq!(out, ours(&a));
        }
    }
}
