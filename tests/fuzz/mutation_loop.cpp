// A blind mutation loop around a libFuzzer target, for builds without clang's libFuzzer
// (the g++ build that ctest runs): each execution takes a seed input, stacks 1-4 random
// mutations (bit flips, interesting bytes, deletions, duplicated ranges, dictionary
// tokens, splices with another seed) and calls LLVMFuzzerTestOneInput. Same seed, same
// sequence of inputs. Unlike libFuzzer it has no coverage feedback: it finds what lies a
// few mutations from the seeds. On a crash the input is written to crash-SEED-N before
// the process dies, so it can be replayed with `mutation_loop --replay FILE`.
//
// Usage: mutation_loop [--runs N] [--seed S] [--max-len BYTES] [--dict FILE] SEEDS...
//        mutation_loop --replay FILE...
// SEEDS are files or directories of files; FILE of --dict is in libFuzzer's format.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using Bytes = std::string;

// What the crash handler writes: the input under test and its file name, kept in
// static storage so that the handler only calls open, write and close.
const Bytes* current = nullptr;
char crash_name[64];

void on_crash(int sig) {
    if (current) {
        const int fd = ::open(crash_name, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            ssize_t ignored = ::write(fd, current->data(), current->size());
            (void)ignored;
            ::close(fd);
        }
        const char msg[] = "mutation_loop: crash; input written to ";
        ssize_t ignored = ::write(2, msg, sizeof msg - 1);
        ignored = ::write(2, crash_name, std::strlen(crash_name));
        ignored = ::write(2, "\n", 1);
        (void)ignored;
    }
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

Bytes read_file(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// libFuzzer's dictionary format: one token a line, name="value" or "value", with \\, \"
// and \xNN escapes; '#' starts a comment line.
std::vector<Bytes> read_dict(const std::string& path) {
    std::vector<Bytes> tokens;
    std::ifstream f(path);
    for (std::string line; std::getline(f, line);) {
        const std::size_t a = line.find('"'), b = line.rfind('"');
        if (line.empty() || line[0] == '#' || a == std::string::npos || b <= a) continue;
        Bytes t;
        for (std::size_t i = a + 1; i < b; ++i) {
            if (line[i] == '\\' && i + 1 < b) {
                ++i;
                if (line[i] == 'x' && i + 2 < b) {
                    t += static_cast<char>(std::stoi(line.substr(i + 1, 2), nullptr, 16));
                    i += 2;
                } else {
                    t += line[i];
                }
            } else {
                t += line[i];
            }
        }
        tokens.push_back(t);
    }
    return tokens;
}

struct Mutator {
    std::mt19937_64 rng;
    const std::vector<Bytes>& seeds;
    const std::vector<Bytes>& dict;
    std::size_t max_len;

    std::size_t below(std::size_t n) { return n ? std::uniform_int_distribution<std::size_t>(0, n - 1)(rng) : 0; }

    void mutate_once(Bytes& b) {
        static const char interesting[] = {'\0', '\n', '"', '\'', '[', ']', '{', '}', '=', '.', ',', '-', '+', '#',
                                           '0', '1', '9', 'e', ' ', '\\', '\x7f', '\xff', '\xc3'};
        const std::size_t pos = below(b.size() + 1);
        switch (below(8)) {
            case 0: if (!b.empty()) b[below(b.size())] ^= static_cast<char>(1u << below(8)); break;
            case 1: if (!b.empty()) b[below(b.size())] = interesting[below(sizeof interesting)]; break;
            case 2: if (!b.empty()) b.erase(below(b.size()), 1 + below(8)); break;
            case 3: if (!dict.empty()) b.insert(pos, dict[below(dict.size())]); break;
            case 4:
                if (!dict.empty() && pos < b.size()) {
                    const Bytes& t = dict[below(dict.size())];
                    b.replace(pos, std::min(t.size(), b.size() - pos), t);
                }
                break;
            case 5:
                if (!b.empty()) {
                    const std::size_t from = below(b.size()), n = 1 + below(std::min<std::size_t>(64, b.size() - from));
                    b.insert(pos, b.substr(from, n));
                }
                break;
            case 6: {
                const Bytes& other = seeds[below(seeds.size())];
                b = b.substr(0, pos) + other.substr(std::min(below(other.size() + 1), other.size()));
                break;
            }
            default: b.insert(pos, 1, static_cast<char>(below(256))); break;
        }
        if (b.size() > max_len) b.resize(max_len);
    }

    Bytes next() {
        Bytes b = seeds[below(seeds.size())];
        for (std::size_t k = 1 + below(4); k > 0; --k) mutate_once(b);
        return b;
    }
};

int run_one(const Bytes& b) {
    current = &b;
    return LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(b.data()), b.size());
}

}  // namespace

int main(int argc, char** argv) {
    long long runs = 10000;
    std::uint64_t seed = 1;
    std::size_t max_len = 8192;
    std::string dict_path;
    bool replay = false;
    std::vector<Bytes> seeds;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--runs" && i + 1 < argc) runs = std::atoll(argv[++i]);
        else if (a == "--seed" && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
        else if (a == "--max-len" && i + 1 < argc) max_len = std::strtoull(argv[++i], nullptr, 10);
        else if (a == "--dict" && i + 1 < argc) dict_path = argv[++i];
        else if (a == "--replay") replay = true;
        else if (std::filesystem::is_directory(a)) {
            for (const auto& e : std::filesystem::directory_iterator(a))
                if (e.is_regular_file()) seeds.push_back(read_file(e.path()));
        } else if (std::filesystem::is_regular_file(a)) {
            seeds.push_back(read_file(a));
        } else {
            std::fprintf(stderr, "mutation_loop: %s: not an option, a file or a directory\n", a.c_str());
            return 2;
        }
    }
    if (seeds.empty()) {
        std::fprintf(stderr, "mutation_loop: no seed inputs\n");
        return 2;
    }
    std::snprintf(crash_name, sizeof crash_name, "crash-%llu-0", static_cast<unsigned long long>(seed));
    for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::signal(sig, on_crash);
    if (replay) {
        for (const Bytes& b : seeds) run_one(b);
        std::printf("mutation_loop: %zu inputs replayed, no crash\n", seeds.size());
        return 0;
    }
    // Directory order is unspecified: sort so that a seed gives the same inputs everywhere.
    std::sort(seeds.begin(), seeds.end());
    const std::vector<Bytes> dict = dict_path.empty() ? std::vector<Bytes>{} : read_dict(dict_path);
    Mutator m{std::mt19937_64(seed), seeds, dict, max_len};
    for (const Bytes& s : seeds) run_one(s);
    for (long long i = 0; i < runs; ++i) {
        const Bytes b = m.next();
        std::snprintf(crash_name, sizeof crash_name, "crash-%llu-%lld", static_cast<unsigned long long>(seed), i);
        run_one(b);
    }
    std::printf("mutation_loop: %zu seeds, %lld mutated executions (seed %llu, %zu dictionary tokens), no crash\n",
                seeds.size(), runs, static_cast<unsigned long long>(seed), dict.size());
    return 0;
}
