#include "formats/StateFile.hpp"

#include "core/InputError.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace marea {

namespace {

// Owns one HDF5 identifier; close() is explicit where its failure matters (the file).
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
    Handle& operator=(Handle&& other) noexcept
    {
        if (this != &other) {
            close();
            id_ = std::exchange(other.id_, H5I_INVALID_HID);
            closer_ = other.closer_;
        }
        return *this;
    }
    ~Handle() { close(); }
    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    bool close()
    {
        const bool ok = id_ < 0 || closer_(id_) >= 0;
        id_ = H5I_INVALID_HID;
        return ok;
    }

private:
    hid_t id_;
    Closer closer_;
};

// HDF5 prints its whole error stack to stderr by default; the solver reports errors itself.
// The previous handler comes back afterwards, for any other HDF5 user in the process.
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

// The message of the innermost failure on HDF5's error stack: the specific one
// ("truncated file: eof = ...") rather than "unable to open file".
std::string hdf5Reason()
{
    std::string reason;
    auto keepFirst = [](unsigned, const H5E_error2_t* error, void* clientData) -> herr_t {
        auto* text = static_cast<std::string*>(clientData);
        if (text->empty() && error->desc != nullptr) *text = error->desc;
        return 0;
    };
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keepFirst, &reason);
    H5Eclear2(H5E_DEFAULT);
    if (reason.empty()) return "HDF5 error";
    // A failed open carries the system's words ("Not a directory") inside HDF5's own.
    const std::string marker = "error message = '";
    const auto begin = reason.find(marker);
    if (begin != std::string::npos) {
        const auto from = begin + marker.size();
        const auto end = reason.find('\'', from);
        if (end != std::string::npos) return reason.substr(from, end - from);
    }
    return reason;
}

const char* corruptHint = "the file is damaged or incomplete (copied in part, or written by another program); "
                          "restart from an earlier time directory or from the start";

// ---- writing ------------------------------------------------------------------------

class StateWriter {
public:
    explicit StateWriter(const std::filesystem::path& file)
        : name_(file.string()), file_(H5Fcreate(name_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose)
    {
        if (!file_.valid()) fail("create the file");
    }

    template <typename T>
    void attribute(const char* key, hid_t fileType, hid_t memoryType, const T& value)
    {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle attr(H5Acreate2(file_.get(), key, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        if (!attr.valid() || H5Awrite(attr.get(), memoryType, &value) < 0) fail(key);
    }

    void attribute(const char* key, const std::string& value)
    {
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type.get(), std::max<std::size_t>(value.size(), 1));
        H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle attr(H5Acreate2(file_.get(), key, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        std::string padded = value;
        padded.resize(std::max<std::size_t>(value.size(), 1), '\0');
        if (!attr.valid() || H5Awrite(attr.get(), type.get(), padded.data()) < 0) fail(key);
    }

    // rows x columns; columns == 0 means a one-dimensional dataset.
    void dataset(const char* key, hid_t fileType, hid_t memoryType, const void* values, std::size_t rows,
                 std::size_t columns = 0)
    {
        const std::array<hsize_t, 2> dims{rows, columns};
        Handle space(H5Screate_simple(columns == 0 ? 1 : 2, dims.data(), nullptr), H5Sclose);
        Handle set(H5Dcreate2(file_.get(), key, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Dclose);
        if (!set.valid()) fail(key);
        // An empty set (a case without walls) has nothing to write, and no buffer to pass.
        if (rows * std::max<std::size_t>(columns, 1) == 0) return;
        if (H5Dwrite(set.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) < 0) fail(key);
    }

    void strings(const char* key, std::span<const std::string> values)
    {
        std::size_t width = 1;
        for (const std::string& s : values) width = std::max(width, s.size());
        std::vector<char> buffer(values.size() * width, '\0');
        for (std::size_t i = 0; i < values.size(); ++i) {
            std::memcpy(buffer.data() + i * width, values[i].data(), values[i].size());
        }
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type.get(), width);
        H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
        H5Tset_cset(type.get(), H5T_CSET_UTF8);
        dataset(key, type.get(), type.get(), buffer.data(), values.size());
    }

    void close()
    {
        // Closing flushes: a full disk shows here.
        if (!file_.close()) fail("close the file");
    }

private:
    [[noreturn]] void fail(const std::string& what)
    {
        throw std::runtime_error("cannot write " + name_ + " (" + what + "): " + hdf5Reason());
    }

    std::string name_;
    Handle file_;
};

void checkSizes(const StateFileView& d)
{
    if (d.dimension < 1 || d.dimension > 3) {
        throw std::invalid_argument("writeStateFile: dimension must be 1, 2 or 3");
    }
    const std::size_t n = d.size();
    const std::size_t nd = n * static_cast<std::size_t>(d.dimension);
    auto check = [](const char* name, std::size_t actual, std::size_t expected) {
        if (actual != expected) {
            throw std::invalid_argument("writeStateFile: " + std::string(name) + " holds " + std::to_string(actual) +
                                        " values, expected " + std::to_string(expected));
        }
    };
    check("position", d.position.size(), nd);
    check("velocity", d.velocity.size(), nd);
    check("normal", d.normal.size(), nd);
    check("density", d.density.size(), n);
    check("pressure", d.pressure.size(), n);
    if (!d.temperature.empty()) check("temperature", d.temperature.size(), n);
    if (!d.transportCorrection.empty()) check("transportCorrection", d.transportCorrection.size(), nd);
    check("kind", d.kind.size(), n);
    check("region", d.region.size(), n);
    check("id", d.id.size(), n);
    check("regionKinds", d.regionKinds.size(), d.regionNames.size());
}

// ---- reading ------------------------------------------------------------------------

class StateReader {
public:
    explicit StateReader(const std::filesystem::path& file) : name_(file.string()), file_(H5I_INVALID_HID, H5Fclose)
    {
        std::error_code error;
        if (!std::filesystem::is_regular_file(file, error)) {
            throw InputError(name_, 0, "", "the state file does not exist",
                             "a restart reads <time>/state.h5 as wcsph writes it; "
                             "restart from a time directory that has one");
        }
        if (H5Fis_hdf5(name_.c_str()) <= 0) {
            H5Eclear2(H5E_DEFAULT);
            throw InputError(name_, 0, "", "not an HDF5 file", corruptHint);
        }
        file_ = Handle(H5Fopen(name_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
        if (!file_.valid()) {
            throw InputError(name_, 0, "", "cannot be read: " + hdf5Reason(), corruptHint);
        }
    }

    bool hasDataset(const char* key) const
    {
        const htri_t exists = H5Lexists(file_.get(), key, H5P_DEFAULT);
        H5Eclear2(H5E_DEFAULT);
        return exists > 0;
    }

    std::string stringAttribute(const char* key) const
    {
        Handle attr = openAttribute(key);
        Handle type(H5Aget_type(attr.get()), H5Tclose);
        if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0) {
            fail(key, "is not a fixed-length string");
        }
        std::string value(H5Tget_size(type.get()), '\0');
        if (H5Aread(attr.get(), type.get(), value.data()) < 0) fail(key, hdf5Reason());
        value.resize(std::strlen(value.c_str()));
        return value;
    }

    template <typename T>
    T numberAttribute(const char* key, hid_t memoryType, H5T_class_t expectedClass) const
    {
        Handle attr = openAttribute(key);
        Handle type(H5Aget_type(attr.get()), H5Tclose);
        Handle space(H5Aget_space(attr.get()), H5Sclose);
        if (H5Tget_class(type.get()) != expectedClass || H5Sget_simple_extent_npoints(space.get()) != 1) {
            fail(key, expectedClass == H5T_FLOAT ? "is not one floating-point number" : "is not one integer");
        }
        T value{};
        if (H5Aread(attr.get(), memoryType, &value) < 0) fail(key, hdf5Reason());
        return value;
    }

    // Reads a dataset of `columns` values per row (0: one-dimensional); returns the values
    // and sets rows.
    template <typename T>
    std::vector<T> array(const char* key, hid_t memoryType, H5T_class_t expectedClass, std::size_t columns,
                         std::size_t& rows) const
    {
        Handle set(H5Dopen2(file_.get(), key, H5P_DEFAULT), H5Dclose);
        if (!set.valid()) {
            H5Eclear2(H5E_DEFAULT);
            fail(key, "the dataset is missing");
        }
        Handle type(H5Dget_type(set.get()), H5Tclose);
        if (H5Tget_class(type.get()) != expectedClass) {
            fail(key, expectedClass == H5T_FLOAT ? "is not floating-point" : "is not integer");
        }
        Handle space(H5Dget_space(set.get()), H5Sclose);
        const int rank = H5Sget_simple_extent_ndims(space.get());
        std::array<hsize_t, 2> dims{0, 0};
        if (rank != (columns == 0 ? 1 : 2) || H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0 ||
            (columns != 0 && dims[1] != columns)) {
            fail(key, columns == 0 ? "is not a one-dimensional array"
                                   : "is not an array of " + std::to_string(columns) + " columns (the dimension)");
        }
        rows = dims[0];
        std::vector<T> values(rows * std::max<std::size_t>(columns, 1));
        if (!values.empty() && H5Dread(set.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
            fail(key, "cannot be read: " + hdf5Reason());
        }
        return values;
    }

    std::vector<std::string> strings(const char* key) const
    {
        Handle set(H5Dopen2(file_.get(), key, H5P_DEFAULT), H5Dclose);
        if (!set.valid()) {
            H5Eclear2(H5E_DEFAULT);
            fail(key, "the dataset is missing");
        }
        Handle type(H5Dget_type(set.get()), H5Tclose);
        Handle space(H5Dget_space(set.get()), H5Sclose);
        if (H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_ndims(space.get()) != 1) {
            fail(key, "is not a list of strings");
        }
        const auto count = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
        std::vector<std::string> values;
        if (count == 0) return values;
        values.reserve(count);
        if (H5Tis_variable_str(type.get()) > 0) {
            // Written by hand (h5py writes variable-length strings by default).
            Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
            H5Tset_size(memory.get(), H5T_VARIABLE);
            std::vector<char*> pointers(count, nullptr);
            if (H5Dread(set.get(), memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()) < 0) {
                fail(key, "cannot be read: " + hdf5Reason());
            }
            for (char* p : pointers) values.emplace_back(p != nullptr ? p : "");
            H5Dvlen_reclaim(memory.get(), space.get(), H5P_DEFAULT, pointers.data());
            return values;
        }
        const std::size_t width = H5Tget_size(type.get());
        std::vector<char> buffer(count * width + 1, '\0');
        if (H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0) {
            fail(key, "cannot be read: " + hdf5Reason());
        }
        for (std::size_t i = 0; i < count; ++i) {
            const char* begin = buffer.data() + i * width;
            values.emplace_back(begin, strnlen(begin, width));
        }
        return values;
    }

    [[noreturn]] void fail(const std::string& key, const std::string& problem) const
    {
        throw InputError(name_, 0, key, problem, corruptHint);
    }

private:
    Handle openAttribute(const char* key) const
    {
        if (H5Aexists(file_.get(), key) <= 0) {
            H5Eclear2(H5E_DEFAULT);
            fail(key, "the attribute is missing");
        }
        Handle attr(H5Aopen(file_.get(), key, H5P_DEFAULT), H5Aclose);
        if (!attr.valid()) fail(key, hdf5Reason());
        return attr;
    }

    std::string name_;
    Handle file_;
};

} // namespace

StateFileView view(const StateFileData& d)
{
    StateFileView v;
    v.dimension = d.dimension;
    v.time = d.time;
    v.deltaT = d.deltaT;
    v.h = d.h;
    v.dx = d.dx;
    v.step = d.step;
    v.position = d.position;
    v.velocity = d.velocity;
    v.normal = d.normal;
    v.mass = d.mass;
    v.density = d.density;
    v.pressure = d.pressure;
    v.temperature = d.temperature;
    v.transportCorrection = d.transportCorrection;
    v.kind = d.kind;
    v.region = d.region;
    v.id = d.id;
    v.regionNames = d.regionNames;
    v.regionKinds = d.regionKinds;
    return v;
}

void writeStateFile(const std::filesystem::path& file, const StateFileView& d)
{
    checkSizes(d);
    const SilenceHdf5 silence;
    const std::size_t n = d.size();
    const auto dim = static_cast<std::size_t>(d.dimension);
    const std::int32_t dimension = d.dimension;

    StateWriter out(file);
    out.attribute("format", std::string(stateFileFormat));
    out.attribute("dimension", H5T_STD_I32LE, H5T_NATIVE_INT32, dimension);
    out.attribute("time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.time);
    out.attribute("deltaT", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.deltaT);
    out.attribute("step", H5T_STD_I64LE, H5T_NATIVE_INT64, d.step);
    out.attribute("h", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.h);
    out.attribute("dx", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.dx);

    out.dataset("position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.position.data(), n, dim);
    out.dataset("velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.velocity.data(), n, dim);
    out.dataset("normal", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.normal.data(), n, dim);
    out.dataset("mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.mass.data(), n);
    out.dataset("density", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.density.data(), n);
    out.dataset("pressure", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.pressure.data(), n);
    if (!d.temperature.empty()) {
        out.dataset("temperature", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.temperature.data(), n);
    }
    if (!d.transportCorrection.empty()) {
        out.dataset("transportCorrection", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.transportCorrection.data(), n, dim);
    }
    out.dataset("kind", H5T_STD_U8LE, H5T_NATIVE_UINT8, d.kind.data(), n);
    out.dataset("region", H5T_STD_I32LE, H5T_NATIVE_INT32, d.region.data(), n);
    out.dataset("id", H5T_STD_I64LE, H5T_NATIVE_INT64, d.id.data(), n);
    out.strings("regionNames", d.regionNames);
    out.dataset("regionKinds", H5T_STD_U8LE, H5T_NATIVE_UINT8, d.regionKinds.data(), d.regionKinds.size());
    out.close();
}

StateFileData readStateFile(const std::filesystem::path& file)
{
    const SilenceHdf5 silence;
    const StateReader in(file);

    const std::string format = in.stringAttribute("format");
    if (format != stateFileFormat) {
        in.fail("format", "is '" + format + "', this version reads '" + stateFileFormat + "'");
    }
    StateFileData d;
    d.dimension = in.numberAttribute<std::int32_t>("dimension", H5T_NATIVE_INT32, H5T_INTEGER);
    if (d.dimension < 1 || d.dimension > 3) {
        in.fail("dimension", "is " + std::to_string(d.dimension) + ", not 1, 2 or 3");
    }
    d.time = in.numberAttribute<double>("time", H5T_NATIVE_DOUBLE, H5T_FLOAT);
    d.deltaT = in.numberAttribute<double>("deltaT", H5T_NATIVE_DOUBLE, H5T_FLOAT);
    d.step = in.numberAttribute<std::int64_t>("step", H5T_NATIVE_INT64, H5T_INTEGER);
    d.h = in.numberAttribute<double>("h", H5T_NATIVE_DOUBLE, H5T_FLOAT);
    d.dx = in.numberAttribute<double>("dx", H5T_NATIVE_DOUBLE, H5T_FLOAT);

    const auto dim = static_cast<std::size_t>(d.dimension);
    std::size_t n = 0;
    d.mass = in.array<double>("mass", H5T_NATIVE_DOUBLE, H5T_FLOAT, 0, n);
    auto sameSize = [&in, n](const char* key, std::size_t rows) {
        if (rows != n) {
            in.fail(key, "has " + std::to_string(rows) + " particles, mass has " + std::to_string(n));
        }
    };
    std::size_t rows = 0;
    d.position = in.array<double>("position", H5T_NATIVE_DOUBLE, H5T_FLOAT, dim, rows);
    sameSize("position", rows);
    d.velocity = in.array<double>("velocity", H5T_NATIVE_DOUBLE, H5T_FLOAT, dim, rows);
    sameSize("velocity", rows);
    d.normal = in.array<double>("normal", H5T_NATIVE_DOUBLE, H5T_FLOAT, dim, rows);
    sameSize("normal", rows);
    d.density = in.array<double>("density", H5T_NATIVE_DOUBLE, H5T_FLOAT, 0, rows);
    sameSize("density", rows);
    d.pressure = in.array<double>("pressure", H5T_NATIVE_DOUBLE, H5T_FLOAT, 0, rows);
    sameSize("pressure", rows);
    if (in.hasDataset("temperature")) {
        d.temperature = in.array<double>("temperature", H5T_NATIVE_DOUBLE, H5T_FLOAT, 0, rows);
        sameSize("temperature", rows);
    }
    if (in.hasDataset("transportCorrection")) {
        d.transportCorrection = in.array<double>("transportCorrection", H5T_NATIVE_DOUBLE, H5T_FLOAT, dim, rows);
        sameSize("transportCorrection", rows);
    }
    d.kind = in.array<std::uint8_t>("kind", H5T_NATIVE_UINT8, H5T_INTEGER, 0, rows);
    sameSize("kind", rows);
    d.region = in.array<std::int32_t>("region", H5T_NATIVE_INT32, H5T_INTEGER, 0, rows);
    sameSize("region", rows);
    d.id = in.array<std::int64_t>("id", H5T_NATIVE_INT64, H5T_INTEGER, 0, rows);
    sameSize("id", rows);

    d.regionNames = in.strings("regionNames");
    d.regionKinds = in.array<std::uint8_t>("regionKinds", H5T_NATIVE_UINT8, H5T_INTEGER, 0, rows);
    if (rows != d.regionNames.size()) {
        in.fail("regionKinds", "has " + std::to_string(rows) + " entries for " + std::to_string(d.regionNames.size()) +
                                   " region names");
    }
    const auto regionCount = static_cast<std::int32_t>(d.regionNames.size());
    const auto bad = std::find_if(d.region.begin(), d.region.end(),
                                  [regionCount](std::int32_t r) { return r < 0 || r >= regionCount; });
    if (bad != d.region.end()) {
        in.fail("region", "particle " + std::to_string(bad - d.region.begin()) + " is in region " +
                              std::to_string(*bad) + ", the file names " + std::to_string(regionCount) + " regions");
    }
    return d;
}

} // namespace marea
