// Short values written as text (a command-line value, a string attribute): split into items at
// a separator, and numbers read from the whole of an item.
//
// split_items("x:90, z:30") is {"x:90", " z:30"}: the items as written, blanks kept, so that
// a caller that trims them (trim(), text_lines.hpp) and one that keeps them (names stored in an
// attribute) share the split. An empty text is one empty item; n separators give n + 1 items.
//
// parse_number(" +12.5 ") is 12.5: the whole text, blanks around it (trim()) allowed, a
// leading '+' allowed, by std::from_chars (independent of the locale, correctly rounded).
// "inf" and "nan" are numbers here: callers that need a finite one check it, so that they can
// say which is wrong. Anything else, and a value out of the range of a double, is nullopt.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace peptkit::core {

std::vector<std::string_view> split_items(std::string_view text, char separator = ',');

std::optional<double> parse_number(std::string_view text);

}  // namespace peptkit::core
