"""checkCase runs the solver's own validation: the cases wcsph refuses (a probe field that
does not exist, a region typo in 0/U, an expression that does not evaluate, a motion of a fluid
region) are refused by checkCase too, and what wcsph accepts but will fail or mislead later is
warned about: wall rows thinner than the kernel support, fluid overlapping a wall, a probe or a
wall pressure point outside the domain or inside a solid, a density far from any liquid, a
closed wall with no fluid inside (an obstacle without fluidSide: outside), a moving wall that
retreats past the end of a fixed wall beside it. A speed of sound below the fluid's fall speed
sqrt(2 g H) is refused. The run-time estimate rests on the case's own rate. checkCase writes
nothing. The dam break at twice its spacing is the case."""
import math
import os
import re

import numpy as np
from mareaCase import box_stl, check, edit, prepare, read_state, run, set_dx

base = prepare("tutorials/damBreak", "checkCase")
edit(f"{base}/system/particleDict", "dx:        0.0342", "dx:        0.0684")
run("genParticles", base)
out = run("checkCase", base)
check("The case is good." in out and "warning" not in out, "the dam break is good, with no warning")


def variant(name, path, old, new):
    case = prepare("tutorials/damBreak", f"checkCase{name}")
    edit(f"{case}/system/particleDict", "dx:        0.0342", "dx:        0.0684")
    edit(f"{case}/{path}", old, new)
    return case


def refused_by_both(name, path, old, new, pattern):
    case = variant(name, path, old, new)
    run("genParticles", case)
    out = run("checkCase", case, expect=1)
    check(pattern in out and "The case is good" not in out, f"checkCase refuses {name}: {pattern!r}")
    wcsph = run("wcsph", case, expect=1)
    check(pattern in wcsph, f"as wcsph does")
    check(not [n for n in os.listdir(case) if n.startswith("0.") or n == "postProcessing"],
          "and neither wrote anything")


probe = ("  front:\n", "  probe: { type: probes, points: [(0.5 0.5)], fields: [pressure] }\n  front:\n")
refused_by_both("ProbeField", "system/controlDict", *probe, "'pressure' is not a field probes can sample")
refused_by_both("RegionTypo", "0/U", "internalField", "regions:\n  wter: uniform (1 0)\ninternalField",
                "regions.wter")
# It reads as an expression, but is not a number on the particles: found only by evaluating it.
refused_by_both("BadExpression", "0/U", "internalField:", "internalField: expression sqrt(x-10), 0\n#",
                "the expression 'sqrt(x-10), 0' is not finite at")

# A prescribed motion of the fluid region (constant/motionProperties moves walls only).
case = variant("MovingFluid", "system/controlDict", "application:", "application:")
with open(f"{case}/constant/motionProperties", "w") as motion:
    motion.write("water:\n  type: translation\n  displacement: expression 0.1*t, 0\n")
run("genParticles", case)
for app in ("checkCase", "wcsph"):
    out = run(app, case, expect=1)
    check("constant/motionProperties:1" in out and "is a fluid region" in out, f"{app} refuses a moving fluid region")


def warned(name, path, old, new, pattern, *args):
    case = variant(name, path, old, new)
    run("genParticles", case)
    out = run("checkCase", case, *args)
    check("--> marea warning" in out and pattern in out and "The case runs, with 1 warning" in out,
          f"checkCase warns about {name}: {pattern!r}")
    check(not [n for n in os.listdir(case) if n.startswith("0.") or n == "postProcessing"], "and writes nothing")
    return out


out = warned("ThinWalls", "system/sphSchemes", "preset: seed", "preset: seed\nwalls: { type: adami }",
             "wall region 'tank' has 1 row")
check("use layers: 2 or more" in out, "and says how many layers the kernel needs (surface rows at k dx reach 2.17 dx)")
warned("Overlap", "system/particleDict", "min:   (0 0)", "min:   (-0.012 -0.012)",
       "closer than dx/2 to a wall particle")
warned("ProbeOutside", "system/controlDict", "  front:\n", "  probe: { type: probes, points: [(0.5 0.5), (9 1)], fields: [p] }\n  front:\n",
       "probe point (9 1) of 'probe' is outside the domain")
warned("SensorOutside", "system/controlDict", "  front:\n", "  sensor: { type: wallPressure, points: [(0 0.1), (0 9)] }\n  front:\n",
       "wall pressure point (0 9) of 'sensor' is outside the domain")

# ---- What wcsph runs but should not: refused or warned about by checkCase.
# c0 below the speed of a fall through the water column, sqrt(2 g H) with H the column's height
# on the lattice (2 m less a spacing), is refused; at twice that, c0 passes (wcsph's header warns
# below 10 sqrt(2 g H), as it always did).
case = variant("SlowSound", "constant/physicalProperties", "c0:    22", "c0:    5")
run("genParticles", case)
p = read_state(f"{case}/constant/particles.h5")
height = np.ptp(p["position"][p["kind"] == 0][:, 1])
fall = math.sqrt(2 * 9.81 * height)
out = run("checkCase", case, expect=1)
check(f"constant/physicalProperties:4: key 'c0': c0 = 5 m/s is below sqrt(2 g H) = {fall:.3g} m/s" in out
      and "The case is good" not in out, f"checkCase refuses c0 = 5 m/s below sqrt(2 g H) = {fall:.3g} m/s")
out = run("checkCase", case, "-set", f"physicalProperties/c0={2 * fall:.3g}")
check("The case is good" in out, f"and accepts c0 = {2 * fall:.3g} m/s, twice that")

warned("LightFluid", "constant/physicalProperties", "rho0:  1000", "rho0:  1",
       "constant/physicalProperties:2: rho0 = 1 kg/m^3 is far from the density of any liquid")

# Points behind a wall's surface, inside the solid (but inside the domain), by more than dx/2: a
# sensor 0.05 m behind the tank's left side (0.73 dx; its seed walls stand on the surface), a
# probe as far behind its right side. The sensor on the surface at (0 0.1) and the probe in the
# water are not warned about.
warned("SensorInWall", "system/controlDict", "  front:\n",
       "  sensor: { type: wallPressure, points: [(0 0.1), (-0.05 0.1)] }\n  front:\n",
       "wall pressure point (-0.05 0.1) of 'sensor' is behind the wall of region 'tank' (in its solid, or past it), 0.731 dx behind")
warned("ProbeInWall", "system/controlDict", "  front:\n",
       "  probe: { type: probes, points: [(0.5 0.5), (4.05 1)], fields: [p] }\n  front:\n",
       "probe point (4.05 1) of 'probe' is behind the wall of region 'tank' (in its solid, or past it)")
# Lattice walls (3 rows at (k - 1/2) dx behind the surface): the surface itself is clear of the
# rows by dx/2; a sensor 0.1 m behind it, near the second row, is inside.
case = variant("SensorInLatticeWall", "system/particleDict", "placement: surface", "placement: lattice")
edit(f"{case}/system/particleDict", "layers: 0", "layers: 3")
edit(f"{case}/system/controlDict", "  front:\n",
     "  sensor: { type: wallPressure, points: [(0 0.1), (-0.1 0.1)] }\n  front:\n")
run("genParticles", case)
out = run("checkCase", case)
check("wall pressure point (-0.1 0.1) of 'sensor' is behind the wall of region 'tank' (in its solid, or past it), 0.962 dx behind" in out
      and "(0 0.1) of 'sensor' is behind" not in out, "on lattice walls, a sensor a row deep is inside the solid, "
                                                     "one on the surface is not")
# A box obstacle in the air (seed walls on its outline only, hollow): a sensor at its centre, 3.7 dx
# from every wall particle, is inside it; one on its top face 0.75 dx from the corner is not,
# although it lies behind the plane of the corner particle, whose normal points both ways.
case = variant("SensorInObstacle", "system/particleDict", "regions:",
               "regions:\n  post: { type: wall, shape: box, min: (2 1), max: (2.5 1.5), fluidSide: outside }")
edit(f"{case}/system/controlDict", "  front:\n",
     "  sensor: { type: wallPressure, points: [(2.25 1.25), (2.4487 1.5)] }\n  front:\n")
run("genParticles", case)
out = run("checkCase", case)
check("wall pressure point (2.25 1.25) of 'sensor' is behind the wall of region 'post' (in its solid, or past it), "
      "3.65 dx behind" in out and "(2.4487 1.5) of 'sensor' is behind" not in out,
      "a sensor inside a hollow obstacle is behind its wall, one on its face next to a corner is not")

# An obstacle written without fluidSide: outside is a container (its rows outside it, its normals
# in) that no fluid can get into: a closed wall with no fluid inside is warned about, naming the
# key to write. In 2-D a box in the tank's air; in 3-D an STL box above the water of the 3-D tank
# (with fluidSide: inside it makes 416 lattice wall particles in rows around it, with outside 12). Written as
# obstacles, neither is warned about.
out = warned("ObstacleAsContainer", "system/particleDict", "regions:",
             "regions:\n  post: { type: wall, shape: box, min: (2 1), max: (2.5 1.5) }",
             "system/particleDict:16: regions.post: wall region 'post' is a closed surface with fluidSide: inside")
check("but no fluid is inside it" in out and "write 'fluidSide: outside' in regions.post" in out,
      "and says what is wrong and what to write")
case = variant("ObstacleOutside", "system/particleDict", "regions:",
               "regions:\n  post: { type: wall, shape: box, min: (2 1), max: (2.5 1.5), fluidSide: outside }")
run("genParticles", case)
check("The case is good." in run("checkCase", case), "the same box with fluidSide: outside is good")


def tank_with_pile(name, side):
    case = prepare("tutorials/hydrostaticTank3D", f"checkCase{name}")
    particle_dict = f"{case}/system/particleDict"
    edit(particle_dict, "dx:        0.0166666666666667", "dx:        0.05")
    edit(particle_dict, "max:       (0.5 0.5 0.75)", "max:       (0.5 0.5 1)")
    with open(particle_dict, "a") as f:
        f.write(f"  pile: {{ type: wall, shape: stl, file: pile.stl, placement: lattice{side} }}\n")
    os.makedirs(f"{case}/constant/triSurface")
    with open(f"{case}/constant/triSurface/pile.stl", "w") as f:
        f.write(box_stl((0.2, 0.2, 0.72), (0.3, 0.3, 0.85)))
    run("genParticles", case)
    return case, run("checkCase", case)


case, out = tank_with_pile("PileAsContainer", "")
walls = np.count_nonzero(read_state(f"{case}/constant/particles.h5")["region"] == 2)
check("regions.pile: wall region 'pile' is a closed surface with fluidSide: inside" in out
      and f"its {walls} wall particles on its outside" in out and "The case is good" not in out,
      f"3-D: an STL obstacle without fluidSide: outside is warned about ({walls} wall particles)")
case, out = tank_with_pile("PileOutside", ", fluidSide: outside")
walls = np.count_nonzero(read_state(f"{case}/constant/particles.h5")["region"] == 2)
check("The case is good." in out, f"and with fluidSide: outside it is good ({walls} wall particles)")

# A paddle leaks where it retreats past the end of a fixed wall beside it. The 2-D wave flume (dx =
# 0.01 m), whose floor runs on 0.05 m behind the paddle's 0.011 m stroke, is good. A tiny 3-D flume
# (dx = 0.02 m, z up) with a piston of 0.04 m amplitude: its floor runs on 0.1 m behind the paddle,
# its side walls start at the paddle (x = 0); the fluid beside the side walls, carried back 0.04 m
# by the paddle at t = 0.375 s (sin = -1), has no side wall particle within the kernel support.
case = prepare("tutorials/waveFlume", "checkCaseWaveFlume")
set_dx(case, 0.01)
run("genParticles", case)
check("The case is good." in run("checkCase", case), "the 2-D wave flume, its floor under the paddle's stroke, is good")


def flume3d(name, sides_from, displacement="0.04*sin(2*pi*t/0.5), 0, 0"):
    case = prepare("tutorials/hydrostaticTank3D", f"checkCase{name}")
    with open(f"{case}/system/particleDict", "w") as f:
        f.write("dimension: 3\ndx: 0.02\nhdx: 1.333\nregions:\n"
                "  water:  { type: fluid, shape: box, min: (0 0 0), max: (0.3 0.1 0.1) }\n"
                "  paddle: { type: wall, shape: box, min: (0 0 0), max: (0.3 0.1 0.15), sides: [xMin], "
                "placement: lattice, layers: 3 }\n"
                "  floor:  { type: wall, shape: box, min: (-0.1 0 0), max: (0.3 0.1 0.15), sides: [zMin, xMax], "
                "placement: lattice, layers: 3 }\n"
                f"  sides:  {{ type: wall, shape: box, min: ({sides_from} 0 0), max: (0.3 0.1 0.15), "
                "sides: [yMin, yMax], placement: lattice, layers: 3 }\n")
    with open(f"{case}/system/controlDict", "w") as f:
        f.write("application: wcsph\nendTime: 0.5\ndeltaT: 1e-4\nwriteInterval: 0.05\n")
    with open(f"{case}/constant/motionProperties", "w") as f:
        f.write(f"paddle:\n  type: translation\n  displacement: expression {displacement}\n")
    run("genParticles", case)
    return run("checkCase", case)


out = flume3d("PaddleGap", 0)
check("constant/motionProperties:1: moving wall 'paddle' leaves the end of wall region 'sides' behind: at time "
      "0.375 s, 0.04 m from where it starts" in out and "has no particle of 'sides' within the kernel support" in out
      and "Extend 'sides' in system/particleDict under and beside the whole stroke of 'paddle'" in out
      and "'floor' behind" not in out and "The case runs, with 1 warning" in out,
      "3-D: side walls that stop at the paddle's rest position are warned about, with the time, the gap and the fix; "
      "the floor under the stroke is not")
check("The case is good." in flume3d("PaddleSides", -0.1), "and with the side walls under the stroke, it is good")
# Fluid follows a paddle across gravity, not a gate that rises: lifted 0.1 m, past the side walls'
# tops and off the floor, the paddle opens no gap.
check("The case is good." in flume3d("Gate", -0.1, "0, 0, 0.1*t/0.5"), "a paddle that rises like a gate opens no gap")

# ---- The run-time estimate comes from the case's own rate. Without a log, checkCase times steps
# of the case; after a run, it takes the rate that run's log.wcsph ends with. The steps are given
# from the first step's size to its size at the water's fall speed sqrt(2 g H): the run's own step
# count lies between, and so its time at that rate.
case = variant("RunTime", "system/controlDict", "endTime:        6.2", "endTime:        0.5")
run("genParticles", case)
out = run("checkCase", case)
check("the rate of " in out and "steps of the case timed here on 1 thread" in out,
      "without a log.wcsph, the rate is timed on the case's own steps")
log = run("wcsph", case)  # run() keeps it as log.wcsph
steps, rate = re.search(r"^(\d+) steps, (\S+) particle-steps/s, ", log, re.M).groups()
out = run("checkCase", case, "-set", "controlDict/startFrom=startTime")
check(f"at {float(rate):.3g} particle-steps/s: the rate of the case's last run on 1 thread (log.wcsph)" in out,
      f"after a run, the rate is the one its log.wcsph ends with ({float(rate):.3g} particle-steps/s)")
fewest, most = map(float, re.search(r"about (\S+) to (\S+) steps \(the time step shrinks", out).groups())
check(fewest < int(steps) < most, f"and the {steps} steps the run made lie in the estimate's {fewest:.0f} to {most:.0f}")
