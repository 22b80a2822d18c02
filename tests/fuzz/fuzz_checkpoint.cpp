// libFuzzer target: checkpoints of `sim-tracer run` (--resume) whose datasets and attributes the
// fuzzer's bytes change, read as --resume reads them, and a few steps run from them.
//
// The bytes do not become the file itself: fed raw bytes, HDF5 (Debian 12's 1.10.8) fails in its
// own format parser within seconds (an allocation of 0x7f00000000000198 bytes in H5C_protect),
// which no reader of ours can stand before. Here they change a valid checkpoint
// (tests/fuzz/checkpoint_base.h5, written by `sim-tracer run` of a 7-bead scenario): each
// dataset kept, dropped, given another number of rows, another rank or the other element type,
// or some of its values replaced (NaN, infinities, extremes, indices just out of range); the
// root's attributes (format, version, the scenario's TOML) kept, dropped or altered. The file
// is written, its scenario read, the run built from it (when it is small: the fuzzer's memory
// is bounded, and run_size.hpp's limits are tested elsewhere) and its state put in, as --resume
// does, then a few steps run. An InputError or ParameterError is the expected answer to bad
// input; any other exception or a sanitizer report (an index out of its range: species,
// tracers, partners) is a bug and crashes the target. The unchanged checkpoint must load: an
// input that changes nothing and is refused aborts the target (the base is stale: write it
// again with the command in tests/fuzz/README.md). Seeds: tests/fuzz/corpus/checkpoint.
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "fuzz_bytes.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/sim/checkpoint.hpp"
#include "peptkit/sim/run_size.hpp"
#include "peptkit/sim/simulation.hpp"

#ifndef PEPTKIT_FUZZ_CHECKPOINT_BASE
#error "PEPTKIT_FUZZ_CHECKPOINT_BASE (the valid checkpoint the target changes) is not defined"
#endif

namespace {

// One dataset of the base checkpoint: its path, element type and values.
struct Item {
    std::string path;
    bool integer = false;
    bool narrow = false;  // a 32-bit integer (species)
    std::vector<hsize_t> shape;
    std::vector<double> reals;
    std::vector<std::int64_t> ints;
    std::size_t size() const { return integer ? ints.size() : reals.size(); }
};

struct Base {
    std::vector<std::string> groups;
    std::vector<Item> items;
    std::string format, scenario, scenario_path, scenario_text;
    std::vector<std::int32_t> version;
    std::vector<std::string> series;  // the output series its /records hold
};

struct Visit {
    std::vector<std::string> groups, datasets;
};

herr_t visit_link(hid_t root, const char* name, const H5L_info_t*, void* data) {
    auto& v = *static_cast<Visit*>(data);
    const hid_t o = H5Oopen(root, name, H5P_DEFAULT);
    if (o < 0) return -1;
    const H5I_type_t type = H5Iget_type(o);
    H5Oclose(o);
    (type == H5I_DATASET ? v.datasets : v.groups).push_back(std::string("/") + name);
    return 0;
}

Base load_base(const std::string& path) {
    Base b;
    const auto f = peptkit::core::h5::File::open(path);
    Visit v;
    const hid_t root = H5Gopen2(f.id(), "/", H5P_DEFAULT);
    if (root < 0 || H5Lvisit(root, H5_INDEX_NAME, H5_ITER_INC, visit_link, &v) < 0) {
        std::fprintf(stderr, "fuzz_checkpoint: cannot list %s\n", path.c_str());
        std::abort();
    }
    H5Gclose(root);
    b.groups = v.groups;
    for (const std::string& p : v.datasets) {
        const auto d = peptkit::core::h5::Dataset::open(f, p);
        Item it;
        it.path = p;
        it.shape = d.shape();
        it.integer = d.type_class() == H5T_INTEGER;
        if (it.integer) {
            const hid_t t = H5Dget_type(d.id());
            it.narrow = H5Tget_size(t) == 4;
            H5Tclose(t);
            it.ints = d.read_all<std::int64_t>();
        } else {
            it.reals = d.read_all<double>();
        }
        b.items.push_back(std::move(it));
    }
    for (const std::string& g : b.groups) {
        if (g.rfind("/records/", 0) != 0) continue;
        std::string s = g.substr(std::strlen("/records/"));
        for (char& c : s) c = c == '.' ? '/' : c;
        b.series.push_back(s);
    }
    const auto r = f.open_group("/");
    b.format = r.string_attribute("format");
    b.version = r.numeric_attribute<std::int32_t>("version");
    b.scenario = r.string_attribute("scenario");
    b.scenario_path = r.string_attribute("scenario_path");
    b.scenario_text = r.string_attribute("scenario_text");
    return b;
}

double odd_real(FuzzBytes& in) {
    static const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                                    std::numeric_limits<double>::infinity(),
                                    -std::numeric_limits<double>::infinity(),
                                    0.0,
                                    -1.0,
                                    1e300,
                                    -1e300,
                                    5e-324,
                                    1e9,
                                    4294967296.0};
    const std::uint8_t k = in.byte();
    return k < 200 ? values[k % std::size(values)] : in.number();
}

std::int64_t odd_int(FuzzBytes& in, std::int64_t n) {
    switch (in.byte() % 10) {
        case 0:
            return -1;
        case 1:
            return n;  // one past the end of an index range
        case 2:
            return n + 1;
        case 3:
            return std::numeric_limits<std::int64_t>::max();
        case 4:
            return std::numeric_limits<std::int64_t>::min();
        case 5:
            return std::int64_t{1} << 31;
        case 6:
            return std::int64_t{1} << 32;
        case 7:
            return 0;
        default:
            return static_cast<std::int64_t>(in.byte()) - 128;
    }
}

// Changes one dataset as the bytes say; false if it is to be left out of the file.
bool change(Item& it, FuzzBytes& in, std::int64_t particles, bool& changed) {
    const std::uint8_t op = in.byte() % 32;
    if (op < 20) return true;
    changed = true;
    const std::size_t row = it.shape.empty() || it.shape[0] == 0
                                ? 1
                                : it.size() / static_cast<std::size_t>(it.shape[0]);
    switch (op) {
        case 20:
            return false;
        case 21:
        case 22: {  // another number of rows, the new ones copies of the last or zeros
            const hsize_t rows = in.byte() % (it.shape.empty() ? 3 : it.shape[0] + 3);
            if (it.shape.empty()) it.shape = {1};
            it.shape[0] = rows;
            const std::size_t n = static_cast<std::size_t>(rows) * row;
            if (it.integer)
                it.ints.resize(n, it.ints.empty() ? 0 : it.ints.back());
            else
                it.reals.resize(n, it.reals.empty() ? 0.0 : it.reals.back());
            return true;
        }
        case 23: {  // the values as one row, or (rows, 1, ...), or a scalar's rank
            const hsize_t n = it.size();
            switch (in.byte() % 3) {
                case 0:
                    it.shape = {n};
                    break;
                case 1:
                    it.shape.insert(it.shape.begin() + 1, 1);
                    break;
                default:
                    if (n > 0) it.shape = {1, n};
                    break;
            }
            return true;
        }
        case 24:  // the other element type
            if (it.integer) {
                it.reals.assign(it.ints.begin(), it.ints.end());
                it.ints.clear();
            } else {
                it.ints.clear();
                for (double x : it.reals) {
                    // What HDF5's conversion gives a value out of int64's range is its own
                    // business; here, a value in range or 0.
                    const bool fits = std::abs(x) < 9.2e18;
                    it.ints.push_back(fits ? static_cast<std::int64_t>(x) : 0);
                }
                it.reals.clear();
            }
            it.integer = !it.integer;
            it.narrow = false;
            return true;
        default: {  // some values replaced
            for (int k = 1 + in.byte() % 4; k > 0 && it.size() > 0; --k) {
                const std::size_t at = in.index(it.size());
                if (it.integer)
                    it.ints[at] = odd_int(in, particles);
                else
                    it.reals[at] = odd_real(in);
            }
            return true;
        }
    }
}

std::string changed_text(const std::string& text, FuzzBytes& in, bool& changed) {
    switch (in.byte() % 16) {
        case 13:
            changed = true;
            return {};
        case 14:
            changed = true;
            return text.substr(0, in.index(text.size() + 1));
        case 15: {
            changed = true;
            std::string t = text;
            for (int k = 1 + in.byte() % 4; k > 0 && !t.empty(); --k) {
                t[in.index(t.size())] = static_cast<char>(in.byte());
            }
            return t;
        }
        default:
            return text;
    }
}

void write_changed(const Base& base, FuzzBytes& in, const std::string& path, bool& changed) {
    std::int64_t particles = 0;
    for (const Item& it : base.items) {
        if (it.path == "/state/radius") particles = static_cast<std::int64_t>(it.size());
    }
    auto f = peptkit::core::h5::File::create(path);
    for (const std::string& g : base.groups) f.create_group(g);
    for (Item it : base.items) {
        if (!change(it, in, particles, changed)) continue;
        if (!it.integer) {
            peptkit::core::h5::Dataset::write(f, it.path, it.shape, it.reals).close();
        } else if (it.narrow) {
            const std::vector<std::int32_t> v(it.ints.begin(), it.ints.end());
            peptkit::core::h5::Dataset::write(f, it.path, it.shape, v).close();
        } else {
            peptkit::core::h5::Dataset::write(f, it.path, it.shape, it.ints).close();
        }
    }
    auto root = f.open_group("/");
    // The root's attributes: 0 and 6-15 kept; 1 no format, 2 another format, 3 another version,
    // 4 two versions, 5 no version.
    const std::uint8_t a = in.byte() % 16;
    if (a >= 1 && a <= 5) changed = true;
    if (a != 1) {
        root.set_attribute("format", a == 2 ? std::string("peptkit DEM checkpoin") : base.format);
    }
    std::vector<std::int32_t> version = base.version;
    if (a == 3) version = {static_cast<std::int32_t>(odd_int(in, base.version.at(0)))};
    if (a == 4) version.push_back(2);
    if (a != 5) root.set_attribute("version", version);
    root.set_attribute("scenario", changed_text(base.scenario, in, changed));
    root.set_attribute("scenario_path", base.scenario_path);
    root.set_attribute("scenario_text", changed_text(base.scenario_text, in, changed));
    f.close();
}

// An expected refusal, unless nothing was changed.
void refused(const char* why, bool changed, bool verbose) {
    if (verbose) std::fprintf(stderr, "fuzz_checkpoint: %s\n", why);
    if (!changed) {
        std::fprintf(stderr, "fuzz_checkpoint: the unchanged base checkpoint %s is refused: %s\n",
                     PEPTKIT_FUZZ_CHECKPOINT_BASE, why);
        std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Base base = load_base(PEPTKIT_FUZZ_CHECKPOINT_BASE);
    static const std::string path = "/tmp/fuzz_checkpoint." + std::to_string(::getpid()) + ".h5";
    // PEPTKIT_FUZZ_VERBOSE=1: what each input gave (to read a crash input's story).
    static const bool verbose = std::getenv("PEPTKIT_FUZZ_VERBOSE") != nullptr;
    FuzzBytes in(data, size);
    bool changed = false;
    try {
        write_changed(base, in, path, changed);
        const peptkit::sim::Scenario s = peptkit::sim::checkpoint_scenario(path);
        if (peptkit::sim::run_size(s).beads <= 2000) {
            peptkit::sim::Simulation sim(s);
            peptkit::sim::read_checkpoint(path, sim, base.series);
            sim.advance(5);
            if (verbose) std::fprintf(stderr, "fuzz_checkpoint: accepted, 5 steps run\n");
        }
    } catch (const peptkit::core::InputError& e) {
        refused(e.what(), changed, verbose);
    } catch (const peptkit::core::ParameterError& e) {
        refused(e.what(), changed, verbose);
    }
    std::remove(path.c_str());
    return 0;
}
