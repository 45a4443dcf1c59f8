"""Dam break of Lobovsky et al. (2014): pressure on the downstream wall against the experiment,
in the experiment's dimensionless variables

    T = t sqrt(g/H),   p/(rho0 g H)        (H: the water column's height)

    python3 plotLobovsky.py [case ...]       (default: the current directory)

Reference: Lobovsky, Botia-Vera, Castellana, Mas-Soler & Souto-Iglesias (2014), "Experimental
investigation of dynamic pressure loads during dam break", J. Fluids Struct. 48:407-434,
doi:10.1016/j.jfluidstructs.2014.03.009: H = 0.3 m, column 0.6 m long, tank 1.61 m long. The
curve of sensor 1 (3 mm above the floor on the downstream wall) is a single curve digitized from
the paper's figure (as PySPH carries it: pysph/examples/db_exp_data.py, lobovsky_exp_data_p1);
its peak is approximate (impact peaks scatter between repeats of the experiment), and its small
values before the impact (up to 0.02) are the digitization's, not a pressure.

Measures, for sensor 1 (the first wallPressure point): the first impact, the first T at which
p/(rho0 g H) exceeds IMPACT_LEVEL; the mean of p/(rho0 g H) over T from 3 to 6; the peak.
Reads postProcessing/ of the case's wallPressure function object; writes
damBreakLobovsky.png (every probe, and the experiment) in the first case.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MAREA_PROJECT_DIR") or
                                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "etc", "python"))
from mareaPost import case_dictionary, case_dx, formulation_of, function_object_series, region_box  # noqa: E402

# Sensor 1, (T, p/(rho g H)), Lobovsky et al. (2014) as digitized (see above).
EXPERIMENT_SENSOR1 = np.array([
    (0.081, 0.023), (0.247, 0.020), (0.412, 0.017), (0.578, 0.014), (0.743, 0.011), (0.909, 0.008),
    (1.074, 0.005), (1.239, 0.002), (1.405, 0.000), (1.570, 0.003), (1.736, 0.006), (1.901, 0.009),
    (2.066, 0.012), (2.232, 0.015), (2.382, 0.004), (2.427, 0.173), (2.427, 0.364), (2.435, 1.612),
    (2.435, 1.260), (2.435, 0.908), (2.435, 0.556), (2.435, 1.973), (2.450, 2.843), (2.450, 2.499),
    (2.498, 2.040), (2.564, 1.953), (2.630, 1.725), (2.675, 1.551), (2.758, 1.335), (2.829, 1.202),
    (2.924, 1.062), (3.089, 0.883), (3.170, 0.832), (3.255, 0.775), (3.420, 0.718), (3.585, 0.689),
    (3.751, 0.707), (3.916, 0.644), (4.082, 0.599), (4.247, 0.555), (4.413, 0.559), (4.578, 0.532),
    (4.743, 0.578), (4.909, 0.607), (5.074, 0.573), (5.240, 0.531), (5.405, 0.544), (5.571, 0.579),
    (5.736, 0.621), (5.901, 0.793), (5.974, 0.909), (6.067, 0.816), (6.232, 0.839), (6.307, 0.794),
    (6.398, 0.824), (6.495, 0.790), (6.563, 0.766), (6.649, 0.696), (6.729, 0.700), (6.886, 0.651),
    (6.982, 0.618),
])
IMPACT_LEVEL = 0.5      # p/(rho0 g H) that marks the impact (the experiment crosses it at T = 2.43)
MEAN_WINDOW = (3.0, 6.0)


def wall_pressure(case):
    """(t, columns {label: p}, name) of the case's wallPressure function object."""
    series = function_object_series(case, "wallPressure")
    return series.t, series.columns, series.name


class Column:
    """H (the fluid region 'water' from the floor), rho0 and |g| of the case."""

    def __init__(self, case):
        low, high = region_box(case, "water")
        self.H = high[1] - low[1]
        self.rho0 = case_dictionary(case, "constant/physicalProperties").number("rho0")
        self.g = float(np.linalg.norm(case_dictionary(case, "constant/g").vector("value")))


def measures(T, p):
    """(first impact T, mean over MEAN_WINDOW, peak, T of the peak) of a p/(rho g H) curve."""
    above = np.nonzero(p > IMPACT_LEVEL)[0]
    impact = math.nan
    if len(above):
        k = above[0]
        impact = T[k] if k == 0 else np.interp(IMPACT_LEVEL, [p[k - 1], p[k]], [T[k - 1], T[k]])
    window = (T >= MEAN_WINDOW[0]) & (T <= MEAN_WINDOW[1])
    # The mean over T of a curve sampled unevenly (the digitized one): the trapezoidal integral.
    mean = np.trapz(p[window], T[window]) / (T[window][-1] - T[window][0]) if window.sum() > 1 else math.nan
    k = int(np.argmax(p))
    return impact, mean, p[k], T[k]


def report(case):
    """Prints sensor 1's measures against the experiment's; returns (T, {label: p/(rho g H)})."""
    column = Column(case)
    t, columns, name = wall_pressure(case)
    T = t * math.sqrt(column.g / column.H)
    scaled = {label: p / (column.rho0 * column.g * column.H) for label, p in columns.items()}
    first = next(iter(scaled))
    mine = measures(T, scaled[first])
    theirs = measures(EXPERIMENT_SENSOR1[:, 0], EXPERIMENT_SENSOR1[:, 1])
    print(f"{case} ({formulation_of(case)}), dx = {case_dx(case):g} m, H = {column.H:g} m: sensor 1 = {first}")
    print(f"  first impact (p > {IMPACT_LEVEL} rho g H): T = {mine[0]:.3f}, experiment {theirs[0]:.3f} "
          f"(difference {mine[0] - theirs[0]:+.3f})")
    print(f"  mean p/(rho g H) over T {MEAN_WINDOW[0]:g}-{MEAN_WINDOW[1]:g}: {mine[1]:.3f}, experiment {theirs[1]:.3f} "
          f"({100 * (mine[1] / theirs[1] - 1):+.1f}%)")
    print(f"  peak p/(rho g H): {mine[2]:.2f} at T = {mine[3]:.3f}, experiment {theirs[2]:.2f} at T = {theirs[3]:.3f}")
    return T, scaled


def main(cases):
    curves = [(case, report(case)) for case in cases]
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        print("skipping damBreakLobovsky.png: matplotlib is missing (install python3-matplotlib)")
        return
    probes = list(curves[0][1][1].keys())
    fig, axes = plt.subplots(len(probes), 1, figsize=(8, 2.4 * len(probes)), sharex=True)
    axes = np.atleast_1d(axes)
    for k, (ax, label) in enumerate(zip(axes, probes)):
        for m, (case, (T, scaled)) in enumerate(curves):
            if label in scaled:
                ax.plot(T, scaled[label], ["b-", "r--", "g:"][m % 3], lw=0.9, label=formulation_of(case))
        if k == 0:
            ax.plot(EXPERIMENT_SENSOR1[:, 0], EXPERIMENT_SENSOR1[:, 1], "k.", ms=3,
                    label="Lobovsky et al. (2014), sensor 1")
        ax.set_ylabel("p / (rho g H)")
        ax.set_title(label, fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    axes[-1].set_xlabel(r"T = t $\sqrt{g/H}$")
    fig.suptitle("Dam break (Lobovsky et al. 2014): pressure on the downstream wall", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(cases[0], "damBreakLobovsky.png"), dpi=120)
    print(f"wrote {os.path.join(cases[0], 'damBreakLobovsky.png')}")


if __name__ == "__main__":
    main(sys.argv[1:] or ["."])
