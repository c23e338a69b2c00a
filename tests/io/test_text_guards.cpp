// Issue 20: counts and ids in text packings are whole numbers (a fuzz finding: 'nan' as the
// extended-XYZ particle count was cast to long, undefined behaviour).
#include <gtest/gtest.h>
#include "core/error.hpp"
#include "io/packing_text.hpp"

using namespace sizetopo;
using namespace sizetopo::io;

namespace {
std::string message_of(const std::string& text, PackingFormat f) {
    try {
        import_text(text, f, "t", {});
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(TextGuards, ParticleCountsAndIdsAreWholeNumbers) {
    const std::string lattice = "Lattice=\"1e-4 0 0 0 1e-4 0 0 0 1e-4\" Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"T T F\"\n";
    for (const char* count : {"nan", "inf", "1.5", "-1", "1e30"})
        EXPECT_NE(message_of(std::string(count) + "\n" + lattice + "S 1e-5 1e-5 1e-5 1e-6\n", PackingFormat::extxyz)
                      .find("is not a whole number >= 0"), std::string::npos) << count;
    EXPECT_NE(message_of("# Lx=1e-4\n# Ly=1e-4\n# Lz=1e-4\nid,x,y,z,r\nnan,1e-5,1e-5,1e-5,1e-6\n", PackingFormat::csv)
                  .find("t: line 5, column 'id': 'nan' is not a whole number"), std::string::npos);
}
