#pragma once
// Fixed-size vectors over the spatial dimension: Dim is a template parameter everywhere,
// 2 for the seed's cases, 3 compiled and tested from the start.
#include <Eigen/Core>

#include <vector>

namespace marea {

template <int Dim>
using Vector = Eigen::Matrix<double, Dim, 1>;

// The first Dim numbers of v (a dictionary's or a file's list) as a vector.
template <int Dim>
Vector<Dim> vectorOf(const std::vector<double>& v)
{
    Vector<Dim> out;
    for (int d = 0; d < Dim; ++d) out[d] = v[static_cast<std::size_t>(d)];
    return out;
}

} // namespace marea
