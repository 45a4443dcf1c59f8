"""The circular-patch tutorial (seed 5.3.2) at half its resolution (dx = 0.025 m, 5,000
particles, PySPH's elliptical-drop spacing) to t = 0.076 s, for the seed's three formulations
(Euler, classic SPH with artificial viscosity, WCSPH with Morris's viscosity): the semi-major
axis against the exact ellipse of Monaghan (1994), integrated in the tutorial's
plotCircularPatch.py; no particle leaves the domain; the particles and their mass are those of
constant/particles.h5 at every write time."""
import os
import sys

import numpy as np
from mareaCase import (SOURCE_DIR, case_dictionary, check, check_particles_conserved, coarsen, prepare,
                       read_state, run, time_directories)

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "circularPatch"))
import plotCircularPatch as patch  # noqa: E402  (the tutorial's exact solution and measure)

# |a/a_exact - 1| at t = 0.076 s. At the tutorial's dx = 0.0125 m all three are within 0.5%;
# at dx = 0.025 m this test prints them.
TOLERANCE = 0.01
FORMULATIONS = {
    "euler": [],
    "classicSPH": ["-set", "sphSchemes/viscosity/type=artificial",
                   "-set", "sphSchemes/viscosity/alpha=0.1", "-set", "sphSchemes/viscosity/beta=0"],
    "WCSPH": ["-set", "sphSchemes/viscosity/type=morris"],
}

for name, overrides in FORMULATIONS.items():
    case = prepare("tutorials/circularPatch", f"circularPatch_{name}")
    coarsen(case)
    run("genParticles", case)
    run("wcsph", case, *overrides)
    times = time_directories(case)
    end = case_dictionary(case, "system/controlDict").number("endTime")
    check(float(times[-1]) == end, f"{name}: ran to t = {end:g} s")

    # the domain of system/particleDict: a particle leaving it would have stopped the run
    domain = case_dictionary(case, "system/particleDict")
    low, high = domain.vector("domain/min"), domain.vector("domain/max")
    for t in times:
        x = read_state(f"{case}/{t}/state.h5")["position"]
        inside = ((x > low) & (x < high)).all(axis=1)
        if not inside.all():
            raise AssertionError(f"{name}, t = {t}: {np.sum(~inside)} particles outside the domain")
    check(len(times) > 0, f"{name}: every particle inside the domain {low} .. {high} at all {len(times)} write times")
    check_particles_conserved(case, f"{name}: ")

    s = read_state(f"{case}/{times[-1]}/state.h5")
    a, b, angle = patch.semi_axes(s["position"], s["dx"], s["mass"])
    exact = patch.Patch(case).exact_a([end])[0]
    error = a / exact - 1
    print(f"{name}: a = {a:.5f} m, exact {exact:.5f} m, b = {b:.5f} m (exact {1 / exact:.5f}), "
          f"a b / R^2 = {a * b:.4f}, major axis at {angle:.2f} deg")
    check(abs(error) < TOLERANCE, f"{name}: semi-major axis within {100 * TOLERANCE:g}% of exact: {100 * error:+.3f}%")
    check(abs(angle) < 1.0, f"{name}: the major axis stays along x ({angle:.2f} deg)")
