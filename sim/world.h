// A running simulation: the plan it follows, the hot state, and the scratch arrays the
// stages of a step share. Built once per run; stepping allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <memory>
#include <vector>

#include "sim/events.h"
#include "sim/force_stages.h"
#include "sim/cell_contacts.h"
#include "sim/obstacle_grid.h"
#include "sim/plan.h"
#include "sim/step_clock.h"

namespace eulerlab {

// A contact found by the discrete test this step, kept until the step ends so that its
// event can carry the normal velocity after the step (CONTRACT.md, "Events CSV").
template <class T>
struct PendingContact {
    std::size_t id;
    EventKind kind;
    int target;
    T nx, ny;
    T vn_in;
};

template <class T>
struct StepScratch {
    std::vector<T> fx, fy;             // N: force sum of the stage being evaluated
    std::vector<T> ix, iy;             // N: impact forces (force) or impulses (impulse)
    std::vector<unsigned char> hit;    // 1 where a contact responded this step
    std::vector<T> vx0, vy0, x0, y0;   // multi-stage integrators: state at step start
    std::vector<T> svx, svy;           // trial velocities
    std::vector<T> ax_sum, ay_sum;     // weighted acceleration sums (heun, rk4)
    std::vector<T> vx_sum, vy_sum;     // weighted velocity sums (rk4)
    void resize(std::size_t n);
};

template <class T>
struct AdaptiveParticles;  // sim/adaptive_step.h

template <class T>
struct World {
    const Plan<T>* plan = nullptr;
    State<T> state;
    std::vector<T> px, py;             // previous positions: the book's vPreviousPosition
    StepScratch<T> scratch;
    ForcePipeline<T> forces;           // every present force
    ForcePipeline<T> explicit_forces;  // without the aerodynamic drag (implicit integrator)
    std::shared_ptr<const ObstacleGrid<T>> grid;  // broadphase of the discrete obstacle test
    std::vector<std::uint32_t> near, near_cell;  // N: particles in a non-empty cell, and the cell
    std::vector<std::uint32_t> near_entry;       // N: the cell entry their obstacle walk starts at
    std::vector<LaneContact<T>> near_contact;    // N: and that entry's separation, normal, v·n
    std::vector<std::uint32_t> touching;         // N: the offsets into those of the ones that walk
    std::vector<PendingContact<T>> pending;
    double t = 0.0;                    // s
    long long steps = 0;               // outer steps taken
    StepClock clock;                   // t of each outer step (step_time)
    long long substeps = 0;            // inner steps (substep, adaptive), for the cost
    T adaptive_h = T(0);               // adaptive: step carried to the next outer step
    std::optional<std::size_t> stalled;  // adaptive: the particle that exhausted the substep budget
    std::shared_ptr<AdaptiveParticles<T>> adaptive_particles;  // adaptive: one world per particle
    std::vector<double> drag_rate;     // substep: k/m per particle (1/m), constant
    std::vector<double> drag_speed_floor;  // substep: v_eq per particle (m/s), constant
    bool record_events = false;
    EventLog events;
};

// grid: a broadphase built over the same obstacles for particles at least as large
// (blocks of one run share one); null builds the world's own.
template <class T>
World<T> make_world(const Plan<T>& plan, bool record_events, std::shared_ptr<const ObstacleGrid<T>> grid = nullptr);

extern template World<float> make_world(const Plan<float>&, bool, std::shared_ptr<const ObstacleGrid<float>>);
extern template World<double> make_world(const Plan<double>&, bool, std::shared_ptr<const ObstacleGrid<double>>);

}  // namespace eulerlab
