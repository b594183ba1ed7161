#!/usr/bin/env python3
"""Independent reference for the block-on-soil presets (issue 4): steady-state amplitudes at the C.G.

This is a second implementation of the same formulas as `plinth-solver` (seed paper Eqs. 1-5,
Table A1.1, Appendix 3; docs/theory.md §1.1, §1.2, §1.8), written by its own code path so that the
Rust test `tests/tests/all/block_reference.rs` can compare the two within 0.5 %:

* mass properties by explicit sums over the units (not the parallel-axis tensor helper);
* the 6x6 stiffness and damping matrices from the printed entries of docs/theory.md §1.8 written out
  term by term (not T^T K_A T);
* loads moved to the C.G. by an explicit cross product;
* Fourier coefficients of each table by explicit cosine/sine sums (trigonometric interpolation of
  the samples, the Nyquist term with half weight), not an FFT;
* one dense complex solve per harmonic with numpy, and the time history summed on a fine grid.

Inputs: the seed's tables as printed, `tests/data/block/seed_table_a3_2.csv` and `..._a3_3.csv`.
Outputs: `tests/data/block/reference_amplitudes.csv` (amplitudes at the C.G. for several G, with
and without products of inertia) and `tests/data/block/reference_constants.csv` (mass properties
and soil constants of both presets at the default G = 0.5e7 kgf/m^2).

Regenerate (numpy >= 1.20; `pip install numpy`), from the repository root:

    python3 tests/reference/block_reference.py

Units: SI inside (N, m, kg, s, rad); the seed's kgf is 9.80665 N.
"""

import csv
import math
import os

import numpy as np

KGF = 9.80665  # N per kgf (standard gravity, CGPM 1901)
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data", "block")

SPEED_RPM = 1000.0
SOIL_DENSITY = 1700.0  # kg/m^3 (seed: "unit weight 1700 kg/m^3", read as mass density)
SOIL_NU = 0.3
CONCRETE_DENSITY = 2400.0  # kg/m^3; the seed's block masses equal 2 x 5.985 x depth x 2400

# Seed Appendix 3, Table 3 (coordinates relative to the engine C.G., m, z up).
MACHINE = [
    ("engine", 3603.0, (0.0, 0.0, 0.0)),
    ("alternator", 2445.0, (0.0, 2.545, -0.300)),
    ("base plate", 1500.0, (0.0, 0.125, -0.721)),
]
PRESETS = {
    # name: (block mass kg, block centre, depth m); plan 2 m (x) by 5.985 m (y)
    "paper-block-1.5m": (43092.0, (0.0, 0.425, -1.846), 1.5),
    "paper-block-0.3m": (8618.4, (0.0, 0.425, -1.246), 0.3),
}
PLAN_X, PLAN_Y = 2.0, 5.985
G_VALUES_KGF_M2 = [0.1e7, 0.2e7, 0.5e7, 1.0e7]


def read_table(name):
    rows = []
    with open(os.path.join(DATA, name)) as f:
        for line in f:
            if line.startswith("#") or line.startswith("crank"):
                continue
            rows.append([float(v) for v in line.strip().split(",")])
    return np.array(rows)


def mass_properties(block_mass, block_centre, depth, keep_products):
    """Total mass, C.G. and the rotational mass matrix about the C.G. (explicit sums)."""
    parts = [(m, np.array(p, float)) for _, m, p in MACHINE]
    parts.append((block_mass, np.array(block_centre, float)))
    m_tot = sum(m for m, _ in parts)
    cg = sum(m * p for m, p in parts) / m_tot
    ixx = iyy = izz = ixy = ixz = iyz = 0.0
    for m, p in parts:
        x, y, z = p - cg
        ixx += m * (y * y + z * z)
        iyy += m * (x * x + z * z)
        izz += m * (x * x + y * y)
        ixy += m * x * y
        ixz += m * x * z
        iyz += m * y * z
    # the block's own centroidal inertia (rectangular prism)
    a, b, d = PLAN_X, PLAN_Y, depth
    ixx += block_mass * (b * b + d * d) / 12.0
    iyy += block_mass * (a * a + d * d) / 12.0
    izz += block_mass * (a * a + b * b) / 12.0
    rot = np.array([[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]])
    if not keep_products:
        rot = np.diag(np.diag(rot))
    return m_tot, cg, rot


def soil_constants(g_pa, m_tot, ix, iy, iz):
    """Seed Table A1.1 with the equivalent radii of docs/theory.md §1.1; returns k and c per mode."""
    nu, rho = SOIL_NU, SOIL_DENSITY
    r_t = math.sqrt(PLAN_X * PLAN_Y / math.pi)
    r_rx = (PLAN_X * PLAN_Y**3 / (3 * math.pi)) ** 0.25  # rocking about x: plane y-z, a = PLAN_Y
    r_ry = (PLAN_Y * PLAN_X**3 / (3 * math.pi)) ** 0.25
    r_tz = (PLAN_X * PLAN_Y * (PLAN_X**2 + PLAN_Y**2) / (6 * math.pi)) ** 0.25
    out = {}
    kx = 32 * (1 - nu) * g_pa * r_t / (7 - 8 * nu)
    bx = (7 - 8 * nu) * m_tot / (32 * (1 - nu) * rho * r_t**3)
    dx = 0.288 / math.sqrt(bx)
    out["x"] = (r_t, kx, bx, dx, dx * 2 * math.sqrt(kx * m_tot))
    out["y"] = out["x"]
    kz = 4 * g_pa * r_t / (1 - nu)
    bz = (1 - nu) * m_tot / (4 * rho * r_t**3)
    dz = 0.425 / math.sqrt(bz)
    out["z"] = (r_t, kz, bz, dz, dz * 2 * math.sqrt(kz * m_tot))
    for key, r0, inertia in (("rx", r_rx, ix), ("ry", r_ry, iy)):
        s = 8 * g_pa * r0**3 / (3 * (1 - nu))
        bb = 3 * (1 - nu) * inertia / (8 * rho * r0**5)
        dd = 0.15 / ((1 + bb) * math.sqrt(bb))
        out[key] = (r0, s, bb, dd, dd * 2 * math.sqrt(s * inertia))
    s = 16 * g_pa * r_tz**3 / 3
    bb = iz / (rho * r_tz**5)
    dd = 0.5 / (1 + 2 * bb)
    out["rz"] = (r_tz, s, bb, dd, dd * 2 * math.sqrt(s * iz))
    return out


def coupled(kx, ky, kz, sx, sy, sz, xa, ya, za):
    """docs/theory.md §1.8, the upper triangle written out (the same pattern for C with c, h)."""
    k = np.zeros((6, 6))
    k[0, 0], k[0, 4], k[0, 5] = kx, kx * za, -kx * ya
    k[1, 1], k[1, 3], k[1, 5] = ky, -ky * za, ky * xa
    k[2, 2], k[2, 3], k[2, 4] = kz, kz * ya, -kz * xa
    k[3, 3] = sx + ky * za**2 + kz * ya**2
    k[3, 4] = -kz * xa * ya
    k[3, 5] = -ky * xa * za
    k[4, 4] = sy + kx * za**2 + kz * xa**2
    k[4, 5] = -kx * ya * za
    k[5, 5] = sz + kx * ya**2 + ky * xa**2
    return np.triu(k) + np.triu(k, 1).T


def trig_coefficients(samples):
    """Harmonics n = 0..N/2 of the trigonometric interpolant: (a_n, b_n) with
    f(t) = sum a_n cos(n w t) + b_n sin(n w t); the Nyquist cosine carries half weight."""
    n_s = len(samples)
    j = np.arange(n_s)
    coeffs = []
    for n in range(n_s // 2 + 1):
        c = np.cos(2 * math.pi * n * j / n_s)
        s = np.sin(2 * math.pi * n * j / n_s)
        if n == 0 or (n_s % 2 == 0 and n == n_s // 2):
            coeffs.append((float(samples @ c) / n_s, 0.0))
        else:
            coeffs.append((2 * float(samples @ c) / n_s, 2 * float(samples @ s) / n_s))
    return coeffs


def solve(preset, g_kgf_m2, keep_products, n_time=14400):
    block_mass, block_centre, depth = PRESETS[preset]
    m_tot, cg, rot = mass_properties(block_mass, block_centre, depth, keep_products)
    mass = np.zeros((6, 6))
    mass[:3, :3] = np.eye(3) * m_tot
    mass[3:, 3:] = rot
    soil = soil_constants(g_kgf_m2 * KGF, m_tot, rot[0, 0], rot[1, 1], rot[2, 2])
    base = np.array(block_centre) - np.array([0.0, 0.0, depth / 2])
    xa, ya, za = base - cg
    keys = ["x", "y", "z", "rx", "ry", "rz"]
    stiff = coupled(*[soil[k][1] for k in keys], xa, ya, za)
    damp = coupled(*[soil[k][4] for k in keys], xa, ya, za)

    # loads at the engine C.G. moved to the combined C.G.: force F plus moment r x F
    rx, ry, rz = np.array(MACHINE[0][2]) - cg
    a32 = read_table("seed_table_a3_2.csv")[:-1]  # drop the closing 90 deg row
    a33 = read_table("seed_table_a3_3.csv")[:-1]  # drop the closing 720 deg row
    rev_s = 60.0 / SPEED_RPM
    loads = []
    # (rx, ry, rz) x (1, 0, 0) = (0, rz, -ry)
    loads.append((np.array([1.0, 0, 0, 0, rz, -ry]), a32[:, 1] * KGF, rev_s * 90 / 360))
    loads.append((np.array([0, 0, 0, 0, 1.0, 0]), a32[:, 2] * KGF, rev_s * 90 / 360))
    loads.append((np.array([0, 0, 0, 0, 0, 1.0]), a33[:, 1] * KGF, rev_s * 720 / 360))
    assert abs(rx) < 1e-12  # the layout is symmetric about x = 0

    period = rev_s * 720 / 360  # common period of all loads
    t = np.arange(n_time) * period / n_time
    x_t = np.zeros((6, n_time))
    for pattern, samples, tau in loads:
        w = 2 * math.pi / tau
        for n, (a, b) in enumerate(trig_coefficients(samples)):
            f = pattern * complex(a, -b)  # a cos + b sin = Re((a - i b) e^{i w t})
            om = n * w
            z = stiff - om * om * mass + 1j * om * damp
            xc = np.linalg.solve(z, f)
            x_t += np.real(np.outer(xc, np.exp(1j * om * t)))
    peak = np.max(np.abs(x_t), axis=1)
    half_range = (np.max(x_t, axis=1) - np.min(x_t, axis=1)) / 2
    mean = np.mean(x_t, axis=1)
    return peak, half_range, mean


def main():
    names = ["p", "q", "r", "theta_x", "theta_y", "theta_z"]
    out = os.path.join(DATA, "reference_amplitudes.csv")
    with open(out, "w", newline="") as f:
        f.write("# Steady-state response at the combined C.G. of the seed's block presets, computed by\n")
        f.write("# tests/reference/block_reference.py (independent numpy implementation; see its docstring).\n")
        f.write("# peak = max |x(t)|, half_range = (max - min)/2, mean = the static part; m or rad.\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["preset", "shear_modulus_kgf_m2", "products_of_inertia", "dof", "peak", "half_range", "mean"])
        for preset in PRESETS:
            for g in G_VALUES_KGF_M2:
                for keep in (False, True):
                    peak, half, mean = solve(preset, g, keep)
                    for i, name in enumerate(names):
                        w.writerow([preset, f"{g:g}", "kept" if keep else "neglected", name,
                                    f"{peak[i]:.9e}", f"{half[i]:.9e}", f"{mean[i]:.9e}"])
    print("wrote", out)

    out = os.path.join(DATA, "reference_constants.csv")
    with open(out, "w", newline="") as f:
        f.write("# Mass properties and soil constants of the seed's block presets at G = 0.5e7 kgf/m^2,\n")
        f.write("# computed by tests/reference/block_reference.py. SI: kg, m, kg m^2, N/m, N m/rad, N s/m, N m s/rad.\n")
        f.write("# quantity names: total_mass, cg_x|y|z (engine-C.G. coordinates), J_ab (inertia tensor about the\n")
        f.write("# combined C.G., J_yz = -sum m y z), and per soil mode x|y|z|rx|ry|rz: r0, k, B, D, c.\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["preset", "quantity", "value"])
        for preset in PRESETS:
            block_mass, block_centre, depth = PRESETS[preset]
            m_tot, cg, rot = mass_properties(block_mass, block_centre, depth, True)
            rows = [("total_mass", m_tot), ("cg_x", cg[0]), ("cg_y", cg[1]), ("cg_z", cg[2])]
            axes = "xyz"
            for a in range(3):
                for b in range(a, 3):
                    rows.append((f"J_{axes[a]}{axes[b]}", rot[a, b]))
            soil = soil_constants(0.5e7 * KGF, m_tot, rot[0, 0], rot[1, 1], rot[2, 2])
            for mode in ["x", "y", "z", "rx", "ry", "rz"]:
                for q, v in zip(["r0", "k", "B", "D", "c"], soil[mode]):
                    rows.append((f"{mode}_{q}", v))
            for q, v in rows:
                w.writerow([preset, q, f"{v:.12e}"])
    print("wrote", out)


if __name__ == "__main__":
    main()
