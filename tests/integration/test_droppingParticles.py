"""particlesLeavingDomain (system/controlDict): a tank without its right wall, whose water pours
out over the edge of the floor and leaves the domain. By default the first particle to leave
stops the run (exit status 2, naming it); with `particlesLeavingDomain: drop` the run goes on
without them: the log and postProcessing/droppedParticles count them, each written state holds
the particles that stayed (all inside the domain, the walls untouched) and no particle is both
dropped and written."""
import os

import numpy as np
from mareaCase import check, edit, pouring_tank, read_state, run, time_directories

case = pouring_tank("droppingParticles")
run("genParticles", case)
start = read_state(f"{case}/constant/particles.h5")
fluid0, walls0 = int((start["kind"] == 0).sum()), int((start["kind"] == 1).sum())

output = run("wcsph", case, "-set", "controlDict/endTime=0.6", expect=2)
check("left the domain" in output, "by default a particle that leaves the domain stops the run")
for name in time_directories(case):
    os.system(f"rm -rf {case}/{name}")

edit(f"{case}/system/controlDict", "writeInterval:  0.25", "writeInterval:  0.2\nparticlesLeavingDomain: drop")
log = run("wcsph", case, "-set", "controlDict/endTime=0.6")
check("Leaving     : fluid particles that leave the domain are dropped" in log, "the header says particles are dropped")
table = np.loadtxt(f"{case}/postProcessing/droppedParticles/0/droppedParticles.dat", comments="#", ndmin=2)
dropped = int(table[:, 2].sum())
check(dropped > 0 and int(table[-1, 3]) == dropped, f"{dropped} particles dropped, counted step by step")
check(f"Dropped {dropped} fluid particles that left the domain" in log, "the log's summary gives the same count")

lower, upper = start["domainMin"], start["domainMax"]
for name in time_directories(case):
    state = read_state(f"{case}/{name}/state.h5")
    fluid = state["kind"] == 0
    x = state["position"][fluid]
    check(int((state["kind"] == 1).sum()) == walls0, f"{name}: the {walls0} wall particles are all there")
    check(np.all(x >= lower) and np.all(x <= upper), f"{name}: every fluid particle is inside the domain")
    left = fluid0 - int(fluid.sum())
    until = table[table[:, 0] <= float(name) + 1e-9]
    check(left == (int(until[-1, 3]) if len(until) else 0),
          f"{name}: {int(fluid.sum())} fluid particles, {left} fewer than at the start, as counted")
    check(len(np.unique(state["id"])) == len(state["id"]), f"{name}: ids are unique")
