#include "peptkit/core/printf_text.hpp"

#include <cstdio>

namespace peptkit::core {

std::string vprintf_text(const char* format, std::va_list args) {
    std::va_list again;
    va_copy(again, args);
    const int n = std::vsnprintf(nullptr, 0, format, again);
    va_end(again);
    std::string text;
    if (n > 0) {
        text.resize(static_cast<std::size_t>(n) + 1);
        va_copy(again, args);
        std::vsnprintf(text.data(), text.size(), format, again);
        va_end(again);
        text.resize(static_cast<std::size_t>(n));
    }
    return text;
}

std::string printf_text(const char* format, ...) {
    std::va_list args;
    va_start(args, format);
    std::string text = vprintf_text(format, args);
    va_end(args);
    return text;
}

}  // namespace peptkit::core
