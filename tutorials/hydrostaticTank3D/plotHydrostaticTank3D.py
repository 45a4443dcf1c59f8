"""Hydrostatic tank in 3-D (z up): the pressure at the probes of known depth against
rho0 g depth over time.

    python3 plotHydrostaticTank3D.py [case]        (default: the current directory)

The water at rest fills the region 'water' of system/particleDict up to z = H; a point at
height z lies at depth H - z and the pressure there is rho0 g (H - z) (gauge pressure, the
Tait equation of state without a background pressure). The probes are those of the function
objects `depthProbes` (probes of p inside the water) and `wallSensors` (wallPressure on the
floor and a side wall) of system/controlDict; their points, H, rho0 and g are read from the
case's dictionaries. Prints, for each probe, the pressure at the last sample and its error
relative to rho0 g depth, and writes hydrostaticTank3D.png (p / (rho0 g depth) against t).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MAREA_PROJECT_DIR") or
                                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "etc", "python"))
from mareaPost import case_dictionary, function_object_series, region_box, vector  # noqa: E402

OBJECTS = ("depthProbes", "wallSensors")


def probes(case):
    """[(object, point, depth, t, p(t), rho0 g depth)] for every point of the function objects
    depthProbes and wallSensors of the case."""
    control = case_dictionary(case, "system/controlDict")
    g = float(np.linalg.norm(case_dictionary(case, "constant/g").vector("value")))
    rho0 = case_dictionary(case, "constant/physicalProperties").number("rho0")
    H = region_box(case, "water")[1][2]
    out = []
    for name in OBJECTS:
        points = control.entry(f"functions/{name}/points")
        series = function_object_series(case, name)
        t, p = series.t, series.values()
        if p.shape[1] != len(points):
            raise SystemExit(f"{case}: postProcessing/{name} has {p.shape[1]} columns, the controlDict "
                             f"{len(points)} points (probes of p only)")
        for k, text in enumerate(points):
            x = vector(text)
            depth = H - x[2]
            out.append((name, x, depth, t, p[:, k], rho0 * g * depth))
    return out


def main(case):
    rows = probes(case)
    for name, x, depth, t, p, exact in rows:
        print(f"{name:12s} ({x[0]:g} {x[1]:g} {x[2]:g}) depth {depth:.4f} m: p = {p[-1]:9.2f} Pa at "
              f"t = {t[-1]:g} s, rho0 g depth = {exact:9.2f} Pa, error {100 * (p[-1] / exact - 1):+.2f}%")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot")
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, x, depth, t, p, exact in rows:
        ax.plot(t, p / exact, label=f"{name} z = {x[2]:g} m (depth {depth:g} m)")
    ax.axhspan(0.98, 1.02, color="0.9", label="within 2%")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("p / (rho0 g depth)")
    ax.set_ylim(0.9, 1.1)
    ax.set_title("3-D hydrostatic tank: pressure at known depths")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(case, "hydrostaticTank3D.png"), dpi=120)
    print("wrote", os.path.join(case, "hydrostaticTank3D.png"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
