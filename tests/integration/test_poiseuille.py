"""The poiseuille tutorial (Morris, Fox & Zhu 1997, plane Poiseuille flow) at half its resolution
(dx = L/20 instead of L/40) to its end time 1 s: the velocity profile of the particle rows
against the transient series solution (carried in the tutorial's plotPoiseuille.py with its
source) at Morris's figure times 0.0225, 0.1125, 0.225 and 1 s, L2 error under 2% of the
steady peak velocity; the density within 1% of rho0; no fluid particle leaves the channel; the fluid
mass is conserved exactly."""
import os
import sys

from mareaCase import SOURCE_DIR, check_channel_flow

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "poiseuille"))
import plotPoiseuille as reference  # noqa: E402  (the tutorial's series solution and profiles)

# L2 error / peak velocity: 2% is the target; measured at dx = L/20, see tutorials/poiseuille/README.md.
check_channel_flow("poiseuille", reference, "peak velocity", tolerance=0.02, density=0.01)
