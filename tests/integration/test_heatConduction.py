"""The heatConduction tutorial (seed 5.2: the cavity's water at rest, the four walls held at
60 C, the water from 20 C) at half its resolution (dx = L/20 instead of L/40) to its end
time 1 s: the centre temperature against the exact Fourier series (carried in the tutorial's
plotHeatConduction.py with its source) at t = 0.3, 0.6 and 1 s within 2% of T0 - Tw, with the
isothermal sides at the first wall rows (dx/2 behind the wall surface: see the tutorial's
script); the water stays at rest; no fluid particle leaves the cavity; the fluid mass is
conserved exactly."""
import os
import sys

import numpy as np
from mareaCase import SOURCE_DIR, check, prepare, read_state, run, time_directories

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "heatConduction"))
import plotHeatConduction as reference  # noqa: E402  (the tutorial's series and measures)

TOLERANCE = 0.02      # |centre error| / |T0 - Tw| (measured at dx = L/20: see the tutorials' README)


def edit(path, old, new):
    with open(path) as f:
        text = f.read()
    assert old in text, f"{old!r} not in {path}"
    with open(path, "w") as f:
        f.write(text.replace(old, new))


case = prepare("tutorials/heatConduction", "heatConduction")
edit(f"{case}/system/particleDict", "dx:        2.5e-5", "dx:        5e-5")
run("genParticles", case)
run("wcsph", case, "-set", "controlDict/writeInterval=0.1")

for t, tc, te, err, rms in reference.errors(case, [0.3, 0.6, 1.0]):
    check(abs(err) < TOLERANCE, f"t = {t:g} s: centre {tc:.3f} C, series {te:.3f} C: {100 * err:+.2f}% "
                                f"of T0 - Tw (tolerance {100 * TOLERANCE:.0f}%); rms over the fluid {100 * rms:.2f}%")

mass0 = None
times = time_directories(case)
speed = 0.0
for name in times:
    s = read_state(f"{case}/{name}/state.h5")
    fluid = s["kind"] == 0
    x = s["position"][fluid]
    inside = (x[:, 0] > 0) & (x[:, 0] < reference.L) & (x[:, 1] > 0) & (x[:, 1] < reference.L)
    if not inside.all():
        raise AssertionError(f"t = {name}: {np.sum(~inside)} fluid particles outside the cavity, e.g. {x[~inside][0]}")
    speed = max(speed, np.abs(s["velocity"][fluid]).max())
    mass = s["mass"][fluid].sum()
    mass0 = mass if mass0 is None else mass0
    if mass != mass0:
        raise AssertionError(f"t = {name}: fluid mass {mass!r} != {mass0!r}")
check(speed < 1e-9, f"the water stays at rest: largest speed {speed:.2e} m/s")
check(True, f"every fluid particle inside the cavity at all {len(times)} write times")
check(True, f"total fluid mass {mass0} kg/m unchanged to the last bit")
