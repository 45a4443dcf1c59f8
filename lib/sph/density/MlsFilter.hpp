#pragma once
// First-order moving-least-squares density filter (Dilts 1999; Colagrossi & Landrini 2003),
// the better alternative to Shepard: the corrected kernel W^MLS_ij = (beta_0 + beta_1 .
// (x_i - x_j)) W_ij reproduces constant and linear fields exactly, also where the kernel
// support is cut, so a linear density (hydrostatic) passes through unchanged:
//   A_i = sum_j W_ij V_j [1, r_ij; r_ij, r_ij r_ij^T],  beta = A_i^-1 e_1,
//   rho_i = sum_j m_j W^MLS_ij.
// Where A_i is near singular (a particle with too few neighbours) it falls back to Shepard.
#include "core/ModelEntries.hpp"
#include "core/ParallelFor.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/ModelContext.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <string>
#include <vector>

namespace marea {

struct MlsFilter {
    static constexpr const char* name = "mls";
    int every = 30;

    static std::vector<std::string> keys() { return {"every"}; }
    static MlsFilter read(const ModelEntries& e, const ModelContext&)
    {
        return {e.integer("every", 30, 1, 1000000000)};
    }
    std::string describe() const { return fmt::format("MLS filter (first order) every {} steps", every); }

    template <int Dim, class Kernel>
    void apply(ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, bool includeWalls,
               std::vector<double>& scratch) const
    {
        using Matrix = Eigen::Matrix<double, Dim + 1, Dim + 1>;
        using Basis = Eigen::Matrix<double, Dim + 1, 1>;
        scratch.resize(p.size());
        parallelForDynamic(p.fluid(), [&](std::size_t i) {
            Matrix A = Matrix::Zero();
            double shepardMass = 0.0, shepardVolume = 0.0;
            auto visit = [&](auto&& use) {
                cells.forEachNeighbour(p.position[i], [&](std::size_t j, const Vector<Dim>& rij, double r) {
                    if (!includeWalls && !p.isFluid(j)) return;
                    Basis basis;
                    basis << 1.0, rij;
                    use(j, basis, kernel.value(r));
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
                return;
            }
            const Basis beta = lu.solve(Basis::Unit(0));
            double rho = 0.0;
            visit([&](std::size_t j, const Basis& basis, double W) { rho += p.mass[j] * beta.dot(basis) * W; });
            scratch[i] = rho;
        });
        parallelFor(p.fluid(), [&](std::size_t i) { p.density[i] = scratch[i]; });
    }
};

} // namespace marea
