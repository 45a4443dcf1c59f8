#pragma once
// The adaptive time step: the smallest of the acoustic CFL on (c0 + |v|max), the force
// criterion 0.25 sqrt(h/|a|max) (Monaghan 1992) and the limits the models set: the viscous
// 0.125 h^2/nu (Morris, Fox & Zhu 1997) and, with heat conduction, 0.125 h^2/alpha,
// alpha = k/(rho0 Cv) (Cleary & Monaghan 1999). The log names the criterion that limited the step.
#include "case/CaseSetup.hpp"
#include "formulation/SchemeModels.hpp"

#include <cmath>
#include <limits>

namespace marea {

struct TimeStepChoice {
    double deltaT;
    const char* criterion; // "acoustic", "force", "viscous", "conduction" or "maxDeltaT"
};

struct TimeStepInputs {
    double maxCo, h, c0, maxDeltaT;
    double viscousLimit = std::numeric_limits<double>::infinity();    // of the viscosity model
    double conductionLimit = std::numeric_limits<double>::infinity(); // of the energy model
};

// The limits of a case with smoothing length h and the formulation's models, as the solver
// applies them; wcsph and checkCase both take them from here.
TimeStepInputs timeStepInputsOf(const CaseSetup& setup, double h, const SchemeModels& models);

inline TimeStepChoice chooseTimeStep(const TimeStepInputs& in, double maxSpeed, double maxAcceleration)
{
    TimeStepChoice choice{in.maxCo * in.h / (in.c0 + maxSpeed), "acoustic"};
    if (maxAcceleration > 0.0) {
        const double force = 0.25 * std::sqrt(in.h / maxAcceleration);
        if (force < choice.deltaT) choice = {force, "force"};
    }
    if (in.viscousLimit < choice.deltaT) choice = {in.viscousLimit, "viscous"};
    if (in.conductionLimit < choice.deltaT) choice = {in.conductionLimit, "conduction"};
    if (in.maxDeltaT < choice.deltaT) choice = {in.maxDeltaT, "maxDeltaT"};
    return choice;
}

} // namespace marea
