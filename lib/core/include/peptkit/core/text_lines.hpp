// Buffered, line-by-line reading of large text files, and fast parsing of numeric fields.
//
// Text inputs (LOR CSV, parallel-screens exports, tracks, locations) are read in large blocks
// and split into lines without copying; numbers are parsed with std::from_chars. Every line
// knows its 1-based number so parsers can name it in errors.
#pragma once

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace peptkit::core {

class TextLines {
  public:
    // Longest line accepted from a file (memory stays bounded whatever the input).
    static constexpr std::size_t max_line_bytes = std::size_t{4} << 20;

    // Opens `path` for reading; throws InputError if it cannot be opened.
    explicit TextLines(const std::string& path, std::size_t block_bytes = 1 << 20);
    // Reads from memory instead of a file (tests, fuzzing); `name` is used in messages.
    TextLines(std::string name, std::string_view contents);
    ~TextLines();
    TextLines(const TextLines&) = delete;
    TextLines& operator=(const TextLines&) = delete;

    // The next line without its end-of-line characters ("\n" or "\r\n"); false at the end.
    // The view stays valid until the next call.
    bool next(std::string_view& line);

    // 1-based number of the line last returned.
    std::uint64_t line_number() const { return line_number_; }
    // Bytes of the input consumed so far, and its total size (0 if unknown).
    std::uint64_t bytes_done() const { return consumed_; }
    std::uint64_t bytes_total() const { return total_; }
    const std::string& name() const { return name_; }

  private:
    bool refill();

    std::string name_;
    std::FILE* file_ = nullptr;
    std::vector<char> buffer_;
    std::size_t begin_ = 0;  // start of the unread part of buffer_
    std::size_t end_ = 0;    // end of valid data in buffer_
    bool eof_ = false;
    std::uint64_t line_number_ = 0;
    std::uint64_t consumed_ = 0;
    std::uint64_t total_ = 0;
};

// What went wrong while splitting a line into numbers.
enum class FieldStatus { ok, not_a_number, not_finite, empty_field };

struct FieldParse {
    FieldStatus status = FieldStatus::ok;
    std::size_t count = 0;       // numbers parsed (up to the first problem)
    std::size_t bad_column = 0;  // 1-based column of the problem
    std::string_view bad_text;   // the offending field
};

// Splits `line` into numbers separated by a comma or by white space (spaces, tabs; a comma
// with spaces around it is one separator). Parses at most out.size() numbers and counts the
// fields beyond them, so the caller can report a wrong number of columns.
FieldParse parse_number_fields(std::string_view line, std::span<double> out);

// True for a line that holds only white space.
bool is_blank(std::string_view line);
// The line without leading and trailing white space.
std::string_view trim(std::string_view line);

// A message for a failed FieldParse, e.g. "column 3: 'abc' is not a number".
std::string describe_field_problem(const FieldParse& p);

}  // namespace peptkit::core
