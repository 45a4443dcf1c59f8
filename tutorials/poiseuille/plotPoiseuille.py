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

sys.path.insert(0, os.path.join(os.environ.get("MAREA_PROJECT_DIR") or
                                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "etc", "python"))
from mareaPost import channel_errors, report_channel  # noqa: E402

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


def errors(case, times=TIMES):
    """[(t, L2 error / PEAK, max |rho/rho0 - 1|, y, u marea, u series)] at the given times."""
    return channel_errors(case, exact, PEAK, times)


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    report_channel(case, "poiseuille", "Poiseuille", exact, PEAK, "peak velocity", r"$u\ /\ (F L^2 / 8\nu)$", L, TIMES, "lower center")


if __name__ == "__main__":
    main()
