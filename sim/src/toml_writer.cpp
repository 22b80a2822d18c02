// Writing TOML text that reads back to the same values (toml_writer.hpp).
#include "toml_writer.hpp"

#include <cstdio>

#include "peptkit/core/number_format.hpp"

namespace peptkit::sim::detail {

std::string toml_number(double v) {
    std::string s;
    core::append_number(s, v);
    if (s.find_first_of(".en") == std::string::npos) s += ".0";
    return s;
}

std::string toml_string(std::string_view text) {
    std::string out = "\"";
    for (unsigned char ch : text) {
        switch (ch) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\r':
                out += "\\r";
                break;
            default:
                if (ch < 0x20 || ch == 0x7f) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04X", ch);
                    out += buf;
                } else {
                    out.push_back(static_cast<char>(ch));
                }
        }
    }
    return out + "\"";
}

void TomlText::entry(const std::string& key, const std::string& value, const std::string& comment) {
    std::string line = key + " = " + value;
    if (!comment.empty()) {
        if (line.size() < comment_column) line.resize(comment_column, ' ');
        line += (line.back() == ' ' ? "# " : " # ") + comment;
    }
    out_ += line + "\n";
}

}  // namespace peptkit::sim::detail
