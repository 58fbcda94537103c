#include "studies/study.h"

#include <filesystem>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace eulerlab {

void StudySummary::add(std::string name, double value, std::string unit, std::string doc) {
    figures.push_back({std::move(name), value, std::move(unit), std::move(doc)});
}

const Figure* StudySummary::find(const std::string& name) const {
    for (const Figure& f : figures)
        if (f.name == name) return &f;
    return nullptr;
}

double StudySummary::value(const std::string& name) const {
    const Figure* f = find(name);
    return f ? f->value : std::nan("");
}

std::string StudySummary::text(const std::string& name, int digits) const {
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, value(name));
    return b;
}

nlohmann::json to_json(const StudySummary& s) {
    nlohmann::json j;
    j["study"] = s.study;
    j["quick"] = s.quick;
    j["figures"] = nlohmann::json::object();
    j["units"] = nlohmann::json::object();
    j["docs"] = nlohmann::json::object();
    for (const Figure& f : s.figures) {
        // JSON has no inf or NaN: such a figure is written as null and reads back as NaN,
        // which fails every threshold.
        if (std::isfinite(f.value)) j["figures"][f.name] = f.value;
        else j["figures"][f.name] = nullptr;
        j["units"][f.name] = f.unit;
        j["docs"][f.name] = f.doc;
    }
    j["files"] = s.files;
    j["plots"] = s.plots;
    j["findings"] = s.findings;
    j["explanation"] = s.explanation;
    j["extra"] = s.extra.is_null() ? nlohmann::json::object() : s.extra;
    return j;
}

StudySummary summary_from_json(const nlohmann::json& j) {
    StudySummary s;
    s.study = j.at("study").get<std::string>();
    s.quick = j.value("quick", false);
    for (const auto& [name, v] : j.at("figures").items()) {
        Figure f;
        f.name = name;
        f.value = v.is_number() ? v.get<double>() : std::nan("");
        if (j.contains("units") && j["units"].contains(name)) f.unit = j["units"][name].get<std::string>();
        if (j.contains("docs") && j["docs"].contains(name)) f.doc = j["docs"][name].get<std::string>();
        s.figures.push_back(std::move(f));
    }
    if (j.contains("files")) s.files = j["files"].get<std::vector<std::string>>();
    if (j.contains("plots")) s.plots = j["plots"].get<std::vector<std::string>>();
    if (j.contains("findings")) s.findings = j["findings"].get<std::vector<std::string>>();
    s.explanation = j.value("explanation", std::string{});
    if (j.contains("extra")) s.extra = j["extra"];
    return s;
}

void write_summary(const StudySummary& s, const std::string& path) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp);
        f << to_json(s).dump(2) << "\n";
        if (!f) throw std::runtime_error(path + ": cannot write");
    }
    std::filesystem::rename(tmp, path);
}

const StudyInfo* find_study(const std::string& name) {
    for (const StudyInfo& s : all_studies())
        if (name == s.name) return &s;
    return nullptr;
}

namespace {

struct StudySetup {
    bool quick = false;
    std::uint64_t seed = 1;
};

template <class A>
void fields(A& a, StudySetup& s) { a(s.quick, s.seed); }

std::string identity_of(const StudySetup& s) {
    return std::string(s.quick ? "quick" : "full") + " size, seed " + std::to_string(s.seed);
}

StudySummary run_with(const StudyInfo& info, const StudySetup& setup, const std::string& out_root, Sweep& sweep) {
    StudyContext ctx;
    ctx.quick = setup.quick;
    ctx.out_dir = out_root + "/" + info.name;
    ctx.seed = setup.seed;
    ctx.sweep = &sweep;
    std::vector<GnuplotJob> plots;
    ctx.plots = &plots;
    std::filesystem::create_directories(ctx.out_dir);
    StudySummary s = info.run(ctx);
    s.study = info.name;
    s.quick = setup.quick;
    if (sweep.partial()) return s;
    run_gnuplot_jobs(plots);
    write_summary(s, ctx.out_dir + "/summary.json");
    return s;
}

}  // namespace

StudySummary run_study(const StudyInfo& info, bool quick, const std::string& out_root, std::uint64_t seed) {
    Sweep sweep;
    return run_with(info, {quick, seed}, out_root, sweep);
}

std::string run_study_shard(const StudyInfo& info, bool quick, const std::string& out_root, std::uint64_t seed,
                            ShardSpec shard) {
    Sweep sweep = Sweep::sharded(shard);
    const StudySetup setup{quick, seed};
    run_with(info, setup, out_root, sweep);
    ShardRecord& r = sweep.record();
    r.kind = "study";
    r.name = info.name;
    r.identity = identity_of(setup);
    r.setup = archive::to_bytes(setup);
    const std::string path = out_root + "/" + info.name + "/" + shard_file_name(shard);
    write_shard_record(r, path);
    return path;
}

StudySummary merge_study(const StudyInfo& info, std::vector<ShardRecord> shards, const std::string& out_root) {
    const StudySetup setup = archive::from_bytes<StudySetup>(shards.front().setup);
    Sweep sweep = Sweep::replay(std::move(shards));
    return run_with(info, setup, out_root, sweep);
}

}  // namespace eulerlab
