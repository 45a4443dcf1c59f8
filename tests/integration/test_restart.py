"""Restart: a run from 0 to T and a run from 0 to T/2 followed by a restart to T give the
same fields bit for bit (same thread count); purgeWrite keeps the newest N time
directories and the .pvd lists only what exists."""
import numpy as np
from mareaCase import check, prepare, read_pvd, read_state, run, time_directories

straight = prepare("tutorials/damBreak", "restartStraight")
run("genParticles", straight)
run("wcsph", straight, "-set", "controlDict/endTime=0.2")

halves = prepare("tutorials/damBreak", "restartHalves")
run("genParticles", halves)
run("wcsph", halves, "-set", "controlDict/endTime=0.1")
log = run("wcsph", halves, "-set", "controlDict/endTime=0.2")  # startFrom latestTime
check("Restarting from" in log, "the second run restarts from the latest time")

a = read_state(f"{straight}/0.2/state.h5")
b = read_state(f"{halves}/0.2/state.h5")
order_a, order_b = np.argsort(a["id"]), np.argsort(b["id"])
for field in ["position", "velocity", "density", "pressure", "mass"]:
    same = np.array_equal(a[field][order_a], b[field][order_b])
    check(same, f"{field} at t = 0.2 identical bit for bit after a restart at 0.1")
check(a["step"] == b["step"], f"same step count {a['step']}")

purged = prepare("tutorials/damBreak", "purgeWrite")
run("genParticles", purged)
run("wcsph", purged, "-set", "controlDict/endTime=0.3", "-set", "controlDict/purgeWrite=2")
times = time_directories(purged)
check(times == ["0.25", "0.3"], f"purgeWrite 2 keeps the newest two: {times}")
listed = sorted({t for t, _, _ in read_pvd(f"{purged}/purgeWrite.pvd")})
check(listed == ["0.25", "0.3"], f"the .pvd lists only them: {listed}")
