// Limits on what a number read from a file, a header or a scenario may make a program allocate.
//
// A count read from a file (frames, atoms, particles, vertices) is checked before anything is
// allocated for it, twice:
//  - against the file: COUNT items of at least STORED bytes each must fit in the bytes the file
//    has (left) for them; a count the file cannot hold is a corrupt or crafted header, refused
//    as an InputError naming the file, the place and the count;
//  - against memory: COUNT items of MEMORY bytes each must fit in the memory budget, the least
//    of the memory the machine has available now (MemAvailable of /proc/meminfo), the process's
//    limits (RLIMIT_AS, RLIMIT_DATA: `ulimit -v`, `ulimit -d`) and its cgroup's (memory.max
//    less memory.current, cgroup v2), so that a count the file may hold but the machine cannot
//    is refused with what it would need instead of ending in std::bad_alloc or the kernel's
//    out-of-memory killer (which may take other users' processes with it).
// Estimates made before a long computation (a scenario's beads) use the same budget
// (check_memory). Every reader calls these; no reader writes its own limit.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace peptkit::core {

// The memory this process may still take, and where that bound comes from.
struct MemoryBudget {
    std::uint64_t bytes = std::numeric_limits<std::uint64_t>::max();
    std::string source;  // "available memory (MemAvailable)", "the address-space limit (ulimit -v)"
};

// The budget as the machine and the process's limits give it now (read afresh on every call).
MemoryBudget memory_budget();

// "1.1 MB", "2.2 GB", "512 B" (decimal units, three significant digits).
std::string format_bytes(std::uint64_t bytes);
std::string format_bytes(double bytes);

// What a count is and where it was read from, for the messages:
// "FILE: WHERE: 30000000 frames ...".
struct CountSource {
    std::string file;   // the file's name as the user gave it
    std::string where;  // the dataset, "line 12" or the key; "" : the file as a whole
    std::string what;   // the items, plural: "frames", "atoms"
};

// The bytes a file has, for the check against it: unknown (no check) for a pipe or a stream.
inline constexpr std::uint64_t unknown_size = std::numeric_limits<std::uint64_t>::max();

// Checks `count` items read from a file before anything is allocated for them: each takes at
// least `stored_bytes` bytes of the file, which has `file_bytes` for them (unknown_size: not
// checked), and `memory_bytes` bytes of memory, which must fit in `budget`. Returns the count.
// Throws InputError: "FILE: WHERE: 30000000 frames of at least 24 B each need 720 MB, but the
// file has 1.1 MB for them (a corrupt or truncated file?)", or "... would take 7.2 GB of
// memory, more than the 2 GB of available memory (MemAvailable)".
std::uint64_t checked_count(const CountSource& source, std::uint64_t count,
                            std::uint64_t stored_bytes, std::uint64_t file_bytes,
                            std::uint64_t memory_bytes, const MemoryBudget& budget);
std::uint64_t checked_count(const CountSource& source, std::uint64_t count,
                            std::uint64_t stored_bytes, std::uint64_t file_bytes,
                            std::uint64_t memory_bytes);

// An estimate of `bytes` against the budget: "" if it fits, otherwise what is missing
// ("7.2 GB, more than the 2 GB of available memory (MemAvailable)") for the caller's message.
std::string memory_shortfall(double bytes, const MemoryBudget& budget);

// The whole of a file read into memory, refused if it holds more than `max_bytes` (`what` names
// it: "a scenario"): a device such as /dev/zero, or the wrong file, would otherwise be read
// until memory runs out. Regular files are checked by their size first, pipes and devices as
// they are read (at most max_bytes + 1 bytes). The memory budget is checked too. Throws
// InputError naming the file ("cannot open", "more than 16 MB: too large for a scenario ...").
std::string read_file_within(const std::string& path, std::uint64_t max_bytes,
                             const std::string& what);

// The size of a regular file in bytes, unknown_size for anything else (a pipe, a device) or a
// path that cannot be examined.
std::uint64_t regular_file_size(const std::string& path);

}  // namespace peptkit::core
