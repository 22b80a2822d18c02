// Locations to HDF5: /locations, float64 (N, 5) (7 with label and cluster_size), chunked and
// extendible, with `columns` and `units` attributes.
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5_output.hpp"
#include "peptkit/core/location_formats.hpp"

namespace peptkit::core {

namespace {

class Hdf5LocationWriter final : public LocationWriter {
  public:
    Hdf5LocationWriter(const std::string& path, const std::string& provenance,
                       const LocationColumns& columns)
        : columns_(columns),
          width_(columns.count()),
          out_(path),
          table_(h5::Dataset::create_rows<double>(out_.file(), "/locations", {width_}, 1024)) {
        std::string units = "ms,mm,mm,mm,mm";
        if (columns.label) units += ",1";
        if (columns.cluster_size) units += ",1";
        table_.set_attribute("columns", columns.names());
        table_.set_attribute("units", units);
        if (!provenance.empty()) table_.set_attribute("provenance", provenance);
    }
    void write(const LocationBlock& l) override {
        rows_.resize(l.size() * width_);
        for (std::size_t i = 0; i < l.size(); ++i) {
            double* r = &rows_[i * width_];
            r[0] = l.t[i], r[1] = l.x[i], r[2] = l.y[i], r[3] = l.z[i], r[4] = l.error[i];
            std::size_t k = 5;
            if (columns_.label) r[k++] = l.label[i];
            if (columns_.cluster_size) r[k++] = l.cluster_size[i];
        }
        table_.append(rows_);
    }
    void commit() override {
        table_.close();
        out_.commit();
    }

  private:
    LocationColumns columns_;
    hsize_t width_;
    Hdf5Output out_;
    h5::Dataset table_;
    std::vector<double> rows_;
};

}  // namespace

std::unique_ptr<LocationWriter> open_hdf5_location_writer(const std::string& path,
                                                          const std::string& provenance,
                                                          const LocationColumns& columns) {
    return std::make_unique<Hdf5LocationWriter>(path, provenance, columns);
}

}  // namespace peptkit::core
