#include "time/TimeStepControl.hpp"

namespace marea {

TimeStepInputs timeStepInputsOf(const CaseSetup& setup, double h, const SchemeModels& models)
{
    TimeStepInputs in{setup.control.maxCo, h, setup.physics.c0, setup.control.maxDeltaT};
    in.viscousLimit = models.viscousTimeStepLimit();
    in.conductionLimit = models.conductionTimeStepLimit();
    return in;
}

} // namespace marea
