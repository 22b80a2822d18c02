// A whole text file written at once, atomically: through TextOutput (a temporary name beside
// the final one, renamed when complete), so a reader never sees half of it. For small outputs
// built in memory (a report table, a summary).
#pragma once

#include <string>
#include <string_view>

namespace peptkit::core {

// Writes `text` to `path`; throws OutputError if it cannot (nothing is left behind then).
void write_text_file(const std::string& path, std::string_view text);

}  // namespace peptkit::core
