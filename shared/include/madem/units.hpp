#pragma once
// The one unit system of MADEM (shared by tables, DEM, FE output and YAML).
//
//   length  nm            time      ns           mass   fg (femtogram, 1e-18 kg)
//   force   nN            energy    aJ = nN·nm   (1e-18 J)
//   stress  GPa = nN/nm²  velocity  m/s = nm/ns  surface energy  J/m² = nN/nm
//   density fg/nm³ (= 1e9 kg/m³)
//
// It is self-consistent: F[nN] = m[fg]·a[nm/ns²], so no conversion factor appears
// in the equations of motion. YAML keys carry their unit as a suffix
// (`radius_nm`, `youngs_modulus_GPa`, `work_of_adhesion_mJ_per_m2`); the readers
// convert to this system once, at parse time, with the factors below.
//
// LAMMPS "nano" units (ag, nm, ns → pN, zJ, MPa) give the same numbers: every mass, force,
// energy and pressure is 1000 × smaller there, so F = ma and every trajectory are identical
// and a data file or a `pair granular` run is compared number for number — but LAMMPS's
// labels (ag, pN, zJ, MPa) are not ours (fg, nN, aJ, GPa).


namespace madem::units {

inline constexpr double pi = 3.141592653589793238462643383279502884;

// Conversions from common inputs into the internal system.
inline constexpr double mJ_per_m2 = 1e-3;        // → J/m² = nN/nm
inline constexpr double J_per_m2 = 1.0;          // → nN/nm
inline constexpr double kg_per_m3 = 1e-9;        // → fg/nm³
inline constexpr double GPa = 1.0;               // → nN/nm²
inline constexpr double MPa = 1e-3;              // → nN/nm²
inline constexpr double nm = 1.0;
inline constexpr double angstrom = 0.1;          // → nm
inline constexpr double ps = 1e-3;               // → ns
inline constexpr double J = 1e18;                // → aJ
inline constexpr double m_per_s = 1.0;           // → nm/ns

// Unit strings written to HDF5 `unit` attributes (H5MD style).
inline constexpr const char* length_unit = "nm";
inline constexpr const char* force_unit = "nN";
inline constexpr const char* energy_unit = "aJ";
inline constexpr const char* stiffness_unit = "nN nm-1";
inline constexpr const char* stress_unit = "GPa";
inline constexpr const char* surface_energy_unit = "J m-2";
inline constexpr const char* dimensionless_unit = "1";

}  // namespace madem::units

namespace madem::constants {
// Reference data of the paper's silica system (work of adhesion w0, Hamaker-based).
inline constexpr double silica_work_of_adhesion_w0 = 109.62e-3;  // J/m² (= nN/nm)
inline constexpr double default_equilibrium_gap_nm = 0.165;      // z0 reproducing w0 from A = 1.5e-19 J
}  // namespace madem::constants
