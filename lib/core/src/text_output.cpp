#include "peptkit/core/text_output.hpp"

#include <cerrno>
#include <cstring>

#include "peptkit/core/error.hpp"

namespace peptkit::core {

TextOutput::TextOutput(const std::string& final_path) : file_(final_path) {
    out_ = std::fopen(file_.temp_path().c_str(), "wb");
    if (out_ == nullptr) {
        throw OutputError(final_path + ": cannot create the file (" + std::strerror(errno) + ")");
    }
}

TextOutput::~TextOutput() {
    if (out_ != nullptr) std::fclose(out_);
}

void TextOutput::flush() {
    if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), out_) != buf_.size()) {
        throw OutputError(file_.final_path() + ": cannot write (" + std::strerror(errno) + ")");
    }
    buf_.clear();
}

void TextOutput::commit() {
    flush();
    const bool bad = std::fflush(out_) != 0;
    const int err = errno;
    const bool unclosed = std::fclose(out_) != 0;
    out_ = nullptr;
    if (bad || unclosed) {
        throw OutputError(file_.final_path() + ": cannot write (" + std::strerror(err) + ")");
    }
    file_.commit();
}

}  // namespace peptkit::core
