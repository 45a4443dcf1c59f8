"""Reordering the particles by cell (for memory locality) does not change the results: a
short dam-break run gives the same fields, matched by particle id, with reordering every
step and without, to round-off (the sums only add the same terms in another order)."""
import numpy as np
from mareaCase import WORK_DIR, check, prepare, read_state, run

states = {}
for every in (0, 1):
    case = prepare("tutorials/damBreak", f"reorder{every}")
    run("genParticles", case)
    run("wcsph", case, "-set", "controlDict/endTime=0.05", "-set", f"controlDict/reorderEvery={every}")
    s = read_state(f"{case}/0.05/state.h5")
    order = np.argsort(s["id"])
    states[every] = {k: s[k][order] for k in ("position", "velocity", "density", "id")}
a, b = states[0], states[1]
check(np.array_equal(a["id"], b["id"]), "the same particles")
moved = not np.array_equal(read_state(f"{WORK_DIR}/reorder1/0.05/state.h5")["id"], np.sort(a["id"]))
check(moved, "reordering did change the order of the particles in the file")
for field, scale in (("position", 4.0), ("velocity", 2.0), ("density", 1000.0)):
    difference = np.abs(a[field] - b[field]).max() / scale
    print(f"{field}: largest difference {difference:.3g} of its scale")
    check(difference < 1e-9, f"{field} the same to round-off with and without reordering")
