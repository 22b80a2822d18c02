#include "peptkit/core/write_text_file.hpp"

#include "peptkit/core/text_output.hpp"

namespace peptkit::core {

void write_text_file(const std::string& path, std::string_view text) {
    TextOutput out(path);
    out.buffer().append(text);
    out.commit();
}

}  // namespace peptkit::core
