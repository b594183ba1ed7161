//! Bessel and Hankel functions of complex argument, as needed by the plane-strain soil reactions.
