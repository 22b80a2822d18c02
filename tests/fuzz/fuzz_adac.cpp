// libFuzzer target: arbitrary bytes as an ADAC Forte list-mode file (.da01).
//
// The bytes go through the ADAC Forte decoder pept-locate uses, read to the end twice: in chunks
// of one LOR from a 3-word buffer (so that markers and clock words straddle buffer edges), and
// with read_all_lors from the default buffer. An InputError is the expected answer to bad input;
// any other exception, a sanitizer report, or two readings that disagree (in LORs or in the error),
// or a LOR that is not finite or goes back in time, is a bug and crashes the target.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "fuzz_check.hpp"
#include "peptkit/core/adac_reader.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/lor_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::span<const std::uint8_t> bytes(data, size);
    auto small_buffer = [bytes] {
        return peptkit::core::make_adac_lor_reader_from_memory("fuzz.da01", bytes, 3);
    };
    auto default_buffer = [bytes] {
        return peptkit::core::make_adac_lor_reader_from_memory("fuzz.da01", bytes);
    };
    peptkit::testing::trap_if_inconsistent(peptkit::testing::read_everything(small_buffer, 1),
                                           peptkit::testing::read_everything(default_buffer, 0));
    return 0;
}
