#include "scene/input_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"
#include "core/limits.h"

namespace illum {

namespace {

// Closes the descriptor however the read ends.
struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0)
            ::close(fd);
    }
};

} // namespace

std::filesystem::path resolvedPath(const std::filesystem::path& path) {
    // The throwing forms would throw for a NUL or a name longer than the system allows.
    std::error_code error;
    std::filesystem::path resolved = std::filesystem::weakly_canonical(path, error);
    if (!error)
        return resolved;
    resolved = std::filesystem::absolute(path, error);
    return (error ? path : resolved).lexically_normal();
}

bool isInside(const std::filesystem::path& path, const std::filesystem::path& folder) {
    const std::filesystem::path file = resolvedPath(path), within = resolvedPath(folder);
    auto [stop, rest] = std::mismatch(within.begin(), within.end(), file.begin(), file.end());
    // A trailing separator leaves an empty last element ("/a/b/" is "/", "a", "b", "").
    return stop == within.end() || (std::next(stop) == within.end() && stop->empty());
}

std::string readInputFile(const std::string& path, std::uint64_t maxBytes) {
    SourceLocation where{path, 0, 0, ""};
    // Open first, then ask what was opened: a path checked and then opened could have become a
    // FIFO in between, and reading one would block. O_NONBLOCK keeps the open itself from waiting.
    Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
    if (file.fd < 0)
        throw InputError(where, std::string("cannot open: ") + std::strerror(errno));
    struct stat info {};
    if (::fstat(file.fd, &info) != 0)
        throw InputError(where, std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(info.st_mode))
        throw InputError(where, "is a directory, not a file");
    if (!S_ISREG(info.st_mode))
        throw InputError(where, "is not a regular file");
    const std::string tooLarge = "file is larger than the limit of " + formatBytes(maxBytes) +
                                 "; raise it with --max-file-size";
    if (std::uint64_t(info.st_size) > maxBytes)
        throw InputError(where, tooLarge);
    // Read until the end rather than st_size bytes: a file may grow while it is read, and some
    // (in /proc) say 0 bytes and have more; the limit holds for what is actually read.
    std::string text;
    text.reserve(std::size_t(info.st_size));
    char buffer[1 << 16];
    for (;;) {
        ssize_t n = ::read(file.fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw InputError(where, std::string("read error: ") + std::strerror(errno));
        if (n == 0)
            break;
        if (text.size() + std::size_t(n) > maxBytes)
            throw InputError(where, tooLarge);
        text.append(buffer, std::size_t(n));
    }
    if (text.size() >= 2 &&
        ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF')))
        throw InputError(where, "file is UTF-16; save it as UTF-8");
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
        text.erase(0, 3);
    return text;
}

} // namespace illum
