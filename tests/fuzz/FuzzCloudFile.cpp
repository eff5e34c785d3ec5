// libFuzzer harness of the PCD and PLY readers (PCL's, behind readCloudFile): input that starts
// with "ply" is read as a .ply file, any other as a .pcd file. A cloud or an inet::Error, nothing
// else.

#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "logicnet/CloudFiles.h"
#include "logicnet/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool ply = size >= 3 && data[0] == 'p' && data[1] == 'l' && data[2] == 'y';
  const std::string path = inet::fuzz::asFile(data, size, ply ? "input.ply" : "input.pcd");
  try {
    inet::PointCloud c = inet::readCloudFile(path);
    (void)c.size();
  } catch (const inet::Error&) {
  }
  return 0;
}
