"""The shearDrivenCavity tutorial (seed 5.1: 1 mm x 1 mm of water, the lid at 1 mm/s, Re = 1,
the transport velocity on) at three resolutions, 20 x 20, 30 x 30 and 40 x 40 fluid particles,
to t = 0.1 s (five decay times L^2/(52 nu) of the slowest Stokes mode: the start's transient
is gone): the centreline profiles (Shepard average, the tutorial's plotShearDrivenCavity.py)
converge, the difference between successive resolutions shrinking; the primary vortex centre
lies near (0.5, 0.76) L, where the seed's figure 2b shows it and where the Stokes-flow cavity
has it (y = 0.76 L); no fluid particle reaches the walls' first row of particles; the fluid
mass is conserved exactly. The 40 x 40 run then goes on to 0.3 s: the flow is steady, its
profiles at 0.2 and 0.3 s the same to a fraction of a percent of U."""
import os
import sys

import numpy as np
from mareaCase import SOURCE_DIR, check, check_contained_and_conserved, prepare, resize_cavity, run, time_directories

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "shearDrivenCavity"))
import plotShearDrivenCavity as reference  # noqa: E402  (the tutorial's interpolation and centre)

L = reference.cavity_side(os.path.join(SOURCE_DIR, "tutorials", "shearDrivenCavity"))
END = 0.1                  # s
CENTRE = (0.5, 0.76)       # x/L, y/L: the seed's figure 2b; the Stokes-flow cavity's centre
# Measured at 0.1 s: 0.006 to 0.008 L from CENTRE at the three resolutions (0.04 to 0.05 L
# without the transport velocity); the centre still moves by 0.01 L with the cavity's slowly
# damped acoustic mode at this time.
CENTRE_TOLERANCE = 0.02    # L
STEADY_END = 0.3           # s, the 40 x 40 run's end
# Measured: 0.33% of U from 0.2 to 0.3 s (the tutorial), 4.7% without the transport velocity.
STEADY_TOLERANCE = 0.01    # largest change of the profiles from 0.2 to 0.3 s, relative to U
# Without a background pressure in the momentum equation nothing but the fluid's own pressure
# keeps a particle off a wall: under the lid's corners a particle may overshoot the wall
# surface by a fraction of dx (0.02 dx measured at 40 x 40), never reaching the walls' first
# row of particles, dx/2 behind the surface.
OVERSHOOT = 0.5            # dx


results = {}
for n in (20, 30, 40):
    case = prepare("tutorials/shearDrivenCavity", f"shearDrivenCavity{n}")
    resize_cavity(case, n)
    run("genParticles", case)
    run("wcsph", case, "-set", f"controlDict/endTime={END}", "-set", "controlDict/writeInterval=0.02")
    check_contained_and_conserved(case, (0, 0), (L, L), "cavity", f"{n} x {n}: ", margin=OVERSHOOT * L / n)
    a = reference.analyse(case, time_directories(case)[-1])
    U = a["state"]["U"]
    cx, cy, _ = a["centre"]
    rmin, rmax = reference.density_range(a["state"])
    print(f"{n} x {n}, t = {END} s: vortex centre ({cx / L:.4f}, {cy / L:.4f}) L, min u/U = "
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

# The 40 x 40 run on to STEADY_END (startFrom latestTime), written every 0.1 s.
run("wcsph", case, "-set", f"controlDict/endTime={STEADY_END}", "-set", "controlDict/writeInterval=0.1")
check_contained_and_conserved(case, (0, 0), (L, L), "cavity", "40 x 40: ", margin=OVERSHOOT * L / 40)
times = dict((t, name) for t, name in ((float(name), name) for name in time_directories(case)))
(_, u0, v0), (_, u1, v1) = (reference.centrelines(reference.read(f"{case}/{times[t]}/state.h5"))
                            for t in (0.2, STEADY_END))
change = max(np.abs(u1 - u0).max(), np.abs(v1 - v0).max()) / U
check(change < STEADY_TOLERANCE, f"40 x 40: the centreline profiles changed by at most {100 * change:.2f}% of U "
                                 f"from t = 0.2 to {STEADY_END} s (tolerance {100 * STEADY_TOLERANCE:.0f}%)")
