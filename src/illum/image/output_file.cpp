#include "image/output_file.h"

#include <cerrno>
#include <climits>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

#include "core/error.h"

namespace illum {

namespace {

std::string folderOf(const std::string& path) {
    std::string folder = std::filesystem::path(path).parent_path().string();
    return folder.empty() ? "." : folder;
}

// The file `path` names through any symbolic links, as open() would find it. Writing through a
// link replaces its target and keeps the link, as an editor does; renaming over the link itself
// would turn -o /dev/stdout into a PNG where that link was.
std::filesystem::path throughLinks(const std::string& path) {
    std::filesystem::path file = path;
    std::error_code error;
    for (int hops = 0; hops < 40 && std::filesystem::is_symlink(file, error); ++hops) {
        const std::filesystem::path target = std::filesystem::read_symlink(file, error);
        file = target.is_absolute() ? target : file.parent_path() / target;
    }
    return file;
}

// The temporary name beside `target`: "NAME.tmp-PID", with NAME cut short where the whole would
// pass the longest name the folder allows (an output's name may be that long itself).
std::string temporaryName(const std::string& target, long nameMax) {
    const std::filesystem::path path(target);
    const std::string suffix = ".tmp-" + std::to_string(::getpid());
    std::string name = path.filename().string();
    if (nameMax > 0 && name.size() + suffix.size() > std::size_t(nameMax))
        name.resize(std::size_t(nameMax) - std::min(suffix.size(), std::size_t(nameMax)));
    return (path.parent_path() / (name + suffix)).string();
}

// Why `target` cannot be named, if its length is the reason: its file name longer than its
// folder allows, or the whole path longer than the system's PATH_MAX. Found only when the
// finished image is linked in, this once cost a whole render.
std::string nameTooLong(const std::string& target, long nameMax) {
    const std::string name = std::filesystem::path(target).filename().string();
    if (nameMax > 0 && name.size() > std::size_t(nameMax))
        return "the file name is " + std::to_string(name.size()) + " bytes, more than the " +
               std::to_string(nameMax) + " its folder allows";
    if (target.size() >= PATH_MAX)
        return "the path is " + std::to_string(target.size()) + " bytes, more than the " +
               std::to_string(PATH_MAX - 1) + " the system allows";
    return "";
}

// The ways open(O_TMPFILE) says the file system or kernel cannot make unnamed files.
bool noTmpfile(int error) {
    return error == EOPNOTSUPP || error == EISDIR || error == EINVAL;
}

} // namespace

OutputFile::OutputFile(std::string path)
    : m_path(std::move(path)), m_target(throughLinks(m_path).string()) {
    auto cannotWrite = [&](const std::string& reason) {
        return UsageError("cannot write " + excerpt(m_path, kQuotedPath) + ": " + reason);
    };
    if (m_path.empty())
        throw UsageError("the output path is empty");
    m_nameMax = ::pathconf(folderOf(m_target).c_str(), _PC_NAME_MAX); // -1 where unknown
    if (const std::string reason = nameTooLong(m_target, m_nameMax); !reason.empty())
        throw cannotWrite(reason);
    // Only a regular file is ever replaced: renaming over a device or a FIFO (-o /dev/null,
    // run as root) would put an image where the device was.
    if (struct stat info{}; ::lstat(m_target.c_str(), &info) == 0 && !S_ISREG(info.st_mode))
        throw cannotWrite(S_ISDIR(info.st_mode)   ? std::strerror(EISDIR)
                          : S_ISLNK(info.st_mode) ? std::strerror(ELOOP)
                                                  : "not a regular file");
    int fd = ::open(folderOf(m_target).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd < 0 && noTmpfile(errno)) {
        m_tempPath = temporaryName(m_target, m_nameMax);
        fd = ::open(m_tempPath.c_str(), O_CREAT | O_TRUNC | O_WRONLY | O_CLOEXEC, 0666);
    }
    if (fd < 0 || !(m_file = ::fdopen(fd, "wb"))) {
        std::string reason = std::strerror(errno);
        if (fd >= 0)
            ::close(fd);
        if (!m_tempPath.empty())
            std::remove(m_tempPath.c_str());
        throw cannotWrite(reason);
    }
}

OutputFile::~OutputFile() {
    discard();
}

void OutputFile::discard() {
    if (m_file) {
        std::fclose(std::exchange(m_file, nullptr));
        if (!m_tempPath.empty())
            std::remove(m_tempPath.c_str());
    }
}

void OutputFile::commit() {
    if (!m_file)
        throw std::logic_error("OutputFile::commit twice");
    if (std::fflush(m_file) != 0 || ::fsync(fileno(m_file)) != 0) {
        const std::string reason = std::strerror(errno);
        discard();
        throw std::runtime_error("cannot write " + excerpt(m_path, kQuotedPath) + ": " + reason);
    }
    // The file it replaces keeps its permissions (a render kept private at 0600 stays so), as
    // an editor's save does, but not setuid, setgid or sticky, as cp leaves them; a new one has
    // the umask's.
    if (struct stat previous{}; ::stat(m_target.c_str(), &previous) == 0)
        ::fchmod(fileno(m_file), previous.st_mode & 0777);
    bool placed;
    if (m_tempPath.empty()) {
        // Give the unnamed file a name: OUT itself if there is none yet; otherwise a temporary
        // name that is at once renamed over OUT (rename replaces atomically; link cannot). Only
        // a kill between those two calls can leave "OUT.tmp-PID" behind.
        const std::string self = "/proc/self/fd/" + std::to_string(fileno(m_file));
        placed =
            ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, m_target.c_str(), AT_SYMLINK_FOLLOW) == 0;
        if (!placed && errno == EEXIST) {
            m_tempPath = temporaryName(m_target, m_nameMax);
            std::remove(m_tempPath.c_str()); // a leftover of an earlier process with this pid
            placed = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, m_tempPath.c_str(),
                              AT_SYMLINK_FOLLOW) == 0 &&
                     std::rename(m_tempPath.c_str(), m_target.c_str()) == 0;
        }
    } else {
        placed = std::rename(m_tempPath.c_str(), m_target.c_str()) == 0;
    }
    std::string reason = placed ? "" : std::strerror(errno);
    if (std::fclose(std::exchange(m_file, nullptr)) != 0 && placed)
        reason = std::strerror(errno);
    if (!m_tempPath.empty() && !placed)
        std::remove(m_tempPath.c_str());
    if (!reason.empty())
        throw std::runtime_error("cannot write " + excerpt(m_path, kQuotedPath) + ": " + reason);
}

void checkOutputPath(const std::string& path) {
    OutputFile probe(path); // destroyed uncommitted: nothing is left
}

void checkNotAnInput(const std::vector<std::string>& inputs, const std::string& path,
                     const std::string& what, const std::string& advice) {
    std::error_code error;
    for (const std::string& input : inputs)
        if (std::filesystem::equivalent(input, path, error))
            throw UsageError(what + " " + excerpt(path, kQuotedPath) +
                             " is one of the scene's inputs (" + excerpt(input, kQuotedPath) + ")" +
                             advice);
}

} // namespace illum
