//! Novak's single-pile stiffness and damping constants f_7, f_9, f_11, f_18, f_T computed from theory.
