//! Soil springs, mass ratios, damping ratios and dashpots of a rigid base on a half-space (seed Appendix 1).
