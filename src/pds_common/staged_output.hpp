// Outputs a user can trust: a tool writes its output into a staging folder beside the target and
// publishes it whole by rename, and it replaces only an earlier output of pds (a folder carrying
// the stamp file .pds-output, which names the tool that wrote it). A file, or a non-empty folder
// without the stamp, is refused: it may hold a user's files. The staging goes when the output is
// dropped (a failure, or pds::Interrupted unwinding after Ctrl-C).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pds {

inline constexpr const char* kOutputStamp = ".pds-output";
// The --out help of the tools that write a folder (StagedOutput).
inline constexpr const char* kOutputFolderHelp =
    "output directory: new, empty or an earlier pds output (replaced atomically when complete); a file or a folder "
    "with other files is refused";

// Throws pds::InputError naming `option` and `target` when a tool's output folder may not go
// there: a file (or anything but a folder), or a non-empty folder without the stamp. Creates nothing.
void checkOutputFolder(const std::filesystem::path& target, const std::string& option = "--out");

// The stamp's text (naming this program), and writing it into `dir`.
std::string outputStampText();
void stampOutputFolder(const std::filesystem::path& dir);

// A fresh, uniquely named directory TARGET.tmp-XXXXXX beside `target` (its parents created).
std::filesystem::path makeStagingDirectory(const std::filesystem::path& target);

class StagedOutput {
 public:
  // Checks `target` (checkOutputFolder), then creates its stamped staging folder.
  explicit StagedOutput(const std::filesystem::path& target, std::string option = "--out");
  ~StagedOutput();  // removes the staging folder unless published
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  const std::filesystem::path& dir() const { return staging_; }
  // Throws pds::Interrupted when a Ctrl-C came meanwhile; checks the target again and replaces it.
  void publish();

 private:
  std::filesystem::path target_, staging_;
  std::string option_;
  bool published_ = false;
};

// Files NAME.csv, NAME_x.json, ... that a tool adds to a folder it shares with other files
// (pds_sim, pds_bag_to_record). They are staged in DIR/.NAME.tmp-XXXXXX and renamed into DIR
// together (SIGINT and SIGTERM held meanwhile). DIR/.NAME.pds-output lists the files of the
// stem's last output: they are replaced, and those of them this output does not write are
// removed (an old NAME_truth.yaml beside a new noiseless record). A file of the set that is not
// listed there is not pds's: refused.
class StagedFileSet {
 public:
  // Throws pds::InputError naming `option` when one of DIR/name exists and is not pds's, or DIR
  // is a file. Creates nothing (a tool calls it before its long work).
  static void check(const std::filesystem::path& dir, const std::string& stem, const std::vector<std::string>& names,
                    const std::string& option = "--out");
  // Whether DIR holds an earlier output of `stem` (what a Ctrl-C keeps).
  static bool hasPreviousOutput(const std::filesystem::path& dir, const std::string& stem);
  // check(), then creates the staging (and DIR when missing).
  StagedFileSet(const std::filesystem::path& dir, const std::string& stem, std::vector<std::string> names,
                const std::string& option = "--out");
  ~StagedFileSet();  // removes the staging (and DIR, when this made it and it is still empty)
  StagedFileSet(const StagedFileSet&) = delete;
  StagedFileSet& operator=(const StagedFileSet&) = delete;

  // Where the named files are written before publish().
  const std::filesystem::path& dir() const { return staging_; }
  // Throws pds::Interrupted when a Ctrl-C came meanwhile; moves the files into DIR.
  void publish();

 private:
  std::filesystem::path dir_, staging_, manifest_;
  std::vector<std::string> names_, previous_;  // this output's files, the stem's last output's
  bool made_dir_ = false, published_ = false;
};

// A file stem given by `where` (an option such as --name, or a key of `file`): refused with
// pds::InputError when empty, hidden (a leading '.'), or holding '/' or "..", so it stays in --out.
void checkFileStem(const std::string& stem, const std::string& file, const std::string& where);

}  // namespace pds
