/*
 * The call pattern of a firmware control loop, in C through the otg C ABI (include/otg.h):
 * the program of examples/firmware_loop.rs, line for line, printing the same lines.
 *
 * Three axes of a gantry at 1 kHz (simulated: the drive applies the commanded state
 * exactly). At cycle 600 the velocity limits are lowered (the state is then beyond them
 * and the generator brings it back inside first); for cycles 1200-1204 the setpoint is
 * corrupted (NaN): the generator rejects it and keeps its trajectory, and the loop steps
 * on with the last setpoint it accepted. Every commanded state is checked to follow from
 * the one before within the jerk limit, as a drive would.
 *
 * Host:       bash tools/c_example.sh   (builds the staticlib, compiles this with cc, runs it)
 * Bare metal: the same script links it for thumbv7em-none-eabihf with arm-none-eabi-gcc.
 *
 * Before the loop, a look ahead: the whole trajectory (otg_calculate), its duration and
 * its state one cycle in (otg_at_time), which the first step must equal exactly.
 *
 * No heap: the generator and the trajectory are static objects.
 */
#include <math.h>
#include <stdio.h>

#include "otg.h"

#define CYCLE 0.001
#define AXES 3

/* The generator's storage: static, zeroed until otg_init. */
static OtgGenerator generator;
/* A whole trajectory, for a look ahead (otg_calculate, otg_at_time). */
static OtgTrajectory plan;

/* The state the loop last commanded. */
typedef struct {
    double position[AXES];
    double velocity[AXES];
    double acceleration[AXES];
} Command;

static Command command_of(const OtgOutput *out) {
    Command c;
    for (int i = 0; i < AXES; i++) {
        c.position[i] = out->new_position[i];
        c.velocity[i] = out->new_velocity[i];
        c.acceleration[i] = out->new_acceleration[i];
    }
    return c;
}

/* Whether next, one cycle later, follows from c with a jerk of at most max_jerk (up to
 * rounding): the acceleration moves by at most J dt, the velocity and position deviate
 * from the constant-acceleration extrapolation by at most J dt^2/2 and J dt^3/6. */
static int reaches(const Command *c, const Command *next, const double *max_jerk) {
    for (int i = 0; i < AXES; i++) {
        double p = c->position[i], v = c->velocity[i], a = c->acceleration[i];
        double j = max_jerk[i];
        double slack = 1.0 + 1e-6;
        double dp = next->position[i] - (p + v * CYCLE + a * CYCLE * CYCLE / 2.0);
        double dv = next->velocity[i] - (v + a * CYCLE);
        double da = next->acceleration[i] - a;
        if (!(fabs(dp) <= slack * j * CYCLE * CYCLE * CYCLE / 6.0 + 1e-15 * fmax(fabs(p), 1.0)
              && fabs(dv) <= slack * j * CYCLE * CYCLE / 2.0 + 1e-15
              && fabs(da) <= slack * j * CYCLE + 1e-12)) {
            return 0;
        }
    }
    return 1;
}

static void set3(double *a, double x, double y, double z) {
    a[0] = x;
    a[1] = y;
    a[2] = z;
}

int main(void) {
    OtgInput input;
    OtgOutput out;
    OtgStatus status = otg_init(&generator, AXES, CYCLE);
    if (status == OTG_OK) {
        status = otg_input_init(&input, AXES);
    }
    if (status != OTG_OK) {
        printf("setup failed: %s\n", otg_error_message(status));
        return 1;
    }
    set3(input.max_velocity, 0.5, 0.5, 0.2);
    set3(input.max_acceleration, 2.0, 2.0, 1.0);
    set3(input.max_jerk, 20.0, 20.0, 10.0);
    set3(input.target_position, 0.8, -0.4, 0.1);
    Command commanded;
    for (int i = 0; i < AXES; i++) {
        commanded.position[i] = input.current_position[i];
        commanded.velocity[i] = input.current_velocity[i];
        commanded.acceleration[i] = input.current_acceleration[i];
    }
    /* A look ahead on the whole motion: the same trajectory the first step starts on. */
    double planned = 0.0;
    OtgState first;
    status = otg_calculate(&generator, &input, &plan);
    if (status == OTG_OK) {
        status = otg_trajectory_duration(&plan, &planned);
    }
    if (status == OTG_OK) {
        status = otg_at_time(&plan, CYCLE, &first);
    }
    if (status != OTG_OK) {
        printf("look ahead failed: %s\n", otg_error_message(status));
        return 1;
    }
    int errors = 0;
    unsigned recalculations = 0;
    printf("cycle   time[s]   x[m]      y[m]      z[m]      vx[m/s]   event\n");
    for (unsigned cycle = 1; cycle <= 5000; cycle++) {
        const char *event = "";
        /* Run-time limit change (e.g. a speed override from the operator panel). */
        if (cycle == 600) {
            set3(input.max_velocity, 0.2, 0.2, 0.1);
            event = "velocity limits lowered";
        }
        /* A corrupted setpoint for five cycles (e.g. a bad fieldbus frame). */
        OtgInput setpoint = input;
        if (cycle >= 1200 && cycle < 1205) {
            setpoint.target_position[1] = NAN;
            event = "corrupted setpoint";
        }
        status = otg_step(&generator, &setpoint, &out);
        if (status >= 0) {
            /* Accepted: it is the setpoint from now on. */
            input = setpoint;
        } else {
            /* Rejected: the generator keeps its trajectory; stepping with the last
             * accepted setpoint (the state fed back) follows it. */
            errors++;
            if (errors == 1) {
                printf("        error: %s (dof %d, %s); following the last valid trajectory\n",
                       otg_error_message(status), (int)out.error_dof,
                       out.error_field ? out.error_field : "-");
            }
            status = otg_step(&generator, &input, &out);
            if (status < 0) {
                printf("cycle %u: %s; quick stop\n", cycle, otg_error_message(status));
                return 1;
            }
        }
        if (cycle == 1) {
            for (int i = 0; i < AXES; i++) {
                if (out.duration != planned || out.new_position[i] != first.position[i]) {
                    printf("the first step is not on the planned trajectory\n");
                    return 1;
                }
            }
        }
        recalculations += out.new_calculation ? 1u : 0u;
        Command next = command_of(&out);
        if (!reaches(&commanded, &next, input.max_jerk)) {
            printf("cycle %u: the commanded state jumps\n", cycle);
            return 1;
        }
        commanded = next;
        /* Feed back: the drive reached the commanded state. */
        for (int i = 0; i < AXES; i++) {
            input.current_position[i] = out.new_position[i];
            input.current_velocity[i] = out.new_velocity[i];
            input.current_acceleration[i] = out.new_acceleration[i];
        }
        if (status == OTG_FINISHED) {
            printf("%5u %9.3f %9.5f %9.5f %9.5f %9.5f   finished, synchronized in %.3f s\n",
                   cycle, cycle * CYCLE, out.new_position[0], out.new_position[1],
                   out.new_position[2], out.new_velocity[0], out.duration);
            break;
        }
        if (event[0] != '\0' || cycle % 250 == 0) {
            printf("%5u %9.3f %9.5f %9.5f %9.5f %9.5f   %s\n", cycle, cycle * CYCLE,
                   input.current_position[0], input.current_position[1],
                   input.current_position[2], input.current_velocity[0], event);
        }
    }
    printf("%d cycles rejected, %u calculations\n", errors, recalculations);
    if (errors != 5) {
        printf("expected the five corrupted setpoints to be rejected\n");
        return 1;
    }
    for (int i = 0; i < AXES; i++) {
        if (input.current_position[i] != input.target_position[i]) {
            printf("axis %d did not end on its target\n", i);
            return 1;
        }
    }
    return 0;
}
