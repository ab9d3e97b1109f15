/*
 * Jogging one axis by velocity while the others move to positions, in C through the otg
 * C ABI (include/otg.h): the program of ffi/examples/jog.rs, line for line, printing the
 * same lines (tools/c_example.sh compares them).
 *
 * Three axes at 1 kHz (simulated: the drive applies the commanded state exactly). Axis x
 * is under velocity control (OTG_CONTROL_VELOCITY, per DOF) and unsynchronized
 * (OTG_SYNCHRONIZATION_NONE, per DOF): the operator holds jog+ (0.25 m/s) until cycle
 * 1000, releases it (target velocity 0: x stops), holds jog- (-0.1 m/s) from 1500 to
 * 2500, and at cycle 3000 sends x home (back to position control, target 0,
 * synchronized). Axes y and z move to their targets by position, inside position limits
 * (x has none: -INFINITY and INFINITY). Every commanded state is checked to follow from
 * the one before within the jerk limit, and every position to stay inside its limits.
 *
 * No heap: the generator is a static object.
 */
#include <math.h>
#include <stdio.h>

#include "otg.h"

#define CYCLE 0.001
#define AXES 3

static OtgGenerator generator;

static void set3(double *a, double x, double y, double z) {
    a[0] = x;
    a[1] = y;
    a[2] = z;
}

/* Whether the state of out follows from the input's current state one cycle earlier
 * with a jerk of at most max_jerk (up to rounding). */
static int reaches(const OtgInput *in, const OtgOutput *out) {
    for (int i = 0; i < AXES; i++) {
        double p = in->current_position[i], v = in->current_velocity[i];
        double a = in->current_acceleration[i], j = in->max_jerk[i];
        double slack = 1.0 + 1e-6;
        double dp = out->new_position[i] - (p + v * CYCLE + a * CYCLE * CYCLE / 2.0);
        double dv = out->new_velocity[i] - (v + a * CYCLE);
        double da = out->new_acceleration[i] - a;
        if (!(fabs(dp) <= slack * j * CYCLE * CYCLE * CYCLE / 6.0 + 1e-15 * fmax(fabs(p), 1.0)
              && fabs(dv) <= slack * j * CYCLE * CYCLE / 2.0 + 1e-15
              && fabs(da) <= slack * j * CYCLE + 1e-12)) {
            return 0;
        }
    }
    return 1;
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
    set3(input.target_position, 0.0, 0.3, 0.1);
    /* x jogs: by velocity, on its own time. */
    input.has_per_dof_control_interface = 1;
    input.per_dof_control_interface[0] = OTG_CONTROL_VELOCITY;
    input.has_per_dof_synchronization = 1;
    input.per_dof_synchronization[0] = OTG_SYNCHRONIZATION_NONE;
    input.target_velocity[0] = 0.25;
    /* Position limits on y and z; x keeps -INFINITY and INFINITY from otg_input_init. */
    input.has_min_position = 1;
    input.has_max_position = 1;
    input.min_position[1] = -0.5;
    input.max_position[1] = 0.5;
    input.min_position[2] = -0.05;
    input.max_position[2] = 0.2;
    unsigned recalculations = 0;
    printf("cycle   time[s]   x[m]      y[m]      z[m]      vx[m/s]   event\n");
    for (unsigned cycle = 1; cycle <= 5000; cycle++) {
        const char *event = "";
        if (cycle == 1000) {
            input.target_velocity[0] = 0.0;
            event = "jog released";
        } else if (cycle == 1500) {
            input.target_velocity[0] = -0.1;
            event = "jog-";
        } else if (cycle == 2500) {
            input.target_velocity[0] = 0.0;
            event = "jog released";
        } else if (cycle == 3000) {
            /* Home: x back under position control, synchronized with the others. */
            input.per_dof_control_interface[0] = OTG_CONTROL_POSITION;
            input.per_dof_synchronization[0] = OTG_SYNCHRONIZATION_TIME;
            input.target_position[0] = 0.0;
            event = "home";
        }
        status = otg_step(&generator, &input, &out);
        if (status < 0) {
            printf("cycle %u: %s (dof %d, %s)\n", cycle, otg_error_message(status),
                   (int)out.error_dof, out.error_field ? out.error_field : "-");
            return 1;
        }
        if (!reaches(&input, &out)) {
            printf("cycle %u: the commanded state jumps\n", cycle);
            return 1;
        }
        for (int i = 1; i < AXES; i++) {
            if (!(out.new_position[i] >= input.min_position[i]
                  && out.new_position[i] <= input.max_position[i])) {
                printf("cycle %u: axis %d leaves its position limits\n", cycle, i);
                return 1;
            }
        }
        recalculations += out.new_calculation ? 1u : 0u;
        /* Feed back: the drive reached the commanded state. */
        for (int i = 0; i < AXES; i++) {
            input.current_position[i] = out.new_position[i];
            input.current_velocity[i] = out.new_velocity[i];
            input.current_acceleration[i] = out.new_acceleration[i];
        }
        if (cycle >= 3000 && status == OTG_FINISHED) {
            printf("%5u %9.3f %9.5f %9.5f %9.5f %9.5f   home in %.3f s\n", cycle,
                   cycle * CYCLE, out.new_position[0], out.new_position[1],
                   out.new_position[2], out.new_velocity[0], out.duration);
            break;
        }
        if (event[0] != '\0' || cycle % 250 == 0) {
            printf("%5u %9.3f %9.5f %9.5f %9.5f %9.5f   %s\n", cycle, cycle * CYCLE,
                   input.current_position[0], input.current_position[1],
                   input.current_position[2], input.current_velocity[0], event);
        }
    }
    printf("%u calculations\n", recalculations);
    for (int i = 0; i < AXES; i++) {
        if (input.current_position[i] != input.target_position[i]) {
            printf("axis %d did not end on its target\n", i);
            return 1;
        }
    }
    return 0;
}
