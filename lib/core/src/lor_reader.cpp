// Opening a reader or writer by format (lor_formats.hpp), and joining several files into one
// stream.
#include "peptkit/core/lor_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/lor_formats.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/same_file.hpp"

namespace peptkit::core {

void LorStreamCheck::fail(const LorRow& r, const char* kind, std::uint64_t position) const {
    const std::string where = std::string(kind) + " " + std::to_string(position) + ": ";
    static constexpr const char* names[7] = {"t", "x1", "y1", "z1", "x2", "y2", "z2"};
    for (std::size_t k = 0; k < 7; ++k) {
        if (!std::isfinite(r[k])) {
            throw InputError::in_file(file_,
                                      where + "NaN or infinite value in an LOR (" + names[k] + ")");
        }
    }
    for (std::size_t k = 1; k < 7; ++k) {
        if (!(std::abs(r[k]) <= max_)) {
            std::string what = where + names[k] + " = ";
            append_number(what, r[k]);
            throw InputError::in_file(file_, what + " mm lies beyond " + format_g(max_) +
                                                 " mm, the bound for a coordinate (a corrupt "
                                                 "value, or not millimetres?)");
        }
    }
    std::string what = where + "time goes backwards (";
    append_number(what, r[0]);
    what += " ms after ";
    append_number(what, last_t_);
    throw InputError::in_file(file_, what + " ms)");
}

void LorStreamCheck::check_columns(const LorView& lors, const char* kind,
                                   std::uint64_t first_position) {
    const std::size_t n = lors.size;
    if (n == 0) return;
    // |v| <= bound is false for NaN and infinities; the time steps compare as doubles.
    constexpr double big = std::numeric_limits<double>::max();
    bool ok = !any_ || lors.t[0] >= last_t_;
    for (const double* c : {lors.t, lors.x1, lors.y1, lors.z1, lors.x2, lors.y2, lors.z2}) {
        const double bound = c == lors.t ? big : max_;
        bool within = true;
        for (std::size_t i = 0; i < n; ++i) within &= std::abs(c[i]) <= bound;
        ok &= within;
    }
    bool ordered = true;
    for (std::size_t i = 1; i < n; ++i) ordered &= lors.t[i] >= lors.t[i - 1];
    ok &= ordered;
    if (!ok) {
        for (std::size_t i = 0; i < n; ++i) check(lors.row(i), kind, first_position + i);
    }
    last_t_ = lors.t[n - 1];
    any_ = true;
}

std::size_t LorReader::read_into(const LorSpan& out) {
    scratch_.clear();
    const std::size_t n = read(scratch_, out.size);
    const auto from = scratch_.columns();
    const auto to = out.columns();
    for (std::size_t k = 0; k < 7; ++k) std::copy_n(from[k]->data(), n, to[k]);
    return n;
}

std::unique_ptr<LorReader> open_lor_reader(const std::string& path,
                                           const LorReaderOptions& options) {
    return lor_format_for(path, options).open_reader(path, options);
}

std::unique_ptr<LorWriter> open_lor_writer(const std::string& path, const std::string& provenance) {
    const LorFormat* f = format_by_path(lor_formats(), path);
    if (f == nullptr || f->open_writer == nullptr) {
        std::vector<std::string> written;
        for (const LorFormat& g : lor_formats()) {
            if (g.open_writer == nullptr) continue;
            for (auto& e : split_words(g.extensions)) written.push_back(e);
        }
        throw ParameterError(path + ": the output name must end in " + join_alternatives(written));
    }
    return f->open_writer(path, provenance);
}

namespace {

// Reads the files one after another, continuing the time axis across them.
class ConcatLorReader final : public LorReader {
  public:
    ConcatLorReader(std::vector<std::string> paths, LorReaderOptions options)
        : paths_(std::move(paths)), options_(options) {
        for (const auto& p : paths_) {
            std::error_code ec;
            auto size = std::filesystem::file_size(p, ec);
            if (ec) throw InputError::in_file(p, "cannot open: " + ec.message());
            total_ += size;
        }
    }

    std::size_t read(LorBlock& out, std::size_t max_lors) override {
        return next([&](LorReader& r) {
            const std::size_t start = out.size();
            const std::size_t n = r.read(out, max_lors);
            return std::pair{n, out.t.data() + start};
        });
    }
    std::size_t read_into(const LorSpan& out) override {
        return next([&](LorReader& r) { return std::pair{r.read_into(out), out.t}; });
    }
    std::uint64_t bytes_done() const override {
        return done_bytes_ + (current_ ? current_->bytes_done() : 0);
    }
    std::uint64_t bytes_total() const override { return total_; }
    std::vector<std::string> warnings() const override {
        auto all = finished_warnings_;
        if (current_) {
            auto w = current_->warnings();
            all.insert(all.end(), w.begin(), w.end());
        }
        return all;
    }

  private:
    // The next LORs from the files, by `call(reader)` -> (how many, their times); the times of
    // a file whose clock restarted are shifted to continue from the previous file's end.
    template <class Call>
    std::size_t next(Call&& call) {
        while (true) {
            if (!current_) {
                if (index_ == paths_.size()) return 0;
                const LorFormat& format = lor_format_for(paths_[index_], options_);
                current_ = format.open_reader(paths_[index_], options_);
                join_ = format.join;
                file_first_ = true;
            }
            const auto [n, t] = call(*current_);
            if (n > 0) {
                if (file_first_ && index_ > 0) offset_ = join_offset(t[0]);
                file_first_ = false;
                if (offset_ != 0.0) {
                    for (std::size_t i = 0; i < n; ++i) t[i] += offset_;
                }
                last_t_ = t[n - 1];
                return n;
            }
            done_bytes_ += current_->bytes_total();
            for (auto& w : current_->warnings()) finished_warnings_.push_back(w);
            current_.reset();
            ++index_;
        }
    }

    // The shift of the file now starting (first time `first`) by the rule of its format.
    double join_offset(double first) {
        const std::string& here = paths_[index_];
        const std::string& before = paths_[index_ - 1];
        const bool earlier = first < last_t_;
        double shift = 0.0;
        if (join_ == TimeJoin::restarts || (join_ == TimeJoin::restarts_if_earlier && earlier)) {
            shift = last_t_;
        } else if (join_ == TimeJoin::absolute && earlier) {
            std::string what = "its first time, ";
            append_number(what, first);
            what += " ms, is before the last time of " + before + ", ";
            append_number(what, last_t_);
            throw InputError::in_file(here, what +
                                                " ms: files of absolute times joined in one "
                                                "stream must follow each other in time");
        }
        if (shift != 0.0) {
            std::string note = here + ": joined after " + before + ": its times continue from ";
            append_number(note, last_t_);
            finished_warnings_.push_back(note + " ms (its clock starts afresh)");
        }
        return shift;
    }

    std::vector<std::string> finished_warnings_;
    std::vector<std::string> paths_;
    LorReaderOptions options_;
    std::unique_ptr<LorReader> current_;
    std::size_t index_ = 0;
    double last_t_ = 0.0;
    double offset_ = 0.0;
    TimeJoin join_ = TimeJoin::absolute;
    bool file_first_ = true;
    std::uint64_t total_ = 0;
    std::uint64_t done_bytes_ = 0;
};

}  // namespace

std::unique_ptr<LorReader> open_lor_readers(const std::vector<std::string>& paths,
                                            const LorReaderOptions& options) {
    if (paths.empty()) throw ParameterError("no input files");
    if (paths.size() == 1) return open_lor_reader(paths[0], options);
    refuse_repeated_inputs(paths);
    return std::make_unique<ConcatLorReader>(paths, options);
}

LorBlock read_all_lors(LorReader& reader) {
    LorBlock all;
    while (reader.read(all, 1 << 16) > 0) {
    }
    return all;
}

LorBlock read_all_lors(const std::string& path, const LorReaderOptions& options) {
    auto r = open_lor_reader(path, options);
    return read_all_lors(*r);
}

}  // namespace peptkit::core
