#include "peptkit/core/resource_limits.hpp"

#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::core {

namespace {

// MemAvailable of /proc/meminfo in bytes, or none.
std::uint64_t meminfo_available() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::uint64_t kib = 0;
    std::string unit;
    while (in >> key >> kib) {
        std::getline(in, unit);
        if (key == "MemAvailable:") return kib * 1024;
    }
    return std::numeric_limits<std::uint64_t>::max();
}

// One number from a cgroup file ("max" or unreadable: none).
std::uint64_t cgroup_value(const std::string& path) {
    std::ifstream in(path);
    std::string text;
    if (!(in >> text) || text == "max") return std::numeric_limits<std::uint64_t>::max();
    try {
        return std::stoull(text);
    } catch (const std::exception&) {
        return std::numeric_limits<std::uint64_t>::max();
    }
}

// The process's cgroup (v2) folder, from /proc/self/cgroup's "0::/PATH".
std::string cgroup_folder() {
    std::ifstream in("/proc/self/cgroup");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("0::", 0) == 0) return "/sys/fs/cgroup" + line.substr(3);
    }
    return {};
}

void lower_budget(MemoryBudget& b, std::uint64_t bytes, const char* source) {
    if (bytes < b.bytes) {
        b.bytes = bytes;
        b.source = source;
    }
}

}  // namespace

MemoryBudget memory_budget() {
    MemoryBudget b;
    b.source = "no limit known";
    lower_budget(b, meminfo_available(), "available memory (MemAvailable of /proc/meminfo)");
    for (const auto& [resource, name] :
         {std::pair{RLIMIT_AS, "the address-space limit (ulimit -v)"},
          std::pair{RLIMIT_DATA, "the data-segment limit (ulimit -d)"}}) {
        rlimit r{};
        if (::getrlimit(resource, &r) == 0 && r.rlim_cur != RLIM_INFINITY) {
            lower_budget(b, static_cast<std::uint64_t>(r.rlim_cur), name);
        }
    }
    const std::string folder = cgroup_folder();
    if (!folder.empty()) {
        const std::uint64_t max = cgroup_value(folder + "/memory.max");
        if (max != std::numeric_limits<std::uint64_t>::max()) {
            const std::uint64_t used = cgroup_value(folder + "/memory.current");
            const std::uint64_t left =
                used == std::numeric_limits<std::uint64_t>::max() || used > max ? 0 : max - used;
            lower_budget(b, left, "the memory left under the cgroup's memory.max");
        }
    }
    return b;
}

std::string format_bytes(double bytes) {
    static constexpr const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
    std::size_t u = 0;
    while (bytes >= 1000.0 && u + 1 < std::size(units)) {
        bytes /= 1000.0;
        ++u;
    }
    return (u == 0 ? format_g(bytes, 6) : format_g(bytes, 3)) + " " + units[u];
}

std::string format_bytes(std::uint64_t bytes) {
    return format_bytes(static_cast<double>(bytes));
}

std::string memory_shortfall(double bytes, const MemoryBudget& budget) {
    if (bytes <= static_cast<double>(budget.bytes)) return {};
    return format_bytes(bytes) + ", more than the " + format_bytes(budget.bytes) + " of " +
           budget.source;
}

std::uint64_t checked_count(const CountSource& source, std::uint64_t count,
                            std::uint64_t stored_bytes, std::uint64_t file_bytes,
                            std::uint64_t memory_bytes, const MemoryBudget& budget) {
    const auto fail = [&](const std::string& what) {
        const std::string head = (source.where.empty() ? std::string() : source.where + ": ") +
                                 std::to_string(count) + " " + source.what;
        throw InputError::in_file(source.file, head + what);
    };
    // Products in double: exact enough for a bound, and never overflowing.
    const double n = static_cast<double>(count);
    if (file_bytes != unknown_size && stored_bytes > 0 &&
        n * static_cast<double>(stored_bytes) > static_cast<double>(file_bytes)) {
        fail(" of at least " + format_bytes(stored_bytes) + " each need " +
             format_bytes(n * static_cast<double>(stored_bytes)) + ", but the file has " +
             format_bytes(file_bytes) + " for them (a corrupt or truncated file?)");
    }
    const std::string short_of = memory_shortfall(n * static_cast<double>(memory_bytes), budget);
    if (!short_of.empty()) {
        fail(" of " + format_bytes(memory_bytes) + " each would take " + short_of +
             " (read a part of the file, or run where there is more memory)");
    }
    return count;
}

std::uint64_t checked_count(const CountSource& source, std::uint64_t count,
                            std::uint64_t stored_bytes, std::uint64_t file_bytes,
                            std::uint64_t memory_bytes) {
    return checked_count(source, count, stored_bytes, file_bytes, memory_bytes, memory_budget());
}

std::string read_file_within(const std::string& path, std::uint64_t max_bytes,
                             const std::string& what) {
    const auto too_large = [&] {
        return InputError::in_file(path, "more than " + format_bytes(max_bytes) +
                                             ": too large for " + what +
                                             " (a device, or the wrong file?)");
    };
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
        throw InputError::in_file(path, "is a directory, not " + what);
    }
    const std::uint64_t size = regular_file_size(path);
    if (size != unknown_size && size > max_bytes) throw too_large();
    const std::uint64_t want = size != unknown_size ? size : max_bytes;
    const std::string short_of = memory_shortfall(static_cast<double>(want), memory_budget());
    if (!short_of.empty()) {
        throw InputError::in_file(path, "reading it would take " + short_of);
    }
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        throw InputError::in_file(path, std::string("cannot open: ") + std::strerror(errno));
    }
    std::string text;
    char block[65536];
    for (;;) {
        const std::size_t got = std::fread(block, 1, sizeof block, f);
        text.append(block, got);
        if (text.size() > max_bytes) {
            std::fclose(f);
            throw too_large();
        }
        if (got < sizeof block) break;
    }
    const bool failed = std::ferror(f) != 0;
    const int error = errno;
    std::fclose(f);
    if (failed) {
        throw InputError::in_file(path, std::string("cannot read: ") + std::strerror(error));
    }
    return text;
}

std::uint64_t regular_file_size(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return unknown_size;
    return static_cast<std::uint64_t>(st.st_size);
}

}  // namespace peptkit::core
