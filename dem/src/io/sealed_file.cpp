#include "madem/dem/io/sealed_file.hpp"

#include <fstream>
#include <string_view>

#include "madem/dem/io/packing_io.hpp"
#include "madem/error.hpp"

namespace madem::dem {
namespace {
constexpr std::size_t seal_bytes = 512;
constexpr std::string_view seal_magic = "MADEM-SHA256 ";
}  // namespace

h5::File create_sealed(const std::string& path) {
  h5::File f = h5::File::create(path, seal_bytes);
  f.seal([](std::string_view rest) { return std::string(seal_magic) + sha256_of_bytes(rest) + "\n"; });
  return f;
}

bool verify_seal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(seal_magic.size() + 64, '\0');
  if (!in.read(head.data(), static_cast<std::streamsize>(head.size())) || head.compare(0, seal_magic.size(), seal_magic) != 0)
    return false;
  if (head.substr(seal_magic.size()) != sha256_of_file(path, seal_bytes))
    throw Error(path + ": the file's bytes differ from those it was written with (its SHA-256 seal does not match): it is "
                       "corrupt or was changed");
  return true;
}

}  // namespace madem::dem
