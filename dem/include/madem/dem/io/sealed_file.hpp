#pragma once
// HDF5 files sealed with the SHA-256 of their bytes (checkpoints from format 1.1, packings from
// 1.2): the file's first 512 bytes — HDF5's user block, which the library leaves to the user and
// h5py and h5dump skip — hold "MADEM-SHA256 <64 hex digits>\n", the digest of every byte after
// them. Validation checks what has an invariant; the seal finds a changed byte anywhere (bit rot,
// a bad copy, an edit), also in what has none (an indenter's velocity, provenance text).
#include <string>

#include "madem/hdf5/h5.hpp"

namespace madem::dem {

/// A new in-memory HDF5 file whose commit() writes it sealed.
h5::File create_sealed(const std::string& path);
/// Whether `path` carries a seal; throws if it does and its bytes do not match it. Reads the
/// file once; call before the HDF5 library parses it.
bool verify_seal(const std::string& path);

}  // namespace madem::dem
