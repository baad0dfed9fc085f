//! Static divergence of a panel in cylindrical bending (a beam strip), closed form.
//!
//! D w'''' + β w' = 0 on 0 ≤ x ≤ a with the leading edge x = 0 free (w'' = w''' = 0) and
//! the trailing edge x = a clamped (w = w' = 0). With u = w' and ξ = x/a, u''' = −λ u
//! (λ = β a³/D), u'(0) = u''(0) = 0 leave u = Σₖ (−λ)ᵏ ξ³ᵏ/(3k)!, and w'(a) = 0 is
//! f(λ) = Σₖ (−λ)ᵏ/(3k)! = 0; its first root is the divergence λ ≈ 6.3297. A plate of
//! any width with free side edges and ν = 0 deflects in exactly this shape (its side
//! edges carry no moment or shear then).

/// f(λ) = Σₖ (−λ)ᵏ/(3k)!, summed until the terms fall below 1e-18.
fn f(lambda: f64) -> f64 {
    let (mut sum, mut term, mut k) = (1.0f64, 1.0f64, 0u32);
    while term.abs() > 1e-18 || k < 4 {
        let j = 3.0 * f64::from(k);
        term *= -lambda / ((j + 1.0) * (j + 2.0) * (j + 3.0));
        sum += term;
        k += 1;
    }
    sum
}

/// The first root of f, λ_div = β a³/D (bisection on [1, 10] to 1e-14).
pub fn divergence_lambda() -> f64 {
    let (mut lo, mut hi) = (1.0, 10.0);
    assert!(f(lo) > 0.0 && f(hi) < 0.0);
    while hi - lo > 1e-14 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

#[test]
fn divergence_root_is_the_series_root() {
    let l = divergence_lambda();
    assert!((l - 6.329_703_110_173).abs() < 1e-9, "{l}");
    assert!(f(l).abs() < 1e-12);
}
