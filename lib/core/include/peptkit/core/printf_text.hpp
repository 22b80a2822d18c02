// Text as printf formats it, for table cells, legends and messages built from numbers with a
// fixed layout ("%.3f", "%g m/s"). The format is checked by the compiler; the text is not
// truncated (vsnprintf is asked for its length first).
#pragma once

#include <cstdarg>
#include <string>

namespace peptkit::core {

[[gnu::format(printf, 1, 2)]] std::string printf_text(const char* format, ...);
// The same for the arguments of a variadic function of printf's kind (`args` is left as
// va_start gave it: the caller ends it).
[[gnu::format(printf, 1, 0)]] std::string vprintf_text(const char* format, std::va_list args);

}  // namespace peptkit::core
