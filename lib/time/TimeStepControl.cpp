#include "time/TimeStepControl.hpp"

namespace marea {

TimeStepInputs timeStepInputsOf(const CaseSetup& setup, double h)
{
    const auto& s = setup.schemes;
    const auto& phys = setup.physics;
    const bool morris = s.viscosity == ViscosityModel::morris || s.viscosity == ViscosityModel::morrisArtificial;
    const bool conduction = s.energy == EnergyModel::conduction && phys.k && phys.Cv;
    return {setup.control.maxCo,
            h,
            phys.c0,
            morris ? phys.nu : 0.0,
            setup.control.maxDeltaT,
            conduction ? *phys.k / (phys.rho0 * *phys.Cv) : 0.0};
}

} // namespace marea
