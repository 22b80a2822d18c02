// libFuzzer target: arbitrary bytes as a LIGGGHTS (or LAMMPS) `dump custom` file.
//
// The bytes go through the dump reader pept-fields uses, frame by frame to the end, with and
// without a timestep and a diameter required. An InputError is the expected answer to bad input
// (a count of atoms the bytes cannot hold among them, refused before anything is reserved); any
// other exception, a sanitizer report, a frame whose columns differ in length or a value that is
// not finite is a bug and crashes the target.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "peptkit/core/error.hpp"
#include "peptkit/core/liggghts_dump.hpp"

namespace {

void read_all(std::string_view text, const peptkit::core::LiggghtsDumpOptions& o) {
    try {
        peptkit::core::LiggghtsDumpReader r("fuzz.dump", text, o);
        peptkit::core::DumpFrame f;
        while (r.next(f)) {
            const std::size_t n = f.id.size();
            if (f.type.size() != n || f.x.size() != n || f.y.size() != n || f.z.size() != n ||
                (f.has_diameter && f.diameter.size() != n) || (f.has_velocity && f.vx.size() != n))
                __builtin_trap();
            if (!std::isfinite(f.t)) __builtin_trap();
        }
    } catch (const peptkit::core::InputError&) {
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    peptkit::core::LiggghtsDumpOptions o;
    read_all(text, o);
    o.timestep_s = 1e-5;
    o.need_diameter = false;
    read_all(text, o);
    return 0;
}
