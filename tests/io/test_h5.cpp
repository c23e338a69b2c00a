// HDF5 helpers and the packing format: round trips, provenance chains, precise validation errors.
#include <gtest/gtest.h>
#include <chrono>
#include <thread>
#include <cmath>
#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/packing.hpp"

using namespace sizetopo;
using namespace sizetopo::io;

namespace {
template <class F>
std::string error_of(F f) {
    try { f(); } catch (const Error& e) { EXPECT_EQ(int(e.code()), int(ExitCode::bad_data)); return e.what(); }
    ADD_FAILURE() << "no error thrown";
    return "";
}

Packing small_packing() {
    Packing p;
    p.edges = {1e-4, 1e-4, 3e-4};
    p.position = {Vec3(1e-5, 2e-5, 1e-5), Vec3(5e-5, 5e-5, 2e-5), Vec3(9e-5, 1e-6, 4e-5)};
    p.radius = {1e-5, 1.2e-5, 0.7e-5};
    p.velocity = {Vec3(0, 0, -1), Vec3(0.1, 0, 0), Vec3(0, 0, 0)};
    p.contacts.pairs = {{0, 1}};
    p.contacts.overlap = {1e-9};
    p.contacts.contact_radius = {1e-7};
    p.contacts.normal_force = {-1e-6};
    p.contacts.tangential_force = {0};
    p.contacts.rolling_torque = {0};
    p.parameters.set("ad", 12.0);
    p.parameters.set("distribution", "gaussian");
    p.observables["kinetic_energy"] = {1, 0.5, 0.25};
    return p;
}

// Writes a hand-made HDF5 file with a packing from which `mutate` removes or changes something.
std::string image_of(const std::function<void(H5Out&)>& build) {
    H5Out out;
    build(out);
    return out.image();
}
void valid_core(H5Out& o, size_t n = 2) {
    o.group("/particles/all/box");
    o.attr("/particles/all/box", "boundary", std::vector<std::string>{"periodic", "periodic", "none"});
    o.write("/particles/all/box/edges", std::vector<double>{1, 1, 1});
    o.write("/particles/all/position", std::vector<Vec3>(n, Vec3(0.5, 0.5, 0.5)));
    o.write("/particles/all/radius", std::vector<double>(n, 0.1));
}
}  // namespace

TEST(H5, PackingRoundTripIsExact) {
    const Packing p = small_packing();
    Provenance prov;
    prov.param("seed", 7.0);
    const std::string path = ::testing::TempDir() + "/roundtrip.h5";
    write_packing(p, path, prov);
    const Packing q = read_packing(path);
    ASSERT_EQ(q.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(q.position[i], p.position[i]);
        EXPECT_EQ(q.radius[i], p.radius[i]);
        EXPECT_EQ(q.velocity[i], p.velocity[i]);
        EXPECT_EQ(q.id[i], std::int64_t(i));
    }
    EXPECT_EQ(q.edges, p.edges);
    EXPECT_EQ(q.periodic, p.periodic);
    EXPECT_EQ(q.contacts.pairs, p.contacts.pairs);
    EXPECT_EQ(q.contacts.overlap, p.contacts.overlap);
    EXPECT_EQ(q.parameters.number("ad").value(), 12.0);
    EXPECT_EQ(q.parameters.text("distribution").value(), "gaussian");
    EXPECT_EQ(q.observables.at("kinetic_energy"), p.observables.at("kinetic_energy"));
    ASSERT_EQ(q.provenance.size(), 1u);
    EXPECT_EQ(q.provenance[0].get("param.seed"), "7");
}

// --contact-precision single: the contacts' quantities are stored as float32 (each the nearest
// float to the double), read back as doubles; everything else stays bit for bit.
TEST(H5, SinglePrecisionContactsRoundToNearestFloatAndNothingElse) {
    Packing p = small_packing();
    p.contacts.overlap = {1.0 / 3.0 * 1e-9};  // not a float: rounding must happen
    p.contacts.normal_force = {-std::sqrt(2.0) * 1e-6};
    const std::string single = ::testing::TempDir() + "/single.h5", full = ::testing::TempDir() + "/double.h5";
    write_packing(p, single, Provenance{}, ContactPrecision::single_precision);
    write_packing(p, full, Provenance{});
    const Packing q = read_packing(single);
    EXPECT_EQ(q.contacts.overlap[0], double(float(p.contacts.overlap[0])));
    EXPECT_NE(q.contacts.overlap[0], p.contacts.overlap[0]);
    EXPECT_EQ(q.contacts.normal_force[0], double(float(p.contacts.normal_force[0])));
    EXPECT_NEAR(q.contacts.normal_force[0], p.contacts.normal_force[0], 6e-8 * std::fabs(p.contacts.normal_force[0]));
    EXPECT_EQ(q.contacts.contact_radius[0], double(float(1e-7)));
    EXPECT_EQ(q.contacts.pairs, p.contacts.pairs);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(q.position[i], p.position[i]);
        EXPECT_EQ(q.radius[i], p.radius[i]);
        EXPECT_EQ(q.velocity[i], p.velocity[i]);
    }
    const auto type_size = [](const std::string& path, const char* dataset) {
        const H5In in = H5In::open(path);
        Handle ds(H5Dopen2(in.id(), dataset, H5P_DEFAULT), H5Dclose);
        Handle type(H5Dget_type(ds.get()), H5Tclose);
        return H5Tget_size(type.get());
    };
    EXPECT_EQ(type_size(single, "/connectivity/normal_force"), 4u);
    EXPECT_EQ(type_size(single, "/connectivity/rolling_torque"), 4u);
    EXPECT_EQ(type_size(single, "/particles/all/position"), 8u);
    EXPECT_EQ(type_size(full, "/connectivity/normal_force"), 8u);
    // A force float32 cannot hold is refused, not stored as infinity.
    p.contacts.normal_force = {1e300};
    const std::string message = error_of([&] { write_packing(p, single + ".huge", Provenance{}, ContactPrecision::single_precision); });
    EXPECT_NE(message.find("/connectivity/normal_force"), std::string::npos) << message;
    EXPECT_NE(message.find("beyond single precision"), std::string::npos) << message;
}

TEST(H5, ProvenanceChainIsCopiedForwardWithoutDuplicates) {
    const std::string path = ::testing::TempDir() + "/chain.h5";
    Provenance first;
    first.param("step", "one");
    write_packing(small_packing(), path, first);
    const H5In in = H5In::open(path);
    Provenance second;
    second.input(in);
    second.input(in);  // the same ancestor twice (e.g. packing and tessellation of it)
    const auto c = second.chain();
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0].get("param.step"), "one");
    EXPECT_EQ(c[1].get("input.0.sha256"), in.sha256());
    EXPECT_EQ(in.sha256().size(), 64u);
    // Each record says how long its tool had run when it wrote the output; the clock runs on.
    const double then = std::stod(c[1].get("wall_seconds"));
    EXPECT_GE(then, 0.0);
    EXPECT_FALSE(c[0].get("wall_seconds").empty());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_GE(std::stod(second.chain().back().get("wall_seconds")), then + 0.015);
}

TEST(H5, OneRunsOutputsWrittenAtDifferentTimesAreOneRecordTheLatest) {
    // fitparams writes params.csv, then the gap histograms; a model run reads both: one fitparams
    // record (the study's stage costs count runs), with the later wall_seconds.
    const std::string a = ::testing::TempDir() + "/early.h5", b = ::testing::TempDir() + "/late.h5";
    Provenance first;
    write_packing(small_packing(), a, first);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    write_packing(small_packing(), b, first);
    const H5In early = H5In::open(a), late = H5In::open(b);
    const double t_early = std::stod(read_provenance(early).back().get("wall_seconds"));
    const double t_late = std::stod(read_provenance(late).back().get("wall_seconds"));
    ASSERT_GE(t_late, t_early + 0.015);
    Provenance second;
    second.input(early);
    second.input(late);
    const auto c = second.chain();
    ASSERT_EQ(c.size(), 2u) << "the first run once, then the second";
    EXPECT_DOUBLE_EQ(std::stod(c[0].get("wall_seconds")), t_late);
    Provenance third;   // in the other order too
    third.input(late);
    third.input(early);
    ASSERT_EQ(third.chain().size(), 2u);
    EXPECT_DOUBLE_EQ(std::stod(third.chain()[0].get("wall_seconds")), t_late);
    // Another run of the same tool with the same command line is another record.
    ProvenanceRecord other = third.chain()[0];
    other.fields.emplace_back("param.x", "1");
    EXPECT_FALSE(other.same_invocation(third.chain()[0]));
    EXPECT_TRUE(third.chain()[0].same_invocation(c[0]));
}

TEST(H5, Sha256KnownVector) {
    EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(H5, NotHdf5AndEmptyFilesAreRejected) {
    EXPECT_NE(error_of([] { H5In::from_image("hello world, not hdf5 at all", "x.h5"); }).find("x.h5: not an HDF5 file"), std::string::npos);
    EXPECT_NE(error_of([] { H5In::from_image("", "x.h5"); }).find("empty file"), std::string::npos);
}

TEST(H5, MissingDatasetsAndWrongShapesAreNamed) {
    auto no_radius = image_of([](H5Out& o) {
        o.group("/particles/all/box");
        o.write("/particles/all/position", std::vector<Vec3>(2, Vec3::Zero()));
    });
    EXPECT_NE(error_of([&] { read_packing(H5In::from_image(no_radius, "p.h5")); }).find("p.h5: /particles/all/radius: required dataset is missing"), std::string::npos);

    auto bad_shape = image_of([](H5Out& o) {
        valid_core(o);
        o.write_table("/particles/all/position", std::vector<double>(4, 0.5), 2);
    });
    EXPECT_NE(error_of([&] { read_packing(H5In::from_image(bad_shape, "p.h5")); }).find("/particles/all/position: expected shape [2][3], found [2][2]"), std::string::npos);

    auto int_radius = image_of([](H5Out& o) {
        valid_core(o);
        o.write("/particles/all/radius", std::vector<std::int64_t>{1, 1});
    });
    EXPECT_NE(error_of([&] { read_packing(H5In::from_image(int_radius, "p.h5")); }).find("expected floating-point values, found integers"), std::string::npos);
}

TEST(H5, BadValuesAreNamed) {
    auto with_radius = [](double r) {
        return image_of([r](H5Out& o) { valid_core(o); o.write("/particles/all/radius", std::vector<double>{0.1, r}); });
    };
    EXPECT_NE(error_of([&] { read_packing(H5In::from_image(with_radius(NAN), "p.h5")); }).find("particle 1 has NaN radius"), std::string::npos);
    EXPECT_NE(error_of([&] { read_packing(H5In::from_image(with_radius(INFINITY), "p.h5")); }).find("particle 1 has infinite radius"), std::string::npos);
    EXPECT_NE(error_of([&] { read_packing(H5In::from_image(with_radius(0.0), "p.h5")); }).find("non-positive radius"), std::string::npos);
    EXPECT_NE(error_of([&] { read_packing(H5In::from_image(with_radius(-1.0), "p.h5")); }).find("non-positive radius -1"), std::string::npos);
    auto nan_pos = image_of([](H5Out& o) { valid_core(o); o.write("/particles/all/position", std::vector<Vec3>{Vec3(0, 0, 0), Vec3(NAN, 0, 0)}); });
    EXPECT_NE(error_of([&] { read_packing(H5In::from_image(nan_pos, "p.h5")); }).find("position of particle 1 is not finite"), std::string::npos);
    auto empty = image_of([](H5Out& o) { valid_core(o, 0); });
    EXPECT_NE(error_of([&] { read_packing(H5In::from_image(empty, "p.h5")); }).find("empty packing"), std::string::npos);
}
