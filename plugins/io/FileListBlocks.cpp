#include "FileListBlocks.h"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "logicnet/Lists.h"
#include "logicnet/DataPath.h"

namespace fs = std::filesystem;

namespace inet::io {

namespace {

std::vector<std::string> patternsOf(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace

std::vector<std::string> matchingFiles(const std::string& folder, const std::vector<std::string>& patterns,
                                       bool recursive) {
  std::vector<std::string> out;
  auto take = [&](const fs::directory_entry& e) {
    std::error_code ec;
    if (!e.is_regular_file(ec)) return;
    const std::string name = e.path().filename().string();
    if (patterns.empty() || std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
          return fnmatch(p.c_str(), name.c_str(), 0) == 0;
        }))
      out.push_back(e.path().string());
  };
  std::error_code ec;
  if (recursive) {
    for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      take(*it);
  } else {
    for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) take(*it);
  }
  std::sort(out.begin(), out.end());
  return out;
}

BlockInfo ListFiles::describe() {
  return BlockInfo("IO/ListFiles",
                   "Lists the files of a folder whose names match a pattern such as 'left*.jpg', sorted by path: "
                   "the list a Net/ForEach maps a sub-net over (one run per file). Finding no file is an error "
                   "that names the folder and the pattern.")
      .out(kFiles, listTypeOf(type::String), "The paths of the files, sorted")
      .out(kCount, type::Int, "How many files were found")
      .param(ParamSpec::path("folder", "").withDoc(
          "The folder to list; a relative folder is looked for in the folder of the net, then on the data "
          "search path (INET_DATA_PATH, the installed data, OpenCV's sample data). Empty: the net's folder, "
          "then each folder of the data search path, the first that has files matching 'pattern'"))
      .param(ParamSpec::text("pattern", "*").withDoc(
          "Shell patterns for the file names (* any text, ? one character, [abc] one of them), several separated "
          "by ';' (*.jpg;*.png)"))
      .param(ParamSpec::boolean("recursive", false).withDoc("Also list the files of the folders inside, at any depth"))
      .flag(Source);
}

void ListFiles::process(ProcessContext& ctx) {
  const std::string given = param<std::string>("folder");
  const std::string pattern = param<std::string>("pattern");
  const bool recursive = param<bool>("recursive");
  const std::string where = recursive ? " or its sub-folders" : "";
  std::vector<std::string> files;
  if (given.empty()) {
    // The net's folder, then each folder of the data search path: the first with a match.
    std::string looked;
    for (const std::string& place : dataPlaces(baseDir())) {
      std::error_code ec;
      if (fs::is_directory(place, ec)) files = matchingFiles(place, patternsOf(pattern), recursive);
      if (!files.empty()) break;
      looked += (looked.empty() ? "" : ", ") + place;
    }
    if (files.empty())
      throw Error("no file matches '" + pattern + "' in the net's folder or on the data search path (looked in " +
                  looked + where + ")");
  } else {
    const std::string folder = findDataFile(baseDir(), given);
    if (folder.empty()) throw Error("folder " + dataNotFound(baseDir(), given));
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) throw Error("'" + folder + "' is not a folder");
    files = matchingFiles(folder, patternsOf(pattern), recursive);
    if (files.empty()) throw Error("no file in '" + folder + "'" + where + " matches '" + pattern + "'");
  }
  std::vector<Value> items;
  items.reserve(files.size());
  for (auto& f : files) items.push_back(Value::make<std::string>(type::String, std::move(f)));
  ctx.out<std::int64_t>(kCount, static_cast<std::int64_t>(items.size()));
  ctx.setOutput(kFiles, makeList(type::String, std::move(items)));
}

}  // namespace inet::io
