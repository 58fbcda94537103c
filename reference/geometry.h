// Contact geometry of the reference model: the ground plane and the static circular
// obstacles, seen by one particle (its centre is the point that touches the surface
// offset by its radius r: the ground at y = G + r, obstacle k at |p - c_k| = r + R_k).
// Also the world boundaries where positions wrap. Every one is a "boundary": a function
// b(p) that is positive on the allowed side, so that an event is b crossing zero downwards.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "sim/plan.h"

namespace eulerlab {

inline constexpr int kGroundContact = -1;  // contact id of the ground; obstacles are 0..K-1

struct ContactGeometry {
    double gap = 0.0;        // m: distance from the contact surface, > 0 outside
    double nx = 0.0, ny = 1.0;  // outward unit normal
    double curvature = 0.0;  // 1/m: 0 for the plane, 1/|p - c| for an obstacle
};

// Geometry of one contact at absolute position (x, y).
ContactGeometry contact_geometry(const Plan<double>& plan, std::size_t id, int contact, double x, double y);

// Distance from obstacle k's centre at which particle `id` makes contact: r + R + tol.
// The scene's overlap tolerance is part of its contact law (the book code tests
// s <= tol, then moves the particle in to touching): contact happens on this "shell",
// the impulse acts on the surface r + R.
double contact_shell(const Plan<double>& plan, std::size_t id, std::size_t k);

// The contacts a plan has: obstacles 0..K-1, then the ground when present.
std::vector<int> plan_contacts(const Plan<double>& plan);

enum class BoundaryKind { obstacle, ground, x_high, x_low, y_high, y_low };

struct Boundary {
    BoundaryKind kind = BoundaryKind::ground;
    int contact = kGroundContact;  // contact id for obstacle and ground; unused for wraps
    bool is_contact() const { return kind == BoundaryKind::obstacle || kind == BoundaryKind::ground; }
    bool is_wrap() const { return !is_contact(); }
};

// Obstacles first (boundary k is obstacle k), then the ground, then the wrap edges
// (x = width, x = 0 when wrap_x; y = height, y = 0 when wrap_y).
std::vector<Boundary> plan_boundaries(const Plan<double>& plan);

// Index of a contact's boundary in plan_boundaries().
int boundary_of_contact(const Plan<double>& plan, int contact);

// Contacts a particle rests or slides on (at most two: in 2D two contacts fix the point).
struct ActiveSet {
    int n = 0;
    std::array<int, 2> contact{0, 0};
    bool has(int c) const { return (n > 0 && contact[0] == c) || (n > 1 && contact[1] == c); }
    void add(int c) { if (!has(c) && n < 2) contact[n++] = c; }
    void remove(int c);
};

// Reaction forces (N, along the outward normals) that keep a particle on its active
// contacts, given the geometry of each active contact, the velocity and the applied force:
//  - one contact: the particle moves on the surface; the normal acceleration is the
//    centripetal one, a.n = -kappa |v_t|^2, so N = -F.n - m kappa |v_t|^2;
//  - two contacts: the particle is held at the corner (v = 0): F + N1 n1 + N2 n2 = 0.
// A negative N means the surface would have to pull: the particle lifts off there.
void reaction_forces(int n_active, const ContactGeometry* g, double m, double vx, double vy,
                     double fx, double fy, double* N);

}  // namespace eulerlab
