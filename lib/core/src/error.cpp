#include "peptkit/core/error.hpp"

namespace peptkit::core {

InputError InputError::at_line(const std::string& file, std::uint64_t line,
                               const std::string& what) {
    return InputError(file + ":" + std::to_string(line) + ": " + what);
}

InputError InputError::at_byte(const std::string& file, std::uint64_t offset,
                               const std::string& what) {
    return InputError(file + ": byte " + std::to_string(offset) + ": " + what);
}

InputError InputError::in_file(const std::string& file, const std::string& what) {
    return InputError(file + ": " + what);
}

}  // namespace peptkit::core
