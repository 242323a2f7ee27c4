#pragma once
// swarm_view's command line: the usage text, and the flags read into what
// the command runs (view/render.h, view/serve.h). apps/swarm_view.cpp calls view_main.

#include <iosfwd>
#include <string>
#include <vector>

#include "view/render.h"
#include "view/serve.h"

namespace swarm::view {

extern const char* const kUsage;

// Reads `render SOURCE` and its flags; "" or a message naming the flag.
std::string parse_render(const std::vector<std::string>& args, RenderDef* out);

// The whole program: exit status 0 done, 1 failed, 2 bad input, 130 stopped.
// `live` reads a live swarm (the program's: this library holds no DDS).
int view_main(int argc, const char* const* argv, const LiveReader& live, std::ostream& out, std::ostream& err);

}  // namespace swarm::view
