#include "peptkit/core/text_lines.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "peptkit/core/error.hpp"
#include "peptkit/core/input_head.hpp"
#include "peptkit/core/quoted_text.hpp"

namespace peptkit::core {

TextLines::TextLines(const std::string& path, std::size_t block_bytes) : name_(path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        throw InputError::in_file(path, std::string("cannot open: ") + std::strerror(errno));
    }
    if (S_ISDIR(st.st_mode)) throw InputError::in_file(path, "is a directory, not a file");
    // The stream the format was recognised through, for a pipe (input_head.hpp).
    file_ = open_input(path);
    if (file_ == nullptr) {
        throw InputError::in_file(path, std::string("cannot open: ") + std::strerror(errno));
    }
    total_ = static_cast<std::uint64_t>(st.st_size);
    buffer_.resize(block_bytes < 64 ? 64 : block_bytes);
}

TextLines::TextLines(std::string name, std::string_view contents)
    : name_(std::move(name)), buffer_(contents.begin(), contents.end()) {
    end_ = buffer_.size();
    eof_ = true;
    total_ = contents.size();
}

TextLines::~TextLines() {
    if (file_ != nullptr) std::fclose(file_);
}

bool TextLines::refill() {
    if (eof_) return false;
    // Keep the unread tail, then fill the rest of the buffer (grow it if a line fills it all).
    std::size_t tail = end_ - begin_;
    if (begin_ > 0 && tail > 0) std::memmove(buffer_.data(), buffer_.data() + begin_, tail);
    begin_ = 0;
    end_ = tail;
    if (end_ == buffer_.size()) {
        // One line fills the whole buffer: grow it, but not without bound (a binary file read
        // as text could otherwise take memory as large as the file).
        if (buffer_.size() >= max_line_bytes) {
            throw InputError::at_line(name_, line_number_ + 1,
                                      "line longer than " + std::to_string(max_line_bytes >> 20) +
                                          " MiB: not a text file of this format?");
        }
        buffer_.resize(std::min(buffer_.size() * 2, max_line_bytes));
    }
    std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
    if (got == 0) {
        if (std::ferror(file_)) {
            throw InputError::at_byte(name_, consumed_ + tail,
                                      std::string("read error: ") + std::strerror(errno));
        }
        eof_ = true;
        return false;
    }
    end_ += got;
    return true;
}

bool TextLines::next(std::string_view& line) {
    for (;;) {
        const char* start = buffer_.data() + begin_;
        std::size_t avail = end_ - begin_;
        const void* nl = avail ? std::memchr(start, '\n', avail) : nullptr;
        if (nl != nullptr || (eof_ && avail > 0)) {
            std::size_t len =
                nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - start) : avail;
            std::size_t used = nl ? len + 1 : len;
            if (len > 0 && start[len - 1] == '\r') --len;
            line = std::string_view(start, len);
            // A UTF-8 byte-order mark (some Windows tools write one) is not part of the text.
            if (line_number_ == 0 && line.starts_with("\xEF\xBB\xBF")) line.remove_prefix(3);
            begin_ += used;
            consumed_ += used;
            ++line_number_;
            return true;
        }
        if (!refill()) {
            if (end_ - begin_ > 0) continue;  // final line without a newline
            return false;
        }
    }
}

namespace {

inline bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f';
}

}  // namespace

bool is_blank(std::string_view line) {
    for (char c : line)
        if (!is_space(c)) return false;
    return true;
}

std::string_view trim(std::string_view line) {
    std::size_t b = 0, e = line.size();
    while (b < e && is_space(line[b])) ++b;
    while (e > b && is_space(line[e - 1])) --e;
    return line.substr(b, e - b);
}

FieldParse parse_number_fields(std::string_view line, std::span<double> out) {
    FieldParse r;
    const char* p = line.data();
    const char* end = p + line.size();
    while (p < end && is_space(*p)) ++p;
    std::size_t column = 0;
    while (p < end) {
        ++column;
        if (*p == ',') {
            r.status = FieldStatus::empty_field;
            r.bad_column = column;
            return r;
        }
        // Field text runs to the next separator.
        const char* f = p;
        while (p < end && *p != ',' && !is_space(*p)) ++p;
        std::string_view text(f, static_cast<std::size_t>(p - f));
        if (r.status == FieldStatus::ok && r.count < out.size()) {
            const char* nb = f;
            if (nb < p && *nb == '+') ++nb;
            double v = 0.0;
            auto [ptr, ec] = std::from_chars(nb, p, v);
            if (ec == std::errc::result_out_of_range && ptr == p) {
                // Too small for a double (1e-400) is a number all the same: it underflows to 0 (or
                // a subnormal), as strtod gives it; too large is not finite.
                const std::string copy(nb, p);
                v = std::strtod(copy.c_str(), nullptr);
                ec = std::abs(v) < 1.0 ? std::errc() : ec;
            }
            if (ec == std::errc::result_out_of_range) {
                r.status = FieldStatus::not_finite;
            } else if (ec != std::errc() || ptr != p || nb == p) {
                r.status = FieldStatus::not_a_number;
            } else if (!std::isfinite(v)) {
                r.status = FieldStatus::not_finite;
            }
            if (r.status != FieldStatus::ok) {
                r.bad_column = column;
                r.bad_text = text;
                return r;
            }
            out[r.count] = v;
        }
        ++r.count;
        // Separator: white space, optionally one comma, white space.
        while (p < end && is_space(*p)) ++p;
        if (p < end && *p == ',') {
            ++p;
            while (p < end && is_space(*p)) ++p;
            if (p == end) {  // trailing comma: an empty last field
                r.status = FieldStatus::empty_field;
                r.bad_column = column + 1;
                return r;
            }
        }
    }
    return r;
}

std::string describe_field_problem(const FieldParse& p) {
    std::string col = "column " + std::to_string(p.bad_column) + ": ";
    const std::string text = quoted_text(p.bad_text);
    switch (p.status) {
        case FieldStatus::not_a_number:
            return col + "'" + text + "' is not a number";
        case FieldStatus::not_finite:
            return col + "'" + text + "' is not a finite number (NaN or infinite values are not " +
                   "allowed)";
        case FieldStatus::empty_field:
            return col + "empty field";
        case FieldStatus::ok:
            break;
    }
    return "no problem";
}

}  // namespace peptkit::core
