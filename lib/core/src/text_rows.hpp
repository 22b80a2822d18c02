// What the text LOR readers share: comment lines, header lines, and the guard that lets a
// short trailer row end a file (private to peptkit_core).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "peptkit/core/error.hpp"
#include "peptkit/core/text_lines.hpp"

namespace peptkit::core {

inline bool is_comment(std::string_view line) {
    std::string_view s = trim(line);
    return !s.empty() && s.front() == '#';
}

// A header line: its first non-blank character cannot start a number.
inline bool looks_like_header(std::string_view line) {
    std::string_view s = trim(line);
    if (s.empty()) return false;
    char c = s.front();
    return !((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.');
}

// A short last row is a trailer some exports append (the facility's export ends with a lone
// count): it is skipped with a warning, but only if no row follows it; otherwise it is an error.
class ShortRowGuard {
  public:
    // Called for a row with fewer columns than expected: remembers it.
    void hold(const TextLines& lines, std::size_t got, std::size_t want, const char* columns) {
        line_ = lines.line_number();
        message_ = "expected " + std::to_string(want) + " columns (" + columns + "), found " +
                   std::to_string(got);
        held_ = true;
    }
    // Called before every further row: a held short row is then an error.
    void check(const TextLines& lines) const {
        if (held_) throw InputError::at_line(lines.name(), line_, message_);
    }
    // Called at the end of the input: returns the warning for a held trailer, if any.
    std::optional<std::string> at_end(const TextLines& lines) {
        if (!held_) return std::nullopt;
        held_ = false;
        return lines.name() + ":" + std::to_string(line_) + ": last line is not a full row (" +
               message_ + "): skipped as a trailer";
    }

  private:
    bool held_ = false;
    std::uint64_t line_ = 0;
    std::string message_;
};

}  // namespace peptkit::core
