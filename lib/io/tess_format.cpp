// tess.h5 reader and writer on the lib/io HDF5 helpers (layout in docs/formats.md).
#include "io/tess_format.hpp"
#include <cmath>
#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/xdmf.hpp"

namespace sizetopo::io {

std::string Tessellation::packing_sha256() const {
    for (auto it = provenance.rbegin(); it != provenance.rend(); ++it)
        if (it->get("tool") == "tessellate") return it->get("input.0.sha256");
    return "";
}

void Tessellation::validate(const std::string& where) const {
    const std::size_t n = volume.size();
    if (n == 0) data_error(where + ": /cells/volume", "no cells");
    auto need = [&](std::size_t got, std::size_t want, const char* name) {
        if (got != want) data_error(where + ": " + name, "has " + std::to_string(got) + " entries, expected " + std::to_string(want));
    };
    need(phi_local.size(), n, "/cells/phi_local");
    need(status.size(), n, "/cells/status");
    need(neighbour_offsets.size(), n + 1, "/cells/neighbour_offsets");
    if (neighbour_offsets.front() != 0) data_error(where + ": /cells/neighbour_offsets", "must start at 0");
    for (std::size_t i = 0; i < n; ++i)
        if (neighbour_offsets[i + 1] < neighbour_offsets[i])
            data_error(where + ": /cells/neighbour_offsets", "decreases at cell " + std::to_string(i));
    const std::size_t k = static_cast<std::size_t>(neighbour_offsets.back());
    need(neighbours.size(), k, "/cells/neighbours");
    need(image_shift.size(), k, "/cells/image_shift");
    need(face_area.size(), k, "/faces/area");
    need(gap.size(), k, "/faces/gap");
    if (!face_solid_angle.empty()) need(face_solid_angle.size(), k, "/faces/solid_angle");
    if (!face_volume.empty()) need(face_volume.size(), k, "/faces/volume");
    for (std::size_t f = 0; f < k; ++f)
        if (neighbours[f] < 0 || static_cast<std::size_t>(neighbours[f]) >= n)
            data_error(where + ": /cells/neighbours", "entry " + std::to_string(f) + " names particle " + std::to_string(neighbours[f]) +
                                                           " outside 0.." + std::to_string(n - 1));
    for (std::size_t i = 0; i < n; ++i)
        if (std::isnan(volume[i]) && !(status[i] & 1))
            data_error(where + ": /cells/volume", "cell " + std::to_string(i) + " is NaN but not flagged unbounded");
}

void write_tessellation(const Tessellation& t, const std::string& target, const Provenance& provenance) {
    t.validate(target);
    H5Out out;
    out.group("/cells");
    out.group("/faces");
    out.write("/cells/volume", t.volume, "m^3");
    out.write("/cells/phi_local", t.phi_local);
    out.write("/cells/status", t.status);
    out.write("/cells/neighbour_offsets", t.neighbour_offsets);
    out.write("/cells/neighbours", t.neighbours);
    std::vector<std::int32_t> shifts;
    shifts.reserve(3 * t.image_shift.size());
    for (const auto& s : t.image_shift) shifts.insert(shifts.end(), s.begin(), s.end());
    out.write_table("/cells/image_shift", shifts, 3);
    out.write("/faces/area", t.face_area, "m^2");
    out.write("/faces/gap", t.gap, "m");
    std::vector<std::int64_t> counts(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) counts[i] = t.n_neighbours(i);
    out.write("/cells/n_neighbours", counts);
    if (!t.position.empty()) out.write("/cells/position", t.position, "m");
    if (!t.radius.empty()) out.write("/cells/radius", t.radius, "m");
    if (!t.max_distance.empty()) out.write("/cells/max_distance", t.max_distance, "m");
    if (!t.wall_area.empty()) out.write("/cells/wall_area", t.wall_area, "m^2");
    if (!t.face_solid_angle.empty()) out.write("/faces/solid_angle", t.face_solid_angle, "sr");
    if (!t.face_volume.empty()) out.write("/faces/volume", t.face_volume, "m^3");
    out.group("/parameters");
    out.attr("/parameters", "method", t.method);
    out.attr("/parameters", "floor", t.floor);
    out.attr("/parameters", "top_clip", t.top_clip);
    out.attr("/parameters", "area_threshold", t.area_threshold);
    out.attr("/parameters", "open_top_height", t.open_top_height);
    out.attr("/parameters", "n_particles", static_cast<std::int64_t>(t.size()));
    provenance.write(out);
    out.commit(target);
    if (!t.position.empty())
        write_xdmf_sidecar(target, t.size(), "/cells/position",
                           {{"volume", "/cells/volume", 1, false},
                            {"phi_local", "/cells/phi_local", 1, false},
                            {"n_neighbours", "/cells/n_neighbours", 1, true},
                            {"radius", "/cells/radius", 1, false}});
}

Tessellation read_tessellation(const std::string& path) { return read_tessellation(H5In::open(path)); }

Tessellation read_tessellation(const H5In& in) {
    Tessellation t;
    t.source = in.name();
    t.sha256 = in.sha256();
    t.volume = in.read_doubles("/cells/volume", {-1});
    const long n = static_cast<long>(t.volume.size());
    t.phi_local = in.read_doubles("/cells/phi_local", {n});
    for (std::int64_t s : in.read_ints("/cells/status", {n})) t.status.push_back(static_cast<std::int32_t>(s));
    t.neighbour_offsets = in.read_ints("/cells/neighbour_offsets", {n + 1});
    t.neighbours = in.read_ints("/cells/neighbours", {-1});
    const long k = static_cast<long>(t.neighbours.size());
    const auto shifts = in.read_ints("/cells/image_shift", {k, 3});
    t.image_shift.resize(static_cast<std::size_t>(k));
    for (std::size_t f = 0; f < t.image_shift.size(); ++f)
        for (int ax = 0; ax < 3; ++ax) t.image_shift[f][static_cast<std::size_t>(ax)] = static_cast<std::int32_t>(shifts[3 * f + static_cast<std::size_t>(ax)]);
    t.face_area = in.read_doubles("/faces/area", {k});
    t.gap = in.read_doubles("/faces/gap", {k});
    if (in.exists("/cells/position")) t.position = in.read_vec3("/cells/position", n);
    if (in.exists("/cells/radius")) t.radius = in.read_doubles("/cells/radius", {n});
    if (in.exists("/cells/max_distance")) t.max_distance = in.read_doubles("/cells/max_distance", {n});
    if (in.exists("/cells/wall_area")) t.wall_area = in.read_doubles("/cells/wall_area", {n});
    if (in.exists("/faces/solid_angle")) t.face_solid_angle = in.read_doubles("/faces/solid_angle", {k});
    if (in.exists("/faces/volume")) t.face_volume = in.read_doubles("/faces/volume", {k});
    if (auto m = in.attr_string("/parameters", "method")) t.method = *m;
    if (auto f = in.attr_string("/parameters", "floor")) t.floor = *f;
    if (auto h = in.attr_double("/parameters", "top_clip")) t.top_clip = *h;
    if (auto a = in.attr_double("/parameters", "area_threshold")) t.area_threshold = *a;
    if (auto o = in.attr_double("/parameters", "open_top_height")) t.open_top_height = *o;
    t.provenance = read_provenance(in);
    t.validate(t.source);
    return t;
}

}  // namespace sizetopo::io
