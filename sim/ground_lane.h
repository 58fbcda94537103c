// The discrete ground test and response of one particle without events, branch-free (a
// loop over particles vectorises): every lane forms the expressions of ground_contacts
// (sim/contacts.cpp) and keeps them where the test holds. Used by the ground stage
// (contacts.cpp) and by the kick that folds the ground in (sim/fused_kick.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "sim/forces.h"
#include "sim/isa.h"
#include "sim/lane_select.h"
#include "sim/plan.h"

namespace eulerlab {

// x, y: the position, snapped to the contact line where the test holds; impact_y: the
// y impact force (force response) or impulse (impulse response) there, else 0; on:
// whether it held. (Out-parameters, not a struct: GCC 12 keeps a returned struct with a
// bool in memory, and the loop does not vectorise.)
// Quirks: the listing's x "interpolation" after the snap (ground_contacts explains it).
// Listing: the listing's J / _TIMESTEP in double (h_wide) for the force.
// The test: at or below the contact line and moving down (v·n with n = (0, 1), as the
// listing forms it).
template <class T>
EULERLAB_HOT_INLINE inline bool ground_test(T contact_y, T y, T vx, T vy) {
    const T vn = vx * T(0) + vy;
    return (y <= contact_y) & (vn < T(0));
}

// The ground test as an integer lane of T's width, for an OR over many particles: the
// compare's mask then needs no narrowing to another width before the OR.
template <class T>
EULERLAB_HOT_INLINE inline auto ground_test_bit(T ground_y, T radius, T y, T vx, T vy) {
    using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
    return U(ground_test(ground_y + radius, y, vx, vy));
}

template <class T, ResponseMode R, bool Quirks, bool Listing>
EULERLAB_HOT_INLINE inline void ground_lane(T ground_y, T restitution, T h, double h_wide, T radius, T mass, T px,
                                            T py, T vx, T vy, T& x, T& y, T& impact_y, bool& on) {
    const T contact_y = ground_y + radius;
    const T vn = vx * T(0) + vy;
    on = ground_test(contact_y, y, vx, vy);
    const T J = -vn * (restitution + T(1)) * mass;
    T f = J;
    if constexpr (R == ResponseMode::force) f = one_step_impact_force<Listing>(J, h, h_wide);
    impact_y = compare_select(on, T(0) + f, T(0));
    if constexpr (Quirks) {
        // ground_contacts' ratio num/den has num and den the same expression, so the same
        // number d: d/d is 1 for a finite non-zero d, the default NaN for an infinite one
        // and d's own NaN for a NaN, and so is (d - d) + 1, without the division.
        const T d = contact_y - py;
        const T ratio = compare_select(d != T(0), (d - d) + T(1), T(1));
        x = compare_select(on, ratio * (x - px) + px, x);
    }
    y = compare_select(on, contact_y, y);
}

}  // namespace eulerlab
