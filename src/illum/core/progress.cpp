#include "core/progress.h"

#include <chrono>

namespace illum {

namespace {

constexpr double kFirstLook = 0.5;   // seconds before the line may appear
constexpr double kLongRender = 2;    // seconds a render must look like taking to get a line
constexpr double kRedrawEvery = 0.2; // seconds between two drawings

double steadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace

ProgressLine::ProgressLine(std::FILE* out, Clock clock, double tick)
    : m_out(out), m_clock(clock ? std::move(clock) : Clock(steadySeconds)), m_start(m_clock()),
      m_nextDraw(m_start + kFirstLook), m_ticker([this, tick] { redrawUntilFinished(tick); }) {}

ProgressLine::~ProgressLine() {
    finish();
}

std::string ProgressLine::text(std::int64_t done, std::int64_t total, double elapsed) {
    if (elapsed < kFirstLook)
        return "";
    const double fraction = total > 0 ? double(std::min(done, total)) / double(total) : 0;
    char line[96];
    if (fraction <= 0) {
        if (elapsed < kLongRender)
            return "";
        std::snprintf(line, sizeof line, "illum: rendering 0%% (%.0f s)", elapsed);
        return line;
    }
    const double expected = elapsed / fraction;
    if (expected < kLongRender)
        return "";
    std::snprintf(line, sizeof line, "illum: rendering %.0f%% (%.0f s, about %.0f s left)",
                  100 * fraction, elapsed, expected - elapsed);
    return line;
}

void ProgressLine::expect(std::int64_t items) {
    m_total += items;
}

void ProgressLine::done(std::int64_t items) {
    m_done += items;
    if (m_clock() >= m_nextDraw.load(std::memory_order_relaxed))
        draw();
}

void ProgressLine::draw() {
    std::unique_lock lock(m_drawing, std::try_to_lock);
    if (!lock.owns_lock())
        return; // another thread is drawing it
    const double now = m_clock();
    m_nextDraw = now + kRedrawEvery;
    const std::string line = text(m_done, m_total, now - m_start);
    if (line.empty())
        return;
    // \r back to the start of the line, \x1b[K (ANSI) erases what a longer line left behind.
    std::fprintf(m_out, "\r%s\x1b[K", line.c_str());
    std::fflush(m_out);
    m_drawn = true;
}

void ProgressLine::redrawUntilFinished(double tick) {
    std::unique_lock lock(m_ticking);
    while (!m_finishing.wait_for(lock, std::chrono::duration<double>(tick),
                                 [this] { return m_finished; }))
        if (m_clock() >= m_nextDraw.load(std::memory_order_relaxed))
            draw();
}

void ProgressLine::finish() {
    {
        std::lock_guard lock(m_ticking);
        m_finished = true;
    }
    m_finishing.notify_one();
    if (m_ticker.joinable())
        m_ticker.join();
    std::lock_guard lock(m_drawing);
    if (m_drawn) {
        std::fprintf(m_out, "\r\x1b[K");
        std::fflush(m_out);
        m_drawn = false;
    }
}

} // namespace illum
