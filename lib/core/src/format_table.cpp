#include "peptkit/core/format_table.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace peptkit::core {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

namespace {

// One pattern against one extension: the same length, "N" matching a digit.
bool matches_one(std::string_view pattern, std::string_view ext) {
    if (pattern.size() != ext.size() || pattern.empty()) return false;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        const bool digit = std::isdigit(static_cast<unsigned char>(ext[i])) != 0;
        if (pattern[i] == 'N' ? !digit : pattern[i] != ext[i]) return false;
    }
    return true;
}

}  // namespace

bool extension_matches(std::string_view patterns, std::string_view extension) {
    for (const auto& p : split_words(patterns))
        if (matches_one(p, extension)) return true;
    return false;
}

std::vector<std::string> split_words(std::string_view text) {
    std::vector<std::string> words;
    std::size_t from = 0;
    while (from < text.size()) {
        const std::size_t to = std::min(text.find(' ', from), text.size());
        if (to > from) words.emplace_back(text.substr(from, to - from));
        from = to + 1;
    }
    return words;
}

std::string join_alternatives(const std::vector<std::string>& items) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i) {
        s += i == 0 ? "" : (i + 1 == items.size() ? " or " : ", ");
        s += items[i];
    }
    return s;
}

}  // namespace peptkit::core
