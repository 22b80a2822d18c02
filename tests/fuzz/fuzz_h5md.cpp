// libFuzzer target: arbitrary bytes as an H5MD file of `sim-tracer run` (tracks).
//
// HDF5 reads files, not memory: the bytes are written to a file of the process's own and opened
// by the track reader pept-locate's simulations and sim-tracer lors use, read to the end. An
// InputError is the expected answer to bad input (a dataset declaring more than the file holds
// is refused before anything is allocated for it); any other exception or a sanitizer report is
// a bug and crashes the target. Seeds: tests/fuzz/corpus/h5md (files sim-tracer wrote).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/track_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/tmp/fuzz_h5md." + std::to_string(::getpid()) + ".h5";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
        auto reader = peptkit::open_track_reader(path, {});
        peptkit::TrackSamples samples;
        while (reader->read(samples, 64) > 0) samples = {};
    } catch (const peptkit::InputError&) {
    }
    std::remove(path.c_str());
    return 0;
}
