// The header line of a text table: its column names, found by name.
//
// Names are split at commas and white space (as the numbers of the rows are) and compared
// without regard to case, so "t,x,y,z", "T X Y Z" and "t, x, y, z" name the same columns.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace peptkit::core {

class CsvHeader {
  public:
    explicit CsvHeader(std::string_view line);
    // The names in order, in lower case.
    const std::vector<std::string>& names() const { return names_; }
    std::size_t size() const { return names_.size(); }
    // The 0-based column named `name` (the first one, if repeated), or -1.
    int find(std::string_view name) const;
    // The line as given, shortened for messages.
    const std::string& shown() const { return shown_; }

  private:
    std::vector<std::string> names_;
    std::string shown_;
};

}  // namespace peptkit::core
