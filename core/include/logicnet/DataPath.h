#pragma once
// Where a net's data files are found, so that a net names `fruits.jpg` and runs from the source
// tree, an installed package or a copy anywhere: the net's own folder first, then the data
// search path.
//
//   const std::string file = inet::findDataFile(baseDir(), param<std::string>("path"));
//   if (file.empty()) throw inet::Error(inet::dataNotFound(baseDir(), param<std::string>("path")));

#include <string>
#include <vector>

namespace inet {

/// The folders searched for a data file (an image, a video, a folder of views) that a net names
/// by a relative path and that is not beside the net, in order: the folders of $INET_DATA_PATH
/// (separated by ':'), the installed data folder (<prefix>/share/imagenets/data) and OpenCV's
/// sample data (/usr/share/doc/opencv-doc/examples/data).
std::vector<std::string> dataSearchPath();

/// Every place a relative data file is looked for, in order: the net's folder `base` (the
/// working folder when `base` is empty), then dataSearchPath().
std::vector<std::string> dataPlaces(const std::string& base);

/// The file or folder `path` names: an absolute path as it is when it exists; a relative one in
/// the net's folder `base` (the working folder when `base` is empty), else in the first folder of
/// dataSearchPath() that has it. "" when none has it.
std::string findDataFile(const std::string& base, const std::string& path);

/// Why `path` was not found, naming every place looked:
/// "'fruits.jpg' is not in /home/me/nets, /usr/share/imagenets/data or /usr/share/doc/...".
std::string dataNotFound(const std::string& base, const std::string& path);

}  // namespace inet
