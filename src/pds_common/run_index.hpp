// index.html of a tool's output directory: a link to every page the run wrote (every *.html under
// it, each under its <title>), then its data files. The one index for every tool: each writes it
// into its staging directory last, just before publishing.
#pragma once

#include <filesystem>
#include <string>

namespace pds {

// < > & " as entities.
std::string htmlEscape(const std::string& s);

// Writes DIR/index.html. `title` heads the page (e.g. "pds_compare run"), `note` (plain text, may
// be empty) follows it. No command line: runs that differ only in --threads write the same index.
void writeRunIndex(const std::filesystem::path& dir, const std::string& title, const std::string& note = "");

}  // namespace pds
