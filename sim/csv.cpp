#include "sim/csv.h"

#include <charconv>

namespace eulerlab {

namespace {

template <class V>
char* put(char* p, char* end, V v) {
    return std::to_chars(p, end, v).ptr;
}

}  // namespace

std::string format_number(double v) {
    char buf[32];
    return std::string(buf, put(buf, buf + sizeof buf, v));
}

std::string format_number(float v) {
    char buf[32];
    return std::string(buf, put(buf, buf + sizeof buf, v));
}

void write_trajectory_header(std::FILE* f) { std::fputs("t,id,x,y,vx,vy\n", f); }

template <class T>
void write_trajectory_rows(std::FILE* f, double t, const State<T>& s) {
    char tbuf[32];
    const std::size_t tlen = static_cast<std::size_t>(put(tbuf, tbuf + sizeof tbuf, t) - tbuf);
    char line[256];
    for (std::size_t i = 0; i < s.size(); ++i) {
        char* p = line;
        char* end = line + sizeof line;
        for (std::size_t c = 0; c < tlen; ++c) *p++ = tbuf[c];
        *p++ = ',';
        p = put(p, end, i);
        for (T v : {s.x[i], s.y[i], s.vx[i], s.vy[i]}) {
            *p++ = ',';
            p = put(p, end, v);
        }
        *p++ = '\n';
        std::fwrite(line, 1, static_cast<std::size_t>(p - line), f);
    }
}

void write_events(std::FILE* f, const EventLog& events, ScalarKind scalar) {
    std::fputs("t,id,kind,target,vn_in,vn_out\n", f);
    for (const ImpactEvent& e : events) {
        const std::string vin = stored_as_float(scalar) ? format_number(float(e.vn_in)) : format_number(e.vn_in);
        const std::string vout = stored_as_float(scalar) ? format_number(float(e.vn_out)) : format_number(e.vn_out);
        std::fprintf(f, "%s,%zu,%s,%d,%s,%s\n", format_number(e.t).c_str(), e.id, to_string(e.kind), e.target,
                     vin.c_str(), vout.c_str());
    }
}

template void write_trajectory_rows(std::FILE*, double, const State<float>&);
template void write_trajectory_rows(std::FILE*, double, const State<double>&);

}  // namespace eulerlab
