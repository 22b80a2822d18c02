#include "peptkit/core/output_group.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "peptkit/core/error.hpp"
#include "peptkit/core/output_plan.hpp"

namespace peptkit::core {

namespace fs = std::filesystem;

namespace {

constexpr const char* prefix = ".peptkit-stage-";

std::string joined(const std::string& dir, const std::string& name) {
    return dir.empty() ? name : (fs::path(dir) / name).string();
}

}  // namespace

OutputGroup::OutputGroup() : name_(prefix + unique_token()) {}

OutputGroup::~OutputGroup() {
    discard();
}

const OutputGroup::Folder& OutputGroup::folder_for(const std::string& final_dir,
                                                   const std::string& for_what) {
    std::error_code ec;
    const fs::path dir = final_dir.empty() ? fs::path(".") : fs::path(final_dir);
    const fs::path canonical = fs::canonical(dir, ec);
    if (ec) throw OutputError(for_what + ": cannot write into its folder (" + ec.message() + ")");
    if (!fs::is_directory(canonical, ec)) {
        throw OutputError(for_what + ": " + dir.string() + " is not a folder");
    }
    for (const Folder& f : folders_) {
        if (f.canonical == canonical.string()) return f;
    }
    // The staging folders of runs that were killed: no lock on them (staging_lock.hpp).
    remove_unlocked(canonical.string(), prefix);
    Folder f{canonical.string(), final_dir, joined(final_dir, name_), {}};
    f.lock = StagingLock::create_folder(f.staging, for_what);
    folders_.push_back(std::move(f));
    return folders_.back();
}

std::string OutputGroup::stage(const std::string& final_path) {
    const fs::path p(final_path);
    if (!p.has_filename()) throw OutputError(final_path + ": not the name of a file");
    return joined(folder_for(p.parent_path().string(), final_path).staging, p.filename().string());
}

std::string OutputGroup::stage_folder(const std::string& final_dir) {
    return folder_for(final_dir, final_dir).staging;
}

void OutputGroup::make_folder(const std::string& dir) {
    fs::path p = fs::path(dir).lexically_normal();
    if (!p.has_filename()) p = p.parent_path();
    std::error_code ec;
    std::vector<std::string> missing;  // innermost first
    for (fs::path q = p; !q.empty() && !fs::exists(q, ec); q = q.parent_path()) {
        missing.push_back(q.string());
    }
    fs::create_directories(p, ec);
    if (ec || !fs::is_directory(p)) {
        throw OutputError(dir + ": not a folder and cannot be made one" +
                          (ec ? ": " + ec.message() : std::string()));
    }
    made_.insert(made_.end(), missing.rbegin(), missing.rend());
}

std::string OutputGroup::final_text(std::string text) const {
    const std::string staged = name_ + "/";
    for (std::size_t at = text.find(staged); at != std::string::npos; at = text.find(staged, at)) {
        text.erase(at, staged.size());
    }
    return text;
}

void OutputGroup::rethrow_with_final_paths() const {
    try {
        throw;
    } catch (const OutputError& e) {
        throw OutputError(final_text(e.what()));
    } catch (const InputError& e) {
        throw InputError(final_text(e.what()));
    } catch (const ParameterError& e) {
        throw ParameterError(final_text(e.what()));
    }
}

void OutputGroup::commit() {
    if (done_) throw OutputError("the outputs were already committed or discarded");
    struct Move {
        fs::path from;
        std::string to;
    };
    std::vector<Move> moves;
    for (const Folder& f : folders_) {
        std::error_code ec;
        for (fs::directory_iterator it(f.staging, ec), end; !ec && it != end; it.increment(ec)) {
            if (it->is_regular_file()) {
                moves.push_back({it->path(), joined(f.final_dir, it->path().filename().string())});
            }
        }
        if (ec)
            throw OutputError(f.staging + ": cannot list the staged outputs (" + ec.message() +
                              ")");
    }
    std::sort(moves.begin(), moves.end(), [](const Move& a, const Move& b) { return a.to < b.to; });
    for (const Move& m : moves) {
        std::error_code ec;
        if (fs::is_directory(m.to, ec)) {
            throw OutputError(m.to + ": a folder of that name is in the way of the output");
        }
        refuse_special_output(m.to);  // a device or FIFO put there since the run began
    }
    for (std::size_t i = 0; i < moves.size(); ++i) {
        if (std::rename(moves[i].from.c_str(), moves[i].to.c_str()) != 0) {
            const int err = errno;
            for (std::size_t j = 0; j < i; ++j) std::remove(moves[j].to.c_str());
            throw OutputError(moves[i].to + ": cannot move the finished output into place: " +
                              std::strerror(err));
        }
    }
    // The files of an earlier run that this one did not write again (a figure of a species it does
    // not have): the folder now holds this run's outputs only. Regular files only, never one
    // that was just moved into place.
    for (const std::string& owned : owned_) {
        const bool written = std::any_of(moves.begin(), moves.end(), [&](const Move& m) {
            return fs::path(m.to).lexically_normal() == fs::path(owned).lexically_normal();
        });
        std::error_code ec;
        if (!written && fs::is_regular_file(fs::symlink_status(owned, ec))) fs::remove(owned, ec);
    }
    for (Folder& f : folders_) {
        std::error_code ignored;
        fs::remove_all(f.staging, ignored);
        f.lock.release();
    }
    done_ = true;
}

void OutputGroup::own(const std::string& final_path) {
    owned_.push_back(final_path);
}

void OutputGroup::discard() {
    if (done_) return;
    done_ = true;
    std::error_code ignored;
    for (Folder& f : folders_) {
        fs::remove_all(f.staging, ignored);
        f.lock.release();
    }
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) fs::remove(*it, ignored);
}

}  // namespace peptkit::core
