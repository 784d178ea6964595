// The `grove` command line: parses arguments and dispatches to the subcommands.
#pragma once

namespace grove::app {

// Exit codes: 0 ok, 2 bad input, 1 run-time failure.
int Main(int argc, char** argv);

}  // namespace grove::app
