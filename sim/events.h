// Impact events, as the simulator and the reference both report them (CONTRACT.md,
// "Events CSV": t,id,kind,target,vn_in,vn_out).
#pragma once

#include <cstddef>
#include <vector>

namespace eulerlab {

enum class EventKind { ground, obstacle, wrap };

inline const char* to_string(EventKind k) {
    switch (k) {
        case EventKind::ground: return "ground";
        case EventKind::obstacle: return "obstacle";
        case EventKind::wrap: return "wrap";
    }
    return "?";
}

struct ImpactEvent {
    double t = 0.0;           // s: contact time (step start for discrete detection)
    std::size_t id = 0;       // particle index in scene order
    EventKind kind = EventKind::ground;
    int target = -1;          // obstacle index; -1 for ground and wrap
    double vn_in = 0.0;       // m/s: normal velocity just before the impact
    double vn_out = 0.0;      // m/s: just after (after the step, for the one-step force)
};

using EventLog = std::vector<ImpactEvent>;

}  // namespace eulerlab
