#pragma once
// First-order moving-least-squares density filter (Dilts 1999; Colagrossi & Landrini 2003),
// the better alternative to Shepard: the corrected kernel W^MLS_ij = (beta_0 + beta_1 .
// (x_i - x_j)) W_ij reproduces constant and linear fields exactly, also where the kernel
// support is cut, so a linear density (hydrostatic) passes through unchanged:
//   A_i = sum_j W_ij V_j [1, r_ij; r_ij, r_ij r_ij^T],  beta = A_i^-1 e_1,
//   rho_i = sum_j m_j W^MLS_ij.
// Where A_i is near singular (a particle with too few neighbours) it falls back to Shepard.
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace marea {

template <int Dim, class Kernel>
void applyMlsFilter(ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, bool includeWalls,
                    std::vector<double>& scratch)
{
    using Matrix = Eigen::Matrix<double, Dim + 1, Dim + 1>;
    using Basis = Eigen::Matrix<double, Dim + 1, 1>;
    const double radius2 = kernel.radius() * kernel.radius();
    const std::ptrdiff_t nFluid = static_cast<std::ptrdiff_t>(p.fluidCount);
    scratch.resize(p.fluidCount);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t ii = 0; ii < nFluid; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        Matrix A = Matrix::Zero();
        double shepardMass = 0.0, shepardVolume = 0.0;
        auto visit = [&](auto&& use) {
            cells.forEachCandidate(p.position[i], [&](std::size_t j, const Vector<Dim>& shift) {
                if (j >= p.fluidCount && !includeWalls) return;
                const Vector<Dim> rij = p.position[i] - (p.position[j] + shift);
                const double r2 = rij.squaredNorm();
                if (r2 >= radius2) return;
                Basis basis;
                basis << 1.0, rij;
                use(j, basis, kernel.value(std::sqrt(r2)));
            });
        };
        visit([&](std::size_t j, const Basis& basis, double W) {
            const double volume = p.mass[j] / p.density[j];
            A += (W * volume) * basis * basis.transpose();
            shepardMass += p.mass[j] * W;
            shepardVolume += volume * W;
        });
        const Eigen::FullPivLU<Matrix> lu(A);
        // rcond is relative: a well-spread neighbourhood gives about 1e-2 or more.
        if (!lu.isInvertible() || lu.rcond() < 1e-8) {
            scratch[i] = shepardVolume > 0.0 ? shepardMass / shepardVolume : p.density[i];
            continue;
        }
        const Basis beta = lu.solve(Basis::Unit(0));
        double rho = 0.0;
        visit([&](std::size_t j, const Basis& basis, double W) { rho += p.mass[j] * beta.dot(basis) * W; });
        scratch[i] = rho;
    }
    std::copy(scratch.begin(), scratch.end(), p.density.begin());
}

} // namespace marea
