#pragma once
// The adaptive time step: the smallest of the acoustic CFL on (c0 + |v|max), the force
// criterion 0.25 sqrt(h/|a|max) (Monaghan 1992) and the viscous criterion 0.125 h^2/nu
// (Morris, Fox & Zhu 1997), and with heat conduction 0.125 h^2/alpha, alpha = k/(rho0 Cv)
// (Cleary & Monaghan 1999). The log names the criterion that limited the step.
#include "case/CaseSetup.hpp"

#include <cmath>

namespace marea {

struct TimeStepChoice {
    double deltaT;
    const char* criterion; // "acoustic", "force", "viscous", "conduction" or "maxDeltaT"
};

struct TimeStepInputs {
    double maxCo, h, c0, nu, maxDeltaT;
    double diffusivity = 0.0; // thermal, k/(rho0 Cv); 0 without conduction
};

// The limits of a case with smoothing length h, as the solver applies them (the viscous one
// with the Morris viscosity only, the conduction one with heat conduction only); wcsph and
// checkCase both take them from here.
TimeStepInputs timeStepInputsOf(const CaseSetup& setup, double h);

inline TimeStepChoice chooseTimeStep(const TimeStepInputs& in, double maxSpeed, double maxAcceleration)
{
    TimeStepChoice choice{in.maxCo * in.h / (in.c0 + maxSpeed), "acoustic"};
    if (maxAcceleration > 0.0) {
        const double force = 0.25 * std::sqrt(in.h / maxAcceleration);
        if (force < choice.deltaT) choice = {force, "force"};
    }
    if (in.nu > 0.0) {
        const double viscous = 0.125 * in.h * in.h / in.nu;
        if (viscous < choice.deltaT) choice = {viscous, "viscous"};
    }
    if (in.diffusivity > 0.0) {
        const double conduction = 0.125 * in.h * in.h / in.diffusivity;
        if (conduction < choice.deltaT) choice = {conduction, "conduction"};
    }
    if (in.maxDeltaT < choice.deltaT) choice = {in.maxDeltaT, "maxDeltaT"};
    return choice;
}

} // namespace marea
