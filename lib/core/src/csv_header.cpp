#include "peptkit/core/csv_header.hpp"

#include <cctype>

#include "peptkit/core/quoted_text.hpp"

namespace peptkit::core {

namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

}  // namespace

CsvHeader::CsvHeader(std::string_view line) : shown_(quoted_text(line, 60)) {
    std::string cur;
    for (char c : line) {
        if (c == ',' || c == ' ' || c == '\t' || c == '\r') {
            if (!cur.empty()) names_.push_back(lower(cur));
            cur.clear();
        } else {
            cur.push_back(c);
        }
    }
    if (!cur.empty()) names_.push_back(lower(cur));
}

int CsvHeader::find(std::string_view name) const {
    const std::string want = lower(name);
    for (std::size_t i = 0; i < names_.size(); ++i)
        if (names_[i] == want) return static_cast<int>(i);
    return -1;
}

}  // namespace peptkit::core
