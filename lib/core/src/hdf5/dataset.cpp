#include "peptkit/core/hdf5/dataset.hpp"

#include <cstring>
#include <limits>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/resource_limits.hpp"

namespace peptkit::core::h5 {

namespace {

std::vector<hsize_t> extent(hid_t dataset) {
    Handle space(H5Dget_space(dataset), H5Sclose);
    const int rank = space.valid() ? H5Sget_simple_extent_ndims(space) : -1;
    std::vector<hsize_t> dims(rank > 0 ? static_cast<std::size_t>(rank) : 0);
    if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    return dims;
}

Handle link_properties() {
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(lcpl, 1);
    return lcpl;
}

}  // namespace

Dataset Dataset::create(File& file, const std::string& path, hid_t file_type,
                        const std::vector<hsize_t>& row_shape, hsize_t chunk_rows) {
    std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{std::max<hsize_t>(chunk_rows, 1)};
    for (hsize_t d : row_shape) {
        dims.push_back(d);
        maxdims.push_back(d);
        chunk.push_back(d);
    }
    const int rank = static_cast<int>(dims.size());
    Handle space(H5Screate_simple(rank, dims.data(), maxdims.data()), H5Sclose);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    Handle lcpl = link_properties();
    Dataset d(Handle(), file.file_name(), path, true);
    if (!space.valid() || H5Pset_chunk(dcpl, rank, chunk.data()) < 0) {
        d.fail("cannot lay out a dataset of this shape");
    }
    d.handle_ =
        Handle(H5Dcreate2(file, path.c_str(), file_type, space, lcpl, dcpl, H5P_DEFAULT), H5Dclose);
    if (!d.valid()) d.fail("cannot create the dataset");
    d.shape_ = dims;
    return d;
}

Dataset Dataset::create_fixed(File& file, const std::string& path, hid_t file_type,
                              const std::vector<hsize_t>& shape, std::size_t elements) {
    Dataset d(Handle(), file.file_name(), path, true);
    d.shape_ = shape;
    if (d.rows() * d.row_size() != elements) {
        throw ParameterError(path + ": " + std::to_string(elements) +
                             " values do not fill the shape " + d.shape_text());
    }
    Handle space(shape.empty()
                     ? H5Screate(H5S_SCALAR)
                     : H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr),
                 H5Sclose);
    Handle lcpl = link_properties();
    d.handle_ = Handle(
        H5Dcreate2(file, path.c_str(), file_type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    if (!d.valid()) d.fail("cannot create the dataset");
    return d;
}

Dataset Dataset::write_strings(File& file, const std::string& path,
                               const std::vector<std::string>& values) {
    Dataset d(Handle(), file.file_name(), path, true);
    d.shape_ = {values.size()};
    Handle type = utf8_string_type();
    Handle space(H5Screate_simple(1, d.shape_.data(), nullptr), H5Sclose);
    Handle lcpl = link_properties();
    if (!type.valid() || !space.valid()) d.fail("cannot make a string dataset");
    d.handle_ = Handle(H5Dcreate2(file, path.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT),
                       H5Dclose);
    if (!d.valid()) d.fail("cannot create the dataset");
    std::vector<const char*> texts;
    for (const auto& v : values) texts.push_back(v.c_str());
    if (!texts.empty() && H5Dwrite(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()) < 0) {
        d.fail("cannot write the dataset");
    }
    return d;
}

std::vector<std::string> Dataset::read_strings() const {
    Handle type(H5Dget_type(id()), H5Tclose);
    if (rank() != 1 || !type.valid() || H5Tget_class(type) != H5T_STRING) {
        fail("expected a 1-D dataset of strings, found " + shape_text());
    }
    const std::size_t n = shape_[0];
    std::vector<std::string> out(n);
    if (n == 0) return out;
    if (H5Tis_variable_str(type) > 0) {
        Handle mem = utf8_string_type();
        std::vector<char*> texts(n, nullptr);
        if (H5Dread(id(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()) < 0) {
            fail("cannot read the strings");
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (texts[i] != nullptr) out[i] = texts[i];
        }
        Handle space(H5Dget_space(id()), H5Sclose);
        H5Dvlen_reclaim(mem, space, H5P_DEFAULT, texts.data());
        return out;
    }
    const std::size_t size = H5Tget_size(type);
    std::vector<char> buffer(n * size);
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem, size);
    if (H5Dread(id(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0) {
        fail("cannot read the strings");
    }
    for (std::size_t i = 0; i < n; ++i) {
        const char* s = buffer.data() + i * size;
        out[i].assign(s, strnlen(s, size));
    }
    return out;
}

void Dataset::write_all(const void* data, hid_t mem_type) {
    if (rows() * row_size() == 0) return;
    if (H5Dwrite(id(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
        fail("cannot write the dataset");
    }
}

Dataset Dataset::open(const File& file, const std::string& path) {
    if (!file.has(path)) throw InputError::in_file(file.file_name(), "no dataset '" + path + "'");
    Handle h(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!h.valid()) {
        H5Eclear2(H5E_DEFAULT);
        throw InputError::in_file(file.file_name(), "'" + path + "' is not a dataset");
    }
    Dataset d(std::move(h), file.file_name(), path, false);
    d.shape_ = extent(d.id());
    return d;
}

H5T_class_t Dataset::type_class() const {
    Handle type(H5Dget_type(id()), H5Tclose);
    return type.valid() ? H5Tget_class(type) : H5T_NO_CLASS;
}

std::string Dataset::missing_filter() const {
    Handle dcpl(H5Dget_create_plist(id()), H5Pclose);
    const int n = dcpl.valid() ? H5Pget_nfilters(dcpl) : 0;
    for (int i = 0; i < n; ++i) {
        unsigned flags = 0, config = 0;
        std::size_t nvalues = 0;
        char name[64] = {};
        const H5Z_filter_t f = H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &nvalues,
                                              nullptr, sizeof name, name, &config);
        if (f < 0) continue;
        if (H5Zfilter_avail(f) <= 0) {
            H5Eclear2(H5E_DEFAULT);
            const std::string shown = name[0] != '\0' ? name : "filter " + std::to_string(f);
            return shown + " (HDF5 filter " + std::to_string(f) + ")";
        }
    }
    return {};
}

void Dataset::check_declared_size(hsize_t memory_rows, std::size_t memory_bytes) const {
    // Counts in double: a crafted shape's product may not fit in 64 bits.
    double values = 1.0;
    for (hsize_t d : shape_) values *= static_cast<double>(d);
    const double max_count = static_cast<double>(std::numeric_limits<std::uint64_t>::max());
    const std::uint64_t count = values >= max_count ? std::numeric_limits<std::uint64_t>::max()
                                                    : static_cast<std::uint64_t>(values);
    Handle type(H5Dget_type(id()), H5Tclose);
    const std::size_t stored = type.valid() ? H5Tget_size(type) : 1;
    std::uint64_t file_bytes = unknown_size;
    hsize_t size = 0;
    if (const hid_t f = H5Iget_file_id(id()); f >= 0) {
        // Only a file opened to be read is held to its size: one open for writing (a run
        // reading back its own output for a checkpoint) has data in HDF5's cache that is not
        // on the disk yet, and its size on the disk is less than its datasets declare.
        unsigned intent = 0;
        if (H5Fget_intent(f, &intent) >= 0 && (intent & H5F_ACC_RDWR) == 0 &&
            H5Fget_filesize(f, &size) >= 0)
            file_bytes = size;
        H5Fclose(f);
    }
    Handle dcpl(H5Dget_create_plist(id()), H5Pclose);
    if (file_bytes != unknown_size && dcpl.valid() && H5Pget_nfilters(dcpl) > 0) {
        file_bytes = file_bytes > unknown_size / 1032 ? unknown_size : file_bytes * 1032;
    }
    H5Eclear2(H5E_DEFAULT);
    const CountSource source{file_name(), path() + " " + shape_text(), "values"};
    checked_count(source, count, stored, file_bytes, 0);
    const double row = values / std::max(1.0, static_cast<double>(rows()));
    const double in_memory = row * static_cast<double>(memory_rows);
    checked_count({file_name(), path() + " " + shape_text(), "values"},
                  in_memory >= max_count ? std::numeric_limits<std::uint64_t>::max()
                                         : static_cast<std::uint64_t>(in_memory),
                  0, unknown_size, memory_bytes);
}

std::string Dataset::shape_text() const {
    std::string s;
    for (hsize_t d : shape_) s += (s.empty() ? "" : " x ") + std::to_string(d);
    return "(" + s + ")";
}

std::string Dataset::rows_text(hsize_t first, hsize_t count) const {
    return count == 1
               ? "row " + std::to_string(first)
               : "rows " + std::to_string(first) + " to " + std::to_string(first + count - 1);
}

Dataset::RowSelection Dataset::select_rows(hsize_t first, hsize_t count) const {
    std::vector<hsize_t> start(shape_.size(), 0), counts = shape_;
    start[0] = first;
    counts[0] = count;
    RowSelection s;
    s.file = Handle(H5Dget_space(id()), H5Sclose);
    s.memory = Handle(H5Screate_simple(rank(), counts.data(), nullptr), H5Sclose);
    s.ok = s.file.valid() && s.memory.valid() &&
           H5Sselect_hyperslab(s.file, H5S_SELECT_SET, start.data(), nullptr, counts.data(),
                               nullptr) >= 0;
    return s;
}

void Dataset::append_raw(const void* data, std::size_t elements, hid_t mem_type) {
    const hsize_t per_row = row_size();
    if (shape_.empty() || elements % per_row != 0) {
        throw ParameterError(path() + ": " + std::to_string(elements) +
                             " values are not whole rows of " + std::to_string(per_row));
    }
    const hsize_t n = elements / per_row;
    if (n == 0) return;
    const hsize_t first = shape_[0];
    std::vector<hsize_t> grown = shape_;
    grown[0] += n;
    if (H5Dset_extent(id(), grown.data()) < 0)
        fail("cannot grow to " + std::to_string(grown[0]) + " rows");
    shape_ = grown;
    const RowSelection s = select_rows(first, n);
    if (!s.ok || H5Dwrite(id(), mem_type, s.memory, s.file, H5P_DEFAULT, data) < 0) {
        fail("cannot write " + rows_text(first, n));
    }
}

void Dataset::read_raw(hsize_t first, hsize_t count, void* out, hid_t mem_type) const {
    if (count == 0) return;
    if (first + count > rows() || first + count < first) {
        throw ParameterError(path() + ": " + rows_text(first, count) + " beyond its " +
                             std::to_string(rows()) + " rows");
    }
    if (shape_.empty()) {
        if (H5Dread(id(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) fail("cannot read");
        return;
    }
    const RowSelection s = select_rows(first, count);
    if (!s.ok || H5Dread(id(), mem_type, s.memory, s.file, H5P_DEFAULT, out) < 0) {
        const std::string filter = missing_filter();
        if (!filter.empty()) {
            throw InputError::in_file(file_name(), path() + ": compressed with " + filter +
                                                       ", which this HDF5 library cannot read");
        }
        fail(rows_text(first, count) + ": cannot read (corrupt file?)");
    }
}

}  // namespace peptkit::core::h5
