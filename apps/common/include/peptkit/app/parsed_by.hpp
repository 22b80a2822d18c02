// A CLI11 check that an option's item is one the library's own parser accepts: the parser's
// ParameterError message becomes CLI11's, which names the flag itself (a leading "FLAG: " of
// the library's message is taken off, so that the flag is not named twice).
//
//   app.add_option("--rotate", items)->check(app::parsed_by(
//       [](const std::string& s) { return forward::parse_rotation(s); }, "AXIS:DEG"));
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>

#include "peptkit/core/error.hpp"

namespace peptkit::app {

template <class Parse>
CLI::Validator parsed_by(Parse parse, std::string type, std::string flag = {}) {
    return CLI::Validator(
        [parse = std::move(parse),
         prefix = flag.empty() ? flag : flag + ": "](std::string& item) -> std::string {
            try {
                (void)parse(item);
            } catch (const core::ParameterError& e) {
                const std::string m = e.what();
                return !prefix.empty() && m.starts_with(prefix) ? m.substr(prefix.size()) : m;
            }
            return {};
        },
        "", std::move(type));
}

}  // namespace peptkit::app
