#include "peptkit/forward/scanner_table.hpp"

#include <array>
#include <vector>

#include "peptkit/core/error.hpp"

namespace peptkit::forward {

namespace {

using Option = ScannerOption;

// The crystal `c` with the values the spec gives.
Crystal crystal_with(Crystal c, const ScannerSpec& spec) {
    if (spec.thickness) c.thickness = *spec.thickness;
    if (spec.mu) c.mu = *spec.mu;
    if (spec.recorded_depth) c.recorded_depth = *spec.recorded_depth;
    c.validate();
    return c;
}

// The ADAC Forte at the spec's separation (250-800 mm, default 600).
std::shared_ptr<const Geometry> forte(const ScannerSpec& spec) {
    ParallelPlates::Params p = Scanner::adac_forte_params(spec.separation.value_or(600.0));
    p.crystal = crystal_with(p.crystal, spec);
    return std::make_shared<ParallelPlates>(p);
}

// Two parallel heads, the Forte's unless the spec says otherwise.
std::shared_ptr<const Geometry> plates(const ScannerSpec& spec) {
    ParallelPlates::Params p = Scanner::adac_forte_params(600.0);
    if (spec.separation) p.separation = *spec.separation;
    if (spec.width) p.width = *spec.width;
    if (spec.height) p.height = *spec.height;
    p.crystal = crystal_with(p.crystal, spec);
    return std::make_shared<ParallelPlates>(p);
}

// A ring (Cylinder::Params' defaults: radius 412 mm, length 155 mm, 30 mm of BGO).
std::shared_ptr<const Geometry> cylinder(const ScannerSpec& spec) {
    Cylinder::Params p;
    if (spec.radius) p.radius = *spec.radius;
    if (spec.length) p.length = *spec.length;
    p.crystal = crystal_with(p.crystal, spec);
    return std::make_shared<Cylinder>(p);
}

// The built-in scanners. Their count-rate parameters are the ADAC Forte's, fitted once to the
// GATE model's curve at 525 mm (CountRateParams::adac_forte, count_rates.cpp: the command that
// produced them is there).
const std::array<ScannerKind, 3> kinds{{
    {"forte", "adac-forte", "ADAC Forte, two heads 380 x 510 mm", "ADAC Forte",
     ScannerOptionSet{Option::separation} | crystal_options, &forte, &CountRateParams::adac_forte},
    {"plates", "", "two parallel heads of any size", "plates",
     ScannerOptionSet{Option::separation, Option::area} | crystal_options, &plates,
     &CountRateParams::adac_forte},
    {"cylinder", "", "a ring", "cylinder",
     ScannerOptionSet{Option::radius, Option::length} | crystal_options, &cylinder,
     &CountRateParams::adac_forte},
}};

// The options by the names the documentation gives them, in the order of ScannerOption.
struct OptionFlag {
    ScannerOption option;
    std::string_view flag;
};
constexpr std::array<OptionFlag, scanner_option_count> flags{{
    {Option::separation, "separation"},
    {Option::area, "area"},
    {Option::radius, "radius"},
    {Option::length, "length"},
    {Option::thickness, "crystal thickness"},
    {Option::mu, "mu"},
    {Option::recorded_depth, "recorded depth"},
}};
constexpr bool in_order() {
    for (std::size_t i = 0; i < flags.size(); ++i) {
        if (static_cast<std::size_t>(flags[i].option) != i || flags[i].flag.empty()) return false;
    }
    return true;
}
static_assert(in_order(), "one flag per ScannerOption, in its order");

// "a", "a and b", "a, b and c".
std::string join_and(const std::vector<std::string_view>& items) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) s += i + 1 == items.size() ? " and " : ", ";
        s += items[i];
    }
    return s;
}

}  // namespace

// The ADAC Forte's count-rate parameters, fitted by
//   sim-tracer count-rates countrate_525mm.csv
//       --medium cylinder:radius=25,length=100,material=polyethylene,axis=y
//       --medium cylinder:radius=6,length=100,material=water,axis=y  (one command line)
// (countrate_525mm.csv: the 50 rows of the GATE model's count-rate test at 525 mm; its source,
// a water line source 12 mm across in a 50 mm polyethylene cylinder, described as the medium
// about the centre, the length of the cylinder assumed; the total and scattered + random columns
// fitted, with the scatter the single-scatter model of that phantom does not make, 0.062 per
// true LOR, a fitted number of the fit only: docs/scanner-model.md, "The fit", gives the errors
// and the residuals, RMS 1.3 %, at most 3.6 %).
CountRateParams CountRateParams::adac_forte() {
    CountRateParams p;
    p.efficiency = 0.4626;
    p.dead_time_us = 0.3072;
    p.window_ns = 12.43;
    p.source =
        "fitted to the count-rate curve of the GATE model of the ADAC Forte at 525 mm "
        "(github.com/uob-positron-imaging-centre/GATE_Models, "
        "models/Forte/SimpleOptimisation/Countrate_test_525mm.txt)";
    return p;
}

std::span<const ScannerKind> scanner_table() {
    return kinds;
}

const ScannerKind& find_scanner(std::string_view name) {
    for (const ScannerKind& k : kinds) {
        if (name == k.name || (!k.alias.empty() && name == k.alias)) return k;
    }
    std::string names;
    for (const ScannerKind& k : kinds) {
        if (!names.empty()) names += ", ";
        names += k.name;
    }
    throw core::ParameterError("unknown scanner '" + std::string(name) + "' (known: " + names +
                               ")");
}

std::string scanner_title(std::string_view name) {
    for (const ScannerKind& k : kinds) {
        if (name == k.name || (!k.alias.empty() && name == k.alias)) return std::string(k.title);
    }
    return std::string(name);
}

std::string_view scanner_option_flag(ScannerOption option) {
    return flags[static_cast<std::size_t>(option)].flag;
}

bool scanner_option_given(const ScannerSpec& spec, ScannerOption option) {
    switch (option) {
        case Option::separation:
            return spec.separation.has_value();
        case Option::area:
            return spec.width.has_value() || spec.height.has_value();
        case Option::radius:
            return spec.radius.has_value();
        case Option::length:
            return spec.length.has_value();
        case Option::thickness:
            return spec.thickness.has_value();
        case Option::mu:
            return spec.mu.has_value();
        case Option::recorded_depth:
            return spec.recorded_depth.has_value();
    }
    return false;
}

std::string scanners_taking(ScannerOption option) {
    std::vector<std::string_view> names;
    for (const ScannerKind& k : kinds) {
        if (k.options.contains(option)) names.push_back(k.name);
    }
    return join_and(names);
}

std::string scanner_help() {
    std::string s;
    for (const ScannerKind& k : kinds) {
        if (!s.empty()) s += ", ";
        s += std::string(k.name) + " (" + std::string(k.description) + ")";
    }
    return s;
}

void check_scanner_options(const ScannerKind& kind, const ScannerSpec& spec) {
    for (std::size_t i = 0; i < scanner_option_count; ++i) {
        const auto o = static_cast<ScannerOption>(i);
        if (kind.options.contains(o) || !scanner_option_given(spec, o)) continue;
        throw core::ParameterError("the " + std::string(scanner_option_flag(o)) +
                                   " does not apply to scanner " + spec.name + " (only to " +
                                   scanners_taking(o) + ")");
    }
}

}  // namespace peptkit::forward
