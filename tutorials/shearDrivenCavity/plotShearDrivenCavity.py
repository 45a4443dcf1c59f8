"""Shear-driven (lid-driven) cavity (section 5.1 of the paper): the velocity of the last write time on
the two centrelines, the primary vortex centre and the streamlines.

    python3 plotShearDrivenCavity.py [case]        (default: the current directory)

Interpolation: the particles' velocity is carried to points with a Shepard kernel average,
    u(x) = sum_j u_j W(x - x_j, h) V_j / sum_j W(x - x_j, h) V_j,   V_j = m_j / rho_j,
with the run's cubic spline and h, over the fluid particles and the wall particles. A wall
particle carries the no-slip ghost velocity of the generalised walls (Adami, Hu & Adams 2012,
eq. 23): 2 v_wall - (the Shepard average of the fluid velocity around it), the velocity the
solver's viscous term sees, so that the interpolated velocity takes the wall's value on the
wall surface (the cavity's sides x, y = 0 and L). Wall particles with no fluid within 2h carry
v_wall.

Vortex centre: the stream function psi(x, y) = int_0^y u(x, y') dy' (psi = 0 on the bottom
wall) on a 101 x 101 grid of the cavity (the lid moves to the right, so the primary vortex
turns clockwise and psi < 0 inside it); the centre is the grid minimum of psi refined with a
quadratic through its neighbours.

Steadiness: the centreline profiles of the last time t are compared with those of the write
times closest to t/2 and 3t/4 (largest difference relative to the lid speed U).

Writes, for the last time <t>,
    postProcessing/centreline/<t>/u_vertical.dat     u along x = L/2: y, u, y/L, u/U
    postProcessing/centreline/<t>/v_horizontal.dat   v along y = L/2: x, v, x/L, v/U
    postProcessing/centreline/<t>/vortexCentre.dat   x, y, x/L, y/L and psi/(U L) of the centre
and shearDrivenCavity.png (streamlines coloured by the speed, and the two profiles).
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MAREA_PROJECT_DIR") or
                                os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "etc", "python"))
from mareaPost import region_box, time_directories  # noqa: E402

NPROFILE = 101    # points on each centreline, walls included
NGRID = 101       # grid of the stream function, walls included




def cavity_side(case):
    """L, the side of the square fluid region 'water' of system/particleDict, from the origin."""
    low, high = region_box(case, "water")
    if low[0] != 0 or low[1] != 0 or high[0] != high[1]:
        raise SystemExit(f"{case}/system/particleDict: the cavity is a square from (0 0), "
                         f"the region 'water' is {low} .. {high}")
    return high[0]


def read(path):
    """The particles of a <case>/<time>/state.h5 as a dict (position, velocity, volume, kind, h,
    lid speed U, and the cavity's side L from the case's system/particleDict)."""
    import h5py
    with h5py.File(path, "r") as f:
        s = {key: f[key][()] for key in ("position", "velocity", "mass", "density", "kind", "region")}
        s["h"] = float(f.attrs["h"])
        s["dx"] = float(f.attrs["dx"])
        s["time"] = float(f.attrs["time"])
        names = [n.decode() if isinstance(n, bytes) else str(n) for n in f["regionNames"][()]]
    lid = s["region"] == names.index("lid")
    s["U"] = float(np.abs(s["velocity"][lid, 0]).max())
    s["volume"] = s["mass"] / s["density"]
    s["L"] = cavity_side(os.path.dirname(os.path.dirname(os.path.abspath(path))))
    return s


def cubic_spline(r, h):
    """The 2-D cubic B-spline (Monaghan & Lattanzio 1985), support 2h."""
    q = r / h
    w = np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))
    return 10 / (7 * math.pi * h**2) * w


def shepard(points, x, values, volume, h, chunk=2000):
    """Shepard average of values (n, k) carried by particles at x (n, 2) at points (m, 2)."""
    out = np.zeros((len(points), values.shape[1]))
    weight = np.zeros(len(points))
    for start in range(0, len(points), chunk):
        p = points[start:start + chunk]
        w = cubic_spline(np.linalg.norm(p[:, None, :] - x[None, :, :], axis=2), h) * volume
        weight[start:start + chunk] = w.sum(axis=1)
        out[start:start + chunk] = w @ values
    with np.errstate(invalid="ignore", divide="ignore"):
        return out / weight[:, None], weight


def particle_velocity(s):
    """(positions, velocities, volumes) of the fluid and the wall particles, the walls carrying
    the generalised wall's ghost velocity 2 v_wall - (fluid average around them)."""
    fluid = s["kind"] == 0
    wall = ~fluid
    x, v, vol = s["position"], s["velocity"].copy(), s["volume"]
    around, weight = shepard(x[wall], x[fluid], v[fluid], vol[fluid], s["h"])
    has = weight > 0
    ghost = v[wall]
    ghost[has] = 2 * ghost[has] - around[has]
    v[wall] = ghost
    return x, v, vol


def centrelines(s):
    """(y, u along x = L/2), (x, v along y = L/2) of a state."""
    x, v, vol = particle_velocity(s)
    L = s["L"]
    t = np.linspace(0, L, NPROFILE)
    vertical = np.column_stack([np.full_like(t, L / 2), t])
    horizontal = np.column_stack([t, np.full_like(t, L / 2)])
    u = shepard(vertical, x, v, vol, s["h"])[0][:, 0]
    w = shepard(horizontal, x, v, vol, s["h"])[0][:, 1]
    return t, u, w


def velocity_grid(s, n=NGRID):
    """The grid coordinates and the interpolated (u, v) on an n x n grid of the cavity."""
    x, v, vol = particle_velocity(s)
    g = np.linspace(0, s["L"], n)
    gx, gy = np.meshgrid(g, g)                    # [iy, ix]
    uv = shepard(np.column_stack([gx.ravel(), gy.ravel()]), x, v, vol, s["h"])[0]
    return g, uv[:, 0].reshape(n, n), uv[:, 1].reshape(n, n)


def stream_function(g, u):
    """psi[iy, ix] = int_0^y u dy (trapezoid), psi = 0 on the bottom wall."""
    dy = g[1] - g[0]
    psi = np.zeros_like(u)
    psi[1:] = np.cumsum(0.5 * (u[1:] + u[:-1]) * dy, axis=0)
    return psi


def vortex_centre(g, psi):
    """(x, y, psi) of the minimum of psi, refined by a quadratic through the neighbours."""
    iy, ix = np.unravel_index(np.argmin(psi[1:-1, 1:-1]), psi[1:-1, 1:-1].shape)
    iy, ix = iy + 1, ix + 1
    d = g[1] - g[0]

    def vertex(fm, f0, fp):
        den = fm - 2 * f0 + fp
        return 0.0 if den <= 0 else 0.5 * (fm - fp) / den

    sx = vertex(psi[iy, ix - 1], psi[iy, ix], psi[iy, ix + 1])
    sy = vertex(psi[iy - 1, ix], psi[iy, ix], psi[iy + 1, ix])
    return g[ix] + sx * d, g[iy] + sy * d, psi[iy, ix]


def analyse(case, name):
    """Everything of one write time: the state, the profiles, the grid, psi and the centre."""
    s = read(os.path.join(case, name, "state.h5"))
    t, u, v = centrelines(s)
    g, gu, gv = velocity_grid(s)
    psi = stream_function(g, gu)
    return dict(state=s, t=t, u=u, v=v, grid=g, gu=gu, gv=gv, psi=psi, centre=vortex_centre(g, psi))


def density_range(s):
    fluid = s["kind"] == 0
    return s["density"][fluid].min(), s["density"][fluid].max()


def write(case, name, a):
    s, U, L = a["state"], a["state"]["U"], a["state"]["L"]
    out = os.path.join(case, "postProcessing", "centreline", name)
    os.makedirs(out, exist_ok=True)
    head = (f"shear-driven cavity, t = {s['time']:g} s, lid speed U = {U:g} m/s, L = {L:g} m, "
            f"dx = {s['dx']:g} m: Shepard kernel average of the particles (plotShearDrivenCavity.py)\n")
    np.savetxt(os.path.join(out, "u_vertical.dat"), np.column_stack([a["t"], a["u"], a["t"] / L, a["u"] / U]),
               header=head + "x velocity along the vertical centreline x = L/2\ny[m] u[m/s] y/L u/U")
    np.savetxt(os.path.join(out, "v_horizontal.dat"), np.column_stack([a["t"], a["v"], a["t"] / L, a["v"] / U]),
               header=head + "y velocity along the horizontal centreline y = L/2\nx[m] v[m/s] x/L v/U")
    cx, cy, cpsi = a["centre"]
    np.savetxt(os.path.join(out, "vortexCentre.dat"), [[cx, cy, cx / L, cy / L, cpsi / (U * L)]],
               header=head + "primary vortex centre: minimum of the stream function psi = int_0^y u dy\n"
                             "x[m] y[m] x/L y/L psi/(U*L)")
    return out


def plot(path, a, title, reference=None):
    """Streamlines and the two profiles; reference = ((y, u/U), (x, v/U), (xc, yc), label)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    U, L = a["state"]["U"], a["state"]["L"]
    g = a["grid"] / L
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(11, 4.8))
    speed = np.hypot(a["gu"], a["gv"]) / U
    sp = ax0.streamplot(g, g, a["gu"], a["gv"], color=speed, cmap="viridis", density=1.6, linewidth=0.8)
    fig.colorbar(sp.lines, ax=ax0, label="|u| / U")
    cx, cy, _ = a["centre"]
    ax0.plot(cx / L, cy / L, "r+", ms=12, mew=2, label=f"marea centre ({cx / L:.3f}, {cy / L:.3f})")
    if reference:
        ax0.plot(*reference[2], "kx", ms=9, mew=1.5, label=f"{reference[3]} ({reference[2][0]:.4f}, {reference[2][1]:.4f})")
    ax0.set_xlim(0, 1)
    ax0.set_ylim(0, 1)
    ax0.set_aspect("equal")
    ax0.set_xlabel("x / L")
    ax0.set_ylabel("y / L")
    ax0.set_title(title, fontsize=10)
    ax0.legend(fontsize=7, loc="lower right")
    t = a["t"] / L
    ax1.plot(a["u"] / U, t, "C0-", label="u / U on x = L/2 (against y / L)")
    ax1.plot(t, a["v"] / U, "C1-", label="v / U on y = L/2 (against x / L)")
    if reference:
        (yr, ur), (xr, vr) = reference[0], reference[1]
        ax1.plot(ur, yr, "C0o", mfc="none", ms=5, label=f"{reference[3]}: u")
        ax1.plot(xr, vr, "C1s", mfc="none", ms=5, label=f"{reference[3]}: v")
    ax1.axhline(0, color="k", lw=0.5)
    ax1.axvline(0, color="k", lw=0.5)
    ax1.set_xlabel("u / U   or   x / L")
    ax1.set_ylabel("y / L   or   v / U")
    ax1.set_title("centreline velocity", fontsize=10)
    ax1.legend(fontsize=7, loc="upper left")
    ax1.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def steady_change(case, times, last):
    """Largest change of the centreline profiles, relative to U, over the last two quarters of
    the run: [(t_a, t_b, change)] between the write times closest to t/2, 3t/4 and the last."""
    t_last = times[-1][0]
    picks = [min(times, key=lambda tn: abs(tn[0] - f * t_last)) for f in (0.5, 0.75)]
    profiles = [centrelines(read(os.path.join(case, name, "state.h5")))[1:] for _, name in picks]
    profiles.append((last["u"], last["v"]))
    stamps = [t for t, _ in picks] + [t_last]
    U = last["state"]["U"]
    return [(stamps[k], stamps[k + 1], max(np.abs(profiles[k + 1][0] - profiles[k][0]).max(),
                                           np.abs(profiles[k + 1][1] - profiles[k][1]).max()) / U)
            for k in range(2)]


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    times = time_directories(case)
    if not times:
        raise SystemExit(f"{case}: no time directory with a state.h5")
    t_last, name = times[-1]
    a = analyse(case, name)
    s = a["state"]
    L = s["L"]
    out = write(case, name, a)
    cx, cy, cpsi = a["centre"]
    rmin, rmax = density_range(s)
    print(f"t = {t_last:g} s, U = {s['U']:g} m/s, dx = {s['dx']:g} m: vortex centre "
          f"({cx / L:.4f}, {cy / L:.4f}) L, psi_min = {cpsi / (s['U'] * L):.5f} U L")
    print(f"  u/U on x = L/2: min {a['u'].min() / s['U']:.4f} at y/L = {a['t'][np.argmin(a['u'])] / L:.3f}; "
          f"v/U on y = L/2: max {a['v'].max() / s['U']:.4f}, min {a['v'].min() / s['U']:.4f}")
    print(f"  fluid density {rmin:.2f} .. {rmax:.2f} kg/m^3")
    if len(times) > 1:
        for ta, tb, change in steady_change(case, times, a):
            print(f"  steady? the centreline profiles changed by at most {100 * change:.2f}% of U "
                  f"from t = {ta:g} s to t = {tb:g} s")
    plot(os.path.join(case, "shearDrivenCavity.png"), a,
         f"shear-driven cavity, Re = 1, t = {t_last:g} s: streamlines")
    print(f"wrote {out}/u_vertical.dat, v_horizontal.dat, vortexCentre.dat and shearDrivenCavity.png")


if __name__ == "__main__":
    main()
