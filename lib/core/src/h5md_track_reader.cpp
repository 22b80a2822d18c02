// Tracks from H5MD (as `sim-tracer run` writes them, docs/formats.md):
// /particles/tracers/position/value (T, P, 3) mm and /particles/tracers/position/time (T) ms,
// opened and checked by open_h5md_series (h5md_input.hpp), as pept-fields opens them.
#include <cmath>

#include "peptkit/core/error.hpp"
#include "peptkit/core/h5md_input.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/time_order.hpp"
#include "peptkit/core/track_reader.hpp"

namespace peptkit::core {

namespace {

class H5mdTrackReader final : public TrackReader {
  public:
    H5mdTrackReader(const std::string& path, std::vector<std::size_t> chosen)
        : path_(path), chosen_(std::move(chosen)) {
        file_ = h5::File::open(path);
        const std::string group = "/particles/tracers/position";
        if (!file_.has(group + "/value")) {
            throw InputError::in_file(
                path, "not an H5MD track: no " + group +
                          "/value (an HDF5 track must be an H5MD file as `sim-tracer run` writes "
                          "it, docs/formats.md; a CSV track needs a .csv or .txt name)");
        }
        H5mdSeriesShape series = open_h5md_series(file_, group, "mm");
        value_ = std::move(series.value);
        time_ = std::move(series.time);
        rows_ = series.frames;
        particles_ = series.particles;
        if (particles_ == 0) throw InputError::in_file(path, "the file holds no tracers");
        for (std::size_t k : chosen_) {
            if (k >= particles_) {
                throw InputError::in_file(path, "tracer " + std::to_string(k) +
                                                    ": the file holds tracers 0.." +
                                                    std::to_string(particles_ - 1));
            }
        }
        if (chosen_.empty())
            for (std::size_t k = 0; k < particles_; ++k) chosen_.push_back(k);
    }

    std::size_t tracers() const override { return chosen_.size(); }
    std::uint64_t done() const override { return row_; }
    std::uint64_t total() const override { return rows_; }
    const std::string& name() const override { return path_; }

    std::size_t read(TrackSamples& out, std::size_t max_samples) override {
        const hsize_t m = std::min<hsize_t>(max_samples, rows_ - row_);
        if (m == 0) return 0;
        buffer_.resize(m * particles_ * 3);
        times_buf_.resize(m);
        value_.read_rows(row_, m, buffer_.data());
        time_.read_rows(row_, m, times_buf_.data());
        const std::size_t ntr = tracers();
        for (hsize_t r = 0; r < m; ++r) {
            const std::uint64_t row = row_ + r;
            if (auto problem = times_.check(times_buf_[r]); !problem.empty()) {
                throw InputError::in_file(path_, "row " + std::to_string(row) + ": " + problem);
            }
            out.t.push_back(times_buf_[r]);
            for (std::size_t k = 0; k < ntr; ++k) {
                const std::size_t p = chosen_[k];
                const double* v = &buffer_[(r * particles_ + p) * 3];
                if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
                    throw InputError::in_file(path_, "row " + std::to_string(row) + ", tracer " +
                                                         std::to_string(p) +
                                                         ": position is not finite");
                }
                out.x.push_back(v[0]);
                out.y.push_back(v[1]);
                out.z.push_back(v[2]);
            }
        }
        row_ += m;
        return m;
    }

  private:
    std::string path_;
    std::vector<std::size_t> chosen_;  // the tracers read, in order
    h5::File file_;
    h5::Dataset value_, time_;
    hsize_t rows_ = 0, particles_ = 0, row_ = 0;
    std::vector<double> buffer_, times_buf_;
    TimeOrder times_;
};

}  // namespace

std::unique_ptr<TrackReader> open_h5md_track_reader(const std::string& path,
                                                    const TrackReaderOptions& options) {
    return std::make_unique<H5mdTrackReader>(path, options.tracers);
}

}  // namespace peptkit::core
