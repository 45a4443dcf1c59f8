#include "formats/ParticleFile.hpp"

#include "core/InputError.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace marea {

namespace {

// One HDF5 identifier, closed by the function that matches its kind.
class Handle {
public:
    Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { close(); }
    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    // The file's close is where HDF5 flushes; its failure means the file is not complete.
    bool close()
    {
        const bool ok = !valid() || closer_(id_) >= 0;
        id_ = H5I_INVALID_HID;
        return ok;
    }

private:
    hid_t id_;
    herr_t (*closer_)(hid_t);
};

// HDF5 prints its own error stack to stderr by default; marea reports errors itself.
class SilenceHdf5 {
public:
    SilenceHdf5()
    {
        H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    SilenceHdf5(const SilenceHdf5&) = delete;
    SilenceHdf5& operator=(const SilenceHdf5&) = delete;
    ~SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }

private:
    H5E_auto2_t function_ = nullptr;
    void* data_ = nullptr;
};

std::string displayName(const std::filesystem::path& path)
{
    if (path.parent_path().filename() == "constant") return "constant/" + path.filename().string();
    return path.string();
}

// ---- writing ----------------------------------------------------------------------------

class Writer {
public:
    Writer(std::filesystem::path path, std::string display)
        : path_(std::move(path)), display_(std::move(display)),
          file_(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose)
    {
        if (!file_.valid()) fail("", "cannot create " + path_.string());
    }

    template <typename T>
    void dataset(const char* name, hid_t fileType, hid_t memoryType, const std::vector<T>& values, hsize_t columns)
    {
        const hsize_t rows = columns == 0 ? 0 : values.size() / columns;
        const hsize_t dims[2] = {rows, columns};
        Handle space(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), H5Sclose);
        Handle set(H5Dcreate2(file_.get(), name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Dclose);
        if (!space.valid() || !set.valid()) fail(name, "cannot create the dataset");
        if (!values.empty() && H5Dwrite(set.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
            fail(name, "cannot write the dataset");
    }

    template <typename T>
    void attribute(const char* name, hid_t fileType, hid_t memoryType, const T* values, hsize_t count,
                   bool scalar = false)
    {
        Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr), H5Sclose);
        Handle attr(H5Acreate2(file_.get(), name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        if (!space.valid() || !attr.valid()) fail(name, "cannot create the attribute");
        if (count > 0 && H5Awrite(attr.get(), memoryType, values) < 0) fail(name, "cannot write the attribute");
    }

    // Fixed-length strings: simpler to read back than variable-length ones and
    // the same in every HDF5 version.
    void strings(const char* name, const std::vector<std::string>& values, bool scalar)
    {
        std::size_t width = 1;
        for (const auto& v : values) width = std::max(width, v.size() + 1);
        std::string buffer(width * values.size(), '\0');
        for (std::size_t i = 0; i < values.size(); ++i) buffer.replace(i * width, values[i].size(), values[i]);
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        if (!type.valid() || H5Tset_size(type.get(), width) < 0 || H5Tset_strpad(type.get(), H5T_STR_NULLTERM) < 0)
            fail(name, "cannot make the string type");
        attribute(name, type.get(), type.get(), buffer.data(), values.size(), scalar);
    }

    void finish()
    {
        if (!file_.close()) fail("", "cannot complete " + path_.string());
    }

    [[noreturn]] void fail(const std::string& key, const std::string& problem) const
    {
        throw InputError(display_, 0, key, problem,
                         "check that the case's constant/ folder exists, is writable and that "
                         "the disk is not full");
    }

private:
    std::filesystem::path path_;
    std::string display_;
    Handle file_;
};

void checkSizes(const ParticleFileData& d)
{
    const std::size_t n = d.size();
    const auto dim = static_cast<std::size_t>(d.dimension);
    auto require = [](bool ok, const char* what) {
        if (!ok) throw std::logic_error(std::string("writeParticleFile: inconsistent ") + what);
    };
    require(d.dimension == 2 || d.dimension == 3, "dimension");
    require(d.position.size() == n * dim, "position size");
    require(d.normal.size() == n * dim, "normal size");
    require(d.kind.size() == n && d.region.size() == n && d.id.size() == n, "per-particle sizes");
    require(d.regionNames.size() == d.regionKinds.size(), "region names and kinds");
    require(d.domainMin.size() == dim && d.domainMax.size() == dim, "domain bounds");
}

void writeContents(Writer& w, const ParticleFileData& d)
{
    const auto dim = static_cast<hsize_t>(d.dimension);
    w.dataset("position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.position, dim);
    w.dataset("normal", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.normal, dim);
    w.dataset("mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.mass, 1);
    // One h per particle, so a later variable-h generator keeps the same layout.
    w.dataset("h", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, std::vector<double>(d.size(), d.h), 1);
    w.dataset("kind", H5T_STD_U8LE, H5T_NATIVE_UINT8, d.kind, 1);
    w.dataset("region", H5T_STD_I32LE, H5T_NATIVE_INT32, d.region, 1);
    w.dataset("id", H5T_STD_I64LE, H5T_NATIVE_INT64, d.id, 1);

    const std::int32_t dimension = d.dimension;
    w.attribute("dimension", H5T_STD_I32LE, H5T_NATIVE_INT32, &dimension, 1, true);
    w.attribute("dx", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &d.dx, 1, true);
    w.attribute("hdx", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &d.hdx, 1, true);
    w.attribute("h", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &d.h, 1, true);
    w.strings("format", {particleFileFormat}, true);
    w.strings("regionNames", d.regionNames, false);
    w.attribute("regionKinds", H5T_STD_U8LE, H5T_NATIVE_UINT8, d.regionKinds.data(), d.regionKinds.size());
    w.attribute("domainMin", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.domainMin.data(), dim);
    w.attribute("domainMax", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.domainMax.data(), dim);
    std::vector<std::uint8_t> periodic = d.periodic;
    periodic.resize(static_cast<std::size_t>(dim), 0);
    w.attribute("periodic", H5T_STD_U8LE, H5T_NATIVE_UINT8, periodic.data(), dim);
    w.finish();
}

// ---- reading ----------------------------------------------------------------------------

class Reader {
public:
    Reader(const std::filesystem::path& path, std::string display)
        : display_(std::move(display)), file_(open(path), H5Fclose)
    {
    }

    // Rows and columns of a dataset of rank 1 (columns 1) or 2.
    std::pair<hsize_t, hsize_t> shape(const char* name) const
    {
        Handle set(H5Dopen2(file_.get(), name, H5P_DEFAULT), H5Dclose);
        if (!set.valid()) damaged(name, "the dataset is missing");
        Handle space(H5Dget_space(set.get()), H5Sclose);
        hsize_t dims[2] = {0, 1};
        const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
        if (rank != 1 && rank != 2) damaged(name, "the dataset has an unexpected rank");
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        return {dims[0], rank == 1 ? 1 : dims[1]};
    }

    template <typename T>
    std::vector<T> dataset(const char* name, hid_t memoryType, hsize_t rows, hsize_t columns) const
    {
        const auto [r, c] = shape(name);
        if (r != rows || c != columns)
            damaged(name, fmt::format("expected {} x {} values, found {} x {}", rows, columns, r, c));
        std::vector<T> values(rows * columns);
        Handle set(H5Dopen2(file_.get(), name, H5P_DEFAULT), H5Dclose);
        if (!values.empty() && H5Dread(set.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
            damaged(name, "the dataset cannot be read");
        return values;
    }

    // Number of elements of an attribute (1 for a scalar).
    hsize_t attributeCount(const char* name) const
    {
        if (H5Aexists(file_.get(), name) <= 0) damaged(name, "the attribute is missing");
        Handle attr(H5Aopen(file_.get(), name, H5P_DEFAULT), H5Aclose);
        Handle space(H5Aget_space(attr.get()), H5Sclose);
        const hssize_t n = space.valid() ? H5Sget_simple_extent_npoints(space.get()) : -1;
        if (n < 0) damaged(name, "the attribute cannot be read");
        return static_cast<hsize_t>(n);
    }

    template <typename T>
    std::vector<T> attribute(const char* name, hid_t memoryType) const
    {
        std::vector<T> values(attributeCount(name));
        Handle attr(H5Aopen(file_.get(), name, H5P_DEFAULT), H5Aclose);
        if (!values.empty() && H5Aread(attr.get(), memoryType, values.data()) < 0)
            damaged(name, "the attribute cannot be read");
        return values;
    }

    template <typename T>
    T scalar(const char* name, hid_t memoryType) const
    {
        const std::vector<T> values = attribute<T>(name, memoryType);
        if (values.size() != 1) damaged(name, "expected a single value");
        return values.front();
    }

    std::vector<std::string> strings(const char* name) const
    {
        const hsize_t count = attributeCount(name);
        Handle attr(H5Aopen(file_.get(), name, H5P_DEFAULT), H5Aclose);
        Handle type(H5Aget_type(attr.get()), H5Tclose);
        if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
            damaged(name, "expected fixed-length strings");
        const std::size_t width = H5Tget_size(type.get());
        std::string buffer(width * count, '\0');
        if (count > 0 && H5Aread(attr.get(), type.get(), buffer.data()) < 0)
            damaged(name, "the attribute cannot be read");
        std::vector<std::string> out;
        for (hsize_t i = 0; i < count; ++i) {
            const std::string item = buffer.substr(i * width, width);
            out.push_back(item.substr(0, item.find('\0')));
        }
        return out;
    }

    [[noreturn]] void damaged(const std::string& key, const std::string& problem) const
    {
        throw InputError(display_, 0, key, problem, "the file is damaged: run genParticles again");
    }

private:
    hid_t open(const std::filesystem::path& path) const
    {
        if (!std::filesystem::exists(path))
            throw InputError(display_, 0, "", "there is no particle file " + path.string(), "run genParticles first");
        if (H5Fis_hdf5(path.c_str()) <= 0) damaged("", "this is not an HDF5 file");
        const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        if (id < 0) damaged("", "HDF5 cannot open it (truncated or corrupt)");
        return id;
    }

    std::string display_;
    Handle file_;
};

ParticleFileData readContents(const Reader& r)
{
    ParticleFileData d;
    const std::vector<std::string> format = r.strings("format");
    if (format.size() != 1 || format.front() != particleFileFormat)
        r.damaged("format", fmt::format("expected format '{}', found '{}'", particleFileFormat,
                                        format.empty() ? std::string() : format.front()));
    d.dimension = r.scalar<std::int32_t>("dimension", H5T_NATIVE_INT32);
    if (d.dimension != 2 && d.dimension != 3)
        r.damaged("dimension", fmt::format("dimension {} is neither 2 nor 3", d.dimension));
    d.dx = r.scalar<double>("dx", H5T_NATIVE_DOUBLE);
    d.hdx = r.scalar<double>("hdx", H5T_NATIVE_DOUBLE);
    d.h = r.scalar<double>("h", H5T_NATIVE_DOUBLE);
    if (!(d.dx > 0) || !(d.hdx > 0) || !(d.h > 0)) r.damaged("dx", "dx, hdx and h must be positive");

    const auto dim = static_cast<hsize_t>(d.dimension);
    const hsize_t n = r.shape("mass").first;
    d.position = r.dataset<double>("position", H5T_NATIVE_DOUBLE, n, dim);
    d.normal = r.dataset<double>("normal", H5T_NATIVE_DOUBLE, n, dim);
    d.mass = r.dataset<double>("mass", H5T_NATIVE_DOUBLE, n, 1);
    r.dataset<double>("h", H5T_NATIVE_DOUBLE, n, 1);
    d.kind = r.dataset<std::uint8_t>("kind", H5T_NATIVE_UINT8, n, 1);
    d.region = r.dataset<std::int32_t>("region", H5T_NATIVE_INT32, n, 1);
    d.id = r.dataset<std::int64_t>("id", H5T_NATIVE_INT64, n, 1);

    d.regionNames = r.strings("regionNames");
    d.regionKinds = r.attribute<std::uint8_t>("regionKinds", H5T_NATIVE_UINT8);
    if (d.regionKinds.size() != d.regionNames.size())
        r.damaged("regionKinds", "there are not as many region kinds as region names");
    d.domainMin = r.attribute<double>("domainMin", H5T_NATIVE_DOUBLE);
    d.domainMax = r.attribute<double>("domainMax", H5T_NATIVE_DOUBLE);
    if (d.domainMin.size() != dim || d.domainMax.size() != dim)
        r.damaged("domainMin", "the domain bounds do not match the dimension");
    d.periodic = r.attribute<std::uint8_t>("periodic", H5T_NATIVE_UINT8);
    if (d.periodic.size() != dim) r.damaged("periodic", "the periodic axes do not match the dimension");

    for (std::size_t i = 0; i < d.size(); ++i) {
        if (d.kind[i] > 1) r.damaged("kind", fmt::format("particle {} has kind {}", i, d.kind[i]));
        if (d.region[i] < 0 || static_cast<std::size_t>(d.region[i]) >= d.regionNames.size())
            r.damaged("region", fmt::format("particle {} names region {} of {}", i, d.region[i], d.regionNames.size()));
    }
    return d;
}

} // namespace

void writeParticleFile(const std::filesystem::path& path, const ParticleFileData& data)
{
    checkSizes(data);
    const SilenceHdf5 silence;
    std::filesystem::path temporary = path;
    temporary += ".tmp";
    const std::string display = displayName(path);
    std::error_code ignored;
    try {
        Writer writer(temporary, display);
        writeContents(writer, data);
    } catch (...) {
        std::filesystem::remove(temporary, ignored);
        throw;
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::filesystem::remove(temporary, ignored);
        throw InputError(display, 0, "", "cannot replace " + path.string() + ": " + error.message(),
                         "check that the case's constant/ folder is writable");
    }
}

ParticleFileData readParticleFile(const std::filesystem::path& path)
{
    const SilenceHdf5 silence;
    const Reader reader(path, displayName(path));
    return readContents(reader);
}

} // namespace marea
