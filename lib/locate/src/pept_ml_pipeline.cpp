#include "peptkit/locate/pept_ml_pipeline.hpp"

#include <algorithm>

#include "peptkit/locate/sample_driver.hpp"

namespace peptkit::locate {

namespace {

// Keeps what it is given, in memory.
class KeepingWriter final : public core::LocationWriter {
  public:
    explicit KeepingWriter(core::LocationBlock& into) : into_(into) {}
    void write(const core::LocationBlock& l) override { into_.append(l); }
    void commit() override {}

  private:
    core::LocationBlock& into_;
};

// Removes the first n locations.
void drop_front(core::LocationBlock& l, std::size_t n) {
    auto drop = [n](auto& column) { column.erase(column.begin(), column.begin() + n); };
    drop(l.t), drop(l.x), drop(l.y), drop(l.z), drop(l.error), drop(l.label), drop(l.cluster_size);
}

// The second pass over the first pass's locations as they come, a chunk at a time: the windows
// complete so far are clustered, and the locations from the start of the next window on are kept
// for the next chunk. So only a chunk's first-pass locations (and a window) are held at once,
// and the windows are those of the whole stream's first pass.
class SecondPassWriter final : public core::LocationWriter {
  public:
    SecondPassWriter(const PeptMlOptions& resolved, core::LocationBlock& into)
        : stage_{&resolved}, into_(into) {}
    void write(const core::LocationBlock& l) override {
        pending_.append(l);
        first_pass_ += l.size();
        found_.clear();
        run_samples(stage_, LocationWindow::of(pending_), found_);
        into_.append(found_);
        const SampleSplit split = stage_.split();
        drop_front(pending_,
                   std::min(pending_.size(), sample_count(pending_.size(), split) * split.step));
    }
    void commit() override {}
    std::uint64_t first_pass() const { return first_pass_; }

  private:
    PeptMlSecondPass stage_;
    core::LocationBlock& into_;
    core::LocationBlock pending_, found_;
    std::uint64_t first_pass_ = 0;
};

}  // namespace

bool LabelSelection::keeps(std::int32_t label) const {
    return labels.empty() || std::find(labels.begin(), labels.end(), label) != labels.end();
}

PeptMlSummary pept_ml_stream(core::LorReader& reader, const PeptMlOptions& options,
                             core::LocationWriter& writer, const LabelSelection& selection,
                             const std::function<void(const LocateProgress&)>& progress,
                             const std::atomic<bool>* stop, std::size_t chunk_lors,
                             bool read_ahead) {
    PeptMlOptions o = options.resolved();
    o.validate();
    o.stop = stop;
    PeptMlSummary sum;
    core::LocationBlock located;
    const PeptMlFirstPass first_pass{&o};
    if (o.second.enabled) {
        SecondPassWriter second(o, located);
        sum.stream =
            locate_stream(reader, first_pass, second, progress, stop, chunk_lors, read_ahead);
        sum.first_pass = second.first_pass();
        sum.second_pass = located.size();
    } else {
        KeepingWriter keep(located);
        sum.stream =
            locate_stream(reader, first_pass, keep, progress, stop, chunk_lors, read_ahead);
        sum.first_pass = located.size();
    }
    sum.samples_empty = sum.stream.samples_degenerate;
    if (stop != nullptr && stop->load()) throw core::Interrupted();
    sum.tracks = separate_tracks(located, o);
    if (!selection.labels.empty()) {
        core::LocationBlock kept;
        for (std::size_t i = 0; i < located.size(); ++i) {
            if (selection.keeps(located.label[i])) kept.push_back(located.at(i));
        }
        located = std::move(kept);
    }
    writer.write(located);
    sum.locations_written = located.size();
    return sum;
}

}  // namespace peptkit::locate
