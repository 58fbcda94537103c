// A byte archive for the results of a sweep's runs, so that a shard (studies/sweep.h)
// can hand its results to `eulerlab merge`, which rebuilds the tables from them exactly:
// numbers are stored as their bytes (NaN, inf and the last bit kept), so that a merged
// study is the same, byte for byte, as one run in one process.
//
// A type is archived member by member: arithmetic types and enums as bytes, strings,
// vectors, optionals and pairs by their parts, and any other type through a free function
// `fields(A& a, T& v)` (found by argument-dependent lookup) that lists the members once:
// `a(v.x, v.y, ...)`. The same function reads and writes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace eulerlab::archive {

// A string a result points at (a name from a static table): stored as text, read back
// as a pointer into a pool that lives as long as the process.
const char* intern(const std::string& s);

template <class T> struct is_vector : std::false_type {};
template <class T, class Al> struct is_vector<std::vector<T, Al>> : std::true_type {};
template <class T> struct is_optional : std::false_type {};
template <class T> struct is_optional<std::optional<T>> : std::true_type {};
template <class T> struct is_pair : std::false_type {};
template <class T, class U> struct is_pair<std::pair<T, U>> : std::true_type {};

struct Writer;
struct Reader;

template <class A, class T>
void io(A& a, T& v);

template <class Derived>
struct Base {
    template <class... T>
    void operator()(T&... v) { (io(static_cast<Derived&>(*this), v), ...); }
};

struct Writer : Base<Writer> {
    static constexpr bool reading = false;
    std::string bytes;
    void raw(const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); }
};

struct Reader : Base<Reader> {
    static constexpr bool reading = true;
    const std::string& bytes;
    std::size_t pos = 0;
    explicit Reader(const std::string& b) : bytes(b) {}
    void raw(void* p, std::size_t n) {
        if (n > bytes.size() - pos) throw std::runtime_error("archive: truncated record");
        std::memcpy(p, bytes.data() + pos, n);
        pos += n;
    }
};

template <class A>
std::size_t io_size(A& a, std::size_t n) {
    std::uint64_t m = n;
    a.raw(&m, sizeof m);
    return static_cast<std::size_t>(m);
}

template <class A, class T>
void io(A& a, T& v) {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
        a.raw(&v, sizeof v);
    } else if constexpr (std::is_same_v<T, const char*>) {
        std::string s = v ? v : "";
        io(a, s);
        if constexpr (A::reading) v = intern(s);
    } else if constexpr (std::is_same_v<T, std::string>) {
        const std::size_t n = io_size(a, v.size());
        if constexpr (A::reading) v.resize(n);
        a.raw(v.data(), n);
    } else if constexpr (std::is_same_v<T, std::vector<bool>>) {
        const std::size_t n = io_size(a, v.size());
        if constexpr (A::reading) v.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            bool b = v[i];
            io(a, b);
            v[i] = b;
        }
    } else if constexpr (is_vector<T>::value) {
        const std::size_t n = io_size(a, v.size());
        if constexpr (A::reading) v.resize(n);
        for (auto& x : v) io(a, x);
    } else if constexpr (is_optional<T>::value) {
        bool has = v.has_value();
        io(a, has);
        if constexpr (A::reading) {
            if (has) v.emplace(); else v.reset();
        }
        if (has) io(a, *v);
    } else if constexpr (is_pair<T>::value) {
        io(a, v.first);
        io(a, v.second);
    } else {
        fields(a, v);
    }
}

template <class T>
std::string to_bytes(const T& v) {
    Writer w;
    io(w, const_cast<T&>(v));  // the writer only reads v
    return std::move(w.bytes);
}

template <class T>
T from_bytes(const std::string& bytes) {
    Reader r(bytes);
    T v{};
    io(r, v);
    if (r.pos != bytes.size()) throw std::runtime_error("archive: record longer than its type");
    return v;
}

}  // namespace eulerlab::archive
