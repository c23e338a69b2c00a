// Provenance chain: building, HDF5 and CSV storage.
#include "io/provenance.hpp"
#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <unistd.h>
#include "core/invocation.hpp"
#include "core/version.hpp"
#include "io/csv.hpp"
#include "io/h5.hpp"
#include "io/parameter_set.hpp"

namespace sizetopo::io {

std::string format_double(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string ProvenanceRecord::get(const std::string& key) const {
    for (auto& [k, v] : fields) if (k == key) return v;
    return "";
}

bool ProvenanceRecord::same_invocation(const ProvenanceRecord& o) const {
    auto without_time = [](const ProvenanceRecord& r) {
        auto f = r.fields;
        std::erase_if(f, [](const auto& kv) { return kv.first == "wall_seconds"; });
        return f;
    };
    return without_time(*this) == without_time(o);
}

Provenance::Provenance() {
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    char when[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    own_.fields = {{"tool", invocation_tool()},
                   {"version", version_string()},
                   {"command_line", invocation_command_line()},
                   {"utc_time", when},
                   {"host", host}};
}

void Provenance::param(const std::string& name, const std::string& value) { own_.fields.emplace_back("param." + name, value); }
void Provenance::param(const std::string& name, double value) { param(name, format_double(value)); }

void Provenance::input(const std::string& path, const std::string& sha256, const std::vector<ProvenanceRecord>& chain) {
    const std::string k = "input." + std::to_string(n_inputs_++);
    own_.fields.emplace_back(k + ".path", path);
    own_.fields.emplace_back(k + ".sha256", sha256);
    // Each run of a tool once, however many of its outputs reach this one (a study's stage costs
    // count runs); of one run's records the latest, i.e. the longest it had run.
    auto seconds = [](const ProvenanceRecord& r) { return std::strtod(r.get("wall_seconds").c_str(), nullptr); };
    for (auto& r : chain) {
        auto q = std::find_if(inherited_.begin(), inherited_.end(), [&](const ProvenanceRecord& e) { return e.same_invocation(r); });
        if (q == inherited_.end()) inherited_.push_back(r);
        else if (seconds(r) > seconds(*q)) *q = r;
    }
}
void Provenance::input(const H5In& file) { input(file.name(), file.sha256(), read_provenance(file)); }
void Provenance::input(const CsvTable& table) { input(table.source, table.sha256, read_provenance(table)); }

std::vector<ProvenanceRecord> Provenance::chain() const {
    auto c = inherited_;
    c.push_back(own_);
    // How long the tool had run when it wrote this output (the stage costs of a study's report).
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.3f", invocation_seconds());
    c.back().fields.emplace_back("wall_seconds", seconds);
    return c;
}

static std::string record_name(size_t i, const ProvenanceRecord& r) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02zu_", i);
    std::string tool = r.get("tool");
    return buf + (tool.empty() ? std::string("unknown") : tool);
}

void Provenance::write(H5Out& out) const {
    const auto c = chain();
    for (size_t i = 0; i < c.size(); ++i) {
        const std::string g = "/parameters/provenance/" + record_name(i, c[i]);
        out.group(g);
        for (auto& [k, v] : c[i].fields) out.attr(g, k, v);
    }
}

std::vector<std::pair<std::string, std::string>> Provenance::csv_metadata() const {
    std::vector<std::pair<std::string, std::string>> m;
    const auto c = chain();
    for (size_t i = 0; i < c.size(); ++i) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "provenance.%02zu.", i);
        for (auto& [k, v] : c[i].fields) m.emplace_back(buf + k, v);
    }
    return m;
}

std::vector<ProvenanceRecord> read_provenance(const H5In& in) {
    std::vector<ProvenanceRecord> chain;
    const std::string root = "/parameters/provenance";
    for (const auto& name : in.children(root)) {
        ProvenanceRecord r;
        for (const auto& a : in.attr_names(root + "/" + name))
            r.fields.emplace_back(a, in.attr_string(root + "/" + name, a).value_or(""));
        chain.push_back(std::move(r));
    }
    return chain;
}

std::vector<ProvenanceRecord> read_provenance(const CsvTable& table) {
    std::map<std::string, ProvenanceRecord> by_index;
    for (auto& [k, v] : table.metadata) {
        if (k.rfind("provenance.", 0) != 0) continue;
        const size_t dot = k.find('.', 11);
        if (dot == std::string::npos) continue;
        by_index[k.substr(11, dot - 11)].fields.emplace_back(k.substr(dot + 1), v);
    }
    std::vector<ProvenanceRecord> chain;
    for (auto& [i, r] : by_index) chain.push_back(r);
    return chain;
}

std::string recorded_parameter(const ParameterSet& params, const std::vector<ProvenanceRecord>& chain, const std::string& key) {
    if (std::string v = params.as_text(key); !v.empty()) return v;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
        if (std::string v = it->get("param." + key); !v.empty()) return v;
    return "";
}

}  // namespace sizetopo::io
