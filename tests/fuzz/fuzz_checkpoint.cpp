// libFuzzer target: the checkpoint reader on arbitrary bytes as checkpoint.bin. A truncated, corrupted or
// foreign file must end in a CaseError naming the file (exit 2 in `shoal run --restart`), never a read past
// its end, a huge allocation or a crash.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "shoal/core/error.hpp"
#include "solver/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/shoal_fuzz_checkpoint_" + std::to_string(getpid()) + ".bin";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    (void)shoal::read_checkpoint(path);
  } catch (const shoal::CaseError& e) {
    if (std::string(e.what()).find(path) == std::string::npos) {
      std::fprintf(stderr, "fuzz_checkpoint: the message does not name the file: %s\n", e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_checkpoint: not a CaseError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
