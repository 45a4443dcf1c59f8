"""Shear-driven (lid-driven) cavity at Re = U L/nu = 100: marea's centreline velocity and primary
vortex centre of the last write time against Ghia, Ghia & Shin (1982).

    python3 plotShearDrivenCavityRe100.py [case]        (default: the current directory)

Reference: Ghia, U., Ghia, K. N. & Shin, C. T. (1982), "High-Re solutions for incompressible
flow using the Navier-Stokes equations and a multigrid method", J. Comput. Phys. 48:387-411:
Table I (u/U along the vertical line through the cavity's centre, Re = 100 column), Table II
(v/U along the horizontal line through the centre, Re = 100 column), and Table III/IV (the
primary vortex of Re = 100 at x/L = 0.6172, y/L = 0.7344, psi = -0.103423 U L); a 129 x 129
multigrid vorticity-stream-function solution. The tables are carried below at their 17
points, the walls included.

The interpolation (Shepard kernel average, the walls carrying the generalised wall's ghost
velocity), the stream function and the vortex centre are those of the shearDrivenCavity
tutorial's plotShearDrivenCavity.py (read from $MAREA_PROJECT_DIR/tutorials/shearDrivenCavity,
or the sibling directory). The errors are over Ghia's 15 interior points of each line (the two
wall points carry the imposed wall velocity), relative to U: the root-mean-square (L2) and the
largest difference of the interpolated centrelines, and the root-mean-square difference of the
particles' own velocity there (the mean of the fluid particles within dx of each point, no
interpolation).

Writes postProcessing/centreline/<t>/{u_vertical,v_horizontal,vortexCentre}.dat (as the
Re = 1 tutorial), postProcessing/centreline/<t>/ghia.dat (Ghia's points with marea's values)
and shearDrivenCavityRe100.png.
"""
import os
import sys

import numpy as np

_here = os.path.dirname(os.path.abspath(__file__))
for _path in (os.path.join(os.environ.get("MAREA_PROJECT_DIR", ""), "tutorials", "shearDrivenCavity"),
              os.path.join(_here, "..", "shearDrivenCavity")):
    if os.path.isfile(os.path.join(_path, "plotShearDrivenCavity.py")):
        sys.path.insert(0, _path)
        break
import plotShearDrivenCavity as cavity  # noqa: E402


# Ghia, Ghia & Shin (1982), Table I, Re = 100: y/L and u/U on the vertical centreline.
GHIA_Y = np.array([1.0000, 0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000,
                   0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547, 0.0000])
GHIA_U = np.array([1.00000, 0.84123, 0.78871, 0.73722, 0.68717, 0.23151, 0.00332, -0.13641,
                   -0.20581, -0.21090, -0.15662, -0.10150, -0.06434, -0.04775, -0.04192,
                   -0.03717, 0.00000])
# Table II, Re = 100: x/L and v/U on the horizontal centreline.
GHIA_X = np.array([1.0000, 0.9688, 0.9609, 0.9531, 0.9453, 0.9063, 0.8594, 0.8047, 0.5000,
                   0.2344, 0.2266, 0.1563, 0.0938, 0.0781, 0.0703, 0.0625, 0.0000])
GHIA_V = np.array([0.00000, -0.05906, -0.07391, -0.08864, -0.10313, -0.16914, -0.22445,
                   -0.24533, 0.05454, 0.17527, 0.17507, 0.16077, 0.12317, 0.10890, 0.10091,
                   0.09233, 0.00000])
GHIA_CENTRE = (0.6172, 0.7344)     # x/L, y/L of the primary vortex (psi = -0.103423 U L)


def particle_means(state, points):
    """The mean velocity of the fluid particles within dx of each point (n, 2), no interpolation:
    what the particles themselves say there; nan where none is that near."""
    fluid = state["kind"] == 0
    x, v = state["position"][fluid][:, :2], state["velocity"][fluid][:, :2]
    out = np.full((len(points), 2), np.nan)
    for k, p in enumerate(points):
        near = np.linalg.norm(x - p, axis=1) <= state["dx"]
        if near.any():
            out[k] = v[near].mean(axis=0)
    return out


def errors(a):
    """Against Ghia's interior points, relative to U: the L2 (RMS) and largest differences of the
    interpolated centrelines (l2u, maxu, l2v, maxv, and u, v there), the RMS of the particles'
    own mean within dx of each point (rmsu, rmsv, and um, vm), and the distance of the vortex
    centre from Ghia's, in L."""
    U, L = a["state"]["U"], a["state"]["L"]
    s = a["t"] / L
    u = np.interp(GHIA_Y[1:-1], s, a["u"] / U)
    v = np.interp(GHIA_X[1:-1], s, a["v"] / U)
    du, dv = u - GHIA_U[1:-1], v - GHIA_V[1:-1]
    um = particle_means(a["state"], np.column_stack([np.full(15, 0.5 * L), GHIA_Y[1:-1] * L]))[:, 0] / U
    vm = particle_means(a["state"], np.column_stack([GHIA_X[1:-1] * L, np.full(15, 0.5 * L)]))[:, 1] / U
    cx, cy, _ = a["centre"]
    return dict(l2u=np.sqrt(np.mean(du**2)), maxu=np.abs(du).max(), l2v=np.sqrt(np.mean(dv**2)),
                maxv=np.abs(dv).max(), u=u, v=v, um=um, vm=vm,
                rmsu=np.sqrt(np.mean((um - GHIA_U[1:-1]) ** 2)), rmsv=np.sqrt(np.mean((vm - GHIA_V[1:-1]) ** 2)),
                centre=np.hypot(cx / L - GHIA_CENTRE[0], cy / L - GHIA_CENTRE[1]))


def steady_window(case):
    """The window of the case's steadyState function object, read from the header of its table
    (postProcessing/<name>/<start>/<name>.dat, '# window: 0.05 s'); None without one."""
    root = os.path.join(case, "postProcessing")
    for name in sorted(os.listdir(root)) if os.path.isdir(root) else []:
        for start in sorted(os.listdir(os.path.join(root, name))):
            table = os.path.join(root, name, start, name + ".dat")
            if not os.path.isfile(table):
                continue
            with open(table) as f:
                header = [line for line in f if line.startswith("#")]
            if "# Type: steadyState\n" in header:
                return next(float(line.split()[2]) for line in header if line.startswith("# window:"))
    return None


def window_means(case, times, window):
    """The particles' means at Ghia's points averaged over the writes of the last window (the
    steady flow's mean, without the particles' noise of one write): (rms u, rms v, writes)."""
    t_last = times[-1][0]
    picked = [(t, name) for t, name in times if t >= t_last - window * (1 + 1e-9)]
    found = [errors(cavity.analyse(case, name)) for _, name in picked]
    um = np.mean([e["um"] for e in found], axis=0)
    vm = np.mean([e["vm"] for e in found], axis=0)
    return (np.sqrt(np.mean((um - GHIA_U[1:-1]) ** 2)), np.sqrt(np.mean((vm - GHIA_V[1:-1]) ** 2)), picked)


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    times = cavity.time_directories(case)
    if not times:
        raise SystemExit(f"{case}: no time directory with a state.h5")
    t_last, name = times[-1]
    a = cavity.analyse(case, name)
    s = a["state"]
    L = s["L"]
    out = cavity.write(case, name, a)
    e = errors(a)
    np.savetxt(os.path.join(out, "ghia.dat"),
               np.column_stack([GHIA_Y[1:-1], GHIA_U[1:-1], e["u"], e["um"], GHIA_X[1:-1], GHIA_V[1:-1], e["v"],
                                e["vm"]]),
               header="Ghia, Ghia & Shin (1982, J. Comput. Phys. 48:387), Re = 100, interior points, with marea's "
                      "values interpolated there and the mean of the fluid particles within dx of them\n"
                      "y/L u/U_Ghia u/U_marea u/U_particles x/L v/U_Ghia v/U_marea v/U_particles")
    cx, cy, cpsi = a["centre"]
    rmin, rmax = cavity.density_range(s)
    print(f"t = {t_last:g} s, U = {s['U']:g} m/s, dx = {s['dx']:g} m ({round(L / s['dx'])} x {round(L / s['dx'])}):")
    print(f"  u on x = L/2 against Ghia et al. (1982): L2 error {100 * e['l2u']:.2f}% of U, largest {100 * e['maxu']:.2f}%")
    print(f"  v on y = L/2 against Ghia et al. (1982): L2 error {100 * e['l2v']:.2f}% of U, largest {100 * e['maxv']:.2f}%")
    print(f"  the particles within dx of Ghia's points: RMS of (u - u_Ghia)/U {e['rmsu']:.4f}, "
          f"of (v - v_Ghia)/U {e['rmsv']:.4f}")
    window = steady_window(case)
    if window is not None and len(times) > 1:
        rmsu, rmsv, picked = window_means(case, times, window)
        print(f"  the same, averaged over the {len(picked)} writes of the last {window:g} s (steadyState's window, "
              f"from t = {picked[0][0]:g} s): RMS u {rmsu:.4f}, v {rmsv:.4f}")
    print(f"  vortex centre ({cx / L:.4f}, {cy / L:.4f}) L, Ghia ({GHIA_CENTRE[0]}, {GHIA_CENTRE[1]}): "
          f"{e['centre']:.4f} L apart; psi_min {cpsi / (s['U'] * L):.5f} U L (Ghia -0.103423)")
    print(f"  fluid density {rmin:.2f} .. {rmax:.2f} kg/m^3")
    if len(times) > 1:
        for ta, tb, change in cavity.steady_change(case, times, a):
            print(f"  steady? the centreline profiles changed by at most {100 * change:.2f}% of U "
                  f"from t = {ta:g} s to t = {tb:g} s")
    cavity.plot(os.path.join(case, "shearDrivenCavityRe100.png"), a,
                f"shear-driven cavity, Re = 100, t = {t_last:g} s: streamlines",
                reference=((GHIA_Y, GHIA_U), (GHIA_X, GHIA_V), GHIA_CENTRE, "Ghia et al. 1982"))
    print(f"wrote {out}/u_vertical.dat, v_horizontal.dat, vortexCentre.dat, ghia.dat and shearDrivenCavityRe100.png")


if __name__ == "__main__":
    main()
