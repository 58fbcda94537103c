// The semi-implicit Euler update with the force stages folded into its loop: one pass
// over the particles forms the weight, the still-air drag and the book's wind, replaces
// them by the impact force where a contact responded (or adds it), keeps the previous
// position and kicks and drifts. The separate stages write every force to memory and read
// it back, pass after pass; at 10^4 particles their arrays no longer fit the L2 cache.
//
// Each term is the force stage's own expression (sim/force_stages.cpp), in the stages'
// order (weight, drag, wind, impacts), so the bits are those of the staged update. An
// absent effect is left out at compile time, not multiplied by zero (0 + (-0) would turn
// a signed zero). Relative wind has no fused form: the staged update runs then.
#pragma once

#include "sim/world.h"

namespace eulerlab {

// True if it did the update (forces of all present effects, the impacts as forces when
// impacts_as_forces, prev = p when keep_previous, then v += (F/m) h; p += v h).
template <class T>
bool fused_kick_then_drift(World<T>& w, T h, bool impacts_as_forces, bool keep_previous);

// The same update with the discrete ground test and its one-step impact force folded
// into the loop, for a plan whose only contact is the ground, with the force response and
// no events recorded: one pass instead of the ground stage's and the kick's (the ground's
// lane is sim/ground_lane.h, so the bits are those of the two stages). book: the book
// integrator (the listing's x quirk and prev = p), else semi-implicit Euler. h_wide as
// for discrete_contacts. The loop also wraps the new positions (wrap_positions without
// events). With the book integrator the positions and the previous positions trade
// arrays (State::x with World::px, y with py) instead of copying one into the other.
// True if it did the update, the ground test and the wrap.
template <class T>
bool fused_ground_kick_then_drift(World<T>& w, T h, double h_wide, bool book);

extern template bool fused_kick_then_drift(World<float>&, float, bool, bool);
extern template bool fused_kick_then_drift(World<double>&, double, bool, bool);
extern template bool fused_ground_kick_then_drift(World<float>&, float, double, bool);
extern template bool fused_ground_kick_then_drift(World<double>&, double, double, bool);

}  // namespace eulerlab
