// Running a helper program (the Python plot scripts) so that a Ctrl-C stops it quietly.
#pragma once

#include <string>
#include <vector>

namespace pds {

// Runs args[0] (a path) with the arguments; returns its exit status (128 + signal when killed).
// The child ignores SIGINT (a Ctrl-C at the terminal reaches it too: no Python traceback); once
// pds::interruptRequested() the child gets SIGTERM and pds::Interrupted is thrown.
// Throws std::runtime_error when it cannot be started.
int runProgram(const std::vector<std::string>& args);

// Runs `python script dir` (a plot script drawing into `dir`); throws std::runtime_error naming the
// script, its exit status and what it needs when it fails.
void runPlotScript(const std::string& python, const std::string& script, const std::string& dir);

}  // namespace pds
