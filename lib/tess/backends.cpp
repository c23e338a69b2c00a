// The registry of tessellation backends: one line per backend.
#include <string>
#include "core/error.hpp"
#include "tess/backend.hpp"

namespace sizetopo::tess {

extern const Backend navigation_backend;
extern const Backend radical_backend;

namespace {
const Backend* const registry[] = {
    &navigation_backend,  // default
    &radical_backend,
};
}  // namespace

const Backend& find_backend(const std::string& name) {
    for (const Backend* b : registry)
        if (name == b->name) return *b;
    std::string known;
    for (const Backend* b : registry) known += (known.empty() ? "" : ", ") + std::string(b->name);
    usage_error("unknown tessellation method '" + name + "' (known: " + known + ")");
}

std::vector<std::string> backend_names() {
    std::vector<std::string> names;
    for (const Backend* b : registry) names.emplace_back(b->name);
    return names;
}

}  // namespace sizetopo::tess
