// HDF5 files written in place on disk, row by row (trajectories): datasets that grow along their
// first axis, written one row at a time and flushed, so memory does not grow with the rows.
#pragma once
#include <hdf5.h>
#include <cstdint>
#include <string>
#include <vector>

#include "io/h5.hpp"

namespace sizetopo::io {

/// An on-disk HDF5 file open for writing. Everything H5Out does (groups, attributes, small
/// datasets, parameters, provenance) works on it; atomicity is the caller's (write a temporary,
/// rename it). commit()/image() of H5Out are not meant for it.
class H5Stream : public H5Out {
public:
    /// Creates (truncates) `path`. I/O error naming it when that fails.
    static H5Stream create(const std::string& path);
    /// Opens an existing file read-write. Bad-data error naming it when it is not HDF5 or is damaged.
    static H5Stream open(const std::string& path);

    /// A dataset of shape [0][row_dims...] growing along the first axis, chunked as
    /// [1][row_chunk...] (so rows written only in part never allocate their empty chunks), with
    /// `fill` (of `mem_type`) as the value of everything not written.
    void create_series(const std::string& path, hid_t file_type, hid_t mem_type, const std::vector<hsize_t>& row_dims,
                       const std::vector<hsize_t>& row_chunk, const void* fill, const std::string& unit = "");
    /// Writes row `row` of a series (growing it to row + 1 rows when needed): the first `leading`
    /// entries along the second axis (all of a 1-D series' row), from `data` in `mem_type`.
    void write_row(const std::string& path, hsize_t row, hid_t mem_type, const void* data, hsize_t leading);
    /// Number of rows of a series (its first dimension); bad-data error when it is missing.
    std::vector<hsize_t> shape(const std::string& path) const;
    /// Grows or shrinks a series to `rows` rows.
    void resize(const std::string& path, hsize_t rows);
    /// Reads a 1-D integer or float series whole (its rows are small: steps, times, counts).
    std::vector<std::int64_t> read_ints(const std::string& path) const;
    std::vector<double> read_doubles(const std::string& path) const;
    /// Rows [start, start + count) of a 1-D series.
    std::vector<std::int64_t> read_ints(const std::string& path, hsize_t start, hsize_t count) const;
    std::vector<double> read_doubles(const std::string& path, hsize_t start, hsize_t count) const;
    /// A hard link `link` to the existing object `existing` (H5MD shares step/time this way).
    void hard_link(const std::string& existing, const std::string& link);
    bool exists(const std::string& path) const;
    /// String attribute, or "" when absent.
    std::string attr_text(const std::string& object, const std::string& name) const;
    /// Writes buffered data and metadata to disk.
    void flush();
    /// Closes the file (idempotent); an I/O error naming it when closing fails.
    void close();
    const std::string& name() const { return name_; }

private:
    H5Stream(Handle file, std::string name) : H5Out(std::move(file)), name_(std::move(name)) {}
    std::string name_;
};

}  // namespace sizetopo::io
