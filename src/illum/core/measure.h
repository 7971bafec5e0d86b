// Measuring a piece of work as a user would: its wall time and the peak memory it took, by
// running it in a child process (fork) whose high-water resident set is reset at the start.
// In: work that returns bytes. Out: those bytes, milliseconds, peak bytes, or why it failed.
#pragma once

#include <functional>
#include <string>

namespace illum {

struct Measured {
    bool ok = false;
    bool timedOut = false;
    bool inputError = false; // work() threw InputError or UsageError: the user's mistake
    std::string result;      // what work() returned, or the error message
    double ms = 0;           // work()'s own wall time, in the child
    double peakBytes = 0;    // the child's peak resident memory above what it had at the start
};

/// Runs work() in a forked child; kills it after `timeoutSeconds`, and when this process dies.
Measured measureInChild(const std::function<std::string()>& work, double timeoutSeconds);

} // namespace illum
