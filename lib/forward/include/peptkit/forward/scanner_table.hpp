// The table of built-in scanners: one entry per scanner, and everything that depends on which
// scanner is named reads it.
//
// An entry gives the scanner's name (what ScannerSpec::name and so --scanner take) and maybe
// one other accepted name, a one-line description, the options of a ScannerSpec that apply to
// it, how to build its geometry from a spec, and its count-rate parameters (count_rates.hpp:
// the singles model's efficiency, dead time and coincidence window). scanner_names(),
// make_geometry() and make_scanner() (scanner.hpp), the refusal of an option that does not
// apply to the scanner named and the lists of the scanners an option applies to all come from
// the table, so adding a scanner is adding an entry (scanner_table.cpp); a new kind of geometry
// is described in docs/scanner-model.md.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "peptkit/forward/count_rates.hpp"
#include "peptkit/forward/geometry.hpp"
#include "peptkit/forward/scanner.hpp"

namespace peptkit::forward {

// The options of a ScannerSpec besides its name, in the order they are checked.
enum class ScannerOption : unsigned {
    separation,      // between the heads' front faces (mm)
    area,            // the heads' active area, width and height (mm)
    radius,          // of a ring, to the crystals (mm)
    length,          // of a ring, active axial length (mm)
    thickness,       // of the crystals (mm)
    mu,              // the crystals' linear attenuation at 511 keV (1/mm)
    recorded_depth,  // where positions are recorded behind the front face (mm)
};
inline constexpr std::size_t scanner_option_count = 7;

// A set of options.
class ScannerOptionSet {
  public:
    constexpr ScannerOptionSet() = default;
    constexpr ScannerOptionSet(std::initializer_list<ScannerOption> options) {
        for (const ScannerOption o : options) bits_ |= bit(o);
    }
    constexpr bool contains(ScannerOption o) const { return (bits_ & bit(o)) != 0; }
    constexpr ScannerOptionSet operator|(ScannerOptionSet other) const {
        ScannerOptionSet s;
        s.bits_ = bits_ | other.bits_;
        return s;
    }

  private:
    static constexpr unsigned bit(ScannerOption o) { return 1u << static_cast<unsigned>(o); }
    unsigned bits_ = 0;
};

// The crystal's options (every built-in scanner takes them).
inline constexpr ScannerOptionSet crystal_options{ScannerOption::thickness, ScannerOption::mu,
                                                  ScannerOption::recorded_depth};

// One built-in scanner.
struct ScannerKind {
    std::string_view name;         // what ScannerSpec::name takes
    std::string_view alias;        // another name it takes ("" if none)
    std::string_view description;  // one line, for help texts
    std::string_view title;        // in figure titles and reports ("ADAC Forte")
    ScannerOptionSet options;      // the options of a ScannerSpec that apply
    // The geometry for a spec naming this scanner (its options checked already); throws
    // ParameterError for a value out of range.
    std::shared_ptr<const Geometry> (*geometry)(const ScannerSpec& spec);
    // The count-rate model's parameters (count_rates.hpp).
    CountRateParams (*count_rates)();
};

// Every built-in scanner, in the order they are listed to users.
std::span<const ScannerKind> scanner_table();

// The entry of `name` (or of its alias). Throws ParameterError naming the known scanners.
const ScannerKind& find_scanner(std::string_view name);
// The title of the scanner of that name (or alias), or the name itself if it is none of them.
std::string scanner_title(std::string_view name);

// The option as the documentation names it ("separation", "crystal thickness"), as messages
// name it (the command line's flags are these with dashes: --separation, --crystal-thickness).
std::string_view scanner_option_flag(ScannerOption option);
// Whether the spec gives a value for the option.
bool scanner_option_given(const ScannerSpec& spec, ScannerOption option);
// The scanners the option applies to, for messages and help: "cylinder", "forte and plates".
std::string scanners_taking(ScannerOption option);
// "forte (ADAC Forte, ...), plates (...), ...": the scanners and their descriptions.
std::string scanner_help();

// Throws ParameterError for the first option the spec gives that does not apply to `kind`:
// "the radius does not apply to scanner forte (only to cylinder)".
void check_scanner_options(const ScannerKind& kind, const ScannerSpec& spec);

}  // namespace peptkit::forward
