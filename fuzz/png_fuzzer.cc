// core::DecodePng: camera frames of a Recording (libpng underneath).
#include "core/png.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  grove::fuzz::Refuses([&] {
    const grove::core::Image image = grove::core::DecodePng(std::string_view(reinterpret_cast<const char*>(data), size));
    grove::fuzz::Holds(
        image.data.size() == static_cast<size_t>(image.width) * image.height * image.channels * (image.bit_depth == 16 ? 2 : 1),
        "the pixel buffer does not match width x height x channels");
  });
  return 0;
}
