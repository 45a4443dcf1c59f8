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
velocity F L^2/(8 nu). L, nu and F are read from the case's dictionaries.

Writes postProcessing/profiles/profiles.dat (y, then marea and the series at each time) and
poiseuille.png.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MAREA_PROJECT_DIR") or
                                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "etc", "python"))
from mareaPost import case_dictionary, channel_errors, channel_gap, kinematic_viscosity, report_channel  # noqa: E402

TIMES = [0.0225, 0.1125, 0.225, 1.0]       # s, Morris's figure 2 (1 s: steady)


class Channel:
    """The flow of a case, from its dictionaries: the gap L (the height of the fluid region
    'water' of system/particleDict), nu (constant/physicalProperties) and the body force F (the
    x component of constant/g)."""

    def __init__(self, case):
        self.L = channel_gap(case)
        self.nu = kinematic_viscosity(case)
        self.F = case_dictionary(case, "constant/g").vector("value")[0]
        self.peak = self.F * self.L**2 / (8 * self.nu)   # the steady centre velocity

    def exact(self, y, t, terms=200):
        L, nu, F = self.L, self.nu, self.F
        u = F / (2 * nu) * y * (L - y)
        for n in range(terms):
            k = 2 * n + 1
            u -= 4 * F * L**2 / (nu * math.pi**3 * k**3) * np.sin(k * math.pi * y / L) \
                * math.exp(-k**2 * math.pi**2 * nu * t / L**2)
        return u


def errors(case, times=TIMES):
    """[(t, L2 error / peak velocity, max |rho/rho0 - 1|, y, u marea, u series)] at the given times."""
    c = Channel(case)
    return channel_errors(case, c.exact, c.peak, times)


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    c = Channel(case)
    report_channel(case, "poiseuille", "Poiseuille", c.exact, c.peak, "peak velocity", r"$u\ /\ (F L^2 / 8\nu)$", c.L,
                   TIMES, "lower center")


if __name__ == "__main__":
    main()
