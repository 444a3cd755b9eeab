#pragma once
// Pieces of the one validation pass (validate_run in protocols.hpp) that the protocols' checks
// share: collecting a problem instead of stopping at it, a packing read with its configuration
// position, the table's radius range against the radii a run will meet, the output target.
#include <functional>
#include <optional>
#include <string>

#include "madem/dem/io/packing_io.hpp"
#include "madem/dem/protocols/protocols.hpp"

namespace madem::dem::checks {

/// Runs `f`; an Error it throws becomes a problem of `doc`. Returns whether `f` completed.
bool attempt(config::Document& doc, const std::function<void()>& f);

/// The packing `path` named by `section.key`, its errors prefixed with that key's position.
PackingFile read_packing_at(const RunConfig& rc, const char* section, const char* key, const std::string& path);

/// Whether `spec`'s law covers effective radii [lo, hi]: true for an analytic law, else the
/// table pair's radius range with a relative slack of 1e-9 (radii read back from decimal text).
bool law_covers(const ContactModelSpec& spec, double lo_nm, double hi_nm);

/// Every tabulated contact law of `rc` covers the effective radii of particles with radii in
/// [r_min, r_max] (pairs: R/2 … R; substrate: R; indenter: R·Ri/(R+Ri)); else a problem naming
/// the pair, the range needed and the range tabulated.
void table_covers(const RunConfig& rc, config::Document& doc, double r_min_nm, double r_max_nm, double indenter_radius_nm,
                  const std::string& indenter_where);

/// What the run's tables state about their own errors over the radii it meets (same ranges as
/// table_covers): one line per tabulated contact law ("table uncertainty, contacts.…: …"),
/// "not stated" for a table without estimates (format 1.0). Empty without tables.
std::string table_uncertainty(const RunConfig& rc, double r_min_nm, double r_max_nm, double indenter_radius_nm);
/// The same for one law and effective radii [lo, hi], without the head ("" for an analytic law).
std::string stated_uncertainty(const ContactModelSpec& spec, double lo_nm, double hi_nm);

/// The output target `section.key` (= path) can be claimed (madem/io/output_claim.hpp).
void output_usable(const RunConfig& rc, config::Document& doc, const char* section, const char* key, const std::string& path,
                   bool directory, io::Reuse reuse);

}  // namespace madem::dem::checks
