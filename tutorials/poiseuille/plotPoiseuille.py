"""Plane Poiseuille flow (Morris, Fox & Zhu 1997): marea's velocity profiles against the
transient series solution, at Morris's figure times.

    python3 plotPoiseuille.py [case]        (default: the current directory)

Reference: Morris, J. P., Fox, P. J. & Zhu, Y. (1997), "Modeling low Reynolds number
incompressible flows using SPH", J. Comput. Phys. 136:214-226, section 4.1 and figure 2: fluid
between plates at y = 0 and y = L, at rest at t = 0, driven by a body force F along x. The
velocity solves du/dt = F + nu d2u/dy2, u(0) = u(L) = 0, whose series solution (the steady
parabola minus its sine series decaying in time) is

    u(y, t) = F/(2 nu) y (L - y)
              - sum_{n>=0} 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi y/L) exp(-(2n+1)^2 pi^2 nu t/L^2)

(Morris's eq. 21 with the sum over odd terms written out; 200 terms are used).

marea's profile at a time is the x velocity of the fluid particles averaged over each lattice
row (the particles stay on their rows: the flow is along x). The error at a time is the
root-mean-square difference from the series over the rows, relative to the steady peak
velocity F L^2/(8 nu).

Writes postProcessing/profiles/profiles.dat (y, then marea and the series at each time) and
poiseuille.png.
"""
import math
import os
import sys

import numpy as np

L = 1e-3      # m, the gap (system/particleDict)
NU = 1e-6     # m^2/s (constant/physicalProperties)
F = 2e-4      # m/s^2, the body force (constant/g)
PEAK = F * L**2 / (8 * NU)                 # 2.5e-5 m/s, the steady centre velocity
TIMES = [0.0225, 0.1125, 0.225, 1.0]       # s, Morris's figure 2 (1 s: steady)


def exact(y, t, terms=200):
    u = F / (2 * NU) * y * (L - y)
    for n in range(terms):
        k = 2 * n + 1
        u -= 4 * F * L**2 / (NU * math.pi**3 * k**3) * np.sin(k * math.pi * y / L) \
            * math.exp(-k**2 * math.pi**2 * NU * t / L**2)
    return u


def time_directories(case):
    names = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if name != "0" and os.path.isfile(os.path.join(case, name, "state.h5")):
            names.append((t, name))
    return sorted(names)


def profile(path):
    """(row heights y, mean x velocity of each row, largest |rho/rho0 - 1|) of a state.h5."""
    import h5py
    with h5py.File(path, "r") as f:
        fluid = f["kind"][()] == 0
        x = f["position"][()][fluid]
        u = f["velocity"][()][fluid, 0]
        rho = f["density"][()][fluid]
        dx = float(f.attrs["dx"])
    rows = np.round(x[:, 1] / dx - 0.5).astype(int)
    ids = np.unique(rows)
    y = np.array([x[rows == r, 1].mean() for r in ids])
    mean = np.array([u[rows == r].mean() for r in ids])
    return y, mean, np.abs(rho / 1000.0 - 1.0).max()


def errors(case, times=TIMES):
    """[(t, L2 error / PEAK, max |rho/rho0 - 1|, y, u marea, u series)] at the given times."""
    written = time_directories(case)
    out = []
    for t in times:
        match = [name for tt, name in written if abs(tt - t) <= 1e-6 * t]
        if not match:
            raise SystemExit(f"{case}: no time directory {t}")
        y, u, drho = profile(os.path.join(case, match[0], "state.h5"))
        ue = exact(y, t)
        out.append((t, math.sqrt(np.mean((u - ue) ** 2)) / PEAK, drho, y, u, ue))
    return out


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    latest = time_directories(case)[-1][0]
    results = errors(case, [t for t in TIMES if t <= latest * (1 + 1e-9)])
    os.makedirs(os.path.join(case, "postProcessing", "profiles"), exist_ok=True)
    table = [results[0][3]]
    header = "y[m]"
    for t, err, drho, y, u, ue in results:
        print(f"t = {t:<7g} s: L2 error {100 * err:.2f}% of the peak velocity, "
              f"max |rho/rho0 - 1| = {100 * drho:.3f}%")
        table += [u, ue]
        header += f" u_marea(t={t:g}) u_series(t={t:g})"
    np.savetxt(os.path.join(case, "postProcessing", "profiles", "profiles.dat"),
               np.column_stack(table),
               header="Poiseuille flow: x velocity [m/s] of each particle row and the series "
                      "solution (Morris, Fox & Zhu 1997)\n" + header)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    yy = np.linspace(0, L, 201)
    for k, (t, err, drho, y, u, ue) in enumerate(results):
        colour = f"C{k}"
        ax.plot(yy / L, exact(yy, t) / PEAK, "-", color=colour, lw=1)
        ax.plot(y / L, u / PEAK, "o", color=colour, ms=3.5, mfc="none",
                label=f"t = {t:g} s, L2 error {100 * err:.2f}%")
    ax.plot([], [], "k-", lw=1, label="series solution")
    ax.set_xlabel("y / L")
    ax.set_ylabel(r"$u\ /\ (F L^2 / 8\nu)$")
    ax.set_title("Poiseuille flow: marea (symbols) and the series solution (lines)")
    ax.legend(fontsize=8, loc="lower center")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(case, "poiseuille.png"), dpi=120)
    print("wrote poiseuille.png and postProcessing/profiles/profiles.dat")


if __name__ == "__main__":
    main()
