//! A built-in time integrator, the independent cross-check of the Fourier steady state.
