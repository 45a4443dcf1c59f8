#pragma once
// Monaghan's repulsive wall force (eqs. 35-37 of the paper; Monaghan 2005, Rep. Prog. Phys. 68):
// B = Gamma(y) chi(x_t), along the wall normal, on fluid particles within 2h of a wall
// particle. Gamma has the shape of the cubic spline's gradient; chi is a hat of width dp
// along the wall, so the hats of neighbouring wall particles sum to one and a particle
// sliding along the wall feels a smooth force.
namespace marea {

struct RepulsiveWallForce {
    double strength; // coefficient * c0^2 (eq. 37: 0.02 c^2)
    double h;
    double spacing; // dp, the wall-particle spacing

    // Acceleration magnitude on a fluid particle at normal distance y, tangential xt.
    double magnitude(double y, double xt) const
    {
        if (y <= 0.0 || xt >= spacing) return 0.0;
        const double q = y / h;
        double shape;
        if (q < 2.0 / 3.0)
            shape = 2.0 / 3.0;
        else if (q < 1.0)
            shape = 2.0 * q - 1.5 * q * q;
        else if (q < 2.0)
            shape = 0.5 * (2.0 - q) * (2.0 - q);
        else
            return 0.0;
        return strength / y * shape * (1.0 - xt / spacing);
    }
};

} // namespace marea
