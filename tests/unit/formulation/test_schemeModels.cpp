// system/sphSchemes read into model types: each model reads its own entries, and errors name the
// file, line and key.
#include "InputErrorTesting.hpp"
#include "case/Dictionary.hpp"
#include "case/PhysicalProperties.hpp"
#include "core/InputError.hpp"
#include "formulation/EquationOfStateChoice.hpp"
#include "formulation/SchemeModels.hpp"

#include <gtest/gtest.h>

#include <functional>

using namespace marea;

namespace {

ModelContext waterContext()
{
    ModelContext c;
    c.dx = 0.01;
    c.h = 0.01333;
    c.rho0 = 1000.0;
    c.c0 = 20.0;
    c.nu = 1e-6;
    c.Cv = 4181.3;
    c.k = 0.58;
    c.hasTemperatureField = true;
    return c;
}

SchemeModels schemeModels(const Dictionary& d)
{
    return readSchemeModels(d, waterContext());
}

} // namespace

TEST(SchemeModels, BadChoiceListsValidOnes)
{
    const auto e =
        errorOf([] { schemeModels(Dictionary::fromString("kernel: { type: cubicSpilne }\n", "system/sphSchemes")); });
    EXPECT_EQ(e.key(), "kernel.type");
    EXPECT_NE(std::string(e.what()).find("wendlandC2"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("did you mean 'cubicSpline'"), std::string::npos);
}

TEST(SchemeModels, CoefficientOutOfRange)
{
    auto e =
        errorOf([] { schemeModels(Dictionary::fromString("viscosity: { type: artificial, alpha: -0.1 }\n", "s")); });
    EXPECT_EQ(e.key(), "viscosity.alpha");
    e = errorOf([] { schemeModels(Dictionary::fromString("xsph: { epsilon: 1.5 }\n", "s")); });
    EXPECT_EQ(e.key(), "xsph.epsilon");
}

TEST(SchemeModels, WallTemperatureDefaultsToWhereTheWallParticlesAre)
{
    auto mirrored = [](const std::string& text) {
        return std::get<HeatConduction>(schemeModels(Dictionary::fromString(text, "system/sphSchemes")).energy)
            .mirroredWalls;
    };
    auto schemes = [](const std::string& text) {
        return schemeModels(Dictionary::fromString(text, "system/sphSchemes"));
    };
    // adami walls are lattice rows behind the wall surface: mirrored; the seed's walls sit on it: fixed.
    EXPECT_TRUE(mirrored("walls: { type: adami }\nenergy: { type: conduction }\n"));
    EXPECT_FALSE(mirrored("energy: { type: conduction }\n"));
    EXPECT_FALSE(mirrored("walls: { type: adami }\nenergy: { type: conduction, wallTemperature: fixed }\n"));
    EXPECT_TRUE(mirrored("energy: { type: conduction, wallTemperature: mirrored }\n"));

    auto e = errorOf(
        [&] { schemes("kernel: { type: cubicSpline }\nenergy:\n  type: conduction\n  wallTemperature: mirror\n"); });
    EXPECT_EQ(e.file(), "system/sphSchemes");
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "energy.wallTemperature");
    EXPECT_NE(std::string(e.what()).find("mirrored, fixed"), std::string::npos);
    e = errorOf([&] { schemes("energy: { type: none, wallTemperature: fixed }\n"); }); // only with conduction
    EXPECT_EQ(e.key(), "energy.wallTemperature");
}

TEST(SchemeModels, TransportVelocityNeedsSummationAndAPositivePressure)
{
    const std::string summation = "density: { equation: summation }\n";
    const auto s =
        schemeModels(Dictionary::fromString(summation + "transportVelocity: { backgroundPressure: 1000 }\n", "s"));
    EXPECT_EQ(s.backgroundPressure, 1000.0);
    EXPECT_EQ(schemeModels(Dictionary::fromString(summation, "s")).backgroundPressure, 0.0);

    auto e = errorOf([&] {
        schemeModels(Dictionary::fromString(summation + "transportVelocity: { backgroundPressure: 0 }\n", "s"));
    });
    EXPECT_EQ(e.key(), "transportVelocity.backgroundPressure");
    e = errorOf([&] {
        schemeModels(Dictionary::fromString(summation + "transportVelocity: { backgroundPresure: 1 }\n", "s"));
    });
    EXPECT_EQ(e.key(), "transportVelocity.backgroundPresure");
    EXPECT_NE(std::string(e.what()).find("did you mean 'backgroundPressure'"), std::string::npos);
    e = errorOf([] {
        schemeModels(Dictionary::fromString(
            "kernel: { type: quinticSpline }\ntransportVelocity: { backgroundPressure: 1 }\n", "system/sphSchemes"));
    });
    EXPECT_EQ(e.file(), "system/sphSchemes");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "transportVelocity");
    EXPECT_NE(e.problem().find("summation"), std::string::npos);
}

TEST(SchemeModels, EachChoiceReadsItsModelWithItsEntries)
{
    const auto m = schemeModels(Dictionary::fromString("viscosity: { type: morrisArtificial, alpha: 0.2, beta: 0.1 }\n"
                                                       "walls: { type: repulsive, repulsiveCoefficient: 0.05 }\n"
                                                       "density: { filter: { type: mls, every: 12 },\n"
                                                       "           diffusion: { type: fourtakas, delta: 0.2 } }\n",
                                                       "system/sphSchemes"));
    const auto& v = std::get<MorrisArtificialViscosity>(m.viscosity);
    EXPECT_EQ(v.artificial.alpha, 0.2);
    EXPECT_EQ(v.artificial.beta, 0.1);
    EXPECT_EQ(v.morris.mu, 1000.0 * 1e-6);
    const auto& w = std::get<RepulsiveWalls>(m.walls);
    EXPECT_EQ(w.force.strength, 0.05 * 20.0 * 20.0);
    EXPECT_EQ(w.force.spacing, 0.005);
    EXPECT_EQ(std::get<MlsFilter>(m.filter).every, 12);
    EXPECT_EQ(std::get<FourtakasDiffusion>(m.diffusion).scale, 0.2 * 0.01333 * 20.0);
    // The defaults without the sub-dictionaries: the paper's set.
    const auto d = schemeModels(Dictionary::fromString("{}", "system/sphSchemes"));
    EXPECT_EQ(std::get<ArtificialViscosity>(d.viscosity).alpha, 0.1);
    EXPECT_TRUE(std::holds_alternative<VirtualRepulsiveWalls>(d.walls));
    EXPECT_TRUE(std::holds_alternative<NoFilter>(d.filter));
    EXPECT_EQ(d.kernel, "cubicSpline");
}

TEST(SchemeModels, AnEntryTheModelDoesNotReadIsRefused)
{
    // alpha belongs to the artificial viscosity, repulsiveCoefficient to the repulsive walls.
    auto e = errorOf([] { schemeModels(Dictionary::fromString("viscosity: { type: morris, alpha: 0.1 }\n", "s")); });
    EXPECT_EQ(e.key(), "viscosity.alpha");
    e = errorOf([] { schemeModels(Dictionary::fromString("walls: { type: adami, repulsiveCoefficient: 1 }\n", "s")); });
    EXPECT_EQ(e.key(), "walls.repulsiveCoefficient");
}

TEST(SchemeModels, ModelsCheckThePhysicalPropertiesTheyNeed)
{
    ModelContext c = waterContext();
    c.nu = 0.0;
    auto e = errorOf([&] { readSchemeModels(Dictionary::fromString("viscosity: { type: morris }\n", "s"), c); });
    EXPECT_EQ(e.file(), "constant/physicalProperties");
    EXPECT_EQ(e.key(), "nu");
    c = waterContext();
    c.Cv.reset();
    e = errorOf([&] { readSchemeModels(Dictionary::fromString("energy: { type: conduction }\n", "s"), c); });
    EXPECT_EQ(e.key(), "Cv");
    c = waterContext();
    c.hasTemperatureField = false;
    e = errorOf([&] { readSchemeModels(Dictionary::fromString("energy: { type: conduction }\n", "s"), c); });
    EXPECT_EQ(e.file(), "0/T");
}

TEST(SchemeModels, TheEquationOfStateReadsItsOwnEntries)
{
    auto eosOf = [](const std::string& text) {
        return makeEquationOfState(parsePhysicalProperties(
            Dictionary::fromString("rho0: 1000\nc0: 20\n" + text, "constant/physicalProperties")));
    };
    // Without the entry: Tait with gamma 7 (eq. 26 of the paper), B = c0^2 rho0 / gamma.
    const auto tait = std::get<TaitEquation>(eosOf(""));
    EXPECT_EQ(tait.gamma, 7.0);
    EXPECT_EQ(tait.B(), 20.0 * 20.0 * 1000.0 / 7.0);
    EXPECT_EQ(tait.pressure(1000.0), 0.0);
    const auto linear = std::get<LinearEquation>(eosOf("equationOfState: { type: linear, backgroundPressure: 5 }\n"));
    EXPECT_EQ(linear.pressure(1000.0), 20.0 * 20.0 * 1000.0 + 5.0);
    // gamma belongs to Tait only; a gamma below 1 is refused; both name the file, line and key.
    auto e = errorOf([&] { eosOf("equationOfState: { type: linear, gamma: 7 }\n"); });
    EXPECT_EQ(e.file(), "constant/physicalProperties");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "equationOfState.gamma");
    e = errorOf([&] { eosOf("equationOfState: { type: tait, gamma: 0.5 }\n"); });
    EXPECT_EQ(e.key(), "equationOfState.gamma");
    // Fourtakas' hydrostatic density difference takes B and gamma from the model.
    CaseSetup setup;
    setup.physics = parsePhysicalProperties(Dictionary::fromString("rho0: 1000\nc0: 20\n", "p"));
    const ModelContext c = modelContextOf(setup, 2, 0.01, 0.0133);
    EXPECT_EQ(c.eosB, tait.B());
    EXPECT_EQ(c.eosGamma, 7.0);
}
