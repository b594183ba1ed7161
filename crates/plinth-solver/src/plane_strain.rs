//! Plane-strain soil reactions S_w, S_u, S_t on a rigid disk (Novak 1974; Novak, Nogami & Aboul-Ella 1978).
