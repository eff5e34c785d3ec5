// libFuzzer harness of the camera-model reader (cv::FileStorage YAML, XML or JSON): input that
// starts with '<' is an .xml file, with '{' a .json file, any other a .yml file. A camera or an
// inet::Error, nothing else.

#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "logicnet/CameraFile.h"
#include "logicnet/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* name = size && data[0] == '<' ? "camera.xml" : size && data[0] == '{' ? "camera.json" : "camera.yml";
  const std::string path = inet::fuzz::asFile(data, size, name);
  try {
    inet::CameraModel c = inet::readCameraModel(path);
    (void)c.imageSize;
  } catch (const inet::Error&) {
  }
  return 0;
}
