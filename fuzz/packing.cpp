// libFuzzer harness (make fuzz): the packing.h5 reader on arbitrary bytes. A bad file must end in
// a sizetopo::Error (one line, exit 3 or 4 in the tools); anything else (a crash, another
// exception, a sanitizer report, a hang) is a finding.
#include <cstdint>
#include <string>
#include <hdf5.h>
#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/packing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    sizetopo::io::silence_hdf5_errors();
    try {
        const auto in = sizetopo::io::H5In::from_image(std::string(reinterpret_cast<const char*>(data), size), "fuzz.h5");
        const auto p = sizetopo::io::read_packing(in);
        (void)p.size();
    } catch (const sizetopo::Error&) {
    }
    H5garbage_collect();  // HDF5's free lists would otherwise grow over millions of inputs
    return 0;
}
