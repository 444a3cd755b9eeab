#pragma once
// Reading and writing contact tables as HDF5 (layout: tables/FORMAT.md).
#include <string>

#include "madem/table/contact_table.hpp"

namespace madem::table {

/// Validates, then writes atomically (temporary file + rename): no partial file on failure.
void write_table(const ContactTable& table, const std::string& path);
/// Reads and validates. Errors name the file and the dataset or attribute concerned.
ContactTable read_table(const std::string& path);

/// Provenance helpers shared by every writer.
/// Now as ISO 8601 UTC, or SOURCE_DATE_EPOCH (seconds) when set: reproducible creation times.
std::string current_utc_iso8601();
std::string madem_version();
std::string madem_git_commit();

}  // namespace madem::table
