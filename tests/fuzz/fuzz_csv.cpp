// libFuzzer target: arbitrary bytes as a pept-style LOR CSV file (t,x1,y1,z1,x2,y2,z2).
//
// The bytes go through the CSV reader pept-locate uses, read to the end twice: in chunks of one
// LOR and with read_all_lors. An InputError is the expected answer to bad input; any other
// exception, a sanitizer report, or two readings that disagree (in LORs or in the error), or a
// LOR that is not finite or goes back in time, is a bug and crashes the target.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/lor_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    auto make = [text] { return peptkit::core::make_csv_lor_reader_from_memory("fuzz.csv", text); };
    peptkit::testing::trap_if_inconsistent(peptkit::testing::read_everything(make, 1),
                                           peptkit::testing::read_everything(make, 0));
    return 0;
}
