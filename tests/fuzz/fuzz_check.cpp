// Fuzz target: what `eulerlab check` reads, in memory: a thresholds file, then after a
// line "#--summary" a summary.json; each threshold's figure is looked up in the summary
// and the JUnit XML of the results is written.
//
// A finding is a crash, a sanitizer report, an escape other than the two readers' own
// errors, an error message that does not start with the file at fault, or JUnit text
// holding a character XML 1.0 cannot carry (each aborts the process).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "studies/junit.h"
#include "studies/summary_file.h"
#include "studies/thresholds.h"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_check: %s: %s\n", what, detail.c_str());
    std::abort();
}

void expect_named(const std::string& message, std::string_view file) {
    if (message.compare(0, file.size(), file) != 0) finding("message not naming its file", message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace eulerlab;
    const std::string_view in(reinterpret_cast<const char*>(data), size);
    const std::string_view marker = "\n#--summary\n";
    const std::size_t at = in.find(marker);
    const std::string toml(in.substr(0, at));
    const std::string json = at == std::string_view::npos ? "{}" : std::string(in.substr(at + marker.size()));
    try {
        std::vector<Threshold> thresholds;
        try {
            thresholds = parse_thresholds(toml, "fuzz.toml");
        } catch (const ThresholdFileError& e) {
            for (const std::string& m : e.messages) expect_named(m, "fuzz.toml");
            return 0;
        }
        nlohmann::json summary;
        try {
            summary = parse_summary(json, "summary.json");
        } catch (const InputFileError& e) {
            expect_named(e.what(), "summary.json");
            return 0;
        }
        std::vector<ThresholdResult> results;
        for (const Threshold& th : thresholds) {
            ThresholdResult r;
            r.threshold = th;
            r.summary = "summary.json";
            if (const nlohmann::json* v = find_figure(summary, th.figure); v && v->is_number()) r.value = v->get<double>();
            r.message = th.study + "." + th.figure + " " + bounds_text(th) + " (" + th.why + ")";
            results.push_back(std::move(r));
        }
        for (const char c : junit_xml(results, "fuzz.toml"))
            if (static_cast<unsigned char>(c) < 0x20 && c != '\n') finding("control character in the JUnit XML", std::to_string(static_cast<int>(c)));
    } catch (const std::exception& e) {
        finding("escaped exception", e.what());
    }
    return 0;
}
