// HDF5 helpers: in-memory output files, file-image inputs, checked reads.
#include "io/h5.hpp"
#include "core/vec.hpp"
#include <openssl/evp.h>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include "core/error.hpp"
#include "io/output_file.hpp"
#include "io/provenance.hpp"

namespace sizetopo::io {

namespace {
std::atomic<int> file_counter{0};

std::string unique_name(const char* kind) { return std::string("sizetopo-") + kind + "-" + std::to_string(file_counter++); }

Handle property(hid_t cls) { return Handle(H5Pcreate(cls), H5Pclose); }

// Creation-order tracking so provenance and parameters keep the order they were written in.
Handle group_creation_properties() {
    Handle gcpl = property(H5P_GROUP_CREATE);
    H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    H5Pset_attr_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    return gcpl;
}

bool path_exists(hid_t file, const std::string& path) {
    if (path == "/" || path.empty()) return true;
    size_t pos = 0;
    while (true) {
        pos = path.find('/', pos + 1);
        const std::string prefix = path.substr(0, pos);
        if (!prefix.empty() && prefix != "/") {
            if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
        }
        if (pos == std::string::npos) return true;
    }
}

std::string parent_of(const std::string& path) {
    const size_t p = path.find_last_of('/');
    if (p == std::string::npos || p == 0) return "/";
    return path.substr(0, p);
}

std::string dims_text(const std::vector<hsize_t>& d) {
    std::string s;
    for (auto x : d) { s += '['; s += std::to_string(x); s += ']'; }
    return s.empty() ? "scalar" : s;
}
std::string expected_text(const std::vector<long>& d) {
    std::string s;
    for (auto x : d) { s += '['; s += x < 0 ? std::string("*") : std::to_string(x); s += ']'; }
    return s;
}

Handle string_type(size_t length) {
    Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(t.get(), std::max<size_t>(1, length));
    H5Tset_strpad(t.get(), H5T_STR_NULLTERM);
    return t;
}

Handle open_object(hid_t file, const std::string& object, const std::string& where) {
    hid_t o = H5Oopen(file, object.c_str(), H5P_DEFAULT);
    if (o < 0) data_error(where, "object " + object + " not found");
    return Handle(o, H5Oclose);
}

void delete_attr_if_present(hid_t obj, const std::string& name) {
    if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
}

bool has_hdf5_signature(const std::string& bytes) {
    static const char sig[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
    for (size_t off = 0; off + 8 <= bytes.size(); off = off ? off * 2 : 512)
        if (std::memcmp(bytes.data() + off, sig, 8) == 0) return true;
    return false;
}
}  // namespace

void silence_hdf5_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

std::string sha256_hex(const std::string& bytes) {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    if (EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr) != 1) internal_error("SHA-256 failed");
    static const char* hex = "0123456789abcdef";
    std::string s;
    for (unsigned i = 0; i < len; ++i) { s += hex[md[i] >> 4]; s += hex[md[i] & 15]; }
    return s;
}

// ---------------------------------------------------------------------------------------------
H5Out::H5Out() {
    silence_hdf5_errors();
    Handle fapl = property(H5P_FILE_ACCESS);
    H5Pset_fapl_core(fapl.get(), 1 << 20, 0);  // in memory, no backing store: commit() writes it
    Handle fcpl = property(H5P_FILE_CREATE);
    // Chunk index B-tree nodes of 2 entries, not HDF5's 64 (~2 kB each): our datasets are one chunk
    // or a few, and the default nodes were a tenth of a packing. (The 1.10 format's single-chunk
    // index would do it too, but 1.10.8's H5Fget_file_image leaves its superblock's checksum stale.)
    H5Pset_istore_k(fcpl.get(), 1);
    H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    H5Pset_attr_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    hid_t f = H5Fcreate(unique_name("out").c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
    if (f < 0) internal_error("cannot create an in-memory HDF5 file");
    file_ = Handle(f, H5Fclose);
}

void H5Out::group(const std::string& path) {
    if (path_exists(file_.get(), path)) return;
    group(parent_of(path));
    Handle gcpl = group_creation_properties();
    hid_t g = H5Gcreate2(file_.get(), path.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT);
    if (g < 0) internal_error("cannot create HDF5 group " + path);
    H5Gclose(g);
}

void H5Out::write_raw(const std::string& path, hid_t file_type, hid_t mem_type, const void* data,
                      const std::vector<hsize_t>& dims, const std::string& unit) {
    group(parent_of(path));
    if (path_exists(file_.get(), path)) H5Ldelete(file_.get(), path.c_str(), H5P_DEFAULT);
    Handle space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose);
    bool empty = false;
    hsize_t elements = 1;
    for (auto d : dims) empty |= d == 0, elements *= d;
    // Datasets of a thousand values and more are stored shuffled and deflated (lossless; a study's
    // packings are kept in the repository, and observables and near-zero velocities shrink
    // several-fold), in chunks of whole rows of at most 2^20 values.
    Handle dcpl = property(H5P_DATASET_CREATE);
    if (!empty && elements >= 1024 && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
        std::vector<hsize_t> chunk = dims;
        const hsize_t row = elements / dims[0];
        chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], (hsize_t(1) << 20) / row));
        H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data());
        H5Pset_shuffle(dcpl.get());
        H5Pset_deflate(dcpl.get(), 4);
    }
    Handle ds(H5Dcreate2(file_.get(), path.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) internal_error("cannot create HDF5 dataset " + path);
    if (!empty && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
        internal_error("cannot write HDF5 dataset " + path);
    ds.reset();
    if (!unit.empty()) attr(path, "unit", unit);
}

void H5Out::write(const std::string& path, const std::vector<double>& v, const std::string& unit) {
    write_raw(path, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), {v.size()}, unit);
}
void H5Out::write_single(const std::string& path, const std::vector<double>& v, const std::string& unit) {
    std::vector<float> single(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
        if (std::isfinite(v[i]) && std::fabs(v[i]) > std::numeric_limits<float>::max())
            data_error(path, format_double(v[i]) + " is beyond single precision's range (write it in double precision)");
        single[i] = static_cast<float>(v[i]);
    }
    write_raw(path, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, single.data(), {v.size()}, unit);
}
void H5Out::write(const std::string& path, const std::vector<std::int64_t>& v, const std::string& unit) {
    write_raw(path, H5T_STD_I64LE, H5T_NATIVE_INT64, v.data(), {v.size()}, unit);
}
void H5Out::write(const std::string& path, const std::vector<std::int32_t>& v, const std::string& unit) {
    write_raw(path, H5T_STD_I32LE, H5T_NATIVE_INT32, v.data(), {v.size()}, unit);
}
void H5Out::write(const std::string& path, const std::vector<Vec3>& v, const std::string& unit) {
    std::vector<double> flat(3 * v.size());
    for (size_t i = 0; i < v.size(); ++i) for (int k = 0; k < 3; ++k) flat[3 * i + k] = v[i][k];
    write_table(path, flat, 3, unit);
}
void H5Out::write_table(const std::string& path, const std::vector<double>& v, size_t cols, const std::string& unit) {
    write_raw(path, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), {v.size() / cols, cols}, unit);
}
void H5Out::write_table(const std::string& path, const std::vector<std::int64_t>& v, size_t cols, const std::string& unit) {
    write_raw(path, H5T_STD_I64LE, H5T_NATIVE_INT64, v.data(), {v.size() / cols, cols}, unit);
}
void H5Out::write_table(const std::string& path, const std::vector<std::int32_t>& v, size_t cols, const std::string& unit) {
    write_raw(path, H5T_STD_I32LE, H5T_NATIVE_INT32, v.data(), {v.size() / cols, cols}, unit);
}

void H5Out::attr(const std::string& object, const std::string& name, double value) {
    Handle o = open_object(file_.get(), object, "output");
    delete_attr_if_present(o.get(), name);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(o.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value);
}
void H5Out::attr(const std::string& object, const std::string& name, std::int64_t value) {
    Handle o = open_object(file_.get(), object, "output");
    delete_attr_if_present(o.get(), name);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(o.get(), name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    H5Awrite(a.get(), H5T_NATIVE_INT64, &value);
}
void H5Out::attr(const std::string& object, const std::string& name, const std::string& value) {
    Handle o = open_object(file_.get(), object, "output");
    delete_attr_if_present(o.get(), name);
    Handle type = string_type(value.size());
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(o.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    std::string buf = value;
    buf.resize(std::max<size_t>(1, value.size()), '\0');
    H5Awrite(a.get(), type.get(), buf.data());
}
void H5Out::attr(const std::string& object, const std::string& name, const std::vector<std::string>& value) {
    Handle o = open_object(file_.get(), object, "output");
    delete_attr_if_present(o.get(), name);
    size_t width = 1;
    for (auto& s : value) width = std::max(width, s.size() + 1);
    Handle type = string_type(width);
    const hsize_t n = value.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    Handle a(H5Acreate2(o.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    std::string buf(width * n, '\0');
    for (size_t i = 0; i < n; ++i) std::memcpy(&buf[i * width], value[i].data(), value[i].size());
    H5Awrite(a.get(), type.get(), buf.data());
}
void H5Out::attr(const std::string& object, const std::string& name, const std::vector<std::int64_t>& value) {
    Handle o = open_object(file_.get(), object, "output");
    delete_attr_if_present(o.get(), name);
    const hsize_t n = value.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    Handle a(H5Acreate2(o.get(), name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    H5Awrite(a.get(), H5T_NATIVE_INT64, value.data());
}

std::string H5Out::image() {
    H5Fflush(file_.get(), H5F_SCOPE_GLOBAL);
    const ssize_t n = H5Fget_file_image(file_.get(), nullptr, 0);
    if (n < 0) internal_error("cannot take the HDF5 file image");
    std::string bytes(size_t(n), '\0');
    H5Fget_file_image(file_.get(), bytes.data(), size_t(n));
    return bytes;
}

void H5Out::commit(const std::string& target) { write_output(target, image()); }

// ---------------------------------------------------------------------------------------------
H5In H5In::open(const std::string& path) {
    return from_image(read_input(path), path == "-" ? std::string("stdin") : path);
}

H5In H5In::from_image(const std::string& bytes, const std::string& name) {
    silence_hdf5_errors();
    H5In in;
    in.name_ = name;
    if (bytes.empty()) data_error(name, "empty file, expected HDF5");
    if (!has_hdf5_signature(bytes)) data_error(name, "not an HDF5 file");
    in.image_ = bytes;
    in.sha256_ = sha256_hex(bytes);
    Handle fapl = property(H5P_FILE_ACCESS);
    H5Pset_fapl_core(fapl.get(), 1 << 20, 0);
    H5Pset_file_image(fapl.get(), in.image_.data(), in.image_.size());
    hid_t f = H5Fopen(unique_name("in").c_str(), H5F_ACC_RDONLY, fapl.get());
    if (f < 0) data_error(name, "corrupt or unreadable HDF5 file");
    in.file_ = Handle(f, H5Fclose);
    return in;
}

bool H5In::exists(const std::string& path) const { return path_exists(file_.get(), path); }

std::vector<hsize_t> H5In::shape(const std::string& path) const {
    if (!exists(path)) data_error(where(path), "required dataset is missing");
    Handle ds(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) data_error(where(path), "is not a dataset");
    Handle space(H5Dget_space(ds.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::vector<hsize_t> dims(size_t(std::max(rank, 0)));
    if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    return dims;
}

std::vector<hsize_t> H5In::checked_shape(const std::string& path, const std::vector<long>& expected) const {
    const auto dims = shape(path);
    bool ok = dims.size() == expected.size();
    for (size_t i = 0; ok && i < dims.size(); ++i) ok = expected[i] < 0 || hsize_t(expected[i]) == dims[i];
    if (!ok) data_error(where(path), "expected shape " + expected_text(expected) + ", found " + dims_text(dims));
    return dims;
}

std::vector<double> H5In::read_doubles(const std::string& path, const std::vector<long>& expected) const {
    const auto dims = checked_shape(path, expected);
    Handle ds(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
    Handle type(H5Dget_type(ds.get()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls != H5T_FLOAT)
        data_error(where(path), "expected floating-point values, found " + std::string(cls == H5T_INTEGER ? "integers" : "another type"));
    size_t n = 1;
    for (auto d : dims) n *= d;
    std::vector<double> out(n);
    if (n && H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
        data_error(where(path), "cannot read values");
    return out;
}

std::vector<std::int64_t> H5In::read_ints(const std::string& path, const std::vector<long>& expected) const {
    const auto dims = checked_shape(path, expected);
    Handle ds(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
    Handle type(H5Dget_type(ds.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_INTEGER) data_error(where(path), "expected integers, found another type");
    size_t n = 1;
    for (auto d : dims) n *= d;
    std::vector<std::int64_t> out(n);
    if (n && H5Dread(ds.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
        data_error(where(path), "cannot read values");
    return out;
}

std::vector<Vec3> H5In::read_vec3(const std::string& path, long expected_rows) const {
    const auto flat = read_doubles(path, {expected_rows, 3});
    std::vector<Vec3> v(flat.size() / 3);
    for (size_t i = 0; i < v.size(); ++i) v[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
    return v;
}

std::optional<double> H5In::attr_double(const std::string& object, const std::string& name) const {
    if (!exists(object)) return std::nullopt;
    Handle o = open_object(file_.get(), object, name_);
    if (H5Aexists(o.get(), name.c_str()) <= 0) return std::nullopt;
    Handle a(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
    Handle type(H5Aget_type(a.get()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) return std::nullopt;
    double v = NAN;
    H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v);
    return v;
}

std::vector<std::string> H5In::attr_strings(const std::string& object, const std::string& name) const {
    std::vector<std::string> out;
    if (!exists(object)) return out;
    Handle o = open_object(file_.get(), object, name_);
    if (H5Aexists(o.get(), name.c_str()) <= 0) return out;
    Handle a(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
    Handle type(H5Aget_type(a.get()), H5Tclose);
    Handle space(H5Aget_space(a.get()), H5Sclose);
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls == H5T_STRING) {
        if (H5Tis_variable_str(type.get()) > 0) {
            std::vector<char*> ptrs(size_t(n), nullptr);
            Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
            H5Tset_size(mem.get(), H5T_VARIABLE);
            H5Aread(a.get(), mem.get(), ptrs.data());
            for (auto* p : ptrs) out.emplace_back(p ? p : "");
            H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, ptrs.data());
        } else {
            const size_t width = H5Tget_size(type.get());
            std::string buf(width * size_t(n), '\0');
            H5Aread(a.get(), type.get(), buf.data());
            for (hssize_t i = 0; i < n; ++i) {
                std::string s = buf.substr(size_t(i) * width, width);
                s.resize(std::strlen(s.c_str()));
                out.push_back(s);
            }
        }
    } else if (cls == H5T_FLOAT || cls == H5T_INTEGER) {
        std::vector<double> v(static_cast<size_t>(n));
        H5Aread(a.get(), H5T_NATIVE_DOUBLE, v.data());
        for (double x : v) {
            std::ostringstream s;
            s.precision(17);
            s << x;
            out.push_back(s.str());
        }
    }
    return out;
}

std::optional<std::string> H5In::attr_string(const std::string& object, const std::string& name) const {
    auto v = attr_strings(object, name);
    if (v.size() != 1) return std::nullopt;
    return v[0];
}

namespace {
// Names by index (creation order where tracked, else alphabetical) from H5Aget_name_by_idx or
// H5Lget_name_by_idx, which share one signature.
template <class NameByIndex>
std::vector<std::string> names_by_index(hid_t file, const std::string& object, NameByIndex name_by_idx) {
    std::vector<std::string> names;
    for (H5_index_t index : {H5_INDEX_CRT_ORDER, H5_INDEX_NAME}) {
        names.clear();
        for (hsize_t i = 0;; ++i) {
            char buf[1024];
            if (name_by_idx(file, object.c_str(), index, H5_ITER_INC, i, buf, sizeof buf, H5P_DEFAULT) < 0) break;
            names.emplace_back(buf);
        }
        if (!names.empty()) break;
    }
    return names;
}
}  // namespace

std::vector<std::string> H5In::attr_names(const std::string& object) const {
    if (!exists(object)) return {};
    return names_by_index(file_.get(), object, H5Aget_name_by_idx);
}

std::vector<std::string> H5In::children(const std::string& group) const {
    if (!exists(group)) return {};
    return names_by_index(file_.get(), group, H5Lget_name_by_idx);
}

}  // namespace sizetopo::io
