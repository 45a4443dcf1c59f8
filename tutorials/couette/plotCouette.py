"""Plane Couette flow (Morris, Fox & Zhu 1997): marea's velocity profiles against the
transient series solution, at Morris's figure times.

    python3 plotCouette.py [case]        (default: the current directory)

Reference: Morris, J. P., Fox, P. J. & Zhu, Y. (1997), "Modeling low Reynolds number
incompressible flows using SPH", J. Comput. Phys. 136:214-226, section 4.1 and figure 3: fluid
between plates at y = 0 and y = L, at rest until the top plate starts moving along x at speed V
at t = 0. The velocity solves du/dt = nu d2u/dy2, u(0) = 0, u(L) = V, whose series solution
(the steady linear profile plus the sine series of its opposite, decaying in time) is

    u(y, t) = V y/L + sum_{n>=1} 2 V/(n pi) (-1)^n sin(n pi y/L) exp(-n^2 pi^2 nu t/L^2)

(Morris's eq. 22; 2000 terms are used: the series of the start converges slowly).

marea's profile at a time is the x velocity of the fluid particles averaged over each lattice
row (the particles stay on their rows: the flow is along x). The error at a time is the
root-mean-square difference from the series over the rows, relative to the plate speed V.
L, nu and V are read from the case's dictionaries.

Writes postProcessing/profiles/profiles.dat (y, then marea and the series at each time) and
couette.png.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MAREA_PROJECT_DIR") or
                                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "etc", "python"))
from mareaPost import case_dictionary, channel_errors, channel_gap, field_value, kinematic_viscosity, report_channel  # noqa: E402

TIMES = [0.0225, 0.1125, 0.225, 1.0]       # s, Morris's figure 3 (1 s: steady)


class Channel:
    """The flow of a case, from its dictionaries: the gap L (the height of the fluid region
    'water' of system/particleDict), nu (constant/physicalProperties) and the plate speed V (the
    x component of the wall region 'plate' in 0/U)."""

    def __init__(self, case):
        self.L = channel_gap(case)
        self.nu = kinematic_viscosity(case)
        self.V = field_value(case_dictionary(case, "0/U"), "regions/plate")[0]
        self.peak = self.V

    def exact(self, y, t, terms=2000):
        L, nu, V = self.L, self.nu, self.V
        u = V * y / L
        for n in range(1, terms + 1):
            u += 2 * V / (n * math.pi) * (-1) ** n * np.sin(n * math.pi * y / L) \
                * math.exp(-n**2 * math.pi**2 * nu * t / L**2)
        return u


def errors(case, times=TIMES):
    """[(t, L2 error / plate speed, max |rho/rho0 - 1|, y, u marea, u series)] at the given times."""
    c = Channel(case)
    return channel_errors(case, c.exact, c.peak, times)


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    c = Channel(case)
    report_channel(case, "couette", "Couette", c.exact, c.peak, "plate speed", "u / V", c.L, TIMES, "upper left")


if __name__ == "__main__":
    main()
