"""postProcess on a finished run reproduces the run's own .dat values at the write times:
a short dam break at twice its spacing with three function objects (surgeFront, probes and
fieldStatistics) writing every step; postProcess then reads each written state.h5 (and 0/
for time 0) and must give the same line at 0, 0.05 and 0.1. -func, -time and -latestTime
select, and bad selections are clear errors."""
import os
import shutil

from mareaCase import check, edit, prepare, run

case = prepare("tutorials/damBreak", "postProcess")
edit(f"{case}/system/particleDict", "dx:        0.0342", "dx:        0.0684")
with open(f"{case}/system/controlDict", "a") as f:
    f.write("  probe:\n"
            "    type:   probes\n"
            "    points: [(0.5 0.3), (0.2 1.0), (3 3)]\n"
            "    fields: [p, U, rho]\n"
            "  stats:\n"
            "    type:   fieldStatistics\n")
run("genParticles", case)
run("wcsph", case, "-set", "controlDict/endTime=0.1")
names = ["front", "probe", "stats"]


def table(name):
    """time name -> the values of its line, of postProcessing/<name>/0/<name>.dat."""
    rows = {}
    with open(f"{case}/postProcessing/{name}/0/{name}.dat") as f:
        for line in f:
            if not line.startswith("#"):
                words = line.split()
                rows[words[0]] = [float(w) for w in words[1:]]
    return rows


def same(a, b):
    return len(a) == len(b) and all((x != x and y != y) or abs(x - y) <= 1e-8 * max(1.0, abs(x)) for x, y in zip(a, b))


ran = {name: table(name) for name in names}
shutil.copytree(f"{case}/postProcessing", f"{case}/postProcessing.run")
log = run("postProcess", case)
check("Time = 0.05" in log and "Time = 0.1" in log and "End" in log, "postProcess goes through every time")
for name in names:
    redone = table(name)
    check(sorted(redone) == ["0", "0.05", "0.1"], f"{name}: one line per written time, 0 included: {sorted(redone)}")
    for t, values in redone.items():
        check(same(values, ran[name][t]), f"{name} at {t}: {values} as the run wrote it")
with open(f"{case}/postProcessing/probe/0/probe.dat") as f:
    check("cubicSpline kernel" in f.read(), "the probes say which kernel they interpolate with")

run("postProcess", case, "-func", "stats", "-time", "0.05:")
check(os.path.exists(f"{case}/postProcessing/stats/0.05/stats.dat"), "-time 0.05: writes postProcessing/stats/0.05/")
with open(f"{case}/postProcessing/stats/0.05/stats.dat") as f:
    rows = [l.split()[0] for l in f if not l.startswith("#")]
check(rows == ["0.05", "0.1"], f"-func stats -time 0.05: processes 0.05 and 0.1 only: {rows}")
run("postProcess", case, "-func", "front", "-latestTime")
with open(f"{case}/postProcessing/front/0.1/front.dat") as f:
    check([l.split()[0] for l in f if not l.startswith("#")] == ["0.1"], "-latestTime: only 0.1")

out = run("postProcess", case, "-func", "frnt", expect=1)
check("did you mean 'front'" in out, "an unknown -func suggests the nearest")
out = run("postProcess", case, "-time", "0.3:0.4", expect=1)
check("no written time matches -time 0.3:0.4" in out, "a -time with no written time says so")
out = run("postProcess", case, "-time", "soon", expect=1)
check("'soon' is not a time" in out, "a -time that is not a time says so")
