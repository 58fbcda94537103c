// The member lists (studies/archive.h) of the simulator's and the reference's result
// types that the studies' runs return.
#pragma once

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/trajectory.h"
#include "studies/archive.h"

namespace eulerlab {

template <class A, class T>
void fields(A& a, State<T>& s) { a(s.x, s.y, s.vx, s.vy); }

template <class A>
void fields(A& a, ImpactEvent& e) { a(e.t, e.id, e.kind, e.target, e.vn_in, e.vn_out); }

template <class A>
void fields(A& a, Trajectory& t) { a(t.t, t.samples, t.events); }

template <class A>
void fields(A& a, TrajectoryError& e) {
    a(e.max_position_error, e.rms_position_error, e.final_position_error, e.max_velocity_error, e.samples);
}

template <class A>
void fields(A& a, ReferenceStats& s) {
    a(s.steps, s.rhs_evals, s.root_evals, s.reinits, s.events, s.rhs_calls, s.recovered, s.fallbacks, s.cpu_seconds);
}

}  // namespace eulerlab
