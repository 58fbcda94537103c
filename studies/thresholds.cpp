#include "studies/thresholds.h"

#include <cmath>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

namespace eulerlab {

namespace {

std::string position(const std::string& path, const toml::source_region& r) {
    return path + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

std::optional<double> number_of(const toml::node* n, const std::string& path, const char* key) {
    if (!n) return std::nullopt;
    if (auto v = n->value<double>()) {
        if (!std::isfinite(*v)) throw ThresholdFileError(position(path, n->source()) + ": " + key + " must be finite");
        return *v;
    }
    throw ThresholdFileError(position(path, n->source()) + ": " + key + " must be a number");
}

}  // namespace

std::vector<Threshold> load_thresholds(const std::string& path) {
    toml::table doc;
    try {
        doc = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        throw ThresholdFileError(position(path, e.source()) + ": " + std::string(e.description()));
    }
    std::vector<Threshold> out;
    for (const auto& [key, node] : doc) {
        if (key.str() != "threshold")
            throw ThresholdFileError(position(path, node.source()) + ": unknown key '" + std::string(key.str()) +
                                     "' (expected [[threshold]] entries)");
    }
    const toml::array* arr = doc["threshold"].as_array();
    if (!arr) return out;
    for (const toml::node& n : *arr) {
        const toml::table* t = n.as_table();
        if (!t) throw ThresholdFileError(position(path, n.source()) + ": a threshold must be a table");
        Threshold th;
        th.where = position(path, t->source());
        for (const auto& [k, v] : *t) {
            const std::string name(k.str());
            if (name != "study" && name != "figure" && name != "min" && name != "max" && name != "why")
                throw ThresholdFileError(position(path, v.source()) + ": unknown key '" + name + "'");
        }
        const auto study = (*t)["study"].value<std::string>();
        const auto figure = (*t)["figure"].value<std::string>();
        if (!study || !figure)
            throw ThresholdFileError(th.where + ": a threshold needs study and figure (strings)");
        th.study = *study;
        th.figure = *figure;
        th.min = number_of(t->get("min"), path, "min");
        th.max = number_of(t->get("max"), path, "max");
        if (!th.min && !th.max) throw ThresholdFileError(th.where + ": a threshold needs min and/or max");
        th.why = (*t)["why"].value_or(std::string{});
        out.push_back(std::move(th));
    }
    return out;
}

std::vector<ThresholdViolation> check_thresholds(const std::vector<Threshold>& thresholds,
                                                 const std::string& results_dir) {
    std::map<std::string, nlohmann::json> summaries;
    std::vector<ThresholdViolation> bad;
    for (const Threshold& th : thresholds) {
        if (!summaries.count(th.study)) {
            std::ifstream f(results_dir + "/" + th.study + "/summary.json");
            nlohmann::json j;
            if (f) {
                try { f >> j; } catch (const nlohmann::json::exception&) { j = nullptr; }
            }
            summaries[th.study] = j;
        }
        const nlohmann::json& j = summaries[th.study];
        const std::string label = th.study + "." + th.figure;
        if (j.is_null() || !j.contains("figures")) {
            bad.push_back({th, std::nullopt, label + ": no readable summary " + results_dir + "/" + th.study +
                                                 "/summary.json"});
            continue;
        }
        if (!j["figures"].contains(th.figure)) {
            bad.push_back({th, std::nullopt, label + ": figure missing from the summary"});
            continue;
        }
        const nlohmann::json& v = j["figures"][th.figure];
        const double x = v.is_number() ? v.get<double>() : std::nan("");
        const bool below = th.min && !(x >= *th.min);   // NaN fails both
        const bool above = th.max && !(x <= *th.max);
        if (below || above) {
            char b[256];
            std::snprintf(b, sizeof b, ": %.6g is %s %.6g", x, below ? "below min" : "above max",
                          below ? *th.min : *th.max);
            bad.push_back({th, x, label + b + (th.why.empty() ? "" : " (" + th.why + ")")});
        }
    }
    return bad;
}

}  // namespace eulerlab
