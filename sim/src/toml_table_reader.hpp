// Strict reading of one TOML table (toml++): its keys checked against the allowed ones, its
// values converted with their types checked, every message naming the file, the line and the
// key's path ("FILE:LINE: drum.section[2].shapee: unknown key (allowed in drum.section[2]:
// ...)", "FILE:LINE: particles.fill: expected a number, got a string"). An integer is accepted
// where a number is expected, not the other way round; an integer is range-checked against the
// member it goes into. The TOML format: https://toml.io/en/v1.0.0.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>

namespace peptkit::sim::detail {

// "a string", "an integer", ... for messages.
std::string toml_type_name(toml::node_type t);
// "a, b, c".
std::string joined(std::span<const std::string_view> words);

class TableReader {
  public:
    // `path`: the table's key path ("" at the top, "drum.section[1]"); `file`: the file's name
    // in messages (kept by reference: it must outlive the reader).
    TableReader(const toml::table& table, std::string path, const std::string& file)
        : table_(table), path_(std::move(path)), file_(file) {}

    const toml::table& table() const { return table_; }
    // The path of one of its keys ("drum.section[1].n").
    std::string path(std::string_view key) const;

    // ParameterError "FILE:LINE: PATH.KEY: what".
    [[noreturn]] void fail(const toml::source_region& at, std::string_view key,
                           const std::string& what) const;
    // "missing (why)", at the line of the table's header (none for the top level).
    [[noreturn]] void missing(std::string_view key, const std::string& why) const;
    // Refuses the first key not in `allowed`, listing them.
    void allow_only(std::span<const std::string_view> allowed) const;

    bool has(std::string_view key) const { return table_.contains(key); }
    const toml::source_region& where(std::string_view key) const {
        return table_.get(key)->source();
    }

    // Each of these leaves `out` as it is when the key is absent.
    void number(std::string_view key, double& out) const;
    void boolean(std::string_view key, bool& out) const;
    void text(std::string_view key, std::string& out) const;
    template <class Int>
    void integer(std::string_view key, Int& out) const {
        constexpr auto lo = static_cast<std::int64_t>(std::numeric_limits<Int>::min());
        constexpr std::int64_t hi = sizeof(Int) < sizeof(std::int64_t)
                                        ? static_cast<std::int64_t>(std::numeric_limits<Int>::max())
                                        : std::numeric_limits<std::int64_t>::max();
        std::int64_t v = 0;
        if (integer_in(key, lo, hi, v)) out = static_cast<Int>(v);
    }
    // One of `names` (its index), or -1 if the key is absent; `what` names the kind of value
    // ("a shape").
    int choice(std::string_view key, std::span<const std::string_view> names,
               std::string_view what) const;
    // An array of exactly two strings (["large", "small"]); false if the key is absent.
    bool two_names(std::string_view key, std::string& first, std::string& second,
                   std::string_view expected) const;

    // The sub-table `key`, or nullptr if absent.
    const toml::table* sub_table(std::string_view key) const;
    // The array of tables `key` ([[key]] in the file), or nullptr if absent.
    const toml::array* table_array(std::string_view key) const;

  private:
    bool integer_in(std::string_view key, std::int64_t lo, std::int64_t hi,
                    std::int64_t& out) const;

    const toml::table& table_;
    std::string path_;
    const std::string& file_;
};

}  // namespace peptkit::sim::detail
