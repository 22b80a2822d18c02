// A track from a LIGGGHTS dump: one particle, chosen by id, one sample per frame (mm, ms).
//
// Frames before the particle first appears (a run that inserts particles as it goes) are
// skipped; a frame without it after that is an error, as is a dump in which it never appears.
#include "peptkit/core/error.hpp"
#include "peptkit/core/liggghts_dump.hpp"
#include "peptkit/core/track_reader.hpp"

namespace peptkit::core {

namespace {

class LiggghtsTrackReader final : public TrackReader {
  public:
    LiggghtsTrackReader(std::unique_ptr<LiggghtsDumpReader> dump, std::int64_t id)
        : dump_(std::move(dump)), id_(id) {}

    std::size_t tracers() const override { return 1; }
    std::uint64_t done() const override { return dump_->done(); }
    std::uint64_t total() const override { return dump_->total(); }
    const std::string& name() const override { return dump_->name(); }

    std::size_t read(TrackSamples& out, std::size_t max_samples) override {
        std::size_t n = 0;
        while (n < max_samples && !ended_) {
            if (!dump_->next(frame_)) {
                ended_ = true;
                if (!seen_) {
                    throw InputError::in_file(
                        name(), "no frame of the dump (" + std::to_string(dump_->frames()) +
                                    " frames) holds the particle of id " + std::to_string(id_));
                }
                break;
            }
            const std::ptrdiff_t row = frame_.find(id_);
            if (row < 0) {
                if (!seen_) continue;
                throw InputError::in_file(name(), "the particle of id " + std::to_string(id_) +
                                                      " is missing from the frame of step " +
                                                      std::to_string(frame_.step) + " (frame " +
                                                      std::to_string(dump_->frames()) +
                                                      "), after it appeared");
            }
            seen_ = true;
            const auto i = static_cast<std::size_t>(row);
            out.push_back(frame_.t, frame_.x[i], frame_.y[i], frame_.z[i]);
            ++n;
        }
        return n;
    }

  private:
    std::unique_ptr<LiggghtsDumpReader> dump_;
    std::int64_t id_;
    DumpFrame frame_;
    bool seen_ = false, ended_ = false;
};

LiggghtsDumpOptions dump_options(const TrackReaderOptions& options, const std::string& name) {
    if (!options.particle_id) {
        throw InputError::in_file(name,
                                  "a LIGGGHTS dump as a track needs the id of the particle to "
                                  "follow");
    }
    if (!options.tracers.empty()) {
        throw ParameterError(name +
                             ": a LIGGGHTS dump's particle is chosen by its id, not by "
                             "a tracer index");
    }
    LiggghtsDumpOptions d;
    d.timestep_s = options.dump_timestep_s;
    d.need_diameter = false;
    return d;
}

}  // namespace

std::unique_ptr<TrackReader> open_liggghts_track_reader(const std::string& path,
                                                        const TrackReaderOptions& options) {
    const LiggghtsDumpOptions d = dump_options(options, path);
    return std::make_unique<LiggghtsTrackReader>(std::make_unique<LiggghtsDumpReader>(path, d),
                                                 *options.particle_id);
}

std::unique_ptr<TrackReader> make_liggghts_track_reader_from_memory(
    std::string name, std::string_view contents, const TrackReaderOptions& options) {
    const LiggghtsDumpOptions d = dump_options(options, name);
    return std::make_unique<LiggghtsTrackReader>(
        std::make_unique<LiggghtsDumpReader>(std::move(name), contents, d), *options.particle_id);
}

}  // namespace peptkit::core
