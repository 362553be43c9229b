// thread_clock_check: does this machine's per-thread CPU clock jump? The think-time logs
// (--think-log) measure each cycle with CLOCK_THREAD_CPUTIME_ID. On a virtual machine that
// clock can advance by a whole scheduler quantum between two reads a few nanoseconds apart;
// such a cycle then shows ~100 ms of "thinking" that no code path spent. This busy loop reads
// the thread clock and the monotonic clock back to back and reports every jump.
//
//   thread_clock_check [SECONDS]     default 60; run it beside the load of a match
//
// The last line is a summary of key=value pairs.
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {
double nowMs(clockid_t clock) {
    timespec t{};
    clock_gettime(clock, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}
}  // namespace

int main(int argc, char** argv) {
    double seconds = 60.0;
    if (argc > 2 || (argc == 2 && (seconds = std::atof(argv[1])) <= 0.0)) {
        std::fprintf(stderr, "usage: thread_clock_check [SECONDS > 0]\n");
        return 2;
    }
    constexpr double kJumpMs = 20.0;  // far above any two back-to-back reads
    const double start = nowMs(CLOCK_MONOTONIC);
    double prev_cpu = nowMs(CLOCK_THREAD_CPUTIME_ID);
    double prev_wall = start;
    long reads = 0, jumps = 0, jumps_without_wall = 0;
    double max_jump = 0.0;
    while (prev_wall - start < seconds * 1e3) {
        const double cpu = nowMs(CLOCK_THREAD_CPUTIME_ID);
        const double wall = nowMs(CLOCK_MONOTONIC);
        ++reads;
        const double d_cpu = cpu - prev_cpu, d_wall = wall - prev_wall;
        if (d_cpu > kJumpMs) {
            ++jumps;
            // More thread time than wall time passed: the clock, not the thread.
            if (d_wall < 0.5 * d_cpu) ++jumps_without_wall;
            if (d_cpu > max_jump) max_jump = d_cpu;
            std::printf("jump: thread %.3f ms, wall %.3f ms, at %.1f s\n", d_cpu, d_wall,
                        (wall - start) / 1e3);
        }
        prev_cpu = cpu;
        prev_wall = wall;
    }
    std::printf("reads=%ld jumps=%ld jumps_without_wall_time=%ld max_jump_ms=%.3f\n", reads, jumps,
                jumps_without_wall, max_jump);
    return 0;
}
