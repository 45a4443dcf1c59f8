"""Determinism: 200 steps of a small dam break (tutorials/damBreak at twice its dx) and of the
Re = 100 cavity with the transport velocity (20 x 20 particles) leave the same state.h5, bit
for bit, matched by particle id:
  threads     on 1 and on 2 OpenMP threads (each particle gathers its own sums, in the same
              order whatever the thread count);
  reordering  with the particles reordered by cell every step (reorderEvery 1) and never
              (reorderEvery 0): the sums must not depend on where a particle sits in the arrays.
The step is fixed (adjustTimeStep no), so both runs take the same steps of the same size and
any difference comes from the sums alone. 200 steps, not fewer: reordering keeps the order of
the particles within a cell, so it changes no sum until particles have moved into other
cells; after 50 steps both copies were still bit for bit the same with and without it, after
100 the cavity and after 200 both differ (in the last bits, while the neighbour order within
a cell follows the array index). Usage: test_determinism.py threads|reordering"""
import os
import sys

import numpy as np
from mareaCase import check, check_each, edit, prepare, read_state, resize_cavity, run, time_directories

STEPS = 200


def small_dam_break(case):
    edit(f"{case}/system/particleDict", "dx:        0.0342", "dx:        0.0684")


def small_cavity(case):
    resize_cavity(case, 20)


def small_modern_collapse(case):
    """The dam collapse at a/20 with the modern preset and particle shifting (its own neighbour
    passes, the density moved with the particle): a third formulation whose sums must not depend
    on the threads or the order either."""
    edit(f"{case}/system/particleDict", "dx:        0.0125", "dx:        0.05")
    edit(f"{case}/system/sphSchemes", "preset: seed", "preset: modern\nshifting: { type: lind }")


CASES = [("tutorials/damBreak", "determinismDamBreak", 5e-4, small_dam_break),
         ("tutorials/shearDrivenCavityRe100", "determinismCavity", 1e-5, small_cavity),
         ("tutorials/damCollapse", "determinismModernShifting", 2e-4, small_modern_collapse)]


def run_steps(tutorial, name, dt, resize, threads, reorder_every):
    """The state after STEPS steps of dt, every array sorted by particle id."""
    case = prepare(tutorial, name)
    resize(case)
    run("genParticles", case)
    os.environ["OMP_NUM_THREADS"] = str(threads)
    try:
        run("wcsph", case, "-set", "controlDict/adjustTimeStep=no", "-set", f"controlDict/deltaT={dt!r}",
            "-set", f"controlDict/endTime={STEPS * dt!r}", "-set", "controlDict/writeControl=timeStep",
            "-set", f"controlDict/writeInterval={STEPS}", "-set", f"controlDict/reorderEvery={reorder_every}")
    finally:
        os.environ["OMP_NUM_THREADS"] = "1"
    return last_state(case, name, STEPS)


def last_state(case, name, steps):
    """The last written state, every array sorted by particle id."""
    last = time_directories(case)[-1]
    state = read_state(f"{case}/{last}/state.h5")
    check(int(state["step"]) == steps, f"{name}: {steps} steps to t = {last}")
    order = np.argsort(state["id"], kind="stable")
    return {key: (value[order] if isinstance(value, np.ndarray) and value.ndim >= 1 and len(value) == len(order)
                  else value)
            for key, value in state.items()}


def compare(name, a, b, what):
    """Every dataset and attribute of the two states equal bit for bit; the largest difference
    of each field (relative to the field's largest magnitude) printed where they differ."""
    check(sorted(a) == sorted(b), f"{name}: the same datasets {sorted(a)}")
    differing = []
    for key in sorted(a):
        x, y = np.asarray(a[key]), np.asarray(b[key])
        if x.shape == y.shape and np.array_equal(x, y):
            continue
        if x.shape != y.shape or not np.issubdtype(x.dtype, np.number):
            differing.append(f"{key} (shape {x.shape} vs {y.shape})")
            continue
        scale = max(np.abs(x).max(), np.abs(y).max())
        relative = np.abs(x.astype(float) - y.astype(float)).max() / scale if scale > 0 else np.inf
        entries = len(x) if x.ndim else 1
        count = np.sum(np.any((x != y).reshape(entries, -1), axis=1))
        differing.append(f"{key} (max difference {relative:.3g} of its largest value, {count} of {entries} entries)")
    for d in differing:
        print(f"{name}: {what}: differs: {d}")
    check(not differing, f"{name}: state.h5 identical bit for bit {what}")


def main(which):
    def test(case):
        tutorial, name, dt, resize = case
        if which == "threads":
            a = run_steps(tutorial, f"{name}Threads1", dt, resize, 1, 20)
            b = run_steps(tutorial, f"{name}Threads2", dt, resize, 2, 20)
            compare(name, a, b, "on 1 and 2 threads")
        else:
            a = run_steps(tutorial, f"{name}Reorder0", dt, resize, 1, 0)
            b = run_steps(tutorial, f"{name}Reorder1", dt, resize, 1, 1)
            compare(name, a, b, "with reordering every step and without")

    check_each(CASES, test)


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] not in ("threads", "reordering"):
        sys.exit("usage: test_determinism.py threads|reordering")
    main(sys.argv[1])
