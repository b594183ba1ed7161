//! Stability of the first-order system, undamped natural frequencies and modes, resonance checks.
