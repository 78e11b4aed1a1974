#include "pds_common/staged_output.hpp"

#include <signal.h>
#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pds_common/atomic_file.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/interruption.hpp"

namespace pds {

namespace fs = std::filesystem;

namespace {

std::string programName() { return program_invocation_short_name; }

[[noreturn]] void refuse(const std::string& option, const fs::path& target, const std::string& why) {
  throw InputError(option + " " + target.string(), "", why);
}

// SIGINT and SIGTERM wait while a set of renames runs, so a Ctrl-C never splits it.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    sigaddset(&s, SIGTERM);
    ::sigprocmask(SIG_BLOCK, &s, &old_);
  }
  ~SignalsHeld() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};

std::vector<std::string> readManifest(const fs::path& manifest) {
  std::vector<std::string> names;
  std::ifstream in(manifest);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#' && line.find('/') == std::string::npos && line != "." && line != "..")
      names.push_back(line);
  return names;
}

}  // namespace

void checkOutputFolder(const fs::path& target, const std::string& option) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (!fs::exists(st)) return;
  if (fs::is_symlink(st))
    refuse(option, target, "is a symbolic link, not a folder pds wrote: give the path of a new or empty folder");
  if (!fs::is_directory(st))
    refuse(option, target, "is a file, not a folder: the output is a folder; give the path of a new or empty folder "
                           "(nothing was changed)");
  if (fs::is_regular_file(target / kOutputStamp)) return;  // an earlier output of pds: replaced when done
  for (const auto& e : fs::directory_iterator(target))
    refuse(option, target, "holds files pds did not write (e.g. " + e.path().filename().string() + "; no " +
                               kOutputStamp + " in it), and the output would replace the folder: give a new or "
                               "empty folder, or move those files away first (nothing was changed)");
}

std::string outputStampText() {
  return "# written by " + programName() + ": pds replaces this folder when it writes its output here again\n";
}

void stampOutputFolder(const fs::path& dir) {
  writeFileAtomically(dir / kOutputStamp, [](std::ostream& o) { o << outputStampText(); });
}

namespace {
// A fresh directory PREFIX-XXXXXX (mkdtemp) in an existing folder.
fs::path makeUniqueDirectory(const fs::path& prefix) {
  std::string tmpl = prefix.string() + "XXXXXX";
  if (!::mkdtemp(tmpl.data()))
    throw std::runtime_error("cannot create a staging folder " + tmpl + ": " + std::strerror(errno));
  return tmpl;
}
}  // namespace

fs::path makeStagingDirectory(const fs::path& target) {
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  fs::create_directories(parent);
  return makeUniqueDirectory(parent / (target.filename().string() + ".tmp-"));
}

StagedOutput::StagedOutput(const fs::path& target, std::string option) : option_(std::move(option)) {
  target_ = target.lexically_normal();
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/"
  checkOutputFolder(target_, option_);
  staging_ = makeStagingDirectory(target_);
  try {
    stampOutputFolder(staging_);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
    throw;
  }
}

StagedOutput::~StagedOutput() {
  if (published_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedOutput::publish() {
  throwIfInterrupted();
  checkOutputFolder(target_, option_);  // nobody put files there meanwhile
  publishDirectoryAtomically(staging_, target_);
  published_ = true;
}

namespace {
fs::path manifestOf(const fs::path& dir, const std::string& stem) { return dir / ("." + stem + kOutputStamp); }
}  // namespace

void StagedFileSet::check(const fs::path& dir, const std::string& stem, const std::vector<std::string>& names,
                          const std::string& option) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    refuse(option, dir, "is a file, not a folder: the output goes into a folder (nothing was changed)");
  const fs::path manifest = manifestOf(dir, stem);
  const std::vector<std::string> previous = readManifest(manifest);
  for (const std::string& n : names) {
    const fs::file_status f = fs::symlink_status(dir / n, ec);
    if (!fs::exists(f)) continue;
    if (!fs::is_regular_file(f) || std::find(previous.begin(), previous.end(), n) == previous.end())
      refuse(option, dir, "already holds " + n + ", which pds did not write (it is not listed in " +
                              manifest.filename().string() + "): give another --name or --out, or move it away "
                              "first (nothing was changed)");
  }
}

StagedFileSet::StagedFileSet(const fs::path& dir, const std::string& stem, std::vector<std::string> names,
                             const std::string& option)
    : dir_(dir), manifest_(manifestOf(dir, stem)), names_(std::move(names)) {
  check(dir_, stem, names_, option);
  previous_ = readManifest(manifest_);
  made_dir_ = !fs::exists(dir_);
  fs::create_directories(dir_);
  try {
    staging_ = makeUniqueDirectory(dir_ / ("." + stem + ".tmp-"));
  } catch (...) {
    std::error_code ec;
    if (made_dir_) fs::remove(dir_, ec);
    throw;
  }
}

bool StagedFileSet::hasPreviousOutput(const fs::path& dir, const std::string& stem) {
  std::error_code ec;
  return fs::is_regular_file(manifestOf(dir, stem), ec);
}

StagedFileSet::~StagedFileSet() {
  if (published_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (made_dir_) fs::remove(dir_, ec);  // only when empty
}

void StagedFileSet::publish() {
  throwIfInterrupted();
  for (const std::string& n : names_)
    if (!fs::is_regular_file(staging_ / n)) throw std::runtime_error("internal: " + n + " was not written");
  std::ostringstream list;
  list << "# the files " << programName() << " wrote last for this stem; pds replaces them when it writes it again\n";
  for (const std::string& n : names_) list << n << "\n";
  writeFileAtomically(staging_ / manifest_.filename(), [&](std::ostream& o) { o << list.str(); });
  const SignalsHeld held;
  for (const std::string& n : names_) fs::rename(staging_ / n, dir_ / n);
  std::error_code ec;
  for (const std::string& n : previous_)
    if (std::find(names_.begin(), names_.end(), n) == names_.end()) fs::remove(dir_ / n, ec);
  fs::rename(staging_ / manifest_.filename(), manifest_);
  published_ = true;
  fs::remove_all(staging_, ec);
}

void checkFileStem(const std::string& stem, const std::string& file, const std::string& where) {
  std::string why;
  if (stem.empty())
    why = "is empty";
  else if (stem.find('/') != std::string::npos)
    why = "holds '/'";
  else if (stem.find("..") != std::string::npos)
    why = "holds '..'";
  else if (stem[0] == '.')
    why = "starts with '.' (a hidden file)";
  if (why.empty()) return;
  const std::string what = "the file stem '" + stem + "' " + why +
                           ": expected a plain file name (no '/', no '..', not empty, not starting with '.'), so the "
                           "files stay in the output folder";
  if (file.empty()) throw InputError(where, "", what);
  throw InputError(file, where, what);
}

}  // namespace pds
