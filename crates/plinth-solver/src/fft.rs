//! The discrete Fourier transform of any length: radix-2 for powers of two, Bluestein's chirp for the rest, plans cached per thread.
//!
//! `forward(n)` computes `X_k = Σ_j x_j e^{−2πi jk/n}` and `inverse(n)` the same sum with
//! `e^{+2πi jk/n}`, unnormalised (the caller divides by `n` where it wants to), in place.
//!
//! * A power of two is transformed by the iterative radix-2 decimation-in-time algorithm
//!   (Cooley & Tukey 1965; in the form of Press et al., *Numerical Recipes*, 3rd ed. 2007,
//!   §12.2): the input is put in bit-reversed order, then `log₂ n` passes combine pairs of
//!   half-length transforms with the twiddle factors `e^{∓2πi k/n}`. Each twiddle is computed
//!   directly from its angle (not by repeated multiplication), so its error is one rounding.
//! * Any other length `n` by Bluestein's algorithm (Bluestein, IEEE Trans. Audio Electroacoust.
//!   18, 1970; the chirp z-transform of Rabiner, Schafer & Rader 1969): with
//!   `jk = (j² + k² − (k − j)²)/2`,
//!   `X_k = w_k Σ_j (x_j w_j) conj(w_{k−j})`, `w_j = e^{∓πi j²/n}`, a convolution done exactly by
//!   three power-of-two transforms of length `m ≥ 2n − 1`. `j²` is reduced modulo `2n` before
//!   the angle is formed, so the chirp keeps full precision for long tables.
//!
//! Written here rather than taken from `rustfft`: the two of its algorithms the solver used
//! (radix-4 and Bluestein) compiled to about 30 KB of the page's WebAssembly, a tenth of its
//! gzipped size budget; this module is a few hundred bytes, at a cost in speed measured in
//! BENCHMARKS.md ("The FFT").

use num_complex::Complex64;
use std::cell::RefCell;
use std::f64::consts::PI;
#[cfg(test)]
use std::f64::consts::TAU;
use std::rc::Rc;

/// The sign of the exponent: forward `e^{−iθ}`, inverse `e^{+iθ}`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// `X_k = Σ x_j e^{−2πi jk/n}`.
    Forward,
    /// `x_j = Σ X_k e^{+2πi jk/n}` (unnormalised).
    Inverse,
}

impl Direction {
    fn sign(self) -> f64 {
        match self {
            Direction::Forward => -1.0,
            Direction::Inverse => 1.0,
        }
    }
}

/// A planned transform of one length and direction: its twiddle factors, and for a length that is
/// not a power of two the chirp and the transformed convolution kernel.
#[derive(Debug)]
pub struct Plan {
    len: usize,
    direction: Direction,
    how: How,
}

#[derive(Debug)]
enum How {
    /// Each pass's twiddles one after the other: for the pass that joins transforms of length
    /// `h` (1, 2, 4, … n/2), `twiddles[h − 1 + k] = e^{±πi k/h}`, `k < h` (contiguous, so a
    /// long transform reads them in order).
    Radix2 { twiddles: Vec<Complex64> },
    /// The chirp `w_j`, `j < n`; the forward transform of the kernel `conj(w)` wrapped to length
    /// `m`, divided by `m`; the length-`m` forward and inverse plans.
    Bluestein {
        chirp: Vec<Complex64>,
        kernel: Vec<Complex64>,
        forward: Rc<Plan>,
        inverse: Rc<Plan>,
    },
}

impl Plan {
    /// Plan a transform of length `n` (0 and 1 are the identity).
    pub fn new(n: usize, direction: Direction) -> Plan {
        let sign = direction.sign();
        let how = if n <= 1 || n.is_power_of_two() {
            let mut twiddles = Vec::with_capacity(n.saturating_sub(1));
            let mut h = 1;
            while h < n {
                twiddles.extend(
                    (0..h).map(|k| Complex64::from_polar(1.0, sign * PI * k as f64 / h as f64)),
                );
                h *= 2;
            }
            How::Radix2 { twiddles }
        } else {
            let m = (2 * n - 1).next_power_of_two();
            let chirp: Vec<Complex64> = (0..n as u64)
                .map(|j| {
                    let r = (j * j) % (2 * n as u64);
                    Complex64::from_polar(1.0, sign * PI * r as f64 / n as f64)
                })
                .collect();
            let forward = Rc::new(Plan::new(m, Direction::Forward));
            let inverse = Rc::new(Plan::new(m, Direction::Inverse));
            let mut kernel = vec![Complex64::new(0.0, 0.0); m];
            let scale = 1.0 / m as f64;
            kernel[0] = chirp[0].conj() * scale;
            for j in 1..n {
                kernel[j] = chirp[j].conj() * scale;
                kernel[m - j] = kernel[j];
            }
            forward.process(&mut kernel);
            How::Bluestein {
                chirp,
                kernel,
                forward,
                inverse,
            }
        };
        Plan {
            len: n,
            direction,
            how,
        }
    }

    /// Transform `buf` in place; `buf.len()` must be the plan's length (a shorter or longer
    /// buffer is transformed in chunks of it, trailing values left as they are).
    pub fn process(&self, buf: &mut [Complex64]) {
        if self.len <= 1 {
            return;
        }
        for chunk in buf.chunks_exact_mut(self.len) {
            match &self.how {
                How::Radix2 { twiddles } => radix2(chunk, twiddles),
                How::Bluestein {
                    chirp,
                    kernel,
                    forward,
                    inverse,
                } => {
                    let m = kernel.len();
                    let mut work = vec![Complex64::new(0.0, 0.0); m];
                    for ((w, x), c) in work.iter_mut().zip(chunk.iter()).zip(chirp) {
                        *w = x * c;
                    }
                    forward.process(&mut work);
                    for (w, k) in work.iter_mut().zip(kernel) {
                        *w *= k;
                    }
                    inverse.process(&mut work);
                    for ((x, w), c) in chunk.iter_mut().zip(&work).zip(chirp) {
                        *x = w * c;
                    }
                }
            }
        }
    }
}

/// The radix-2 transform of `buf` (a power of two long) with its passes' `twiddles` ([`How`]).
fn radix2(buf: &mut [Complex64], twiddles: &[Complex64]) {
    let n = buf.len();
    let shift = usize::BITS - n.trailing_zeros();
    for i in 0..n {
        let j = i.reverse_bits() >> shift;
        if j > i {
            buf.swap(i, j);
        }
    }
    if n == 2 {
        let (a, b) = (buf[0], buf[1]);
        buf[0] = a + b;
        buf[1] = a - b;
        return;
    }
    // The first two passes at once (their twiddles are 1 and ∓i).
    let quarter = twiddles[2];
    for q in buf.chunks_exact_mut(4) {
        let (s0, d0) = (q[0] + q[1], q[0] - q[1]);
        let (s1, d1) = (q[2] + q[3], (q[2] - q[3]) * quarter);
        q[0] = s0 + s1;
        q[2] = s0 - s1;
        q[1] = d0 + d1;
        q[3] = d0 - d1;
    }
    let mut half = 4;
    while half < n {
        let pass = &twiddles[half - 1..2 * half - 1];
        for block in buf.chunks_exact_mut(2 * half) {
            let (low, high) = block.split_at_mut(half);
            for ((a, b), w) in low.iter_mut().zip(high.iter_mut()).zip(pass) {
                let t = *b * w;
                *b = *a - t;
                *a += t;
            }
        }
        half *= 2;
    }
}

/// Plans the cache keeps, the most recently used: a sweep or an edit uses a few lengths (the
/// grids' powers of two and each load table's own length). Unbounded, every table length ever
/// seen stayed cached (a Bluestein plan of a 65 536-value table holds several MB), in each
/// thread for its life: a page open for a long while, or the fuzzer's long run, which went
/// through 890 000 cases of many table lengths on two threads and was killed at 24 GB (the
/// likely cause; no single case of those seeds used more than 400 MB).
const MAX_PLANS: usize = 16;

thread_local! {
    /// The thread's plans, the most recently used last, at most [`MAX_PLANS`]: the many
    /// equal-size transforms of a sweep are planned once. Pure memoisation, no I/O.
    static PLANS: RefCell<Vec<Rc<Plan>>> = const { RefCell::new(Vec::new()) };
}

/// A plan of length `n` in `direction`, from the thread's cache.
pub fn plan(n: usize, direction: Direction) -> Rc<Plan> {
    PLANS.with(|plans| {
        let mut plans = plans.borrow_mut();
        if let Some(i) = plans
            .iter()
            .position(|p| p.len == n && p.direction == direction)
        {
            let hit = plans.remove(i);
            plans.push(Rc::clone(&hit));
            return hit;
        }
        if plans.len() >= MAX_PLANS {
            plans.remove(0);
        }
        let made = Rc::new(Plan::new(n, direction));
        plans.push(Rc::clone(&made));
        made
    })
}

/// A forward transform of length `n` from the thread's cache.
pub fn forward(n: usize) -> Rc<Plan> {
    plan(n, Direction::Forward)
}

/// An inverse (unnormalised) transform of length `n` from the thread's cache.
pub fn inverse(n: usize) -> Rc<Plan> {
    plan(n, Direction::Inverse)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{assert_close, Tol};

    /// The DFT summed from its definition, the index product reduced modulo `n`.
    fn by_definition(x: &[Complex64], direction: Direction) -> Vec<Complex64> {
        let n = x.len();
        (0..n)
            .map(|k| {
                x.iter()
                    .enumerate()
                    .map(|(j, v)| {
                        let angle = direction.sign() * TAU * ((j * k) % n) as f64 / n as f64;
                        v * Complex64::from_polar(1.0, angle)
                    })
                    .sum()
            })
            .collect()
    }

    #[test]
    fn every_length_transforms_as_the_dft_by_its_definition() {
        // Radix-2 for powers of two and Bluestein's algorithm for the rest, against the DFT summed
        // from its definition. Tolerance: both are round-off of sums of n terms of size ≤ 2
        // (cos + sin samples), so 1e-12 absolute for n ≤ 360 (n ε · a few).
        for n in (0..=40).chain([64, 72, 97, 144, 256, 360]) {
            let x: Vec<Complex64> = (0..n)
                .map(|j| Complex64::new((j as f64 * 0.37).cos(), (j as f64 * 1.3).sin()))
                .collect();
            for direction in [Direction::Forward, Direction::Inverse] {
                let mut fast = x.clone();
                plan(n, direction).process(&mut fast);
                for (k, (got, want)) in fast.iter().zip(by_definition(&x, direction)).enumerate() {
                    let what = format!("n = {n}, bin {k}, {direction:?}");
                    assert_close(&format!("{what} re"), got.re, want.re, Tol::abs(1e-12));
                    assert_close(&format!("{what} im"), got.im, want.im, Tol::abs(1e-12));
                }
            }
        }
    }

    #[test]
    fn a_long_transform_and_its_inverse_give_back_the_input() {
        // Round trip of 2^16 and of 3·2^14 + 1 (Bluestein, inner length 2^17) values of size ≤ 1:
        // inverse(forward(x)) = n x. Round-off grows like ε log n per pass of three transforms;
        // 1e-12 relative to n allows a hundred times that.
        for n in [1usize << 16, 3 * (1 << 14) + 1] {
            let x: Vec<Complex64> = (0..n)
                .map(|j| Complex64::new((j as f64 * 0.01).sin(), (j as f64 * 0.003).cos()))
                .collect();
            let mut y = x.clone();
            forward(n).process(&mut y);
            inverse(n).process(&mut y);
            for (j, (a, b)) in y.iter().zip(&x).enumerate().step_by(97) {
                assert_close(
                    &format!("n = {n}, {j} re"),
                    a.re / n as f64,
                    b.re,
                    Tol::abs(1e-12),
                );
                assert_close(
                    &format!("n = {n}, {j} im"),
                    a.im / n as f64,
                    b.im,
                    Tol::abs(1e-12),
                );
            }
        }
    }

    #[test]
    fn the_plan_cache_keeps_only_the_most_recent_plans() {
        for n in 2..200 {
            let _ = forward(n);
        }
        let _ = forward(7);
        PLANS.with(|p| {
            let p = p.borrow();
            assert_eq!(p.len(), MAX_PLANS);
            assert_eq!(p.last().map(|e| e.len), Some(7));
        });
    }
}
