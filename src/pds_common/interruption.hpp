// Ctrl-C for long batch jobs (fit, diagnosis): the tool installs the handler, the work checks for
// the request between simulations and unwinds with pds::Interrupted, and the tool exits non-zero
// without publishing anything (its outputs are staged and renamed, so a previous output stays whole).
#pragma once

#include <string>

namespace pds {

// Thrown by throwIfInterrupted(). Deliberately not a std::exception: the `catch (const
// std::exception&)` that turns a failed candidate or start into "skip it" must not swallow it.
struct Interrupted {
  int signal;
};

// SIGINT and SIGTERM set the request (and say so on stderr, naming `tool`); a second one ends the
// process at once (default action). Nothing is requested until this is called.
void installInterruptHandler(const char* tool);
bool interruptRequested();
int interruptSignal();  // the signal that requested it (0: none)
void throwIfInterrupted();
// Says on stderr whether `out_dir` still holds a previous output (a folder with the pds stamp, or
// a file), and returns the exit status of a tool stopped by the requested signal (128 + signal).
int reportInterrupted(const char* tool, const std::string& out_dir);
// The same, for outputs of another shape: `kept` says whether a previous output stays at `where`.
int reportInterrupted(const char* tool, bool kept, const std::string& where);

}  // namespace pds
