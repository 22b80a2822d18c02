#include "peptkit/core/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "peptkit/core/error.hpp"
#include "peptkit/core/output_plan.hpp"

namespace peptkit::core {

AtomicFile::AtomicFile(std::string final_path) : final_(std::move(final_path)) {
    refuse_special_output(final_);
    const std::filesystem::path final(final_);
    // The files of runs that were killed (no lock on them), this output's only.
    remove_unlocked(final.parent_path().string(), final.filename().string() + ".part-");
    // 64 random bits: no other run picks the same name (O_EXCL would refuse it anyway).
    temp_ = final_ + ".part-" + unique_token();
    lock_ = StagingLock::create_file(temp_, final_);
}

AtomicFile::~AtomicFile() {
    discard();
}

void AtomicFile::commit() {
    if (done_) return;
    try {
        // Made after the constructor looked (a FIFO put there meanwhile): still not replaced.
        refuse_special_output(final_);
    } catch (...) {
        discard();
        throw;
    }
    if (std::rename(temp_.c_str(), final_.c_str()) != 0) {
        int err = errno;
        discard();
        throw OutputError(final_ +
                          ": cannot move the finished output into place: " + std::strerror(err));
    }
    lock_.release();
    done_ = true;
}

void AtomicFile::discard() {
    if (done_) return;
    std::remove(temp_.c_str());
    lock_.release();
    done_ = true;
}

}  // namespace peptkit::core
