// Writers for the trajectory and events CSV formats of CONTRACT.md. Numbers are written
// in the shortest form that reads back to the same value (std::to_chars): a float run
// prints float values (at most 9 significant digits), a double run double values (at
// most 17); times are doubles.
#pragma once

#include <cstdio>
#include <string>

#include "sim/events.h"
#include "sim/plan.h"

namespace eulerlab {

void write_trajectory_header(std::FILE* f);

template <class T>
void write_trajectory_rows(std::FILE* f, double t, const State<T>& s);

void write_events(std::FILE* f, const EventLog& events, ScalarKind scalar);

// Shortest round-trip text of one number.
std::string format_number(double v);
std::string format_number(float v);

extern template void write_trajectory_rows(std::FILE*, double, const State<float>&);
extern template void write_trajectory_rows(std::FILE*, double, const State<double>&);

}  // namespace eulerlab
