"""Pais & Kausel (1988) surface impedances, typed afresh from NIST GCR 12-917-21 (2012) Table 2-3a
(docs/theory.md §1.7), to give tests/data/soil/pais_kausel_1988_hand_values.csv.

Run: python3 tests/reference/pais_kausel_1988.py > tests/data/soil/pais_kausel_1988_hand_values.csv
Written independently of crates/plinth-solver/src/pais_kausel.rs: the damping ratios beta are
computed as the table prints them (beta = [...] a0 / (2 alpha)) and turned into c = 2 alpha beta / a0
only at the end, so a slip in the solver's simplification would show.
"""
from math import sqrt


def pk(lb, nu, a0):
    psi = min(sqrt(2 * (1 - nu) / (1 - 2 * nu)), 2.5)
    kz = (3.1 * lb ** 0.75 + 1.6) / (1 - nu)
    ky = (6.8 * lb ** 0.65 + 0.8 * lb + 1.6) / (2 - nu)
    kx = (6.8 * lb ** 0.65 + 2.4) / (2 - nu)
    kzz = 4.25 * lb ** 2.45 + 4.06
    kyy = (3.73 * lb ** 2.4 + 0.27) / (1 - nu)
    kxx = (3.2 * lb + 0.8) / (1 - nu)
    az = 1 - (0.4 + 0.2 / lb) * a0 ** 2 / (10 / (1 + 3 * (lb - 1)) + a0 ** 2)
    axx = 1 - (0.55 + 0.01 * sqrt(lb - 1)) * a0 ** 2 / (2.4 - 0.4 / lb ** 3 + a0 ** 2)
    ayy = 1 - 0.55 * a0 ** 2 / (0.6 + 1.4 / lb ** 3 + a0 ** 2)
    azz = 1 - (0.33 - 0.03 * sqrt(lb - 1)) * a0 ** 2 / (0.8 / (1 + 0.33 * (lb - 1)) + a0 ** 2)
    bz = (4 * psi * lb / kz) * a0 / (2 * az)
    bx = (4 * lb / kx) * a0 / 2
    by = (4 * lb / ky) * a0 / 2
    bxx = ((4 * psi / 3) * lb * a0 ** 2 / (kxx * (2.2 - 0.4 / lb ** 3 + a0 ** 2))) * a0 / (2 * axx)
    byy = ((4 * psi / 3) * lb ** 3 * a0 ** 2 / (kyy * (1.8 / (1 + 1.75 * (lb - 1)) + a0 ** 2))) * a0 / (2 * ayy)
    bzz = ((4 / 3) * (lb ** 3 + lb) * a0 ** 2 / (kzz * (1.4 / (1 + 3 * (lb - 1) ** 0.7) + a0 ** 2))) * a0 / (2 * azz)
    k = [1.0, 1.0, az, axx, ayy, azz]
    beta = [bx, by, bz, bxx, byy, bzz]
    c = [2 * k[i] * beta[i] / a0 for i in range(6)]
    return [kx, ky, kz, kxx, kyy, kzz], k, c


print("# Pais & Kausel (1988) surface impedances of a rigid rectangle, 2L x 2B, L >= B, a0 = omega B / Vs.")
print("# Computed by tests/reference/pais_kausel_1988.py from NIST GCR 12-917-21 (2012) Table 2-3a as")
print("# docs/theory.md §1.7 transcribes it. Modes in the source's axes (x along L): x, y, z, xx, yy, zz.")
print("# static: K over G B (translation) or G B^3 (rotation); alpha: K(a0)/K; c = 2 alpha beta / a0 (C = K c B / Vs).")
print("l_over_b,nu,a0,mode,static,alpha,c")
for lb in (1.0, 2.0, 5.0):
    for nu in (1 / 3, 0.45):
        for a0 in (0.5, 1.5):
            s, k, c = pk(lb, nu, a0)
            for i, m in enumerate(["x", "y", "z", "xx", "yy", "zz"]):
                print(f"{lb},{nu!r},{a0},{m},{s[i]!r},{k[i]!r},{c[i]!r}")
