#pragma once
// Fixed-size vectors over the spatial dimension: Dim is a template parameter everywhere,
// 2 for the seed's cases, 3 compiled and tested from the start.
#include <Eigen/Core>

namespace marea {

template <int Dim>
using Vector = Eigen::Matrix<double, Dim, 1>;

} // namespace marea
