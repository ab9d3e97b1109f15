// The Ruckig side of the on-target benchmark (issue 20): Ruckig 0.19.4 (downloaded by
// tools/ruckig_arm.sh, never in this repository) with fixed-DOF templates on the input set
// of firmware/bench-inputs (inputs.h), measured as firmware/bench measures otg: SysTick on
// the 25 MHz core clock under QEMU's -icount shift=0 (40 instructions per tick, checked by
// the calibration line), each call repeated REPS times, one result line per DOF count on
// the semihosting console in the same format.
#include <cstddef>
#include <cstdint>
#include <new>

#include <ruckig/ruckig.hpp>

#include "inputs.h"

namespace {

constexpr unsigned REPS = 4;
constexpr uint32_t INSTRUCTIONS_PER_TICK = 40;
constexpr unsigned STEP_INPUTS = 8;
constexpr unsigned MAX_STEPS = 2000;
constexpr unsigned MAX_INPUTS = 256;
constexpr unsigned FIXED_INPUTS = 80;
constexpr double CYCLE = 0.001;
constexpr size_t PAINT = 48 * 1024;
constexpr uint32_t PATTERN = 0xC0FFEE55;

volatile uint32_t* const SYST_CSR = reinterpret_cast<volatile uint32_t*>(0xE000E010);
volatile uint32_t* const SYST_RVR = reinterpret_cast<volatile uint32_t*>(0xE000E014);
volatile uint32_t* const SYST_CVR = reinterpret_cast<volatile uint32_t*>(0xE000E018);

// Semihosting: SYS_WRITE0 (0x04) of a NUL-terminated string, SYS_EXIT (0x18).
int semihost(int op, const void* arg) {
    register int r0 asm("r0") = op;
    register const void* r1 asm("r1") = arg;
    asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

char line[512];
size_t len = 0;
void put(const char* s) {
    while (*s && len + 1 < sizeof line) line[len++] = *s++;
}
void put(uint64_t v) {
    char b[24];
    int n = 0;
    do { b[n++] = char('0' + v % 10); v /= 10; } while (v);
    while (n) { char c[2] = {b[--n], 0}; put(c); }
}
void flush() {
    put("\n");
    line[len] = 0;
    semihost(0x04, line);
    len = 0;
}

inline uint32_t now() { return *SYST_CVR; }
inline uint32_t ticks(uint32_t t0, uint32_t t1) { return (t0 - t1) & 0x00FFFFFF; }

__attribute__((noinline)) void counted_loop(uint32_t k) {
    asm volatile("1: subs %0, #1\n bne 1b" : "+r"(k));
}

uint32_t calibrate() {
    uint32_t t0 = now(), t1 = now();
    uint32_t empty = ticks(t0, t1);
    t0 = now(); counted_loop(1000000); t1 = now();
    uint32_t one = ticks(t0, t1);
    t0 = now(); counted_loop(2000000); t1 = now();
    uint32_t two = ticks(t0, t1);
    put("calibration: 2e6 instructions = "); put(two - one); put(" ticks, empty read "); put(empty);
    put(" ticks"); flush();
    return empty;
}

uint32_t per_call(uint32_t t, uint32_t empty) {
    return (t > empty ? t - empty : 0) * INSTRUCTIONS_PER_TICK / REPS;
}

void sort(uint32_t* x, unsigned n) {  // insertion sort: n <= 16000, once per DOF count
    for (unsigned i = 1; i < n; ++i) {
        uint32_t v = x[i];
        unsigned j = i;
        for (; j > 0 && x[j - 1] > v; --j) x[j] = x[j - 1];
        x[j] = v;
    }
}

struct Stats { uint32_t mean, p99, max; };
Stats stats(uint32_t* x, unsigned n) {
    if (n == 0) return {0, 0, 0};
    sort(x, n);
    uint64_t sum = 0;
    for (unsigned i = 0; i < n; ++i) sum += x[i];
    return {uint32_t(sum / n), x[(n * 99 + 99) / 100 - 1], x[n - 1]};
}

template<size_t N>
ruckig::InputParameter<N> input(const double* d, unsigned k) {
    const double* r = d + k * (2 + 9 * N);
    ruckig::InputParameter<N> in;
    if (r[0] >= 0.0) in.minimum_duration = r[0];
    if (r[1] != 0.0) in.duration_discretization = ruckig::DurationDiscretization::Discrete;
    for (size_t i = 0; i < N; ++i) {
        const double* s = r + 2 + 9 * i;
        in.current_position[i] = s[0];
        in.current_velocity[i] = s[1];
        in.current_acceleration[i] = s[2];
        in.target_position[i] = s[3];
        in.target_velocity[i] = s[4];
        in.target_acceleration[i] = s[5];
        in.max_velocity[i] = s[6];
        in.max_acceleration[i] = s[7];
        in.max_jerk[i] = s[8];
    }
    return in;
}

inline uintptr_t sp() { uintptr_t s; asm volatile("mov %0, sp" : "=r"(s)); return s; }

__attribute__((noinline)) void paint() {
    uintptr_t top = (sp() - 64) & ~uintptr_t(3);
    for (uintptr_t a = top - PAINT; a < top; a += 4) *reinterpret_cast<volatile uint32_t*>(a) = PATTERN;
}

__attribute__((noinline)) uintptr_t lowest_touched() {
    uintptr_t top = (sp() - 64) & ~uintptr_t(3);
    for (uintptr_t a = top - PAINT; a < top; a += 4)
        if (*reinterpret_cast<volatile uint32_t*>(a) != PATTERN) return a;
    return top;
}

template<size_t N>
__attribute__((noinline)) bool full_step(ruckig::Ruckig<N>& otg, const ruckig::InputParameter<N>& in,
                                         ruckig::OutputParameter<N>& out) {
    return otg.update(in, out) >= 0;
}

uint32_t calc[MAX_INPUTS];
uint32_t step[STEP_INPUTS * MAX_STEPS];

template<size_t N>
void run(const double* data, unsigned count, uint32_t empty) {
    using R = ruckig::Ruckig<N>;
    if (count > MAX_INPUTS) count = MAX_INPUTS;
    unsigned failed = 0;
    static ruckig::Trajectory<N> traj[REPS];
    static R calculator(CYCLE);
    for (unsigned k = 0; k < count; ++k) {
        const auto in = input<N>(data, k);
        bool ok = true;
        uint32_t t0 = now();
        for (unsigned r = 0; r < REPS; ++r) ok &= calculator.calculate(in, traj[r]) >= 0;
        uint32_t t1 = now();
        asm volatile("" : : "r"(traj) : "memory");
        failed += !ok;
        calc[k] = per_call(ticks(t0, t1), empty);
        if (k % 20 == 0) { if (k) flush(); put("each "); put(N); }
        put(ok ? " " : " -"); put(calc[k]);
    }
    flush();
    const unsigned fixed = count < FIXED_INPUTS ? count : FIXED_INPUTS;
    Stats f = stats(calc, fixed);
    Stats c = stats(calc, count);

    // Cached steps: REPS copies of the same instance (slot 0 carries on).
    alignas(R) static unsigned char slots[REPS][sizeof(R)];
    static ruckig::OutputParameter<N> outs[REPS];
    unsigned steps = 0;
    for (unsigned k = 0; k < count && k < STEP_INPUTS; ++k) {
        auto in = input<N>(data, k);
        R* first = new (slots[0]) R(CYCLE);
        if (first->update(in, outs[0]) < 0) { first->~R(); continue; }
        outs[0].pass_to_input(in);
        for (unsigned s = 0; s < MAX_STEPS; ++s) {
            // (the output carries the trajectory and its time: copied with the instance)
            for (unsigned r = 1; r < REPS; ++r) { new (slots[r]) R(*first); outs[r] = outs[0]; }
            uint32_t t0 = now();
            const ruckig::Result res = first->update(in, outs[0]);
            for (unsigned r = 1; r < REPS; ++r)
                std::launder(reinterpret_cast<R*>(slots[r]))->update(in, outs[r]);
            uint32_t t1 = now();
            for (unsigned r = 1; r < REPS; ++r) std::launder(reinterpret_cast<R*>(slots[r]))->~R();
            if (res < 0 || outs[0].new_calculation) break;
            step[steps++] = per_call(ticks(t0, t1), empty);
            outs[0].pass_to_input(in);
            if (res == ruckig::Result::Finished) break;
        }
        first->~R();
    }
    Stats s = stats(step, steps);

    uintptr_t stack = 0;
    for (unsigned k = 0; k < count; ++k) {
        const auto in = input<N>(data, k);
        R* otg = new (slots[0]) R(CYCLE);
        paint();
        uintptr_t top = sp();
        full_step<N>(*otg, in, outs[0]);
        uintptr_t low = lowest_touched();
        if (top - low > stack) stack = top - low;
        otg->~R();
    }

    put("dofs "); put(N); put(" inputs "); put(count); put(" failed "); put(failed);
    put(" calc_mean "); put(c.mean); put(" calc_p99 "); put(c.p99); put(" calc_max "); put(c.max);
    put(" fixed_mean "); put(f.mean); put(" fixed_max "); put(f.max);
    put(" steps "); put(steps); put(" step_mean "); put(s.mean); put(" step_p99 "); put(s.p99);
    put(" step_max "); put(s.max); put(" stack "); put(stack);
    flush();
}

}  // namespace

int main() {
    const uint32_t mvfr0 = *reinterpret_cast<volatile uint32_t*>(0xE000EF40);
    put("fpu: double precision "); put(((mvfr0 >> 8) & 0xF) == 2 ? "true" : "false"); flush();
    *SYST_RVR = 0x00FFFFFF;
    *SYST_CVR = 0;
    *SYST_CSR = 0x5;  // enabled, core clock, no interrupt
    const uint32_t empty = calibrate();
    run<1>(inputs_1, inputs_1_count, empty);
    run<3>(inputs_3, inputs_3_count, empty);
    run<6>(inputs_6, inputs_6_count, empty);
    run<7>(inputs_7, inputs_7_count, empty);
    return 0;
}
