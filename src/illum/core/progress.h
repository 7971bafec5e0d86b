// How far a render has got, for a progress line on a terminal: each visibility algorithm counts
// the items of its main pass (tiles, bands of rows, rows) as it finishes them.
// In: counts, from any worker thread. Out: what the listener makes of them (the CLI's line).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace illum {

/// Told how much work a render has and how much is done; it never sees an image, so it cannot
/// change one. Thread-safe: done() is called from the worker threads.
class Progress {
public:
    virtual ~Progress() = default;
    /// `items` more to do: a pass begins (a render of two passes says so twice).
    virtual void expect(std::int64_t items) = 0;
    /// `items` more are done.
    virtual void done(std::int64_t items = 1) = 0;
};

/// The progress line: "illum: rendering 45% (6 s, about 7 s left)", redrawn in place at most
/// five times a second, only once the render has run half a second and looks like it will take
/// more than 2 s in all; erased when the render ends. A thread of its own redraws it every
/// `tick` seconds too, so that the work before the main pass (binning, a BVH, shadow maps),
/// which counts no item, shows as "rendering 0% (9 s)" once it has taken 2 s.
class ProgressLine final : public Progress {
public:
    using Clock = std::function<double()>; ///< seconds since some fixed moment

    /// Draws on `out`; the clock is the steady clock unless a test gives its own (and its own
    /// `tick`, in the steady clock's seconds).
    explicit ProgressLine(std::FILE* out, Clock clock = {}, double tick = 0.2);
    ~ProgressLine() override;
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    void expect(std::int64_t items) override;
    void done(std::int64_t items = 1) override;
    /// Stops the redrawing and erases the line, if one was drawn.
    void finish();

    /// What the line says with `done` of `total` items finished after `elapsed` seconds (0 of
    /// 0: no pass has begun); empty while the render looks short (under 2 s expected) or has run
    /// less than half a second.
    static std::string text(std::int64_t done, std::int64_t total, double elapsed);

private:
    void draw();
    void redrawUntilFinished(double tick);
    std::FILE* m_out;
    Clock m_clock;
    double m_start;
    std::atomic<std::int64_t> m_total{0}, m_done{0};
    std::atomic<double> m_nextDraw;
    std::mutex m_drawing;
    bool m_drawn = false;
    std::mutex m_ticking;
    std::condition_variable m_finishing;
    bool m_finished = false;
    std::thread m_ticker; // last: it starts once the rest is made
};

} // namespace illum
