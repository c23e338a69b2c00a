// libFuzzer harness (make fuzz): the two local.h5 readers (fitparams' and compare's) and the run
// checks (at_rest, packing identity) on arbitrary bytes.
#include <cstdint>
#include <string>
#include <hdf5.h>
#include "compare/inputs.hpp"
#include "core/error.hpp"
#include "fit/run_input.hpp"
#include "io/h5.hpp"
#include "io/run_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    sizetopo::io::silence_hdf5_errors();
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    std::unique_ptr<sizetopo::io::H5In> in;
    try {
        in = std::make_unique<sizetopo::io::H5In>(sizetopo::io::H5In::from_image(bytes, "fuzz.h5"));
    } catch (const sizetopo::Error&) {
        return 0;
    }
    try { (void)sizetopo::fit::read_run_sample(*in); } catch (const sizetopo::Error&) {}
    try { (void)sizetopo::compare::read_dem_run(*in); } catch (const sizetopo::Error&) {}
    try { (void)sizetopo::io::run_record(*in); } catch (const sizetopo::Error&) {}
    H5garbage_collect();  // HDF5's free lists would otherwise grow over millions of inputs
    return 0;
}
