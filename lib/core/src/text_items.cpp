// Items of a short text value, and a number from the whole of one (text_items.hpp).
#include "peptkit/core/text_items.hpp"

#include <charconv>
#include <system_error>

#include "peptkit/core/text_lines.hpp"

namespace peptkit::core {

std::vector<std::string_view> split_items(std::string_view text, char separator) {
    std::vector<std::string_view> items;
    std::size_t from = 0;
    for (;;) {
        const std::size_t to = text.find(separator, from);
        if (to == std::string_view::npos) {
            items.push_back(text.substr(from));
            return items;
        }
        items.push_back(text.substr(from, to - from));
        from = to + 1;
    }
}

std::optional<double> parse_number(std::string_view text) {
    text = trim(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    if (text.empty()) return std::nullopt;
    double v = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (ec != std::errc() || ptr != end) return std::nullopt;
    return v;
}

}  // namespace peptkit::core
