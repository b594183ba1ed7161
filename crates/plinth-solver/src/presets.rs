//! Built-in cases (the seed paper's examples), embedded as JSON case files.
