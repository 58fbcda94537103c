// Figure captions for the report pages: for every plot, what it shows, what to look at,
// and the one command that redraws it. The report refuses a plot without a caption, so a
// study that adds a plot must say here what a reader is to see in it.
#pragma once

#include <string>

namespace eulerlab {

struct Caption {
    std::string shows;    // what is plotted against what
    std::string look_at;  // the feature that carries the finding
};

// Caption of a plot, keyed by its path relative to the report folder
// ("stability/stability-limit.png", "figures/compare-book-text.png"); throws
// std::logic_error naming the plot when there is none.
const Caption& caption_for(const std::string& plot);

// The command that redraws a plot at the report's size, e.g.
// "eulerlab study stability --out reports".
std::string redraw_command(const std::string& plot, bool quick);

}  // namespace eulerlab
