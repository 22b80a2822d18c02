#include "peptkit/locate/pept_ml_pipeline.hpp"

#include <algorithm>

namespace peptkit {

namespace {

// The first pass as locate_stream's method.
class PeptMlSamples final : public SampleLocator {
  public:
    explicit PeptMlSamples(const PeptMlOptions& o) : o_(o) {}
    std::size_t sample_size() const override { return o_.sample_size; }
    std::size_t step() const override { return o_.step(); }
    std::size_t locate_samples(const LorView& lors, LocationBlock& out) override {
        const std::size_t before = out.size();
        pept_ml_first_pass(lors, o_, out);
        // Samples without a tracer: counted from the cluster numbers (each sample's start at 0).
        const std::size_t samples = sample_count(lors.size);
        std::size_t with = 0;
        for (std::size_t i = before; i < out.size(); ++i) with += out.label[i] == 0 ? 1 : 0;
        return samples - with;
    }

  private:
    const PeptMlOptions& o_;
};

// Keeps what it is given, in memory.
class KeepingWriter final : public LocationWriter {
  public:
    explicit KeepingWriter(LocationBlock& into) : into_(into) {}
    void write(const LocationBlock& l) override { into_.append(l); }
    void commit() override {}

  private:
    LocationBlock& into_;
};

}  // namespace

bool LabelSelection::keeps(std::int32_t label) const {
    return labels.empty() || std::find(labels.begin(), labels.end(), label) != labels.end();
}

PeptMlSummary pept_ml_stream(LorReader& reader, const PeptMlOptions& options,
                             LocationWriter& writer, const LabelSelection& selection,
                             const std::function<void(const LocateProgress&)>& progress,
                             const std::atomic<bool>* stop, std::size_t chunk_lors,
                             bool read_ahead) {
    PeptMlOptions o = options.resolved();
    o.validate();
    o.stop = stop;
    PeptMlSummary sum;
    LocationBlock first;
    {
        PeptMlSamples method(o);
        KeepingWriter keep(first);
        sum.stream = locate_stream(reader, method, keep, progress, stop, chunk_lors, read_ahead);
    }
    sum.samples_empty = sum.stream.samples_degenerate;
    sum.first_pass = first.size();
    LocationBlock located = o.second.enabled ? pept_ml_second_pass(first, o) : std::move(first);
    if (o.second.enabled) sum.second_pass = located.size();
    if (stop != nullptr && stop->load()) throw Interrupted();
    sum.tracks = separate_tracks(located, o);
    if (!selection.labels.empty()) {
        LocationBlock kept;
        for (std::size_t i = 0; i < located.size(); ++i) {
            if (selection.keeps(located.label[i])) kept.push_back(located.at(i));
        }
        located = std::move(kept);
    }
    writer.write(located);
    sum.locations_written = located.size();
    return sum;
}

}  // namespace peptkit
