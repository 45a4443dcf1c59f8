"""Wave flume: the height of the waves a piston wave maker makes, at the case's waterLevel
gauges, against linear wave-maker theory

    python3 plotWaveFlume.py [case ...]       (default: the current directory)

Theory (Dean & Dalrymple 1991, "Water Wave Mechanics for Engineers and Scientists", sec. 6.2;
Biesel & Suquet 1951): a piston of stroke S (twice its amplitude) moving at the frequency
omega = 2 pi/T in water of depth d makes far from itself waves of height
    H = S * 2 (cosh 2kd - 1) / (sinh 2kd + 2kd),
k the wavenumber of the dispersion relation omega^2 = g k tanh(kd). Near the paddle (within
about 2d) evanescent modes add to the progressive wave; the gauges stand 0.5, 1 and 2
wavelengths away (0.5 L = 4.6 d).

Measure: over the last whole periods of the run that the wave train has fully reached a gauge
(the paddle's ramp, plus the travel at the group velocity, plus one period), a least-squares fit
of a0 + a1 cos(omega t) + b1 sin(omega t) + a2 cos(2 omega t) + b2 sin(2 omega t) to the gauge's
water level; H = 2 sqrt(a1^2 + b1^2), the first harmonic's height, which is what linear
theory gives (the second harmonic, the wave's steepness at work, is reported beside it).
Reads constant/motionProperties (stroke, period, ramp), the region 'water' (its depth),
constant/g and postProcessing/<waterLevel>/0/<name>.dat; writes waveFlume.png in the first case.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MAREA_PROJECT_DIR") or
                                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "etc", "python"))
from mareaPost import case_dictionary, case_dx, formulation_of, function_object_series, region_box  # noqa: E402


def wavenumber(omega, depth, g):
    """k of the linear dispersion relation omega^2 = g k tanh(k d), by Newton's method."""
    k = omega * omega / g / math.sqrt(math.tanh(omega * omega * depth / g))  # Fenton's start
    for _ in range(50):
        f = g * k * math.tanh(k * depth) - omega * omega
        df = g * math.tanh(k * depth) + g * k * depth / math.cosh(k * depth) ** 2
        step = f / df
        k -= step
        if abs(step) < 1e-14 * k:
            break
    return k


def piston_height_ratio(kd):
    """H/S of a piston wave maker (Biesel's transfer function)."""
    return 2.0 * (math.cosh(2 * kd) - 1.0) / (math.sinh(2 * kd) + 2 * kd)


class Flume:
    """The case's wave maker and water: stroke S, period T, ramp, depth d, g; the linear wave."""

    def __init__(self, case):
        motion = case_dictionary(case, "constant/motionProperties")
        constants = motion.entry("constants", {})
        self.stroke = float(constants["stroke"])
        self.period = float(constants["period"])
        self.ramp = float(constants.get("ramp", 0.0))
        low, high = region_box(case, "water")
        self.depth = high[1] - low[1]
        self.still = high[1]
        self.g = float(np.linalg.norm(case_dictionary(case, "constant/g").vector("value")))
        self.omega = 2 * math.pi / self.period
        self.k = wavenumber(self.omega, self.depth, self.g)
        self.L = 2 * math.pi / self.k
        kd = self.k * self.depth
        self.group_velocity = 0.5 * self.omega / self.k * (1 + 2 * kd / math.sinh(2 * kd))
        self.H = self.stroke * piston_height_ratio(kd)

    def settled(self, x):
        """The time from which the wave train at x has its full height."""
        return self.ramp + x / self.group_velocity + self.period


def gauges(case):
    """(t, feet x, levels per foot, name) of the case's first waterLevel function object."""
    series = function_object_series(case, "waterLevel")
    feet = [float(line.split("(")[1].split()[0]) for line in series.comments if line.startswith("foot")]
    return series.t, feet, series.values(), series.name


def harmonics(t, level, omega):
    """(first-harmonic height, second-harmonic height, mean) of a least-squares fit."""
    columns = [np.ones_like(t), np.cos(omega * t), np.sin(omega * t), np.cos(2 * omega * t), np.sin(2 * omega * t)]
    coefficients, *_ = np.linalg.lstsq(np.column_stack(columns), level, rcond=None)
    a0, a1, b1, a2, b2 = coefficients
    return 2 * math.hypot(a1, b1), 2 * math.hypot(a2, b2), a0


def measures(case):
    """Per gauge: (x, x/L, H measured, H/H_theory, second harmonic/H, periods fitted); the flume."""
    flume = Flume(case)
    t, feet, levels, _ = gauges(case)
    rows = []
    for x, level in zip(feet, levels.T):
        periods = math.floor((t[-1] - flume.settled(x)) / flume.period)
        if periods < 1:
            rows.append((x, x / flume.L, math.nan, math.nan, math.nan, 0))
            continue
        window = t >= t[-1] - periods * flume.period - 1e-9
        H1, H2, _ = harmonics(t[window], level[window], flume.omega)
        rows.append((x, x / flume.L, H1, H1 / flume.H, H2 / H1, periods))
    return rows, flume


def report(case, damped_from=None):
    rows, flume = measures(case)
    print(f"{case} ({formulation_of(case)}), dx = {case_dx(case):g} m: d = {flume.depth:g} m, T = {flume.period:g} s, "
          f"S = {flume.stroke:g} m -> L = {flume.L:.4f} m, kd = {flume.k * flume.depth:.4f}, "
          f"H (Biesel) = {flume.H:.5f} m, H/L = {flume.H / flume.L:.4f}, H/dx = {flume.H / case_dx(case):.2f}")
    for x, xL, H1, ratio, second, periods in rows:
        if periods == 0:
            print(f"  gauge x = {x:g} m ({xL:.2f} L): the wave train has not settled there by the end of the run")
            continue
        print(f"  gauge x = {x:g} m ({xL:.2f} L): H = {H1:.5f} m over {periods} periods, "
              f"{100 * (ratio - 1):+.1f}% of Biesel's; second harmonic {100 * second:.1f}% of it")
    return rows, flume


def main(cases):
    results = [(case, report(case)) for case in cases]
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        print("skipping waveFlume.png: matplotlib is missing (install python3-matplotlib)")
        return
    case0, (_, flume) = results[0]
    t, feet, levels, _ = gauges(case0)
    fig, axes = plt.subplots(len(feet) + 1, 1, figsize=(8, 1.9 * (len(feet) + 1)))
    for ax, x, level in zip(axes, feet, levels.T):
        ax.plot(t, (level - flume.still) * 1000, "b-", lw=0.8, label=f"{formulation_of(case0)}")
        for sign in (1, -1):
            ax.axhline(sign * 500 * flume.H, color="k", ls=":", lw=0.8)
        ax.axvline(flume.settled(x), color="g", ls="--", lw=0.8)
        ax.set_ylabel("level - d (mm)")
        ax.set_title(f"gauge at x = {x:g} m ({x / flume.L:.2f} L); dotted: +-H/2 of Biesel's theory, "
                     "dashed: wave train settled", fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[len(feet) - 1].set_xlabel("t (s)")
    ax = axes[-1]
    for m, (case, (rows, _)) in enumerate(results):
        xs = [r[1] for r in rows if r[5] > 0]
        ratios = [r[3] for r in rows if r[5] > 0]
        ax.plot(xs, ratios, ["bo-", "rs--", "g^:"][m % 3], label=f"{formulation_of(case)}, dx = {case_dx(case):g} m")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.axhspan(0.95, 1.05, color="k", alpha=0.08, label="within 5%")
    ax.set_xlabel("x / L from the paddle")
    ax.set_ylabel("H / H_Biesel")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    fig.suptitle("Wave flume: piston wave maker against linear theory (Biesel)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(cases[0], "waveFlume.png"), dpi=120)
    print(f"wrote {os.path.join(cases[0], 'waveFlume.png')}")


if __name__ == "__main__":
    main(sys.argv[1:] or ["."])
