// The schema of a scenario's table: one row per key (its TOML name, the spec member it sets,
// its unit, range, default, which shapes or contact models use it, a comment), and the loops
// that read, check, write and document a table from those rows alone, so that a key is one row.
//
// A key's type is its member's: double (a TOML float or integer), an integer type (a TOML
// integer in the member's range), std::string, bool, an enum (one of its names, EnumNames),
// std::optional of one of these (unset is a state of its own: absent in the file), or a custom
// Access (a pair of names). Users (the shapes of a section, the models of [contact]) choose
// which keys apply: a key given for a user that does not use it is refused, and to_toml writes
// only the user's keys. Rules across keys (shares summing to 1, m < n/2, dt limits) are code of
// the caller's, not rows. The file format: docs/scenarios.md; strict reading:
// toml_table_reader.hpp; ranges: value_checker.hpp.
#pragma once

#include <array>
#include <concepts>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "toml_table_reader.hpp"
#include "toml_writer.hpp"
#include "value_checker.hpp"

namespace peptkit::sim::detail {

enum class KeyKind { number, integer, text, choice, boolean, names, tables };

// How a key reaches its member; every pointer is null for a key of sub-tables, which the caller
// reads.
template <class S>
struct Access {
    KeyKind kind = KeyKind::tables;
    bool optional = false;                        // an std::optional member
    std::span<const std::string_view> choices{};  // an enum's names, by value
    void (*read)(const TableReader&, std::string_view key, S&) = nullptr;  // if present
    std::optional<std::string> (*toml)(const S&) = nullptr;  // the TOML value; nullopt: unset
    std::optional<double> (*number)(const S&) = nullptr;     // the value a range checks
    bool (*is_set)(const S&) = nullptr;                      // other than a default S's
};

// The names of an enum's values, in order, and what one is called ("a shape"); specialised next
// to the tables.
template <class E>
struct EnumNames;

template <class V>
struct ValueIo;

template <>
struct ValueIo<double> {
    static constexpr KeyKind kind = KeyKind::number;
    static void read(const TableReader& r, std::string_view k, double& v) { r.number(k, v); }
    static std::optional<std::string> toml(const double& v) { return toml_number(v); }
    static std::optional<double> number(const double& v) { return v; }
    static std::span<const std::string_view> choices() { return {}; }
};

template <>
struct ValueIo<bool> {
    static constexpr KeyKind kind = KeyKind::boolean;
    static void read(const TableReader& r, std::string_view k, bool& v) { r.boolean(k, v); }
    static std::optional<std::string> toml(const bool& v) { return v ? "true" : "false"; }
    static std::optional<double> number(const bool&) { return std::nullopt; }
    static std::span<const std::string_view> choices() { return {}; }
};

template <>
struct ValueIo<std::string> {
    static constexpr KeyKind kind = KeyKind::text;
    static void read(const TableReader& r, std::string_view k, std::string& v) { r.text(k, v); }
    static std::optional<std::string> toml(const std::string& v) { return toml_string(v); }
    static std::optional<double> number(const std::string&) { return std::nullopt; }
    static std::span<const std::string_view> choices() { return {}; }
};

template <std::integral I>
struct ValueIo<I> {
    static constexpr KeyKind kind = KeyKind::integer;
    static void read(const TableReader& r, std::string_view k, I& v) { r.integer(k, v); }
    static std::optional<std::string> toml(const I& v) { return std::to_string(v); }
    static std::optional<double> number(const I& v) { return static_cast<double>(v); }
    static std::span<const std::string_view> choices() { return {}; }
};

template <class E>
requires std::is_enum_v<E>
struct ValueIo<E> {
    static constexpr KeyKind kind = KeyKind::choice;
    static void read(const TableReader& r, std::string_view k, E& v) {
        const int i = r.choice(k, EnumNames<E>::names, EnumNames<E>::what);
        if (i >= 0) v = static_cast<E>(i);
    }
    static std::optional<std::string> toml(const E& v) {
        return toml_string(EnumNames<E>::names[static_cast<std::size_t>(v)]);
    }
    static std::optional<double> number(const E&) { return std::nullopt; }
    static std::span<const std::string_view> choices() { return EnumNames<E>::names; }
};

template <class T>
struct ValueIo<std::optional<T>> {
    static constexpr KeyKind kind = ValueIo<T>::kind;
    static void read(const TableReader& r, std::string_view k, std::optional<T>& v) {
        if (!r.has(k)) return;
        T t{};
        ValueIo<T>::read(r, k, t);
        v = t;
    }
    static std::optional<std::string> toml(const std::optional<T>& v) {
        return v ? ValueIo<T>::toml(*v) : std::nullopt;
    }
    static std::optional<double> number(const std::optional<T>& v) {
        return v ? ValueIo<T>::number(*v) : std::nullopt;
    }
    static std::span<const std::string_view> choices() { return ValueIo<T>::choices(); }
};

template <class M>
struct MemberOf;
template <class S, class V>
struct MemberOf<V S::*> {
    using Spec = S;
    using Value = V;
};

template <class V>
inline constexpr bool is_optional_v = false;
template <class T>
inline constexpr bool is_optional_v<std::optional<T>> = true;

// The Access of a member: field<&ContactSpec::restitution>().
template <auto M>
Access<typename MemberOf<decltype(M)>::Spec> field() {
    using S = typename MemberOf<decltype(M)>::Spec;
    using V = typename MemberOf<decltype(M)>::Value;
    using Io = ValueIo<V>;
    Access<S> a;
    a.kind = Io::kind;
    a.optional = is_optional_v<V>;
    a.choices = Io::choices();
    a.read = [](const TableReader& r, std::string_view k, S& s) { Io::read(r, k, s.*M); };
    a.toml = [](const S& s) { return Io::toml(s.*M); };
    a.number = [](const S& s) { return Io::number(s.*M); };
    a.is_set = [](const S& s) { return !(s.*M == S{}.*M); };
    return a;
}

// A key of sub-tables ([[drum.section]]), read by the caller.
template <class S>
Access<S> sub_tables() {
    return {};
}

inline constexpr unsigned every_user = ~0u;

template <class S>
struct Key {
    std::string_view name;
    Access<S> access;
    std::string_view unit = {};
    std::optional<Range> range = {};  // checked wherever the key is used and set
    std::string_view rule = {};       // what the caller's code checks besides, as the docs say it
    unsigned users = every_user;      // bit u: used by user u (a shape, a model)
    bool selects = false;             // it chooses the user: read first
    bool required = false;            // wherever it is used
    std::string_view missing = {};    // a required key: why ("missing (...)")
    std::string_view default_text = {};  // the docs' default when not the member's (2/7); for
                                         // an optional, what applies when it is unset
    std::string_view comment = {};
};

// Who uses which keys: the shapes of a section, the contact models. No names: every key
// everywhere.
struct Users {
    std::span<const std::string_view> names;
    std::string_view title;          // the docs' column ("Shapes")
    std::string_view before, after;  // "not used by " BEFORE name AFTER
};

template <class S>
struct Schema {
    std::string_view path;  // the table's path, entries of [[...]] without their index
    std::span<const Key<S>> keys;
    Users users;
};

template <class S>
bool uses(const Key<S>& k, int user) {
    return user < 0 || ((k.users >> user) & 1u) != 0;
}

template <class S>
std::string users_text(const Schema<S>& sc, const Key<S>& k) {
    std::string out;
    bool all = true;
    for (std::size_t u = 0; u < sc.users.names.size(); ++u) {
        if (uses(k, static_cast<int>(u))) {
            out += (out.empty() ? "" : ", ") + std::string(sc.users.names[u]);
        } else {
            all = false;
        }
    }
    return all ? "all" : out;
}

template <class S>
std::string not_used(const Schema<S>& sc, const Key<S>& k, int user) {
    return "not used by " + std::string(sc.users.before) +
           std::string(sc.users.names[static_cast<std::size_t>(user)]) +
           std::string(sc.users.after) + " (used by: " + users_text(sc, k) + ")";
}

template <class S>
const Key<S>* find_key(const Schema<S>& sc, std::string_view name) {
    for (const Key<S>& k : sc.keys)
        if (k.name == name) return &k;
    return nullptr;
}

template <class S>
std::vector<std::string_view> key_names(const Schema<S>& sc) {
    std::vector<std::string_view> names;
    for (const Key<S>& k : sc.keys) names.push_back(k.name);
    return names;
}

// Reads the keys of `sc` from `r` into `s`: an unknown key is refused; the selecting keys are
// read first; a key that user_of(s) does not use is refused; the others are read; a required
// key that is absent is refused. Sub-tables are left to the caller.
template <class S, class UserOf>
void read_keys(const TableReader& r, const Schema<S>& sc, S& s, UserOf&& user_of) {
    const std::vector<std::string_view> names = key_names(sc);
    r.allow_only(names);
    for (const Key<S>& k : sc.keys)
        if (k.selects && k.access.read) k.access.read(r, k.name, s);
    const int user = user_of(std::as_const(s));
    for (auto&& [name, node] : r.table()) {
        const Key<S>* k = find_key(sc, name.str());
        if (!uses(*k, user)) r.fail(name.source(), name.str(), not_used(sc, *k, user));
    }
    for (const Key<S>& k : sc.keys)
        if (!k.selects && k.access.read) k.access.read(r, k.name, s);
    for (const Key<S>& k : sc.keys) {
        if (k.required && uses(k, user) && !r.has(k.name)) {
            r.missing(k.name, std::string(k.missing));
        }
    }
}

// Checks the keys of `sc` in `s` (at `path`, "drum.section[1]"): a key set (other than its
// default) that `user` does not use, then every range of a used key that has a value.
template <class S>
void check_keys(const Checker& c, const std::string& path, const Schema<S>& sc, const S& s,
                int user) {
    const auto key_path = [&](const Key<S>& k) { return path + "." + std::string(k.name); };
    for (const Key<S>& k : sc.keys) {
        if (!uses(k, user) && k.access.is_set && k.access.is_set(s)) {
            c.fail(key_path(k), not_used(sc, k, user));
        }
    }
    for (const Key<S>& k : sc.keys) {
        if (!uses(k, user) || !k.range || !k.access.number) continue;
        if (const std::optional<double> v = k.access.number(s)) {
            c.range(key_path(k), *v, k.unit, *k.range);
        }
    }
}

template <class S>
std::string toml_comment(const Key<S>& k) {
    if (k.unit.empty()) return std::string(k.comment);
    if (k.comment.empty()) return std::string(k.unit);
    return std::string(k.unit) + ", " + std::string(k.comment);
}

// Writes the keys of `s` that `user` uses, but those skip(key) names, as "key = value # unit,
// comment"; an unset optional as a comment line ("# count: unset, fill and volume_fraction
// decide"), which reads back as unset.
template <class S, class Skip>
void write_keys(TomlText& t, const Schema<S>& sc, const S& s, int user, Skip&& skip) {
    for (const Key<S>& k : sc.keys) {
        if (!uses(k, user) || !k.access.toml || skip(k)) continue;
        if (const std::optional<std::string> v = k.access.toml(s)) {
            t.entry(std::string(k.name), *v, toml_comment(k));
        } else {
            t.comment(std::string(k.name) + ": unset" +
                      (k.default_text.empty() ? "" : ", " + std::string(k.default_text)));
        }
    }
}

template <class S>
void write_keys(TomlText& t, const Schema<S>& sc, const S& s, int user) {
    write_keys(t, sc, s, user, [](const Key<S>&) { return false; });
}

// Markdown: a cell's text with its pipes escaped; the type of a key.
std::string markdown_cell(std::string_view text);
std::string_view kind_text(KeyKind kind, bool optional);

// The reference table of `sc`: one row per key, with its type, unit, default, the values
// allowed, who uses it (if users choose) and its comment.
template <class S>
std::string markdown_table(const Schema<S>& sc) {
    const bool by_user = !sc.users.names.empty();
    std::string out = "| Key | Type | Unit | Default | Allowed |";
    out += by_user ? " " + std::string(sc.users.title) + " |" : "";
    out += " Meaning |\n|---|---|---|---|---|";
    out += by_user ? "---|" : "";
    out += "---|\n";
    const S defaults{};
    for (const Key<S>& k : sc.keys) {
        std::string dflt;
        if (k.required) {
            dflt = "required";
        } else if (k.access.kind == KeyKind::tables) {
            dflt = "none";
        } else if (!k.default_text.empty()) {
            dflt = k.access.optional ? "unset: " : "";
            dflt += k.default_text;
        } else if (k.access.toml) {
            const std::optional<std::string> v = k.access.toml(defaults);
            dflt = v ? "`" + *v + "`" : "unset";
        }
        std::string allowed;
        const auto add = [&](const std::string& part) {
            if (!part.empty()) allowed += (allowed.empty() ? "" : "; ") + part;
        };
        if (k.access.kind == KeyKind::choice) {
            std::string names;
            for (std::string_view n : k.access.choices)
                names += (names.empty() ? "`\"" : ", `\"") + std::string(n) + "\"`";
            add(names);
        }
        if (k.access.kind == KeyKind::boolean) add("`true`, `false`");
        if (k.range) {
            add(range_text(k.name, *k.range, k.unit) +
                (k.range->note.empty() ? "" : " (" + std::string(k.range->note) + ")"));
        }
        add(std::string(k.rule));
        std::string type(kind_text(k.access.kind, k.access.optional));
        if (k.access.kind == KeyKind::tables) {
            type += " `[[" + std::string(sc.path) + "." + std::string(k.name) + "]]`";
        }
        out += "| `" + std::string(k.name) + "` | " + markdown_cell(type) + " | " +
               markdown_cell(k.unit) + " | " + markdown_cell(dflt) + " | " +
               markdown_cell(allowed) + " | ";
        if (by_user) out += markdown_cell(users_text(sc, k)) + " | ";
        out += markdown_cell(k.comment) + " |\n";
    }
    return out;
}

}  // namespace peptkit::sim::detail
