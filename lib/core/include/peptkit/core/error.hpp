// Errors peptkit reports to its users.
//
// Every problem with an input names the file and where in it (line or byte offset) things went
// wrong, and what was expected, so a user can open the file at that place. Programs catch these
// at the top, print what() and exit non-zero.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace peptkit::core {

// Something wrong with an input file: its content, its format or its readability.
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;

    // "FILE:LINE: WHAT"
    static InputError at_line(const std::string& file, std::uint64_t line, const std::string& what);
    // "FILE: byte OFFSET: WHAT"
    static InputError at_byte(const std::string& file, std::uint64_t offset,
                              const std::string& what);
    // "FILE: WHAT"
    static InputError in_file(const std::string& file, const std::string& what);
};

// A parameter outside its allowed range (command-line flag, scenario key, API argument).
class ParameterError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

// A failure while writing an output (disk full, permission denied, ...).
class OutputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace peptkit::core
