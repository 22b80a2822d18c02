// libFuzzer target: arbitrary bytes as a "parallel screens" text export (t x1 y1 x2 y2),
// read both with the separation from the file's Separation= line and with --separation 100.
//
// The bytes go through the parallel-screens reader pept-locate uses, read to the end twice: in
// chunks of one LOR and with read_all_lors. An InputError is the expected answer to bad input; any
// other exception, a sanitizer report, or two readings that disagree (in LORs or in the error), or
// a LOR that is not finite or goes back in time, is a bug and crashes the target.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/lor_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    for (std::optional<double> separation : {std::optional<double>(), std::optional(100.0)}) {
        auto make = [text, separation] {
            return peptkit::core::make_screens_lor_reader_from_memory("fuzz.txt", text,
                                                                      {.separation = separation});
        };
        peptkit::testing::trap_if_inconsistent(peptkit::testing::read_everything(make, 1),
                                               peptkit::testing::read_everything(make, 0));
    }
    return 0;
}
