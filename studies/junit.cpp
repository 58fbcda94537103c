#include "studies/junit.h"

#include <algorithm>
#include <cstdint>

namespace eulerlab {

namespace {

constexpr std::string_view replacement = "\xEF\xBF\xBD";   // U+FFFD in UTF-8

// Length of the well-formed UTF-8 sequence at s[i] that XML allows (a character of
// U+0080 and up), or 0. Overlong forms, surrogates and code points above U+10FFFF are
// not well formed.
std::size_t utf8_length(std::string_view s, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<std::uint8_t>(s[i + k]); };
    const auto cont = [&](std::size_t k) { return i + k < s.size() && (b(k) & 0xC0) == 0x80; };
    const std::uint8_t c = b(0);
    std::size_t n;
    std::uint32_t cp;
    if (c >= 0xC2 && c <= 0xDF) { n = 2; cp = c & 0x1F; }
    else if (c >= 0xE0 && c <= 0xEF) { n = 3; cp = c & 0x0F; }
    else if (c >= 0xF0 && c <= 0xF4) { n = 4; cp = c & 0x07; }
    else return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if (!cont(k)) return 0;
        cp = (cp << 6) | (b(k) & 0x3F);
    }
    const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < least[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF) || cp == 0xFFFE || cp == 0xFFFF) return 0;
    return n;
}

std::string attr(const char* name, std::string_view value) {
    return std::string(" ") + name + "=\"" + xml_escaped(value) + "\"";
}

}  // namespace

std::string xml_escaped(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c >= 0x80) {
            const std::size_t n = utf8_length(s, i);
            if (n) out.append(s.substr(i, n));
            else out.append(replacement);
            i += n ? n : 1;
            continue;
        }
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            case '\t': out += "&#9;"; break;
            case '\n': out += "&#10;"; break;
            case '\r': out += "&#13;"; break;
            default:
                if (c < 0x20) out.append(replacement);
                else out += static_cast<char>(c);
        }
        ++i;
    }
    return out;
}

std::string junit_xml(const std::vector<ThresholdResult>& results, const std::string& thresholds_path) {
    const auto failures = std::count_if(results.begin(), results.end(), [](const ThresholdResult& r) { return !r.holds; });
    const std::string counts = attr("tests", std::to_string(results.size())) + attr("failures", std::to_string(failures)) +
                               attr("errors", "0");
    std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    x += "<testsuites" + attr("name", "eulerlab check") + counts + ">\n";
    x += "  <testsuite" + attr("name", "eulerlab check " + thresholds_path) + counts + attr("skipped", "0") + ">\n";
    for (const ThresholdResult& r : results) {
        const Threshold& th = r.threshold;
        x += "    <testcase" + attr("classname", "eulerlab.check." + th.study) + attr("name", th.study + "." + th.figure) +
             attr("file", th.file) + attr("line", std::to_string(th.line)) + attr("time", "0") + ">\n";
        // The body repeats the message with where it came from, for viewers that show only one.
        const std::string detail = r.message + "\nsummary: " + r.summary + "\nthreshold: " + th.where;
        if (r.holds) {
            x += "      <system-out>" + xml_escaped(detail) + "</system-out>\n";
        } else {
            x += "      <failure" + attr("type", "threshold") + attr("message", r.message) + ">" + xml_escaped(detail) +
                 "</failure>\n";
        }
        x += "    </testcase>\n";
    }
    x += "  </testsuite>\n</testsuites>\n";
    return x;
}

}  // namespace eulerlab
