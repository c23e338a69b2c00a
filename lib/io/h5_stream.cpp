// On-disk HDF5 files with growing (chunked, unlimited) datasets.
#include "io/h5_stream.hpp"

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <filesystem>

#include "core/error.hpp"

namespace sizetopo::io {

namespace {
Handle property(hid_t cls) { return Handle(H5Pcreate(cls), H5Pclose); }

/// File access: the 1.10 format (extensible-array chunk indexes for growing datasets, cheaper than
/// v1 B-trees) and a metadata cache capped at 4 MiB, so memory stays flat however many rows.
Handle stream_access() {
    Handle fapl = property(H5P_FILE_ACCESS);
    H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_LATEST);
    H5AC_cache_config_t mdc;
    mdc.version = H5AC__CURR_CACHE_CONFIG_VERSION;
    H5Pget_mdc_config(fapl.get(), &mdc);
    mdc.set_initial_size = true;
    mdc.initial_size = 1 << 20;
    mdc.max_size = 4 << 20;
    mdc.min_size = std::min(mdc.min_size, mdc.max_size);
    H5Pset_mdc_config(fapl.get(), &mdc);
    return fapl;
}

Handle dataset(hid_t file, const std::string& path, const std::string& where) {
    hid_t d = H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0 ? H5Dopen2(file, path.c_str(), H5P_DEFAULT) : -1;
    if (d < 0) data_error(where + ": " + path, "required dataset is missing");
    return Handle(d, H5Dclose);
}

std::vector<hsize_t> dims_of(hid_t ds) {
    Handle space(H5Dget_space(ds), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::vector<hsize_t> dims(std::size_t(std::max(rank, 0)));
    if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    return dims;
}
}  // namespace

H5Stream H5Stream::create(const std::string& path) {
    silence_hdf5_errors();
    Handle fcpl = property(H5P_FILE_CREATE);
    // Creation order tracked, as in H5Out, so parameters and provenance keep their order.
    H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    H5Pset_attr_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    Handle fapl = stream_access();
    hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
    if (f < 0) io_error(path, std::string("cannot create the HDF5 file: ") + std::strerror(errno));
    return H5Stream(Handle(f, H5Fclose), path);
}

H5Stream H5Stream::open(const std::string& path) {
    silence_hdf5_errors();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) io_error(path, "no such file");
    if (H5Fis_hdf5(path.c_str()) <= 0) data_error(path, "not an HDF5 file, or damaged");
    Handle fapl = stream_access();
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get());
    if (f < 0) data_error(path, "cannot open the HDF5 file read-write (damaged, or open elsewhere)");
    return H5Stream(Handle(f, H5Fclose), path);
}

void H5Stream::create_series(const std::string& path, hid_t file_type, hid_t mem_type, const std::vector<hsize_t>& row_dims,
                             const std::vector<hsize_t>& row_chunk, const void* fill, const std::string& unit) {
    const auto parent = std::filesystem::path(path).parent_path().string();
    group(parent.empty() ? "/" : parent);
    std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{1};
    for (std::size_t k = 0; k < row_dims.size(); ++k) {
        dims.push_back(row_dims[k]);
        max_dims.push_back(row_dims[k]);
        chunk.push_back(std::max<hsize_t>(1, std::min(row_dims[k], k < row_chunk.size() && row_chunk[k] > 0 ? row_chunk[k] : row_dims[k])));
    }
    // A 1-D series (steps, times, observables) gathers many rows per chunk.
    if (row_dims.empty()) chunk[0] = row_chunk.empty() || row_chunk[0] == 0 ? 1024 : row_chunk[0];
    Handle space(H5Screate_simple(int(dims.size()), dims.data(), max_dims.data()), H5Sclose);
    Handle dcpl = property(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data());
    if (fill) H5Pset_fill_value(dcpl.get(), mem_type, fill);
    Handle ds(H5Dcreate2(id(), path.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) io_error(name_, "cannot create the HDF5 dataset " + path);
    ds.reset();
    if (!unit.empty()) attr(path, "unit", unit);
}

void H5Stream::write_row(const std::string& path, hsize_t row, hid_t mem_type, const void* data, hsize_t leading) {
    Handle ds = dataset(id(), path, name_);
    auto dims = dims_of(ds.get());
    if (dims.empty()) internal_error(path + " is not a series");
    if (dims[0] < row + 1) {
        dims[0] = row + 1;
        if (H5Dset_extent(ds.get(), dims.data()) < 0) io_error(name_, "cannot extend " + path);
    }
    std::vector<hsize_t> start(dims.size(), 0), count = dims;
    start[0] = row;
    count[0] = 1;
    if (dims.size() > 1) count[1] = leading;
    if (dims.size() > 1 && leading == 0) return;
    Handle file_space(H5Dget_space(ds.get()), H5Sclose);
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    Handle mem_space(H5Screate_simple(int(count.size()), count.data(), nullptr), H5Sclose);
    if (H5Dwrite(ds.get(), mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data) < 0)
        io_error(name_, "cannot write row " + std::to_string(row) + " of " + path);
}

std::vector<hsize_t> H5Stream::shape(const std::string& path) const {
    Handle ds = dataset(id(), path, name_);
    return dims_of(ds.get());
}

void H5Stream::resize(const std::string& path, hsize_t rows) {
    Handle ds = dataset(id(), path, name_);
    auto dims = dims_of(ds.get());
    if (dims.empty()) data_error(name_ + ": " + path, "is not a series");
    dims[0] = rows;
    if (H5Dset_extent(ds.get(), dims.data()) < 0) io_error(name_, "cannot resize " + path);
}

std::vector<std::int64_t> H5Stream::read_ints(const std::string& path) const {
    Handle ds = dataset(id(), path, name_);
    const auto dims = dims_of(ds.get());
    if (dims.size() != 1) data_error(name_ + ": " + path, "expected a 1-D dataset");
    std::vector<std::int64_t> v(dims[0]);
    if (!v.empty() && H5Dread(ds.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
        data_error(name_ + ": " + path, "cannot read values");
    return v;
}

std::vector<double> H5Stream::read_doubles(const std::string& path) const {
    Handle ds = dataset(id(), path, name_);
    const auto dims = dims_of(ds.get());
    if (dims.size() != 1) data_error(name_ + ": " + path, "expected a 1-D dataset");
    std::vector<double> v(dims[0]);
    if (!v.empty() && H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
        data_error(name_ + ": " + path, "cannot read values");
    return v;
}

namespace {
template <class T>
std::vector<T> read_range(hid_t file, const std::string& name, const std::string& path, hid_t mem_type, hsize_t start, hsize_t count) {
    Handle ds = dataset(file, path, name);
    const auto dims = dims_of(ds.get());
    if (dims.size() != 1 || start + count > dims[0]) data_error(name + ": " + path, "rows out of range");
    std::vector<T> v(count);
    if (count == 0) return v;
    Handle file_space(H5Dget_space(ds.get()), H5Sclose);
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr);
    Handle mem_space(H5Screate_simple(1, &count, nullptr), H5Sclose);
    if (H5Dread(ds.get(), mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, v.data()) < 0)
        data_error(name + ": " + path, "cannot read values");
    return v;
}
}  // namespace

std::vector<std::int64_t> H5Stream::read_ints(const std::string& path, hsize_t start, hsize_t count) const {
    return read_range<std::int64_t>(id(), name_, path, H5T_NATIVE_INT64, start, count);
}
std::vector<double> H5Stream::read_doubles(const std::string& path, hsize_t start, hsize_t count) const {
    return read_range<double>(id(), name_, path, H5T_NATIVE_DOUBLE, start, count);
}

void H5Stream::hard_link(const std::string& existing, const std::string& link) {
    const auto parent = std::filesystem::path(link).parent_path().string();
    group(parent.empty() ? "/" : parent);
    if (H5Lcreate_hard(id(), existing.c_str(), id(), link.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
        io_error(name_, "cannot link " + link + " to " + existing);
}

bool H5Stream::exists(const std::string& path) const {
    if (path.empty() || path == "/") return true;
    std::string prefix;
    std::size_t pos = 0;
    while (pos != std::string::npos) {
        pos = path.find('/', pos + 1);
        prefix = path.substr(0, pos);
        if (H5Lexists(id(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    return true;
}

std::string H5Stream::attr_text(const std::string& object, const std::string& name) const {
    if (!exists(object)) return "";
    Handle o(H5Oopen(id(), object.c_str(), H5P_DEFAULT), H5Oclose);
    if (!o.valid() || H5Aexists(o.get(), name.c_str()) <= 0) return "";
    Handle a(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
    Handle type(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0) return "";
    std::string buf(H5Tget_size(type.get()), '\0');
    H5Aread(a.get(), type.get(), buf.data());
    buf.resize(std::strlen(buf.c_str()));
    return buf;
}

void H5Stream::flush() {
    if (file_.valid() && H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) io_error(name_, "cannot flush the HDF5 file");
}

void H5Stream::close() {
    if (!file_.valid()) return;
    const hid_t f = file_.get();
    const herr_t flushed = H5Fflush(f, H5F_SCOPE_GLOBAL);
    file_.reset();  // H5Fclose
    if (flushed < 0) io_error(name_, "cannot write the HDF5 file");
}

}  // namespace sizetopo::io
