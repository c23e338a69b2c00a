// The packing: spheres in an xy-periodic box, with optional contacts, parameters, observables
// and provenance; stored as H5MD 1.1 (docs/formats.md).
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>
#include "core/vec.hpp"
#include "io/parameter_set.hpp"
#include "io/provenance.hpp"

namespace sizetopo::io {

/// Contacts of a DEM packing (one entry per touching pair, i < j), SI units.
struct Contacts {
    std::vector<std::array<std::int64_t, 2>> pairs;
    std::vector<double> overlap;           ///< m (negative inside a JKR neck)
    std::vector<double> contact_radius;    ///< m
    std::vector<double> normal_force;      ///< N (positive repulsive)
    std::vector<double> tangential_force;  ///< N (magnitude)
    std::vector<double> rolling_torque;    ///< N m (magnitude)
    size_t size() const { return pairs.size(); }
};

struct Packing {
    /// Box [0, edges) along each axis; periodic per axis (default x and y). z = 0 is the floor.
    std::array<double, 3> edges{0, 0, 0};
    std::array<bool, 3> periodic{true, true, false};
    std::vector<Vec3> position;          ///< m
    std::vector<double> radius;          ///< m
    std::vector<Vec3> velocity;          ///< m/s (zeros when absent)
    std::vector<Vec3> angular_velocity;  ///< rad/s (zeros when absent)
    std::vector<std::int64_t> id;        ///< 0..N-1 when absent
    Contacts contacts;
    ParameterSet parameters;                              ///< attributes of /parameters
    std::map<std::string, std::vector<double>> observables;  ///< time series, /observables/NAME
    std::vector<ProvenanceRecord> provenance;             ///< the chain read from the file
    std::string source, sha256;                           ///< where it was read from

    size_t size() const { return radius.size(); }
    /// Fills absent velocity, angular velocity and ids.
    void complete();
    /// Checks shapes, finite positions, finite positive radii, a non-empty set, a valid box;
    /// `where` names the file in messages (bad-data errors).
    void validate(const std::string& where) const;
};

/// Reads and validates packing.h5 ("-": stdin).
Packing read_packing(const std::string& path);
/// Opens an already-read HDF5 file as a packing.
Packing read_packing(const class H5In& in);
/// How the per-contact quantities (overlap, contact radius, forces, torque) are stored. They are
/// diagnostics of the final state, read by nothing downstream of deposit; IEEE single precision
/// (relative rounding 6e-8, far below the force balance a packing at rest reaches) halves them,
/// which matters where packings are committed by the hundred (pipelines/study.mk). Positions,
/// radii and velocities are always stored in double precision.
enum class ContactPrecision { double_precision, single_precision };

/// Writes packing.h5 (atomically, or to stdout for "-") with the provenance chain and, for a
/// file target, the XDMF sidecar NAME.xmf.
void write_packing(const Packing& p, const std::string& target, const Provenance& provenance,
                   ContactPrecision contacts = ContactPrecision::double_precision);

}  // namespace sizetopo::io
