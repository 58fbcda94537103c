// Detecting a run that went numerically unstable, and saying why.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "sim/world.h"

namespace eulerlab {

struct Instability {
    std::size_t id = 0;      // particle
    double t = 0.0;          // s: time at which the state was found bad
    double x = 0, y = 0, vx = 0, vy = 0;
    std::string cause;       // the likely cause, with the limit it broke
};

// Bounds far beyond anything physical in these scenes: a blow-up grows geometrically
// and crosses them within a few steps, while no honest run comes near.
inline constexpr double unstable_position = 1e12;  // m
inline constexpr double unstable_speed = 1e9;      // m/s

// First particle (lowest id) whose state is non-finite or beyond the bounds.
template <class T>
std::optional<Instability> find_instability(const World<T>& w);

// The likely cause for particle id: for explicit drag, the step limit m/(k v_eq) at the
// speed v_eq where drag balances the constant forces (the terminal speed for gravity).
template <class T>
std::string likely_cause(const Plan<T>& plan, std::size_t id);

extern template std::optional<Instability> find_instability(const World<float>&);
extern template std::optional<Instability> find_instability(const World<double>&);
extern template std::string likely_cause(const Plan<float>&, std::size_t);
extern template std::string likely_cause(const Plan<double>&, std::size_t);

}  // namespace eulerlab
