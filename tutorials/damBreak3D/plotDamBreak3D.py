"""SPHERIC Benchmark Test 2 (Kleefsman et al. 2005, the MARIN experiment): the water heights at
the wave probes and the pressures on the box against the experiment.

    python3 plotDamBreak3D.py [case ...]       (default: the current directory)

The experiment's record (kleefsman2005.csv, beside this script, with its source) holds means over
blocks of 10 samples of a 1 kHz record (100 Hz). The case samples its probes at 1 kHz
(system/controlDict); the simulated signals are averaged over the same 10 ms blocks before they
are compared, so that a peak is compared with a peak of the same width.

Measures, each printed next to the experiment's:
  - the wave's arrival at H2: the first time its height passes ARRIVAL_LEVEL (linear between
    blocks);
  - the RMS difference of the heights at H2 and H4 over RMS_WINDOW, against the column's initial
    height H (the experiment's 0.55 m);
  - the first impact on P1: the first time its pressure passes IMPACT_LEVEL;
  - the peaks of P1, P3, P5 and P7.
Reads postProcessing/ of the case's waterLevel and wallPressure function objects (the first of
each type: H1-H4 and P1-P8 in the document's order); writes damBreak3D.png in the first case.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MAREA_PROJECT_DIR") or
                                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "etc", "python"))
from mareaPost import case_dx, formulation_of, function_object_series  # noqa: E402

EXPERIMENT_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "kleefsman2005.csv")
EXPERIMENT_H = 0.55       # m: the water column's initial height in the experiment
BLOCK = 0.01              # s: the experiment's record is a mean over each 10 ms
ARRIVAL_LEVEL = 0.05      # m (0.09 H): above a single layer of particles at coarse spacings
IMPACT_LEVEL = 1000.0     # Pa: about a tenth of the experiment's first peak on P1
RMS_WINDOW = (0.0, 6.0)   # s
HEIGHTS = ("H1", "H2", "H3", "H4")
PRESSURES = ("P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8")


def experiment():
    """{column: values} of kleefsman2005.csv, 't' the block times (s)."""
    with open(EXPERIMENT_FILE) as f:
        lines = [line for line in f if not line.startswith("#")]
    names = lines[0].strip().split(",")
    data = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    out = {name.split("_")[0]: data[:, k] for k, name in enumerate(names)}
    out["t"] = out.pop("t")
    return out


def block_means(t, values):
    """(block times, block means) of samples (t, values[time, column]) over the 10 ms blocks
    [k BLOCK, (k + 1) BLOCK), as the experiment's record was made."""
    blocks = np.floor(t / BLOCK + 1e-9).astype(int)
    keys, start = np.unique(blocks, return_index=True)
    counts = np.diff(np.append(start, len(t)))
    sums = np.add.reduceat(values, start, axis=0)
    return np.add.reduceat(t, start) / counts, sums / counts[:, None]


def first_crossing(t, signal, level):
    """The first time signal passes level upwards, linear between samples (nan if never)."""
    above = np.nonzero(signal > level)[0]
    if not len(above):
        return math.nan
    k = above[0]
    if k == 0:
        return t[0]
    return float(np.interp(level, [signal[k - 1], signal[k]], [t[k - 1], t[k]]))


def rms_difference(t, signal, t_ref, reference, window):
    """RMS of signal - reference over the reference's times in window (signal interpolated)."""
    inside = (t_ref >= window[0]) & (t_ref <= window[1]) & (t_ref >= t[0]) & (t_ref <= t[-1])
    if not inside.any():
        return math.nan
    return float(np.sqrt(np.mean((np.interp(t_ref[inside], t, signal) - reference[inside]) ** 2)))


class Probes:
    """A case's probes, block-averaged: t, {'H1': height, ..., 'P1': pressure, ...}."""

    def __init__(self, case):
        heights = function_object_series(case, "waterLevel")
        pressures = function_object_series(case, "wallPressure")
        if len(heights.columns) != len(HEIGHTS) or len(pressures.columns) != len(PRESSURES):
            raise SystemExit(f"{case}/system/controlDict: expected the document's {len(HEIGHTS)} wave probes "
                             f"({heights.name}) and {len(PRESSURES)} pressure sensors ({pressures.name})")
        t_h, h = block_means(heights.t, heights.values())
        t_p, p = block_means(pressures.t, pressures.values())
        n = min(len(t_h), len(t_p))
        self.t = t_h[:n]
        self.signals = {name: h[:n, k] for k, name in enumerate(HEIGHTS)}
        self.signals.update({name: p[:n, k] for k, name in enumerate(PRESSURES)})


def measures(t, signals, t_ref=None, reference=None):
    """{name: value} of the measures of one set of signals (and its RMS against a reference)."""
    out = {"arrival H2": first_crossing(t, signals["H2"], ARRIVAL_LEVEL),
           "impact P1": first_crossing(t, signals["P1"], IMPACT_LEVEL)}
    for name in ("P1", "P3", "P5", "P7"):
        k = int(np.argmax(signals[name]))
        out[f"peak {name}"] = (float(signals[name][k]), float(t[k]))
    if reference is not None:
        for name in ("H2", "H4"):
            out[f"rms {name}"] = rms_difference(t, signals[name], t_ref, reference[name], RMS_WINDOW)
    return out


def report(case):
    """Prints the case's measures against the experiment's; returns (probes, measures)."""
    probes = Probes(case)
    ref = experiment()
    mine = measures(probes.t, probes.signals, ref["t"], ref)
    theirs = measures(ref["t"], ref)
    print(f"{case} ({formulation_of(case)}), dx = {case_dx(case):g} m, to t = {probes.t[-1]:.2f} s")
    print(f"  arrival at H2 (height > {ARRIVAL_LEVEL:g} m): {mine['arrival H2']:.3f} s, experiment "
          f"{theirs['arrival H2']:.3f} s ({mine['arrival H2'] - theirs['arrival H2']:+.3f} s)")
    for name in ("H2", "H4"):
        print(f"  RMS height difference at {name} over {RMS_WINDOW[0]:g}-{min(RMS_WINDOW[1], probes.t[-1]):.2f} s: "
              f"{mine[f'rms {name}']:.4f} m = {100 * mine[f'rms {name}'] / EXPERIMENT_H:.1f}% of H")
    print(f"  first impact on P1 (p > {IMPACT_LEVEL:g} Pa): {mine['impact P1']:.3f} s, experiment "
          f"{theirs['impact P1']:.3f} s ({mine['impact P1'] - theirs['impact P1']:+.3f} s)")
    for name in ("P1", "P3", "P5", "P7"):
        (p, tp), (q, tq) = mine[f"peak {name}"], theirs[f"peak {name}"]
        print(f"  peak {name} (10 ms means): {p:.0f} Pa at {tp:.3f} s, experiment {q:.0f} Pa at {tq:.3f} s")
    return probes, mine


def main(cases):
    results = [(case, report(case)[0]) for case in cases]
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        print("skipping damBreak3D.png: matplotlib is missing (install python3-matplotlib)")
        return
    ref = experiment()
    names = HEIGHTS + PRESSURES
    fig, axes = plt.subplots(4, 3, figsize=(14, 11), sharex=True)
    for ax, name in zip(axes.T.ravel(), names):
        if name in ref:
            ax.plot(ref["t"], ref[name], "k-", lw=1.0, label="experiment (MARIN)")
        for case, probes in results:
            ax.plot(probes.t, probes.signals[name], lw=0.9, label=f"marea dx = {case_dx(case):.3g} m")
        ax.set_title(name, fontsize=9, loc="left")
        ax.set_ylabel("height (m)" if name.startswith("H") else "p (Pa)", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)", fontsize=8)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("SPHERIC Test 2 (Kleefsman et al. 2005): water heights and pressures on the box, 10 ms means")
    fig.tight_layout()
    out = os.path.join(cases[0], "damBreak3D.png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1:] or ["."])
