#include "peptkit/core/output_plan.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/same_file.hpp"

namespace peptkit::core {

namespace fs = std::filesystem;

namespace {

// What a file that is not a regular one is, for the message.
const char* kind_of(mode_t mode) {
    if (S_ISFIFO(mode)) return "a FIFO (a named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

// The path as the file system will resolve it: absolute, with the links of the part that
// exists resolved (two spellings of a file not yet made compare equal).
std::string resolved(const std::string& path) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    return ec ? fs::path(path).lexically_normal().string() : p.string();
}

// A regular file that starts with HDF5's signature.
bool is_hdf5_file(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) return false;
    char head[8] = {};
    const bool hdf5 = std::fread(head, 1, sizeof head, f) == sizeof head &&
                      std::string(head, sizeof head) == "\x89HDF\r\n\x1a\n";
    std::fclose(f);
    return hdf5;
}

}  // namespace

std::string OutputPlan::Named::shown() const {
    return what.empty() ? path : path + " (" + what + ")";
}

void OutputPlan::input(const std::string& path, const std::string& what) {
    if (!path.empty()) inputs_.push_back({path, what});
}

void OutputPlan::inputs(const std::vector<std::string>& paths, const std::string& what) {
    for (const auto& p : paths) input(p, what);
}

void OutputPlan::output(const std::string& path, const std::string& what) {
    if (path.empty()) return;
    outputs_.push_back({path, what});
    output_paths_.push_back(path);
}

void OutputPlan::outputs(const std::vector<std::string>& paths, const std::string& what) {
    for (const auto& p : paths) output(p, what);
}

void OutputPlan::outputs_in(const std::string& dir, const std::vector<std::string>& names,
                            const std::string& what) {
    if (dir.empty()) return;
    for (const auto& n : names) output((fs::path(dir) / n).string(), what);
}

void OutputPlan::check() const {
    for (const Named& out : outputs_) refuse_special_output(out.path);
    // Inputs that would bring in other files unseen: refused before anything else is read.
    for (const Named& in : inputs_) {
        if (is_hdf5_file(in.path)) (void)h5::File::open(in.path);
    }
    for (const Named& out : outputs_) {
        for (const Named& in : inputs_) {
            if (same_file(in.path, out.path)) {
                throw ParameterError(out.path + " is the input " + in.shown() + ": writing it" +
                                     (out.what.empty() ? "" : " as " + out.what) +
                                     " would destroy the input (choose another output name)");
            }
        }
    }
    std::vector<std::string> seen;
    for (std::size_t i = 0; i < outputs_.size(); ++i) {
        const std::string r = resolved(outputs_[i].path);
        for (std::size_t j = 0; j < i; ++j) {
            if (seen[j] == r || same_file(outputs_[i].path, outputs_[j].path)) {
                throw ParameterError(
                    outputs_[i].path + " would be written twice, as " +
                    (outputs_[j].what.empty() ? outputs_[j].path : outputs_[j].what) + " and as " +
                    (outputs_[i].what.empty() ? outputs_[i].path : outputs_[i].what) +
                    " (choose different names)");
            }
        }
        seen.push_back(r);
    }
}

void refuse_special_output(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return;
    struct stat link {};
    const bool via_link = ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode);
    if (S_ISDIR(st.st_mode)) {
        throw OutputError(path +
                          (via_link ? ": a symbolic link to a folder" : ": a folder of that name") +
                          " is in the way of the output");
    }
    throw OutputError(path + ": " + (via_link ? "a symbolic link to " : "is ") +
                      kind_of(st.st_mode) +
                      ", not a regular file: an output is written under a temporary name and "
                      "renamed over the old file, which would replace it (give the name of a "
                      "regular file, or of none)");
}

}  // namespace peptkit::core
