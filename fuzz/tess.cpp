// libFuzzer harness (make fuzz): the tess.h5 reader (with its CSR validation) on arbitrary bytes.
#include <cstdint>
#include <string>
#include <hdf5.h>
#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/tess_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    sizetopo::io::silence_hdf5_errors();
    try {
        const auto in = sizetopo::io::H5In::from_image(std::string(reinterpret_cast<const char*>(data), size), "fuzz.h5");
        const auto t = sizetopo::io::read_tessellation(in);
        (void)t.volume.size();
    } catch (const sizetopo::Error&) {
    }
    H5garbage_collect();  // HDF5's free lists would otherwise grow over millions of inputs
    return 0;
}
