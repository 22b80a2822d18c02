// Locations to CSV: the header "t,x,y,z,error" (then label and cluster_size when asked for),
// then one location per line (shortest round-trip numbers; the integer columns as integers).
#include <algorithm>

#include "peptkit/core/csv_table_output.hpp"
#include "peptkit/core/location_formats.hpp"

namespace peptkit {

namespace {

class CsvLocationWriter final : public LocationWriter {
  public:
    CsvLocationWriter(const std::string& path, const std::string& provenance,
                      const LocationColumns& columns)
        : columns_(columns), out_(path, columns.names(), provenance) {}
    void write(const LocationBlock& l) override {
        std::vector<const double*> columns{l.t.data(), l.x.data(), l.y.data(), l.z.data(),
                                           l.error.data()};
        if (columns_.label) {
            label_.assign(l.label.begin(), l.label.end());
            columns.push_back(label_.data());
        }
        if (columns_.cluster_size) {
            size_.assign(l.cluster_size.begin(), l.cluster_size.end());
            columns.push_back(size_.data());
        }
        out_.write_rows(columns, l.size());
    }
    void commit() override { out_.commit(); }

  private:
    LocationColumns columns_;
    CsvTableOutput out_;
    std::vector<double> label_, size_;
};

}  // namespace

std::unique_ptr<LocationWriter> open_csv_location_writer(const std::string& path,
                                                         const std::string& provenance,
                                                         const LocationColumns& columns) {
    return std::make_unique<CsvLocationWriter>(path, provenance, columns);
}

}  // namespace peptkit
