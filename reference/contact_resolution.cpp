#include "reference/contact_resolution.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "reference/loads.h"
#include "sim/forces.h"

namespace eulerlab {

namespace {

// Repeated impulses converge geometrically; a particle squeezed between nearly opposite
// normals (the wedge under an obstacle that touches the ground, normals 172 degrees
// apart) needs hundreds of passes (673 in the corner test) to stop.
constexpr int kImpulsePasses = 1000;
constexpr int kProjectionPasses = 64;
constexpr double kPlacementTolerance = 1e-13;  // m
constexpr double kParallel = 1e-9;             // |n1 x n2| below it: the normals are parallel
constexpr double kAccelerationSlack = 1e-12;   // m/s², rounding in the resting test
constexpr int kNone = -2;                      // no contact (kGroundContact is -1)
// Rounds of step 4 in one resolution (reference/contact_resolution.h): as split's
// kMaxSplitContacts, far more than a notch needs (2).
constexpr int kShellRounds = 64;

struct Touch {
    int contact;
    ContactGeometry g;
    int event = -1;     // index in the event log of this resolution's impact, -1 none
    bool candidate = false;
};

double normal_speed(const ParticleState& s, const ContactGeometry& g) { return s.vx * g.nx + s.vy * g.ny; }

void refresh(const Plan<double>& plan, std::size_t id, const ParticleState& s, std::vector<Touch>& touch) {
    for (Touch& c : touch) c.g = contact_geometry(plan, id, c.contact, s.x, s.y);
}

// The impulse law of the scene, per unit mass along n.
double impulse_per_mass(const Plan<double>& plan, std::size_t id, int contact, double vn) {
    if (contact == kGroundContact) {
        const double J = -vn * (plan.ground->restitution + 1.0) * plan.props.mass[id];
        return J * plan.props.inv_mass[id];
    }
    const std::size_t k = static_cast<std::size_t>(contact);
    const double J = contact_impulse(vn, plan.obstacles.restitution[k], plan.props.inv_mass[id],
                                     plan.obstacles.inv_mass[k]);
    return J * plan.props.inv_mass[id];
}

bool any_approaching(const ParticleState& s, const std::vector<Touch>& touch) {
    for (const Touch& c : touch)
        if (normal_speed(s, c.g) < -kApproachSpeed) return true;
    return false;
}

// Step 1. Returns false when the impulses alone did not separate the contacts.
bool apply_impulses(const Plan<double>& plan, std::size_t id, double t, ParticleState& s,
                    std::vector<Touch>& touch, EventLog& events, int& impacts) {
    for (int pass = 0; pass < kImpulsePasses; ++pass) {
        double dvx = 0.0, dvy = 0.0;
        bool any = false;
        for (Touch& c : touch) {
            const double vn = normal_speed(s, c.g);
            if (vn >= -kApproachSpeed) continue;
            any = true;
            const double dv = impulse_per_mass(plan, id, c.contact, vn);
            dvx += dv * c.g.nx;
            dvy += dv * c.g.ny;
            if (c.event < 0) {
                ImpactEvent e;
                e.t = t;
                e.id = id;
                e.kind = c.contact == kGroundContact ? EventKind::ground : EventKind::obstacle;
                e.target = c.contact;  // -1 is the ground
                e.vn_in = vn;
                c.event = static_cast<int>(events.size());
                events.push_back(e);
                ++impacts;
            }
        }
        if (!any) return true;
        s.vx += dvx;
        s.vy += dvy;
    }
    return !any_approaching(s, touch);
}

// The inelastic fallback: remove the approaching normal components one contact at a
// time (projection onto the cone of admissible velocities), then v = 0 if that fails.
void project_inelastic(ParticleState& s, const std::vector<Touch>& touch) {
    for (int pass = 0; pass < kProjectionPasses && any_approaching(s, touch); ++pass) {
        for (const Touch& c : touch) {
            const double vn = normal_speed(s, c.g);
            if (vn < 0.0) {
                s.vx -= vn * c.g.nx;
                s.vy -= vn * c.g.ny;
            }
        }
    }
    if (any_approaching(s, touch)) s.vx = s.vy = 0.0;
}

// Puts the particle on one contact surface, on its outer side (the computed gap >= 0, so
// that the next segment's root function starts on the allowed side).
void place_on(const Plan<double>& plan, std::size_t id, ParticleState& s, int contact) {
    const double r = plan.props.radius[id];
    if (contact == kGroundContact) {
        s.y = plan.ground->y + r;
        return;
    }
    const std::size_t k = static_cast<std::size_t>(contact);
    const double rho = r + plan.obstacles.radius[k];
    const ContactGeometry g = contact_geometry(plan, id, contact, s.x, s.y);
    double dist = rho;
    for (int i = 0; i < 8; ++i) {
        s.x = plan.obstacles.cx[k] + g.nx * dist;
        s.y = plan.obstacles.cy[k] + g.ny * dist;
        const double gap = contact_geometry(plan, id, contact, s.x, s.y).gap;
        if (gap >= 0.0) break;
        dist += std::max(-gap, 4.0 * rho * 2.220446049250313e-16);
    }
}

// Step 2: alternating projections onto the surfaces of `touch` entries selected by `use`
// (one surface: exact; a corner: converges to the intersection).
template <class Pred>
void place(const Plan<double>& plan, std::size_t id, ParticleState& s, std::vector<Touch>& touch, Pred use) {
    for (int pass = 0; pass < 100; ++pass) {
        double worst = 0.0;
        for (Touch& c : touch) {
            if (!use(c)) continue;
            const double gap = contact_geometry(plan, id, c.contact, s.x, s.y).gap;
            if (gap < 0.0 || gap > kPlacementTolerance) place_on(plan, id, s, c.contact);
            worst = std::max(worst, std::fabs(gap));
        }
        if (worst <= kPlacementTolerance) break;
    }
    refresh(plan, id, s, touch);
}

bool independent(const ContactGeometry& a, const ContactGeometry& b) {
    return std::fabs(a.nx * b.ny - a.ny * b.nx) > kParallel;
}

// Normal "acceleration" of the gap of an inactive touching contact: a.n + kappa |v_t|².
double gap_acceleration(const ContactGeometry& g, double ax, double ay, const ParticleState& s) {
    const double vn = normal_speed(s, g);
    return ax * g.nx + ay * g.ny + g.curvature * (s.vx * s.vx + s.vy * s.vy - vn * vn);
}

// Is resting on the candidates listed in `set` (indices into cand) consistent: every
// reaction pushes, and no other candidate is pushed into?
bool consistent(const std::vector<const Touch*>& cand, const std::vector<int>& set, double m,
                const ParticleState& s, const Force2& f) {
    ContactGeometry g[2];
    for (std::size_t j = 0; j < set.size(); ++j) g[j] = cand[set[j]]->g;
    if (set.size() == 2 && !independent(g[0], g[1])) return false;
    double N[2] = {0.0, 0.0};
    reaction_forces(static_cast<int>(set.size()), g, m, s.vx, s.vy, f.x, f.y, N);
    double fx = f.x, fy = f.y;
    for (std::size_t j = 0; j < set.size(); ++j) {
        if (N[j] < 0.0) return false;
        fx += N[j] * g[j].nx;
        fy += N[j] * g[j].ny;
    }
    if (set.size() == 2) return true;  // held: a = 0, v = 0
    for (std::size_t i = 0; i < cand.size(); ++i) {
        bool in = false;
        for (int j : set) in |= static_cast<std::size_t>(j) == i;
        if (!in && gap_acceleration(cand[i]->g, fx / m, fy / m, s) < -kAccelerationSlack) return false;
    }
    return true;
}

// Step 3. Returns the active set.
ActiveSet choose_resting(const Plan<double>& plan, std::size_t id, ParticleState& s, std::vector<Touch>& touch) {
    std::vector<const Touch*> cand;
    for (const Touch& c : touch)
        if (c.candidate) cand.push_back(&c);
    ActiveSet out;
    if (cand.empty()) return out;
    // Zero normal velocity on every candidate: one surface leaves the tangential motion;
    // two independent normals (a corner) leave none.
    bool corner = false;
    for (std::size_t i = 0; i < cand.size(); ++i)
        for (std::size_t j = i + 1; j < cand.size(); ++j) corner |= independent(cand[i]->g, cand[j]->g);
    if (corner) {
        s.vx = s.vy = 0.0;
    } else {
        const double vn = normal_speed(s, cand[0]->g);
        s.vx -= vn * cand[0]->g.nx;
        s.vy -= vn * cand[0]->g.ny;
    }
    const double m = plan.props.mass[id];
    const Force2 f = net_force(plan, id, s.vx, s.vy);
    const int nc = static_cast<int>(cand.size());
    if (consistent(cand, {}, m, s, f)) return out;
    for (int i = 0; i < nc; ++i) {
        if (consistent(cand, {i}, m, s, f)) {
            out.add(cand[i]->contact);
            return out;
        }
    }
    for (int i = 0; i < nc; ++i) {
        for (int j = i + 1; j < nc; ++j) {
            if (consistent(cand, {i, j}, m, s, f)) {
                s.vx = s.vy = 0.0;
                out.add(cand[i]->contact);
                out.add(cand[j]->contact);
                return out;
            }
        }
    }
    // No consistent set (rounding at a degenerate corner): hold the particle where it is.
    s.vx = s.vy = 0.0;
    out.add(cand[0]->contact);
    for (int i = 1; i < nc && out.n < 2; ++i)
        if (independent(cand[0]->g, cand[i]->g)) out.add(cand[i]->contact);
    return out;
}

// The contacts at s: those the particle was on (`active`) and every surface it touches.
std::vector<Touch> touching(const Plan<double>& plan, std::size_t id, const ParticleState& s, const ActiveSet& active) {
    std::vector<Touch> touch;
    for (int c : plan_contacts(plan)) {
        const ContactGeometry g = contact_geometry(plan, id, c, s.x, s.y);
        // Overlapping and separating (spawned inside, or below the ground after a y wrap):
        // not a contact, the particle leaves as it would in the book.
        const bool near = g.gap <= kTouchDistance && (g.gap >= -kTouchDistance || normal_speed(s, g) < 0.0);
        if (active.has(c) || near) touch.push_back({c, g});
    }
    return touch;
}

// Along obstacle c's normal in to touching, |p - c| = r + R (the book's p -= n s).
void move_in(const Plan<double>& plan, std::size_t id, ParticleState& s, int c) {
    const std::size_t k = static_cast<std::size_t>(c);
    const ContactGeometry g = contact_geometry(plan, id, c, s.x, s.y);
    const double rho = plan.props.radius[id] + plan.obstacles.radius[k];
    s.x = plan.obstacles.cx[k] + g.nx * rho;
    s.y = plan.obstacles.cy[k] + g.ny * rho;
}

// Step 0: into touching from the contact shell. Already on (or in) the surface: nothing
// to move, the impulse law and placement below deal with it.
void enter_from_shell(const Plan<double>& plan, std::size_t id, ParticleState& s, const std::vector<int>& returns) {
    for (std::size_t k = 0; k < plan.obstacles.size(); ++k) {
        if (!(plan.obstacles.tolerance[k] > 0.0)) continue;
        const int c = static_cast<int>(k);
        const ContactGeometry g = contact_geometry(plan, id, c, s.x, s.y);
        const double shell_gap = g.gap - plan.obstacles.tolerance[k];
        if (g.gap <= kTouchDistance || shell_gap > kTouchDistance) continue;
        const bool returning = std::find(returns.begin(), returns.end(), c) != returns.end();
        if (!returning && !(normal_speed(s, g) < -kApproachSpeed)) continue;
        move_in(plan, id, s, c);
    }
}

// Obstacles not in `touch` whose contact shell holds the particle (0 < gap <= tol) and
// that the velocity v0 (before the impulses) or the current one approaches: the book's
// test s <= tol with v.n < 0 holds for them at this same instant, a simultaneous contact.
std::vector<int> approached_shells(const Plan<double>& plan, std::size_t id, const ParticleState& s,
                                   double v0x, double v0y, const std::vector<Touch>& touch) {
    std::vector<int> out;
    for (std::size_t k = 0; k < plan.obstacles.size(); ++k) {
        if (!(plan.obstacles.tolerance[k] > 0.0)) continue;
        const int c = static_cast<int>(k);
        if (std::any_of(touch.begin(), touch.end(), [c](const Touch& t) { return t.contact == c; })) continue;
        const ContactGeometry g = contact_geometry(plan, id, c, s.x, s.y);
        if (g.gap <= kTouchDistance || g.gap - plan.obstacles.tolerance[k] > kTouchDistance) continue;
        if (v0x * g.nx + v0y * g.ny < -kApproachSpeed || normal_speed(s, g) < -kApproachSpeed) out.push_back(c);
    }
    return out;
}

// Moves the particle onto the corner where the surfaces of contacts a and b meet, by
// Newton's method on their two gaps (gradients: the normals), from its position near
// both. Returns false (nothing moved) for parallel normals or no convergence.
bool place_on_corner(const Plan<double>& plan, std::size_t id, ParticleState& s, int a, int b) {
    ParticleState q = s;
    for (int it = 0; it < 50; ++it) {
        const ContactGeometry ga = contact_geometry(plan, id, a, q.x, q.y);
        const ContactGeometry gb = contact_geometry(plan, id, b, q.x, q.y);
        if (std::fabs(ga.gap) <= kPlacementTolerance && std::fabs(gb.gap) <= kPlacementTolerance) {
            s.x = q.x;
            s.y = q.y;
            return true;
        }
        const double det = ga.nx * gb.ny - ga.ny * gb.nx;
        if (!(std::fabs(det) > kParallel)) return false;
        // [na; nb] dp = -(gap_a, gap_b), by Cramer's rule.
        q.x += (-ga.gap * gb.ny + gb.gap * ga.ny) / det;
        q.y += (-gb.gap * ga.nx + ga.gap * gb.nx) / det;
    }
    return false;
}

// The contact the particle hit (first with an impulse, else the first in touch) whose
// normal is independent of contact c's: the other side of the corner.
int corner_partner(const std::vector<Touch>& touch, const ContactGeometry& gc) {
    for (int pass = 0; pass < 2; ++pass)
        for (const Touch& t : touch)
            if ((pass == 1 || t.event >= 0) && independent(t.g, gc)) return t.contact;
    return kNone;
}

// Steps 1-3 on the contacts in `touch`.
void resolve_touching(const Plan<double>& plan, std::size_t id, double t, ParticleState& s, std::vector<Touch>& touch,
                      const ActiveSet& released, double rest_speed, EventLog& events, ResolveOutcome& out) {
    if (!apply_impulses(plan, id, t, s, touch, events, out.impacts)) {
        project_inelastic(s, touch);
        out.fallback = true;
    }
    for (Touch& c : touch)
        c.candidate = !released.has(c.contact) && std::fabs(normal_speed(s, c.g)) < rest_speed;
    place(plan, id, s, touch, [](const Touch& c) { return c.event >= 0 || c.candidate; });
    out.active = choose_resting(plan, id, s, touch);
}

void set_rebounds(const ParticleState& s, const std::vector<Touch>& touch, EventLog& events) {
    for (const Touch& c : touch)
        if (c.event >= 0) events[c.event].vn_out = normal_speed(s, c.g);
}

}  // namespace

ResolveOutcome resolve_contacts(const Plan<double>& plan, std::size_t id, double t, ParticleState s,
                                const ActiveSet& active, const ActiveSet& released,
                                const std::vector<int>& shell_returns, double rest_speed, EventLog& events) {
    ResolveOutcome out;
    enter_from_shell(plan, id, s, shell_returns);
    std::vector<Touch> touch = touching(plan, id, s, active);
    if (touch.empty()) {
        out.state = s;
        return out;
    }
    // Steps 1-3, then step 4: redone while the result leaves the particle in another
    // obstacle's shell approaching it. Joining rounds add a contact each; sequential ones
    // (no corner) are impacts at the same instant, as split meets that shell at the start
    // of its next sub-step. The bound ends a ping-pong between two shells (e = 1).
    ParticleState from = s;  // this round's start: position (the corner) and velocity
    std::size_t logged = events.size();
    int impacts_before = 0;
    std::vector<int> joined;
    for (int round = 0; round < kShellRounds; ++round) {
        s = from;
        out.fallback = false;
        out.impacts = impacts_before;
        events.resize(logged);  // a joining round re-logs its impacts at the corner's normals
        for (Touch& c : touch) c.event = -1;
        resolve_touching(plan, id, t, s, touch, released, rest_speed, events, out);
        joined = approached_shells(plan, id, s, from.vx, from.vy, touch);
        if (joined.empty()) break;
        const int c = joined.front();
        const ContactGeometry g = contact_geometry(plan, id, c, from.x, from.y);
        const int partner = corner_partner(touch, g);
        if (partner != kNone && place_on_corner(plan, id, from, partner, c)) {
            touch.push_back({c, g});
            refresh(plan, id, from, touch);
            continue;
        }
        // No corner (the surfaces do not meet, only the shells overlap): this round's
        // impacts stand, and the particle is moved in to touching c from where they left it.
        set_rebounds(s, touch, events);
        logged = events.size();
        impacts_before = out.impacts;
        from = s;
        move_in(plan, id, from, c);
        touch = touching(plan, id, from, ActiveSet{});  // c, and what else it touches there
    }
    if (!joined.empty()) {
        // Out of rounds: the approach to the shells left is removed (inelastic).
        for (int c : joined) {
            const ContactGeometry g = contact_geometry(plan, id, c, s.x, s.y);
            const double vn = normal_speed(s, g);
            if (vn < 0.0) {
                s.vx -= vn * g.nx;
                s.vy -= vn * g.ny;
            }
        }
        out.fallback = true;
    }
    set_rebounds(s, touch, events);
    out.state = s;
    return out;
}

}  // namespace eulerlab
