"""A tank at rest: a 1 m water column in a box, the dam-break formulation, walls on three
lattice rows behind each side, once as generalised (Adami) walls and once as dynamic boundary
particles (DualSPHysics' DBC: `walls: virtual`, density by continuity). After 1 s the largest
speed stays below 2% of sqrt(g H), the pressure of the bottom row of fluid is within 5% of
rho0 g (H - y), and the wall pressure (the first wall row, dx/2 below the floor) within 2% of
hydrostatic."""
import numpy as np
from mareaCase import case_dictionary, check, prepare, read_state, region_box, run

for walls in ("adami", "virtual"):
    case = prepare("tests/integration/cases/hydrostaticTank", f"hydrostaticTank-{walls}")
    # the case's gravity, density and water height (the region 'water' from y = 0)
    g = float(np.linalg.norm(case_dictionary(case, "constant/g").vector("value")))
    rho0 = case_dictionary(case, "constant/physicalProperties").number("rho0")
    low, high = region_box(case, "water")
    H = high[1] - low[1]
    run("genParticles", case)
    run("wcsph", case, "-set", f"sphSchemes/walls/type={walls}")
    state = read_state(f"{case}/1/state.h5")
    dx = state["dx"]
    fluid = state["kind"] == 0
    x, v, p = state["position"][fluid], state["velocity"][fluid], state["pressure"][fluid]
    speed = np.linalg.norm(v, axis=1).max()
    limit = 0.02 * np.sqrt(g * H)
    check(speed < limit, f"{walls}: max speed {speed:.4g} m/s < 2% of sqrt(gH) = {limit:.4g} m/s")
    bottom = x[:, 1] < x[:, 1].min() + 0.5 * dx
    expected = rho0 * g * (H - x[bottom, 1])
    error = abs(p[bottom].mean() / expected.mean() - 1)
    print(f"{walls}: bottom-row pressure {p[bottom].mean():.1f} Pa, hydrostatic {expected.mean():.1f} Pa "
          f"(rho0 g H = {rho0 * g * H:.0f} Pa)")
    check(error < 0.05, f"{walls}: bottom pressure within 5% of hydrostatic: {100 * error:.2f}%")

    wall = state["kind"] == 1
    xw, pw = state["position"][wall], state["pressure"][wall]
    row = (np.abs(xw[:, 1] + 0.5 * dx) < 1e-9) & (xw[:, 0] > 0.1) & (xw[:, 0] < 0.9)
    expected_wall = rho0 * g * (H + 0.5 * dx)
    wall_error = abs(pw[row].mean() / expected_wall - 1)
    print(f"{walls}: wall pressure below the floor {pw[row].mean():.1f} Pa, hydrostatic {expected_wall:.1f} Pa")
    check(row.sum() > 10, f"{walls}: {row.sum()} wall particles in the first row below the floor")
    check(wall_error < 0.02, f"{walls}: wall pressure within 2% of hydrostatic: {100 * wall_error:.2f}%")
