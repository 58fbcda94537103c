#include "reference/geometry.h"

#include <cmath>

namespace eulerlab {

ContactGeometry contact_geometry(const Plan<double>& plan, std::size_t id, int contact, double x, double y) {
    const double r = plan.props.radius[id];
    ContactGeometry g;
    if (contact == kGroundContact) {
        g.gap = y - (plan.ground->y + r);
        return g;
    }
    const std::size_t k = static_cast<std::size_t>(contact);
    const double dx = x - plan.obstacles.cx[k];
    const double dy = y - plan.obstacles.cy[k];
    const double d = std::sqrt(dx * dx + dy * dy);
    g.gap = d - (r + plan.obstacles.radius[k]);
    if (d > 0.0) {
        g.nx = dx / d;
        g.ny = dy / d;
        g.curvature = 1.0 / d;
    }  // a particle exactly at the centre: any normal will do, +y as the ground's
    return g;
}

double contact_shell(const Plan<double>& plan, std::size_t id, std::size_t k) {
    return plan.props.radius[id] + plan.obstacles.radius[k] + plan.obstacles.tolerance[k];
}

std::vector<int> plan_contacts(const Plan<double>& plan) {
    std::vector<int> out;
    for (std::size_t k = 0; k < plan.obstacles.size(); ++k) out.push_back(static_cast<int>(k));
    if (plan.ground) out.push_back(kGroundContact);
    return out;
}

std::vector<Boundary> plan_boundaries(const Plan<double>& plan) {
    std::vector<Boundary> out;
    for (int c : plan_contacts(plan))
        out.push_back({c == kGroundContact ? BoundaryKind::ground : BoundaryKind::obstacle, c});
    if (plan.world.wrap_x) {
        out.push_back({BoundaryKind::x_high, 0});
        out.push_back({BoundaryKind::x_low, 0});
    }
    if (plan.world.wrap_y) {
        out.push_back({BoundaryKind::y_high, 0});
        out.push_back({BoundaryKind::y_low, 0});
    }
    return out;
}

int boundary_of_contact(const Plan<double>& plan, int contact) {
    return contact == kGroundContact ? static_cast<int>(plan.obstacles.size()) : contact;
}

void ActiveSet::remove(int c) {
    if (n > 1 && contact[1] == c) {
        n = 1;
    } else if (n > 0 && contact[0] == c) {
        contact[0] = contact[1];
        --n;
    }
}

void reaction_forces(int n_active, const ContactGeometry* g, double m, double vx, double vy,
                     double fx, double fy, double* N) {
    if (n_active == 1) {
        const double vn = vx * g[0].nx + vy * g[0].ny;
        const double vt2 = vx * vx + vy * vy - vn * vn;
        N[0] = -(fx * g[0].nx + fy * g[0].ny) - m * g[0].curvature * vt2;
    } else if (n_active == 2) {
        // Cramer's rule on [n1 n2] [N1 N2]^T = -F; parallel normals (det = 0) cannot hold
        // a corner and are never made active together (see contact_resolution.cpp).
        const double det = g[0].nx * g[1].ny - g[0].ny * g[1].nx;
        N[0] = (-fx * g[1].ny + fy * g[1].nx) / det;
        N[1] = (-fy * g[0].nx + fx * g[0].ny) / det;
    }
}

}  // namespace eulerlab
