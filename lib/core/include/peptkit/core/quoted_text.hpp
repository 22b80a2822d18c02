// Text from an input shown in a message: printable ASCII as it is, every other byte as \xNN (a
// binary file read as text, a stray control character), cut to `max_bytes` with "...".
#pragma once

#include <string>
#include <string_view>

namespace peptkit::core {

std::string quoted_text(std::string_view text, std::size_t max_bytes = 40);

}  // namespace peptkit::core
