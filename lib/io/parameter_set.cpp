// ParameterSet storage.
#include "io/parameter_set.hpp"
#include "io/h5.hpp"
#include "io/provenance.hpp"

namespace sizetopo::io {

void ParameterSet::set(const std::string& name, double v) {
    for (auto& [k, x] : items_) if (k == name) { x = v; return; }
    items_.emplace_back(name, v);
}
void ParameterSet::set(const std::string& name, const std::string& v) {
    for (auto& [k, x] : items_) if (k == name) { x = v; return; }
    items_.emplace_back(name, v);
}
std::optional<double> ParameterSet::number(const std::string& name) const {
    for (auto& [k, x] : items_) if (k == name && std::holds_alternative<double>(x)) return std::get<double>(x);
    return std::nullopt;
}
std::optional<std::string> ParameterSet::text(const std::string& name) const {
    for (auto& [k, x] : items_) if (k == name && std::holds_alternative<std::string>(x)) return std::get<std::string>(x);
    return std::nullopt;
}
std::string ParameterSet::as_text(const std::string& name) const {
    for (auto& [k, x] : items_)
        if (k == name) return std::holds_alternative<double>(x) ? format_double(std::get<double>(x)) : std::get<std::string>(x);
    return "";
}
void ParameterSet::write(H5Out& out, const std::string& group) const {
    out.group(group);
    for (auto& [k, x] : items_) {
        if (std::holds_alternative<double>(x)) out.attr(group, k, std::get<double>(x));
        else out.attr(group, k, std::get<std::string>(x));
    }
}
ParameterSet ParameterSet::read(const H5In& in, const std::string& group) {
    ParameterSet p;
    for (auto& name : in.attr_names(group)) {
        if (auto s = in.attr_string(group, name); s && !in.attr_double(group, name)) p.set(name, *s);
        else if (auto d = in.attr_double(group, name)) p.set(name, *d);
    }
    return p;
}

}  // namespace sizetopo::io
