#include "studies/thresholds.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

#include <toml++/toml.h>

#include "studies/regular_file.h"
#include "studies/summary_file.h"

namespace eulerlab {

namespace {

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += (s.empty() ? "" : "\n") + l;
    return s;
}

std::string position(const std::string& path, const toml::source_region& r) {
    return path + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

// Reads one entry; every problem goes to errors, so a file shows all of them at once.
struct EntryReader {
    const std::string& path;
    std::vector<std::string>& errors;

    void error(const toml::node& n, const std::string& message) {
        errors.push_back(position(path, n.source()) + ": " + message);
    }

    std::optional<double> number(const toml::table& t, const char* key) {
        const toml::node* n = t.get(key);
        if (!n) return std::nullopt;
        const std::optional<double> v = n->value<double>();   // an integer reads as a double too
        if (!v || n->is_boolean()) error(*n, std::string(key) + " must be a number");
        else if (!std::isfinite(*v)) error(*n, std::string(key) + " must be finite");
        else return v;
        return std::nullopt;
    }

    // A study names a folder of the results: no path separators, no hidden or parent folder.
    std::optional<std::string> name(const toml::table& t, const char* key, bool is_study) {
        const toml::node* n = t.get(key);
        if (!n) {
            error(t, std::string("a threshold needs ") + key + " (a string)");
            return std::nullopt;
        }
        const toml::value<std::string>* s = n->as_string();
        if (!s) error(*n, std::string(key) + " must be a string");
        else if (s->get().empty()) error(*n, std::string(key) + " must not be empty");
        else if (is_study && (s->get().find('/') != std::string::npos || s->get()[0] == '.'))
            error(*n, "study '" + s->get() + "' must name a folder of the results (no '/', no leading '.')");
        else return s->get();
        return std::nullopt;
    }

    void read(const toml::table& t, std::vector<Threshold>& out) {
        Threshold th;
        th.file = path;
        th.line = static_cast<int>(t.source().begin.line);
        th.where = position(path, t.source());
        const std::size_t errors_before = errors.size();
        for (const auto& [k, v] : t) {
            const std::string_view name_ = k.str();
            if (name_ != "study" && name_ != "figure" && name_ != "min" && name_ != "max" && name_ != "why")
                errors.push_back(position(path, k.source()) + ": unknown key '" + std::string(name_) +
                                 "' in a threshold (keys: study, figure, min, max, why)");
        }
        const std::optional<std::string> study = name(t, "study", true);
        const std::optional<std::string> figure = name(t, "figure", false);
        th.min = number(t, "min");
        th.max = number(t, "max");
        if (!t.get("min") && !t.get("max")) error(t, "a threshold needs min and/or max");
        if (th.min && th.max && *th.min > *th.max)
            error(*t.get("min"), "min = " + number_text(*th.min) + " is above max = " + number_text(*th.max) +
                                     ": no value can hold");
        if (const toml::node* w = t.get("why")) {
            if (const toml::value<std::string>* s = w->as_string()) th.why = s->get();
            else error(*w, "why must be a string");
        }
        if (errors.size() != errors_before) return;
        th.study = *study;
        th.figure = *figure;
        th.study_where = position(path, t.get("study")->source());
        th.figure_where = position(path, t.get("figure")->source());
        out.push_back(std::move(th));
    }
};

std::string figure_value_problem(const nlohmann::json& v) {
    if (v.is_number() || v.is_null()) return {};
    const std::string type = v.type_name();
    return (type == "array" || type == "object" ? "is an " : "is a ") + type + ", not a number";
}

}  // namespace

ThresholdFileError::ThresholdFileError(std::vector<std::string> messages_)
    : std::runtime_error(joined(messages_)), messages(std::move(messages_)) {}

std::string number_text(double v) {
    char b[64];
    const auto r = std::to_chars(b, b + sizeof b, v);
    return std::string(b, r.ptr);
}

std::string bounds_text(const Threshold& th) {
    // (appended rather than "literal" + temporary, which GCC 12 warns about falsely)
    std::string s;
    if (th.min && th.max) s.append("[").append(number_text(*th.min)).append(", ").append(number_text(*th.max)).append("]");
    else if (th.min) s.append(">= ").append(number_text(*th.min));
    else s.append("<= ").append(number_text(*th.max));
    return s;
}

std::vector<Threshold> load_thresholds(const std::string& path) {
    std::string text;
    try {
        text = read_regular_file(path);
    } catch (const InputFileError& e) {
        throw ThresholdFileError({e.what()});
    }
    return parse_thresholds(text, path);
}

std::vector<Threshold> parse_thresholds(const std::string& text, const std::string& path) {
    toml::table doc;
    try {
        doc = toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        throw ThresholdFileError({position(path, e.source()) + ": " + std::string(e.description())});
    }
    std::vector<std::string> errors;
    std::vector<Threshold> out;
    EntryReader reader{path, errors};
    for (const auto& [key, node] : doc) {
        if (key.str() != "threshold")
            errors.push_back(position(path, key.source()) + ": unknown key '" + std::string(key.str()) +
                             "' (expected [[threshold]] entries)");
    }
    if (const toml::node* n = doc.get("threshold")) {
        const toml::array* arr = n->as_array();
        if (!arr) {
            reader.error(*n, "threshold must be an array of tables: write each entry as [[threshold]] (double brackets)");
        } else {
            for (const toml::node& e : *arr) {
                if (const toml::table* t = e.as_table()) reader.read(*t, out);
                else reader.error(e, "a threshold must be a table ([[threshold]] with study, figure, min/max, why)");
            }
        }
    }
    if (errors.empty() && out.empty())
        errors.push_back(path + ": no [[threshold]] entries: a thresholds file that checks nothing is an error");
    if (!errors.empty()) throw ThresholdFileError(std::move(errors));
    return out;
}

std::vector<ThresholdResult> check_thresholds(const std::vector<Threshold>& thresholds,
                                              const std::string& results_dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(results_dir, ec))
        throw ThresholdFileError({results_dir + ": the results folder does not exist or is not a directory"});
    std::vector<std::string> errors;
    // Each study's summary once: nullopt when it could not be read (the error is listed once).
    std::map<std::string, std::optional<nlohmann::json>> summaries;
    std::vector<ThresholdResult> results;
    for (const Threshold& th : thresholds) {
        const std::string file = results_dir + "/" + th.study + "/summary.json";
        if (!summaries.count(th.study)) {
            std::optional<nlohmann::json>& s = summaries[th.study];
            if (!std::filesystem::exists(std::filesystem::symlink_status(file, ec)))
                errors.push_back(th.study_where + ": study '" + th.study + "' has no summary in the results: " +
                                 file + " does not exist");
            else try {
                s = read_summary(file);
            } catch (const InputFileError& e) {
                errors.push_back(e.what());
            }
        }
        const std::optional<nlohmann::json>& s = summaries[th.study];
        if (!s) continue;
        const nlohmann::json* v = find_figure(*s, th.figure);
        if (!v) {
            errors.push_back(th.figure_where + ": figure '" + th.figure + "' is not in " + file);
            continue;
        }
        if (const std::string p = figure_value_problem(*v); !p.empty()) {
            errors.push_back(th.figure_where + ": figure '" + th.figure + "' in " + file + " " + p);
            continue;
        }
        ThresholdResult r;
        r.threshold = th;
        r.summary = file;
        const std::string label = th.study + "." + th.figure;
        const std::string why = th.why.empty() ? "" : " (" + th.why + ")";
        if (v->is_null()) {
            // Null is how a summary writes a figure that was not finite, and compare an error
            // below what the reference resolves: neither is a measurement within bounds.
            const auto un = s->find("unresolved");
            const bool unresolved = un != s->end() && un->is_array() &&
                                    std::find(un->begin(), un->end(), th.figure) != un->end();
            r.message = label + " = null, bounds " + bounds_text(th) +
                        (unresolved ? ": unresolved (below 10x the reference's error estimate; raw_errors." +
                                          th.figure + " holds the raw value)"
                                    : ": not a finite number") + why;
        } else {
            const double x = v->get<double>();
            r.value = x;
            r.holds = !(th.min && !(x >= *th.min)) && !(th.max && !(x <= *th.max));
            const char* verdict = r.holds ? ": holds" : (th.min && !(x >= *th.min)) ? ": below the minimum" : ": above the maximum";
            r.message = label + " = " + number_text(x) + ", bounds " + bounds_text(th) + verdict + why;
        }
        results.push_back(std::move(r));
    }
    if (!errors.empty()) throw ThresholdFileError(std::move(errors));
    return results;
}

}  // namespace eulerlab
