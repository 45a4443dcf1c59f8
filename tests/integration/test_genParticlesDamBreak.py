"""genParticles on the dam-break dictionary: the counts, masses and normals a user expects."""
import numpy as np
from mareaCase import check, prepare, read_state, run

case = prepare("tutorials/damBreak", "genParticlesDamBreak")
output = run("genParticles", case)
p = read_state(f"{case}/constant/particles.h5")
fluid, wall = p["kind"] == 0, p["kind"] == 1
dx = p["dx"]
check(fluid.sum() == 29 * 58, f"1682 fluid particles (29 x 58 for a 1 x 2 m column at dx {dx}): {fluid.sum()}")
check(wall.sum() == 4 * round(4 / (dx / 2)), f"936 wall particles at dx/2 on the four sides: {wall.sum()}")
check(np.allclose(p["mass"][fluid], 1000 * dx**2), "fluid mass rho0 dx^2 (eq. 34 of the paper)")
check(np.isclose(p["h"], 1.333 * dx), "h = 1.333 dx (eq. 33 of the paper)")
x = p["position"]
check(x[fluid, 0].min() > 0 and x[fluid, 0].max() < 1 and x[fluid, 1].max() < 2, "fluid inside the column")
check(np.allclose(np.linalg.norm(p["normal"][wall], axis=1), 1.0), "wall normals are unit vectors")
inward = np.einsum("ij,ij->i", p["normal"][wall], np.array([2.0, 2.0]) - x[wall])
check((inward > 0).all(), "wall normals point into the tank")
check("1682" in output and "936" in output, "counts per region printed")
placements = {n.decode(): pl.decode() for n, pl, k in zip(p["regionNames"], p["regionPlacements"], p["regionKinds"])}
kinds = dict(zip([n.decode() for n in p["regionNames"]], p["regionKinds"]))
check(all(placements[n] == ("surface" if kinds[n] == 1 else "lattice") for n in placements),
      f"particles.h5 keeps each region's placement (walls on their surface, fluid on the lattice): {placements}")
check("h" not in p or np.ndim(p["h"]) == 0, "no per-particle h dataset (one h for the file)")
