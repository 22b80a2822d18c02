// Writing TOML text (https://toml.io/en/v1.0.0) that reads back to the same values: a number in
// its shortest exact form (std::to_chars), always as a float ("1.0", not "1"); a basic string
// with its escapes; lines "key = value   # comment", the comments aligned.
#pragma once

#include <string>
#include <string_view>

namespace peptkit::sim::detail {

// TOML text of a number that reads back as the same double (and as a float, not an integer).
std::string toml_number(double v);
// A TOML basic string, quoted and escaped.
std::string toml_string(std::string_view text);

class TomlText {
  public:
    void header(const std::string& line) { out_ += "\n" + line + "\n"; }
    void entry(const std::string& key, const std::string& value, const std::string& comment);
    void comment(const std::string& text) { out_ += "# " + text + "\n"; }
    const std::string& str() const { return out_; }

  private:
    static constexpr std::size_t comment_column = 29;
    std::string out_;
};

}  // namespace peptkit::sim::detail
