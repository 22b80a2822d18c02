// Synthetic LORs to CSV: the LOR file through the CSV LOR writer, and its truth beside it in
// LORS.truth.csv (forward_writer.hpp).
#include "peptkit/core/csv_table_output.hpp"
#include "peptkit/core/lor_formats.hpp"
#include "peptkit/forward/forward_writer.hpp"

namespace peptkit::forward {

namespace {

// The header, then the rows: a plain table that pandas.read_csv and numpy read as it is (its
// provenance is the LOR file's, LORS.provenance.txt); kind and tracer as integers.
class CsvTruthWriter {
  public:
    explicit CsvTruthWriter(const std::string& path)
        : out_(path,
               "t,kind,tracer,annihilation_x,annihilation_y,annihilation_z,tracer_x,tracer_y,"
               "tracer_z",
               "") {}
    void write(const core::LorView& lors, const TruthBlock& t) {
        const core::CsvColumn columns[9] = {lors.t,      t.kind.data(), t.tracer.data(),
                                            t.ax.data(), t.ay.data(),   t.az.data(),
                                            t.px.data(), t.py.data(),   t.pz.data()};
        out_.write_rows(columns, t.size());
    }
    void commit() { out_.commit(); }

  private:
    core::CsvTableOutput out_;
};

// The provenance of the pair of files, and what the truth file's kind column means.
std::string with_truth_codes(const std::string& provenance) {
    const bool ends = provenance.empty() || provenance.back() == '\n';
    return provenance + (ends ? "" : "\n") + "truth kind: " + truth_kind_codes +
           "; tracer -1 and NaN points for randoms\n";
}

class CsvForwardWriter final : public ForwardWriter {
  public:
    CsvForwardWriter(const std::string& path, const std::string& provenance)
        : lors_(core::make_csv_lor_writer(path, with_truth_codes(provenance))),
          truth_(truth_path_for(path)) {}
    void write(const core::LorView& lors, const TruthBlock& truth) override {
        lors_->write(lors);
        truth_.write(lors, truth);
    }
    void commit() override {
        truth_.commit();
        lors_->commit();
    }

  private:
    std::unique_ptr<core::LorWriter> lors_;
    CsvTruthWriter truth_;
};

}  // namespace

std::unique_ptr<ForwardWriter> open_csv_forward_writer(const std::string& lor_path,
                                                       const std::string& provenance) {
    return std::make_unique<CsvForwardWriter>(lor_path, provenance);
}

}  // namespace peptkit::forward
