"""The damBreak3D tutorial (SPHERIC Benchmark Test 2, Kleefsman et al. 2005: a 3-D dam break
onto a box, z up, the modern preset with slip walls) at reduced size, dx = 1/18 m (3,960 fluid
particles; the tutorial runs 1/27 m, 13,365) to t = 1 s, the wave's arrival and its first
impact on the box, against the experiment's record that the tutorial carries (kleefsman2005.csv,
10 ms means; the simulated signals are averaged the same way by the tutorial's plotDamBreak3D.py):
  - the wave's arrival at H2 (height above 0.05 m) within 0.05 s of the experiment's, the
    issue's target (measured +0.028 s here, +0.005 s at the tutorial's 1/27 m);
  - the first impact on P1 (pressure above 1000 Pa) within 0.045 s: the issue's 0.03 s at the
    tutorial's spacing, times the ratio of the spacings, 1.5, since a front's delay is of first
    order in dx (measured +0.037 s here, +0.027 s at 1/27 m; with no-slip walls +0.057 and
    +0.046 s);
  - the RMS difference of the water heights at H2 and H4 under 10% of H = 0.55 m, the issue's
    target, here over 0-1 s (measured 3.6% and 1.7%; the tutorial's run gives 0-6 s);
and at every write time no fluid particle through the tank's walls, none dropped, the particles
and masses those of constant/particles.h5 (the few that get into a wall's layers at the impacts
are counted, not checked: see below), and the wallPenetration function object's count of the
fluid behind the walls' surface at each write time that of the state's particles in a wall cell. The peaks are printed, not
checked: at this spacing P1 (21 mm above the floor) lies within the first particle layer."""
import os
import sys

import numpy as np
from mareaCase import (SOURCE_DIR, check, check_particles_conserved, prepare, read_state, region_box, run, set_dx,
                       time_directories)

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "damBreak3D"))
import plotDamBreak3D as reference  # noqa: E402  (the tutorial's experiment record and measures)

END = 1.0             # s
ARRIVAL_TOLERANCE = 0.05
IMPACT_TOLERANCE = 0.03 * 1.5  # the 0.03 s at 1/27 m, scaled to 1/18 m (see above)
RMS_TOLERANCE = 0.10  # of the experiment's H

case = prepare("tutorials/damBreak3D", "damBreak3D")
# 1/18 m keeps the tutorial's column: 22 dx = 33 (1/27 m) and 10 dx = 15 (1/27 m).
set_dx(case, 1.0 / 18.0)
run("genParticles", case)
log = run("wcsph", case, "-set", f"controlDict/endTime={END}", "-set", "controlDict/writeInterval=0.1")
check("Preset      : modern" in log, "the log names the modern preset")
check("Dropped 0 fluid particles" in log, "no fluid particle left the domain")

probes, mine = reference.report(case)
ref = reference.experiment()
theirs = reference.measures(ref["t"], ref)
check(abs(probes.t[-1] - END) < reference.BLOCK, f"the probes' last block at {probes.t[-1]:.3f} s")
arrival = mine["arrival H2"] - theirs["arrival H2"]
check(abs(arrival) < ARRIVAL_TOLERANCE, f"arrival at H2 {mine['arrival H2']:.3f} s, experiment "
                                        f"{theirs['arrival H2']:.3f} s: {arrival:+.3f} s (within {ARRIVAL_TOLERANCE} s)")
impact = mine["impact P1"] - theirs["impact P1"]
check(abs(impact) < IMPACT_TOLERANCE, f"first impact on P1 {mine['impact P1']:.3f} s, experiment "
                                      f"{theirs['impact P1']:.3f} s: {impact:+.3f} s (within {IMPACT_TOLERANCE} s)")
for name in ("H2", "H4"):
    rms = mine[f"rms {name}"] / reference.EXPERIMENT_H
    check(rms < RMS_TOLERANCE, f"RMS height difference at {name} over 0-{END:g} s: {100 * rms:.1f}% of H "
                               f"(under {100 * RMS_TOLERANCE:.0f}%)")
for name in ("P1", "P3"):
    print(f"not checked: peak {name} {mine[f'peak {name}'][0]:.0f} Pa, experiment {theirs[f'peak {name}'][0]:.0f} Pa")

# Nothing leaks out: at every write time every fluid particle inside the tank's outermost wall
# rows (above its open top it may splash). The fluid particles that got past a wall's first row
# into its layers (the tank's or the box's) are counted and printed, not checked: a few do at the
# impacts with the generalised walls, slip or no-slip (here at most 2 of 3,960 at one write, with
# no-slip walls too; in the tutorial's run up to 8 of 13,365 in the box's rows at 43 of 300
# writes), never through them.
walls = read_state(f"{case}/constant/particles.h5")
regions = [name.decode() for name in walls["regionNames"]]
tank = walls["position"][(walls["kind"] == 1) & (walls["region"] == regions.index("tank"))]
box = walls["position"][(walls["kind"] == 1) & (walls["region"] == regions.index("box"))]
tank_low, tank_high = region_box(case, "tank")
outer_low, outer_high = tank.min(axis=0), tank.max(axis=0)
first_low = np.array([tank[tank[:, d] < tank_low[d], d].max() for d in range(3)])
first_high = np.array([tank[tank[:, d] > tank_high[d], d].min() for d in range(2)])
box_low, box_high = box.min(axis=0), box.max(axis=0)
most_in_rows = 0
for name in time_directories(case):
    s = read_state(f"{case}/{name}/state.h5")
    x = s["position"][s["kind"] == 0]
    through = np.any(x < outer_low, axis=1) | np.any(x[:, :2] > outer_high[:2], axis=1)
    if through.any():
        raise AssertionError(f"t = {name}: {through.sum()} fluid particles through the tank's walls, e.g. {x[through][0]}")
    in_rows = (np.any(x < first_low, axis=1) | np.any(x[:, :2] > first_high, axis=1)
               | np.all((x >= box_low) & (x <= box_high), axis=1))
    most_in_rows = max(most_in_rows, int(in_rows.sum()))
check(len(time_directories(case)) == round(END / 0.1),
      f"no fluid particle through the tank's walls at all {len(time_directories(case))} write times")

# The tutorial's wallPenetration counts the fluid behind the walls' surface, inside their lattice
# cells (cubes of side dx about each wall particle): at every write time its count is the one
# found here from the state, particle by particle.
penetration = np.loadtxt(f"{case}/postProcessing/penetration/0/penetration.dat", comments="#", ndmin=2)
dx = walls["dx"]
deepest_counted = 0
for name in time_directories(case):
    s = read_state(f"{case}/{name}/state.h5")
    x, wall_x = s["position"][s["kind"] == 0], s["position"][s["kind"] == 1]
    # Only those within a cell of the tank's inner faces or of the box can be in a wall cell.
    near = (np.any(x < tank_low + dx, axis=1) | np.any(x[:, :2] > tank_high[:2] - dx, axis=1)
            | np.all((x > box_low - dx) & (x < box_high + dx), axis=1))
    inside = sum(bool((np.abs(wall_x - xi).max(axis=1) < 0.5 * dx).any()) for xi in x[near])
    row = penetration[np.abs(penetration[:, 0] - float(name)) < 1e-9]
    check(len(row) == 1 and row[0, 1] == inside,
          f"t = {name}: wallPenetration counts {int(row[0, 1]) if len(row) else 'no line'} fluid particles behind the "
          f"walls' surface, {inside} inside a wall cell here")
    deepest_counted = max(deepest_counted, inside)
print(f"wallPenetration over every 5 ms: at most {int(penetration[:, 1].max())} behind the surface, "
      f"{int(penetration[:, 2].max())} more than dx/2 beyond a first row, the deepest "
      f"{np.nanmax(penetration[:, 3]) / dx:.2f} dx")
print(f"not checked: at most {most_in_rows} fluid particles past a wall's first row (in the tank's or the box's layers)")
check_particles_conserved(case)
