#pragma once
// swarm_inspect gossip --dot FILE / --png FILE: the overlay (overlay_dot,
// inspect/views.h) written for Graphviz, and rendered to PNG by Debian's
// graphviz (`dot`, run as a child process) when asked.

#include <string>

#include "inspect/views.h"

namespace swarm::inspect {

// Writes the overlay to `dot` (atomically), or to a temporary PNG.dot that
// is removed after rendering when only `png` is given; renders `png` if
// not empty. "" or what failed, for the user ("--png: ..." for the
// rendering).
std::string write_overlay(const Views& v, std::string dot, const std::string& png);

// Runs Graphviz: dot -Tpng IN -o OUT. "" or why not.
std::string render_png(const std::string& in, const std::string& out);

}  // namespace swarm::inspect
