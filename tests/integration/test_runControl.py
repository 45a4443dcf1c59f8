"""Runtime control of a long run: SIGTERM finishes the step, writes the current time and
ends normally; a change of system/controlDict is picked up (runTimeModifiable); a steadyState
function object ends the run and its last state is written, at the same step after a restart; a SIGKILL
mid-run leaves only complete time directories and latestTime restarts from the newest;
a run that blows up writes its last good state and exits 2 naming the particle."""
import os
import re
import shutil
import signal
import subprocess
import time

import numpy as np
from mareaCase import BIN_DIR, check, prepare, read_state, read_vtp, run, time_directories


def start(case, *args):
    return subprocess.Popen([os.path.join(BIN_DIR, "wcsph"), "-case", case, *args],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def wait_for_times(case, count, timeout=120):
    deadline = time.time() + timeout
    while len(time_directories(case)) < count:
        if time.time() > deadline:
            raise AssertionError(f"no {count} time directories after {timeout} s")
        time.sleep(0.05)


# SIGTERM: the run stops cleanly with the current time written.
case = prepare("tutorials/damBreak", "runControlSignal")
run("genParticles", case)
process = start(case)
wait_for_times(case, 2)
process.send_signal(signal.SIGTERM)
output, _ = process.communicate(timeout=60)
check(process.returncode == 0, f"SIGTERM: exit status 0 ({process.returncode})")
check("Stopped at time" in output and "SIGTERM" in output and output.rstrip().endswith("End"),
      "SIGTERM: the log says why it stopped and ends with End")
last = time_directories(case)[-1]
check(float(last) < 6.2, f"SIGTERM: stopped early at {last}")
stopped = re.search(r"Stopped at time (\S+)", output).group(1)
check(abs(float(stopped) - float(last)) < 1e-6, f"SIGTERM: the stop time {stopped} is written as {last}")

# runTimeModifiable: a new endTime in controlDict ends the run there.
case = prepare("tutorials/damBreak", "runControlModify")
run("genParticles", case)
process = start(case)
wait_for_times(case, 1)
control = f"{case}/system/controlDict"
with open(control) as f:
    text = f.read()
with open(control, "w") as f:
    # Far enough ahead that the solver is still short of it when it sees the change (it looks once
    # a second of clock time), however fast the machine.
    f.write(text.replace("endTime:        6.2", "endTime:        2"))
output, _ = process.communicate(timeout=300)
check(process.returncode == 0, "runTimeModifiable: the run ends normally")
check("system/controlDict changed" in output, "runTimeModifiable: the log says the dictionary was read again")
check(time_directories(case)[-1] == "2", f"runTimeModifiable: it ends at the new endTime ({time_directories(case)[-1]})")

# steadyState: a function object that asks the run to stop ends it at that step, with its state
# written. Any change is under a tolerance of 1e9, so the request comes at the first sample that
# has two windows behind it: the first step at or past t = 2 x 0.02 s (samples fall on the steps).
case = prepare("tutorials/damBreak", "runControlSteadyState")
control = f"{case}/system/controlDict"
with open(control) as f:
    text = f.read()
with open(control, "w") as f:
    f.write(text.replace("functions:\n", "functions:\n  steady: { type: steadyState, window: 0.02, tolerance: 1e9, "
                                        "writeInterval: 0.005 }\n"))
run("genParticles", case)
output = run("wcsph", case)
stopped = re.search(r"Stopped at time (\S+) on steadyState 'steady': the kinetic energy's mean changed by", output)
check(stopped is not None and output.rstrip().endswith("End"), "steadyState: the log says it stopped the run")
stop = float(stopped.group(1))
check(0.04 - 1e-9 <= stop < 0.041, f"steadyState: at the first sample with two windows ({stop})")
last = time_directories(case)[-1]
check(abs(float(last) - stop) < 1e-6, f"steadyState: the last state is written ({last})")
table = np.loadtxt(f"{case}/postProcessing/steady/0/steady.dat", comments="#")
check(len(table) == 9 and np.isnan(table[:-1, 3]).all() and np.isfinite(table[-1, 3]),
      f"steadyState: 9 samples to the stop, the change known at the last alone ({len(table)} samples)")

# A run stopped at 0.02 s and restarted carries on steadyState's windows from its table: it stops
# at the uninterrupted run's step, in its state. Both write every 0.01 s, so that both land on
# 0.02 s (a stop at endTime shortens the last step to land there).
runs = []
for name in ("runControlSteadyStraight", "runControlSteadyRestart"):
    runs.append(prepare("tutorials/damBreak", name))
    shutil.copy(control, f"{runs[-1]}/system/controlDict")
    run("genParticles", runs[-1])
straight_log = run("wcsph", runs[0], "-set", "controlDict/writeInterval=0.01")
run("wcsph", runs[1], "-set", "controlDict/writeInterval=0.01", "-set", "controlDict/endTime=0.02")
restart_log = run("wcsph", runs[1], "-set", "controlDict/writeInterval=0.01")
stops = [re.search(r"Stopped at time (\S+) on steadyState", log) for log in (straight_log, restart_log)]
check("Restarting from" in restart_log and None not in stops and stops[0].group(1) == stops[1].group(1),
      f"steadyState: the restarted run stops at the uninterrupted run's time "
      f"({[m.group(1) if m else None for m in stops]})")
ends = [read_state(f"{c}/{time_directories(c)[-1]}/state.h5") for c in runs]
order = [np.argsort(e["id"]) for e in ends]  # the arrays' order may differ (reordering), the ids not
check(all(np.array_equal(ends[0][k][order[0]], ends[1][k][order[1]]) for k in ("position", "velocity", "density")),
      "steadyState: the restarted run's last state is the uninterrupted run's, bit for bit")

# SIGKILL at any moment leaves only complete time directories; latestTime restarts.
case = prepare("tutorials/damBreak", "runControlKill")
run("genParticles", case)
process = start(case, "-set", "controlDict/writeInterval=0.01")
wait_for_times(case, 5)
time.sleep(0.37)
process.kill()
process.wait()
fluid = int((read_state(f"{case}/constant/particles.h5")["kind"] == 0).sum())
written = time_directories(case)
complete = [t for t in written
            if len(read_vtp(f"{case}/{t}/fluid.vtp")[0]) == fluid
            and int((read_state(f"{case}/{t}/state.h5")["kind"] == 0).sum()) == fluid]
check(len(written) >= 5 and complete == written,
      f"SIGKILL: all {len(written)} time directories complete ({fluid} fluid particles in fluid.vtp and state.h5)")
latest = time_directories(case)[-1]
log = run("wcsph", case, "-set", f"controlDict/endTime={float(latest) + 0.02:.6g}")
check(f"Restarting from" in log and latest in log, f"SIGKILL: restarts from the newest time {latest}")
check(not [d for d in os.listdir(case) if d.endswith(".writing")], "SIGKILL: the temporary directory is gone")

# A blow-up: with a time step far beyond the acoustic limit the run becomes unstable.
case = prepare("tutorials/damBreak", "runControlBlowUp")
run("genParticles", case)
output = run("wcsph", case, "-set", "controlDict/adjustTimeStep=no", "-set", "controlDict/deltaT=0.004",
             expect=2)
check(re.search(r"particle \d+ (left the domain|has a value that is not finite) at time", output) is not None,
      "blow-up: the message names the particle and the time")
check("writing the state before it" in output, "blow-up: the last good state is written")
last = time_directories(case)[-1]
state = read_state(f"{case}/{last}/state.h5")
check(np.isfinite(state["position"]).all() and np.isfinite(state["density"]).all(),
      f"blow-up: the last good state ({last}) is finite")
