"""The ABC (Arnold-Beltrami-Childress) flow in a periodic cube: marea's kinetic energy against
the exact decay.

    python3 plotAbcFlow.py [case]        (default: the current directory)

The flow u = U0 (sin kz + cos ky, sin kx + cos kz, sin ky + cos kx), k = 2 pi/L, is a Beltrami
flow (curl u = k u): its advection u.grad u = grad(|u|^2/2) is a gradient that the pressure
p = -rho0 |u|^2/2 balances, and the viscous term nu lap u = -nu k^2 u is all that is left, so
u(t) = u(0) exp(-nu k^2 t) is an exact solution of the Navier-Stokes equations (Dombre et al.
1986, J. Fluid Mech. 167:353) and the kinetic energy decays as

    E(t) = E(0) exp(-2 nu k^2 t),     E(0) = 3/2 rho0 U0^2 L^3.

marea's E(t) is the column kineticEnergy of the function object `energy` (fieldStatistics) of
system/controlDict. The decay rate is the slope of a least-squares line through ln E(t) over
every sample (t = 0 to the end of the run); its error is relative to the exact 2 nu k^2.
L (the period, the domain's extent along x), nu and rho0 are read from the case's dictionaries.
Writes abcFlow.png.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MAREA_PROJECT_DIR") or
                                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "etc", "python"))
from mareaPost import case_dictionary, function_object_series, kinematic_viscosity  # noqa: E402


def energy(case):
    """(t, E) of the case's function object `energy` (fieldStatistics), the kinetic energy in J."""
    series = function_object_series(case, "energy")
    if "kineticEnergy" not in series.columns:
        raise SystemExit(f"{case}: postProcessing/energy has no kineticEnergy column ({list(series.columns)})")
    return series.t, series.columns["kineticEnergy"]


def decay(case):
    """{'rate', 'exact', 'error', 't', 'E', 'E0exact'}: the fitted decay rate of E, the exact
    2 nu k^2, the relative error of the rate, the series, and the exact E(0)."""
    d = case_dictionary(case, "system/particleDict")
    L = d.vector("domain/max")[0] - d.vector("domain/min")[0]
    k = 2 * math.pi / L
    nu = kinematic_viscosity(case)
    rho0 = case_dictionary(case, "constant/physicalProperties").number("rho0")
    t, E = energy(case)
    if len(t) < 3 or t[-1] <= t[0]:
        raise SystemExit(f"{case}: too few energy samples to fit a decay rate ({len(t)})")
    slope = np.polyfit(t, np.log(E), 1)[0]
    exact = 2 * nu * k**2
    return {"rate": -slope, "exact": exact, "error": -slope / exact - 1, "t": t, "E": E,
            "E0exact": 1.5 * rho0 * L**3}


def main(case):
    r = decay(case)
    print(f"kinetic energy: E(0) = {r['E'][0]:.5g} J (exact {r['E0exact']:.5g} J), E({r['t'][-1]:g} s) / E(0) = "
          f"{r['E'][-1] / r['E'][0]:.5f} (exact {math.exp(-r['exact'] * r['t'][-1]):.5f})")
    print(f"decay rate of E: {r['rate']:.5f} 1/s, exact 2 nu k^2 = {r['exact']:.5f} 1/s, "
          f"error {100 * r['error']:+.2f}%")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot")
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogy(r["t"], r["E"] / r["E"][0], "o", ms=3, label="marea")
    ax.semilogy(r["t"], np.exp(-r["exact"] * r["t"]), "k-", label="exact exp(-2 nu k^2 t)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("E / E(0)")
    ax.set_title(f"ABC flow: decay rate {100 * r['error']:+.2f}% from exact")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(case, "abcFlow.png"), dpi=120)
    print("wrote", os.path.join(case, "abcFlow.png"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
