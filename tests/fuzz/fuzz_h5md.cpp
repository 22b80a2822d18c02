// libFuzzer target: H5MD track files (as `sim-tracer run` writes them) whose shapes, values and
// units come from the fuzzer's bytes, read by the track reader that sim-tracer lors and score
// use, to the end.
//
// The bytes do not become the file itself: fed raw bytes, HDF5 (Debian 12's 1.10.8) fails in its
// own format parser within seconds (an allocation of 0x7f00000000000198 bytes in H5C_protect, a
// loop in H5HG_read), which no reader of ours can stand before. Here they choose what a valid
// HDF5 file holds: /particles/tracers/position/value of rank 1 to 4 with dimensions up to 70,
// its time series of any length, any unit strings (or none), any doubles (NaN, infinities,
// times out of order), and the tracers asked for. An InputError or ParameterError is the
// expected answer to a file that is not a track; any other exception or a sanitizer report is
// a bug and crashes the target. Seeds: tests/fuzz/corpus/h5md (bytes this target reads).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_bytes.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/track_reader.hpp"

namespace {

std::string unit(FuzzBytes& in, const char* right) {
    switch (in.byte() % 4) {
        case 0:
            return right;
        case 1:
            return {};  // no attribute
        case 2:
            return in.text();
        default:
            return "m";
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/tmp/fuzz_h5md." + std::to_string(::getpid()) + ".h5";
    FuzzBytes in(data, size);
    try {
        // The value's shape: usually (T, P, 3), sometimes another rank or last dimension.
        const hsize_t frames = in.byte() % 70, particles = in.byte() % 9;
        std::vector<hsize_t> shape{frames, particles, 3};
        switch (in.byte() % 8) {
            case 0:
                shape = {frames};
                break;
            case 1:
                shape = {frames, particles};
                break;
            case 2:
                shape = {frames, particles, hsize_t{in.byte() % 5u}};
                break;
            case 3:
                shape = {frames, particles, 3, 2};
                break;
            default:
                break;
        }
        hsize_t values = 1;
        for (hsize_t d : shape) values *= d;
        std::vector<double> position(values);
        for (double& v : position) v = (in.byte() % 4 == 0) ? in.number() : in.byte() - 128.0;
        std::vector<double> time(in.byte() % 4 == 0 ? in.byte() % 70 : frames);
        double t = 0.0;
        for (double& v : time) v = (in.byte() % 8 == 0) ? in.number() : (t += in.byte() % 3);
        const std::string value_unit = unit(in, "mm"), time_unit = unit(in, "ms");
        {
            auto f = peptkit::core::h5::File::create(path);
            if (in.byte() % 8 != 0) f.create_group("/h5md");
            auto v = peptkit::core::h5::Dataset::write(f, "/particles/tracers/position/value",
                                                       shape, position);
            if (!value_unit.empty()) v.set_attribute("unit", value_unit);
            if (in.byte() % 16 != 0) {
                auto tt = peptkit::core::h5::Dataset::write(f, "/particles/tracers/position/time",
                                                            {time.size()}, time);
                if (!time_unit.empty()) tt.set_attribute("unit", time_unit);
            }
        }
        peptkit::core::TrackReaderOptions options;
        for (std::size_t k = in.byte() % 3; k > 0; --k) options.tracers.push_back(in.byte() % 10);
        auto reader = peptkit::core::open_track_reader(path, options);
        peptkit::core::TrackSamples samples;
        samples.tracers = reader->tracers();
        while (reader->read(samples, 1 + in.byte() % 64) > 0) {
            samples = {};
            samples.tracers = reader->tracers();
        }
    } catch (const peptkit::core::InputError&) {
    } catch (const peptkit::core::ParameterError&) {
    }
    std::remove(path.c_str());
    return 0;
}
