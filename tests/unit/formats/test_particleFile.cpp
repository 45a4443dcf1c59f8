#include "core/InputError.hpp"
#include "formats/ParticleFile.hpp"

#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;

namespace {

fs::path freshCase(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("marea-test-particleFile-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir / "constant");
    return dir;
}

marea::ParticleFileData makeData(int dim, std::size_t fluid, std::size_t walls)
{
    marea::ParticleFileData d;
    d.dimension = dim;
    d.dx = 0.0342;
    d.hdx = 1.333;
    d.h = d.hdx * d.dx;
    const std::size_t n = fluid + walls;
    for (std::size_t i = 0; i < n; ++i) {
        const bool wall = i >= fluid;
        for (int c = 0; c < dim; ++c) {
            // Values whose last bits matter, so a lossy conversion would show.
            d.position.push_back(std::sin(static_cast<double>(i) + c) / 3.0);
            d.normal.push_back(wall ? std::cos(static_cast<double>(i) * (c + 1)) : 0.0);
        }
        d.mass.push_back(wall ? 1000.0 * 0.0171 * 0.0342 : 1000.0 * 0.0342 * 0.0342);
        d.kind.push_back(wall ? 1 : 0);
        d.region.push_back(wall ? 1 : 0);
        d.id.push_back(static_cast<std::int64_t>(i) + 5'000'000'000LL);
    }
    d.regionNames = {"water", "a tank with a long name"};
    d.regionKinds = {0, 1};
    d.domainMin.assign(static_cast<std::size_t>(dim), -0.1);
    d.domainMax.assign(static_cast<std::size_t>(dim), 4.1);
    return d;
}

void expectSame(const marea::ParticleFileData& a, const marea::ParticleFileData& b)
{
    EXPECT_EQ(a.dimension, b.dimension);
    EXPECT_EQ(a.dx, b.dx);
    EXPECT_EQ(a.hdx, b.hdx);
    EXPECT_EQ(a.h, b.h);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.normal, b.normal);
    EXPECT_EQ(a.mass, b.mass);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.region, b.region);
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.regionNames, b.regionNames);
    EXPECT_EQ(a.regionKinds, b.regionKinds);
    EXPECT_EQ(a.domainMin, b.domainMin);
    EXPECT_EQ(a.domainMax, b.domainMax);
}

template <typename F>
marea::InputError inputErrorOf(F&& f)
{
    try {
        f();
    } catch (const marea::InputError& e) {
        return e;
    }
    ADD_FAILURE() << "expected an InputError";
    return marea::InputError("", 0, "", "");
}

} // namespace

TEST(ParticleFile, RoundTripIsExactIn2D)
{
    const fs::path file = freshCase("roundtrip2") / "constant" / "particles.h5";
    const marea::ParticleFileData data = makeData(2, 50, 20);
    marea::writeParticleFile(file, data);
    expectSame(marea::readParticleFile(file), data);
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(ParticleFile, RoundTripIsExactIn3D)
{
    const fs::path file = freshCase("roundtrip3") / "constant" / "particles.h5";
    const marea::ParticleFileData data = makeData(3, 7, 3);
    marea::writeParticleFile(file, data);
    expectSame(marea::readParticleFile(file), data);
}

TEST(ParticleFile, OverwritesAnOlderFile)
{
    const fs::path file = freshCase("overwrite") / "constant" / "particles.h5";
    marea::writeParticleFile(file, makeData(2, 50, 20));
    const marea::ParticleFileData smaller = makeData(2, 3, 1);
    marea::writeParticleFile(file, smaller);
    expectSame(marea::readParticleFile(file), smaller);
}

TEST(ParticleFile, MissingFileSaysRunGenParticlesFirst)
{
    const fs::path file = freshCase("missing") / "constant" / "particles.h5";
    const marea::InputError e = inputErrorOf([&] { marea::readParticleFile(file); });
    EXPECT_EQ(e.file(), "constant/particles.h5");
    EXPECT_NE(e.hint().find("run genParticles first"), std::string::npos);
}

TEST(ParticleFile, TruncatedFileIsDamaged)
{
    const fs::path file = freshCase("truncated") / "constant" / "particles.h5";
    marea::writeParticleFile(file, makeData(2, 500, 100));
    fs::resize_file(file, fs::file_size(file) / 2);
    const marea::InputError e = inputErrorOf([&] { marea::readParticleFile(file); });
    EXPECT_EQ(e.file(), "constant/particles.h5");
    EXPECT_NE(e.hint().find("run genParticles again"), std::string::npos);
}

TEST(ParticleFile, NonHdf5FileIsDamaged)
{
    const fs::path file = freshCase("garbage") / "constant" / "particles.h5";
    std::ofstream(file) << "not an HDF5 file\n";
    const marea::InputError e = inputErrorOf([&] { marea::readParticleFile(file); });
    EXPECT_NE(e.hint().find("run genParticles again"), std::string::npos);
}

TEST(ParticleFile, InconsistentDatasetSizesNameTheDataset)
{
    const fs::path file = freshCase("inconsistent") / "constant" / "particles.h5";
    marea::writeParticleFile(file, makeData(2, 10, 5));
    // Replace "id" with one entry short, as a foreign or damaged writer might leave it.
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "id", H5P_DEFAULT), 0);
    const hsize_t n = 14;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t set = H5Dcreate2(f, "id", H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const std::vector<std::int64_t> ids(n, 0);
    H5Dwrite(set, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids.data());
    H5Dclose(set);
    H5Sclose(space);
    H5Fclose(f);
    const marea::InputError e = inputErrorOf([&] { marea::readParticleFile(file); });
    EXPECT_EQ(e.key(), "id");
    EXPECT_NE(e.problem().find("15"), std::string::npos) << e.what();
}

TEST(ParticleFile, UnwritableFolderIsAnInputErrorAndLeavesNothing)
{
    const fs::path dir = freshCase("unwritable");
    const fs::path file = dir / "noSuchFolder" / "particles.h5";
    EXPECT_THROW(marea::writeParticleFile(file, makeData(2, 3, 1)), marea::InputError);
    EXPECT_FALSE(fs::exists(file));
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(ParticleFile, InconsistentDataIsRefusedBeforeWriting)
{
    const fs::path file = freshCase("refused") / "constant" / "particles.h5";
    marea::ParticleFileData data = makeData(2, 3, 1);
    data.position.pop_back();
    EXPECT_THROW(marea::writeParticleFile(file, data), std::logic_error);
    EXPECT_FALSE(fs::exists(file));
}
