"""listTimes and cloneCase on a short run of the dam break at twice its spacing: the times
listed in order (0/ only on request, never numbers that are not time directories), -rm that
removes every written time but 0/ and rewrites the .pvd, and clones that run as they are,
with -latestTime restarting where the source stopped; refusals leave nothing behind."""
import os
import shutil

from mareaCase import WORK_DIR, check, edit, prepare, read_pvd, run

case = prepare("tutorials/damBreak", "listTimesCloneCase")
edit(f"{case}/system/particleDict", "dx:        0.0342", "dx:        0.0684")
run("genParticles", case)
run("wcsph", case, "-set", "controlDict/endTime=0.1")
# Things that are not time directories: a hidden half-written one, a word, a file.
os.makedirs(f"{case}/.0.15.writing")
os.makedirs(f"{case}/0.1x")
open(f"{case}/0.2", "w").close()


def lines(output):
    return [line for line in output.splitlines() if line]


check(lines(run("listTimes", case)) == ["0.05", "0.1"], "listTimes: the written times in order")
check(lines(run("listTimes", case, "-withZero")) == ["0", "0.05", "0.1"], "listTimes -withZero adds 0")
check(lines(run("listTimes", case, "-latestTime")) == ["0.1"], "listTimes -latestTime: the newest")
os.makedirs(os.path.join(WORK_DIR, "notACase"), exist_ok=True)
out = run("listTimes", os.path.join(WORK_DIR, "notACase"), expect=1)
check("is not a case" in out and "-case" in out, "listTimes on a folder that is not a case says so")

# cloneCase: the inputs, not the results; -latestTime adds the newest time.
clone = os.path.join(WORK_DIR, "listTimesCloneCaseClone")
restart = os.path.join(WORK_DIR, "listTimesCloneCaseRestart")
for path in (clone, restart):
    shutil.rmtree(path, ignore_errors=True)
run("cloneCase", case, clone)
expected = sorted(["0", "Allclean", "Allrun", "constant", "plotDamBreak.py", "system"])
check(sorted(os.listdir(clone)) == expected, f"cloneCase copies the inputs only: {sorted(os.listdir(clone))}")
check(os.path.exists(f"{clone}/constant/particles.h5"), "the clone has the generated particles")
out = run("cloneCase", case, clone, expect=1)
check("exists" in out and "-force" in out, "cloneCase refuses an existing target, naming -force")
run("cloneCase", case, clone, "-force")
# A target inside the source is a variant of it (circularPatch keeps its three that way): the
# inputs are copied, never the target into itself. A source inside the target is refused:
# -force would remove the source with the target.
run("cloneCase", case, f"{case}/inside")
check(sorted(os.listdir(f"{case}/inside")) == expected, "cloneCase makes a variant inside the case, inputs only")
out = run("cloneCase", f"{case}/inside", case, "-force", expect=1)
check("lies inside the target" in out and os.path.isdir(f"{case}/inside/system"),
      "cloneCase refuses a source inside the target, and removes nothing")
shutil.rmtree(f"{case}/inside")
check(not [n for n in os.listdir(WORK_DIR) if n.endswith(".cloning")], "no half-made clone is left")

run("cloneCase", case, restart, "-latestTime")
check(sorted(os.listdir(restart)) == sorted(expected + ["0.1", "listTimesCloneCaseRestart.pvd"]),
      f"cloneCase -latestTime adds the newest time and its .pvd: {sorted(os.listdir(restart))}")
pvd = read_pvd(f"{restart}/listTimesCloneCaseRestart.pvd")
check(sorted(f for _, _, f in pvd) == ["0.1/fluid.vtp", "0.1/walls.vtp"], f"the clone's .pvd lists 0.1 only: {pvd}")
log = run("wcsph", restart, "-set", "controlDict/endTime=0.15")
check("Restarting from" in log and "0.1/state.h5" in log, "the -latestTime clone restarts from 0.1")
check(lines(run("listTimes", restart)) == ["0.1", "0.15"], "and writes on from there")
log = run("wcsph", clone, "-set", "controlDict/endTime=0.05")
check("Restarting" not in log and lines(run("listTimes", clone)) == ["0.05"], "the plain clone starts at 0")

# -rm: every written time goes, 0/ and what is not a time stay; the .pvd lists nothing.
removed = lines(run("listTimes", case, "-rm"))
check(removed == ["0.05", "0.1"], f"listTimes -rm lists what it removes: {removed}")
left = sorted(os.listdir(case))
check("0.05" not in left and "0.1" not in left, "the written times are gone")
check(all(n in left for n in ["0", "0.1x", "0.2", ".0.15.writing", "constant", "system"]),
      f"0/, the files and folders that are not time directories stay: {left}")
check(os.listdir(f"{case}/0") and sorted(f for _, _, f in read_pvd(f"{case}/listTimesCloneCase.pvd"))
      == ["initialState/fluid.vtp", "initialState/walls.vtp"],
      "0/ keeps its fields and the .pvd lists no written time, only the start state at 0")
check(lines(run("listTimes", case, "-rm")) == [], "listTimes -rm with nothing to remove removes nothing")
