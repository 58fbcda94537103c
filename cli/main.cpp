#include <cstdio>

int main() {
    std::puts("eulerlab: not yet");
    return 0;
}
