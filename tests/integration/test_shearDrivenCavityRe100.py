"""The shearDrivenCavityRe100 tutorial (lid at U = 0.1 m/s, Re = U L/nu = 100) at reduced
resolution, 30 x 30 fluid particles instead of 50 x 50, to t = 0.04 s (4 L/U): the u velocity
along the vertical centreline against Ghia, Ghia & Shin (1982, J. Comput. Phys. 48:387; the
table carried in the tutorial's plotShearDrivenCavityRe100.py), L2 error over Ghia's 15
interior points under 10% of U, and the primary vortex centre within 0.10 L of Ghia's
(0.6172, 0.7344) (tolerances set above the measured values: see the tutorials' README); no
fluid particle leaves the cavity; the fluid mass is conserved exactly."""
import os
import sys

import numpy as np
from mareaCase import SOURCE_DIR, check, edit, prepare, read_state, run, time_directories

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "shearDrivenCavity"))
sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "shearDrivenCavityRe100"))
import plotShearDrivenCavity as cavity  # noqa: E402
import plotShearDrivenCavityRe100 as reference  # noqa: E402  (Ghia et al.'s table)

L = cavity.L
N = 30
END = 0.04                 # s
U_TOLERANCE = 0.10         # L2 error of u/U on the vertical centreline
CENTRE_TOLERANCE = 0.10    # L, distance of the vortex centre from Ghia's



dx = L / N
case = prepare("tutorials/shearDrivenCavityRe100", "shearDrivenCavityRe100")
edit(f"{case}/system/particleDict", "dx:        2e-5", f"dx:        {dx!r}")
edit(f"{case}/system/particleDict", "(-8e-5 0)", f"({-4 * dx!r} 0)")           # the lid over
edit(f"{case}/system/particleDict", "(1.08e-3 1e-3)", f"({L + 4 * dx!r} 1e-3)")  # the corners
run("genParticles", case)
run("wcsph", case, "-set", f"controlDict/endTime={END}", "-set", "controlDict/writeInterval=0.01")

times = time_directories(case)
mass0 = None
for name in times:
    s = read_state(f"{case}/{name}/state.h5")
    fluid = s["kind"] == 0
    x = s["position"][fluid]
    inside = (x[:, 0] > 0) & (x[:, 0] < L) & (x[:, 1] > 0) & (x[:, 1] < L)
    if not inside.all():
        raise AssertionError(f"t = {name}: {np.sum(~inside)} fluid particles outside the cavity, e.g. {x[~inside][0]}")
    mass = s["mass"][fluid].sum()
    mass0 = mass if mass0 is None else mass0
    if mass != mass0:
        raise AssertionError(f"t = {name}: fluid mass {mass!r} != {mass0!r}")
check(True, f"every fluid particle inside the cavity at all {len(times)} write times")
check(True, f"total fluid mass {mass0} kg/m unchanged to the last bit")

a = cavity.analyse(case, times[-1])
e = reference.errors(a)
cx, cy, _ = a["centre"]
print(f"{N} x {N}, t = {times[-1]} s: v on y = L/2: L2 error {100 * e['l2v']:.2f}% of U, largest {100 * e['maxv']:.2f}%")
check(e["l2u"] < U_TOLERANCE, f"u on x = L/2: L2 error {100 * e['l2u']:.2f}% of U (largest {100 * e['maxu']:.2f}%) "
                              f"against Ghia et al. (tolerance {100 * U_TOLERANCE:.0f}%)")
check(e["centre"] < CENTRE_TOLERANCE, f"vortex centre ({cx / L:.4f}, {cy / L:.4f}) L, {e['centre']:.4f} L from Ghia's "
                                      f"{reference.GHIA_CENTRE} (tolerance {CENTRE_TOLERANCE} L)")
