#include "studies/frames.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "sim/csv.h"
#include "sim/plan.h"
#include "sim/run.h"
#include "sim/scene_toml.h"
#include "studies/gnuplot.h"

namespace eulerlab {

namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { if (f) std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File open_for_writing(const std::string& path) {
    File f(std::fopen(path.c_str(), "w"));
    if (!f) throw std::runtime_error(path + ": cannot write");
    return f;
}

template <class T>
void write_frames(const Scene& scene, const std::vector<double>& times, const std::string& particles_csv,
                  const std::string& obstacles_csv) {
    const Plan<T> plan = compile_plan<T>(scene);
    File f = open_for_writing(particles_csv);
    write_trajectory_header(f.get());
    std::FILE* fp = f.get();
    RunOptions opt;
    run_simulation<T>(plan, opt, [&](double t, const State<T>& s) {
        for (double want : times)
            if (std::fabs(t - want) < 1e-9) write_trajectory_rows(fp, t, s);
    });
    File o = open_for_writing(obstacles_csv);
    std::fputs("id,x,y,radius\n", o.get());
    for (std::size_t k = 0; k < plan.obstacles.size(); ++k)
        std::fprintf(o.get(), "%zu,%s,%s,%s\n", k, format_number(plan.obstacles.cx[k]).c_str(),
                     format_number(plan.obstacles.cy[k]).c_str(), format_number(plan.obstacles.radius[k]).c_str());
}

}  // namespace

FramesResult draw_frames(const std::string& scene_path, const std::string& name, const std::vector<double>& times,
                         const std::string& out_dir) {
    if (times.size() != 4) throw std::invalid_argument("draw_frames: four times");
    Scene scene = load_scene_file(scene_path);
    double last = 0.0;
    for (double t : times) last = std::max(last, t);
    scene.run.t_end = std::min(scene.run.t_end, last);
    const std::string particles = out_dir + "/" + name + "-frames.csv";
    const std::string obstacles = out_dir + "/" + name + "-obstacles.csv";
    if (stored_as_float(scene.run.scalar)) write_frames<float>(scene, times, particles, obstacles);
    else write_frames<double>(scene, times, particles, obstacles);
    std::string tlist;
    for (double t : times) tlist += (tlist.empty() ? "" : " ") + format_number(t);
    const double ground = scene.ground ? scene.ground->y : -1.0;
    FramesResult r{{particles, obstacles}};
    for (const char* fmt : {"png", "svg"}) {
        run_gnuplot(reports_source_dir() + "/frames.gp",
                    {{"particles", gp_string(particles)},
                     {"obstacles", gp_string(obstacles)},
                     {"times", gp_string(tlist)},
                     {"ground", format_number(ground)},
                     {"width", format_number(scene.world.width)},
                     {"height", format_number(scene.world.height)},
                     {"title", gp_string(name + ": " + std::to_string(scene.particles ? scene.particles->count : 0) +
                                         " particles, integrator " + to_string(scene.run.integrator) + ", dt " +
                                         format_number(scene.run.dt) + " s")},
                     {"out", gp_string(out_dir + "/" + name + "-frames")},
                     {"fmt", gp_string(fmt)}});
        r.files.push_back(out_dir + "/" + name + "-frames." + fmt);
    }
    return r;
}

}  // namespace eulerlab
