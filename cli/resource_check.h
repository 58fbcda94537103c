// Refusing up front a command that would run out of memory or disk: the need is
// estimated from the scene (particles, samples, bytes per value) before anything is
// allocated, and compared with what the machine has (MemAvailable in /proc/meminfo, the
// free space of each output's file system). Exit 2 with both figures; --force runs anyway.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "cli/output_files.h"
#include "sim/scene.h"

namespace eulerlab::cli {

enum class Command { run, reference, compare };

// Bytes the command holds at its peak: per-particle state, properties and scratch of the
// simulator; the trajectories kept in memory (reference and compare keep every sample of
// every particle in double: compare the simulator's, the reference's and the reference's
// error estimate). Figures measured, see resource_check.cpp.
// extra_trajectories: further trajectories the command keeps (compare --budget: one).
double memory_estimate(const Scene& scene, long long steps_per_sample, Command command, int extra_trajectories = 0);

// Bytes of a CSV of one row per particle per sample, bytes_per_row each.
double csv_bytes(const Scene& scene, long long steps_per_sample, double bytes_per_row);

// Typical bytes per row of the trajectory CSV (t,id,x,y,vx,vy) written in that
// arithmetic, and of compare's error CSV (114 measured on drop-ground, 10 % more).
double trajectory_row_bytes(ScalarKind written);
inline constexpr double error_row_bytes = 125.0;

struct DiskNeed {
    std::FILE* file;   // an output of the set (nullptr: not given)
    double bytes;
    std::string path;  // as given, for the message
};

// Throws CommandError(exit_usage) when an estimate exceeds what is available, unless force.
void check_resources(double memory_bytes, const std::vector<DiskNeed>& disk, const OutputSet& outputs, bool force);

}  // namespace eulerlab::cli
