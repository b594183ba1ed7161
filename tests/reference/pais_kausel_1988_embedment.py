"""Pais & Kausel (1988) embedment factors of the static stiffness, typed afresh from NIST GCR
12-917-21 (2012) Table 2-3a (docs/theory.md §1.7), to give
tests/data/soil/pais_kausel_1988_embedment.csv.

Run: python3 tests/reference/pais_kausel_1988_embedment.py > tests/data/soil/pais_kausel_1988_embedment.csv
Written independently of crates/plinth-solver/src/pais_kausel.rs. Half-sides L >= B, embedment D;
modes in the source's axes (x along L).
"""

# (L/B, D/B): a square, a 2:1 and the seed's block (5.985 m by 2 m), shallow to deep.
SAMPLES = [(1.0, 0.0), (1.0, 0.25), (1.0, 1.0), (2.0, 0.5), (2.9925, 0.75), (4.0, 1.5)]

print("# Pais & Kausel (1988) embedment factors eta = K_embedded / K_surface, static, by mode.")
print("# Computed by tests/reference/pais_kausel_1988_embedment.py (NIST GCR 12-917-21 Table 2-3a).")
print("l_over_b,d_over_b,eta_x,eta_y,eta_z,eta_xx,eta_yy,eta_zz")
for lb, db in SAMPLES:
    eta_y = 1 + (0.33 + 1.34 / (1 + lb)) * db ** 0.8
    eta_x = eta_y
    eta_z = 1 + (0.25 + 0.25 / lb) * db ** 0.8
    eta_xx = 1 + db + (1.6 / (0.35 + lb)) * db ** 2
    eta_yy = 1 + db + (1.6 / (0.35 + lb ** 4)) * db ** 2
    eta_zz = 1 + (1.3 + 1.32 / lb) * db ** 0.9
    row = [lb, db, eta_x, eta_y, eta_z, eta_xx, eta_yy, eta_zz]
    print(",".join(f"{v:.12g}" for v in row))
