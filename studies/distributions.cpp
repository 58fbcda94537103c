#include "studies/distributions.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "sim/csv.h"
#include "studies/gnuplot.h"

namespace eulerlab {

std::vector<double> impacts_per_particle(const EventLog& events, std::size_t particles, double min_speed) {
    std::vector<double> n(particles, 0.0);
    for (const ImpactEvent& e : events)
        if (e.kind != EventKind::wrap && e.id < particles && std::fabs(e.vn_in) >= min_speed) n[e.id] += 1.0;
    return n;
}

double visible_impact_speed(double gravity, double dt) { return 2.0 * std::fabs(gravity) * dt; }

namespace {

std::vector<double> final_x(const Trajectory& tr, std::size_t particles) {
    if (tr.samples.empty()) return {};
    const std::vector<double>& x = tr.samples.back().x;
    return {x.begin(), x.begin() + std::ptrdiff_t(std::min(particles, x.size()))};
}

void write_cdf(std::FILE* f, std::vector<double> v) {
    std::sort(v.begin(), v.end());
    for (std::size_t i = 0; i < v.size(); ++i)
        std::fprintf(f, "%s,%s\n", format_number(v[i]).c_str(),
                     format_number(double(i + 1) / double(v.size())).c_str());
}

}  // namespace

DistributionAgreement distribution_agreement(const Trajectory& a, const Trajectory& b, std::size_t particles,
                                             double min_speed) {
    DistributionAgreement d;
    d.final_x_a = final_x(a, particles);
    d.final_x_b = final_x(b, particles);
    d.impacts_a = impacts_per_particle(a.events, particles);
    d.impacts_b = impacts_per_particle(b.events, particles);
    d.final_x = ks_two_sample(d.final_x_a, d.final_x_b);
    d.impacts = ks_two_sample(d.impacts_a, d.impacts_b);
    d.min_speed = min_speed;
    d.fast_impacts_a = impacts_per_particle(a.events, particles, min_speed);
    d.fast_impacts_b = impacts_per_particle(b.events, particles, min_speed);
    d.fast_impacts = ks_two_sample(d.fast_impacts_a, d.fast_impacts_b);
    return d;
}

void write_distribution_csv(std::FILE* f, const DistributionAgreement& d) {
    std::fputs("# value,cdf; blocks: book final x, reference final x, book impacts, reference impacts, book fast "
               "impacts, reference fast impacts\n",
               f);
    const std::vector<double>* blocks[] = {&d.final_x_a,      &d.final_x_b,      &d.impacts_a,
                                           &d.impacts_b,      &d.fast_impacts_a, &d.fast_impacts_b};
    for (std::size_t k = 0; k < 6; ++k) {
        if (k > 0) std::fputs("\n\n", f);
        write_cdf(f, *blocks[k]);
    }
}

std::vector<std::string> plot_distributions(const std::string& prefix, const DistributionAgreement& d,
                                            const std::string& title) {
    const std::string data = prefix + "-distribution.csv";
    {
        std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(data.c_str(), "w"), &std::fclose);
        if (!f) throw std::runtime_error(data + ": cannot write");
        write_distribution_csv(f.get(), d);
        if (std::ferror(f.get())) throw std::runtime_error(data + ": write failed");
    }
    std::vector<std::string> files{data};
    const auto ks = [](const KsResult& r) {
        char b[128];
        std::snprintf(b, sizeof b, "KS D = %.3g (5 %% critical %.3g, p = %.2g)", r.distance, r.critical_5,
                      r.p_value);
        return std::string(b);
    };
    for (const char* fmt : {"png", "svg"}) {
        run_gnuplot(reports_source_dir() + "/compare-distribution.gp",
                    {{"data", gp_string(data)},
                     {"title", gp_string(title)},
                     {"ks_x", gp_string(ks(d.final_x))},
                     {"ks_impacts", gp_string(ks(d.impacts))},
                     {"ks_fast", gp_string(ks(d.fast_impacts))},
                     {"min_speed", format_number(d.min_speed)},
                     {"out", gp_string(prefix + "-distribution")},
                     {"fmt", gp_string(fmt)}});
        files.push_back(prefix + "-distribution." + fmt);
    }
    return files;
}

}  // namespace eulerlab
