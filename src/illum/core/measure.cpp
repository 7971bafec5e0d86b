#include "core/measure.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <malloc.h>
#include <new>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.h"

namespace illum {

namespace {

// The child's first byte: how work() ended.
constexpr char kFailed = 0, kOk = 1, kInputError = 2;

// A field of /proc/self/status in bytes, such as VmRSS (resident now) or VmHWM (its peak).
double statusBytes(const std::string& field) {
    std::ifstream status("/proc/self/status");
    for (std::string name; status >> name;) {
        double kib = 0;
        if (name == field + ":" && status >> kib)
            return kib * 1024;
        status.ignore(1 << 12, '\n');
    }
    return 0;
}

void writeAll(int fd, const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        ssize_t n = ::write(fd, p, size);
        if (n <= 0)
            return;
        p += n;
        size -= std::size_t(n);
    }
}

} // namespace

Measured measureInChild(const std::function<std::string()>& work, double timeoutSeconds) {
    Measured m;
    int fds[2];
    if (::pipe(fds) != 0) {
        m.result = std::strerror(errno);
        return m;
    }
    // Free heap pages the child could reuse without growing its resident set go back first.
    ::malloc_trim(0);
    const auto start = std::chrono::steady_clock::now();
    const pid_t parent = ::getpid();
    pid_t child = ::fork();
    if (child == 0) {
        // A child outliving its parent would go on rendering, and write the output, after the
        // parent was killed or timed out.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent)
            ::_exit(1);
        ::close(fds[0]);
        // Reset the peak resident set to the current one (Linux: "5" to clear_refs).
        std::ofstream("/proc/self/clear_refs") << "5";
        const double baseline = statusBytes("VmRSS");
        char ok = kOk;
        std::string out;
        const auto begin = std::chrono::steady_clock::now();
        try {
            out = work();
        } catch (const InputError& e) {
            ok = kInputError;
            out = e.what();
        } catch (const UsageError& e) {
            ok = kInputError;
            out = e.what();
        } catch (const std::bad_alloc&) {
            ok = kFailed;
            out = "out of memory";
        } catch (const std::exception& e) {
            ok = kFailed;
            out = e.what();
        }
        double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
                .count();
        double peak = std::max(0.0, statusBytes("VmHWM") - baseline);
        writeAll(fds[1], &ok, 1);
        writeAll(fds[1], &ms, sizeof ms);
        writeAll(fds[1], &peak, sizeof peak);
        writeAll(fds[1], out.data(), out.size());
        ::_exit(0);
    }
    ::close(fds[1]);
    if (child < 0) {
        ::close(fds[0]);
        m.result = std::strerror(errno);
        return m;
    }
    std::string received;
    char buffer[1 << 16];
    for (;;) {
        double left =
            timeoutSeconds -
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        pollfd p{fds[0], POLLIN, 0};
        // At most a minute a wait: a timeout of 1e300 seconds would overflow poll's int.
        if (left <= 0 || ::poll(&p, 1, int(std::min(left, 60.0) * 1000) + 1) == 0) {
            ::kill(child, SIGKILL);
            m.timedOut = true;
            break;
        }
        ssize_t n = ::read(fds[0], buffer, sizeof buffer);
        if (n <= 0)
            break;
        received.append(buffer, std::size_t(n));
    }
    ::close(fds[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    if (m.timedOut) {
        m.result = "timed out";
    } else if (received.size() < 1 + 2 * sizeof(double)) {
        m.result = WIFSIGNALED(status)
                       ? std::string("killed by signal ") + strsignal(WTERMSIG(status))
                       : "ended without a result";
    } else {
        m.ok = received[0] == kOk;
        m.inputError = received[0] == kInputError;
        std::memcpy(&m.ms, received.data() + 1, sizeof m.ms);
        std::memcpy(&m.peakBytes, received.data() + 1 + sizeof m.ms, sizeof m.peakBytes);
        m.result = received.substr(1 + 2 * sizeof(double));
    }
    return m;
}

} // namespace illum
