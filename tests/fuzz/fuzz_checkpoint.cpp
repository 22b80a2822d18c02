// libFuzzer target: arbitrary bytes as a checkpoint of `sim-tracer run` (--resume).
//
// The bytes are written to a file of the process's own (HDF5 reads files), its scenario read,
// the run built from it (when it is small: the fuzzer's memory is bounded, and run_size.hpp's
// limits are tested elsewhere) and the checkpoint's state put into it, as --resume does, then a
// few steps run. An InputError or ParameterError is the expected answer to bad input; any other
// exception or a sanitizer report (an index out of its range: species, tracers, partners) is a
// bug and crashes the target. Seeds: tests/fuzz/corpus/checkpoint (a checkpoint of tiny.toml).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/checkpoint.hpp"
#include "peptkit/sim/run_size.hpp"
#include "peptkit/sim/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/tmp/fuzz_checkpoint." + std::to_string(::getpid()) + ".h5";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
        const peptkit::sim::Scenario s = peptkit::sim::checkpoint_scenario(path);
        if (peptkit::sim::run_size(s).beads <= 2000) {
            peptkit::sim::Simulation sim(s);
            peptkit::sim::read_checkpoint(path, sim, {});
            sim.advance(5);
        }
    } catch (const peptkit::InputError&) {
    } catch (const peptkit::ParameterError&) {
    }
    std::remove(path.c_str());
    return 0;
}
