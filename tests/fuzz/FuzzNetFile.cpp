// libFuzzer harness of the .inet loader: any bytes are either a net (which then saves and loads
// again to the same text) or an inet::Error; nothing else may happen (a crash, a hang, another
// exception, a sanitizer report).

#include <cstdint>
#include <cstdlib>
#include <string>

#include "FuzzInput.h"
#include "logicnet/Error.h"
#include "logicnet/Net.h"
#include "logicnet/NetFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::unique_ptr<inet::Net> net;
  try {
    net = inet::loadNetFromString(text, "fuzz.inet", inet::fuzz::folder().string());
  } catch (const inet::Error&) {
    return 0;  // refused with a message: what a bad file must get
  }
  // What loads saves, and what it saves loads to the same text.
  const std::string saved = inet::saveNetToString(*net);
  std::unique_ptr<inet::Net> again = inet::loadNetFromString(saved, "saved.inet", inet::fuzz::folder().string());
  if (inet::saveNetToString(*again) != saved) std::abort();
  net->validate();
  return 0;
}
