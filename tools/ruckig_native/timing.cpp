// The native Ruckig side of tools/timing.py (issue 20): Ruckig 0.19.4 (downloaded and built
// by tools/ruckig_native.sh, never in this repository) with fixed-DOF templates Ruckig<1>,
// <3>, <6>, <7>, timed as the CLI times ours (`--timing R`): the fastest of R calls of
// `calculate` on one instance, into a trajectory it keeps, measured with steady_clock.
//
// usage: timing R < inputs > outputs
// One input per line: the DOF count N, then N values each of current position, velocity,
// acceleration, target position, velocity, acceleration, max velocity, acceleration, jerk
// (whitespace-separated, read with strtod: shortest round-trip decimals come in bit-exact).
// One output per line: the fastest time [ns] and the duration [s], or `-1` and Ruckig's
// result code when it fails.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include <ruckig/ruckig.hpp>

namespace {

constexpr double CYCLE = 0.001;
constexpr size_t FIELDS = 9;
constexpr size_t MAX_DOFS = 7;

// One calculation, not inlined, so that callgrind can count it alone
// (--toggle-collect='*measured_calculation*').
template<size_t N>
__attribute__((noinline)) ruckig::Result measured_calculation(ruckig::Ruckig<N>& otg,
                                                              const ruckig::InputParameter<N>& in,
                                                              ruckig::Trajectory<N>& traj) {
    return otg.calculate(in, traj);
}

template<size_t N>
void run(const double* f, unsigned reps) {
    static ruckig::Ruckig<N> otg(CYCLE);
    static ruckig::Trajectory<N> traj;
    ruckig::InputParameter<N> in;
    for (size_t i = 0; i < N; ++i) {
        in.current_position[i] = f[0 * N + i];
        in.current_velocity[i] = f[1 * N + i];
        in.current_acceleration[i] = f[2 * N + i];
        in.target_position[i] = f[3 * N + i];
        in.target_velocity[i] = f[4 * N + i];
        in.target_acceleration[i] = f[5 * N + i];
        in.max_velocity[i] = f[6 * N + i];
        in.max_acceleration[i] = f[7 * N + i];
        in.max_jerk[i] = f[8 * N + i];
    }
    auto best = std::chrono::nanoseconds::max();
    ruckig::Result res = ruckig::Result::Working;
    for (unsigned r = 0; r < reps; ++r) {
        const auto start = std::chrono::steady_clock::now();
        res = measured_calculation(otg, in, traj);
        const auto stop = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start));
    }
    if (res < 0) {
        std::printf("-1 %d\n", static_cast<int>(res));
    } else {
        std::printf("%lld %.17g\n", static_cast<long long>(best.count()), traj.get_duration());
    }
}

}  // namespace

int main(int argc, char** argv) {
    const unsigned reps = argc > 1 ? static_cast<unsigned>(std::strtoul(argv[1], nullptr, 10)) : 1;
    if (argc != 2 || reps == 0) {
        std::fprintf(stderr, "usage: timing R < inputs > outputs\n");
        return 2;
    }
    char buf[1 << 14];
    double f[FIELDS * MAX_DOFS];
    unsigned lineno = 0;
    while (std::fgets(buf, sizeof buf, stdin)) {
        ++lineno;
        char* p = buf;
        char* end = nullptr;
        const unsigned long n = std::strtoul(p, &end, 10);
        if (end == p) continue;  // (a blank line)
        p = end;
        size_t k = 0;
        for (; k < FIELDS * n && k < FIELDS * MAX_DOFS; ++k) {
            f[k] = std::strtod(p, &end);
            if (end == p) break;
            p = end;
        }
        if (k != FIELDS * n || (n != 1 && n != 3 && n != 6 && n != 7)) {
            std::fprintf(stderr, "line %u: expected 1, 3, 6 or 7 DOFs and 9 values each\n", lineno);
            return 1;
        }
        switch (n) {
            case 1: run<1>(f, reps); break;
            case 3: run<3>(f, reps); break;
            case 6: run<6>(f, reps); break;
            default: run<7>(f, reps); break;
        }
    }
    return 0;
}
