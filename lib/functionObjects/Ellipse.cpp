#include "functionObjects/Ellipse.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>

namespace marea {

template <int Dim>
Ellipse<Dim>::Ellipse(const FunctionObjectSettings& settings, const FunctionObjectCase& on)
    : TabulatedFunctionObject<Dim>(settings, {"region"}), selection_(settings.dict, on.regions)
{
    this->describe("region", selection_.describe());
    this->describe("method", "a_major, b_minor from second moments (+dx^2/12); "
                             "a_extent, b_extent from extent along the principal axes (+dx/2)");
    this->addColumn("a_major", "m");
    this->addColumn("b_minor", "m");
    this->addColumn("a_extent", "m");
    this->addColumn("b_extent", "m");
    this->addColumn("angle", "deg");
}

template <int Dim>
void Ellipse<Dim>::sample(const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    double totalMass = 0.0;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < particles.fluidCount; ++i) {
        if (!selection_.contains(particles, i)) continue;
        totalMass += particles.mass[i];
        centre += particles.mass[i] * particles.position[i];
    }
    if (!(totalMass > 0.0)) return; // no fluid: the columns stay NaN
    centre /= totalMass;

    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
    for (std::size_t i = 0; i < particles.fluidCount; ++i) {
        if (!selection_.contains(particles, i)) continue;
        const Eigen::Vector2d r = particles.position[i] - centre;
        covariance += particles.mass[i] * r * r.transpose();
    }
    covariance /= totalMass;

    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
    const Eigen::Vector2d lambda = solver.eigenvalues(); // ascending
    const Eigen::Vector2d major = solver.eigenvectors().col(1);
    const Eigen::Vector2d minor = solver.eigenvectors().col(0);
    const double cell = particles.dx * particles.dx / 12.0;

    double majorExtent = 0.0;
    double minorExtent = 0.0;
    for (std::size_t i = 0; i < particles.fluidCount; ++i) {
        if (!selection_.contains(particles, i)) continue;
        const Eigen::Vector2d r = particles.position[i] - centre;
        majorExtent = std::max(majorExtent, std::abs(r.dot(major)));
        minorExtent = std::max(minorExtent, std::abs(r.dot(minor)));
    }

    double angle = std::atan2(major.y(), major.x()) * 180.0 / std::numbers::pi;
    if (angle <= -90.0) angle += 180.0;
    if (angle > 90.0) angle -= 180.0;

    values[0] = 2.0 * std::sqrt(std::max(lambda[1], 0.0) + cell);
    values[1] = 2.0 * std::sqrt(std::max(lambda[0], 0.0) + cell);
    values[2] = majorExtent + 0.5 * particles.dx;
    values[3] = minorExtent + 0.5 * particles.dx;
    values[4] = angle;
}

template class Ellipse<2>;

} // namespace marea
