#include "sim/scene_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eulerlab {

ArithmeticRange arithmetic_range(ScalarKind k) {
    if (stored_as_float(k))
        return {std::numeric_limits<float>::max(), std::numeric_limits<float>::min(), "float"};
    return {std::numeric_limits<double>::max(), std::numeric_limits<double>::min(), "double"};
}

double min_adaptive_tolerance(const Scene& scene) {
    double v = 1.0;
    if (scene.particles) v = std::max(v, std::hypot(scene.particles->velocity.x, scene.particles->velocity.y));
    for (const ParticleDef& p : scene.particle) v = std::max(v, std::hypot(p.velocity.x, p.velocity.y));
    if (scene.gravity)
        v = std::max(v, std::hypot(scene.gravity->acceleration.x, scene.gravity->acceleration.y) * scene.run.dt);
    const double eps = stored_as_float(scene.run.scalar) ? double(std::numeric_limits<float>::epsilon())
                                                      : std::numeric_limits<double>::epsilon();
    return 1e3 * eps * v;
}

}  // namespace eulerlab
