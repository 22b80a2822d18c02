// Finding a file format by its name or by a file's name: the one lookup behind every format
// table (LOR files lor_formats.hpp, locations location_formats.hpp, tracks track_reader.hpp,
// synthetic LOR files forward_writer.hpp).
//
// An entry of a table is any struct with `std::string_view name` and `std::string_view
// extensions`: space-separated, lower case, with the dot; "NN" in a pattern stands for two
// digits (".daNN" matches .da01, .da02, ...). A format without extensions is chosen by name only.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace peptkit::core {

// The extension of `path` in lower case, with its dot ("" if none).
std::string lower_extension(const std::string& path);
// Whether `extension` (lower case, with the dot) matches one of `patterns`.
bool extension_matches(std::string_view patterns, std::string_view extension);

// "a, b or c".
std::string join_alternatives(const std::vector<std::string>& items);
// The words of `text`, split at spaces.
std::vector<std::string> split_words(std::string_view text);

// "a, b or c" of the entries' names.
template <class Entry>
std::string format_names(std::span<const Entry> table) {
    std::vector<std::string> names;
    for (const Entry& e : table) names.emplace_back(e.name);
    return join_alternatives(names);
}

// ".a, .b or .c" of the entries' extensions.
template <class Entry>
std::string format_extensions(std::span<const Entry> table) {
    std::vector<std::string> all;
    for (const Entry& e : table) {
        for (auto& w : split_words(e.extensions)) all.push_back(std::move(w));
    }
    return join_alternatives(all);
}

// The entry named `name`, or nullptr.
template <class Entry>
const Entry* format_by_name(std::span<const Entry> table, std::string_view name) {
    for (const Entry& e : table)
        if (e.name == name) return &e;
    return nullptr;
}

// The first entry whose extensions match the file name's, or nullptr.
template <class Entry>
const Entry* format_by_path(std::span<const Entry> table, const std::string& path) {
    const std::string ext = lower_extension(path);
    for (const Entry& e : table)
        if (extension_matches(e.extensions, ext)) return &e;
    return nullptr;
}

}  // namespace peptkit::core
