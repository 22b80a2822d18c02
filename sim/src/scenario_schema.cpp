// The non-template parts of the scenario's schema (scenario_schema.hpp).
#include "scenario_schema.hpp"

namespace peptkit::sim::detail {

std::string markdown_cell(std::string_view text) {
    std::string out;
    for (char ch : text) {
        if (ch == '|') out += '\\';
        out += ch;
    }
    return out;
}

std::string_view kind_text(KeyKind kind, bool optional) {
    switch (kind) {
        case KeyKind::number:
            return optional ? "number, optional" : "number";
        case KeyKind::integer:
            return optional ? "integer, optional" : "integer";
        case KeyKind::text:
            return "string";
        case KeyKind::choice:
            return "string";
        case KeyKind::boolean:
            return "boolean";
        case KeyKind::names:
            return "two strings";
        case KeyKind::tables:
            return "tables";
    }
    return "?";
}

}  // namespace peptkit::sim::detail
