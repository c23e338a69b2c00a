// ContactCommandLine: the contact-option table on a CLI11 app.
#include "cli/contact_options.hpp"

#include <sstream>

namespace sizetopo::cli {

namespace {
CLI::Option* in_group(CLI::Option* o, const std::string& group) { return group.empty() ? o : o->group(group); }
std::string short_number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}
}  // namespace

ContactCommandLine::ContactCommandLine(CLI::App& app, dem::ContactOptions& options, dem::ContactTool tool,
                                       const std::string& group)
    : options_(options) {
    using Kind = dem::ContactOptionRow::Kind;
    for (const auto& row : dem::contact_option_table()) {
        const std::string name = std::string("--") + row.option, help = row.help_text(tool);
        switch (row.kind) {
            case Kind::slot: in_group(app.add_option(name, options.*row.keyword, help), group); break;
            case Kind::number:
            case Kind::derived: in_group(app.add_option(name, options.*row.number, help), group); break;
            case Kind::flag: in_group(app.add_flag(name, options.*row.flag, help), group); break;
            case Kind::choice:
                words_.emplace_back(&row, row.text(options));
                in_group(app.add_option(name, words_.back().second, help), group);
                break;
        }
    }
}

void ContactCommandLine::resolve() const {
    for (const auto& [row, word] : words_) row->parse(options_, word);
}

void add_material_options(CLI::App& app, dem::Material& m, const std::string& group) {
    in_group(app.add_option("--E", m.youngs_modulus, "Young's modulus, Pa (default " + short_number(m.youngs_modulus) + ")"), group);
    in_group(app.add_option("--nu", m.poisson_ratio, "Poisson ratio (default " + short_number(m.poisson_ratio) + ")"), group);
    in_group(app.add_option("--gamma", m.surface_energy, "surface energy gamma, J/m^2 (default " + short_number(m.surface_energy) + ")"), group);
    in_group(app.add_option("--rho", m.density, "density, kg/m^3 (default " + short_number(m.density) + ")"), group);
}

}  // namespace sizetopo::cli
