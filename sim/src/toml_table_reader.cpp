// Strict reading of one TOML table (toml_table_reader.hpp).
#include "toml_table_reader.hpp"

#include "peptkit/core/error.hpp"
#include "peptkit/core/quoted_text.hpp"

namespace peptkit::sim::detail {

std::string toml_type_name(toml::node_type t) {
    switch (t) {
        case toml::node_type::table:
            return "a table";
        case toml::node_type::array:
            return "an array";
        case toml::node_type::string:
            return "a string";
        case toml::node_type::integer:
            return "an integer";
        case toml::node_type::floating_point:
            return "a number";
        case toml::node_type::boolean:
            return "a boolean";
        case toml::node_type::date:
            return "a date";
        case toml::node_type::time:
            return "a time";
        case toml::node_type::date_time:
            return "a date-time";
        default:
            return "nothing";
    }
}

std::string joined(std::span<const std::string_view> words) {
    std::string out;
    for (std::string_view w : words) out += (out.empty() ? "" : ", ") + std::string(w);
    return out;
}

std::string TableReader::path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void TableReader::fail(const toml::source_region& at, std::string_view key,
                       const std::string& what) const {
    const std::string line = at.begin.line > 0 ? ":" + std::to_string(at.begin.line) : "";
    throw core::ParameterError(file_ + line + ": " + path(key) + ": " + what);
}

void TableReader::missing(std::string_view key, const std::string& why) const {
    fail(path_.empty() ? toml::source_region{} : table_.source(), key, "missing (" + why + ")");
}

void TableReader::allow_only(std::span<const std::string_view> allowed) const {
    for (auto&& [k, v] : table_) {
        bool known = false;
        for (std::string_view a : allowed) known = known || k.str() == a;
        if (!known) {
            fail(k.source(), core::quoted_text(k.str()),
                 "unknown key (allowed " +
                     (path_.empty() ? std::string("at the top") : "in " + path_) + ": " +
                     joined(allowed) + ")");
        }
    }
}

void TableReader::number(std::string_view key, double& out) const {
    const toml::node* n = table_.get(key);
    if (n == nullptr) return;
    if (const auto* f = n->as_floating_point()) {
        out = f->get();
    } else if (const auto* i = n->as_integer()) {
        out = static_cast<double>(i->get());
    } else {
        fail(n->source(), key, "expected a number, got " + toml_type_name(n->type()));
    }
}

void TableReader::boolean(std::string_view key, bool& out) const {
    const toml::node* n = table_.get(key);
    if (n == nullptr) return;
    const auto* b = n->as_boolean();
    if (b == nullptr) {
        fail(n->source(), key,
             "expected a boolean (true or false), got " + toml_type_name(n->type()));
    }
    out = b->get();
}

void TableReader::text(std::string_view key, std::string& out) const {
    const toml::node* n = table_.get(key);
    if (n == nullptr) return;
    const auto* s = n->as_string();
    if (s == nullptr) fail(n->source(), key, "expected a string, got " + toml_type_name(n->type()));
    out = s->get();
}

bool TableReader::integer_in(std::string_view key, std::int64_t lo, std::int64_t hi,
                             std::int64_t& out) const {
    const toml::node* n = table_.get(key);
    if (n == nullptr) return false;
    const auto* i = n->as_integer();
    if (i == nullptr)
        fail(n->source(), key, "expected an integer, got " + toml_type_name(n->type()));
    const std::int64_t v = i->get();
    if (v < lo || v > hi) {
        fail(n->source(), key,
             std::to_string(v) + " is out of range (allowed: an integer from " +
                 std::to_string(lo) + " to " + std::to_string(hi) + ")");
    }
    out = v;
    return true;
}

int TableReader::choice(std::string_view key, std::span<const std::string_view> names,
                        std::string_view what) const {
    std::string v;
    if (!has(key)) return -1;
    text(key, v);
    int index = 0;
    for (std::string_view name : names) {
        if (v == name) return index;
        ++index;
    }
    std::string allowed;
    for (std::string_view name : names)
        allowed += (allowed.empty() ? "\"" : ", \"") + std::string(name) + "\"";
    fail(where(key), key,
         "\"" + core::quoted_text(v) + "\" is not " + std::string(what) + " (allowed: " + allowed +
             ")");
}

bool TableReader::two_names(std::string_view key, std::string& first, std::string& second,
                            std::string_view expected) const {
    const toml::node* n = table_.get(key);
    if (n == nullptr) return false;
    const auto* a = n->as_array();
    const bool ok =
        a != nullptr && a->size() == 2 && a->get(0)->is_string() && a->get(1)->is_string();
    if (!ok) {
        const std::string got =
            a == nullptr ? toml_type_name(n->type())
                         : (a->size() == 2 ? "an array of other values"
                                           : "an array of " + std::to_string(a->size()) +
                                                 (a->size() == 1 ? " value" : " values"));
        fail(n->source(), key, "expected " + std::string(expected) + ", got " + got);
    }
    first = a->get(0)->as_string()->get();
    second = a->get(1)->as_string()->get();
    return true;
}

const toml::table* TableReader::sub_table(std::string_view key) const {
    const toml::node* n = table_.get(key);
    if (n == nullptr) return nullptr;
    const auto* t = n->as_table();
    if (t == nullptr) fail(n->source(), key, "expected a table, got " + toml_type_name(n->type()));
    return t;
}

const toml::array* TableReader::table_array(std::string_view key) const {
    const toml::node* n = table_.get(key);
    if (n == nullptr) return nullptr;
    const auto* a = n->as_array();
    if (a == nullptr || !a->is_array_of_tables()) {
        fail(n->source(), key,
             "expected an array of tables ([[" + path(key) + "]]), got " +
                 (a != nullptr && !a->empty() ? std::string("an array of values")
                                              : toml_type_name(n->type())));
    }
    return a;
}

}  // namespace peptkit::sim::detail
