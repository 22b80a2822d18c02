// Text bound for the terminal (a program's errors, warnings, summaries and progress), made safe:
// every control byte but newline and tab (0x00-0x1f, 0x7f) shown as \xNN, so that a name read
// from a file (a species, a section, a path) can never move the cursor, recolour the terminal
// or rewrite what is on it. Other bytes, UTF-8 included, pass as they are.
#pragma once

#include <string>
#include <string_view>

namespace peptkit::app {

std::string terminal_text(std::string_view text);

}  // namespace peptkit::app
