#include "peptkit/core/input_head.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>

namespace peptkit::core {

namespace {

// A pipe's stream and the bytes already read from it.
struct Kept {
    std::FILE* file = nullptr;
    std::string head;
};

// The pipes whose heads were read and whose readers have not yet opened them. A process-wide
// table because a pipe is a process-wide thing: whoever opens the path next must get its bytes.
std::mutex g_mutex;
std::map<std::string, Kept>& kept() {
    static std::map<std::string, Kept> table;
    return table;
}

bool is_regular(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// A stream that gives `head` and then what is left in `file` (fopencookie).
struct Replay {
    std::string head;
    std::size_t at = 0;
    std::FILE* file = nullptr;
};

ssize_t replay_read(void* cookie, char* buffer, std::size_t size) {
    auto& r = *static_cast<Replay*>(cookie);
    if (r.at < r.head.size()) {
        const std::size_t n = std::min(size, r.head.size() - r.at);
        std::memcpy(buffer, r.head.data() + r.at, n);
        r.at += n;
        return static_cast<ssize_t>(n);
    }
    const std::size_t n = std::fread(buffer, 1, size, r.file);
    return n == 0 && std::ferror(r.file) ? -1 : static_cast<ssize_t>(n);
}

// A pipe cannot be sought in: said as the pipe itself would say it.
int replay_seek(void*, off64_t*, int) {
    errno = ESPIPE;
    return -1;
}

int replay_close(void* cookie) {
    auto* r = static_cast<Replay*>(cookie);
    const int rc = std::fclose(r->file);
    delete r;
    return rc;
}

}  // namespace

std::string input_head(const std::string& path, std::size_t max_bytes) {
    const bool regular = is_regular(path);
    std::lock_guard<std::mutex> lock(g_mutex);
    if (!regular) {
        const auto it = kept().find(path);
        if (it != kept().end()) return it->second.head.substr(0, max_bytes);
    }
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) return {};
    std::string head(max_bytes, '\0');
    head.resize(std::fread(head.data(), 1, head.size(), f));
    if (regular) {
        std::fclose(f);
    } else {
        kept()[path] = Kept{f, head};
    }
    return head;
}

std::FILE* open_input(const std::string& path) {
    {
        std::lock_guard<std::mutex> lock(g_mutex);
        const auto it = kept().find(path);
        if (it != kept().end()) {
            auto* replay = new Replay{std::move(it->second.head), 0, it->second.file};
            kept().erase(it);
            cookie_io_functions_t io{};
            io.read = replay_read;
            io.seek = replay_seek;
            io.close = replay_close;
            std::FILE* stream = ::fopencookie(replay, "rb", io);
            if (stream == nullptr) {
                const int err = errno;
                std::fclose(replay->file);
                delete replay;
                errno = err;
            }
            return stream;
        }
    }
    return std::fopen(path.c_str(), "rb");
}

}  // namespace peptkit::core
