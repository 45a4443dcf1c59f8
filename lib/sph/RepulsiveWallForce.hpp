#pragma once
// Monaghan's repulsive wall force (eqs. 35-37 of the paper; Monaghan 2005, Rep. Prog. Phys. 68):
// B = Gamma(y) chi(x_t), along the wall normal, on fluid particles within 2h of a wall
// particle. Gamma has the shape of the cubic spline's gradient; chi is a hat of width dp
// along the wall, so the hats of neighbouring wall particles sum to one and a particle
// sliding along the wall feels a smooth force.
#include "core/Pack.hpp"

namespace marea {

struct RepulsiveWallForce {
    double strength; // coefficient * c0^2 (eq. 37: 0.02 c^2)
    double h;
    double spacing; // dp, the wall-particle spacing

    // Acceleration magnitude on a fluid particle at normal distance y, tangential xt; T is double
    // or Pack (core/Pack.hpp).
    template <class T>
    T magnitude(T y, T xt) const
    {
        const T q = y / h;
        const T shape = select(q < 2.0 / 3.0, splat<T>(2.0 / 3.0),
                               select(q < 1.0, 2.0 * q - 1.5 * q * q, 0.5 * (2.0 - q) * (2.0 - q)));
        const Mask<T> acts = (y > 0.0) & (xt < spacing) & (q < 2.0);
        return select(acts, strength / y * shape * (1.0 - xt / spacing), splat<T>(0.0));
    }
};

} // namespace marea
