"""The heatConductionWalls tutorial (seed 5.2 with each wall at its own temperature: 20, 35,
50, 80 C) at half its resolution (dx = L/20 instead of L/40) to its end time 2.5 s: the
steady field against the Fourier series of Laplace's equation (carried in the tutorial's
plotHeatConductionWalls.py with its source) of side L, isothermal at the wall surface (the
walls' temperatures mirrored about it, the default with adami walls): the largest error away
from the corners (the series' singular points) and the root-mean-square error within 2% of
the wall range; no fluid particle leaves the cavity; the particles and
their mass are those of constant/particles.h5 at every write time."""
import os
import sys

from mareaCase import SOURCE_DIR, check, check_contained_and_conserved, coarsen, prepare, region_box, run

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "heatConductionWalls"))
import plotHeatConductionWalls as reference  # noqa: E402  (the tutorial's series and measures)

# error / wall range. Measured at dx = L/20: 0.46% away from the corners, rms 0.38% (the
# tutorials/heatConductionWalls/README.md): a margin of 4 or more. The walls held fixed, against this series, miss
# by 9.3% away from the corners and fail.
TOLERANCE = 0.02

case = prepare("tutorials/heatConductionWalls", "heatConductionWalls")
coarsen(case)
run("genParticles", case)
run("wcsph", case, "-set", "controlDict/writeInterval=0.5")

t, emax, erms, eaway, x, T, Te = reference.errors(case, wall="surface")
check(eaway < TOLERANCE, f"t = {t:g} s: largest error away from the corners {100 * eaway:.2f}% of the wall "
                         f"range (tolerance {100 * TOLERANCE:.0f}%; at the corners {100 * emax:.2f}%)")
check(erms < TOLERANCE, f"t = {t:g} s: rms error {100 * erms:.2f}% of the wall range (tolerance {100 * TOLERANCE:.0f}%)")

check_contained_and_conserved(case, *region_box(case, "water"), "cavity")
