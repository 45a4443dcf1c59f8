"""A short wcsph run of the dam break (to 0.1 s, written every 0.025 s): time directories that
VTK's reader opens with the expected arrays and point counts, a state.h5, a .pvd listing them
with both parts, the header's fluid height, the rate line at the log's end (its pairs per second
against its particle-steps), and the physics of the column's first moments, from
the case's own numbers (a column L = 1 m wide and H = 2 m high, rho0 = 1000, g = 9.81, c0 = 22):
  - the start is hydrostatic: p = rho0 g (H' - y) to 1 Pa, H' the column's top row plus dx/2;
  - at 0.025 s, before the rarefaction from the released face, travelling at c0, reaches the back
    wall (L / c0 = 0.045 s), the pressure beside the back wall rises with depth band by band and is
    75-100% of hydrostatic at the floor (the release lowers it: 0.85 measured);
  - the horizontal momentum is the impulse of the back wall (the floor pushes along y alone),
    whose load until then is hydrostatic, rho0 g H^2 / 2 per metre: at 0.05 s within 10% of
    rho0 g H^2 / 2 t (0.96 measured);
  - by 0.1 s the centre of mass has moved forward and down, but less than in free fall.
A pressure of the wrong sign, in the equation of state or in the momentum equation, stops the run
within 0.01 s (a particle leaves the domain); a pressure force 20% weak fails the back wall's impulse
(0.86); a written pressure of the wrong sign fails the hydrostatic start."""
import os
import re
import numpy as np
from mareaCase import case_dictionary, check, prepare, read_pvd, read_state, read_vtp, region_box, run, time_directories

case = prepare("tutorials/damBreak", "damBreakShort")
run("genParticles", case)
log = run("wcsph", case, "-set", "controlDict/endTime=0.1", "-set", "controlDict/writeInterval=0.025")
check("End" in log and "Time = 0.1" in log, "the log reaches End")
check("ClockTime by part: start" in log and "pair loops" in log, "the log ends with where the time went")
# The column is 58 rows of dx = 0.0342 m (1682 = 29 x 58 particles): the header's H is its height,
# each row standing for dx, not the 57 dx between the centres of its lowest and highest rows.
check(f"fluid height along g H = {58 * 0.0342:.6g} m" in log, "the header's H is the fluid column's height")
if not ("GOMP_SPINCOUNT" in os.environ or "OMP_WAIT_POLICY" in os.environ):
    # wcsph set the short spin itself, before libgomp loaded (core/ThreadWaiting.hpp)
    check("waiting GOMP_SPINCOUNT=10000" in log, "the header says how threads wait")
# The rate line: the pairs the pair loop counted against the particle-steps. Predictor-corrector
# evaluates the rates twice a step and once at the start, so pairs/s over particle-steps/s is
# neighbours x fluid x (2 steps + 1) / (steps x all particles); each printed figure has three
# significant digits, so the two sides agree within 1.5%.
rate = re.search(r"^(\d+) steps, (\S+) particle-steps/s, (\S+) pairs/s \((\S+) neighbours per fluid particle\)$", log, re.M)
check(rate is not None, "the log ends with the rate in particle-steps and pairs per second")
fluid, walls = map(int, re.search(r"^Particles\s*: (\d+) fluid, (\d+) wall", log, re.M).groups())
steps, per_step, per_pair, neighbours = int(rate[1]), float(rate[2]), float(rate[3]), float(rate[4])
check(18.0 <= neighbours <= 24.0,
      f"about the lattice's 20 neighbours within the cubic spline's support of 2.67 dx: {neighbours}")
expected = neighbours * fluid * (2 * steps + 1) / (steps * (fluid + walls))
check(abs(per_pair / per_step - expected) <= 0.015 * expected,
      f"pairs/s / particle-steps/s = {per_pair / per_step:.4g}, neighbours x fluid x evaluations / particle-steps = {expected:.4g}")
times = time_directories(case)
check(times == ["0.025", "0.05", "0.075", "0.1"], f"written times 0.025 to 0.1: {times}")
for t in times:
    points, arrays, verts = read_vtp(f"{case}/{t}/fluid.vtp")
    check(len(points) == 1682 and verts == 1682, f"{t}/fluid.vtp: 1682 points as vertex cells")
    for name in ["velocity", "pressure", "density", "mass", "id"]:
        check(name in arrays, f"{t}/fluid.vtp has '{name}'")
    check(arrays["velocity"].shape == (1682, 3), "velocity has 3 components")
    check(np.all(points[:, 2] == 0), "2-D points lie in z = 0")
    wall_points, wall_arrays, _ = read_vtp(f"{case}/{t}/walls.vtp")
    check(len(wall_points) == 936, f"{t}/walls.vtp: 936 points")
    state = read_state(f"{case}/{t}/state.h5")
    check(abs(state["time"] - float(t)) < 1e-12, f"{t}/state.h5 holds time {t}")
    check(len(state["mass"]) == 1682 + 936, "state.h5 holds every particle")
pvd = read_pvd(f"{case}/damBreakShort.pvd")
parts = (("0", "fluid.vtp"), ("1", "walls.vtp"))
expected = [(t, part, f"{t}/{name}") for t in times for part, name in parts]
expected += [("0", part, f"initialState/{name}") for part, name in parts]  # the start, apart from 0/
check(sorted(pvd) == sorted(expected), f"the .pvd lists the start and every time with both parts: {pvd}")
check(not [d for d in os.listdir(case) if d.endswith(".writing")], "no temporary directory left")

# The physics, from the case's dictionaries.
rho0 = case_dictionary(case, "constant/physicalProperties").number("rho0")
c0 = case_dictionary(case, "constant/physicalProperties").number("c0")
g = -case_dictionary(case, "constant/g").vector("value")[1]
dx = case_dictionary(case, "system/particleDict").number("dx")
low, high = region_box(case, "water")
L, H = high[0] - low[0], high[1] - low[1]
check(L / c0 > 0.025, f"the rarefaction reaches the back wall at L / c0 = {L / c0:.3f} s, after 0.025 s")


def fluid(t):
    points, arrays, _ = read_vtp(f"{case}/{t}/fluid.vtp")
    return points[:, 0] - low[0], points[:, 1] - low[1], arrays


x, y, start = fluid("initialState")
surface = y.max() + dx / 2
deviation = np.abs(start["pressure"] - rho0 * g * (surface - y)).max()
check(deviation < 1.0, f"the start is hydrostatic below the top row + dx/2: p within {deviation:.3g} Pa of rho0 g (H' - y)")
mass = start["mass"].sum()
centre0 = np.array([np.sum(start["mass"] * x), np.sum(start["mass"] * y)]) / mass

x, y, early = fluid("0.025")
back = x < 0.25
bands = np.arange(0.0, H, 0.25)
band_pressure = [early["pressure"][back & (y >= b) & (y < b + 0.25)].mean() for b in bands]
check(all(a > b for a, b in zip(band_pressure, band_pressure[1:])),
      f"at 0.025 s the pressure beside the back wall rises with depth, band by band: {np.round(band_pressure)}")
bottom = back & (y < 0.25)
ratio = early["pressure"][bottom].mean() / (rho0 * g * (surface - y[bottom].mean()))
check(0.75 <= ratio <= 1.0, f"at 0.025 s the floor's pressure beside the back wall is {ratio:.2f} of hydrostatic "
      "(0.75 to 1: the release lowers it)")

x, y, mid = fluid("0.05")
momentum = np.sum(mid["mass"] * mid["velocity"][:, 0])
impulse = 0.5 * rho0 * g * H * H * 0.05
check(abs(momentum / impulse - 1) < 0.1,
      f"at 0.05 s the horizontal momentum {momentum:.0f} kg m/s is the back wall's hydrostatic impulse "
      f"rho0 g H^2/2 t = {impulse:.0f} within 10% ({momentum / impulse:.3f})")

x, y, end = fluid("0.1")
centre = np.array([np.sum(end["mass"] * x), np.sum(end["mass"] * y)]) / end["mass"].sum()
fall = centre0[1] - centre[1]
check(centre[0] > centre0[0], f"by 0.1 s the centre of mass moved forward: x {centre0[0]:.4f} -> {centre[0]:.4f} m")
check(0 < fall < 0.5 * g * 0.1 ** 2,
      f"by 0.1 s the centre of mass fell {fall * 1000:.1f} mm, less than free fall's {0.5 * g * 0.1 ** 2 * 1000:.1f} mm")
