//! Dense complex LU factorisation with partial pivoting, its solve and the 1-norm condition number.
//!
//! Golub & Van Loan, *Matrix Computations*, 4th ed., Alg. 3.4.1, on a row-major buffer. Written
//! here rather than using `nalgebra::LU` so that the ~100 harmonic solves of a case reuse stack
//! buffers (no allocation per frequency), so that the 6-DOF rigid block gets a size-specialised
//! copy (see `solve_harmonics` in [`crate::steady_state`]), and so that the 1-norm condition
//! number comes from the same factors.

use num_complex::Complex64;

fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// 1-norm of the `n×n` row-major matrix in `a`.
#[inline(always)]
pub(crate) fn norm1(a: &[Complex64], n: usize) -> f64 {
    let mut best = 0.0_f64;
    for j in 0..n {
        let mut s = 0.0;
        for i in 0..n {
            s += a[i * n + j].norm();
        }
        best = best.max(s);
    }
    best
}

/// Factor `a` in place (`P A = L U`: unit L below the diagonal, U above it, and the reciprocals
/// of U's diagonal on the diagonal); `false` when a pivot is exactly zero or not finite.
#[inline(always)]
pub(crate) fn lu_factor(a: &mut [Complex64], perm: &mut [usize], n: usize) -> bool {
    let a = &mut a[..n * n];
    for (i, p) in perm[..n].iter_mut().enumerate() {
        *p = i;
    }
    for k in 0..n {
        let mut piv = k;
        let mut best = cabs1(a[k * n + k]);
        for i in k + 1..n {
            let v = cabs1(a[i * n + k]);
            if v > best {
                best = v;
                piv = i;
            }
        }
        if best == 0.0 || !best.is_finite() {
            return false;
        }
        if piv != k {
            for j in 0..n {
                a.swap(k * n + j, piv * n + j);
            }
            perm.swap(k, piv);
        }
        let inv = 1.0 / a[k * n + k];
        // Keep the reciprocal pivot on the diagonal: the solves then multiply instead of divide.
        a[k * n + k] = inv;
        // Plain indices rather than row slices: in the size-optimised browser build a sub-slice
        // is a function call, an index only a compare.
        for i in k + 1..n {
            let l = a[i * n + k] * inv;
            a[i * n + k] = l;
            if l.re != 0.0 || l.im != 0.0 {
                for j in k + 1..n {
                    let u = a[k * n + j];
                    a[i * n + j] -= l * u;
                }
            }
        }
    }
    true
}

/// Solve `A x = b` with the factors; `b` is overwritten by `x` (`tmp` is scratch of length n).
#[inline(always)]
pub(crate) fn lu_solve(
    a: &[Complex64],
    perm: &[usize],
    n: usize,
    b: &mut [Complex64],
    tmp: &mut [Complex64],
) {
    let (a, b, tmp) = (&a[..n * n], &mut b[..n], &mut tmp[..n]);
    for i in 0..n {
        tmp[i] = b[perm[i]];
    }
    for i in 0..n {
        let mut s = tmp[i];
        for j in 0..i {
            s -= a[i * n + j] * tmp[j];
        }
        tmp[i] = s;
    }
    for i in (0..n).rev() {
        let mut s = tmp[i];
        for j in i + 1..n {
            s -= a[i * n + j] * tmp[j];
        }
        tmp[i] = s * a[i * n + i];
    }
    b.copy_from_slice(tmp);
}

/// `‖A⁻¹‖₁` from the factors, column by column (exact; n solves).
#[inline(always)]
pub(crate) fn inverse_norm1(
    a: &[Complex64],
    perm: &[usize],
    n: usize,
    col: &mut [Complex64],
    tmp: &mut [Complex64],
) -> f64 {
    let mut best = 0.0_f64;
    for j in 0..n {
        for (i, s) in col[..n].iter_mut().enumerate() {
            *s = Complex64::new(if i == j { 1.0 } else { 0.0 }, 0.0);
        }
        lu_solve(a, perm, n, col, tmp);
        best = best.max(col[..n].iter().map(|z| z.norm()).sum::<f64>());
    }
    best
}
