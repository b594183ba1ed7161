//! The periodic steady state: static part, one complex solve per distinct harmonic, time history and amplitudes.
