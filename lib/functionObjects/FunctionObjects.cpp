#include "functionObjects/FunctionObjects.hpp"

#include "functionObjects/ColumnHeight.hpp"
#include "functionObjects/Ellipse.hpp"
#include "functionObjects/FieldStatistics.hpp"
#include "functionObjects/Probes.hpp"
#include "functionObjects/SteadyState.hpp"
#include "functionObjects/SurgeFront.hpp"
#include "functionObjects/WallForce.hpp"
#include "functionObjects/WallPenetration.hpp"
#include "functionObjects/WallPressure.hpp"
#include "functionObjects/WaterLevel.hpp"

#include <fmt/format.h>

namespace marea {

namespace {

// The dimensions a function object type is made for; a 2-D-only type is specialised below,
// so that its 3-D class is never instantiated (it would have nothing to compute).
template <template <int> class Type, int Dim>
constexpr bool madeFor = true;
template <>
constexpr bool madeFor<Ellipse, 3> = false;

// A function object type is one class template with a static typeName and the constructor
// (settings, case); adding one means adding it to RegisteredFunctionObjects. The names are
// those of the 2-D classes, which every type has.
template <template <int> class... Types>
struct FunctionObjectList {
    static std::vector<std::string> names() { return {Types<2>::typeName...}; }

    template <int Dim, template <int> class Type>
    static void makeOne(const FunctionObjectSettings& settings, const FunctionObjectCase& on,
                        std::unique_ptr<FunctionObject<Dim>>& made)
    {
        if (settings.type != Type<2>::typeName) return;
        if constexpr (madeFor<Type, Dim>)
            made = std::make_unique<Type<Dim>>(settings, on);
        else
            settings.dict.fail("type", fmt::format("the {} function object is for 2D cases only", settings.type),
                               "remove it from functions: in system/controlDict, or run the case in 2D");
    }

    template <int Dim>
    static std::unique_ptr<FunctionObject<Dim>> make(const FunctionObjectSettings& settings,
                                                     const FunctionObjectCase& on)
    {
        std::unique_ptr<FunctionObject<Dim>> made;
        (makeOne<Dim, Types>(settings, on, made), ...);
        return made;
    }
};

using RegisteredFunctionObjects = FunctionObjectList<SurgeFront, ColumnHeight, Ellipse, FieldStatistics, Probes,
                                                     WaterLevel, WallPressure, WallForce, WallPenetration, SteadyState>;

// OpenFOAM's function objects that have a counterpart here, which OpenFOAM users name out of
// habit, and what to give the counterpart.
struct OpenFoamName {
    const char* openFoam;
    const char* marea;
    const char* keys;
};
constexpr OpenFoamName openFoamNames[] = {
    {"forces", "wallForce",
     "the pressure and viscous force on a wall region and their moments about CofR: give 'region: <wall region>' "
     "for its patches"},
    {"forceCoeffs", "wallForce", "it writes the force, not coefficients: give 'region: <wall region>'"},
    {"patchProbes", "wallPressure", "the pressure at points on the walls: give 'points: [(x y), ...]'"},
    {"fieldMinMax", "fieldStatistics", "mass, kinetic energy, largest speed, density and pressure bounds"},
    {"volFieldValue", "fieldStatistics", "mass, kinetic energy, largest speed, density and pressure bounds"},
    {"interfaceHeight", "waterLevel", "the height of the free surface above points: give 'points: [(x y), ...]'"},
    {"runTimeControl", "steadyState",
     "it ends the run when the fluid's kinetic energy has settled: give 'window:' and 'tolerance:'"},
};

void rejectOpenFoamName(const FunctionObjectSettings& settings)
{
    for (const OpenFoamName& name : openFoamNames)
        if (settings.type == name.openFoam)
            settings.dict.fail(
                "type",
                fmt::format("'{}' is OpenFOAM's function object; marea's for it is '{}'", name.openFoam, name.marea),
                fmt::format("write 'type: {}' ({}; docs/functionObjects.md)", name.marea, name.keys));
}

void checkName(const FunctionObjectSettings& settings)
{
    // The name becomes a folder and a file name under postProcessing/.
    const std::string& name = settings.name;
    const bool ok = !name.empty() && name != "." && name != ".." && name.find_first_of("/\\") == std::string::npos;
    if (!ok)
        throw InputError(settings.dict.file(), settings.dict.line(), settings.dict.path(),
                         fmt::format("'{}' cannot name a folder of postProcessing/", name),
                         "use a name without '/', for example 'front'");
}

} // namespace

std::vector<std::string> functionObjectTypes()
{
    return RegisteredFunctionObjects::names();
}

template <int Dim>
std::vector<std::unique_ptr<FunctionObject<Dim>>>
buildFunctionObjects(const std::vector<FunctionObjectSettings>& functions, const FunctionObjectCase& on)
{
    std::vector<std::unique_ptr<FunctionObject<Dim>>> made;
    for (const auto& settings : functions) {
        checkName(settings);
        rejectOpenFoamName(settings);
        // getChoice names the valid types and the nearest one, at the line of the type key.
        settings.dict.getChoice("type", functionObjectTypes());
        made.push_back(RegisteredFunctionObjects::make<Dim>(settings, on));
    }
    return made;
}

template <int Dim>
std::vector<std::unique_ptr<FunctionObject<Dim>>>
makeFunctionObjects(const std::vector<FunctionObjectSettings>& functions, const std::filesystem::path& caseDir,
                    const std::string& startTimeName, const FunctionObjectCase& on)
{
    auto made = buildFunctionObjects<Dim>(functions, on);
    for (auto& functionObject : made)
        functionObject->open(caseDir / "postProcessing" / functionObject->name() / startTimeName);
    return made;
}

template std::vector<std::unique_ptr<FunctionObject<2>>>
makeFunctionObjects<2>(const std::vector<FunctionObjectSettings>&, const std::filesystem::path&, const std::string&,
                       const FunctionObjectCase&);
template std::vector<std::unique_ptr<FunctionObject<3>>>
makeFunctionObjects<3>(const std::vector<FunctionObjectSettings>&, const std::filesystem::path&, const std::string&,
                       const FunctionObjectCase&);

template std::vector<std::unique_ptr<FunctionObject<2>>>
buildFunctionObjects<2>(const std::vector<FunctionObjectSettings>&, const FunctionObjectCase&);
template std::vector<std::unique_ptr<FunctionObject<3>>>
buildFunctionObjects<3>(const std::vector<FunctionObjectSettings>&, const FunctionObjectCase&);

} // namespace marea
