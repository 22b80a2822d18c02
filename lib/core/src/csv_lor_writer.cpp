// LORs to CSV: the header "t,x1,y1,z1,x2,y2,z2", then one LOR per line (shortest round-trip
// numbers).
#include "peptkit/core/csv_table_output.hpp"
#include "peptkit/core/lor_writer.hpp"

namespace peptkit::core {

namespace {

class CsvLorWriter final : public LorWriter {
  public:
    CsvLorWriter(const std::string& path, const std::string& provenance)
        : out_(path, "t,x1,y1,z1,x2,y2,z2", provenance) {}
    void write(const LorView& lors) override {
        const double* columns[7] = {lors.t, lors.x1, lors.y1, lors.z1, lors.x2, lors.y2, lors.z2};
        out_.write_rows(columns, lors.size);
    }
    void commit() override { out_.commit(); }

  private:
    CsvTableOutput out_;
};

}  // namespace

std::unique_ptr<LorWriter> make_csv_lor_writer(const std::string& path,
                                               const std::string& provenance) {
    return std::make_unique<CsvLorWriter>(path, provenance);
}

}  // namespace peptkit::core
