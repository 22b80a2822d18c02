// LORs to HDF5: the /lors table (Hdf5LorTable) in an atomic output file.
#include "peptkit/core/hdf5_output.hpp"
#include "peptkit/core/lor_writer.hpp"

namespace peptkit::core {

Hdf5LorTable::Hdf5LorTable(h5::File& file, const std::string& provenance)
    : table_(h5::Dataset::create_rows<double>(file, "/lors", {7}, 8192)) {
    table_.set_attribute("columns", "t,x1,y1,z1,x2,y2,z2");
    table_.set_attribute("units", "ms,mm,mm,mm,mm,mm,mm");
    if (!provenance.empty()) table_.set_attribute("provenance", provenance);
}

void Hdf5LorTable::write(const LorView& lors) {
    rows_.resize(lors.size * 7);
    const double* cols[7] = {lors.t, lors.x1, lors.y1, lors.z1, lors.x2, lors.y2, lors.z2};
    for (std::size_t k = 0; k < 7; ++k) {
        const double* c = cols[k];
        for (std::size_t i = 0; i < lors.size; ++i) rows_[i * 7 + k] = c[i];
    }
    table_.append(rows_);
}

namespace {

class Hdf5LorWriter final : public LorWriter {
  public:
    Hdf5LorWriter(const std::string& path, const std::string& provenance)
        : out_(path), table_(out_.file(), provenance) {}
    void write(const LorView& lors) override { table_.write(lors); }
    void commit() override {
        table_.close();
        out_.commit();
    }

  private:
    Hdf5Output out_;
    Hdf5LorTable table_;
};

}  // namespace

std::unique_ptr<LorWriter> make_hdf5_lor_writer(const std::string& path,
                                                const std::string& provenance) {
    return std::make_unique<Hdf5LorWriter>(path, provenance);
}

}  // namespace peptkit::core
