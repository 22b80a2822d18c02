// Locations to CSV: the header "t,x,y,z,error" (then label and cluster_size when asked for),
// then one location per line (shortest round-trip numbers; the integer columns as integers).
#include <vector>

#include "peptkit/core/csv_table_output.hpp"
#include "peptkit/core/location_formats.hpp"

namespace peptkit::core {

namespace {

class CsvLocationWriter final : public LocationWriter {
  public:
    CsvLocationWriter(const std::string& path, const std::string& provenance,
                      const LocationColumns& columns)
        : columns_(columns), out_(path, columns.names(), provenance) {}
    void write(const LocationBlock& l) override {
        std::vector<CsvColumn> columns{l.t.data(), l.x.data(), l.y.data(), l.z.data(),
                                       l.error.data()};
        // Whole numbers as exact decimals (a label of 100000 is not written "1e+05").
        if (columns_.label) columns.emplace_back(l.label.data());
        if (columns_.cluster_size) columns.emplace_back(l.cluster_size.data());
        out_.write_rows(columns, l.size());
    }
    void commit() override { out_.commit(); }

  private:
    LocationColumns columns_;
    CsvTableOutput out_;
};

}  // namespace

std::unique_ptr<LocationWriter> open_csv_location_writer(const std::string& path,
                                                         const std::string& provenance,
                                                         const LocationColumns& columns) {
    return std::make_unique<CsvLocationWriter>(path, provenance, columns);
}

}  // namespace peptkit::core
