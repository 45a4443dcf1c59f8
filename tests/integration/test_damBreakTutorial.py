"""The dam-break tutorial as a user runs it (seed section 5.3, to t = 6.2 s): no particle
passes a wall at any write time, and the total fluid mass is conserved exactly."""
import numpy as np
from mareaCase import check, prepare, read_state, run, time_directories

case = prepare("tutorials/damBreak", "damBreakTutorial")
run("genParticles", case)
run("wcsph", case)
times = time_directories(case)
check(times[-1] == "6.2" and len(times) == 124, f"124 write times to 6.2 s: {len(times)}, last {times[-1]}")
mass0 = None
for t in times:
    s = read_state(f"{case}/{t}/state.h5")
    fluid = s["kind"] == 0
    x = s["position"][fluid]
    inside = (x[:, 0] > 0) & (x[:, 0] < 4) & (x[:, 1] > 0) & (x[:, 1] < 4)
    if not inside.all():
        raise AssertionError(f"t = {t}: {np.sum(~inside)} fluid particles outside the tank, e.g. {x[~inside][0]}")
    mass = s["mass"][fluid].sum()
    mass0 = mass if mass0 is None else mass0
    if mass != mass0:
        raise AssertionError(f"t = {t}: fluid mass {mass!r} != {mass0!r}")
check(True, f"every fluid particle inside the tank at all {len(times)} write times")
check(True, f"total fluid mass {mass0} kg/m unchanged to the last bit")
