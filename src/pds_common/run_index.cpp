#include "pds_common/run_index.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "pds_common/atomic_file.hpp"

namespace pds {

namespace fs = std::filesystem;

namespace {
constexpr const char* kIndexName = "index.html";

std::string readTitle(const fs::path& page) {
  std::ifstream in(page);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto a = text.find("<title>"), b = text.find("</title>");
  if (a == std::string::npos || b == std::string::npos || b < a) return page.filename().string();
  return text.substr(a + 7, b - a - 7);  // already HTML text
}

// A run's own pages first (report.html at the top), then those in its subfolders.
bool pageOrder(const fs::path& a, const fs::path& b) {
  const auto depth = [](const fs::path& p) { return std::distance(p.begin(), p.end()); };
  if (depth(a) != depth(b)) return depth(a) < depth(b);
  if ((a.filename() == "report.html") != (b.filename() == "report.html")) return a.filename() == "report.html";
  return a < b;
}

std::string sizeText(std::uintmax_t bytes) {
  std::ostringstream o;
  if (bytes < 10000) o << bytes << " B";
  else if (bytes < 10000000) o << bytes / 1000 << " kB";
  else o << bytes / 1000000 << " MB";
  return o.str();
}
}  // namespace

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

void writeRunIndex(const fs::path& dir, const std::string& title, const std::string& note) {
  std::vector<fs::path> pages;
  std::map<fs::path, std::vector<fs::path>> data;  // folder -> its files that are not pages or plots
  std::map<fs::path, int> images;                  // folder -> its PNG count
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = e.path().lexically_relative(dir);
    const std::string name = rel.filename().string();
    if (name.empty() || name[0] == '.' || rel == kIndexName) continue;  // the stamp, this page
    const std::string ext = rel.extension().string();
    if (ext == ".html") pages.push_back(rel);
    else if (ext == ".png") ++images[rel.parent_path()];
    else data[rel.parent_path()].push_back(rel);
  }
  std::sort(pages.begin(), pages.end(), pageOrder);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << htmlEscape(title)
    << "</title><style>body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;color:#222}"
       "li{margin:0.3em 0}code{color:#555}.note{color:#555}</style></head><body>\n<h1>"
    << htmlEscape(title) << "</h1>\n";
  if (!note.empty()) h << "<p class=note>" << htmlEscape(note) << "</p>\n";
  h << "<h2>Pages</h2>\n<ul>\n";
  for (const fs::path& p : pages)
    h << "<li><a href=\"" << htmlEscape(p.generic_string()) << "\">" << readTitle(dir / p) << "</a> <code>"
      << htmlEscape(p.generic_string()) << "</code></li>\n";
  if (pages.empty()) h << "<li>none: this run wrote no report page</li>\n";
  h << "</ul>\n<h2>Data</h2>\n<ul>\n";
  for (auto& [folder, files] : data) {
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files)
      h << "<li><a href=\"" << htmlEscape(f.generic_string()) << "\"><code>" << htmlEscape(f.generic_string())
        << "</code></a> (" << sizeText(fs::file_size(dir / f)) << ")</li>\n";
  }
  for (const auto& [folder, n] : images)
    h << "<li><code>" << htmlEscape((folder.empty() ? std::string(".") : folder.generic_string()) + "/") << "</code>: " << n
      << " PNG plot(s), shown on the pages above</li>\n";
  h << "</ul>\n</body></html>\n";
  const std::string text = h.str();
  writeFileAtomically(dir / kIndexName, [&](std::ostream& o) { o << text; });
}

}  // namespace pds
