"""Determinism in 3D, where the walls' passes search a cell list of the fluid alone
(CellList::selectFirst, lib/time/Simulation.cpp): SPHERIC Test 2 (tutorials/damBreak3D:
generalised walls, the box on the floor) and the benchmark's water column with the seed preset
(virtual walls: their hydrostatic start and continuity), both at twice their dx, for 200 fixed
steps leave the same state.h5, bit for bit, matched by particle id:
  threads     on 1 and on 2 OpenMP threads;
  reordering  with the particles reordered by cell every step (reorderEvery 1) and never;
  parallel    on 2 MPI processes (rcb) and serially (label mpi). (Before e75fa18 the seed case's
              two runs parted in the last bits from step 156 on; since the ghosts serve several
              steps with a skin of h they agree, checked to 500 steps.)
Usage: test_determinism3D.py threads|reordering|parallel"""
import os
import subprocess
import sys

from mareaCase import check_each, coarsen, prepare, run
from test_determinism import compare, last_state

STEPS = 200  # as test_determinism.py: reordering changes no sum until particles change cells


def seed_preset(case):
    with open(f"{case}/system/sphSchemes", "w") as f:
        f.write("preset: seed\n")


CASES = [("tutorials/damBreak3D", "determinism3DDamBreak", 4e-4, lambda case: None),
         ("applications/utilities/benchmark/waterColumn3D", "determinism3DSeed", 4e-4, seed_preset)]


def settings(dt, steps):
    return ["-set", "controlDict/adjustTimeStep=no", "-set", f"controlDict/deltaT={dt!r}",
            "-set", f"controlDict/endTime={steps * dt!r}", "-set", "controlDict/writeControl=timeStep",
            "-set", f"controlDict/writeInterval={steps}", "-set", "controlDict/particlesLeavingDomain=stop",
            "-set", "controlDict/functions={}"]


def run_steps(source, name, dt, change, threads, reorder_every=20, processes=1, steps=STEPS):
    case = prepare(source, name)
    coarsen(case)
    change(case)
    run("genParticles", case)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    args = settings(dt, steps) + ["-set", f"controlDict/reorderEvery={reorder_every}"]
    if processes == 1:
        os.environ["OMP_NUM_THREADS"] = str(threads)
        try:
            run("wcsph", case, *args)
        finally:
            os.environ["OMP_NUM_THREADS"] = "1"
    else:
        with open(f"{case}/system/decomposeParDict", "w") as f:
            f.write(f"numberOfSubdomains: {processes}\nmethod: rcb\n")
        if os.geteuid() == 0:  # CI runs as root, which OpenMPI refuses unless told
            env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        command = [os.environ.get("MAREA_MPIEXEC", "mpirun"), "--oversubscribe", "-np", str(processes),
                   os.path.join(os.environ["MAREA_BIN"], "wcsph"), "-case", case, "-parallel", *args]
        result = subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)
        with open(f"{case}/log.wcsph.np{processes}", "w") as log:
            log.write(result.stdout + result.stderr)
        if result.returncode != 0:
            print(result.stdout[-3000:], result.stderr[-3000:])
            raise AssertionError(f"mpirun -np {processes} wcsph exited {result.returncode}")
    return last_state(case, name, steps)


def main(which):
    def test(case):
        source, name, dt, change = case
        if which == "threads":
            a = run_steps(source, f"{name}Threads1", dt, change, 1)
            b = run_steps(source, f"{name}Threads2", dt, change, 2)
            compare(name, a, b, "on 1 and 2 threads")
        elif which == "reordering":
            a = run_steps(source, f"{name}Reorder0", dt, change, 1, reorder_every=0)
            b = run_steps(source, f"{name}Reorder1", dt, change, 1, reorder_every=1)
            compare(name, a, b, "with reordering every step and without")
        else:
            a = run_steps(source, f"{name}Serial", dt, change, 1)
            b = run_steps(source, f"{name}Np2", dt, change, 1, processes=2)
            compare(name, a, b, "on 2 processes and serially")

    check_each(CASES, test)


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] not in ("threads", "reordering", "parallel"):
        sys.exit("usage: test_determinism3D.py threads|reordering|parallel")
    main(sys.argv[1])
