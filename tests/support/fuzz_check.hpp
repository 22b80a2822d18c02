// The check every reader's fuzz target makes, shared with the fuzz regression tests.
//
// An input is read to the end twice (e.g. in chunks of one LOR, and with read_all_lors). An
// InputError is the expected answer to bad input; any other exception escapes (a bug). The two
// readings must agree (LORs, error message, warnings), every LOR must be finite and in time
// order, and a reader must never claim more bytes read than there are.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/lor_reader.hpp"

namespace peptkit::testing {

struct Reading {
    core::LorBlock lors;
    std::string error;  // the InputError's message, empty if none
    std::vector<std::string> warnings;
    bool bytes_consistent = true;
};

// chunk 0: read_all_lors; otherwise reads of at most `chunk` LORs.
template <class Make>
Reading read_everything(const Make& make, std::size_t chunk) {
    Reading r;
    try {
        auto reader = make();
        if (chunk == 0) {
            r.lors = core::read_all_lors(*reader);
        } else {
            while (reader->read(r.lors, chunk) > 0) {
            }
        }
        r.warnings = reader->warnings();
        r.bytes_consistent = reader->bytes_done() <= reader->bytes_total();
    } catch (const core::InputError& e) {
        r.error = e.what();
        if (r.error.empty()) r.error = "(an InputError without a message)";
    }
    return r;
}

// Empty if the two readings pass the check; otherwise what is wrong.
inline std::string compare_readings(const Reading& a, const Reading& b) {
    if (!a.bytes_consistent || !b.bytes_consistent) return "bytes_done > bytes_total";
    if (a.error != b.error) return "errors differ: '" + a.error + "' vs '" + b.error + "'";
    if (!a.error.empty()) return "";
    if (a.warnings != b.warnings) return "warnings differ";
    if (a.lors.size() != b.lors.size()) return "LOR counts differ";
    auto ca = a.lors.columns();
    auto cb = b.lors.columns();
    for (std::size_t c = 0; c < 7; ++c) {
        for (std::size_t i = 0; i < a.lors.size(); ++i) {
            double v = (*ca[c])[i];
            if (!std::isfinite(v)) return "LOR " + std::to_string(i) + " is not finite";
            if (v != (*cb[c])[i]) return "LOR " + std::to_string(i) + " differs";
        }
    }
    for (std::size_t i = 1; i < a.lors.size(); ++i) {
        if (a.lors.t[i] < a.lors.t[i - 1]) return "time goes back at LOR " + std::to_string(i);
    }
    return "";
}

// For the fuzz targets: crash (so libFuzzer keeps the input) when the readings fail the check.
inline void trap_if_inconsistent(const Reading& a, const Reading& b) {
    if (!compare_readings(a, b).empty()) __builtin_trap();
}

}  // namespace peptkit::testing
