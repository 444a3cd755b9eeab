// libFuzzer target: the run configuration's one validation pass (validate_run) of every
// madem-dem protocol, on arbitrary bytes as the configuration file. Any crash, sanitizer report,
// hang or runaway allocation is a bug: a hostile or mistyped config must end in a ConfigError
// (or another madem::Error) with its file:line:column. Build and run: README.md, "Fuzzing".
// The input is written to <work>/a/b/in.yaml beside a link <work>/tables to the shipped tables,
// so that the shipped configs (pipelines/configs, tables at ../../tables) are seeds that reach
// the table and packing checks. <work>: $MADEM_FUZZ_WORK, or fuzz_work in the working directory.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "madem/dem/protocols/protocols.hpp"

namespace {
std::string input_path() {
  namespace fs = std::filesystem;
  const char* env = std::getenv("MADEM_FUZZ_WORK");
  const fs::path work = fs::absolute(env && *env ? fs::path(env) : fs::path("fuzz_work"));
  fs::create_directories(work / "a" / "b");
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(work / "tables", ec)))
    fs::create_directory_symlink(fs::path(MADEM_SOURCE_DIR) / "tables", work / "tables");
  return (work / "a" / "b" / "in.yaml").string();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = input_path();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  for (const madem::dem::Protocol& p : madem::dem::protocols()) {
    try {
      (void)madem::dem::validate_run(p, path, "", madem::dem::ProtocolOptions{false, false, false, 0});
    } catch (const std::exception&) {  // (what madem-dem's main reports and exits 1 on)
    }
  }
  return 0;
}
