// A Markdown pipe table (the GitHub form), built a row at a time:
//
//   | activity (MBq) | RMS (mm) |
//   |---|---|
//   | 10 | 0.812 |
//
// Cells are written as given, one space either side; a '|' in a cell is escaped ("\|") and a
// line break becomes a space, so every row stays one line of the table.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace peptkit::core {

class MarkdownTable {
  public:
    // Throws ParameterError for a table without columns.
    explicit MarkdownTable(std::vector<std::string> header);

    // Throws ParameterError unless the row has one cell per column.
    void add_row(std::vector<std::string> cells);

    std::size_t columns() const { return header_.size(); }
    std::size_t rows() const { return rows_.size(); }
    // The header line, the separator line and the rows, each ending in '\n'.
    std::string str() const;

  private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

}  // namespace peptkit::core
