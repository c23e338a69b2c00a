// RAII helpers over the HDF5 C API. Outputs are built in memory and written atomically (or to
// stdout); inputs are read whole (file or stdin) and opened as file images, so `-` works both ways
// and every input's SHA-256 is known.
#pragma once
#include <hdf5.h>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include "core/vec_fwd.hpp"

namespace sizetopo::io {

/// Owns an HDF5 identifier and closes it with the matching H5*close.
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer close) : id_(id), close_(close) {}
    Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
    Handle& operator=(Handle&& o) noexcept { reset(); id_ = o.id_; close_ = o.close_; o.id_ = -1; return *this; }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }
    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    void reset() { if (id_ >= 0 && close_) close_(id_); id_ = -1; }
private:
    hid_t id_ = -1;
    Closer close_ = nullptr;
};

/// Turns off HDF5's own error-stack printing (we report one clear line instead).
void silence_hdf5_errors();

/// An HDF5 file being written: lives in memory until commit().
class H5Out {
public:
    H5Out();
    hid_t id() const { return file_.get(); }
    /// Creates `path` and missing parents; returns nothing (groups are reopened by path).
    void group(const std::string& path);
    void write(const std::string& path, const std::vector<double>& v, const std::string& unit = "");
    void write(const std::string& path, const std::vector<std::int64_t>& v, const std::string& unit = "");
    /// Stores `v` as IEEE float32, each value rounded to nearest; a finite value beyond float32's
    /// range is a bad-data error (readers get doubles back either way: read_doubles converts).
    void write_single(const std::string& path, const std::vector<double>& v, const std::string& unit = "");
    void write(const std::string& path, const std::vector<std::int32_t>& v, const std::string& unit = "");
    void write(const std::string& path, const std::vector<Vec3>& v, const std::string& unit = "");
    /// A row-major [rows][cols] float64 or int table.
    void write_table(const std::string& path, const std::vector<double>& v, size_t cols, const std::string& unit = "");
    void write_table(const std::string& path, const std::vector<std::int64_t>& v, size_t cols, const std::string& unit = "");
    void write_table(const std::string& path, const std::vector<std::int32_t>& v, size_t cols, const std::string& unit = "");
    void attr(const std::string& object, const std::string& name, double value);
    void attr(const std::string& object, const std::string& name, std::int64_t value);
    void attr(const std::string& object, const std::string& name, const std::string& value);
    void attr(const std::string& object, const std::string& name, const char* value) { attr(object, name, std::string(value)); }
    void attr(const std::string& object, const std::string& name, const std::vector<std::string>& value);
    void attr(const std::string& object, const std::string& name, const std::vector<std::int64_t>& value);
    /// The file's bytes as they would be on disk.
    std::string image();
    /// Writes the file to `target` atomically, or to stdout for "-".
    void commit(const std::string& target);
protected:
    /// Adopts an open file (H5Stream: a file written in place on disk).
    explicit H5Out(Handle file) : file_(std::move(file)) {}
    void write_raw(const std::string& path, hid_t file_type, hid_t mem_type, const void* data,
                   const std::vector<hsize_t>& dims, const std::string& unit);
    Handle file_;
};

/// An HDF5 file being read (from a path or stdin), with precise error messages.
class H5In {
public:
    /// Reads `path` ("-": stdin). Missing file: I/O error; not HDF5: bad-data error.
    static H5In open(const std::string& path);
    /// Opens an in-memory image; `name` is used in messages.
    static H5In from_image(const std::string& bytes, const std::string& name);
    const std::string& name() const { return name_; }
    const std::string& sha256() const { return sha256_; }
    hid_t id() const { return file_.get(); }
    bool exists(const std::string& path) const;
    /// Dimensions of a dataset; bad-data error if missing.
    std::vector<hsize_t> shape(const std::string& path) const;
    /// Reads a float dataset. `expected` gives the required dims (-1 = any); mismatches are bad-data errors.
    std::vector<double> read_doubles(const std::string& path, const std::vector<long>& expected) const;
    std::vector<std::int64_t> read_ints(const std::string& path, const std::vector<long>& expected) const;
    /// Reads an [N][3] float dataset (N = expected_rows unless -1).
    std::vector<Vec3> read_vec3(const std::string& path, long expected_rows) const;
    std::optional<double> attr_double(const std::string& object, const std::string& name) const;
    std::optional<std::string> attr_string(const std::string& object, const std::string& name) const;
    std::vector<std::string> attr_strings(const std::string& object, const std::string& name) const;
    /// Names of attributes of `object`, in creation order when tracked.
    std::vector<std::string> attr_names(const std::string& object) const;
    /// Names of the links in a group (in creation/name order).
    std::vector<std::string> children(const std::string& group) const;
    /// "file: dataset /x" for messages.
    std::string where(const std::string& path) const { return name_ + ": " + path; }
private:
    /// The dataset's dims, or a bad-data error when they do not match `expected` (-1 = any).
    std::vector<hsize_t> checked_shape(const std::string& path, const std::vector<long>& expected) const;
    std::string name_, sha256_, image_;
    Handle file_;
};

/// SHA-256 of a byte string, as 64 lowercase hex digits.
std::string sha256_hex(const std::string& bytes);

}  // namespace sizetopo::io
