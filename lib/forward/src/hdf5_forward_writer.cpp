// Synthetic LORs to HDF5: /lors as every peptkit LOR file has it (Hdf5LorTable), and the group
// /truth beside it in the same file (forward_writer.hpp).
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5_output.hpp"
#include "peptkit/core/lor_writer.hpp"
#include "peptkit/forward/forward_writer.hpp"

namespace peptkit::forward {

namespace {

class Hdf5ForwardWriter final : public ForwardWriter {
  public:
    Hdf5ForwardWriter(const std::string& path, const std::string& provenance)
        : out_(path), lors_(out_.file(), provenance) {
        core::h5::File& f = out_.file();
        {
            core::h5::Group group = f.create_group("/truth");
            group.set_attribute("kind_codes", truth_kind_codes);
            group.set_attribute("provenance", provenance);
            group.close();
        }
        kind_ = core::h5::Dataset::create_rows<std::int8_t>(f, "/truth/kind", {}, 16384);
        kind_.set_attribute("codes", truth_kind_codes);
        tracer_ = core::h5::Dataset::create_rows<std::int32_t>(f, "/truth/tracer", {}, 16384);
        tracer_.set_attribute("description", "tracer index; -1 for random coincidences");
        annihilation_ = core::h5::Dataset::create_rows<double>(f, "/truth/annihilation", {3}, 8192);
        position_ = core::h5::Dataset::create_rows<double>(f, "/truth/tracer_position", {3}, 8192);
        for (core::h5::Dataset* d : {&annihilation_, &position_}) {
            d->set_attribute("columns", "x,y,z");
            d->set_attribute("units", "mm,mm,mm");
        }
    }
    void write(const core::LorView& lors, const TruthBlock& t) override {
        lors_.write(lors);
        kind_.append(t.kind);
        tracer_.append(t.tracer);
        append_points(annihilation_, t.ax, t.ay, t.az);
        append_points(position_, t.px, t.py, t.pz);
    }
    void commit() override {
        lors_.close();
        for (core::h5::Dataset* d : {&kind_, &tracer_, &annihilation_, &position_}) d->close();
        out_.commit();
    }

  private:
    void append_points(core::h5::Dataset& d, const std::vector<double>& x,
                       const std::vector<double>& y, const std::vector<double>& z) {
        rows_.resize(3 * x.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
            rows_[3 * i] = x[i];
            rows_[3 * i + 1] = y[i];
            rows_[3 * i + 2] = z[i];
        }
        d.append(rows_);
    }

    core::Hdf5Output out_;
    core::Hdf5LorTable lors_;
    core::h5::Dataset kind_, tracer_, annihilation_, position_;
    std::vector<double> rows_;
};

}  // namespace

std::unique_ptr<ForwardWriter> open_hdf5_forward_writer(const std::string& lor_path,
                                                        const std::string& provenance) {
    return std::make_unique<Hdf5ForwardWriter>(lor_path, provenance);
}

}  // namespace peptkit::forward
