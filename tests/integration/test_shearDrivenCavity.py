"""The shearDrivenCavity tutorial (seed 5.1: 1 mm x 1 mm of water, the lid at 1 mm/s, Re = 1)
at three resolutions, 20 x 20, 30 x 30 and 40 x 40 fluid particles, to t = 0.1 s (five decay
times L^2/(52 nu) of the slowest Stokes mode: the start's transient is gone): the centreline
profiles (Shepard average, the tutorial's plotShearDrivenCavity.py) converge, the difference
between successive resolutions shrinking; the primary vortex centre lies within 0.05 L of
(0.5, 0.76) L, where the seed's figure 2b shows it and where the Stokes-flow cavity has it
(y = 0.76 L); no fluid particle leaves the cavity; the fluid mass is conserved exactly."""
import os
import sys

import numpy as np
from mareaCase import SOURCE_DIR, check, edit, prepare, read_state, run, time_directories

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "shearDrivenCavity"))
import plotShearDrivenCavity as reference  # noqa: E402  (the tutorial's interpolation and centre)

L = reference.L
END = 0.1                  # s
CENTRE = (0.5, 0.76)       # x/L, y/L: the seed's figure 2b; the Stokes-flow cavity's centre
CENTRE_TOLERANCE = 0.05    # L



results = {}
for n in (20, 30, 40):
    dx = L / n
    case = prepare("tutorials/shearDrivenCavity", f"shearDrivenCavity{n}")
    edit(f"{case}/system/particleDict", "dx:        2.5e-5", f"dx:        {dx!r}")
    edit(f"{case}/system/particleDict", "(-1e-4 0)", f"({-4 * dx!r} 0)")         # the lid over
    edit(f"{case}/system/particleDict", "(1.1e-3 1e-3)", f"({L + 4 * dx!r} 1e-3)")  # the corners
    run("genParticles", case)
    run("wcsph", case, "-set", f"controlDict/endTime={END}", "-set", "controlDict/writeInterval=0.02")
    times = time_directories(case)
    mass0 = None
    for name in times:
        s = read_state(f"{case}/{name}/state.h5")
        fluid = s["kind"] == 0
        x = s["position"][fluid]
        inside = (x[:, 0] > 0) & (x[:, 0] < L) & (x[:, 1] > 0) & (x[:, 1] < L)
        if not inside.all():
            raise AssertionError(f"{n} x {n}, t = {name}: {np.sum(~inside)} fluid particles outside the cavity, "
                                 f"e.g. {x[~inside][0]}")
        mass = s["mass"][fluid].sum()
        mass0 = mass if mass0 is None else mass0
        if mass != mass0:
            raise AssertionError(f"{n} x {n}, t = {name}: fluid mass {mass!r} != {mass0!r}")
    check(True, f"{n} x {n}: every fluid particle inside the cavity at all {len(times)} write times, "
                f"fluid mass {mass0} kg/m unchanged to the last bit")
    a = reference.analyse(case, times[-1])
    U = a["state"]["U"]
    cx, cy, _ = a["centre"]
    rmin, rmax = reference.density_range(a["state"])
    print(f"{n} x {n}, t = {times[-1]} s: vortex centre ({cx / L:.4f}, {cy / L:.4f}) L, min u/U = "
          f"{a['u'].min() / U:.4f}, max v/U = {a['v'].max() / U:.4f}, density {rmin:.1f} .. {rmax:.1f}")
    check(np.hypot(cx / L - CENTRE[0], cy / L - CENTRE[1]) < CENTRE_TOLERANCE,
          f"{n} x {n}: vortex centre ({cx / L:.3f}, {cy / L:.3f}) L within {CENTRE_TOLERANCE} L of {CENTRE}")
    results[n] = (a["u"] / U, a["v"] / U)

# the profiles are sampled at the same 101 points at every resolution
d = {}
for coarse, fine in ((20, 30), (30, 40)):
    (u0, v0), (u1, v1) = results[coarse], results[fine]
    d[coarse, fine] = np.sqrt(np.mean(np.concatenate([u1 - u0, v1 - v0]) ** 2))
    print(f"{coarse} -> {fine}: rms difference of the centreline profiles {100 * d[coarse, fine]:.3f}% of U")
check(d[30, 40] < d[20, 30], f"the profiles converge: rms difference {100 * d[20, 30]:.3f}% of U (20 -> 30), "
                             f"{100 * d[30, 40]:.3f}% (30 -> 40)")
