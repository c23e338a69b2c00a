// hist:FILE — reads a measured d_s histogram for the empirical gap law (needs lib/io's CSV reader).
#include "core/error.hpp"
#include "model/gap_law.hpp"

namespace sizetopo::model {

std::unique_ptr<GapLaw> make_histogram_gap(const std::string& arg) {
    usage_error("--gap hist:" + arg + ": reading histogram files is not available in this build yet");
}

}  // namespace sizetopo::model
