// The chapter's pictures: frames of a preset at four times (Figures 8-1 to 8-4), drawn
// by reports/frames.gp from the CSV written here.
#pragma once

#include <string>
#include <vector>

namespace eulerlab {

struct FramesResult {
    std::vector<std::string> files;   // CSV and plots written
};

// Runs the scene (its own integrator and scalar) and writes, in out_dir,
// NAME-frames.csv, NAME-obstacles.csv and NAME-frames.{png,svg}.
FramesResult draw_frames(const std::string& scene_path, const std::string& name, const std::vector<double>& times,
                         const std::string& out_dir);

}  // namespace eulerlab
