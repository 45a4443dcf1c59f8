#pragma once
// Moves the wall regions of constant/motionProperties as prescribed (case/MotionProperties.hpp):
// before each evaluation of the rates the integrator's stage time is known, and every moving
// wall particle is brought from where it was at the last stage to where its motion has it now,
// with the motion's velocity (which the continuity equation and the viscous terms see) and
// acceleration (which the generalised wall subtracts from gravity: Adami et al. 2012, eq. 27).
// A move is incremental, x += d(to) - d(from) (a rotation by angle(to) - angle(from)), so that a
// restart from a state's walls goes on exactly, and the wall normals turn with a rotation.
#include "case/MotionProperties.hpp"
#include "core/InputError.hpp"
#include "core/ParallelFor.hpp"
#include "particles/ParticleSet.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <vector>

namespace marea {

template <int Dim>
class WallMotion {
public:
    // Throws InputError when an entry names no wall region of the particles.
    WallMotion(const MotionProperties& settings, const std::vector<Region>& regions)
        : motionOfRegion_(regions.size(), -1)
    {
        std::string walls;
        for (const Region& r : regions)
            if (r.kind == ParticleKind::wall) walls += (walls.empty() ? "" : ", ") + r.name;
        for (const RegionMotion& m : settings.regions) {
            std::size_t r = 0;
            while (r < regions.size() && regions[r].name != m.region) ++r;
            if (r == regions.size() || regions[r].kind != ParticleKind::wall)
                throw InputError(settings.file, m.line, m.region,
                                 r == regions.size()
                                     ? "'" + m.region + "' is no region of constant/particles.h5"
                                     : "'" + m.region + "' is a fluid region; only walls move as prescribed",
                                 walls.empty() ? "the case has no wall region" : "name a wall region: " + walls);
            if (motionOfRegion_[r] >= 0)
                throw InputError(settings.file, m.line, m.region, "the region has two motions");
            motionOfRegion_[r] = static_cast<int>(motions_.size());
            motions_.push_back(m);
        }
    }

    // Puts the moving walls where their motion has them at `to`, from where it had them at
    // `from`, and sets their velocity and their acceleration (acceleration[w - fluidCount]).
    void move(ParticleSet<Dim>& p, double from, double to, std::vector<Vector<Dim>>& acceleration) const
    {
        std::vector<Kinematics> now;
        now.reserve(motions_.size());
        for (const RegionMotion& m : motions_) now.push_back(kinematicsOf(m, from, to));
        acceleration.assign(p.wallCount(), Vector<Dim>::Zero());
        const std::size_t first = p.fluidCount;
        parallelFor(p.walls(), [&](std::size_t w) {
            const int k = motionOfRegion_[static_cast<std::size_t>(p.region[w])];
            if (k < 0) {
                return;
            }
            const Kinematics& s = now[static_cast<std::size_t>(k)];
            if (s.rotates) {
                const Vector<Dim> r = turn(s, p.position[w] - s.origin);
                p.position[w] = s.origin + r;
                p.normal[w] = turn(s, p.normal[w]);
                p.velocity[w] = s.omega * cross(s.axis, r);
                acceleration[w - first] = s.alpha * cross(s.axis, r) - s.omega * s.omega * (r - s.axis.dot(r) * s.axis);
            } else {
                p.position[w] += s.step;
                p.velocity[w] = s.velocity;
                acceleration[w - first] = s.acceleration;
            }
        });
    }

    bool empty() const { return motions_.empty(); }
    const std::vector<RegionMotion>& motions() const { return motions_; }

private:
    // One region's motion between two times.
    struct Kinematics {
        bool rotates = false;
        Vector<Dim> step = Vector<Dim>::Zero(), velocity = Vector<Dim>::Zero(), acceleration = Vector<Dim>::Zero();
        Vector<Dim> origin = Vector<Dim>::Zero(), axis = Vector<Dim>::Zero(); // axis: (0 0 1) is zero in 2-D
        double cosTurn = 1.0, sinTurn = 0.0, omega = 0.0, alpha = 0.0;
    };

    static Kinematics kinematicsOf(const RegionMotion& m, double from, double to)
    {
        Kinematics s;
        if (m.type == MotionType::translation) {
            s.step = vectorOf<Dim>(m.motion.value(to)) - vectorOf<Dim>(m.motion.value(from));
            s.velocity = vectorOf<Dim>(m.motion.derivative(to));
            s.acceleration = vectorOf<Dim>(m.motion.secondDerivative(to));
            return s;
        }
        s.rotates = true;
        s.origin = vectorOf<Dim>(m.origin);
        if constexpr (Dim == 3)
            for (int d = 0; d < 3; ++d) s.axis[d] = m.axis[static_cast<std::size_t>(d)];
        const double turn = m.motion.value(to)[0] - m.motion.value(from)[0];
        s.cosTurn = std::cos(turn);
        s.sinTurn = std::sin(turn);
        s.omega = m.motion.derivative(to)[0];
        s.alpha = m.motion.secondDerivative(to)[0];
        return s;
    }

    // k x r: in 2-D about z, (-r_y, r_x).
    static Vector<Dim> cross(const Vector<Dim>& k, const Vector<Dim>& r)
    {
        if constexpr (Dim == 2) {
            return Vector<Dim>(-r[1], r[0]);
        } else {
            return k.cross(r);
        }
    }

    // r turned by the step's angle about the axis (Rodrigues' formula; in 2-D a plane rotation).
    static Vector<Dim> turn(const Kinematics& s, const Vector<Dim>& r)
    {
        if constexpr (Dim == 2) {
            return Vector<Dim>(s.cosTurn * r[0] - s.sinTurn * r[1], s.sinTurn * r[0] + s.cosTurn * r[1]);
        } else {
            return s.cosTurn * r + s.sinTurn * s.axis.cross(r) + (1.0 - s.cosTurn) * s.axis.dot(r) * s.axis;
        }
    }

    std::vector<RegionMotion> motions_;
    std::vector<int> motionOfRegion_; // per region: index into motions_, -1 when it does not move
};

} // namespace marea
