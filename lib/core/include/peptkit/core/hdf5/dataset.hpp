// A typed HDF5 dataset: created whole or as a table that grows by rows, read by rows.
//
// A table is chunked and extendible along its first dimension: shape (rows, row_shape...),
// created with no rows and appended to (the layout of /lors, /locations, /truth and the H5MD
// time series). Reads take whole rows [first, first + count) in row-major order, converted by
// HDF5 to the element type asked for. Every call is checked: a failure while writing throws
// OutputError naming the file, the dataset and the rows (with HDF5's cause, such as a full
// disk), while reading InputError the same way.
#pragma once

#include <algorithm>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "peptkit/core/hdf5/file.hpp"

namespace peptkit::core::h5 {

class Dataset : public Object {
  public:
    Dataset() = default;

    // A table of T with rows of shape `row_shape` (empty: scalars), chunks of `chunk_rows` rows.
    template <Element T>
    static Dataset create_rows(File& file, const std::string& path,
                               const std::vector<hsize_t>& row_shape, hsize_t chunk_rows) {
        return create(file, path, TypeOf<T>::file(), row_shape, chunk_rows);
    }
    // A dataset of fixed `shape` holding `data` (row-major; data.size() = product of shape).
    template <Element T>
    static Dataset write(File& file, const std::string& path, const std::vector<hsize_t>& shape,
                         std::span<const T> data) {
        Dataset d = create_fixed(file, path, TypeOf<T>::file(), shape, data.size());
        d.write_all(data.data(), TypeOf<T>::memory());
        return d;
    }
    template <Element T>
    static Dataset write(File& file, const std::string& path, const std::vector<hsize_t>& shape,
                         const std::vector<T>& data) {
        return write(file, path, shape, std::span<const T>(data));
    }
    // A 1-D dataset of variable-length UTF-8 strings.
    static Dataset write_strings(File& file, const std::string& path,
                                 const std::vector<std::string>& values);
    // The strings of a 1-D string dataset (fixed or variable length).
    std::vector<std::string> read_strings() const;
    // Opens an existing dataset; throws InputError if there is none at `path`.
    static Dataset open(const File& file, const std::string& path);

    const std::vector<hsize_t>& shape() const { return shape_; }
    int rank() const { return static_cast<int>(shape_.size()); }
    hsize_t rows() const { return shape_.empty() ? 1 : shape_[0]; }
    // Elements in one row (1 for a 1-D dataset).
    hsize_t row_size() const {
        return std::accumulate(shape_.begin() + (shape_.empty() ? 0 : 1), shape_.end(), hsize_t{1},
                               std::multiplies<>());
    }
    // The class of the stored type (H5T_FLOAT, H5T_INTEGER, ...).
    H5T_class_t type_class() const;
    // The name of a filter in the dataset's pipeline that this HDF5 library cannot apply
    // (e.g. "lzf"), or empty if every filter is available.
    std::string missing_filter() const;
    // The shape as text: "(2 x 6)".
    std::string shape_text() const;
    // The declared shape against the file before anything is allocated for it
    // (resource_limits.hpp): its values, of the stored type's size each, must fit in the
    // file's bytes (a compressed dataset's in 1032 times them, deflate's largest ratio), and
    // `memory_rows` rows of `memory_bytes` a value in the memory budget. Throws InputError
    // naming the file, the dataset and the sizes.
    void check_declared_size(hsize_t memory_rows, std::size_t memory_bytes) const;

    // Appends whole rows (values.size() a multiple of row_size()) to a table.
    template <Element T>
    void append(std::span<const T> values) {
        append_raw(values.data(), values.size(), TypeOf<T>::memory());
    }
    template <Element T>
    void append(const std::vector<T>& values) {
        append(std::span<const T>(values));
    }
    // Reads rows [first, first + count) into out (count * row_size() elements, row-major).
    template <Element T>
    void read_rows(hsize_t first, hsize_t count, T* out) const {
        read_raw(first, count, out, TypeOf<T>::memory());
    }
    template <Element T>
    std::vector<T> read_all() const {
        check_declared_size(rows(), sizeof(T));
        std::vector<T> out(rows() * row_size());
        if (!out.empty()) read_rows(0, rows(), out.data());
        return out;
    }

  private:
    using Object::Object;
    static Dataset create(File& file, const std::string& path, hid_t file_type,
                          const std::vector<hsize_t>& row_shape, hsize_t chunk_rows);
    static Dataset create_fixed(File& file, const std::string& path, hid_t file_type,
                                const std::vector<hsize_t>& shape, std::size_t elements);
    void write_all(const void* data, hid_t mem_type);
    void append_raw(const void* data, std::size_t elements, hid_t mem_type);
    void read_raw(hsize_t first, hsize_t count, void* out, hid_t mem_type) const;
    std::string rows_text(hsize_t first, hsize_t count) const;
    // The dataspaces of rows [first, first + count): in the file, and in memory (contiguous).
    struct RowSelection {
        Handle file, memory;
        bool ok = false;
    };
    RowSelection select_rows(hsize_t first, hsize_t count) const;

    std::vector<hsize_t> shape_;
};

}  // namespace peptkit::core::h5
