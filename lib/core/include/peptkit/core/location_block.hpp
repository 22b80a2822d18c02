// Tracer locations in structure-of-arrays form: the output of pept-locate and the input of
// pept-fields.
//
// Columns t (ms: the mean time of the LORs used), x, y, z (mm: the located point) and error
// (mm: the RMS distance of the LORs kept from the point, the Birmingham method's spatial error;
// for PEPT-ML, the spread of the cluster), and two integer columns that only some files carry:
// label (the tracer a location belongs to, 0, 1, ...; -1 for none; 0 in unlabelled files) and
// cluster_size (PEPT-ML: the cutpoints of the cluster; 0 when unknown).
// Files: CSV with a header "t,x,y,z,error[,label][,cluster_size]", or HDF5 /locations (N, >= 5)
// with a `columns` attribute (docs/formats.md; location_reader.hpp, location_writer.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace peptkit::core {

// One location: what locating one sample gives.
struct Location {
    double t = 0.0;
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    double error = 0.0;
    std::size_t used = 0;  // LORs kept in the final pass (not written to files)
    std::int32_t label = 0;
    std::int32_t cluster_size = 0;
};

class LocationBlock {
  public:
    static constexpr std::size_t columns_count = 5;
    std::vector<double> t, x, y, z, error;
    std::vector<std::int32_t> label, cluster_size;

    std::size_t size() const { return t.size(); }
    bool empty() const { return t.empty(); }
    void clear();
    void reserve(std::size_t n);
    void resize(std::size_t n);
    void push_back(const Location& l) {
        push_back(l.t, l.x, l.y, l.z, l.error, l.label, l.cluster_size);
    }
    void push_back(double t_, double x_, double y_, double z_, double error_,
                   std::int32_t label_ = 0, std::int32_t cluster_size_ = 0);
    // Location i (`used` is not stored: 0).
    Location at(std::size_t i) const {
        return {t[i], x[i], y[i], z[i], error[i], 0, label[i], cluster_size[i]};
    }
    void append(const LocationBlock& other);
    // The floating-point columns in file order t, x, y, z, error.
    std::array<std::vector<double>*, columns_count> columns();
    std::array<const std::vector<double>*, columns_count> columns() const;
};

}  // namespace peptkit::core
