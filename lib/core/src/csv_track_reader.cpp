// Tracks from CSV: the locations reader's rows (t, x, y, z found by name), one tracer.
#include "peptkit/core/error.hpp"
#include "peptkit/core/location_reader.hpp"
#include "peptkit/core/text_lines.hpp"
#include "peptkit/core/track_reader.hpp"

namespace peptkit::core {

namespace {

class CsvTrackReader final : public TrackReader {
  public:
    explicit CsvTrackReader(std::unique_ptr<LocationReader> rows) : rows_(std::move(rows)) {}
    std::size_t tracers() const override { return 1; }
    std::uint64_t done() const override { return rows_->done(); }
    std::uint64_t total() const override { return rows_->total(); }
    const std::string& name() const override { return rows_->name(); }

    std::size_t read(TrackSamples& out, std::size_t max_samples) override {
        block_.clear();
        const std::size_t n = rows_->read(block_, max_samples);
        out.t.insert(out.t.end(), block_.t.begin(), block_.t.end());
        out.x.insert(out.x.end(), block_.x.begin(), block_.x.end());
        out.y.insert(out.y.end(), block_.y.begin(), block_.y.end());
        out.z.insert(out.z.end(), block_.z.begin(), block_.z.end());
        return n;
    }

  private:
    std::unique_ptr<LocationReader> rows_;
    LocationBlock block_;
};

}  // namespace

std::unique_ptr<TrackReader> open_csv_track_reader(const std::string& path,
                                                   const TrackReaderOptions& options) {
    if (!options.tracers.empty() && options.tracers != std::vector<std::size_t>{0}) {
        throw InputError::in_file(path, "a CSV track holds one tracer (index 0)");
    }
    return std::make_unique<CsvTrackReader>(open_location_reader(path));
}

std::unique_ptr<TrackReader> make_csv_track_reader_from_memory(std::string name,
                                                               std::string_view contents) {
    return std::make_unique<CsvTrackReader>(
        make_csv_location_reader_from_memory(std::move(name), contents));
}

}  // namespace peptkit::core
