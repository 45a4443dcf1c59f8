"""The poiseuille tutorial (Morris, Fox & Zhu 1997, plane Poiseuille flow) at half its resolution
(dx = L/20 instead of L/40) to its end time 1 s: the velocity profile of the particle rows
against the transient series solution (carried in the tutorial's plotPoiseuille.py with its
source) at Morris's figure times 0.0225, 0.1125, 0.225 and 1 s, L2 error under 2% of the
steady peak velocity; the density within 1% of rho0; no fluid particle leaves the channel; the fluid
mass is conserved exactly."""
import os
import sys

from mareaCase import SOURCE_DIR, check, check_contained_and_conserved, edit, prepare, run

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "poiseuille"))
import plotPoiseuille as reference  # noqa: E402  (the tutorial's series solution and profiles)

TOLERANCE = 0.02      # L2 error / peak velocity (measured at dx = L/20: see the tutorials' README)
DENSITY = 0.01        # largest |rho/rho0 - 1|



case = prepare("tutorials/poiseuille", "poiseuille")
edit(f"{case}/system/particleDict", "dx:        2.5e-5", "dx:        5e-5")
run("genParticles", case)
run("wcsph", case)

for t, err, drho, y, u, ue in reference.errors(case):
    check(err < TOLERANCE, f"t = {t:g} s: L2 error {100 * err:.2f}% of the peak velocity "
                           f"(tolerance {100 * TOLERANCE:.0f}%), {len(y)} rows")
    check(drho < DENSITY, f"t = {t:g} s: max |rho/rho0 - 1| = {100 * drho:.3f}% (tolerance {100 * DENSITY:.0f}%)")

check_contained_and_conserved(case, (0, 0), (5e-4, reference.L), "channel")
