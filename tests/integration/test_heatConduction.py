"""The heatConduction tutorial (seed 5.2: the cavity's water at rest, the four walls held at
60 C, the water from 20 C) at half its resolution (dx = L/20 instead of L/40) to its end
time 1 s: the centre temperature against the exact Fourier series (carried in the tutorial's
plotHeatConduction.py with its source) at t = 0.3, 0.6 and 1 s within 1% of T0 - Tw, the
series of side L, isothermal at the wall surface: the walls' temperature is mirrored about the
surface (sphSchemes energy wallTemperature: mirrored, the default with adami walls; see the
tutorial's script); no fluid particle leaves the cavity; the particles and
their mass are those of constant/particles.h5 at every write time."""
import os
import sys

from mareaCase import SOURCE_DIR, check, check_contained_and_conserved, coarsen, prepare, region_box, run

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "heatConduction"))
import plotHeatConduction as reference  # noqa: E402  (the tutorial's series and measures)

# |centre error| / |T0 - Tw|. Measured at dx = L/20: +0.24%, -0.10%, -0.09% at 0.3, 0.6, 1 s
# (tutorials/heatConduction/README.md), so 1% leaves a margin of 4; the target was 2%. The walls
# held fixed (isothermal at the first wall rows) miss by -4.6%, -5.6%, -3.4% and fail.
TOLERANCE = 0.01

case = prepare("tutorials/heatConduction", "heatConduction")
coarsen(case)
run("genParticles", case)
run("wcsph", case, "-set", "controlDict/writeInterval=0.1")

for t, tc, te, err, rms in reference.errors(case, [0.3, 0.6, 1.0], wall="surface"):
    check(abs(err) < TOLERANCE, f"t = {t:g} s: centre {tc:.3f} C, series {te:.3f} C: {100 * err:+.2f}% "
                                f"of T0 - Tw (tolerance {100 * TOLERANCE:.0f}%); rms over the fluid {100 * rms:.2f}%")

check_contained_and_conserved(case, *region_box(case, "water"), "cavity")
