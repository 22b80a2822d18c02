#include "peptkit/core/quoted_text.hpp"

#include <cstdio>

namespace peptkit::core {

std::string quoted_text(std::string_view text, std::size_t max_bytes) {
    std::string out;
    const bool cut = text.size() > max_bytes;
    for (unsigned char c : text.substr(0, max_bytes)) {
        if (c >= 0x20 && c < 0x7f) {
            out.push_back(static_cast<char>(c));
        } else if (c == '\t') {
            out += "\\t";
        } else {
            char buf[5];
            std::snprintf(buf, sizeof buf, "\\x%02X", c);
            out += buf;
        }
    }
    return cut ? out + "..." : out;
}

}  // namespace peptkit::core
