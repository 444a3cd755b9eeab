#include "madem/dem/io/sealed_file.hpp"

#include <algorithm>
#include <fstream>
#include <string_view>

#include "madem/dem/io/packing_io.hpp"
#include "madem/error.hpp"

namespace madem::dem {
namespace {
constexpr std::size_t seal_bytes = 512;
constexpr std::string_view seal_magic = "MADEM-SHA256 ";
// The user block's text for a digest of the bytes after it (the rest of the block: zeros).
std::string seal_text(const std::string& digest) { return std::string(seal_magic) + digest + "\n"; }
}  // namespace

h5::File create_sealed(const std::string& path) {
  h5::File f = h5::File::create(path, seal_bytes);
  f.seal([](std::string_view rest) { return seal_text(sha256_of_bytes(rest)); });
  return f;
}

bool verify_seal(const std::string& path) {
  // the user block, read once (a file shorter than the block keeps zeros where it ends)
  std::ifstream in(path, std::ios::binary);
  std::string found(seal_bytes, '\0');
  const bool whole = static_cast<bool>(in.read(found.data(), static_cast<std::streamsize>(found.size())));
  if (found.compare(0, seal_magic.size(), seal_magic) != 0) return false;
  // the whole block as create_sealed wrote it: the seal's text for these bytes, then zeros (the
  // digest covers the bytes after the block, this comparison the block itself)
  std::string block(seal_bytes, '\0');
  const std::string text = seal_text(sha256_of_file(path, seal_bytes));
  std::copy(text.begin(), text.end(), block.begin());
  if (!whole || found != block)
    throw Error(path + ": the file's bytes differ from those it was written with (its SHA-256 seal does not match): it is "
                       "corrupt or was changed");
  return true;
}

}  // namespace madem::dem
