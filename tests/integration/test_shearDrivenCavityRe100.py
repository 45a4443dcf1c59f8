"""The shearDrivenCavityRe100 tutorial (lid at U = 0.1 m/s, Re = U L/nu = 100, the transport
velocity on) at reduced resolution, 30 x 30 fluid particles instead of 50 x 50, to t = 0.04 s
(4 L/U): the centreline velocities against Ghia, Ghia & Shin (1982, J. Comput. Phys. 48:387;
the table carried in the tutorial's plotShearDrivenCavityRe100.py), L2 errors over Ghia's 15
interior points, the primary vortex centre's distance from Ghia's (0.6172, 0.7344) and its
strength psi_min against Ghia's -0.103423 U L; no fluid particle reaches the walls' first row
of particles; the fluid mass is conserved exactly."""
import os
import sys

from mareaCase import SOURCE_DIR, check, check_contained_and_conserved, prepare, resize_cavity, run, time_directories

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "shearDrivenCavity"))
sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "shearDrivenCavityRe100"))
import plotShearDrivenCavity as cavity  # noqa: E402
import plotShearDrivenCavityRe100 as reference  # noqa: E402  (Ghia et al.'s table)

L = cavity.cavity_side(os.path.join(SOURCE_DIR, "tutorials", "shearDrivenCavityRe100"))
N = 30
END = 0.04                 # s
GHIA_PSI = -0.103423       # U L, Ghia's primary vortex
# Measured here (30 x 30, t = 0.04 s): u 2.1%, v 3.4% of U, centre 0.040 L from Ghia's,
# psi_min 8.9% weaker. At 4 L/U the coarse run is still spinning up: its profiles change by
# 4 to 9% of U per L/U and psi_min by up to 8% of Ghia's between writes, so the tolerances
# leave about half as much again; without the transport velocity (Morris's equation of
# state) the same run gives u 6.5%, v 5.5%, psi_min 30% weaker, and fails them.
U_TOLERANCE = 0.035        # L2 error of u/U on the vertical centreline
V_TOLERANCE = 0.05         # L2 error of v/U on the horizontal centreline
CENTRE_TOLERANCE = 0.06    # L, distance of the vortex centre from Ghia's
PSI_TOLERANCE = 0.20       # relative difference of psi_min from Ghia's
# Without a background pressure in the momentum equation nothing but the fluid's own pressure
# keeps a particle off a wall: under the lid's corners a particle may overshoot the wall
# surface by a fraction of dx (up to 0.24 dx measured at 30 x 30), never reaching the walls'
# first row of particles, dx/2 behind the surface.
OVERSHOOT = 0.5            # dx


case = prepare("tutorials/shearDrivenCavityRe100", "shearDrivenCavityRe100")
resize_cavity(case, N)
run("genParticles", case)
run("wcsph", case, "-set", f"controlDict/endTime={END}", "-set", "controlDict/writeInterval=0.01")

check_contained_and_conserved(case, (0, 0), (L, L), "cavity", margin=OVERSHOOT * L / N)

a = cavity.analyse(case, time_directories(case)[-1])
e = reference.errors(a)
cx, cy, psi = a["centre"]
psi /= a["state"]["U"] * L
check(e["l2u"] < U_TOLERANCE, f"u on x = L/2: L2 error {100 * e['l2u']:.2f}% of U (largest {100 * e['maxu']:.2f}%) "
                              f"against Ghia et al. (tolerance {100 * U_TOLERANCE:.1f}%)")
check(e["l2v"] < V_TOLERANCE, f"v on y = L/2: L2 error {100 * e['l2v']:.2f}% of U (largest {100 * e['maxv']:.2f}%) "
                              f"against Ghia et al. (tolerance {100 * V_TOLERANCE:.1f}%)")
check(e["centre"] < CENTRE_TOLERANCE, f"vortex centre ({cx / L:.4f}, {cy / L:.4f}) L, {e['centre']:.4f} L from Ghia's "
                                      f"{reference.GHIA_CENTRE} (tolerance {CENTRE_TOLERANCE} L)")
check(abs(psi / GHIA_PSI - 1) < PSI_TOLERANCE, f"vortex strength psi_min = {psi:.5f} U L, {100 * (psi / GHIA_PSI - 1):+.1f}% "
                                               f"from Ghia's {GHIA_PSI} (tolerance {100 * PSI_TOLERANCE:.0f}%)")
