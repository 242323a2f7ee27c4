// swarm_view: the arena drawn, headless (view/command.h has the commands).
#include <iostream>

#include "view/command.h"

int main(int argc, char** argv) { return swarm::view::view_main(argc, argv, std::cout, std::cerr); }
