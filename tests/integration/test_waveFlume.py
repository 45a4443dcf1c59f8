"""The waveFlume tutorial at reduced size: dx = 0.01 m (H/dx = 1.5, the tutorial 3), the flume
cut to 3 m with its damping zone over the last metre, run to two settled periods at the gauge
half a wavelength (0.5 L = 4.6 d) from the paddle. Checks:
  - damping zones with the Verlet integrator are refused at the start;
  - the piston's walls stand exactly where constant/motionProperties puts them at the end
    (x0 + d(t), to 1e-12 m), and no fluid or wall particle is lost or leaves the flume;
  - the wave height at 0.5 L within 10% of Biesel's linear wave-maker theory (the tutorial's
    plotWaveFlume.py measures it): measured -7.6% with the tutorial's laminar + SPS viscosity
    (-12.1% with the modern preset's artificial alpha = 0.01, which also takes another 7% of
    the height per half wavelength). The tutorial itself (H/dx = 3, 6 m) measures -7.9%, -11.2%
    and -13.8% at 0.5, 1 and 2 L: the issue's target, 5% at 2 L, is not reached (README.md).
"""
import math
import os
import sys

import numpy as np
from mareaCase import (SOURCE_DIR, check, check_contained_and_conserved, edit, prepare, read_state, run, set_dx,
                       time_directories)

sys.path.insert(0, os.path.join(SOURCE_DIR, "tutorials", "waveFlume"))
import plotWaveFlume as flume_theory  # noqa: E402  (the tutorial's theory and measures)

case = prepare("tutorials/waveFlume", "waveFlume")
set_dx(case, 0.01)
for region in ("max:   (6 0.2)", "max:       (6 0.3)"):
    edit(f"{case}/system/particleDict", region, region.replace("(6 ", "(3 "))
edit(f"{case}/system/particleDict", "max: (6.1 0.4)", "max: (3.1 0.4)")
edit(f"{case}/constant/dampingZones", "start: (4.4 0)", "start: (2.0 0)")
edit(f"{case}/constant/dampingZones", "end:   (6.0 0)", "end:   (3.0 0)")
edit(f"{case}/system/controlDict", "points:    [(0.913 0), (1.826 0), (3.652 0), (5.2 0)]",
     "points:    [(0.913 0), (1.826 0)]")
flume = flume_theory.Flume(case)
end = flume.settled(0.913) + 2 * flume.period + 0.02
run("genParticles", case)
refused = run("wcsph", case, "-set", "sphSchemes/integrator/type=verlet", expect=1)
check("constant/dampingZones:5" in refused and "Verlet" in refused and "symplectic" in refused,
      "wcsph refuses damping zones with the Verlet integrator (it steps from two steps back)")
log = run("wcsph", case, "-set", f"controlDict/endTime={end:.3f}", "-set", "controlDict/writeInterval=1")
check("Motion      : paddle" in log and "Damping     : beach" in log, "the log names the paddle's motion and the beach")

# The paddle's walls at the end: where the displacement puts them, from where genParticles made them.
start = read_state(f"{case}/constant/particles.h5")
last = read_state(f"{case}/{time_directories(case)[-1]}/state.h5")
names = [n.decode() if isinstance(n, bytes) else str(n) for n in start["regionNames"]]
paddle = names.index("paddle")
t = float(last["time"])
ramp = 0.5 * (1 - math.cos(math.pi * t / flume.ramp)) if t < flume.ramp else 1.0
d = flume.stroke / 2 * math.sin(2 * math.pi * t / flume.period) * ramp
ids0 = start["id"][start["region"] == paddle]
x0 = start["position"][start["region"] == paddle]
order = np.argsort(last["id"])
at = order[np.searchsorted(last["id"][order], ids0)]
moved = last["position"][at] - x0
error = max(np.abs(moved[:, 0] - d).max(), np.abs(moved[:, 1]).max())
check(len(ids0) > 0 and error < 1e-12,
      f"the {len(ids0)} paddle walls moved by d(t = {t:.4f} s) = {d * 1000:.4f} mm along x to {error:.1e} m")
check_contained_and_conserved(case, (-0.02, 0.0), (3.0, 0.3), "flume")

rows, _ = flume_theory.report(case)
x, xL, H, ratio, second, periods = rows[0]
check(periods >= 2 and abs(ratio - 1) < 0.10,
      f"wave height at {xL:.2f} L: {H * 1000:.2f} mm over {periods} periods, Biesel's {flume.H * 1000:.2f} mm: "
      f"{100 * (ratio - 1):+.1f}% (within 10% at H/dx = 1.5)")
