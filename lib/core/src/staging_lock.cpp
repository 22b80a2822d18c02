#include "peptkit/core/staging_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>

#include "peptkit/core/error.hpp"

namespace peptkit::core {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t token_digits = 16;

// Whether the open `fd` is still the file or folder at `path` (not removed or replaced since it
// was opened).
bool still_at(int fd, const std::string& path) {
    struct stat open_st {
    }, path_st{};
    if (::fstat(fd, &open_st) != 0 || ::lstat(path.c_str(), &path_st) != 0) return false;
    return open_st.st_dev == path_st.st_dev && open_st.st_ino == path_st.st_ino;
}

}  // namespace

std::string unique_token() {
    unsigned char bytes[token_digits / 2];
    std::size_t got = 0;
    while (got < sizeof bytes) {
        const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
        if (n > 0) {
            got += static_cast<std::size_t>(n);
        } else if (errno != EINTR) {
            // No getrandom (an old kernel): the library's source, seeded by the device.
            std::random_device device;
            for (unsigned char& b : bytes) b = static_cast<unsigned char>(device());
            break;
        }
    }
    static constexpr char hex[] = "0123456789abcdef";
    std::string token;
    for (const unsigned char b : bytes) {
        token.push_back(hex[b >> 4]);
        token.push_back(hex[b & 15]);
    }
    return token;
}

bool is_unique_token(const std::string& text) {
    return text.size() == token_digits &&
           text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

StagingLock::~StagingLock() {
    release();
}

StagingLock::StagingLock(StagingLock&& other) noexcept : fd_(other.fd_) {
    other.fd_ = -1;
}

StagingLock& StagingLock::operator=(StagingLock&& other) noexcept {
    if (this != &other) {
        release();
        fd_ = other.fd_;
        other.fd_ = -1;
    }
    return *this;
}

void StagingLock::release() {
    if (fd_ >= 0) ::close(fd_);  // closing the last descriptor drops the lock
    fd_ = -1;
}

StagingLock StagingLock::locked(int fd, const std::string& path, const std::string& display) {
    StagingLock lock;
    lock.fd_ = fd;
    // A cleaner that found the name before the lock was taken may hold it, and then removes the
    // name: wait for it, then make sure the name is still ours.
    int rc;
    while ((rc = ::flock(fd, LOCK_EX)) != 0 && errno == EINTR) {
    }
    // A file system without locks (rare) leaves the name unproven: no cleaner can lock it either,
    // so none removes it.
    if (rc == 0 && !still_at(fd, path)) {
        throw OutputError(display + ": the temporary name " + path +
                          " was removed while it was being made");
    }
    return lock;
}

StagingLock StagingLock::create_file(const std::string& path, const std::string& display) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) {
        throw OutputError(display + ": cannot create the file (" + std::strerror(errno) + ")");
    }
    return locked(fd, path, display);
}

StagingLock StagingLock::create_folder(const std::string& path, const std::string& display) {
    if (::mkdir(path.c_str(), 0777) != 0) {
        throw OutputError(display + ": cannot make the staging folder " + path + " (" +
                          std::strerror(errno) + ")");
    }
    const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) {
        const int err = errno;
        ::rmdir(path.c_str());
        throw OutputError(display + ": cannot open the staging folder " + path + " (" +
                          std::strerror(err) + ")");
    }
    return locked(fd, path, display);
}

void remove_unlocked(const std::string& dir, const std::string& prefix, const std::string& suffix) {
    std::error_code ec;
    for (fs::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() != prefix.size() + token_digits + suffix.size() ||
            name.compare(0, prefix.size(), prefix) != 0 ||
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0 ||
            !is_unique_token(name.substr(prefix.size(), token_digits))) {
            continue;
        }
        const std::string path = it->path().string();
        struct stat st {};
        if (::lstat(path.c_str(), &st) != 0 || !(S_ISREG(st.st_mode) || S_ISDIR(st.st_mode))) {
            continue;  // a link or a special file: not a name we make
        }
        // Read-write where it can be (a lock over NFS needs it), read-only for a folder.
        const int fd = S_ISDIR(st.st_mode)
                           ? ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC | O_NOFOLLOW)
                           : ::open(path.c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
        if (fd < 0) continue;
        // A lock taken at once proves that no run holds it: the owner would until its end.
        if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && still_at(fd, path)) {
            std::error_code ignored;
            if (S_ISDIR(st.st_mode)) {
                fs::remove_all(path, ignored);
            } else {
                fs::remove(path, ignored);
            }
        }
        ::close(fd);
    }
}

}  // namespace peptkit::core
