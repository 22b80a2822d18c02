// The check that an option's item is one the library's parser accepts (parsed_by.hpp): a good
// item passes, a bad one is refused with the parser's own message, in which the flag is not
// named twice (CLI11 names it); the parser is called on the item as given.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <vector>

#include "peptkit/app/parsed_by.hpp"
#include "peptkit/core/error.hpp"

namespace {

// Accepts "ok" and "fine"; refuses anything else as the library's parsers do.
int parse_word(const std::string& s) {
    if (s == "ok" || s == "fine") return 1;
    throw peptkit::core::ParameterError("--word: '" + s + "' is not a word this parser knows");
}

// Parses ARGS into an app with --word checked by parse_word; the error message, or "".
std::string parse(std::vector<std::string> args, std::string flag) {
    CLI::App app{"test"};
    std::vector<std::string> words;
    app.add_option("--word", words)->check(peptkit::app::parsed_by(parse_word, "WORD", flag));
    std::reverse(args.begin(), args.end());
    try {
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        return e.what();
    }
    return {};
}

}  // namespace

TEST(AppParsedBy, AGoodItemPassesABadOneGivesTheParsersMessage) {
    EXPECT_EQ(parse({"--word", "ok", "--word", "fine"}, "--word"), "");
    // CLI11 names the flag; the parser's own "--word: " is taken off.
    EXPECT_EQ(parse({"--word", "ok", "--word", "nope"}, "--word"),
              "--word: 'nope' is not a word this parser knows");
}

TEST(AppParsedBy, WithoutAFlagTheMessageIsKeptWhole) {
    EXPECT_EQ(parse({"--word", "nope"}, ""),
              "--word: --word: 'nope' is not a word this parser knows");
}
