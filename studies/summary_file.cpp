#include "studies/summary_file.h"

namespace eulerlab {

namespace {

std::string line_col(const std::string& text, std::size_t offset) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') { ++line; col = 1; }
        else ++col;
    }
    return std::to_string(line) + ":" + std::to_string(col);
}

// Offset of the bracket that opens level max_depth + 1, or npos. Brackets inside strings
// do not count; an escape skips the character after the backslash.
std::size_t too_deep_at(const std::string& text, int max_depth) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_depth) return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::string::npos;
}

}  // namespace

nlohmann::json read_summary(const std::string& path) { return parse_summary(read_regular_file(path), path); }

nlohmann::json parse_summary(const std::string& text, const std::string& path) {
    if (const std::size_t at = too_deep_at(text, max_summary_depth); at != std::string::npos)
        throw InputFileError(path + ":" + line_col(text, at) + ": JSON nested deeper than " +
                             std::to_string(max_summary_depth) + " levels");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is 1-based: the byte the parser stopped at.
        const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
        std::string what = e.what();
        // nlohmann's text starts with its own "[json.exception.parse_error.101] parse error at
        // line L, column C: "; the position is given in the usual form instead.
        if (const std::size_t colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        throw InputFileError(path + ":" + line_col(text, at) + ": invalid JSON: " + what);
    } catch (const nlohmann::json::exception& e) {
        // Other parser errors (a number beyond double, 1e400) carry no position.
        std::string what = e.what();
        if (const std::size_t close = what.find("] "); close != std::string::npos) what = what.substr(close + 2);
        throw InputFileError(path + ": invalid JSON: " + what);
    }
    if (!j.is_object()) throw InputFileError(path + ":1:1: a summary must be a JSON object");
    return j;
}

const nlohmann::json* find_figure(const nlohmann::json& summary, const std::string& figure) {
    const auto figures = summary.find("figures");
    const nlohmann::json& root = figures != summary.end() && figures->is_object() ? *figures : summary;
    if (const auto it = root.find(figure); it != root.end()) return &*it;
    const nlohmann::json* node = &root;
    std::size_t from = 0;
    for (;;) {
        const std::size_t dot = figure.find('.', from);
        const std::string part = figure.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
        if (!node->is_object()) return nullptr;
        const auto it = node->find(part);
        if (it == node->end()) return nullptr;
        node = &*it;
        if (dot == std::string::npos) return node;
        from = dot + 1;
    }
}

}  // namespace eulerlab
