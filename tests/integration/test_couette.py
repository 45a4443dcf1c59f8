"""The couette tutorial (Morris, Fox & Zhu 1997, plane Couette flow) at half its resolution
(dx = L/20 instead of L/40) to its end time 1 s: the velocity profile of the particle rows
against the transient series solution (carried in the tutorial's plotCouette.py with its
source) at Morris's figure times 0.0225, 0.1125, 0.225 and 1 s, L2 error under 2% of the
plate speed; the density within 1% of rho0; no fluid particle leaves the channel; the fluid
mass is conserved exactly."""
import os
import sys

import numpy as np
from mareaCase import SOURCE_DIR, check, prepare, read_state, run, time_directories

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "couette"))
import plotCouette as reference  # noqa: E402  (the tutorial's series solution and profiles)

TOLERANCE = 0.02      # L2 error / plate speed (measured at dx = L/20: see the tutorials' README)
DENSITY = 0.01        # largest |rho/rho0 - 1|


def edit(path, old, new):
    with open(path) as f:
        text = f.read()
    assert old in text, f"{old!r} not in {path}"
    with open(path, "w") as f:
        f.write(text.replace(old, new))


case = prepare("tutorials/couette", "couette")
edit(f"{case}/system/particleDict", "dx:        2.5e-5", "dx:        5e-5")
run("genParticles", case)
run("wcsph", case)

for t, err, drho, y, u, ue in reference.errors(case):
    check(err < TOLERANCE, f"t = {t:g} s: L2 error {100 * err:.2f}% of the plate speed "
                           f"(tolerance {100 * TOLERANCE:.0f}%), {len(y)} rows")
    check(drho < DENSITY, f"t = {t:g} s: max |rho/rho0 - 1| = {100 * drho:.3f}% (tolerance {100 * DENSITY:.0f}%)")

mass0 = None
times = time_directories(case)
for name in times:
    s = read_state(f"{case}/{name}/state.h5")
    fluid = s["kind"] == 0
    x = s["position"][fluid]
    inside = (x[:, 0] >= 0) & (x[:, 0] < 5e-4) & (x[:, 1] > 0) & (x[:, 1] < reference.L)
    if not inside.all():
        raise AssertionError(f"t = {name}: {np.sum(~inside)} fluid particles outside the channel, e.g. {x[~inside][0]}")
    mass = s["mass"][fluid].sum()
    mass0 = mass if mass0 is None else mass0
    if mass != mass0:
        raise AssertionError(f"t = {name}: fluid mass {mass!r} != {mass0!r}")
check(True, f"every fluid particle inside the channel at all {len(times)} write times")
check(True, f"total fluid mass {mass0} kg/m unchanged to the last bit")
