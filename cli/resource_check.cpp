#include "cli/resource_check.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <optional>

#include "cli/cli_common.h"
#include "sim/run.h"

namespace eulerlab::cli {

namespace {

double particle_count(const Scene& scene) {
    return double(scene.particle.size()) + (scene.particles ? double(scene.particles->count) : 0.0);
}

double sample_count(const Scene& scene, long long every) {
    const double steps = double(step_count(scene.run.t_end, scene.run.dt).value_or(0));
    return std::floor(steps / double(every)) + 2.0;  // the initial state and the last sample
}

// MemAvailable in bytes, or nullopt when /proc/meminfo does not say.
std::optional<double> available_memory() {
    std::ifstream in("/proc/meminfo");
    std::string key, unit;
    double kb = 0.0;
    while (in >> key >> kb >> unit)
        if (key == "MemAvailable:") return kb * 1024.0;
    return std::nullopt;
}

std::string gigabytes(double bytes) {
    char b[64];
    if (bytes >= 1e9) std::snprintf(b, sizeof b, "%.3g GB", bytes / 1e9);
    else std::snprintf(b, sizeof b, "%.3g MB", bytes / 1e6);
    return b;
}

}  // namespace

double memory_estimate(const Scene& scene, long long every, Command command) {
    // The simulator's world: about 40 arrays of its scalar per particle (state, previous
    // positions, stage scratch, properties, the plan's copy of the initial state), the
    // layout in double (6 values) and the substep integrator's two doubles.
    const double value = stored_as_float(scene.run.scalar) ? 4.0 : 8.0;
    const double per_particle = 40.0 * value + 8.0 * 8.0;
    const double sample = 4.0 * 8.0;  // x, y, vx, vy in double
    const double trajectories = command == Command::run ? 0.0 : command == Command::reference ? 1.0 : 3.0;
    const double n = particle_count(scene);
    return n * per_particle + n * sample_count(scene, every) * sample * trajectories;
}

double csv_bytes(const Scene& scene, long long every, double bytes_per_row) {
    return particle_count(scene) * sample_count(scene, every) * bytes_per_row;
}

double trajectory_row_bytes(ScalarKind written) {
    // t and id (about 10 characters each), four values of up to 15 (float, -1.2345678e+38)
    // or 24 (double) characters, six separators.
    return 20.0 + 4.0 * (stored_as_float(written) ? 15.0 : 24.0) + 6.0;
}

void check_resources(double memory_bytes, const std::vector<DiskNeed>& disk, const OutputSet& outputs, bool force) {
    if (force) return;
    const char* way_out = "; --force runs it anyway; nothing was written";
    if (const std::optional<double> have = available_memory(); have && memory_bytes > *have)
        throw CommandError(exit_usage, "the run needs about " + gigabytes(memory_bytes) + " of memory, more than the " +
                                           gigabytes(*have) + " available (MemAvailable, /proc/meminfo)" + way_out);
    for (const DiskNeed& d : disk) {
        if (!d.file) continue;
        const double have = outputs.free_bytes(d.file);
        if (d.bytes > have)
            throw CommandError(exit_usage, d.path + ": the output would take about " + gigabytes(d.bytes) + " of disk, more than the " +
                                               gigabytes(have) + " free on its file system" + way_out);
    }
}

}  // namespace eulerlab::cli
