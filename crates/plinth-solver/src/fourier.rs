//! Fourier coefficients of periodic time laws (FFT of tables, exact harmonics) and merging of equal frequencies.
