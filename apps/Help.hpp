// What `gyrify --help` and `gyrify COMMAND --help` print: the one text of each command's options.
#pragma once

#include <string>

namespace gyrify {

// Whether `name` is one of the program's commands (run, check, stability, sweep).
bool is_command(const std::string& name);

// The usage of `command` (run, check, stability, sweep), or of the whole program for any other.
const char* usage_of(const std::string& command);

// True when the arguments after the program name ask for help (-h or --help anywhere before a
// `--set` value could hold them): answered before MPI and Kokkos see the arguments.
bool asks_for_help(int argc, char** argv);

}  // namespace gyrify
