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

double memory_estimate(const Scene& scene, long long every, Command command, int extra_trajectories) {
    // Measured (max RSS of runs of 10^6 particles of book-code): 116 bytes per particle in
    // float, 230 in double, that is about 24 values of the scalar (state, previous
    // positions, stage scratch, properties, the plan's initial state) and the layout's 6
    // doubles. The kept trajectories hold x, y, vx, vy in double per particle and sample:
    // measured twice over for reference (its per-particle runs, then the assembled
    // trajectory) and 4.2 times for compare; 2 and 5 are used.
    const double value = stored_as_float(scene.run.scalar) ? 4.0 : 8.0;
    const double per_particle = 24.0 * value + 6.0 * 8.0;
    const double sample = 4.0 * 8.0;
    const double copies =
        (command == Command::run ? 0.0 : command == Command::reference ? 2.0 : 5.0) + double(extra_trajectories);
    const double n = particle_count(scene);
    return n * per_particle + n * sample_count(scene, every) * sample * copies;
}

double csv_bytes(const Scene& scene, long long every, double bytes_per_row) {
    return particle_count(scene) * sample_count(scene, every) * bytes_per_row;
}

double trajectory_row_bytes(ScalarKind written) {
    // Measured on book-code over 30 s (shortest round-trip numbers): 50 bytes per row in
    // float, 85 in double; about 10 % more is used. The longest possible rows are 86 and
    // 122 bytes: the estimate is what such scenes write, not a bound.
    return stored_as_float(written) ? 56.0 : 94.0;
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
