#include "peptkit/core/markdown_table.hpp"

#include "peptkit/core/error.hpp"

namespace peptkit::core {

namespace {

void append_row(std::string& out, const std::vector<std::string>& cells) {
    out += '|';
    for (const std::string& cell : cells) {
        out += ' ';
        for (char c : cell) {
            if (c == '|') {
                out += "\\|";
            } else if (c == '\n' || c == '\r') {
                out += ' ';
            } else {
                out += c;
            }
        }
        out += " |";
    }
    out += '\n';
}

}  // namespace

MarkdownTable::MarkdownTable(std::vector<std::string> header) : header_(std::move(header)) {
    if (header_.empty()) throw ParameterError("Markdown table: no columns");
}

void MarkdownTable::add_row(std::vector<std::string> cells) {
    if (cells.size() != header_.size()) {
        throw ParameterError("Markdown table: a row of " + std::to_string(cells.size()) +
                             " cells in a table of " + std::to_string(header_.size()) + " columns");
    }
    rows_.push_back(std::move(cells));
}

std::string MarkdownTable::str() const {
    std::string out;
    append_row(out, header_);
    out += '|';
    for (std::size_t i = 0; i < header_.size(); ++i) out += "---|";
    out += '\n';
    for (const auto& row : rows_) append_row(out, row);
    return out;
}

}  // namespace peptkit::core
