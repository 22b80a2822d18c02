#include "peptkit/app/number_checks.hpp"

#include <functional>
#include <string>

#include "parse_number.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::app {

namespace {

// A check that `accept` holds for the number, or "must be RULE, got TEXT".
CLI::Validator number_check(std::function<bool(double)> accept, std::string rule,
                            std::string name) {
    return CLI::Validator(
        [accept = std::move(accept), rule = std::move(rule)](std::string& text) -> std::string {
            text = std::string(trim_blanks(text));
            const auto v = parse_number(text);
            if (!v) return "'" + text + "' is not a number";
            if (!accept(*v)) return "must be " + rule + ", got " + text;
            return {};
        },
        "", std::move(name));
}

}  // namespace

CLI::Validator finite_number() {
    return number_check([](double) { return true; }, "a number", "finite");
}

CLI::Validator positive() {
    return number_check([](double v) { return v > 0.0; }, "> 0", "positive");
}

CLI::Validator non_negative() {
    return number_check([](double v) { return v >= 0.0; }, ">= 0", "non-negative");
}

CLI::Validator at_least(double min) {
    return number_check([min](double v) { return v >= min; }, "at least " + core::format_g(min),
                        "at least");
}

CLI::Validator fraction() {
    return number_check([](double v) { return v > 0.0 && v <= 1.0; }, "in (0, 1]", "fraction");
}

}  // namespace peptkit::app
